/** Record and export on the timeline: a take of the simulated motion (or, without one, the
 *  kept seconds) saved as BVH or as a glTF animation; with a skin shown, on the user's
 *  skeleton and mesh. */
import { useState } from 'react';
import { useStore } from 'zustand';
import { download, fileNameFor } from '../files/download';
import type { SimClient } from '../sim/SimClient';
import { useSim } from '../ui/useSim';
import { toBvh } from './bvh';
import { toGlb } from './gltf';
import { Recorder } from './recorder';
import { skinInUse } from '../viewport/skin/shown';
import { skinJoints, toSkinBvh } from './skinBvh';
import { toSkinGlb } from './skinGltf';

export function RecordControls({ client }: { client: SimClient }) {
  const [rec] = useState(() => new Recorder(client));
  const r = useStore(rec.state);
  const s = useSim(client);
  const [error, setError] = useState<string | null>(null);
  const base = fileNameFor(`${s.graphName}-motion`, 'x').slice(0, -2);

  const save = async (kind: 'bvh' | 'glb') => {
    const clip = rec.clip();
    if ('error' in clip) return setError(clip.error);
    setError(null);
    const skin = skinInUse();
    try {
      if (kind === 'bvh') download(`${base}.bvh`, skin ? toSkinBvh(skinJoints(skin), clip.frames, clip.frameTime) : toBvh(clip), 'text/plain');
      else download(`${base}.glb`, skin ? await toSkinGlb(skin, clip, s.graphName) : await toGlb(clip, s.graphName), 'model/gltf-binary');
    } catch (err) {
      setError(`export failed: ${(err as Error).message}`);
    }
  };
  const what = r.frames ? `the take (${r.seconds.toFixed(1)} s)` : 'the kept seconds';
  return (
    <span className="record" aria-label="Record and export">
      <button type="button" className={`ed-btn rec${r.recording ? ' on' : ''}`} aria-pressed={r.recording}
        onMouseDown={(e) => e.preventDefault()} onClick={() => (r.recording ? rec.stop() : rec.start())}
        title={r.recording ? 'Stop recording' : 'Record the simulated motion (every frame) for export'}>
        <i className="rec-dot" />Record
      </button>
      {/* beside the button: its name stays its visible text ("Record", pressed while recording) */}
      {r.recording && <span className="mono rec-time" role="timer" aria-label="Recorded">{r.seconds.toFixed(1)} s</span>}
      <button type="button" className="ed-btn" onMouseDown={(e) => e.preventDefault()} onClick={() => void save('bvh')} title={`Export ${what} as BVH (centimetres, y up)`}>BVH</button>
      <button type="button" className="ed-btn" onMouseDown={(e) => e.preventDefault()} onClick={() => void save('glb')} title={`Export ${what} as a glTF animation (.glb)`}>glTF</button>
      {error && <span className="record-error" role="alert">{error}</span>}
    </span>
  );
}
