#!/usr/bin/env node
// Small skinned biped glTF files for `mnet character-from` (docs/character-format.md, "From a
// skeleton"), written with @gltf-transform/core so their bytes come out the same every time:
//   public/characters/skins/mannequin.glb   a Mixamo-named T-pose biped of 1.75 m (armature
//                                           node at 0.01 scale, bones in cm, toes, fingers,
//                                           neck, HeadTop_End), one box per segment skinned
//                                           with weight 1 to its bone: a sample to drop in
//   sim-core/tests/fixtures/gltf/*          Blender- and VRM-named bipeds, and hostile files
//                                           (no skin, one leg, a tail, a zero-length bone,
//                                           100 times too big, an external buffer)
//   node scripts/build-test-skins.mjs          write the files
//   node scripts/build-test-skins.mjs --check  fail if a file differs from what it would write
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { Document, NodeIO } from '@gltf-transform/core';
import { ROOT, fail, log, main } from './lib/util.mjs';

const SAMPLE_DIR = path.join(ROOT, 'public', 'characters', 'skins');
const FIXTURE_DIR = path.join(ROOT, 'sim-core', 'tests', 'fixtures', 'gltf');

// ---------------------------------------------------------------- skeletons (metres, y up,
// facing +z, the character's left at +x). A bone: name, parent, rest position `at`, the width
// of its box (none for an end bone), and `tip`, where its box ends when no child joint does.

/** Bones of one side, mirrored to the other by negating x. */
function sided(bones, left, right) {
  const out = [];
  for (const [side, sign] of [
    [left, 1],
    [right, -1],
  ]) {
    for (const b of bones) {
      const name = (n) => n?.replace('$', side);
      out.push({
        ...b,
        name: name(b.name),
        parent: name(b.parent),
        boxTo: name(b.boxTo),
        at: [b.at[0] * sign, b.at[1], b.at[2]],
        tip: b.tip && [b.tip[0] * sign, b.tip[1], b.tip[2]],
      });
    }
  }
  return out;
}

/** Mixamo's names and hierarchy (its 65-bone rig with fingers), T-pose. */
function mixamo() {
  const m = (n) => `mixamorig:${n}`;
  const center = [
    { name: m('Hips'), at: [0, 1.0, 0], w: 0.3 },
    { name: m('Spine'), parent: m('Hips'), at: [0, 1.1, 0], w: 0.27 },
    { name: m('Spine1'), parent: m('Spine'), at: [0, 1.22, 0], w: 0.29 },
    { name: m('Spine2'), parent: m('Spine1'), at: [0, 1.34, 0], w: 0.32, boxTo: m('Neck') },
    { name: m('Neck'), parent: m('Spine2'), at: [0, 1.5, 0], w: 0.1 },
    { name: m('Head'), parent: m('Neck'), at: [0, 1.58, 0], w: 0.18 },
    { name: m('HeadTop_End'), parent: m('Head'), at: [0, 1.75, 0] },
  ];
  const fingers = [];
  const rows = [
    ['Thumb', 0.045, [0.74, 0.77, 0.795, 0.815]],
    ['Index', 0.025, [0.79, 0.83, 0.855, 0.875]],
    ['Middle', 0.008, [0.795, 0.84, 0.867, 0.89]],
    ['Ring', -0.009, [0.79, 0.832, 0.857, 0.877]],
    ['Pinky', -0.025, [0.78, 0.81, 0.83, 0.846]],
  ];
  for (const [finger, z, xs] of rows) {
    xs.forEach((x, k) => {
      fingers.push({
        name: m(`$Hand${finger}${k + 1}`),
        parent: k === 0 ? m('$Hand') : m(`$Hand${finger}${k}`),
        at: [x, finger === 'Thumb' ? 1.44 : 1.46, z],
        w: k < 3 ? 0.02 : undefined,
      });
    });
  }
  const side = sided(
    [
      { name: m('$Shoulder'), parent: m('Spine2'), at: [0.05, 1.46, 0], w: 0.08 },
      { name: m('$Arm'), parent: m('$Shoulder'), at: [0.18, 1.46, 0], w: 0.09 },
      { name: m('$ForeArm'), parent: m('$Arm'), at: [0.45, 1.46, 0], w: 0.08 },
      { name: m('$Hand'), parent: m('$ForeArm'), at: [0.71, 1.46, 0], w: 0.06, boxTo: m('$HandMiddle1') },
      ...fingers,
      { name: m('$UpLeg'), parent: m('Hips'), at: [0.09, 0.93, 0], w: 0.14 },
      { name: m('$Leg'), parent: m('$UpLeg'), at: [0.09, 0.51, 0], w: 0.1 },
      { name: m('$Foot'), parent: m('$Leg'), at: [0.09, 0.08, 0], w: 0.09 },
      { name: m('$ToeBase'), parent: m('$Foot'), at: [0.09, 0.02, 0.14], w: 0.09 },
      { name: m('$ToeEnd'.replace('End', '_End')), parent: m('$ToeBase'), at: [0.09, 0.02, 0.22] },
    ],
    'Left',
    'Right',
  );
  return [...center, ...side];
}

