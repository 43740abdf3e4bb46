/**
 * The world panel (in the inspector's place, opened by the World picker's Edit button):
 * the world's boxes, the selected one's size, position, rotation (degrees here, radians
 * in the file) and friction, the ground's friction, and Add box / Duplicate / Delete. Every change is one edit
 * of the document (edits.ts through the store: undoable, hot-swapped, autosaved, shared);
 * the core's errors about the world are listed as it names them.
 */
import { useStore } from 'zustand';
import { useEditor } from '../document/context';
import { useDoc, useSession } from '../document/hooks';
import { poseAt, rootIndex } from '../sim/poses';
import { NumberField } from '../ui/fields';
import { formatNumber } from '../ui/readouts';
import { documentUndoKeys } from '../ui/undoKeys';
import { shippedWorldText } from '../worlds';
import * as edit from './edits';
import { worldIssues } from './issues';
import type { WorldPanelStore } from './panelState';
import { editDocWorld } from './storeEdits';
import type { GizmoMode } from '../viewport/worldGizmo';
import './worldPanel.css';
import { PlaceErrors } from '../ui/PlaceErrors';

const AXES = ['x', 'y', 'z'] as const;
const GIZMO_MODES: [GizmoMode, string][] = [
  ['translate', 'Move'],
  ['rotate', 'Turn'],
  ['scale', 'Size'],
];
const FIELDS: { field: edit.Vec3Field; label: string; unit: string }[] = [
  { field: 'size', label: 'size', unit: 'm' },
  { field: 'position', label: 'position', unit: 'm' },
  { field: 'rotation', label: 'rotation', unit: '°' },
];

const num = (v: unknown): number | null => (typeof v === 'number' && Number.isFinite(v) ? v : null);
const vecOf = (v: unknown): unknown[] => (Array.isArray(v) ? v : []);
const short = (v: unknown) => vecOf(v).map((x) => (typeof x === 'number' ? formatNumber(x) : '?')).join(' × ');

/** What the header calls the world: the shipped one until the first edit copies it. */
function worldTitle(field: unknown, e: edit.Editable): string {
  if (!e.ok) return '—';
  if (field === undefined || field === null) return 'flat ground';
  if (typeof field === 'string') return `${field} (shipped)`;
  return typeof e.world.name === 'string' && e.world.name ? e.world.name : 'embedded';
}

