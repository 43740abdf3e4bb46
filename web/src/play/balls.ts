// Balls thrown at the character: flown here in the page (gravity, the floor), and when one
// reaches a body's box its momentum goes to that body as a push through the package's API.
import * as THREE from 'three';
import type { BodyPose, BodyShape, PushOptions } from '@motion-networks/runtime';

const RADIUS = 0.11;
const MASS = 3; // kg: a medicine ball
const SPEED = 16; // m/s at the throw
const PUSH_SECONDS = 0.2; // the ball's impulse, spread over this long (mass x speed / time: about 240 N)
const SUBSTEP = 0.004; // s: the ball moves 6 cm a substep, less than the thinnest body, so it never passes through one
const LIFETIME = 5; // s before a ball is removed
const GRAVITY = new THREE.Vector3(0, -9.81, 0);

interface Ball {
  mesh: THREE.Mesh;
  velocity: THREE.Vector3;
  age: number;
  spent: boolean;
}

/** Whether a sphere at `c` (radius r) touches a box of full extents `size` posed by `pose`. */
function touches(c: THREE.Vector3, r: number, size: readonly number[], pose: BodyPose): boolean {
  const q = new THREE.Quaternion(...pose.rotation).invert();
  const local = c.clone().sub(new THREE.Vector3(...pose.position)).applyQuaternion(q);
  const nearest = new THREE.Vector3(
    THREE.MathUtils.clamp(local.x, -size[0] / 2, size[0] / 2),
    THREE.MathUtils.clamp(local.y, -size[1] / 2, size[1] / 2),
    THREE.MathUtils.clamp(local.z, -size[2] / 2, size[2] / 2),
  );
  return nearest.distanceTo(local) <= r;
}

export class Balls {
  private balls: Ball[] = [];
  private geometry = new THREE.SphereGeometry(RADIUS, 20, 14);
  private material = new THREE.MeshStandardMaterial({ color: 0xf2c14e, roughness: 0.4 });

  constructor(private scene: THREE.Scene) {}

  /**
   * Throw a ball from `from` so that it reaches `target` (moving at `targetVelocity`) in
   * flight: aimed where the target will be, and up by the drop gravity gives it on the way.
   */
  throw(from: THREE.Vector3, target: THREE.Vector3, targetVelocity = new THREE.Vector3()): void {
    const flight = target.distanceTo(from) / SPEED;
    const aim = target.clone().addScaledVector(targetVelocity, flight);
    const velocity = aim.sub(from).divideScalar(flight).addScaledVector(GRAVITY, -flight / 2);
    const mesh = new THREE.Mesh(this.geometry, this.material);
    mesh.castShadow = true;
    mesh.position.copy(from);
    this.scene.add(mesh);
    this.balls.push({ mesh, velocity, age: 0, spent: false });
  }

  /** Fly the balls `dt` seconds; a ball reaching a body is handed to `push` once. */
  update(dt: number, shapes: readonly BodyShape[], poses: BodyPose[], push: (p: PushOptions) => void): void {
    const n = Math.ceil(dt / SUBSTEP);
    for (let i = 0; i < n; i++) this.substep(dt / n, shapes, poses, push);
    for (const b of this.balls.filter((x) => x.age > LIFETIME)) this.scene.remove(b.mesh);
    this.balls = this.balls.filter((x) => x.age <= LIFETIME);
  }

  private substep(dt: number, shapes: readonly BodyShape[], poses: BodyPose[], push: (p: PushOptions) => void): void {
    for (const b of this.balls) {
      b.age += dt;
      b.velocity.addScaledVector(GRAVITY, dt);
      b.mesh.position.addScaledVector(b.velocity, dt);
      if (b.mesh.position.y < RADIUS) {
        b.mesh.position.y = RADIUS;
        b.velocity.y = Math.abs(b.velocity.y) * 0.4;
        b.velocity.x *= 0.8;
        b.velocity.z *= 0.8;
      }
      if (b.spent) continue;
      const hit = poses.findIndex((p, i) => touches(b.mesh.position, RADIUS, shapes[i].size, p));
      if (hit < 0) continue;
      const force = b.velocity.clone().multiplyScalar(MASS / PUSH_SECONDS);
      push({ body: poses[hit].name, force: [force.x, force.y, force.z], duration: PUSH_SECONDS });
      b.spent = true;
      b.velocity.multiplyScalar(-0.25); // it bounces off
    }
  }

  get count(): number {
    return this.balls.length;
  }
}