/** Blender (rigify deform) names, in metres, arms hanging; no end bones (Blender exports
 *  none), so the head, fingers and toes end at their boxes' tips. */
function blender() {
  const center = [
    { name: 'spine', at: [0, 1.0, 0], w: 0.3 },
    { name: 'spine.001', parent: 'spine', at: [0, 1.1, 0], w: 0.27 },
    { name: 'spine.002', parent: 'spine.001', at: [0, 1.22, 0], w: 0.29 },
    { name: 'spine.003', parent: 'spine.002', at: [0, 1.34, 0], w: 0.32, boxTo: 'neck' },
    { name: 'neck', parent: 'spine.003', at: [0, 1.5, 0], w: 0.1 },
    { name: 'head', parent: 'neck', at: [0, 1.58, 0], w: 0.18, tip: [0, 1.75, 0] },
  ];
  const side = sided(
    [
      { name: 'shoulder.$', parent: 'spine.003', at: [0.04, 1.46, 0], w: 0.08, boxTo: 'upper_arm.$' },
      { name: 'upper_arm.$', parent: 'shoulder.$', at: [0.19, 1.45, 0], w: 0.09 },
      { name: 'forearm.$', parent: 'upper_arm.$', at: [0.19, 1.17, 0], w: 0.08 },
      { name: 'hand.$', parent: 'forearm.$', at: [0.19, 0.91, 0], w: 0.06 },
      { name: 'f_index.01.$', parent: 'hand.$', at: [0.19, 0.83, 0.02], w: 0.02 },
      { name: 'f_index.02.$', parent: 'f_index.01.$', at: [0.19, 0.79, 0.02], w: 0.02 },
      { name: 'f_index.03.$', parent: 'f_index.02.$', at: [0.19, 0.765, 0.02], w: 0.02, tip: [0.19, 0.74, 0.02] },
      { name: 'thigh.$', parent: 'spine', at: [0.09, 0.93, 0], w: 0.14 },
      { name: 'shin.$', parent: 'thigh.$', at: [0.09, 0.51, 0], w: 0.1 },
      { name: 'foot.$', parent: 'shin.$', at: [0.09, 0.08, 0], w: 0.09 },
      { name: 'toe.$', parent: 'foot.$', at: [0.09, 0.02, 0.14], w: 0.09, tip: [0.09, 0.02, 0.22] },
    ],
    'L',
    'R',
  );
  return [...center, ...side];
}

/** VRM's humanoid names (`J_Bip_*`, a hair bone `J_Sec_*`), T-pose. */
function vrm() {
  const center = [
    { name: 'J_Bip_C_Hips', at: [0, 0.98, 0], w: 0.3 },
    { name: 'J_Bip_C_Spine', parent: 'J_Bip_C_Hips', at: [0, 1.08, 0], w: 0.27 },
    { name: 'J_Bip_C_Chest', parent: 'J_Bip_C_Spine', at: [0, 1.2, 0], w: 0.29 },
    { name: 'J_Bip_C_UpperChest', parent: 'J_Bip_C_Chest', at: [0, 1.32, 0], w: 0.32, boxTo: 'J_Bip_C_Neck' },
    { name: 'J_Bip_C_Neck', parent: 'J_Bip_C_UpperChest', at: [0, 1.46, 0], w: 0.1 },
    { name: 'J_Bip_C_Head', parent: 'J_Bip_C_Neck', at: [0, 1.54, 0], w: 0.18, tip: [0, 1.7, 0] },
    { name: 'J_Sec_Hair1_01', parent: 'J_Bip_C_Head', at: [0, 1.7, -0.08], w: 0.04, tip: [0, 1.6, -0.12] },
  ];
  const side = sided(
    [
      { name: 'J_Bip_$_Shoulder', parent: 'J_Bip_C_UpperChest', at: [0.04, 1.42, 0], w: 0.08 },
      { name: 'J_Bip_$_UpperArm', parent: 'J_Bip_$_Shoulder', at: [0.17, 1.42, 0], w: 0.09 },
      { name: 'J_Bip_$_LowerArm', parent: 'J_Bip_$_UpperArm', at: [0.43, 1.42, 0], w: 0.08 },
      { name: 'J_Bip_$_Hand', parent: 'J_Bip_$_LowerArm', at: [0.67, 1.42, 0], w: 0.06, tip: [0.84, 1.42, 0] },
      { name: 'J_Bip_$_UpperLeg', parent: 'J_Bip_C_Hips', at: [0.085, 0.9, 0], w: 0.14 },
      { name: 'J_Bip_$_LowerLeg', parent: 'J_Bip_$_UpperLeg', at: [0.085, 0.49, 0], w: 0.1 },
      { name: 'J_Bip_$_Foot', parent: 'J_Bip_$_LowerLeg', at: [0.085, 0.08, 0], w: 0.09 },
      { name: 'J_Bip_$_ToeBase', parent: 'J_Bip_$_Foot', at: [0.085, 0.02, 0.13], w: 0.09, tip: [0.085, 0.02, 0.2] },
    ],
    'L',
    'R',
  );
  return [...center, ...side];
}

