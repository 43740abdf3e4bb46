/**
 * The character panel (in the inspector's place, opened by the Character picker's Edit
 * button): the bodies (mass, box size) and joints (gains, limits per free axis in degrees)
 * of the document's character. Gains the file leaves out show the values the core derived
 * (`Sim.character_json()`), marked "derived". Every change is one edit of the document
 * (edits.ts through the store: undoable, hot-swapped, autosaved, shared); the first one
 * turns a shipped character into an embedded copy. The core's errors are listed as it
 * names them.
 */
import { useMemo } from 'react';
import { useStore } from 'zustand';
import { shippedCharacterText } from '../characters';
import { useEditor } from '../document/context';
import { useDoc, useSession } from '../document/hooks';
import { download, fileNameFor } from '../files/download';
import { toDegrees, toRadians } from '../ui/angles';
import { NumberField } from '../ui/fields';
import { formatNumber } from '../ui/readouts';
import { documentUndoKeys } from '../ui/undoKeys';
import * as edit from './edits';
import type { CharacterPanelStore } from './panelState';
import { runningJoints } from './running';
import { editDocCharacter } from './storeEdits';
import './characterPanel.css';
import { PlaceErrors } from '../ui/PlaceErrors';

const AXES = ['x', 'y', 'z'] as const;
const GAIN_LABEL: Record<edit.Gain, string> = { kp: 'kp', kd: 'kd', max_torque: 'max' };
const num = (v: unknown): number | null => (typeof v === 'number' && Number.isFinite(v) ? v : null);
const text = (v: unknown) => (typeof v === 'string' ? v : '?');

/** What the header calls the character: the shipped one until the first edit copies it. */
function characterTitle(field: unknown, e: edit.Editable): string {
  if (!e.ok) return '—';
  if (field === undefined || field === null) return 'humanoid (shipped)';
  if (typeof field === 'string') return `${field} (shipped)`;
  return typeof e.character.name === 'string' && e.character.name ? e.character.name : 'embedded';
}

