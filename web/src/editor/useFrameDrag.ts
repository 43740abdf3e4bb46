/**
 * Dragging on the canvas, with frames. A dragged frame takes its nodes and notes along (and
 * the reroute points of the wires between them). A node or note dragged on its own joins
 * the frame the pointer drops it in, or leaves its frame when dropped outside it, as in ComfyUI,
 * where a group holds what lies inside it; the frame then fits its members again (Blender's
 * frame with Shrink). The frame it would land in is highlighted during the drag. The drop
 * is one undo step.
 */
import { useReactFlow, type Edge } from '@xyflow/react';
import { useCallback, useRef, type Dispatch, type MouseEvent as ReactMouseEvent, type SetStateAction } from 'react';
import { useEditor } from '../document/context';
import { editorOf, wireKey } from '../document/editorData';
import { parseRef } from '../document/types';
import { FRAME_ID, isFrame, isGraphNode, isNote, NOTE_ID, type FlowNode, type FrameFlowNode, type WireData } from './flowModel';
import { contains } from './frameGeometry';

type XY = { x: number; y: number };
interface Drag {
  /** Where each dragged frame started. */
  frames: Map<string, XY>;
  /** Members of dragged frames that are not dragged themselves: their frame and start. */
  members: Map<string, { frame: string; start: XY }>;
}

const centre = (n: FlowNode): XY => ({ x: n.position.x + (n.measured?.width ?? n.width ?? 0) / 2, y: n.position.y + (n.measured?.height ?? n.height ?? 0) / 2 });
type PointerLike = MouseEvent | TouchEvent | ReactMouseEvent | null;
const clientOf = (e: PointerLike): XY | null => {
  const p = !e ? null : 'changedTouches' in e ? e.changedTouches[0] : e;
  return p && Number.isFinite(p.clientX) && Number.isFinite(p.clientY) ? { x: p.clientX, y: p.clientY } : null;
};

/** The open frame (not dragged, not collapsed) whose box holds `p`; the smallest wins. */
function frameAt(all: FlowNode[], p: XY, skip: Set<string>): FrameFlowNode | null {
  let best: FrameFlowNode | null = null;
  for (const f of all) {
    if (!isFrame(f) || skip.has(f.id) || f.data.frame.collapsed || !f.width || !f.height) continue;
    if (!contains({ x: f.position.x, y: f.position.y, width: f.width, height: f.height }, p.x, p.y)) continue;
    if (!best || f.width * f.height < best.width! * best.height!) best = f;
  }
  return best;
}

