// Runs an exported graph (tandem export --format onnx) in ONNX Runtime (onnxruntime-node, CPU) on observations
// recorded by tests/export/onnx_record and compares its actions with tandem's:
//   node tests/export/onnx_check.js MODEL.onnx RECORD.bin [--tol 1e-5] [--json OUT.json]
// Exits 0 when every action is within --tol of both of tandem's forwards (libtorch and MlpPolicy), 1 when not,
// 77 (CTest's skip) when ONNX Runtime is not installed: TANDEM_ORT_DIR (default /opt/tandem-ort, see
// scripts/setup.sh) must hold node_modules/onnxruntime-node.
'use strict';
const fs = require('fs');
const path = require('path');

function loadOrt() {
  const dir = process.env.TANDEM_ORT_DIR || '/opt/tandem-ort';
  const where = path.join(dir, 'node_modules', 'onnxruntime-node');
  try {
    return require(where);
  } catch (e) {
    console.log(`SKIPPED: ONNX Runtime is not installed: cannot load ${where} (${e.message.split('\n')[0]}); ` +
                'bash scripts/setup.sh installs it (npm install --ignore-scripts onnxruntime-node@1.30.0)');
    process.exit(77);
  }
}

function readRecord(file) {
  const buf = fs.readFileSync(file);
  const nl = buf.indexOf(0x0a);
  const header = JSON.parse(buf.subarray(0, nl).toString('utf8'));
  const data = buf.subarray(nl + 1);
  const floats = new Float32Array(data.buffer.slice(data.byteOffset, data.byteOffset + data.length));
  const widths = {obs: header.obs_dim, act_torch: header.action_dim, act_mlp: header.action_dim};
  let at = 0;
  const arrays = {};
  for (const name of header.arrays) {
    const len = header.n * widths[name];
    arrays[name] = floats.subarray(at, at + len);
    at += len;
  }
  if (at !== floats.length) throw new Error(`${file}: ${floats.length} floats, the header names ${at}`);
  return {header, arrays};
}

function maxAbsDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; ++i) {
    const d = Math.abs(a[i] - b[i]);
    if (!(d <= m)) m = Number.isNaN(d) ? Infinity : d;
  }
  return m;
}

async function main() {
  const args = process.argv.slice(2);
  const opt = {tol: 1e-5, json: null};
  const pos = [];
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === '--tol') opt.tol = Number(args[++i]);
    else if (args[i] === '--json') opt.json = args[++i];
    else pos.push(args[i]);
  }
  if (pos.length !== 2) {
    console.error('usage: node onnx_check.js MODEL.onnx RECORD.bin [--tol 1e-5] [--json OUT.json]');
    process.exit(2);
  }
  const [modelPath, recordPath] = pos;
  const ort = loadOrt();
  const {header, arrays} = readRecord(recordPath);
  const n = header.n, d = header.obs_dim, a = header.action_dim;
  const session = await ort.InferenceSession.create(modelPath, {
    executionProviders: ['cpu'], intraOpNumThreads: 1, interOpNumThreads: 1, graphOptimizationLevel: 'all'});
  if (session.inputNames.join() !== 'obs' || session.outputNames.join() !== 'actions')
    throw new Error(`${modelPath}: inputs [${session.inputNames}] outputs [${session.outputNames}], not obs -> actions`);

  // The whole recording as one batch (the dynamic batch dimension), then row by row at batch 1.
  const batch = await session.run({obs: new ort.Tensor('float32', Float32Array.from(arrays.obs), [n, d])});
  const actions = batch.actions.data;
  if (batch.actions.dims.join() !== `${n},${a}`) throw new Error(`output dims ${batch.actions.dims}, not ${n},${a}`);
  const single = new Float32Array(n * a);
  for (let i = 0; i < n; ++i) {
    const out = await session.run({obs: new ort.Tensor('float32', arrays.obs.slice(i * d, (i + 1) * d), [1, d])});
    single.set(out.actions.data, i * a);
  }
  // Batch-1 latency of session.run: median of 21 timings, each the mean of 200 calls.
  const probe = new ort.Tensor('float32', arrays.obs.slice(0, d), [1, d]);
  for (let k = 0; k < 200; ++k) await session.run({obs: probe});
  const t = [];
  for (let r = 0; r < 21; ++r) {
    const t0 = process.hrtime.bigint();
    for (let k = 0; k < 200; ++k) await session.run({obs: probe});
    t.push(Number(process.hrtime.bigint() - t0) / 1e3 / 200);
  }
  t.sort((x, y) => x - y);

  const result = {
    model: modelPath,
    observations: n,
    obs_dim: d,
    action_dim: a,
    sources: header.sources,
    onnxruntime: ort.env.versions ? ort.env.versions.common : undefined,
    max_abs_diff_vs_torch: maxAbsDiff(actions, arrays.act_torch),
    max_abs_diff_vs_mlp: maxAbsDiff(actions, arrays.act_mlp),
    max_abs_diff_batch1_vs_batch: maxAbsDiff(single, actions),
    max_abs_diff_batch1_vs_torch: maxAbsDiff(single, arrays.act_torch),
    tol: opt.tol,
    ort_run_us_b1: t[10],
    mlp_act_us_b1: header.mlp_act_us_b1,
    torch_act_deterministic_us_b1: header.torch_act_deterministic_us_b1,
  };
  const ok = result.max_abs_diff_vs_torch <= opt.tol && result.max_abs_diff_vs_mlp <= opt.tol &&
             result.max_abs_diff_batch1_vs_torch <= opt.tol;
  result.pass = ok;
  console.log(JSON.stringify(result, null, 1));
  if (opt.json) fs.writeFileSync(opt.json, JSON.stringify(result, null, 1) + '\n');
  if (!ok) {
    console.error(`FAIL: ${modelPath}: ONNX Runtime's actions differ from tandem's by more than ${opt.tol}`);
    process.exit(1);
  }
  console.log(`PASS: ${modelPath}: ${n} recorded observations, max |ORT - tandem| = ` +
              `${Math.max(result.max_abs_diff_vs_torch, result.max_abs_diff_vs_mlp).toExponential(2)} <= ${opt.tol}`);
}

main().catch((e) => {
  console.error(`FAIL: ${e.stack || e}`);
  process.exit(1);
});
