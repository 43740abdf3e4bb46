import { describe, expect, it } from 'vitest';
import { GraphStore, parseDoc } from '../document/store';
import { graphFile, testCore } from '../document/testCore';
import { fitFrames, isFrame, isGraphNode, nodeTitle, toFlowEdges, toFlowNodes } from './flowModel';
import { FRAME_HEAD, FRAME_PAD } from './frameGeometry';

describe('nodeTitle', () => {
  it('shows the label first', () => {
    expect(nodeTitle({ id: 'forward_velocity', type: 'constant', label: 'Desired speed' })).toBe('Desired speed');
  });
  it('shows a name a person gave as the id', () => {
    expect(nodeTitle({ id: 'forward_velocity', type: 'constant' })).toBe('forward_velocity');
  });
  it("shows the type for the editor's own ids", () => {
    expect(nodeTitle({ id: 'spline', type: 'spline' })).toBe('spline');
    expect(nodeTitle({ id: 'spline_12', type: 'spline' })).toBe('spline');
    expect(nodeTitle({ id: 'spline_x', type: 'spline' })).toBe('spline_x');
  });
  it('names a template instance by its template', () => {
    expect(nodeTitle({ id: 'leg_2', type: 'template', params: { template: 'leg' } })).toBe('leg');
  });
});

describe('frames, collapse and reroutes in the view', () => {
  const catalog = () => testCore().catalog;
  const stand = () => parseDoc(graphFile('stand'));
  const framed = (collapsed: boolean) => {
    const s = new GraphStore(stand());
    s.frameSelection(['knee_bend', 'knees']);
    if (collapsed) s.toggleCollapsed([], ['frame']);
    s.addReroute({ from: 'hip_bend.out', to: 'hips.in' }, 0, [200, 170]);
    return s.getDoc();
  };

  it('draws a frame around its members, under them', () => {
    const nodes = toFlowNodes(catalog(), framed(false), new Map(), new Map(), null);
    const f = nodes.find(isFrame)!;
    expect(f.id).toBe('frame:frame');
    expect(f.zIndex).toBe(-1);
    for (const id of ['knee_bend', 'knees']) {
      const n = nodes.find((x) => x.id === id)!;
      expect(n.position.x).toBeGreaterThanOrEqual(f.position.x + FRAME_PAD);
      expect(n.position.y).toBeGreaterThanOrEqual(f.position.y + FRAME_PAD + FRAME_HEAD);
      expect(n.position.x).toBeLessThan(f.position.x + f.width!);
    }
    expect(nodes.find((x) => x.id === 'hips')!.position.y).toBeGreaterThan(f.position.y + f.height!);
  });

  it('a member dragged on its own does not stretch its frame', () => {
    const nodes = toFlowNodes(catalog(), framed(false), new Map(), new Map(), null);
    const f = nodes.find(isFrame)!;
    const moved = nodes.map((n) => (n.id === 'knees' ? { ...n, position: { x: 2000, y: 2000 }, dragging: true } : n));
    const fitted = fitFrames(catalog(), framed(false), moved).find(isFrame)!;
    expect(fitted.width).toBeLessThan(f.width!); // only knee_bend is in it now
    const dropped = fitFrames(catalog(), framed(false), moved.map((n) => ({ ...n, dragging: false }))).find(isFrame)!;
    expect(dropped.width).toBeGreaterThan(1500);
  });

  it('a collapsed frame hides its members and takes the wires that cross it on its title row', () => {
    const doc = framed(true);
    const nodes = toFlowNodes(catalog(), doc, new Map(), new Map(), null);
    expect(nodes.find((x) => x.id === 'knees')!.hidden).toBe(true);
    expect(nodes.find(isFrame)!.height).toBe(FRAME_HEAD);
    const doc2 = { ...doc, edges: [...doc.edges, { from: 'knee_bend.out', to: 'hips.in' }] };
    const edges = toFlowEdges(catalog(), doc2, new Map());
    const inner = edges.find((e) => e.id === 'knee_bend.out->knees.in')!;
    expect(inner.hidden).toBe(true);
    const out = edges.find((e) => e.id === 'knee_bend.out->hips.in')!;
    expect([out.source, out.sourceHandle, out.target, out.targetHandle, out.hidden]).toEqual(['frame:frame', 'out', 'hips', 'in', false]);
    expect(edges.find((e) => e.id === 'hip_bend.out->hips.in')!.data!.points).toEqual([[200, 170]]);
  });

  it('a collapsed node is drawn as its header', () => {
    const s = new GraphStore(stand());
    s.toggleCollapsed(['knees']);
    const n = toFlowNodes(catalog(), s.getDoc(), new Map(), new Map(), null).find((x) => x.id === 'knees')!;
    expect(isGraphNode(n) && n.data.collapsed).toBe(true);
  });
});
