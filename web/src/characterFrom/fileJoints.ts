/**
 * The joint names a skeleton file holds, for the role pickers' lists: a BVH's ROOT and
 * JOINT names, a glTF's first skin's joints. Only names are read; what they mean is the
 * core's business.
 */
import type { SkeletonKind } from './fromCore';

const GLB_MAGIC = 0x46546c67; // "glTF"
const JSON_CHUNK = 0x4e4f534a; // "JSON"

export function bvhJoints(text: string): string[] {
  return [...text.matchAll(/^\s*(?:ROOT|JOINT)\s+(\S+)/gm)].map((m) => m[1]);
}

/** The glTF JSON of a .glb (its first chunk) or a .gltf text; null when it is neither. */
export function gltfJson(bytes: Uint8Array): Record<string, unknown> | null {
  let text: string;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength >= 20 && view.getUint32(0, true) === GLB_MAGIC) {
    const length = view.getUint32(12, true);
    if (view.getUint32(16, true) !== JSON_CHUNK || 20 + length > bytes.byteLength) return null;
    text = new TextDecoder().decode(bytes.subarray(20, 20 + length));
  } else text = new TextDecoder().decode(bytes);
  try {
    const v = JSON.parse(text) as unknown;
    return v && typeof v === 'object' ? (v as Record<string, unknown>) : null;
  } catch {
    return null;
  }
}

export function gltfJoints(bytes: Uint8Array): string[] {
  const g = gltfJson(bytes);
  const nodes = Array.isArray(g?.nodes) ? (g.nodes as { name?: unknown }[]) : [];
  const skin = Array.isArray(g?.skins) ? (g.skins[0] as { joints?: unknown } | undefined) : undefined;
  const joints = Array.isArray(skin?.joints) ? (skin.joints as unknown[]) : [];
  return joints.map((j, k) => {
    const name = typeof j === 'number' ? nodes[j]?.name : undefined;
    return typeof name === 'string' ? name : `joint ${k}`;
  });
}

export function fileJoints(kind: SkeletonKind, bytes: Uint8Array): string[] {
  return kind === 'bvh' ? bvhJoints(new TextDecoder().decode(bytes)) : gltfJoints(bytes);
}
