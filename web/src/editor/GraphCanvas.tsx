/** The React Flow view of the document: every gesture becomes a store edit. */
import {
  applyEdgeChanges,
  applyNodeChanges,
  Background,
  BackgroundVariant,
  Controls,
  MiniMap,
  ControlButton,
  ReactFlow,
  useNodesInitialized,
  useReactFlow,
  useStoreApi,
  type Connection,
  type Edge,
  type EdgeChange,
  type FinalConnectionState,
  type IsValidConnection,
  type NodeChange,
  SelectionMode,
} from '@xyflow/react';
import { useCallback, useEffect, useMemo, useRef, useState, type KeyboardEvent, type MouseEvent as ReactMouseEvent } from 'react';
import { portsOf } from '../document/catalog';
import { ConnectionHint } from './ConnectionHint';
import { useEditor } from '../document/context';
import { problemsByNode } from '../document/core';
import {
  fitFrames,
  FRAME_ID,
  isFrame,
  isGraphNode,
  isNote,
  NOTE_ID,
  toFlowEdges,
  toFlowNodes,
  type FlowNode,
  type WireData,
} from './flowModel';
import { FrameView } from './FrameView';
import { firstViewCorner } from './firstView';
import { NoteView } from './NoteView';
import { WireEdge } from './WireEdge';
import { useFrameDrag } from './useFrameDrag';
import './frames.css';
import { useDoc, useSession } from '../document/hooks';
import { editorActionFor, type EditorAction } from '../ui/editorKeys';
import { NodeView } from './NodeView';
import { Palette, type PaletteFilter, type PaletteItem } from './Palette';
import { PortMenu, type PortMenuState } from './PortMenu';
import { checkConnection, compatiblePort } from './rules';
import { unplaced, useArrange } from './useArrange';
import { FindBox } from './FindBox';
import type { PortRef, PortType } from '../document/types';

const minimapColor = (n: FlowNode): string =>
  isFrame(n) ? n.data.color : isNote(n) ? '#6b6440' : n.data.problems.length ? '#ff5d5d' : '#4a5160';

const FrameIcon = () => (
  <svg viewBox="0 0 16 16" aria-hidden="true"><rect x="1.5" y="1.5" width="13" height="13" rx="2" fill="none" stroke="currentColor" strokeWidth="1.5" /><rect x="1.5" y="1.5" width="13" height="4" rx="1.5" /></svg>
);
const NoteIcon = () => (
  <svg viewBox="0 0 16 16" aria-hidden="true"><path d="M2 2h12v8l-4 4H2z" fill="none" stroke="currentColor" strokeWidth="1.5" /><path d="M4.5 5.5h7M4.5 8.5h5" stroke="currentColor" strokeWidth="1.2" /></svg>
);

const nodeTypes = { mnet: NodeView, frame: FrameView, note: NoteView };
const edgeTypes = { wire: WireEdge };

interface PaletteState {
  client: { x: number; y: number };
  filter: PaletteFilter | null;
  /** The socket a dropped wire came from. */
  wire: { ref: PortRef; side: 'source' | 'target'; type: PortType } | null;
}

