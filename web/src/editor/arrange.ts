/**
 * Arrange: node positions from elkjs's layered layout, wires left to right. Each box has
 * its sockets as fixed ports (inputs on the left, outputs on the right, in the rows
 * NodeView draws them), so ELK orders the nodes of a column to keep wires from crossing;
 * output nodes share the last column, where a designer looks for what the graph drives.
 * Used by the editor (measured boxes) and by scripts/arrange-graphs.mjs (estimated ones).
 */
import type { ElkNode } from 'elkjs/lib/elk-api';
import type { Catalog } from '../document/catalog';
import { editorOf, NOTE_SIZE, withEditor } from '../document/editorData';
import { parseRef, type GraphDoc } from '../document/types';
import { nodeData } from './flowModel';
import { FRAME_HEAD, FRAME_PAD } from './frameGeometry';
import { estimateNodeSize, socketY, type Box } from './nodeSize';

export type Positions = Map<string, [number, number]>;

const LAYOUT = {
  'elk.algorithm': 'layered',
  'elk.direction': 'RIGHT',
  // one layering for everything, so every output node lands in the one last column
  'elk.separateConnectedComponents': 'false',
  'elk.spacing.nodeNode': '28',
  'elk.layered.spacing.nodeNodeBetweenLayers': '72',
  'elk.layered.spacing.edgeNodeBetweenLayers': '16',
  'elk.layered.nodePlacement.strategy': 'NETWORK_SIMPLEX',
  'elk.layered.considerModelOrder.strategy': 'NODES_AND_EDGES',
  'elk.padding': '[top=40,left=40,bottom=40,right=40]',
  // frames are compound nodes laid out together with everything else (arrangeLayout)
  'elk.hierarchyHandling': 'INCLUDE_CHILDREN',
};

/**
 * Positions (top-left, whole flow units) for every node of `doc`. `boxOf` gives a node's
 * drawn size when known (React Flow's measured boxes); otherwise it is estimated.
 */
export async function arrangePositions(
  catalog: Catalog,
  doc: GraphDoc,
  boxOf: (id: string) => Box | undefined = () => undefined,
): Promise<Positions> {
  return (await arrangeLayout(catalog, doc, boxOf)).nodes;
}

/** Arranged positions of the nodes, and of the notes that are in a frame. */
export interface Layout {
  nodes: Positions;
  notes: Positions;
}

/**
 * The layout of the nodes and frames: each frame is a compound node of ELK holding its
 * members, laid out with the rest in one pass (`hierarchyHandling: INCLUDE_CHILDREN`), so
 * wires run left to right across frames too and no frame overlaps another or a node outside
 * it. Its margins are the editor's (frameGeometry.ts), so the frame drawn around the laid-out
 * members is the box ELK made. Notes inside a frame are laid out with it; free notes stay
 * where the designer put them.
 */
