// ONNX Runtime for Python where only the npm package is installed (examples/onnx/ort_session.py starts it):
//   node ort_server.js MODEL.onnx OBS_DIM ACTION_DIM
// Reads requests from stdin, each a little-endian uint32 row count n and n x OBS_DIM float32 observations, runs
// the graph on them (input "obs", output "actions") and writes n x ACTION_DIM float32 actions to stdout.
'use strict';
const path = require('path');
const ort = require(path.join(process.env.TANDEM_ORT_DIR || '/opt/tandem-ort', 'node_modules', 'onnxruntime-node'));

async function main() {
  const [model, obsDim, actDim] = [process.argv[2], Number(process.argv[3]), Number(process.argv[4])];
  const session = await ort.InferenceSession.create(model, {intraOpNumThreads: 1, interOpNumThreads: 1});
  let buf = Buffer.alloc(0);
  for await (const chunk of process.stdin) {
    buf = Buffer.concat([buf, chunk]);
    while (buf.length >= 4 && buf.length >= 4 + 4 * obsDim * buf.readUInt32LE(0)) {
      const n = buf.readUInt32LE(0), end = 4 + 4 * obsDim * n;
      const obs = new Float32Array(buf.buffer.slice(buf.byteOffset + 4, buf.byteOffset + end));
      buf = buf.subarray(end);
      const out = (await session.run({obs: new ort.Tensor('float32', obs, [n, obsDim])})).actions;
      if (out.dims[1] !== actDim) throw new Error(`the graph gives ${out.dims[1]} actions, not ${actDim}`);
      process.stdout.write(Buffer.from(out.data.buffer, out.data.byteOffset, out.data.byteLength));
    }
  }
}

main().catch((e) => {
  console.error(`ort_server: ${e.stack || e}`);
  process.exit(1);
});
