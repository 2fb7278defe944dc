"""An exported policy (tandem export --format onnx) driving tandem.VecEnv on Boxes in ONNX Runtime: docs/onnx.md.
  PYTHONPATH=build/python /usr/bin/python3 examples/onnx/run_boxes.py ppo.onnx [TRIALS]"""
import json, sys
import numpy as np, onnx, tandem
from ort_session import inference_session  # onnxruntime.InferenceSession, or the same runtime via its npm package

model, trials = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 20
meta = {p.key: p.value for p in onnx.load(model).metadata_props}  # what the graph was exported for
names = json.loads(meta["tandem.obs_names"])                      # the observation layout: a name per index
last = [names.index(f"last_action.base{b}.{a}") for b in (1, 2) for a in ("vx", "vy", "wz")]
sess = inference_session(model, len(names), int(meta["tandem.action_dim"]))
env = tandem.VecEnv(config=meta["tandem.config"], num_envs=trials, seed=0, scenario="configs/scenarios/boxes.yaml")
assert env.single_observation_space.shape == (len(names),), "the graph is for another observation layout"
obs, sent = env.reset(), np.zeros((trials, 6), np.float32)
done, success = np.zeros(trials, bool), np.zeros(trials, bool)
while not done.all():
    x = np.array(obs, np.float32)    # the env's sensing of the layout's entries (a robot pair: its own estimates)
    x[:, last] = sent                # a^{t-1}: what this controller sent, 0 at an episode's start
    sent = sess.run(["actions"], {"obs": x})[0].copy()
    obs, _, terminated, truncated, info = env.step(sent)
    ended = terminated | truncated
    success |= ended & ~done & info["success"]
    done |= ended
    sent[ended] = 0.0
print(f"{model} ({meta['tandem.policy']}): {success.sum()}/{trials} trials reach Boxes' goal")
