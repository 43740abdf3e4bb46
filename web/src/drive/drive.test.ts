import { describe, expect, it } from 'vitest';
import { Drive, driveKeyFor, driveTargets, type InputRange } from './drive';
import { headingDelta, headingOf } from './heading';

const SPEED: InputRange = { name: 'speed', min: 0.3, max: 1.5, default: 1.05, value: 1.05 };
const TURN: InputRange = { name: 'turn_rate', min: -0.8, max: 0.8, default: 0, value: 0 };

describe('driveTargets', () => {
  it('finds the speed and turn inputs by their names', () => {
    expect(driveTargets([SPEED, TURN])).toEqual({ speed: SPEED, turn: TURN, action: null });
    const yaw = { ...TURN, name: 'yaw_rate' };
    const walkSpeed = { ...SPEED, name: 'walk_speed' };
    expect(driveTargets([yaw, walkSpeed])).toEqual({ speed: walkSpeed, turn: yaw, action: null });
  });
  it('is null for a graph without such inputs', () => {
    expect(driveTargets([])).toBeNull();
    expect(driveTargets([{ name: 'elbow', min: -2.5, max: 0, default: -0.2, value: -0.2 }])).toBeNull();
  });
});

describe('the action key', () => {
  const JUMP: InputRange = { name: 'jump', min: 0, max: 1, default: 0, value: 0 };
  it('an input named jump or action is driven by Space: its max while held, its min after', () => {
    const targets = driveTargets([JUMP])!;
    expect(targets).toEqual({ speed: null, turn: null, action: JUMP });
    const d = new Drive(targets);
    expect(d.update(0)).toEqual([]);
    expect(d.press('Space', 0.1)).toBe(true);
    expect(d.update(0.2)).toEqual([{ name: 'jump', value: 1 }]);
    expect(d.update(0.3)).toEqual([]);
    d.release('Space', 0.4);
    expect(d.update(0.5)).toEqual([{ name: 'jump', value: 0 }]);
  });
  it("without an action input Space is not the drive's: the page keeps it (play and pause)", () => {
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    expect(d.press('Space', 0)).toBe(false);
    expect(d.release('Space', 0.1)).toBe(false);
  });
});

describe('Drive', () => {
  it('W raises the speed for as long as it was held, and it stays; S lowers it; both stay in range', () => {
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    expect(d.update(10)).toEqual([]);
    expect(d.press('KeyW', 10.1)).toBe(true);
    d.release('KeyW', 10.6); // pressed and released between two frames: still counted
    expect(d.update(11)).toEqual([{ name: 'speed', value: expect.closeTo(1.05 + 0.3, 6) }]);
    expect(d.update(12)).toEqual([]);
    expect(d.speed).toBeCloseTo(1.35, 6);
    d.press('ArrowDown', 12);
    d.update(30);
    expect(d.speed).toBe(0.3);
  });
  it('A turns left (+) while held, ramping, and straightens on release', () => {
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    d.press('KeyA', 0);
    d.update(0.1);
    expect(d.turn).toBeCloseTo(0.32, 6);
    d.update(1);
    expect(d.turn).toBe(0.8);
    d.release('KeyA', 1);
    d.update(2);
    expect(d.turn).toBe(0);
    d.press('ArrowRight', 2);
    d.update(3);
    expect(d.turn).toBe(-0.8);
    d.releaseAll(3);
    d.update(4);
    expect(d.turn).toBe(0);
  });
  it('a stick steers past its dead zone; reset restores the defaults', () => {
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    d.stick(0.05, -0.05, 0);
    expect(d.update(1)).toEqual([]);
    d.stick(-0.5, -1, 1);
    d.update(2);
    expect(d.turn).toBeCloseTo(0.4, 6);
    expect(d.speed).toBeCloseTo(1.5, 6);
    d.reset();
    expect(d.speed).toBe(1.05);
    expect(d.turn).toBe(0);
  });
  it('other keys are not its own; a clock going back adds nothing', () => {
    expect(driveKeyFor('KeyJ')).toBeNull();
    expect(new Drive({ speed: SPEED, turn: null, action: null }).press('KeyR', 0)).toBe(false);
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    d.update(5);
    d.press('KeyW', 4);
    d.update(4.5);
    expect(d.speed).toBe(1.05);
  });
});

describe('headingOf', () => {
  it('is 0 facing +z and +pi/2 turned left to face +x', () => {
    expect(headingOf([0, 0, 0, 1])).toBe(0);
    const s = Math.sin(Math.PI / 4);
    expect(headingOf([0, s, 0, s])).toBeCloseTo(Math.PI / 2, 9);
    expect(headingDelta(-3, 3)).toBeCloseTo(2 * Math.PI - 6, 9);
  });
});

describe('Drive.adopt', () => {
  it('takes a speed set elsewhere (a slider, a reset) unless a speed key is held', () => {
    const d = new Drive({ speed: SPEED, turn: TURN, action: null });
    d.update(0);
    d.adopt([{ ...SPEED, value: 0.5 }]);
    expect(d.speed).toBe(0.5);
    expect(d.update(1)).toEqual([]);
    d.press('KeyW', 1);
    d.adopt([{ ...SPEED, value: 1.4 }]);
    d.update(1.5);
    expect(d.speed).toBeCloseTo(0.8, 6);
  });
});

describe('leftStick', () => {
  it('reads the first connected pad, and is null without the API or where it throws', async () => {
    const { leftStick } = await import('./gamepad');
    const pad = { connected: true, axes: [0.5, -1] } as unknown as Gamepad;
    expect(leftStick({ getGamepads: () => [null, pad] } as unknown as Navigator)).toEqual([0.5, -1]);
    expect(leftStick({} as Navigator)).toBeNull();
    expect(leftStick({ getGamepads: () => { throw new Error('SecurityError'); } } as unknown as Navigator)).toBeNull();
  });
});
