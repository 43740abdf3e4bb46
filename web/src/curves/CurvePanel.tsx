/**
 * The curve editor (Maya / Blender graph editor conventions) for the selected trajectory
 * node: the plot, its loop mode and duration, tangent modes and numeric entry of the
 * selected key, snapping. Every change is a store edit (undo works) that the session
 * hot-swaps into the running simulation; the plot is drawn from the core's samples.
 */
import { useEffect, useRef, useState, type KeyboardEvent } from 'react';
import { paramValue } from '../document/catalog';
import { useEditor } from '../document/context';
import { editorActionFor } from '../ui/editorKeys';
import type { GraphNode } from '../document/types';
import './curves.css';
import { denseValues, removeAt, splinePoints, stepPoints } from './curveEdit';
import { fitView, type View } from './curveView';
import type { CurveSpec } from './curveKind';
import { useCurveSamples } from './curveSamples';
import { DenseCanvas } from './DenseCanvas';
import { CurveToolbar } from './CurveToolbar';
import { KeyFields } from './KeyFields';
import { SplineCanvas } from './SplineCanvas';
import { StepCanvas } from './StepCanvas';
import { useSize } from './usePlot';

let edits = 0;

export function CurvePanel({ node, spec, onClose }: { node: GraphNode; spec: CurveSpec; onClose(): void }) {
  const { store, core, client } = useEditor();
  const plot = useRef<HTMLDivElement>(null);
  const size = useSize(plot);
  const [selected, setSelected] = useState<number | null>(null);
  const [snapOn, setSnapOn] = useState(true);
  const frozen = useRef<View | null>(null);
  const [, setDragging] = useState(false);
  useEffect(() => setSelected(null), [node.id]);

  const durParam = spec.duration ? core.catalog.nodes.find((n) => n.type === node.type)?.params.find((p) => p.name === spec.duration) : undefined;
  const duration = Number(durParam ? paramValue(node, durParam) : 1) || 1;
  const raw = node.params?.[spec.param] ?? core.catalog.nodes.find((n) => n.type === node.type)?.params.find((p) => p.name === spec.param)?.default;
  const samples = useCurveSamples(core, node, duration);
  const ok = !('error' in samples);
  const fixed: [number, number] | undefined = spec.kind === 'step' ? [0, 1] : undefined;
  const keyValues = spec.kind === 'spline' ? splinePoints(raw).map((p) => p.v) : [];
  const fitted = fitView(duration, ok ? [...samples.values, ...keyValues] : keyValues, size.w, size.h, fixed);
  const view = frozen.current ?? fitted;
  const onDragging = (on: boolean) => {
    frozen.current = on ? view : null;
    setDragging(on);
  };
  // one undo step per gesture (a drag, typing into one field); a click is a step of its own
  const edit = (value: unknown, gesture = `curve-edit:${++edits}`) => store.setParam(node.id, spec.param, value, gesture);
  const count = spec.kind === 'dense' ? 0 : Array.isArray(raw) ? raw.length : 0;
  const sel = selected !== null && selected < count ? selected : null;

  const onKey = (e: KeyboardEvent) => {
    if ((e.target as Element).closest('input, select, textarea')) return;
    const a = editorActionFor(e.nativeEvent);
    if (a === 'delete' && sel !== null && Array.isArray(raw)) {
      const next = removeAt(raw, sel);
      if (next) {
        edit(next);
        setSelected(null);
      }
    } else if (a === 'undo') store.undo();
    else if (a === 'redo') store.redo();
    else return;
    e.preventDefault();
    e.stopPropagation();
  };

  return (
    <section className="curve-panel" aria-label="Curve editor" tabIndex={0} onKeyDown={onKey} data-node={node.id} data-kind={spec.kind}>
      <CurveToolbar node={node} spec={spec} snapOn={snapOn} onSnap={setSnapOn} onClose={onClose}
        selected={sel} raw={raw} onEdit={edit} duration={duration} />
      <div className="curve-body">
        <div className="curve-plot" ref={plot}>
          {!ok && <div className="curve-error" role="alert">{samples.error}</div>}
          {ok && size.w > 0 && spec.kind === 'spline' && (
            <SplineCanvas client={client} nodeId={node.id} view={view} samples={samples} points={splinePoints(raw)} duration={duration}
              selected={sel} snapOn={snapOn} onSelect={setSelected} onEdit={edit} onDragging={onDragging} />
          )}
          {ok && size.w > 0 && spec.kind === 'step' && (
            <StepCanvas client={client} nodeId={node.id} view={view} samples={samples} points={stepPoints(raw)} duration={duration}
              selected={sel} snapOn={snapOn} onSelect={setSelected} onEdit={edit} onDragging={onDragging} />
          )}
          {ok && size.w > 0 && spec.kind === 'dense' && (
            <DenseCanvas client={client} nodeId={node.id} view={view} samples={samples} values={denseValues(raw)} duration={duration}
              snapOn={snapOn} onEdit={edit} onDragging={onDragging} />
          )}
        </div>
        <KeyFields spec={spec} raw={raw} selected={sel} onEdit={edit} />
      </div>
    </section>
  );
}
