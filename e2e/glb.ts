/** A small reader of binary glTF (.glb) for the export tests: the JSON, and the float data
 *  of an accessor (an independent check of what three.js's exporter wrote). */
export interface Glb {
  json: {
    nodes: { name?: string }[];
    animations: { channels: { sampler: number; target: { node: number; path: string } }[]; samplers: { input: number; output: number }[] }[];
    accessors: { bufferView: number; byteOffset?: number; count: number; type: string; componentType: number }[];
    bufferViews: { byteOffset?: number; byteLength: number; byteStride?: number }[];
  };
  bin: Buffer<ArrayBufferLike>;
}

export function readGlb(buf: Buffer): Glb {
  if (buf.readUInt32LE(0) !== 0x46546c67) throw new Error('not a .glb (no glTF magic)');
  let o = 12;
  let json: Glb['json'] | null = null;
  let bin: Buffer<ArrayBufferLike> = Buffer.alloc(0);
  while (o < buf.length) {
    const len = buf.readUInt32LE(o);
    const type = buf.readUInt32LE(o + 4);
    const chunk = buf.subarray(o + 8, o + 8 + len);
    if (type === 0x4e4f534a) json = JSON.parse(chunk.toString('utf8'));
    else if (type === 0x004e4942) bin = chunk;
    o += 8 + len;
  }
  if (!json) throw new Error('a .glb without a JSON chunk');
  return { json, bin };
}

const SIZE: Record<string, number> = { SCALAR: 1, VEC3: 3, VEC4: 4 };

export function accessorFloats(g: Glb, index: number): number[] {
  const a = g.json.accessors[index];
  if (a.componentType !== 5126) throw new Error(`accessor ${index} is not float`);
  const v = g.json.bufferViews[a.bufferView];
  const n = SIZE[a.type];
  const stride = v.byteStride ?? n * 4;
  const start = (v.byteOffset ?? 0) + (a.byteOffset ?? 0);
  const out: number[] = [];
  for (let i = 0; i < a.count; i++) for (let k = 0; k < n; k++) out.push(g.bin.readFloatLE(start + i * stride + k * 4));
  return out;
}

/** The keyframes of a node's translation or rotation in the first animation. */
export function track(g: Glb, node: string, path: 'translation' | 'rotation'): { times: number[]; values: number[] } {
  const n = g.json.nodes.findIndex((x) => x.name === node);
  const anim = g.json.animations[0];
  const ch = anim.channels.find((c) => c.target.node === n && c.target.path === path);
  if (!ch) throw new Error(`no ${path} track for node "${node}"`);
  const s = anim.samplers[ch.sampler];
  return { times: accessorFloats(g, s.input), values: accessorFloats(g, s.output) };
}