export function WorldPanel({ panel }: { panel: WorldPanelStore }) {
  const { store, session, client } = useEditor();
  const doc = useDoc(store);
  const { report } = useSession(session);
  const { selected, gizmo } = useStore(panel);
  const editable = edit.editableWorld(doc.world, shippedWorldText);
  const issues = worldIssues(report);
  const change = (f: (w: edit.WorldDoc) => edit.WorldDoc, merge?: string) => editDocWorld(store, f, merge);
  const select = (i: number | null) => panel.setState({ selected: i });

  const boxes = editable.ok ? edit.boxesOf(editable.world) : [];
  const sel = selected !== null && selected < boxes.length ? selected : null;
  const box = sel === null ? null : boxes[sel];
  // what a box without its own friction has (docs/world-format.md)
  const groundFriction = (editable.ok ? num(editable.world.ground_friction) : null) ?? 0.9;

  const addBox = () => {
    const snap = client.getSnapshot();
    const poses = client.latest?.poses;
    const pelvis = snap.bodies.length && poses ? poseAt(poses, rootIndex(snap.bodies)) : null;
    change((w) => edit.addBox(w, edit.boxAhead(pelvis?.position ?? [0, 0, 0], pelvis?.quaternion ?? [0, 0, 0, 1])));
    select(boxes.length);
  };

  return (
    <aside
      className="inspector world-panel"
      aria-label="World editor"
      // focusable: Ctrl+Z after a click anywhere in the panel is the document's undo
      tabIndex={-1}
      onKeyDown={documentUndoKeys(store)}
    >
      <header className="inspector-head">
        <span className="inspector-type">World</span>
        <code className="inspector-id" title="the world the document runs">
          {worldTitle(doc.world, editable)}
        </code>
        <span className="spacer" />
        <button type="button" className="mini-btn" aria-label="Close the world editor" onClick={() => panel.setState({ open: false })}>
          ×
        </button>
      </header>
      {!editable.ok ? (
        <p className="bad">{editable.error}</p>
      ) : (
        <>
          <p className="inspector-doc">
            {typeof doc.world === 'object' && doc.world !== null
              ? 'Embedded in this graph. Click a box here or in the 3D view.'
              : 'The first edit makes an embedded copy; the shipped file stays as it is.'}
          </p>
          <PlaceErrors issues={issues} label="World errors" />
          <div className="world-ground">
            <span className="world-field-label" title="the ground plane's friction, and every box's that has none of its own (ice is 0.2)">ground friction</span>
            <NumberField label="ground friction" value={groundFriction} onChange={(v) => change((w) => edit.setGroundFriction(w, v), 'world:ground_friction')} />
          </div>
          <div className="world-actions">
            <button type="button" className="ed-btn" onClick={addBox} title={`A box on the ground ${edit.AHEAD_M} m in front of the character`}>
              Add box
            </button>
            <button type="button" className="ed-btn" disabled={sel === null} onClick={() => sel !== null && (change((w) => edit.duplicateBox(w, sel)), select(sel + 1))}>
              Duplicate
            </button>
            <button type="button" className="ed-btn" disabled={sel === null} onClick={() => sel !== null && (change((w) => edit.deleteBox(w, sel)), select(null))}>
              Delete
            </button>
          </div>
          <div className="world-actions" role="group" aria-label="Dragging the selected box in the 3D view">
            <span className="world-field-label" aria-hidden>drag in 3D:</span>
            {GIZMO_MODES.map(([mode, label]) => (
              <button key={mode} type="button" className="ed-btn" aria-pressed={gizmo === mode} onClick={() => panel.setState({ gizmo: mode })}>
                {label}
              </button>
            ))}
          </div>
          <ol className="world-boxes" aria-label="Boxes">
            {boxes.map((b, i) => (
              <li key={i}>
                <button type="button" className={`world-box-row${i === sel ? ' selected' : ''}${issues.some((p) => p.box === i) ? ' bad' : ''}`}
                  aria-pressed={i === sel} onClick={() => select(i)}>
                  box {i + 1} <span className="muted">{short(b.size)} m</span>
                </button>
              </li>
            ))}
            {!boxes.length && <li className="muted">No boxes: the flat ground.</li>}
          </ol>
          {box && sel !== null && (
            <section className="world-box-fields" aria-label={`Box ${sel + 1}`}>
              {FIELDS.map(({ field, label, unit }) => (
                <div className="param-row" key={field}>
                  <span className="world-field-label">
                    {label} ({unit})
                  </span>
                  <div className="vec3-edit">
                    {AXES.map((a, axis) => {
                      const raw = num(vecOf(box[field] ?? (field === 'rotation' ? [0, 0, 0] : undefined))[axis]);
                      const shown = raw === null ? null : field === 'rotation' ? edit.toDegrees(raw) : raw;
                      return (
                        <NumberField key={a} label={`${label} ${a}`} value={shown}
                          onChange={(v) => change((w) => edit.setBoxAxis(w, sel, field, axis as 0 | 1 | 2, field === 'rotation' ? edit.toRadians(v) : v), `world:${sel}:${field}:${axis}`)} />
                      );
                    })}
                  </div>
                </div>
              ))}
              <div className="param-row">
                <span className="world-field-label" title={box.friction === undefined ? 'the world\'s ground friction until set' : undefined}>friction</span>
                <NumberField label="friction" value={num(box.friction) ?? groundFriction} onChange={(v) => change((w) => edit.setBoxFriction(w, sel, v), `world:${sel}:friction`)} />
              </div>
            </section>
          )}
        </>
      )}
    </aside>
  );
}