export function CharacterPanel({ panel }: { panel: CharacterPanelStore }) {
  const { store, session, client } = useEditor();
  const doc = useDoc(store);
  const { report } = useSession(session);
  const runningJson = useStore(client.state, () => client.character);
  const running = useMemo(() => runningJoints(runningJson), [runningJson]);
  const editable = edit.editableCharacter(doc.character, shippedCharacterText);
  const issues = edit.characterIssues(report);
  const change = (f: (c: edit.CharacterDoc) => edit.CharacterDoc, merge: string) => editDocCharacter(store, f, merge);
  const bodies = editable.ok ? edit.bodiesOf(editable.character) : [];
  const joints = editable.ok ? edit.jointsOf(editable.character) : [];
  const bad = (kind: 'body' | 'joint', name: unknown) => issues.some((p) => p[kind] === name);

  const save = () => {
    const file = edit.characterFileText(doc.character, shippedCharacterText);
    const name = editable.ok && typeof editable.character.name === 'string' ? editable.character.name : 'character';
    if (file) download(fileNameFor(name, 'json'), file);
  };

  return (
    <aside className="inspector character-panel" aria-label="Character editor" tabIndex={-1} onKeyDown={documentUndoKeys(store)}>
      <header className="inspector-head">
        <span className="inspector-type">Character</span>
        <code className="inspector-id" title="the character the document drives">
          {characterTitle(doc.character, editable)}
        </code>
        <span className="spacer" />
        <button type="button" className="ed-btn" onClick={save} disabled={!editable.ok} title="Download the character as a mnet-character/1 file">
          Save character…
        </button>
        <button type="button" className="mini-btn" aria-label="Close the character editor" onClick={() => panel.setState({ open: false })}>
          ×
        </button>
      </header>
      {!editable.ok ? (
        <p className="bad">{editable.error}</p>
      ) : (
        <>
          <p className="inspector-doc">
            {typeof doc.character === 'object' && doc.character !== null
              ? 'Embedded in this graph. Gains in italics are derived by the core from the body.'
              : 'The first edit makes an embedded copy; the shipped file stays as it is. Gains in italics are derived by the core from the body.'}
          </p>
          <PlaceErrors issues={issues} label="Character errors" />
          <table className="character-table" aria-label="Bodies">
            <thead>
              <tr>
                <th scope="col">body</th>
                <th scope="col">mass kg</th>
                {AXES.map((a) => (
                  <th scope="col" key={a}>
                    {a} m
                  </th>
                ))}
              </tr>
            </thead>
            <tbody>
              {bodies.map((b, i) => {
                const name = text(b.name);
                const size = Array.isArray(b.size) ? (b.size as unknown[]) : [];
                return (
                  <tr key={i} className={bad('body', b.name) ? 'bad' : undefined}>
                    <th scope="row">{name}</th>
                    <td>
                      <NumberField label={`mass of ${name}`} value={num(b.mass)} onChange={(v) => change((c) => edit.setBodyMass(c, i, v), `character:body:${i}:mass`)} />
                    </td>
                    {AXES.map((a, axis) => (
                      <td key={a}>
                        <NumberField label={`size ${a} of ${name}`} value={num(size[axis])}
                          onChange={(v) => change((c) => edit.setBodySize(c, i, axis as 0 | 1 | 2, v), `character:body:${i}:size:${axis}`)} />
                      </td>
                    ))}
                  </tr>
                );
              })}
            </tbody>
          </table>
          <table className="character-table" aria-label="Joints">
            <thead>
              <tr>
                <th scope="col">joint</th>
                {edit.GAINS.map((g) => (
                  <th scope="col" key={g} title={g === 'max_torque' ? 'max_torque (N m)' : g === 'kp' ? 'kp (N m/rad)' : 'kd (N m s/rad)'}>
                    {GAIN_LABEL[g]}
                  </th>
                ))}
                <th scope="col">gains</th>
              </tr>
            </thead>
            {joints.map((j, i) => {
              const name = text(j.name);
              const run = running.get(name);
              const derived = edit.GAINS.filter((g) => num(j[g]) === null);
              const limits = (j.limits && typeof j.limits === 'object' ? j.limits : {}) as Record<string, unknown>;
              return (
                <tbody key={i} className={bad('joint', j.name) ? 'bad' : undefined}>
                  <tr>
                    <th scope="row" rowSpan={2}>
                      {name}
                      <span className="muted kind">{text(j.kind)}</span>
                    </th>
                    {edit.GAINS.map((g) => (
                      <td key={g} className={num(j[g]) === null ? 'derived' : undefined}>
                        <NumberField label={`${g} of ${name}`} value={num(j[g]) ?? run?.gains[g] ?? null}
                          onChange={(v) => change((c) => edit.setJointGain(c, i, g, v), `character:joint:${i}:${g}`)} />
                      </td>
                    ))}
                    <td className="muted">
                      {derived.length === 0 ? 'file' : derived.length === 3 ? 'derived' : `${derived.map((g) => GAIN_LABEL[g]).join(', ')} derived`}
                    </td>
                  </tr>
                  <tr className="limits">
                    <td colSpan={4}>
                      {edit.freeAxes(j.kind).map((a) => {
                        const pair = Array.isArray(limits[a]) ? (limits[a] as unknown[]) : run?.limits[a];
                        const fallback = run?.limits[a] ?? [0, 0];
                        return (
                          <span className="limit" key={a} title={`limits about ${a} (degrees)`}>
                            <span className="muted">{a}°</span>
                            {([0, 1] as const).map((end) => {
                              const r = num(pair?.[end]);
                              return (
                                <NumberField key={end} label={`limit ${a} ${end ? 'max' : 'min'} of ${name}`} value={r === null ? null : toDegrees(r)}
                                  onChange={(v) => change((c) => edit.setJointLimit(c, i, a, end, toRadians(v), fallback), `character:joint:${i}:limit:${a}:${end}`)} />
                              );
                            })}
                          </span>
                        );
                      })}
                    </td>
                  </tr>
                </tbody>
              );
            })}
          </table>
          <p className="muted">
            {bodies.length} bodies, {formatNumber(bodies.reduce((m, b) => m + (num(b.mass) ?? 0), 0), 1)} kg
          </p>
        </>
      )}
    </aside>
  );
}