// ---------------------------------------------------------------- the glTF document

const r6 = (v) => Math.round(v * 1e6) / 1e6 || 0;

/** Box vertices (24, flat faces) of the axis-aligned box `lo`..`hi`. */
function box(lo, hi) {
  const pos = [];
  const nor = [];
  const idx = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const s of [-1, 1]) {
      const base = pos.length / 3;
      const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
      const corners = s > 0 ? [[0, 0], [1, 0], [1, 1], [0, 1]] : [[0, 0], [0, 1], [1, 1], [1, 0]];
      for (const [a, b] of corners) {
        const p = [0, 0, 0];
        p[axis] = s > 0 ? hi[axis] : lo[axis];
        p[u] = a ? hi[u] : lo[u];
        p[v] = b ? hi[v] : lo[v];
        pos.push(...p);
        const n = [0, 0, 0];
        n[axis] = s;
        nor.push(...n);
      }
      idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
    }
  }
  return { pos, nor, idx };
}

/**
 * A skinned document of `bones` (metres). `unit` file units per metre (100: Mixamo's cm);
 * `armature` the transform of the node above the bones; `ibm` whether the skin carries
 * inverse bind matrices (without them glTF reads identities, so each vertex is written in
 * its bone's own frame); `scale` multiplies every position (a file 100 times too big).
 */
function skinned(name, bones, { unit = 1, armature = {}, ibm = true, scale = 1, mesh = true } = {}) {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene(name);
  const arm = doc.createNode('Armature');
  if (armature.scale) arm.setScale([armature.scale, armature.scale, armature.scale]);
  if (armature.rotation) arm.setRotation(armature.rotation);
  if (armature.translation) arm.setTranslation(armature.translation);
  scene.addChild(arm);
  const k = unit * scale;
  const at = (b) => b.at.map((v) => r6(v * k));
  const byName = new Map(bones.map((b) => [b.name, b]));
  const nodes = new Map();
  for (const b of bones) {
    const node = doc.createNode(b.name);
    const p = at(b);
    const parent = b.parent ? byName.get(b.parent) : undefined;
    const q = parent ? at(parent) : [0, 0, 0];
    node.setTranslation(p.map((v, i) => r6(v - q[i])));
    (parent ? nodes.get(b.parent) : arm).addChild(node);
    nodes.set(b.name, node);
  }
  const skin = doc.createSkin(`${name}-skin`);
  for (const b of bones) skin.addJoint(nodes.get(b.name));
  if (ibm) {
    const m = bones.flatMap((b) => {
      const [x, y, z] = at(b);
      return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, r6(-x), r6(-y), r6(-z), 1];
    });
    skin.setInverseBindMatrices(doc.createAccessor('inverseBindMatrices').setType('MAT4').setArray(new Float32Array(m)).setBuffer(buffer));
  }
  if (mesh) {
    const pos = [];
    const nor = [];
    const idx = [];
    const joints = [];
    const weights = [];
    bones.forEach((b, j) => {
      if (!b.w) return;
      const child = b.boxTo ?? bones.find((c) => c.parent === b.name)?.name;
      const tip = b.tip ?? (child ? byName.get(child).at : b.at);
      // Across the bone `w` wide, along it from the joint to the tip.
      const d = [0, 1, 2].map((i) => Math.abs(tip[i] - b.at[i]));
      const along = d.indexOf(Math.max(...d));
      const half = (i) => (i === along ? 0 : b.w / 2);
      const lo = [0, 1, 2].map((i) => Math.min(b.at[i], tip[i]) - half(i));
      const hi = [0, 1, 2].map((i) => Math.max(b.at[i], tip[i]) + half(i));
      lo[1] = Math.max(lo[1], 0);
      const g = box(lo, hi);
      const base = pos.length / 3;
      const origin = ibm ? [0, 0, 0] : at(b);
      for (let v = 0; v < g.pos.length; v += 3) {
        pos.push(...[0, 1, 2].map((i) => r6(g.pos[v + i] * k - origin[i])));
        joints.push(j, 0, 0, 0);
        weights.push(1, 0, 0, 0);
      }
      nor.push(...g.nor);
      idx.push(...g.idx.map((i) => i + base));
    });
    const acc = (n, type, array) => doc.createAccessor(n).setType(type).setArray(array).setBuffer(buffer);
    const prim = doc
      .createPrimitive()
      .setAttribute('POSITION', acc('position', 'VEC3', new Float32Array(pos)))
      .setAttribute('NORMAL', acc('normal', 'VEC3', new Float32Array(nor)))
      .setAttribute('JOINTS_0', acc('joints', 'VEC4', new Uint16Array(joints)))
      .setAttribute('WEIGHTS_0', acc('weights', 'VEC4', new Float32Array(weights)))
      .setIndices(acc('indices', 'SCALAR', new Uint16Array(idx)))
      .setMaterial(doc.createMaterial('grey').setBaseColorFactor([0.7, 0.7, 0.72, 1]).setRoughnessFactor(0.8));
    const meshNode = doc.createNode(`${name}-mesh`).setMesh(doc.createMesh(name).addPrimitive(prim)).setSkin(skin);
    arm.addChild(meshNode);
  }
  return doc;
}