export function GraphCanvas({ onSelection }: { onSelection: (ids: string[]) => void }) {
  const { store, core, session } = useEditor();
  const catalog = core.catalog;
  const doc = useDoc(store);
  const { report } = useSession(useEditor().session);
  const rf = useReactFlow<FlowNode, Edge<WireData>>();
  const wrapper = useRef<HTMLDivElement>(null);
  const pointer = useRef<{ x: number; y: number } | null>(null);
  const selectNext = useRef<Set<string> | null>(null);
  const problems = useMemo(() => problemsByNode(report).byNode, [report]);
  const [nodes, setNodes] = useState<FlowNode[]>(() => toFlowNodes(catalog, doc, problems, new Map(), null));
  const [edges, setEdges] = useState<Edge<WireData>[]>(() => toFlowEdges(catalog, doc, new Map()));
  const [palette, setPalette] = useState<PaletteState | null>(null);
  const [portMenu, setPortMenu] = useState<PortMenuState | null>(null);
  const closePortMenu = useCallback(() => setPortMenu(null), []);
  const [finding, setFinding] = useState(false);
  const initialized = useNodesInitialized();
  const fitted = useRef(false);
  const arrange = useArrange();

  // First view: fit the graph, but never so small that the labels cannot be read; a tall
  // graph then shows its top-left part, or the content nearest it (F fits everything).
  const firstView = useCallback(() => {
    if (!wrapper.current) return;
    const b = rf.getNodesBounds(rf.getNodes().filter((n) => !n.hidden));
    const { width, height } = wrapper.current.getBoundingClientRect();
    const pad = 24;
    const zoom = Math.min(1, (width - 2 * pad) / b.width, (height - 2 * pad) / b.height);
    if (zoom >= 0.6) void rf.fitView({ padding: 0.15 });
    else {
      const z = Math.max(0.6, Math.min(1, (width - 2 * pad) / b.width));
      const read = rf.getNodes().filter((n) => !n.hidden && (!isFrame(n) || n.data.frame.collapsed));
      const view = { width: (width - 2 * pad) / z, height: (height - 2 * pad) / z };
      const c = firstViewCorner(b, view, read.map((n) => rf.getNodesBounds([n])));
      void rf.setViewport({ x: pad - c.x * z, y: pad - c.y * z, zoom: z });
    }
  }, [rf]);
  useEffect(() => {
    if (!initialized || fitted.current) return;
    fitted.current = true;
    firstView();
  }, [initialized, firstView]);
  // another graph opened (gallery, file, link): its first view, once its nodes are measured
  useEffect(
    () =>
      store.subscribe((origin) => {
        if (origin !== 'open') return;
        let frames = 0;
        const wait = () => {
          const want = new Set(store.getDoc().nodes.map((n) => n.id));
          const have = rf.getNodes().filter(isGraphNode);
          // the members of a collapsed frame are never drawn, so never measured
          const ready = have.length === want.size && have.every((n) => want.has(n.id) && (n.hidden || n.measured?.width));
          if (!ready && ++frames <= 30) requestAnimationFrame(wait);
          // a file without positions is arranged first (that opens it again, then fits)
          else if (unplaced(store.getDoc())) void arrange('open');
          else firstView();
        };
        requestAnimationFrame(wait);
      }),
    [store, rf, firstView, arrange],
  );

  useEffect(() => {
    const select = selectNext.current;
    selectNext.current = null;
    setNodes((prev) => toFlowNodes(catalog, doc, problems, new Map(prev.map((n) => [n.id, n])), select));
    setEdges((prev) => toFlowEdges(catalog, doc, new Map(prev.map((e) => [e.id, e]))));
  }, [catalog, doc, problems]);

  useEffect(() => {
    onSelection(nodes.filter((n) => n.selected).map((n) => n.id));
  }, [nodes, onSelection]);

  // frames follow their members as they move and as their boxes are measured. A selection
  // box takes the nodes inside a frame, never the frame (its title row selects it): dragging
  // or deleting what was boxed then leaves the frame and its other members alone
  const flowStore = useStoreApi<FlowNode, Edge<WireData>>();
  const onNodesChange = useCallback(
    (changes: NodeChange<FlowNode>[]) => {
      const boxing = !!flowStore.getState().userSelectionRect;
      const kept = changes.filter((c) => c.type !== 'remove' && !(boxing && c.type === 'select' && c.selected && c.id.startsWith(FRAME_ID)));
      setNodes((nds) => fitFrames(catalog, store.getDoc(), applyNodeChanges(kept, nds)));
    },
    [catalog, store, flowStore],
  );
  const onEdgesChange = useCallback(
    (changes: EdgeChange<Edge<WireData>>[]) => setEdges((eds) => applyEdgeChanges(changes.filter((c) => c.type !== 'remove'), eds)),
    [],
  );
  const drag = useFrameDrag(setNodes);

  const inputPort = useCallback(
    (ref: PortRef) => {
      const d = store.getDoc();
      const n = d.nodes.find((x) => x.id === ref.node);
      return n ? portsOf(catalog, d, n).inputs.find((p) => p.name === ref.port) ?? null : null;
    },
    [catalog, store],
  );

  const isValidConnection: IsValidConnection = useCallback(
    (c) =>
      !!c.sourceHandle &&
      !!c.targetHandle &&
      checkConnection(core, store.getDoc(), { node: c.source, port: c.sourceHandle }, { node: c.target, port: c.targetHandle }).ok,
    [core, store],
  );

  const onConnect = useCallback(
    (c: Connection) => {
      if (!c.sourceHandle || !c.targetHandle) return;
      const to = { node: c.target, port: c.targetHandle };
      store.connect({ node: c.source, port: c.sourceHandle }, to, !inputPort(to)?.multiple);
    },
    [store, inputPort],
  );

  const onConnectEnd = useCallback(
    (event: MouseEvent | TouchEvent, state: FinalConnectionState) => {
      if (state.isValid || state.toHandle || !state.fromHandle) return;
      const target = event.target as Element | null;
      // dropped on empty canvas (not on a node, not outside the editor)
      if (!target || !wrapper.current?.contains(target) || target.closest('.react-flow__node, .react-flow__minimap, .react-flow__controls')) return;
      const pt = 'changedTouches' in event ? event.changedTouches[0] : event;
      const ref = { node: state.fromHandle.nodeId, port: state.fromHandle.id ?? '' };
      const d = store.getDoc();
      const n = d.nodes.find((x) => x.id === ref.node);
      if (!n) return;
      const side = state.fromHandle.type;
      const ports = portsOf(catalog, d, n)[side === 'source' ? 'outputs' : 'inputs'];
      const type = ports.find((p) => p.name === ref.port)?.type ?? 'any';
      setPalette({
        client: { x: pt.clientX, y: pt.clientY },
        filter: { type, side: side === 'source' ? 'inputs' : 'outputs' },
        wire: { ref, side, type },
      });
    },
    [catalog, store],
  );

  const pick = (item: PaletteItem) => {
    const p = palette;
    setPalette(null);
    wrapper.current?.focus();
    if (!p) return;
    const f = rf.screenToFlowPosition(p.client);
    const pos: [number, number] = [f.x, f.y - 20];
    const type = item.template ? 'template' : item.name;
    const params = item.template ? { template: item.template } : undefined;
    const id = store.uniqueId(item.template ?? type);
    if (p.wire) {
      const newSide = p.wire.side === 'source' ? 'inputs' : 'outputs';
      const port = compatiblePort(catalog, item[newSide], p.wire.type, newSide);
      if (port) {
        const mine = { node: id, port: port.name };
        const [from, to] = p.wire.side === 'source' ? [p.wire.ref, mine] : [mine, p.wire.ref];
        const single = p.wire.side === 'source' ? !port.multiple : !inputPort(p.wire.ref)?.multiple;
        selectNext.current = new Set([id]);
        store.addConnected(type, newSide === 'inputs' ? pos : [pos[0] - 180, pos[1]], { from, to, single }, id, params);
        return;
      }
    }
    selectNext.current = new Set([id]);
    if (item.template) store.addInstance(item.template, pos);
    else store.addNode(type, pos);
  };

  // Find's jump: the node centred (at a zoom its title can be read) and the only one selected
  const jumpTo = (id: string) => {
    setFinding(false);
    wrapper.current?.focus({ preventScroll: true });
    const n = rf.getNode(id);
    if (!n) return;
    setNodes((nds) => nds.map((x) => (x.selected === (x.id === id) ? x : { ...x, selected: x.id === id })));
    const w = n.measured?.width ?? 168;
    const h = n.measured?.height ?? 60;
    void rf.setCenter(n.position.x + w / 2, n.position.y + h / 2, { zoom: Math.max(rf.getZoom(), 1), duration: 250 });
  };
  const closeFind = useCallback((refocus: boolean) => {
    setFinding(false);
    if (refocus) wrapper.current?.focus({ preventScroll: true });
  }, []);

  // the selection by kind: graph nodes, frames and notes (their own ids, not the view's)
  const selectedIds = () => rf.getNodes().filter((n) => n.selected && isGraphNode(n)).map((n) => n.id);
  const selectedFrames = () => rf.getNodes().filter((n) => n.selected && isFrame(n)).map((n) => n.id.slice(FRAME_ID.length));
  const selectedNotes = () => rf.getNodes().filter((n) => n.selected && isNote(n)).map((n) => n.id.slice(NOTE_ID.length));
  // the Note button: a note in the middle of the view (the pointer is on the button)
  const addNote = () => {
    const box = wrapper.current!.getBoundingClientRect();
    const at = rf.screenToFlowPosition({ x: box.left + box.width / 2 - 120, y: box.top + box.height / 2 - 60 });
    const id = store.addNote([at.x, at.y]);
    selectNext.current = new Set([NOTE_ID + id]);
  };
  const frameSelection = () => {
    const id = store.frameSelection(selectedIds(), selectedNotes());
    if (id) selectNext.current = new Set([FRAME_ID + id]);
    else session.notify({ kind: 'info', text: 'Nothing to frame: select the nodes (and notes) to put in a frame first.' });
  };

  const run = (a: EditorAction) => {
    switch (a) {
      case 'delete':
        store.remove(selectedIds(), rf.getEdges().filter((e) => e.selected).map((e) => e.id), { frames: selectedFrames(), notes: selectedNotes() });
        return;
      case 'frame':
        frameSelection();
        return;
      case 'unframe': {
        const none = (ids: string[]) => new Map(ids.map((id) => [id, null]));
        store.place({ frames: { nodes: none(selectedIds()), notes: none(selectedNotes()) } });
        return;
      }
      case 'collapse':
        store.toggleCollapsed(selectedIds(), selectedFrames());
        return;
      case 'fit':
        void rf.fitView({ padding: 0.15, duration: 200 });
        return;
      case 'palette': {
        const box = wrapper.current!.getBoundingClientRect();
        setPalette({ client: pointer.current ?? { x: box.left + box.width / 2, y: box.top + box.height / 3 }, filter: null, wire: null });
        return;
      }
      case 'undo':
        store.undo();
        return;
      case 'redo':
        store.redo();
        return;
      case 'copy':
        store.copy(selectedIds());
        return;
      case 'paste':
      case 'duplicate': {
        const ids = a === 'paste' ? store.paste() : store.duplicate(selectedIds());
        if (ids.length) selectNext.current = new Set(ids);
        return;
      }
      case 'select-all':
        setNodes((nds) => nds.map((n) => (n.hidden ? n : { ...n, selected: true })));
        return;
      case 'arrange':
        void arrange();
        return;
      case 'find':
        setFinding(true);
        return;
      case 'group': {
        const r = store.group(selectedIds());
        if ('error' in r) session.notify({ kind: 'info', text: `Nothing to group: ${r.error}.` });
        else {
          selectNext.current = new Set([r.instance]);
          session.notify({ kind: 'info', text: `Grouped into template instance "${r.instance}"; the palette (Shift+A) adds more instances of it.` });
        }
        return;
      }
    }
  };

  const onKeyDown = (e: KeyboardEvent) => {
    if (palette) return;
    const a = editorActionFor(e.nativeEvent);
    if (!a) return;
    e.preventDefault();
    e.stopPropagation(); // the app's global shortcuts (Backspace = reset) stay out of the canvas
    // the action may remove the focused node: the canvas takes the focus first, so the
    // next key still applies here
    wrapper.current?.focus({ preventScroll: true });
    run(a);
  };

  // right-click on a socket: its menu (scope); elsewhere the browser's
  const onContextMenu = (e: ReactMouseEvent) => {
    const handle = (e.target as Element).closest('[data-port]');
    if (!handle || !wrapper.current) return;
    e.preventDefault();
    const box = wrapper.current.getBoundingClientRect();
    setPortMenu({
      ref: handle.getAttribute('data-port') ?? '',
      side: handle.classList.contains('target') ? 'target' : 'source',
      at: { x: Math.min(e.clientX - box.left, box.width - 200), y: Math.min(e.clientY - box.top, box.height - 70) },
    });
  };

  const onDoubleClick = (e: ReactMouseEvent) => {
    if ((e.target as Element).classList.contains('react-flow__pane')) {
      setPalette({ client: { x: e.clientX, y: e.clientY }, filter: null, wire: null });
    }
  };

  const box = wrapper.current?.getBoundingClientRect();
  const at = palette && box
    ? { x: Math.max(4, Math.min(palette.client.x - box.left, box.width - 264)), y: Math.max(4, Math.min(palette.client.y - box.top, box.height - 120)) }
    : null;

  return (
    <div
      ref={wrapper}
      className="graph-canvas"
      tabIndex={0}
      aria-label="Graph editor canvas"
      onKeyDown={onKeyDown}
      onDoubleClick={onDoubleClick}
      onContextMenu={onContextMenu}
      onPointerMove={(e) => (pointer.current = { x: e.clientX, y: e.clientY })}
      onPointerDownCapture={(e) => {
        // d3-zoom prevents the default focus on press; the canvas takes it so its shortcuts apply
        if (!(e.target as Element).closest('input, select, textarea, button, .palette, .find-box')) wrapper.current?.focus({ preventScroll: true });
      }}
    >
      <ReactFlow
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        edgeTypes={edgeTypes}
        onNodeDragStart={drag.start}
        onNodeDrag={drag.move}
        onNodeDragStop={drag.stop}
        onSelectionDragStart={(e, dragged) => drag.start(e, null, dragged)}
        onSelectionDrag={(e, dragged) => drag.move(e, null, dragged)}
        onSelectionDragStop={(e, dragged) => drag.stop(e, null, dragged)}
        onConnect={onConnect}
        onConnectEnd={onConnectEnd}
        isValidConnection={isValidConnection}
        deleteKeyCode={null}
        selectionKeyCode="Shift"
        selectionOnDrag
        selectionMode={SelectionMode.Partial}
        panOnDrag={[1, 2]}
        zoomOnDoubleClick={false}
        multiSelectionKeyCode={['Control', 'Meta']}
        colorMode="dark"
        minZoom={0.2}
        maxZoom={2.5}
        connectionRadius={24}
        proOptions={{ hideAttribution: true }}
      >
        <Background variant={BackgroundVariant.Dots} gap={20} size={1} color="#2f343c" />
        <MiniMap pannable zoomable nodeColor={(n) => minimapColor(n as FlowNode)} maskColor="rgba(10,11,13,0.6)"
          style={{ background: '#15171b', width: 150, height: 96 }} ariaLabel="Minimap" />
        <Controls showInteractive={false} fitViewOptions={{ padding: 0.15, duration: 200 }}>
          {/* frames and notes: Blender's Shift+A > Layout, here beside the zoom buttons */}
          <ControlButton onClick={frameSelection} aria-label="Frame selection" title="Put the selected nodes and notes in a new frame (Ctrl+J)">
            <FrameIcon />
          </ControlButton>
          <ControlButton onClick={addNote} aria-label="Add note" title="Add a note in the middle of the view">
            <NoteIcon />
          </ControlButton>
        </Controls>
        <ConnectionHint container={wrapper} />
      </ReactFlow>
      {finding && <FindBox onJump={jumpTo} onClose={closeFind} />}
      {portMenu && <PortMenu menu={portMenu} onClose={closePortMenu} />}
      {palette && at && (
        <Palette catalog={catalog} templates={doc.templates ?? []} at={at} filter={palette.filter} onPick={pick} onClose={() => {
          setPalette(null);
          wrapper.current?.focus();
        }} />
      )}
    </div>
  );
}
