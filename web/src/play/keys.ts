// The keyboard: R resets, arrows or WASD push the torso. The camera looks along +z (the
// walking direction) from the walker's left side, so "left" on the screen is +x.
import type { Vec3 } from '@motion-networks/runtime';

const PUSH_NEWTONS = 150;
export const KEY_PUSH_SECONDS = 0.2;

const DIRECTIONS: Record<string, Vec3> = {
  ArrowUp: [0, 0, 1],
  KeyW: [0, 0, 1],
  ArrowDown: [0, 0, -1],
  KeyS: [0, 0, -1],
  ArrowLeft: [1, 0, 0],
  KeyA: [1, 0, 0],
  ArrowRight: [-1, 0, 0],
  KeyD: [-1, 0, 0],
};

export type KeyAction = { kind: 'reset' } | { kind: 'push'; force: Vec3 } | null;

export function actionFor(code: string): KeyAction {
  if (code === 'KeyR') return { kind: 'reset' };
  const d = DIRECTIONS[code];
  return d ? { kind: 'push', force: [d[0] * PUSH_NEWTONS, d[1] * PUSH_NEWTONS, d[2] * PUSH_NEWTONS] } : null;
}