/** A box mesh with no skin at all. */
function unskinned() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const g = box([-0.2, 0, -0.2], [0.2, 1.7, 0.2]);
  const prim = doc
    .createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(g.pos)).setBuffer(buffer))
    .setIndices(doc.createAccessor().setType('SCALAR').setArray(new Uint16Array(g.idx)).setBuffer(buffer));
  doc.createScene('statue').addChild(doc.createNode('Statue').setMesh(doc.createMesh('statue').addPrimitive(prim)));
  return doc;
}

const io = new NodeIO();

async function glb(doc) {
  return Buffer.from(await io.writeBinary(doc));
}

/** A `.gltf` whose buffer is a base64 data URI (`embed`) or the external file `uri`. */
async function gltfText(doc, { embed, uri }) {
  const { json, resources } = await io.writeJSON(doc, { format: 0 });
  for (const b of json.buffers ?? []) {
    const bytes = resources[b.uri];
    b.uri = embed ? `data:application/octet-stream;base64,${Buffer.from(bytes).toString('base64')}` : uri;
  }
  return Buffer.from(`${JSON.stringify(json, null, 1)}\n`);
}

async function files() {
  const lefts = (bones) => bones.filter((b) => !/(^|[._])R$|_R_|Right/.test(b.name));
  const fixture = (n) => path.join(FIXTURE_DIR, n);
  const zeroShin = blender().map((b) => (b.name === 'shin.L' ? { ...b, at: [0.09, 0.93, 0] } : b));
  const tail = [0, 1, 2, 3, 4].map((k) => ({
    name: k ? `Tail.00${k}` : 'Tail',
    parent: k ? (k > 1 ? `Tail.00${k - 1}` : 'Tail') : undefined,
    at: [0, 0.5, -0.2 * k],
    w: k < 4 ? 0.1 : undefined,
  }));
  return [
    [path.join(SAMPLE_DIR, 'mannequin.glb'), await glb(skinned('mannequin', mixamo(), { unit: 100, armature: { scale: 0.01 } }))],
    [fixture('blender.glb'), await glb(skinned('blender', blender()))],
    [fixture('blender-embedded.gltf'), await gltfText(skinned('blender', blender()), { embed: true })],
    // VRM 0.x faces -z: the armature turned half a turn about y; no inverse bind matrices.
    [fixture('vrm.glb'), await glb(skinned('vrm', vrm(), { ibm: false, armature: { rotation: [0, 1, 0, 0], translation: [0.5, 0, 2] } }))],
    [fixture('no-skin.glb'), await glb(unskinned())],
    [fixture('one-leg.glb'), await glb(skinned('one-leg', blender().filter((b) => !/^(thigh|shin|foot|toe)\.R$/.test(b.name))))],
    [fixture('tail.glb'), await glb(skinned('tail', tail))],
    [fixture('zero-length-shin.glb'), await glb(skinned('zero-length-shin', zeroShin))],
    [fixture('hundred-times.glb'), await glb(skinned('hundred-times', blender(), { scale: 100 }))],
    [fixture('external-buffer.gltf'), await gltfText(skinned('external', lefts(blender())), { uri: 'external-buffer.bin' })],
  ];
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  await main(async () => {
    const check = process.argv.includes('--check');
    for (const [file, want] of await files()) {
      const rel = path.relative(ROOT, file);
      if (check) {
        const have = fs.existsSync(file) ? fs.readFileSync(file) : Buffer.alloc(0);
        if (!have.equals(want)) fail(`${rel} is not what scripts/build-test-skins.mjs writes; run it`);
      } else {
        fs.mkdirSync(path.dirname(file), { recursive: true });
        fs.writeFileSync(file, want);
        log(`${rel}: ${want.length} bytes`);
      }
    }
  });
}
