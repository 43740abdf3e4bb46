/**
 * The diff of two versions over the graph editor: a read-only canvas of both (the newer
 * graph plus what was removed), outlined green (added), red (removed) and amber (changed),
 * and the changes listed with their old and new values. The editor's own canvas stays
 * as it was underneath; Exit (or Escape) shows it again.
 */
import { Background, BackgroundVariant, Handle, Position, ReactFlow, ReactFlowProvider, type Edge, type Node, type NodeProps } from '@xyflow/react';
import { memo, useEffect, useMemo } from 'react';
import { useStore } from 'zustand';
import { useEditor } from '../document/context';
import { edgeId, parseDoc } from '../document/store';
import type { GraphDoc } from '../document/types';
import { parseRef } from '../document/types';
import { editorOf, FRAME_COLORS } from '../document/editorData';
import { frameRect } from '../editor/frameGeometry';
import { nodeData } from '../editor/flowModel';
import { estimateNodeSize } from '../editor/nodeSize';
import type { NodePorts } from '../document/catalog';
import { diffDocs, showValue, unionView, type DiffStatus, type GraphDiff } from './diff';
import type { HistoryStore } from './historyStore';

interface DiffNodeData extends Record<string, unknown> {
  title: string;
  type: string;
  ports: NodePorts;
  status: DiffStatus;
  changes: number;
}

type DiffFlowNode = Node<DiffNodeData, 'diff'>;
type DiffFrameNode = Node<{ label: string; color: string }, 'diffFrame'>;

const STATUS_TEXT: Record<DiffStatus, string> = { added: '+ added', removed: '− removed', changed: '~ changed', same: '' };

const DiffNode = memo(function DiffNode({ data }: NodeProps<DiffFlowNode>) {
  return (
    <div className={`diff-node ${data.status}`}>
      <div className="diff-node-head">
        <span className="diff-node-title">{data.title}</span>
        {data.status !== 'same' && <span className="diff-node-status">{STATUS_TEXT[data.status]}{data.changes ? ` ${data.changes}` : ''}</span>}
      </div>
      <div className="diff-node-type">{data.type}</div>
      {data.ports.outputs.map((p) => <Handle key={`o-${p.name}`} type="source" position={Position.Right} id={p.name} className="diff-port" />)}
      {data.ports.inputs.map((p) => <Handle key={`i-${p.name}`} type="target" position={Position.Left} id={p.name} className="diff-port" />)}
    </div>
  );
});

/** The newer version's frames, drawn behind the nodes as the editor draws them. */
const DiffFrame = memo(function DiffFrame({ data }: NodeProps<DiffFrameNode>) {
  return (
    <div className="diff-frame" style={{ borderColor: data.color, background: `${data.color}33` }}>
      <div className="diff-frame-title" style={{ background: `${data.color}aa` }}>{data.label}</div>
    </div>
  );
});

const nodeTypes = { diff: DiffNode, diffFrame: DiffFrame };
const EDGE_COLOURS: Record<DiffStatus, string> = { added: '#3fb950', removed: '#f85149', changed: '#d29922', same: '#4a5160' };

function DiffCanvas({ a, b, diff }: { a: GraphDoc; b: GraphDoc; diff: GraphDiff }) {
  const { core } = useEditor();
  const { nodes, edges, focus } = useMemo(() => {
    const u = unionView(a, b, diff);
    const changes = new Map(diff.changed.map((c) => [c.id, c.changes.length]));
    const nodes: DiffFlowNode[] = u.doc.nodes.map((n, i) => {
      const d = nodeData(core.catalog, u.doc, n);
      const status = u.nodes.get(n.id) ?? 'same';
      return {
        id: n.id,
        type: 'diff',
        position: n.position ? { x: n.position[0], y: n.position[1] } : { x: 40 + (i % 4) * 220, y: 40 + Math.floor(i / 4) * 120 },
        className: `diff-${status}`,
        data: { title: d.title, type: n.type, ports: d.ports, status, changes: changes.get(n.id) ?? 0 },
        draggable: false,
        connectable: false,
      };
    });
    const at = new Map(nodes.map((n) => [n.id, n]));
    const frames: DiffFrameNode[] = [];
    editorOf(b).frames.forEach((f, i) => {
      const members = f.nodes.flatMap((id) => {
        const n = at.get(id);
        const def = u.doc.nodes.find((x) => x.id === id);
        if (!n || !def) return [];
        return [{ ...n.position, ...estimateNodeSize(nodeData(core.catalog, u.doc, def)) }];
      });
      const r = frameRect(members);
      if (!r) return;
      frames.push({
        id: `frame:${f.id}`,
        type: 'diffFrame',
        position: { x: r.x, y: r.y },
        style: { width: r.width, height: r.height },
        zIndex: -1,
        data: { label: f.label, color: f.color ?? FRAME_COLORS[i % FRAME_COLORS.length] },
        draggable: false,
        selectable: false,
        connectable: false,
      });
    });
    const edges: Edge[] = u.doc.edges.map((e) => {
      const status = u.edges.get(edgeId(e)) ?? 'same';
      const f = parseRef(e.from);
      const t = parseRef(e.to);
      return {
        id: edgeId(e),
        source: f.node,
        sourceHandle: f.port,
        target: t.node,
        targetHandle: t.port,
        className: `diff-edge-${status}`,
        style: { stroke: EDGE_COLOURS[status], strokeWidth: status === 'same' ? 1 : 2.5, strokeDasharray: status === 'removed' ? '6 4' : undefined },
      };
    });
    // the first view frames what changed (a tall graph fitted whole is too small to read)
    const marked = nodes.filter((n) => n.data.status !== 'same').map((n) => ({ id: n.id }));
    return { nodes: [...frames, ...nodes] as Node[], edges, focus: marked.length ? marked : undefined };
  }, [a, b, diff, core]);
  return (
    <div className="diff-canvas" aria-label="Diff canvas">
      <ReactFlow nodes={nodes} edges={edges} nodeTypes={nodeTypes} fitView fitViewOptions={{ nodes: focus, padding: 0.25, maxZoom: 1.2, minZoom: 0.4 }} nodesDraggable={false} nodesConnectable={false}
        elementsSelectable={false} colorMode="dark" minZoom={0.1} proOptions={{ hideAttribution: true }}>
        <Background variant={BackgroundVariant.Dots} gap={20} size={1} color="#2f343c" />
      </ReactFlow>
    </div>
  );
}

