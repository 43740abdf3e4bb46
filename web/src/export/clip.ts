/**
 * A recorded clip of simulated motion (body poses per frame) and the character it moved,
 * as the exporters take them. The skeleton comes from the core (`Sim.character_json()`).
 */
export interface CharacterBody {
  name: string;
  size: [number, number, number];
  /** Centre at rest, world frame; bodies rest unrotated. */
  center: [number, number, number];
  side: 'left' | 'right' | 'center';
}

export interface CharacterJoint {
  name: string;
  parent: string;
  child: string;
  /** World point at rest. */
  anchor: [number, number, number];
}

export interface Character {
  name: string;
  root: string;
  bodies: CharacterBody[];
  joints: CharacterJoint[];
}

export interface ClipFrame {
  time: number;
  /** 7 floats per body (px, py, pz, qx, qy, qz, qw), in `character.bodies` order. */
  poses: Float32Array;
}

export interface Clip {
  character: Character;
  /** Seconds between frames. */
  frameTime: number;
  frames: ClipFrame[];
}

/** Reads the core's character file; throws with what is missing. */
export function parseCharacter(json: string): Character {
  const c = JSON.parse(json) as Partial<Character>;
  if (!c || !Array.isArray(c.bodies) || !Array.isArray(c.joints) || typeof c.root !== 'string') {
    throw new Error('the simulation did not report its character (bodies, joints, root)');
  }
  return { name: c.name ?? 'character', root: c.root, bodies: c.bodies, joints: c.joints };
}
