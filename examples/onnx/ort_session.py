"""An ONNX Runtime session for examples/onnx/run_boxes.py: Python's onnxruntime when it is installed, else the same
runtime through its npm package (onnxruntime-node, which scripts/setup.sh installs; examples/onnx/ort_server.js),
behind InferenceSession's run(output_names, {"obs": x})."""
import os
import shutil
import struct
import subprocess

import numpy as np


class NodeSession:
    """onnxruntime-node in a child process, fed over a pipe (ort_server.js)."""

    def __init__(self, model, obs_dim, action_dim):
        node = os.environ.get("TANDEM_NODE") or shutil.which("node")
        if not node:
            raise RuntimeError("neither Python's onnxruntime nor node (for onnxruntime-node) is installed")
        server = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ort_server.js")
        self.obs_dim, self.action_dim = obs_dim, action_dim
        self.proc = subprocess.Popen([node, server, model, str(obs_dim), str(action_dim)], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE)

    def run(self, output_names, feeds):
        x = np.ascontiguousarray(feeds["obs"], dtype=np.float32).reshape(-1, self.obs_dim)
        self.proc.stdin.write(struct.pack("<I", x.shape[0]) + x.tobytes())
        self.proc.stdin.flush()
        want = 4 * x.shape[0] * self.action_dim
        data = self.proc.stdout.read(want)
        if len(data) != want:
            raise RuntimeError(f"ort_server.js stopped (exit code {self.proc.poll()})")
        return [np.frombuffer(data, dtype=np.float32).reshape(x.shape[0], self.action_dim)]

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


def inference_session(model, obs_dim, action_dim):
    """onnxruntime.InferenceSession(model) when Python's onnxruntime imports, else a NodeSession."""
    try:
        import onnxruntime
    except ImportError:
        return NodeSession(model, obs_dim, action_dim)
    return onnxruntime.InferenceSession(model, providers=["CPUExecutionProvider"])
