/**
 * glTF export with the user's skinned mesh: the file's own scene (mesh, skin, materials) as
 * three.js holds it, and the take as one animation of the driven bones (their local
 * translation and rotation per frame, as the 3D view drives them), written as one .glb by
 * three.js's GLTFExporter.
 */
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import type { SkinRig } from '../viewport/skin/SkinRig';
import type { Clip } from './clip';

export function skinAnimation(rig: SkinRig, clip: Clip, name: string): THREE.AnimationClip {
  const t0 = clip.frames[0]?.time ?? 0;
  const times = clip.frames.map((f) => f.time - t0);
  const pos = rig.bones.map(() => new Float32Array(clip.frames.length * 3));
  const rot = rig.bones.map(() => new Float32Array(clip.frames.length * 4));
  clip.frames.forEach((f, k) => {
    rig.drive(f.poses);
    rig.bones.forEach((b, i) => {
      b.bone.position.toArray(pos[i], k * 3);
      b.bone.quaternion.toArray(rot[i], k * 4);
    });
  });
  const tracks = rig.bones.flatMap((b, i) => [
    new THREE.VectorKeyframeTrack(`${b.bone.uuid}.position`, times, pos[i]),
    new THREE.QuaternionKeyframeTrack(`${b.bone.uuid}.quaternion`, times, rot[i]),
  ]);
  return new THREE.AnimationClip(name, times[times.length - 1] ?? 0, tracks);
}

export async function toSkinGlb(rig: SkinRig, clip: Clip, name = 'simulated'): Promise<ArrayBuffer> {
  const animation = skinAnimation(rig, clip, name);
  const last = clip.frames[clip.frames.length - 1];
  const out = await new GLTFExporter().parseAsync(rig.root, { binary: true, animations: [animation] });
  if (last) rig.drive(last.poses);
  if (!(out instanceof ArrayBuffer)) throw new Error('the glTF exporter did not return a binary file');
  return out;
}
