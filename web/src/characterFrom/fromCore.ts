/**
 * A character from a skeleton file, made by the core (`character_from_bvh`,
 * `character_from_gltf`; docs/character-format.md, "From a skeleton"): the editor passes
 * the file and the options and shows what comes back; the rule is the core's.
 */

import type { BodyBind, CharacterFromSummary, Placement } from '../document/coreTypes';

export type SkeletonKind = 'bvh' | 'gltf';

/** What the file's extension says it is: a BVH skeleton, a glTF (.glb or .gltf), or not a skeleton. */
export function skeletonKind(fileName: string): SkeletonKind | null {
  const ext = /\.([^.]+)$/.exec(fileName)?.[1]?.toLowerCase();
  if (ext === 'bvh') return 'bvh';
  if (ext === 'glb' || ext === 'gltf') return 'gltf';
  return null;
}

/** The name-found roles a user may re-assign (`options.roles`). */
export const ROLES = ['left_foot', 'right_foot', 'left_hand', 'right_hand', 'head'] as const;
export type Role = (typeof ROLES)[number];

export interface FromOptions {
  height?: number;
  mass?: number;
  name?: string;
  roles?: Partial<Record<Role, string>>;
}

/** The core's summary (generated from the Rust types): `placement` maps a point p of the
 *  file's world space to `rotation * (scale * p) + translation` in the character's;
 *  `bone_bodies` names the body that carries every joint of the file; `body_bind` moves a
 *  placed bone onto its body's rest pose. */
export type FromSummary = CharacterFromSummary;
export type { BodyBind, Placement };

export interface Made {
  /** The `mnet-character/1` object to embed in the document. */
  character: Record<string, unknown>;
  summary: FromSummary;
}

/** The wasm functions this calls. */
export interface FromFns {
  character_from_bvh(text: string, options: string): string;
  character_from_gltf(bytes: Uint8Array, options: string): string;
  skeleton_joints(bytes: Uint8Array, gltf: boolean): string;
}

export function fromFns(wasm: FromFns): FromFns {
  return { character_from_bvh: wasm.character_from_bvh, character_from_gltf: wasm.character_from_gltf, skeleton_joints: wasm.skeleton_joints };
}

const errorText = (err: unknown) => (err instanceof Error ? err.message : typeof err === 'string' ? err : String(err));

/** The file's joint names as the core reads them (the names `roles` takes), for the role
 *  pickers; none when the core cannot read the file (its error is shown anyway). */
export function skeletonJoints(fns: FromFns, kind: SkeletonKind, bytes: Uint8Array): string[] {
  try {
    const names = JSON.parse(fns.skeleton_joints(bytes, kind === 'gltf')) as unknown;
    return Array.isArray(names) ? names.filter((n): n is string => typeof n === 'string') : [];
  } catch {
    return [];
  }
}

/** The core's character of the file, or its error verbatim. */
export function characterFrom(fns: FromFns, kind: SkeletonKind, bytes: Uint8Array, options: FromOptions): Made | { error: string } {
  const opts = JSON.stringify(options);
  let answer: string;
  try {
    if (kind === 'bvh') answer = fns.character_from_bvh(new TextDecoder().decode(bytes), opts);
    else answer = fns.character_from_gltf(bytes, opts);
  } catch (err) {
    return { error: errorText(err) };
  }
  try {
    const v = JSON.parse(answer) as Partial<Made>;
    if (!v.character || !v.summary) return { error: "the core's answer has no character" };
    return { character: v.character, summary: v.summary };
  } catch (err) {
    return { error: `the core's answer could not be read: ${errorText(err)}` };
  }
}

/** The mapped file joint of each role, as the core reports it (its `to` names the place). */
const ROLE_PLACES: Record<Role, string[]> = {
  left_foot: ['left_foot', 'left_ankle'],
  right_foot: ['right_foot', 'right_ankle'],
  left_hand: ['left_hand', 'left_wrist (forearm)', 'left_wrist'],
  right_hand: ['right_hand', 'right_wrist (forearm)', 'right_wrist'],
  head: ['head'],
};

export function roleJoint(summary: FromSummary, role: Role): string | undefined {
  return summary.joints_mapped.find((m) => ROLE_PLACES[role].includes(m.to))?.bvh;
}

export function roleOfPlace(to: string): Role | undefined {
  return ROLES.find((r) => ROLE_PLACES[r].includes(to));
}
