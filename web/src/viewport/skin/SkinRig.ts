/**
 * A user's skinned mesh (a glTF loaded by three.js's GLTFLoader) driven by the simulated
 * bodies: every skin joint rides on the body the core says carries it (drive.ts). The
 * file's own node tree is kept; a driven bone's local matrix is written under its parent's
 * current world, so bones the skin leaves undriven follow their parents as modelled.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { BodyBind, Placement } from '../../characterFrom/fromCore';
import { bindWorld, bodyBindMatrix, boneRide, boneWorld, localUnder, placementMatrix, restMatrix, type BoneRide } from './drive';

export interface RigBody {
  name: string;
  /** Centre at rest (the character file's `center`). */
  center: [number, number, number];
}

/** One skin joint of the rig: its bone and where it rides. */
export interface RigBone {
  bone: THREE.Bone;
  /** The joint's name as the file spells it. */
  name: string;
  ride: BoneRide;
  /** The nearest ancestor that is a skin joint, as an index into `bones`, or -1. */
  parent: number;
  /** Bind-pose world matrix placed in the character's space (P * boneBindWorld), before
   *  its body's fix-up: the file's own bind pose, which exports keep as their rest. */
  placedBind: THREE.Matrix4;
}

/** The file's scene, each node's name as the file spells it in `userData.fileName`
 *  (GLTFLoader makes names safe for animation paths: "mixamorig:Hips" becomes
 *  "mixamorigHips"; the core, the mapping and the BVH export use the file's). */
export async function parseGlb(glb: ArrayBuffer): Promise<THREE.Group> {
  const gltf = await new GLTFLoader().parseAsync(glb, '');
  const nodes = (gltf.parser.json as { nodes?: { name?: string }[] }).nodes ?? [];
  gltf.scene.traverse((o) => {
    const index = gltf.parser.associations.get(o)?.nodes;
    const name = index === undefined ? undefined : nodes[index]?.name;
    if (typeof name === 'string') o.userData.fileName = name;
  });
  return gltf.scene;
}

/** A node's name as its file spells it. */
export const fileName = (o: THREE.Object3D): string => (typeof o.userData.fileName === 'string' ? o.userData.fileName : o.name);

export class SkinRig {
  readonly bones: RigBone[] = [];
  readonly meshes: THREE.SkinnedMesh[] = [];
  private rideOf = new Map<THREE.Object3D, number>();
  private world = new THREE.Matrix4();
  private local = new THREE.Matrix4();

  /** Throws naming the bone or body when the skin and the bodies do not fit together. */
  constructor(
    readonly root: THREE.Object3D,
    placement: Placement,
    boneBodies: { bone: string; body: string }[],
    bodyBind: BodyBind[],
    bodies: RigBody[],
  ) {
    root.updateMatrixWorld(true);
    root.traverse((o) => {
      if ((o as THREE.SkinnedMesh).isSkinnedMesh) this.meshes.push(o as THREE.SkinnedMesh);
    });
    if (!this.meshes.length) throw new Error('the file has no skinned mesh');
    const P = placementMatrix(placement);
    const bodyIndex = new Map(bodies.map((b, i) => [b.name, i]));
    const bodyOfBone = new Map(boneBodies.map((b) => [b.bone, b.body]));
    const fixOf = new Map(bodyBind.map((c) => [c.body, bodyBindMatrix(c)]));
    const seen = new Set<THREE.Bone>();
    for (const mesh of this.meshes) {
      mesh.frustumCulled = false; // its bounds are the bind pose's, not the driven pose's
      mesh.castShadow = true;
      mesh.skeleton.bones.forEach((bone, k) => {
        if (seen.has(bone)) return;
        seen.add(bone);
        const name = fileName(bone);
        const bodyName = bodyOfBone.get(name);
        if (bodyName === undefined) return; // not a joint the core placed: it follows its parent
        const body = bodyIndex.get(bodyName);
        if (body === undefined) throw new Error(`bone "${name}": its body "${bodyName}" is not one of the character's bodies`);
        const fix = fixOf.get(bodyName);
        if (!fix) throw new Error(`body "${bodyName}" (carrying bone "${name}"): the core gave it no rest fix-up (body_bind); make the character again`);
        const bind = bindWorld(mesh.matrixWorld, mesh.bindMatrix, mesh.skeleton.boneInverses[k]);
        this.rideOf.set(bone, this.bones.length);
        this.bones.push({ bone, name, ride: boneRide(body, restMatrix(bodies[body].center), fix, P, bind), parent: -1, placedBind: P.clone().multiply(bind) });
      });
    }
    for (const b of this.bones) {
      for (let up = b.bone.parent; up; up = up.parent) {
        const k = this.rideOf.get(up);
        if (k !== undefined) {
          b.parent = k;
          break;
        }
      }
    }
  }

  /** Puts every bone where its body is now (poses: 7 floats a body). */
  drive(poses: ArrayLike<number>): void {
    const walk = (o: THREE.Object3D) => {
      const k = this.rideOf.get(o);
      const parentWorld = o.parent ? o.parent.matrixWorld : new THREE.Matrix4();
      if (k !== undefined) {
        boneWorld(this.bones[k].ride, poses, this.world);
        localUnder(parentWorld, this.world, this.local).decompose(o.position, o.quaternion, o.scale);
      }
      o.updateMatrix();
      o.matrixWorld.multiplyMatrices(parentWorld, o.matrix);
      o.children.forEach(walk);
    };
    walk(this.root);
  }

  dispose(): void {
    this.root.removeFromParent();
    const textures = new Set<THREE.Texture>();
    this.root.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (!mesh.isMesh) return;
      mesh.geometry.dispose();
      for (const m of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) {
        for (const v of Object.values(m)) if (v instanceof THREE.Texture) textures.add(v);
        m.dispose();
      }
    });
    textures.forEach((t) => t.dispose());
    this.meshes.forEach((m) => m.skeleton.dispose());
  }
}
