/**
 * "New character from <file>": a dropped or opened skeleton (BVH or glTF) made into a
 * character by the core, shown before anything is loaded: height, mass, units, the
 * mapping of the name-found roles to the file's joints (each may be re-assigned, which
 * runs the core again), height and mass fields, or the core's error verbatim. "Use this
 * character" embeds it in the document (one undo step) and keeps a glTF's mesh for the 3D
 * view; the simulation restarts with it.
 */
import { useEffect, useMemo, useRef, useState } from 'react';
import { useStore } from 'zustand';
import type { EditorEnv } from '../document/context';
import { useEditor } from '../document/context';
import { saveSkin, skinKey } from '../viewport/skin/skinStore';
import { characterFrom, ROLES, roleJoint, roleOfPlace, skeletonJoints, type FromOptions, type Made, type Role } from './fromCore';
import { pendingSkeleton, type PendingSkeleton } from './pending';
import { pendingClip } from '../track/pending';
import { useFromCore } from './useFromCore';
import './characterFrom.css';

const ROLE_LABELS: Record<Role, string> = { left_foot: 'left foot', right_foot: 'right foot', left_hand: 'left hand', right_hand: 'right hand', head: 'head' };

const baseName = (file: string) => file.replace(/^.*[\\/]/, '').replace(/\.[^.]+$/, '') || 'character';
const numberOrNone = (text: string) => (text.trim() === '' || !Number.isFinite(Number(text)) ? undefined : Number(text));

export function CharacterFromDialog() {
  const env = useEditor();
  const file = useStore(pendingSkeleton, (s) => s.file);
  // a new file starts a fresh dialog (its fields and roles)
  return file ? <FromDialog key={`${file.name}:${file.bytes.byteLength}`} env={env} file={file} /> : null;
}

function FromDialog({ env, file }: { env: EditorEnv; file: PendingSkeleton }) {
  const fns = useFromCore();
  const [height, setHeight] = useState('');
  const [mass, setMass] = useState('');
  const [roles, setRoles] = useState<FromOptions['roles']>({});
  const [busy, setBusy] = useState(false);
  const box = useRef<HTMLDivElement>(null);
  const joints = useMemo(() => (fns ? skeletonJoints(fns, file.kind, file.bytes) : []), [fns, file]);
  const options: FromOptions = useMemo(() => {
    const o: FromOptions = { name: baseName(file.name) };
    const h = numberOrNone(height);
    const m = numberOrNone(mass);
    if (h !== undefined) o.height = h;
    if (m !== undefined) o.mass = m;
    if (roles && Object.keys(roles).length) o.roles = roles;
    return o;
  }, [file, height, mass, roles]);
  const made = useMemo(() => (fns ? characterFrom(fns, file.kind, file.bytes, options) : null), [fns, file, options]);
  // the mapping stays on screen while a changed role or field is refused
  const [lastGood, setLastGood] = useState<Made | null>(null);
  useEffect(() => {
    if (made && !('error' in made)) setLastGood(made);
  }, [made]);
  useEffect(() => box.current?.focus(), []);
  const close = () => pendingSkeleton.setState({ file: null });
  // a clip can also be simulated: the Tracking panel takes it from here
  const simulate = () => {
    close();
    pendingClip.setState({ clip: { file: file.name, bvh: new TextDecoder().decode(file.bytes) } });
  };
  const summary = made && !('error' in made) ? made.summary : lastGood?.summary;

  const use = async () => {
    if (!made || 'error' in made) return;
    setBusy(true);
    const s = made.summary;
    const character = made.character;
    if (file.kind === 'gltf') {
      const key = skinKey(character)!;
      await saveSkin(key, { file: file.name, glb: file.bytes.slice().buffer, placement: s.placement, boneBodies: s.bone_bodies, bodyBind: s.body_bind });
    }
    env.store.apply((d) => ({ ...d, character }));
    close();
    env.session.notify({ kind: 'info', text: `The character ${s.name} from ${file.name} is embedded in the graph; the simulation restarts with it. Undo (Ctrl+Z) brings back the previous character.` });
  };

  return (
    <div className="from-backdrop" onMouseDown={(e) => e.target === e.currentTarget && close()}>
      <div className="from-dialog" role="dialog" aria-modal="true" aria-label={`New character from ${file.name}`} tabIndex={-1} ref={box}
        onKeyDown={(e) => e.key === 'Escape' && close()}>
        <header className="from-head">
          <h2>New character from <code>{file.name}</code></h2>
          <button type="button" className="ed-btn" aria-label="Close" onClick={close}>×</button>
        </header>
        {!fns && <p className="from-note">Loading the simulation core…</p>}
        {made && 'error' in made && (
          <p className="from-error" role="alert">{made.error}</p>
        )}
        {made && !('error' in made) && (
          <p className="from-summary" aria-label="Made character">
            <b>{made.summary.name}</b>: {made.summary.height.toFixed(2)} m, {made.summary.mass.toFixed(1)} kg, {made.summary.bodies.length} bodies · units {made.summary.units} ({made.summary.scale.toPrecision(3)} m per file unit)
          </p>
        )}
        {made && !('error' in made) && made.summary.notes.length > 0 && (
          <p className="from-note">{made.summary.notes.join(' ')}</p>
        )}
        <div className="from-fields">
          <label>Height (m) <input type="number" step="0.01" min="1" max="2.3" value={height} placeholder={summary ? summary.height.toFixed(2) : 'from the file'} onChange={(e) => setHeight(e.target.value)} /></label>
          <label>Mass (kg) <input type="number" step="0.5" min="10" max="300" value={mass} placeholder={summary ? summary.mass.toFixed(1) : '22 h²'} onChange={(e) => setMass(e.target.value)} /></label>
        </div>
        <table className="from-mapping" aria-label="Mapping">
          <thead>
            <tr><th scope="col">role</th><th scope="col">the file's joint</th></tr>
          </thead>
          <tbody>
            {ROLES.map((role) => (
              <tr key={role}>
                <th scope="row">{ROLE_LABELS[role]}</th>
                <td>
                  <select aria-label={`${ROLE_LABELS[role]} joint`} value={roles?.[role] ?? (summary ? roleJoint(summary, role) ?? '' : '')}
                    onChange={(e) => setRoles((r) => ({ ...r, [role]: e.target.value }))}>
                    <option value="" disabled>(not found)</option>
                    {joints.map((j) => <option key={j} value={j}>{j}</option>)}
                  </select>
                </td>
              </tr>
            ))}
            {summary?.joints_mapped.filter((m) => !roleOfPlace(m.to)).map((m) => (
              <tr key={`${m.to}:${m.bvh}`}>
                <th scope="row">{m.to.replace(/_/g, ' ')}</th>
                <td><code>{m.bvh}</code></td>
              </tr>
            ))}
          </tbody>
        </table>
        <footer className="from-foot">
          <button type="button" className="ed-btn primary" disabled={!made || 'error' in made || busy} onClick={() => void use()}>Use this character</button>
          {file.kind === 'bvh' && (
            <button type="button" className="ed-btn" title="Make the simulated humanoid follow this motion (mocap tracking); the result opens as a new graph" onClick={simulate}>Simulate this clip</button>
          )}
          <button type="button" className="ed-btn" onClick={close}>Cancel</button>
        </footer>
      </div>
    </div>
  );
}