export async function arrangeLayout(
  catalog: Catalog,
  doc: GraphDoc,
  boxOf: (id: string) => Box | undefined = () => undefined,
): Promise<Layout> {
  const ids = new Set(doc.nodes.map((n) => n.id));
  const e = editorOf(doc);
  const collapsed = new Set(e.collapsed);
  const nodeChild = (n: GraphDoc['nodes'][number]): ElkNode => {
    const data = nodeData(catalog, doc, n);
    const shut = collapsed.has(n.id);
    const guess = estimateNodeSize(data, shut);
    const drawn = boxOf(n.id);
    // a drawn box is kept at least as wide as the estimate: that leaves room for the live
    // values an output socket shows once the graph runs (wider than when it was measured)
    const box = drawn ? { width: Math.max(drawn.width, guess.width), height: drawn.height } : guess;
    // sockets an edge names but the catalog does not (an unknown type) still get a port
    const named = (side: 'from' | 'to') => doc.edges.map((e) => parseRef(e[side])).filter((r) => r.node === n.id).map((r) => r.port);
    const ins = unique([...data.ports.inputs.map((p) => p.name), ...named('to')]);
    const outs = unique([...data.ports.outputs.map((p) => p.name), ...named('from')]);
    const port = (side: 'in' | 'out', name: string, i: number) => ({
      id: portId(n.id, side, name),
      x: side === 'in' ? 0 : box.width,
      // a collapsed node's wires all end at its header (NodeView)
      y: shut ? box.height / 2 : Math.min(box.height, socketY(data, side, i)),
      width: 0,
      height: 0,
      layoutOptions: { 'elk.port.side': side === 'in' ? 'WEST' : 'EAST' },
    });
    return {
      id: n.id,
      width: box.width,
      height: box.height,
      ports: [...ins.map((p, i) => port('in', p, i)), ...outs.map((p, i) => port('out', p, i))],
      layoutOptions: {
        'elk.portConstraints': 'FIXED_POS',
        // in a frame, LAST: a LAST_SEPARATE output shares the frame's last layer with the
        // dummies of the wires leaving the frame, and ELK's crossing minimizer (which sorts
        // the frame's ports by that layer's order) throws a ClassCastException when an
        // output lands between two of them
        ...(n.type === 'output' ? { 'elk.layered.layering.layerConstraint': frameOfNode.has(n.id) ? 'LAST' : 'LAST_SEPARATE' } : {}),
      },
    };
  };
  const frameOfNode = new Map<string, string>();
  for (const f of e.frames) for (const id of f.nodes) if (ids.has(id) && !frameOfNode.has(id)) frameOfNode.set(id, f.id);
  const notes = new Map(e.notes.map((n) => [n.id, n]));
  const frameNodes: ElkNode[] = e.frames.map((f) => ({
    id: frameKey(f.id),
    layoutOptions: { 'elk.padding': `[top=${FRAME_HEAD + FRAME_PAD},left=${FRAME_PAD},bottom=${FRAME_PAD},right=${FRAME_PAD}]` },
    children: [
      ...doc.nodes.filter((n) => frameOfNode.get(n.id) === f.id).map(nodeChild),
      ...(f.notes ?? []).filter((id) => notes.has(id)).map((id) => {
        const size = notes.get(id)!.size ?? NOTE_SIZE;
        return { id: noteKey(id), width: size[0], height: size[1] };
      }),
    ],
    edges: [],
  }));
  const byFrame = new Map(frameNodes.map((f) => [f.id, f]));
  const root: ElkNode = {
    id: 'root',
    layoutOptions: LAYOUT,
    children: [...doc.nodes.filter((n) => !frameOfNode.has(n.id)).map(nodeChild), ...frameNodes.filter((f) => f.children!.length)],
    edges: [],
  };
  doc.edges.forEach((edge, i) => {
    const f = parseRef(edge.from);
    const t = parseRef(edge.to);
    if (!ids.has(f.node) || !ids.has(t.node)) return;
    // an edge lives in the innermost box holding both its ends
    const a = frameOfNode.get(f.node);
    const owner = a !== undefined && a === frameOfNode.get(t.node) ? byFrame.get(frameKey(a))! : root;
    owner.edges!.push({ id: `e${i}`, sources: [portId(f.node, 'out', f.port)], targets: [portId(t.node, 'in', t.port)] });
  });
  const { default: ELK } = await import('elkjs/lib/elk.bundled.js');
  const laid = await new ELK().layout(root);
  const out: Layout = { nodes: new Map(), notes: new Map() };
  const place = (c: ElkNode, dx: number, dy: number) => {
    const x = Math.round(dx + (c.x ?? 0));
    const y = Math.round(dy + (c.y ?? 0));
    if (c.id.startsWith(FRAME_KEY)) for (const k of c.children ?? []) place(k, dx + (c.x ?? 0), dy + (c.y ?? 0));
    else if (c.id.startsWith(NOTE_KEY)) out.notes.set(c.id.slice(NOTE_KEY.length), [x, y]);
    else out.nodes.set(c.id, [x, y]);
  };
  for (const c of laid.children ?? []) place(c, 0, 0);
  return out;
}

/** `doc` with only the `position` of each node changed (every other field as it was). */
export function withPositions(doc: GraphDoc, at: Positions): GraphDoc {
  return { ...doc, nodes: doc.nodes.map((n) => (at.has(n.id) ? { ...n, position: at.get(n.id)! } : n)) };
}

/**
 * `doc` laid out: node and framed note positions from `layout`. The reroute points go: they
 * were placed for wires that now run elsewhere (Undo brings them back with the old layout).
 */
export function withLayout(doc: GraphDoc, layout: Layout): GraphDoc {
  const placed = withPositions(doc, layout.nodes);
  const e = editorOf(placed);
  if (!e.notes.some((n) => layout.notes.has(n.id)) && !e.reroutes.length) return placed;
  return withEditor(placed, {
    ...e,
    notes: e.notes.map((n) => (layout.notes.has(n.id) ? { ...n, position: layout.notes.get(n.id)! } : n)),
    reroutes: [],
  });
}

// ids inside ELK's graph: node ids never contain these characters
const FRAME_KEY = 'frame\u0000';
const NOTE_KEY = 'note\u0000';
const frameKey = (id: string) => FRAME_KEY + id;
const noteKey = (id: string) => NOTE_KEY + id;
const portId = (node: string, side: 'in' | 'out', port: string) => `${node}\u0000${side}\u0000${port}`;
const unique = (xs: string[]) => [...new Set(xs)];
