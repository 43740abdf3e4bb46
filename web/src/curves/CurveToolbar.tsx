/** The curve editor's header: which node, its loop mode and duration, the selected key's
 *  tangent mode (spline), snapping, close. */
import { useId } from 'react';
import { paramValue } from '../document/catalog';
import { useEditor } from '../document/context';
import { NumberField } from '../ui/fields';
import type { GraphNode } from '../document/types';
import { keyMode, setMode, splinePoints, type FileTangent } from './curveEdit';
import type { CurveSpec } from './curveKind';

const MODES: { mode: FileTangent; label: string; tip: string }[] = [
  { mode: 'auto', label: 'Auto', tip: 'smooth through the neighbouring keys' },
  { mode: 'linear', label: 'Linear', tip: 'straight towards each neighbouring key' },
  { mode: 'flat', label: 'Flat', tip: 'slope 0' },
  { mode: 'step', label: 'Step', tip: 'hold the value until the next key' },
];

export function CurveToolbar({ node, spec, snapOn, onSnap, onClose, selected, raw, onEdit, duration }: {
  node: GraphNode;
  spec: CurveSpec;
  snapOn: boolean;
  onSnap(on: boolean): void;
  onClose(): void;
  selected: number | null;
  raw: unknown;
  onEdit(value: unknown): void;
  duration: number;
}) {
  const { store, core } = useEditor();
  const modeId = useId();
  const def = core.catalog.nodes.find((n) => n.type === node.type);
  const modeParam = def?.params.find((p) => p.name === spec.mode);
  const points = spec.kind === 'spline' ? splinePoints(raw) : [];
  const current = selected !== null && points[selected] ? keyMode(points[selected]) : null;
  return (
    <header className="curve-head">
      <span className="editor-title">Curve</span>
      <span className="curve-node">{node.label || node.id}</span>
      <span className="curve-type">{node.type}</span>
      {spec.mode && modeParam && (
        <label className="curve-field" htmlFor={modeId} title="what the trajectory does after its end: loop, rest at 0 (once) or hold">
          mode
          <select id={modeId} aria-label="Loop mode" value={String(paramValue(node, modeParam))} onChange={(e) => store.setParam(node.id, spec.mode!, e.target.value)}>
            {spec.modes.map((m) => (
              <option key={m} value={m}>{m}</option>
            ))}
          </select>
        </label>
      )}
      {spec.duration && (
        <label className="curve-field">
          duration
          <NumberField label="Duration" value={duration} min={0.001} max={3600} onChange={(v) => store.setParam(node.id, spec.duration!, v)} />
        </label>
      )}
      {spec.kind === 'spline' && (
        <span className="tangent-modes" role="group" aria-label="Tangent mode">
          {MODES.map((m) => (
            <button key={m.mode} type="button" className={`mini-btn toggle${current === m.mode ? ' on' : ''}`} aria-pressed={current === m.mode}
              disabled={selected === null} title={`${m.label}: ${m.tip}`} onClick={() => selected !== null && onEdit(setMode(points, selected, m.mode))}>
              {m.label}
            </button>
          ))}
          {current === 'free' && <span className="curve-free" title="slopes set by hand">free</span>}
        </span>
      )}
      <span className="spacer" />
      <button type="button" className={`mini-btn toggle${snapOn ? ' on' : ''}`} aria-pressed={snapOn} onClick={() => onSnap(!snapOn)}
        title="Snap keys to the grid (hold Shift while dragging to move freely)">
        Snap
      </button>
      <button type="button" className="mini-btn" aria-label="Close the curve editor" onClick={onClose}>×</button>
    </header>
  );
}
