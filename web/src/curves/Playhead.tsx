/** The controller's current time on the curve: the local time the running trajectory read
 *  its curve at (from the core), following the timeline while it is scrubbed. Moves by
 *  itself every displayed frame, without re-rendering the plot. */
import { useEffect, useRef } from 'react';
import type { SimClient } from '../sim/SimClient';
import { toX, type View } from './curveView';

export function Playhead({ client, node, view }: { client: SimClient; node: string; view: View }) {
  const line = useRef<SVGLineElement>(null);
  useEffect(() => {
    let raf = 0;
    let last = '';
    const loop = () => {
      raf = requestAnimationFrame(loop);
      const t = client.clockOf(node);
      const key = t === null ? 'none' : t.toFixed(5);
      if (key === last || !line.current) return;
      last = key;
      const el = line.current;
      el.style.display = t === null ? 'none' : '';
      el.dataset.time = t === null ? '' : String(t);
      if (t !== null) {
        const x = toX(view, t);
        el.setAttribute('x1', String(x));
        el.setAttribute('x2', String(x));
      }
    };
    raf = requestAnimationFrame(loop);
    return () => cancelAnimationFrame(raf);
  }, [client, node, view]);
  return <line ref={line} className="playhead" data-testid="playhead" y1={0} y2={view.h} style={{ display: 'none' }} pointerEvents="none" />;
}