function DiffList({ diff }: { diff: GraphDiff }) {
  const wire = (e: { from: string; to: string }) => `${e.from} → ${e.to}`;
  return (
    <div className="diff-list" role="region" aria-label="Changes">
      <h3>Nodes added ({diff.added.length})</h3>
      <ul>{diff.added.map((n) => <li key={n.id} className="diff-added">{n.id} <span className="muted">{n.type}</span></li>)}</ul>
      <h3>Nodes removed ({diff.removed.length})</h3>
      <ul>{diff.removed.map((n) => <li key={n.id} className="diff-removed">{n.id} <span className="muted">{n.type}</span></li>)}</ul>
      <h3>Nodes changed ({diff.changed.length})</h3>
      <ul>
        {diff.changed.map((c) => (
          <li key={c.id} className="diff-changed" data-node={c.id}>
            {c.id}
            <ul>
              {c.changes.map((x) => (
                <li key={x.path} data-path={x.path}>
                  <span className="diff-path">{x.path}</span> <span className="mono">{showValue(x.before)}</span> → <span className="mono">{showValue(x.after)}</span>
                </li>
              ))}
            </ul>
          </li>
        ))}
      </ul>
      <h3>Wires added ({diff.addedEdges.length})</h3>
      <ul>{diff.addedEdges.map((e) => <li key={wire(e)} className="diff-added mono">{wire(e)}</li>)}</ul>
      <h3>Wires removed ({diff.removedEdges.length})</h3>
      <ul>{diff.removedEdges.map((e) => <li key={wire(e)} className="diff-removed mono">{wire(e)}</li>)}</ul>
      {diff.moved.length > 0 && <p className="muted">Moved only: {diff.moved.join(', ')}</p>}
      {diff.sections.length > 0 && (
        <>
          <h3>Other sections changed ({diff.sections.length})</h3>
          <ul>{diff.sections.map((x) => <li key={x.path}><span className="diff-path">{x.path}</span> <span className="mono">{showValue(x.before)}</span> → <span className="mono">{showValue(x.after)}</span></li>)}</ul>
        </>
      )}
    </div>
  );
}

const clock = (at: number) => new Date(at).toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' });

export function DiffView({ history }: { history: HistoryStore }) {
  const s = useStore(history.state);
  const from = s.diff ? s.versions.find((v) => v.id === s.diff!.from) : undefined;
  const to = s.diff ? s.versions.find((v) => v.id === s.diff!.to) : undefined;
  const docs = useMemo(() => {
    try {
      return from && to ? { a: parseDoc(from.json), b: parseDoc(to.json) } : null;
    } catch {
      return null;
    }
  }, [from, to]);
  const diff = useMemo(() => (docs ? diffDocs(docs.a, docs.b) : null), [docs]);
  useEffect(() => {
    if (!s.diff) return;
    const onKey = (e: KeyboardEvent) => e.key === 'Escape' && history.exitDiff();
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [s.diff, history]);
  if (!s.diff || !from || !to || !docs || !diff) return null;
  const n = diff.added.length + diff.removed.length + diff.changed.length + diff.addedEdges.length + diff.removedEdges.length;
  return (
    <div className="diff-view" role="region" aria-label="Diff view" data-changes={n}>
      <div className="diff-bar">
        <h2 className="diff-title">Diff</h2> {from.label ?? from.graph} {clock(from.at)} → {to.label ?? to.graph} {clock(to.at)}:
        <span className="diff-count added">{diff.added.length} added</span>
        <span className="diff-count removed">{diff.removed.length} removed</span>
        <span className="diff-count changed">{diff.changed.length} changed</span>
        <span className="diff-count">{diff.addedEdges.length} + / {diff.removedEdges.length} − wires</span>
        <span className="spacer" />
        <button type="button" className="ed-btn primary" onClick={() => history.exitDiff()} aria-keyshortcuts="Escape">Exit diff</button>
      </div>
      <div className="diff-body">
        <ReactFlowProvider>
          <DiffCanvas a={docs.a} b={docs.b} diff={diff} />
        </ReactFlowProvider>
        <DiffList diff={diff} />
      </div>
    </div>
  );
}
