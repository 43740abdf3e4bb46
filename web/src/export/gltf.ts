/**
 * glTF export of a recorded clip: the character's boxes as meshes (one node per body,
 * named after it, coloured by side) and one animation moving each node through the
 * recorded world poses (translation and rotation keys per frame, metres, y up, facing +z),
 * written as one binary .glb by three.js's GLTFExporter.
 */
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { SIDE_COLORS } from '../viewport/CharacterView';
import type { Clip } from './clip';

export function clipScene(clip: Clip, name = 'simulated'): { scene: THREE.Scene; animation: THREE.AnimationClip } {
  const scene = new THREE.Scene();
  const root = new THREE.Group();
  root.name = clip.character.name || 'character';
  scene.add(root);
  const t0 = clip.frames[0]?.time ?? 0;
  const times = clip.frames.map((f) => f.time - t0);
  const tracks: THREE.KeyframeTrack[] = [];
  clip.character.bodies.forEach((b, i) => {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(...b.size), new THREE.MeshStandardMaterial({ color: SIDE_COLORS[b.side] ?? SIDE_COLORS.center }));
    mesh.name = b.name;
    const p = clip.frames[0]?.poses;
    if (p) {
      mesh.position.set(p[i * 7], p[i * 7 + 1], p[i * 7 + 2]);
      mesh.quaternion.set(p[i * 7 + 3], p[i * 7 + 4], p[i * 7 + 5], p[i * 7 + 6]);
    }
    root.add(mesh);
    const pos = new Float32Array(clip.frames.length * 3);
    const rot = new Float32Array(clip.frames.length * 4);
    clip.frames.forEach((f, k) => {
      pos.set(f.poses.subarray(i * 7, i * 7 + 3), k * 3);
      rot.set(f.poses.subarray(i * 7 + 3, i * 7 + 7), k * 4);
    });
    tracks.push(new THREE.VectorKeyframeTrack(`${b.name}.position`, times, pos), new THREE.QuaternionKeyframeTrack(`${b.name}.quaternion`, times, rot));
  });
  return { scene, animation: new THREE.AnimationClip(name, times[times.length - 1] ?? 0, tracks) };
}

export async function toGlb(clip: Clip, name?: string): Promise<ArrayBuffer> {
  const { scene, animation } = clipScene(clip, name);
  const out = await new GLTFExporter().parseAsync(scene, { binary: true, animations: [animation] });
  if (!(out instanceof ArrayBuffer)) throw new Error('the glTF exporter did not return a binary file');
  return out;
}
