/**
 * The push tool (Ragdoll style): a set force, duration, direction and body, pushed now or,
 * for a repeatable test, from a reset at a set sim time (the same push on the same graph
 * gives the same motion every time).
 */
import { useState } from 'react';
import type { SimClient } from '../sim/SimClient';
import { CUSTOM, DIRECTIONS, describePush, pushForce } from './push';
import { useSim } from './useSim';

const blur = () => (document.activeElement as HTMLElement | null)?.blur();

export function PushTool({ client }: { client: SimClient }) {
  const s = useSim(client);
  const [body, setBody] = useState('torso');
  const [dir, setDir] = useState('backward');
  const [force, setForce] = useState(100);
  const [duration, setDuration] = useState(0.2);
  const [azimuth, setAzimuth] = useState(0);
  const [elevation, setElevation] = useState(0);
  const [at, setAt] = useState(1);
  const [last, setLast] = useState<string | null>(null);
  const names = s.bodies.map((b) => b.name);
  const chosen = names.includes(body) ? body : (names[0] ?? '');
  const ok = s.status === 'ready' && chosen !== '' && force > 0 && duration > 0 && Number.isFinite(azimuth) && Number.isFinite(elevation);
  const f = pushForce(dir, force, azimuth, elevation);
  const what = { body: chosen, direction: dir, force, duration, azimuth, elevation };

  return (
    <section className="panel-section">
      <h2>Push</h2>
      <form
        className="push-form"
        onSubmit={(e) => {
          e.preventDefault();
          if (!ok) return;
          client.push(chosen, f, duration);
          setLast(`Pushed ${describePush(what)}`);
          blur(); // hand the keyboard back to the page so Space means play/pause again
        }}
      >
        <label>
          Body
          <select value={chosen} onChange={(e) => setBody(e.target.value)}>
            {names.map((n) => (
              <option key={n}>{n}</option>
            ))}
          </select>
        </label>
        <label>
          Direction
          <select value={dir} onChange={(e) => setDir(e.target.value)}>
            {Object.keys(DIRECTIONS).map((d) => (
              <option key={d}>{d}</option>
            ))}
            <option value={CUSTOM}>angle…</option>
          </select>
        </label>
        {dir === CUSTOM && (
          <>
            <label title="degrees from forward, towards the character's left">
              Heading (°)
              <input type="number" step="any" value={azimuth} onChange={(e) => setAzimuth(Number(e.target.value))} />
            </label>
            <label title="degrees above the horizontal">
              Elevation (°)
              <input type="number" step="any" min={-90} max={90} value={elevation} onChange={(e) => setElevation(Number(e.target.value))} />
            </label>
          </>
        )}
        <label>
          Force (N)
          <input type="number" min={0} max={2000} step="any" value={force} onChange={(e) => setForce(Number(e.target.value))} />
        </label>
        <label>
          Duration (s)
          <input type="number" min={0.01} max={2} step="any" value={duration} onChange={(e) => setDuration(Number(e.target.value))} />
        </label>
        <button type="submit" disabled={!ok}>
          Push
        </button>
        <label title="sim time of the repeatable test's push, after a reset">
          At time (s)
          <input type="number" min={0} step="any" value={at} onChange={(e) => setAt(Number(e.target.value))} />
        </label>
        <button type="button" className="secondary" disabled={!ok || !(at >= 0)}
          title="Reset, schedule this push at the set time and play: the same test every time"
          onClick={() => {
            client.reset();
            client.push(chosen, f, duration, at);
            client.play();
            setLast(`Test from reset: ${describePush({ ...what, at })}`);
            blur();
          }}>
          Repeat the test<span className="sr-only"> at the set time</span>
        </button>
      </form>
      {last && <p className="push-last" role="status" aria-label="Last push">{last}</p>}
    </section>
  );
}
