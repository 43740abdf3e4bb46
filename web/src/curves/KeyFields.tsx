/** Numeric entry for the curve editor: the selected key (time, value, slopes) or step point
 *  (time, 0/1), or a dense curve's offset. */
import { useState } from 'react';
import { NumberField } from '../ui/fields';
import { isHigh, keyMode, shiftValues, splinePoints, stepPoints, denseValues, type SplinePoint } from './curveEdit';
import type { CurveSpec } from './curveKind';

function SlopeField({ p, side, onChange }: { p: SplinePoint; side: 'in' | 'out'; onChange(v: number | undefined): void }) {
  const mode = keyMode(p);
  const fixed = mode === 'linear' || mode === 'flat' || (mode === 'step' && side === 'out');
  return (
    <label>
      {side}
      <input type="text" inputMode="decimal" aria-label={`Key slope ${side}`} disabled={fixed} placeholder={fixed ? mode : 'auto'}
        defaultValue={p[side] ?? ''} key={`${p[side] ?? ''}|${mode}`}
        onChange={(e) => {
          const t = e.target.value.trim();
          if (t === '') onChange(undefined);
          else if (Number.isFinite(Number(t))) onChange(Number(t));
        }} />
    </label>
  );
}

export function KeyFields({ spec, raw, selected, onEdit }: { spec: CurveSpec; raw: unknown; selected: number | null; onEdit(v: unknown, gesture?: string): void }) {
  const [shift, setShift] = useState(0.1);
  if (spec.kind === 'dense') {
    const values = denseValues(raw);
    return (
      <aside className="key-fields" aria-label="Offset">
        <span className="key-fields-title">{values.length} samples</span>
        <label>
          offset by
          <NumberField label="Offset by" value={shift} onChange={setShift} />
        </label>
        <div className="key-fields-row">
          <button type="button" className="mini-btn" onClick={() => onEdit(shiftValues(values, -shift))}>− down</button>
          <button type="button" className="mini-btn" onClick={() => onEdit(shiftValues(values, shift))}>+ up</button>
        </div>
        <span className="key-fields-hint">or drag the curve</span>
      </aside>
    );
  }
  const list = spec.kind === 'spline' ? splinePoints(raw) : stepPoints(raw);
  const all = Array.isArray(raw) ? (raw as object[]) : [];
  if (selected === null || !list[selected]) {
    return (
      <aside className="key-fields" aria-label="Key">
        <span className="key-fields-hint">Click a {spec.kind === 'step' ? 'hold or edge' : 'key'} to edit it; Ctrl+click adds one, Delete removes it.</span>
      </aside>
    );
  }
  const p = list[selected];
  // typing into one field of one key is one undo step
  const put = (patch: Record<string, unknown>) =>
    onEdit(all.map((q, j) => (j === selected ? { ...q, ...patch } : q)), `curve-field:${selected}:${Object.keys(patch).join()}`);
  return (
    <aside className="key-fields" aria-label="Key">
      <span className="key-fields-title">{spec.kind === 'step' ? 'point' : 'key'} {selected + 1} of {list.length}</span>
      <label>
        t
        <NumberField label="Key time" value={p.t} onChange={(t) => put({ t })} />
      </label>
      {spec.kind === 'step' ? (
        <label>
          v
          <select aria-label="Key value" value={isHigh(p) ? '1' : '0'} onChange={(e) => put({ v: Number(e.target.value) })}>
            <option value="1">1 high</option>
            <option value="0">0 low</option>
          </select>
        </label>
      ) : (
        <>
          <label>
            v
            <NumberField label="Key value" value={(p as SplinePoint).v} onChange={(v) => put({ v })} />
          </label>
          {(['in', 'out'] as const).map((side) => (
            <SlopeField key={side} p={p as SplinePoint} side={side} onChange={(v) => {
              const next = { ...(all[selected] as SplinePoint) };
              if (v === undefined) delete next[side];
              else {
                next[side] = v;
                if (next.tangent !== 'step') delete next.tangent;
              }
              onEdit(all.map((q, j) => (j === selected ? next : q)), `curve-field:${selected}:${side}`);
            }} />
          ))}
        </>
      )}
    </aside>
  );
}
