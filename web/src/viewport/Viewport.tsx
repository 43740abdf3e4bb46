import { useEffect, useMemo, useRef, useState } from 'react';
import { setGhostLocator, setScreenLocator } from '../debug';
import { driveTargets } from '../drive/drive';
import { isDriveToggle, startDriving } from '../drive/driveSession';
import { errorMessage } from '../sim/protocol';
import type { SimClient } from '../sim/SimClient';
import { useSim } from '../ui/useSim';
import { CharacterView, type DragInfo } from './CharacterView';
import { parseWorld } from './world';
import { useStore } from 'zustand';
import { createWorldPanel, type WorldPanelStore } from '../worldEdit/panelState';
import { placeDocBox } from '../worldEdit/storeEdits';
import type { GraphStore } from '../document/store';
import { useSkin } from './skin/useSkin';
import { shownSkin } from './skin/shown';
import { ShowToggle } from './skin/ShowToggle';
import { followGraph, ghostStore } from '../track/ghost';

const NO_PANEL = createWorldPanel();

/** The 3D panel: hosts a CharacterView and its HUD. */
/** With `store` and the world panel open, the selected world box can be dragged. */
export function Viewport({ client, worldPanel = NO_PANEL, store }: { client: SimClient; worldPanel?: WorldPanelStore; store?: GraphStore }) {
  const host = useRef<HTMLDivElement>(null);
  const view = useRef<CharacterView | null>(null);
  const [glError, setGlError] = useState<string | null>(null);
  const [drag, setDrag] = useState<DragInfo | null>(null);
  const [hover, setHover] = useState<string | null>(null);
  const s = useSim(client);
  // Drive mode: offered when the graph has speed/turn/action inputs; the names, not the values,
  // decide (so the targets do not change while driving moves the values).
  const inputNames = s.inputs.map((i) => `${i.name}:${i.min}:${i.max}:${i.default}`).join(',');
  const targets = useMemo(() => driveTargets(s.inputs), [inputNames]);
  const [driving, setDriving] = useState(false);
  const drivingNow = driving && targets !== null;
  const panel = useStore(worldPanel);
  const skin = useStore(shownSkin);
  const ghost = useStore(ghostStore);
  // the tracked clip's ghost, only while the simulation runs the graph tracking made
  const ghostHere = ghost.ghost && ghost.ghost.graphName === s.graphName ? ghost.ghost : null;
  useSkin(view, store, s.bodies, s.bodiesVersion);

  useEffect(() => {
    const el = host.current;
    if (!el) return;
    let v: CharacterView;
    try {
      v = new CharacterView(el, {
        onDrag: (body, force) => client.setDrag(body, force),
        onDragEnd: () => client.clearDrag(),
        onDragInfo: setDrag,
        onHover: setHover,
        // while the world panel is open a click on a box selects it there
        onWorldClick: (box) => {
          if (worldPanel.getState().open && box !== null) worldPanel.setState({ selected: box });
        },
        onWorldBoxPlaced: (box, placement) => store && placeDocBox(store, box, placement),
      });
    } catch (err) {
      setGlError(`The 3D view could not start (WebGL unavailable?): ${errorMessage(err)}`);
      return;
    }
    view.current = v;
    setScreenLocator((b) => v.screenPosition(b));
    setGhostLocator(() => v.ghostInfo());
    const ro = new ResizeObserver(() => v.resize(el.clientWidth, el.clientHeight));
    ro.observe(el);
    v.resize(el.clientWidth, el.clientHeight);
    let raf = 0;
    let last = performance.now();
    const loop = (now: number) => {
      raf = requestAnimationFrame(loop);
      // the scrubbed frame while the timeline is scrubbed, else the latest
      v.frame(client.shown(), Math.min(0.1, (now - last) / 1000));
      last = now;
    };
    raf = requestAnimationFrame(loop);
    return () => {
      cancelAnimationFrame(raf);
      ro.disconnect();
      setScreenLocator(null);
      setGhostLocator(null);
      v.dispose();
      view.current = null;
    };
  }, [client, worldPanel, store]);

  useEffect(() => {
    view.current?.setBodies(s.bodies);
  }, [s.bodiesVersion, s.bodies]);

  useEffect(() => followGraph(s.graphName), [s.graphName]);

  const ghostClip = useMemo(() => (ghostHere && ghost.show ? { poses: ghostHere.poses, animHz: ghostHere.animHz } : null), [ghostHere?.poses, ghostHere?.animHz, ghost.show]);
  useEffect(() => {
    view.current?.setGhost(ghostClip);
  }, [ghostClip, s.bodiesVersion]);

  useEffect(() => {
    view.current?.setShow(skin.mode);
  }, [skin.mode, skin.rig]);

  useEffect(() => {
    view.current?.setWorld(parseWorld(s.world));
  }, [s.world]);

  useEffect(() => {
    if (!targets) return;
    const onKey = (e: KeyboardEvent) => {
      if (!isDriveToggle(e)) return;
      e.preventDefault();
      setDriving((d) => !d);
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [targets]);

  useEffect(() => {
    if (!drivingNow || !targets) return;
    view.current?.setChase(true);
    const stop = startDriving({ inputs: () => client.getSnapshot().inputs, setInput: (n, v) => client.setInput(n, v) }, targets);
    return () => {
      stop();
      view.current?.setChase(false);
    };
  }, [drivingNow, targets, client]);

  useEffect(() => {
    view.current?.setWorldSelection(panel.open ? panel.selected : null, panel.open && !!store, panel.gizmo);
  }, [panel.open, panel.selected, panel.gizmo, s.world, store]);

  return (
    <div className="viewport" ref={host} data-hover={hover ?? ''}>
      {glError && (
        <div className="viewport-message" role="alert">
          {glError}
        </div>
      )}
      {!glError && s.status === 'loading' && <div className="viewport-message subtle">Loading the simulation core…</div>}
      {skin.error && <div className="viewport-message subtle" role="status">{skin.error}</div>}
      {(targets || skin.rig || ghostHere) && (
        <div className="view-tools" role="toolbar" aria-label="3D view">
          {ghostHere && (
            <label className="view-tool" title="The clip this graph was tracked from, drawn translucent at the simulation's time">
              <input type="checkbox" checked={ghost.show} onChange={(e) => ghostStore.setState({ show: e.target.checked })} /> Ghost of the clip
            </label>
          )}
          {skin.rig && <ShowToggle mode={skin.mode} onChange={(mode) => shownSkin.setState({ mode })} />}
          {targets && (
          <button
            type="button"
            className={`view-tool ${drivingNow ? 'on' : ''}`}
            aria-pressed={drivingNow}
            aria-keyshortcuts="G"
            title="Drive (G): W/S or arrows up/down set the speed input, A/D or arrows left/right turn while held, Space holds an action input (jump) at its maximum; the camera follows behind"
            onMouseDown={(e) => e.preventDefault()}
            onClick={() => setDriving((d) => !d)}
          >
            Drive
          </button>
          )}
        </div>
      )}
      <div className="hud" aria-live="off">
        {drivingNow ? (
          <span>
            <b>Driving</b>
            {targets?.speed && ' · W/S speed'}
            {targets?.turn && ' · A/D turn'}
            {targets?.action && ` · Space ${targets.action.name}`} · G stops
          </span>
        ) : drag ? (
          <span className="hud-drag">
            Pushing <b>{drag.body}</b> · {drag.magnitude.toFixed(0)} N
          </span>
        ) : hover ? (
          <span>
            <b>{hover}</b> · drag to push
          </span>
        ) : (
          <span className="hud-hint">Drag a body to push it · drag empty space to orbit · wheel to zoom</span>
        )}
      </div>
    </div>
  );
}
