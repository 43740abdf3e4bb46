/**
 * Ctrl+G: the selected nodes become a template of the file (docs/graph-format.md
 * *Templates*) and one instance of it takes their place. Wires that crossed the selection
 * become the template's exposed inputs (one per outside source, forwarding to every inner
 * port it fed) and outputs (one per inner source read outside). The core expands it back
 * into the same nodes (ids `<instance>/<inner>`), so the graph behaves as before. Pure.
 */
import { parseRef, type GraphDoc, type GraphEdge, type GraphNode, type TemplateDef } from './types';

const ID_OK = /^[A-Za-z0-9_-]{1,100}$/;

function fresh(base: string, taken: Set<string>): string {
  let id = base.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 90) || 'port';
  if (!ID_OK.test(id)) id = 'port';
  if (!taken.has(id)) return id;
  for (let i = 2; ; i++) if (!taken.has(`${id}_${i}`)) return `${id}_${i}`;
}

export interface Grouped {
  doc: GraphDoc;
  instance: string;
  template: string;
}

export function groupNodes(doc: GraphDoc, ids: string[], instanceId: string): Grouped | { error: string } {
  const sel = new Set(ids.filter((id) => doc.nodes.some((n) => n.id === id)));
  if (!sel.size) return { error: 'select the nodes to group first' };
  const inside = (ref: string) => sel.has(parseRef(ref).node);
  const nodes = doc.nodes.filter((n) => sel.has(n.id));
  const innerEdges = doc.edges.filter((e) => inside(e.from) && inside(e.to));
  const incoming = doc.edges.filter((e) => !inside(e.from) && inside(e.to));
  const outgoing = doc.edges.filter((e) => inside(e.from) && !inside(e.to));

  const names = new Set<string>();
  const inputs: { name: string; to: string[] }[] = [];
  const inputOf = new Map<string, string>();
  for (const e of incoming) {
    let name = inputOf.get(e.from);
    if (!name) {
      name = fresh(e.to.replace('.', '_'), names);
      names.add(name);
      inputOf.set(e.from, name);
      inputs.push({ name, to: [] });
    }
    inputs.find((i) => i.name === name)!.to.push(e.to);
  }
  const outputs: { name: string; from: string }[] = [];
  const outputOf = new Map<string, string>();
  for (const e of outgoing) {
    if (outputOf.has(e.from)) continue;
    const name = fresh(e.from.replace('.', '_'), names);
    names.add(name);
    outputOf.set(e.from, name);
    outputs.push({ name, from: e.from });
  }

  const templateIds = new Set((doc.templates ?? []).map((t) => t.id));
  const template = fresh('group', templateIds);
  const xs = nodes.map((n) => n.position?.[0] ?? 0);
  const ys = nodes.map((n) => n.position?.[1] ?? 0);
  const at: [number, number] = [Math.round(xs.reduce((a, b) => a + b, 0) / xs.length), Math.round(ys.reduce((a, b) => a + b, 0) / ys.length)];
  const instance: GraphNode = { id: instanceId, type: 'template', params: { template }, position: at };
  const def: TemplateDef = { id: template, inputs, outputs, nodes: structuredClone(nodes), edges: structuredClone(innerEdges) };
  const edges: GraphEdge[] = [
    ...doc.edges.filter((e) => !inside(e.from) && !inside(e.to)),
    ...[...inputOf].map(([from, name]) => ({ from, to: `${instanceId}.${name}` })),
    ...outgoing.map((e) => ({ from: `${instanceId}.${outputOf.get(e.from)}`, to: e.to })),
  ];
  return {
    doc: {
      ...doc,
      nodes: [...doc.nodes.filter((n) => !sel.has(n.id)), instance],
      edges,
      templates: [...(doc.templates ?? []), def],
    },
    instance: instanceId,
    template,
  };
}
