import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { describeTurn, turnedCamera } from '../../src/lab/core/secondCamera';

// The two-cameras layout's second viewpoint, against positions worked out by hand.
describe('turnedCamera', () => {
  const first = () => {
    const c = new PerspectiveCamera(40, 1.5, 0.1, 100);
    c.position.set(0, 0, 4);
    c.lookAt(0, 0, 0);
    return c;
  };
  const close = (v: Vector3, x: number, y: number, z: number) => {
    expect(v.x).toBeCloseTo(x, 9);
    expect(v.y).toBeCloseTo(y, 9);
    expect(v.z).toBeCloseTo(z, 9);
  };

  it('turns about the up axis through the target (+90°: from +z round to +x) and looks at it', () => {
    const out = turnedCamera(first(), new Vector3(), 90, 0, new PerspectiveCamera());
    close(out.position, 4, 0, 0);
    close(out.getWorldDirection(new Vector3()), -1, 0, 0);
    expect([out.fov, out.aspect, out.near, out.far]).toEqual([40, 1.5, 0.1, 100]);
  });

  it('raises by the elevation, about a target off the origin, keeping the distance', () => {
    const c = first();
    const target = new Vector3(1, 0, 0);
    c.position.set(1, 0, 4);
    const out = turnedCamera(c, target, 0, 30, new PerspectiveCamera());
    close(out.position, 1, 4 * Math.sin(Math.PI / 6), 4 * Math.cos(Math.PI / 6));
    expect(out.position.distanceTo(target)).toBeCloseTo(4, 9);
  });

  it('stops short of the pole, where looking at the target has no up', () => {
    const out = turnedCamera(first(), new Vector3(), 0, 120, new PerspectiveCamera());
    expect(out.position.y).toBeLessThan(4);
    expect(out.position.y).toBeGreaterThan(3.99);
  });

  it('says how the second camera is turned', () => {
    expect(describeTurn(90, 0)).toBe('second camera, azimuth +90°');
    expect(describeTurn(0, -40)).toBe('second camera, elevation −40°');
    expect(describeTurn(0, 0)).toBe('second camera');
  });
});
