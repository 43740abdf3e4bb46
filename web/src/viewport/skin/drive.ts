/**
 * The skin's bones driven by the simulated bodies (pure math, no scene): each bone rides
 * rigidly on the body that carries it (`bone_bodies`, from the core), so
 *
 *   boneWorld(now) = bodyWorld(now) * bodyWorld(rest)^-1 * C * P * boneBindWorld
 *
 * with P the core's `placement` (the file's world space to the character's), C the core's
 * `body_bind` of the body (its placed segment onto its rest box: a T-pose's arm turned down)
 * and boneBindWorld the bone's world matrix in the bind pose (the mesh as it was skinned).
 * At rest boneWorld = C * P * boneBindWorld: the mesh takes the boxes' pose.
 */
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { BodyBind, Placement } from '../../characterFrom/fromCore';
import { POSE_STRIDE } from '../../sim/poses';

/** P as a matrix: rotation * (scale * p) + translation. */
export function placementMatrix(p: Placement): Matrix4 {
  return new Matrix4().compose(new Vector3(...p.translation), new Quaternion(...p.rotation).normalize(), new Vector3(p.scale, p.scale, p.scale));
}

/** C as a matrix: T(to) * R(rotation) * T(-from). */
export function bodyBindMatrix(c: BodyBind): Matrix4 {
  const r = new Matrix4().makeRotationFromQuaternion(new Quaternion(...c.rotation).normalize());
  return new Matrix4().makeTranslation(c.to[0], c.to[1], c.to[2]).multiply(r).multiply(new Matrix4().makeTranslation(-c.from[0], -c.from[1], -c.from[2]));
}

/** A bone's bind-pose world matrix, in the file's world space as the core reads it (the
 *  skinned mesh node's world times the inverse of the joint's inverse bind matrix, glTF 2.0
 *  spec 3.7.3): meshWorld * (boneInverse * bindMatrix)^-1. three.js draws a vertex at
 *  boneWorld * boneInverse * bindMatrix * v (attached bind mode: the mesh's own world
 *  cancels), so with every bone there the mesh is drawn at meshWorld * v, in the same space
 *  as the joints. GLTFLoader binds with the identity: meshWorld * inverse(boneInverse). */
export function bindWorld(meshWorld: Matrix4, bindMatrix: Matrix4, boneInverse: Matrix4): Matrix4 {
  return meshWorld.clone().multiply(boneInverse.clone().multiply(bindMatrix).invert());
}

/** A body's world matrix from the pose buffer (7 floats a body), unscaled. */
export function bodyMatrix(poses: ArrayLike<number>, body: number, out = new Matrix4()): Matrix4 {
  const o = body * POSE_STRIDE;
  const q = new Quaternion(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]).normalize();
  return out.compose(new Vector3(poses[o], poses[o + 1], poses[o + 2]), q, new Vector3(1, 1, 1));
}

/** A body at rest: its centre, unrotated (character files rest unrotated). */
export function restMatrix(center: [number, number, number]): Matrix4 {
  return new Matrix4().makeTranslation(center[0], center[1], center[2]);
}

/** What a bone needs each frame: its body and bodyWorld(rest)^-1 * C * P * boneBindWorld. */
export interface BoneRide {
  body: number;
  offset: Matrix4;
}

export function boneRide(body: number, bodyRest: Matrix4, bodyBind: Matrix4, placement: Matrix4, boneBind: Matrix4): BoneRide {
  return { body, offset: bodyRest.clone().invert().multiply(bodyBind).multiply(placement).multiply(boneBind) };
}

/** The bone's world matrix for the bodies' poses now. */
export function boneWorld(ride: BoneRide, poses: ArrayLike<number>, out = new Matrix4()): Matrix4 {
  return bodyMatrix(poses, ride.body, out).multiply(ride.offset);
}

/** The local matrix that puts a bone at `world` under a parent at `parentWorld`. */
export function localUnder(parentWorld: Matrix4, world: Matrix4, out = new Matrix4()): Matrix4 {
  return out.copy(parentWorld).invert().multiply(world);
}
