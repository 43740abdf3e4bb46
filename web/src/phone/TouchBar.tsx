/**
 * The phone layout's controls over the 3D view: play / pause, reset and a push, as large
 * touch targets (the toolbar's small transport is hidden there).
 */
import { useState } from 'react';
import type { SimClient } from '../sim/SimClient';
import { PauseIcon, PlayIcon, ResetIcon } from '../ui/icons';
import { describePush, pushForce } from '../ui/push';
import { useSim } from '../ui/useSim';

/** The touch push: the push tool's defaults (from the front, on the torso). */
export const TOUCH_PUSH = { body: 'torso', direction: 'backward', force: 150, duration: 0.2 };

export function TouchBar({ client }: { client: SimClient }) {
  const s = useSim(client);
  const [last, setLast] = useState<string | null>(null);
  const ready = s.status === 'ready';
  return (
    <div className="touch-bar" role="group" aria-label="Playback and push">
      <button type="button" className="touch-btn" aria-label="Reset" disabled={!ready} onClick={() => client.reset()}>
        <ResetIcon />
        <span>Reset</span>
      </button>
      <button type="button" className={`touch-btn play${s.playing ? ' on' : ''}`} aria-label={s.playing ? 'Pause' : 'Play'} disabled={!ready} onClick={() => client.togglePlay()}>
        {s.playing ? <PauseIcon /> : <PlayIcon />}
        <span>{s.playing ? 'Pause' : 'Play'}</span>
      </button>
      <button type="button" className="touch-btn push" disabled={!ready}
        onClick={() => {
          client.push(TOUCH_PUSH.body, pushForce(TOUCH_PUSH.direction, TOUCH_PUSH.force), TOUCH_PUSH.duration);
          setLast(`Pushed ${describePush(TOUCH_PUSH)}`);
        }}>
        <span aria-hidden>➜</span>
        <span>Push</span>
      </button>
      {last && <span className="sr-only" role="status">{last}</span>}
    </div>
  );
}