export function useFrameDrag(setNodes: Dispatch<SetStateAction<FlowNode[]>>) {
  const { store } = useEditor();
  const rf = useReactFlow<FlowNode, Edge<WireData>>();
  const drag = useRef<Drag | null>(null);

  const start = useCallback(
    (_e: unknown, _n: unknown, dragged: FlowNode[]) => {
      const ids = new Set(dragged.map((n) => n.id));
      const frames = new Map(dragged.filter(isFrame).map((f) => [f.id, { ...f.position }]));
      const members = new Map<string, { frame: string; start: XY }>();
      for (const f of dragged.filter(isFrame)) {
        for (const m of f.data.members) {
          const n = rf.getNode(m);
          if (n && !ids.has(m)) members.set(m, { frame: f.id, start: { ...n.position } });
        }
      }
      drag.current = { frames, members };
    },
    [rf],
  );

  const offsets = (d: Drag, dragged: FlowNode[]) =>
    new Map(
      dragged.filter(isFrame).flatMap((f) => {
        const s = d.frames.get(f.id);
        return s ? [[f.id, { x: f.position.x - s.x, y: f.position.y - s.y }] as const] : [];
      }),
    );

  // where the pointer is (the drop point), else the middle of the dragged box
  const dropPoint = useCallback(
    (e: PointerLike, n: FlowNode): XY => {
      const c = clientOf(e);
      return c ? rf.screenToFlowPosition(c) : centre(n);
    },
    [rf],
  );

  const move = useCallback(
    (ev: PointerLike, _n: unknown, dragged: FlowNode[]) => {
      const d = drag.current;
      if (!d) return;
      const by = offsets(d, dragged);
      const loose = d.frames.size ? null : dragged.find((n) => isGraphNode(n) || isNote(n));
      const hot = loose ? frameAt(rf.getNodes(), dropPoint(ev, loose), new Set())?.id : undefined;
      setNodes((nds) =>
        nds.map((n) => {
          const m = d.members.get(n.id);
          if (m) {
            const o = by.get(m.frame)!;
            return { ...n, position: { x: m.start.x + o.x, y: m.start.y + o.y } };
          }
          if (isFrame(n) && !!n.data.hot !== (n.id === hot)) return { ...n, data: { ...n.data, hot: n.id === hot } };
          return n;
        }),
      );
    },
    [rf, setNodes, dropPoint],
  );

  const stop = useCallback(
    (ev: PointerLike, _n: unknown, dragged: FlowNode[]) => {
      const d = drag.current;
      drag.current = null;
      if (!d) return;
      const by = offsets(d, dragged);
      const all = rf.getNodes();
      const e = editorOf(store.getDoc());
      const pos = (n: FlowNode): [number, number] => {
        const m = d.members.get(n.id);
        const o = m && by.get(m.frame);
        return o ? [m.start.x + o.x, m.start.y + o.y] : [n.position.x, n.position.y];
      };
      const moved = [...dragged.filter((n) => !isFrame(n)), ...all.filter((n) => d.members.has(n.id))];
      // membership: a node or note dragged on its own goes to the frame it is dropped in
      const draggedFrames = new Set(d.frames.keys());
      const ownFrame = (n: FlowNode) => {
        const f = e.frames.find((x) => (isNote(n) ? (x.notes ?? []).includes(n.id.slice(NOTE_ID.length)) : x.nodes.includes(n.id)));
        return f ? FRAME_ID + f.id : null;
      };
      const nodesTo = new Map<string, string | null>();
      const notesTo = new Map<string, string | null>();
      for (const n of dragged) {
        if (isFrame(n) || draggedFrames.has(ownFrame(n) ?? '')) continue;
        const own = ownFrame(n);
        // a member of a collapsed frame is hidden, never dragged alone; keep what it had
        const target = frameAt(all, dropPoint(ev, n), draggedFrames);
        const to = target ? target.id.slice(FRAME_ID.length) : null;
        if ((own?.slice(FRAME_ID.length) ?? null) === to) continue;
        if (isNote(n)) notesTo.set(n.id.slice(NOTE_ID.length), to);
        else nodesTo.set(n.id, to);
      }
      // the reroute points of wires inside a dragged frame move with it
      const wires = new Set<string>();
      let shift: [number, number] = [0, 0];
      for (const [id, o] of by) {
        const f = all.find((n) => n.id === id);
        if (!f || !isFrame(f)) continue;
        const inside = new Set(f.data.frame.nodes);
        for (const w of store.getDoc().edges) if (inside.has(parseRef(w.from).node) && inside.has(parseRef(w.to).node)) wires.add(wireKey(w));
        shift = [o.x, o.y];
      }
      store.place({
        nodes: moved.filter(isGraphNode).map((n) => ({ id: n.id, position: pos(n) })),
        notes: moved.filter(isNote).map((n) => ({ id: n.id.slice(NOTE_ID.length), position: pos(n) })),
        frames: { nodes: nodesTo, notes: notesTo },
        shift: wires.size ? { wires, by: shift } : undefined,
      });
      setNodes((nds) => nds.map((n) => (isFrame(n) && n.data.hot ? { ...n, data: { ...n.data, hot: false } } : n)));
    },
    [rf, store, setNodes, dropPoint],
  );

  return { start, move, stop };
}
