/**
 * Arrange: node positions from elkjs's layered layout, wires left to right. Each box has
 * its sockets as fixed ports (inputs on the left, outputs on the right, in the rows
 * NodeView draws them), so ELK orders the nodes of a column to keep wires from crossing;
 * output nodes share the last column, where a designer looks for what the graph drives.
 * Used by the editor (measured boxes) and by scripts/arrange-graphs.mjs (estimated ones).
 */
import type { ElkNode } from 'elkjs/lib/elk-api';
import type { Catalog } from '../document/catalog';
import { parseRef, type GraphDoc } from '../document/types';
import { nodeData } from './flowModel';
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
  const ids = new Set(doc.nodes.map((n) => n.id));
  const children: ElkNode[] = doc.nodes.map((n) => {
    const data = nodeData(catalog, doc, n);
    const guess = estimateNodeSize(data);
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
      y: Math.min(box.height, socketY(data, side, i)),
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
        ...(n.type === 'output' ? { 'elk.layered.layering.layerConstraint': 'LAST_SEPARATE' } : {}),
      },
    };
  });
  const edges = doc.edges
    .map((e, i) => ({ i, f: parseRef(e.from), t: parseRef(e.to) }))
    .filter(({ f, t }) => ids.has(f.node) && ids.has(t.node))
    .map(({ i, f, t }) => ({ id: `e${i}`, sources: [portId(f.node, 'out', f.port)], targets: [portId(t.node, 'in', t.port)] }));
  const { default: ELK } = await import('elkjs/lib/elk.bundled.js');
  const laid = await new ELK().layout({ id: 'root', layoutOptions: LAYOUT, children, edges });
  return new Map((laid.children ?? []).map((c) => [c.id, [Math.round(c.x ?? 0), Math.round(c.y ?? 0)]]));
}

/** `doc` with only the `position` of each node changed (every other field as it was). */
export function withPositions(doc: GraphDoc, at: Positions): GraphDoc {
  return { ...doc, nodes: doc.nodes.map((n) => (at.has(n.id) ? { ...n, position: at.get(n.id)! } : n)) };
}

const portId = (node: string, side: 'in' | 'out', port: string) => `${node}\u0000${side}\u0000${port}`;
const unique = (xs: string[]) => [...new Set(xs)];
