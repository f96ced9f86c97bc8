#!/usr/bin/env node
// Validates a .glb with the Khronos glTF validator (the pinned gltf-validator npm package; run
// `npm ci` here, as tools/install-deps.sh does) and prints one line of JSON: the validator's
// counts of errors, warnings, infos and hints, the first issues, and what the file animates,
// read from its JSON chunk: per animation the channels by target path, the interpolations, the
// distinct key times, how many frames (times at which a node's scale turns from 0 to non-zero)
// and the duration.
//   node tools/gltf/validate.mjs FILE.glb
// Exit 0: no errors; 1: the validator found errors; 2: the file cannot be read or parsed.
import {readFileSync} from 'node:fs';
import {createRequire} from 'node:module';

function fail(message) {
  process.stderr.write(`validate.mjs: ${message}\n`);
  process.exit(2);
}

let validator;
try {
  validator = createRequire(import.meta.url)('gltf-validator');
} catch (e) {
  fail('gltf-validator is not installed: run `npm ci` in tools/gltf (tools/install-deps.sh does)');
}

// The GLB's JSON chunk and its binary chunk (glTF 2.0 §4.4).
function glbChunks(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67)
    fail('not a GLB file (no "glTF" magic)');
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const binStart = 20 + jsonLength + 8;
  return {json, bin: bytes.subarray(binStart)};
}

function floats(gltf, bin, index) {
  const a = gltf.accessors[index];
  const v = gltf.bufferViews[a.bufferView];
  const width = {SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4}[a.type];
  const start = (v.byteOffset || 0) + (a.byteOffset || 0);
  const copy = bin.slice(start, start + a.count * width * 4);
  return {values: new Float32Array(copy.buffer, copy.byteOffset, a.count * width), width};
}

function animationSummary(gltf, bin, anim) {
  const paths = {};
  const interpolations = new Set();
  const times = new Set();
  const starts = new Set();
  for (const channel of anim.channels) {
    paths[channel.target.path] = (paths[channel.target.path] || 0) + 1;
    const sampler = anim.samplers[channel.sampler];
    interpolations.add(sampler.interpolation || 'LINEAR');
    const input = floats(gltf, bin, sampler.input).values;
    const output = floats(gltf, bin, sampler.output);
    input.forEach((t) => times.add(t));
    if (channel.target.path !== 'scale')
      continue;
    for (let k = 0; k < input.length; ++k) {
      const on = output.values[k * 3] !== 0;
      const before = k > 0 && output.values[(k - 1) * 3] !== 0;
      if (on && !before)
        starts.add(input[k]);
    }
  }
  return {
    name: anim.name || '',
    channels: anim.channels.length,
    paths,
    interpolations: [...interpolations].sort(),
    keyTimes: times.size,
    frames: starts.size,
    duration: times.size ? Math.max(...times) : 0,
  };
}

const file = process.argv[2];
if (!file)
  fail('usage: node validate.mjs FILE.glb');
let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (e) {
  fail(`cannot read ${file}: ${e.message}`);
}
const report =
    await validator.validateBytes(bytes, {format: 'glb', maxIssues: 0, writeTimestamp: false});
const {json, bin} = glbChunks(bytes);
const issues = report.issues;
const summary = {
  file,
  validator: report.validatorVersion,
  errors: issues.numErrors,
  warnings: issues.numWarnings,
  infos: issues.numInfos,
  hints: issues.numHints,
  messages: issues.messages.slice(0, 10).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`),
  meshes: (json.meshes || []).length,
  nodes: (json.nodes || []).length,
  materials: (json.materials || []).length,
  animations: (json.animations || []).map((a) => animationSummary(json, bin, a)),
};
process.stdout.write(JSON.stringify(summary) + '\n');
process.exit(issues.numErrors === 0 ? 0 : 1);
