// Makes the glTF clip fixture and what three.js plays from it:
//   examples/testdata/clip.glb   three nodes (translation, rotation, scale) and a mesh's two
//                                morph weights, samplers in STEP, LINEAR and CUBICSPLINE
//   tests/data/three_clip.csv    three.js's GLTFLoader and AnimationMixer playing it at 60 fps
// tests/three_clip_test.cpp plays the same .glb with crspline and compares.
//
//   npm install three@0.187.0     (in a node_modules above this file; a fixture tool, never shipped)
//   node tests/data/make_three_clip.mjs
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

// The samplers: [node or 'weights', path, interpolation, times, output values].
const samplers = [
  [0, 'translation', 'LINEAR', [0, 1, 2], [0, 0, 0, 2, 0, 0, 2, 0, 3]],
  [0, 'rotation', 'LINEAR', [0, 1, 2], [0, 0, 0, 1, 0, 0.7071068, 0, 0.7071068, 0, 1, 0, 0]],
  [0, 'scale', 'STEP', [0, 0.5, 1.5], [1, 1, 1, 1.5, 1.5, 1.5, 1, 1, 1]],
  [1, 'translation', 'CUBICSPLINE', [0, 1, 2],
   [0, 0, 0, 0, 1, 0, 2, 0, 0, 2, 0, 0, 1, 2, 1, 0, 0, 2, 0, 0, 2, 0, 1, -1, 0, 0, 0]],
  [1, 'rotation', 'CUBICSPLINE', [0, 2],
   [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0.3, 0, 0, 0, -0.1, 0, 0, 0, 0.3826834, 0.9238795, 0, 0, 0, 0]],
  [1, 'scale', 'LINEAR', [0, 1, 2], [1, 1, 1, 1.2, 0.8, 1.2, 1, 1, 1]],
  // Keys on both hemispheres, so that LINEAR must take the shorter way.
  [2, 'rotation', 'LINEAR', [0, 0.75, 1.5], [0, 0, 0, 1, 0, 0, -0.6, -0.8, 0.6, 0, 0, 0.8]],
  [2, 'translation', 'STEP', [0, 0.75, 1.5], [0, 2, 0, 1, 2, 0, 0, 2, 0]],
  [2, 'weights', 'CUBICSPLINE', [0, 1, 2],
   [0, 0, 0, 1, 1, 0, 1, -1, 0.5, 0.5, 0, 0, 0, 0, 1, 0, 0, 0]],
  [2, 'scale', 'STEP', [0, 1], [1, 1, 1, 2, 2, 2]],
];

// One binary buffer: every sampler's times and values, then a triangle and its two targets.
const chunks = [];
const bufferViews = [];
const accessors = [];
let offset = 0;
function add(array, type, count, extra = {}) {
  const bytes = Buffer.from(new Float32Array(array).buffer);
  bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: bytes.length });
  accessors.push({ bufferView: bufferViews.length - 1, componentType: 5126, count, type, ...extra });
  chunks.push(bytes);
  offset += bytes.length;
  return accessors.length - 1;
}
const components = { translation: 3, rotation: 4, scale: 3, weights: 2 };
const types = { 3: 'VEC3', 4: 'VEC4', 2: 'SCALAR' };
const animation = { name: 'clip', samplers: [], channels: [] };
for (const [node, property, interpolation, times, values] of samplers) {
  const input = add(times, 'SCALAR', times.length,
                    { min: [Math.min(...times)], max: [Math.max(...times)] });
  const width = components[property];
  const scalarCount = values.length / (property === 'weights' ? 1 : width);
  const output = property === 'weights' ? add(values, 'SCALAR', values.length)
                                        : add(values, types[width], scalarCount);
  animation.samplers.push({ input, output, interpolation });
  animation.channels.push({ sampler: animation.samplers.length - 1, target: { node, path: property } });
}
const position = add([0, 0, 0, 1, 0, 0, 0, 1, 0], 'VEC3', 3, { min: [0, 0, 0], max: [1, 1, 0] });
const target0 = add([0, 0, 1, 0, 0, 1, 0, 0, 1], 'VEC3', 3, { min: [0, 0, 1], max: [0, 0, 1] });
const target1 = add([1, 0, 0, 1, 0, 0, 1, 0, 0], 'VEC3', 3, { min: [1, 0, 0], max: [1, 0, 0] });
const json = {
  asset: { version: '2.0', generator: 'crspline tests/data/make_three_clip.mjs' },
  scene: 0,
  scenes: [{ nodes: [0, 1, 2] }],
  nodes: [{ name: 'crate' }, { name: 'drone' }, { name: 'light', mesh: 0 }],
  meshes: [{ primitives: [{ attributes: { POSITION: position },
                            targets: [{ POSITION: target0 }, { POSITION: target1 }] }],
             weights: [0, 0] }],
  animations: [animation],
  buffers: [{ byteLength: offset }],
  bufferViews,
  accessors,
};
const pad = (b, fill) => Buffer.concat([b, Buffer.alloc((4 - (b.length % 4)) % 4, fill)]);
const jsonChunk = pad(Buffer.from(JSON.stringify(json)), 0x20);
const binChunk = pad(Buffer.concat(chunks), 0);
const header = Buffer.alloc(12);
header.writeUInt32LE(0x46546c67, 0);
header.writeUInt32LE(2, 4);
header.writeUInt32LE(12 + 8 + jsonChunk.length + 8 + binChunk.length, 8);
const chunkHeader = (length, type) => {
  const h = Buffer.alloc(8);
  h.writeUInt32LE(length, 0);
  h.writeUInt32LE(type, 4);
  return h;
};
const glb = Buffer.concat([header, chunkHeader(jsonChunk.length, 0x4e4f534a), jsonChunk,
                           chunkHeader(binChunk.length, 0x004e4942), binChunk]);
fs.writeFileSync(path.join(root, 'examples', 'testdata', 'clip.glb'), glb);

// three.js plays it: one action, played once and held at the end, 60 frames a second.
const buffer = glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength);
new GLTFLoader().parse(buffer, '', (gltf) => {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const nodes = ['crate', 'drone', 'light'].map((n) => gltf.scene.getObjectByName(n));
  let mesh = null;
  nodes[2].traverse((o) => { if (o.morphTargetInfluences) mesh = o; });
  const rows = ['time,' + [0, 1, 2].map((n) => ['tx', 'ty', 'tz', 'qx', 'qy', 'qz', 'qw', 'sx', 'sy', 'sz']
      .map((c) => `n${n}_${c}`).join(',')).join(',') + ',w0,w1'];
  const frames = Math.round(gltf.animations[0].duration * 60);
  for (let f = 0; f <= frames; ++f) {
    const t = f / 60;
    mixer.setTime(t);
    const row = [t.toFixed(6)];
    for (const node of nodes) {
      row.push(...node.position.toArray(), ...node.quaternion.toArray(), ...node.scale.toArray());
    }
    row.push(...mesh.morphTargetInfluences);
    rows.push(row.map((v) => (typeof v === 'number' ? v.toPrecision(9) : v)).join(','));
  }
  fs.writeFileSync(path.join(root, 'tests', 'data', 'three_clip.csv'), rows.join('\n') + '\n');
  console.log(`three_clip.csv: ${frames + 1} frames, three.js ${THREE.REVISION}`);
}, (e) => { console.error(e); process.exit(1); });
