/**
 * The timeline under the viewport: the kept seconds of simulation as a track; press or
 * drag on it to scrub back to any frame (the viewport and the scope show that frame),
 * arrow keys step one frame, Resume goes back to now and runs on.
 */
import { useRef, type KeyboardEvent, type PointerEvent } from 'react';
import { RecordControls } from '../export/RecordControls';
import type { SimClient } from '../sim/SimClient';
import { useSim } from '../ui/useSim';
import './timeline.css';
import { trackFraction, trackTime } from './track';

export function TimelineBar({ client }: { client: SimClient }) {
  const s = useSim(client);
  const track = useRef<HTMLDivElement>(null);
  const tl = client.timeline;
  const first = tl.first?.time ?? 0;
  const last = tl.last?.time ?? 0;
  const shown = s.scrub ?? last;
  const scrubbing = s.scrub !== null;
  const frameDt = 1 / (s.animHz || 60);

  const scrubAt = (e: PointerEvent) => {
    const r = track.current!.getBoundingClientRect();
    client.scrubTo(trackTime((e.clientX - r.left) / r.width, first, last));
  };
  const onKey = (e: KeyboardEvent) => {
    const step = e.shiftKey ? 10 * frameDt : frameDt;
    const go: Record<string, number> = { ArrowLeft: shown - step, ArrowRight: shown + step, Home: first, End: last };
    if (!(e.key in go)) return;
    e.preventDefault();
    e.stopPropagation(); // not the app's step shortcut
    if (e.key === 'End' || go[e.key] > last) client.live();
    else client.scrubTo(go[e.key]);
  };

  return (
    <div className={`timeline${scrubbing ? ' scrubbing' : ''}`} aria-label="Timeline">
      <span className={`timeline-mode${scrubbing ? ' past' : ''}`} data-testid="timeline-mode">
        {scrubbing ? 'Viewing' : 'Live'}
      </span>
      <div
        ref={track}
        className="timeline-track"
        role="slider"
        tabIndex={0}
        aria-label="Simulated time"
        aria-valuemin={Number(first.toFixed(3))}
        aria-valuemax={Number(last.toFixed(3))}
        aria-valuenow={Number(shown.toFixed(3))}
        aria-valuetext={`${shown.toFixed(2)} s`}
        data-first={first}
        data-last={last}
        onPointerDown={(e) => {
          if (!tl.length) return;
          e.currentTarget.setPointerCapture(e.pointerId);
          scrubAt(e);
        }}
        onPointerMove={(e) => {
          if (e.currentTarget.hasPointerCapture(e.pointerId)) scrubAt(e);
        }}
        onKeyDown={onKey}
      >
        <div className="timeline-kept" />
        <div className="timeline-cursor" style={{ left: `${trackFraction(shown, first, last) * 100}%` }} />
      </div>
      <span className="timeline-time mono" data-testid="timeline-time" data-time={shown}>
        {shown.toFixed(2)} s{scrubbing ? ` (${(shown - last).toFixed(2)})` : ''}
      </span>
      <button type="button" className="ed-btn" disabled={!scrubbing} onMouseDown={(e) => e.preventDefault()}
        onClick={() => client.live(true)} title="Back to now and run on (Space)">
        Resume
      </button>
      <RecordControls client={client} />
    </div>
  );
}
