/**
 * `window.__mnet`: a small debug hook for e2e tests and curious designers
 * (latest poses, time, sensors, where a body is on screen).
 */
import type { Pose } from './sim/poses';
import type { SimClient, SimSnapshot } from './sim/SimClient';
import { shownSkin } from './viewport/skin/shown';
import type { GhostInfo } from './viewport/GhostBoxes';

export interface MnetDebug {
  client: SimClient;
  state(): SimSnapshot;
  time(): number;
  poses(): Record<string, Pose> | null;
  /** Ends the simulation worker silently, as a crash would (the watchdog restarts it). */
  killWorker(): void;
  /** Client pixel coordinates of a body's centre in the viewport (`world-box:<i>`: the
   *  centre of world box i), or null. */
  screenPosition(body: string): { x: number; y: number } | null;
  /** The skin the 3D view shows: its file, what is drawn, and its driven bones' world positions. */
  skin(): { file: string; mode: string; bones: Record<string, [number, number, number]> } | null;
  /** The tracked clip's ghost in the 3D view: its boxes, frames, the frame shown; null: none. */
  ghost(): GhostInfo | null;
}

declare global {
  interface Window {
    __mnet?: MnetDebug;
  }
}

let locate: (body: string) => { x: number; y: number } | null = () => null;
let ghostOf: () => GhostInfo | null = () => null;

export function installDebugHook(client: SimClient): void {
  window.__mnet = {
    client,
    state: () => client.getSnapshot(),
    time: () => client.getSnapshot().time,
    poses: () => client.poses(),
    killWorker: () => client.killWorkerForTest(),
    screenPosition: (body) => locate(body),
    ghost: () => ghostOf(),
    skin: () => {
      const s = shownSkin.getState();
      if (!s.rig) return null;
      const bones: Record<string, [number, number, number]> = {};
      for (const b of s.rig.bones) bones[b.name] = [b.bone.matrixWorld.elements[12], b.bone.matrixWorld.elements[13], b.bone.matrixWorld.elements[14]];
      return { file: s.file, mode: s.mode, bones };
    },
  };
}

export function setScreenLocator(fn: ((body: string) => { x: number; y: number } | null) | null): void {
  locate = fn ?? (() => null);
}

export function setGhostLocator(fn: (() => GhostInfo | null) | null): void {
  ghostOf = fn ?? (() => null);
}
