// The twin of slClusterIndex, judged by three's cameras: points are made from normalised device
// coordinates with three's inverse projection, and the slices from the definition (slice k of S
// spans near·(far/near)^(k/S) … near·(far/near)^((k+1)/S) in perspective, evenly in depth in
// orthographic), not from sliceScaleBias's formula.
import { OrthographicCamera, PerspectiveCamera, Vector3, type Camera } from 'three';
import { describe, expect, it } from 'vitest';
import { clusterIndex, sliceScaleBias } from '../../src/reference/lighting/clusterIndex';
import { clusterSliceScaleBias } from '../../src/materials/lighting/clusterBins';
import type { Vec3 } from '../../src/reference/vec3';

const TILES_X = 16, TILES_Y = 9, SLICES = 24;

function perspective(near: number, far: number): PerspectiveCamera {
  const c = new PerspectiveCamera(60, 16 / 9, near, far);
  c.updateProjectionMatrix();
  return c;
}
function orthographic(near: number, far: number): OrthographicCamera {
  const c = new OrthographicCamera(-8, 8, 4.5, -4.5, near, far);
  c.updateProjectionMatrix();
  return c;
}

/** The view-space point at view depth `depth` that three's camera projects to (nx, ny). */
function pointAt(camera: Camera & { isOrthographicCamera?: boolean }, nx: number, ny: number, depth: number): Vec3 {
  const p = new Vector3(nx, ny, 0).applyMatrix4(camera.projectionMatrixInverse);
  // perspective: slide along the ray through the eye, which keeps (nx, ny); orthographic: along −z
  if (camera.isOrthographicCamera) return [p.x, p.y, -depth];
  const k = depth / -p.z;
  return [p.x * k, p.y * k, -depth];
}

const gridOf = (ortho: boolean) => [TILES_X, TILES_Y, SLICES, ortho ? 1 : 0] as const;

describe('clusterIndex (twin of slClusterIndex)', () => {
  it('finds tile (i, j) at the centre of tile (i, j), at any depth, for both cameras', () => {
    for (const [camera, ortho] of [[perspective(0.1, 100), false], [orthographic(-2, 50), true]] as const) {
      const ssb = sliceScaleBias(camera.near, camera.far, SLICES, ortho);
      for (let i = 0; i < TILES_X; i++) {
        for (let j = 0; j < TILES_Y; j++) {
          const nx = -1 + (2 * (i + 0.5)) / TILES_X, ny = -1 + (2 * (j + 0.5)) / TILES_Y;
          for (const depth of [0.5, 3, 40]) {
            const [tx, ty] = clusterIndex(pointAt(camera, nx, ny, depth), camera.projectionMatrix.elements, gridOf(ortho), ssb);
            expect([tx, ty], `ndc (${nx}, ${ny}) at depth ${depth}`).toEqual([i, j]);
          }
        }
      }
    }
  });

  it('tiles change exactly at their edges: just left of an edge is the tile before', () => {
    const camera = perspective(0.1, 100);
    const ssb = sliceScaleBias(0.1, 100, SLICES, false);
    for (let i = 1; i < TILES_X; i++) {
      const edge = -1 + (2 * i) / TILES_X;
      const left = clusterIndex(pointAt(camera, edge - 1e-6, 0, 5), camera.projectionMatrix.elements, gridOf(false), ssb)[0];
      const right = clusterIndex(pointAt(camera, edge + 1e-6, 0, 5), camera.projectionMatrix.elements, gridOf(false), ssb)[0];
      expect([left, right]).toEqual([i - 1, i]);
    }
  });

  it('perspective slices are even in log depth: slice k spans near·(far/near)^(k/S) to ^((k+1)/S)', () => {
    const camera = perspective(0.25, 400);
    const ssb = sliceScaleBias(0.25, 400, SLICES, false);
    for (let k = 0; k < SLICES; k++) {
      const from = 0.25 * (400 / 0.25) ** (k / SLICES), to = 0.25 * (400 / 0.25) ** ((k + 1) / SLICES);
      for (const depth of [from * (1 + 1e-9), Math.sqrt(from * to), to * (1 - 1e-9)]) {
        expect(clusterIndex(pointAt(camera, 0.1, -0.2, depth), camera.projectionMatrix.elements, gridOf(false), ssb)[2], `depth ${depth}`).toBe(k);
      }
    }
  });

  it('orthographic slices are even in depth, from a near plane that may be behind the camera', () => {
    const camera = orthographic(-2, 46);
    const ssb = sliceScaleBias(-2, 46, SLICES, true);
    for (let k = 0; k < SLICES; k++) {
      const mid = -2 + (k + 0.5) * 2; // 48 / 24 = 2 per slice
      expect(clusterIndex(pointAt(camera, 0, 0, mid), camera.projectionMatrix.elements, gridOf(true), ssb)[2]).toBe(k);
    }
  });

  it('clamps into the grid: beside the frustum, nearer than near, beyond far, behind the camera', () => {
    const camera = perspective(0.1, 100);
    const ssb = sliceScaleBias(0.1, 100, SLICES, false);
    const m = camera.projectionMatrix.elements;
    expect(clusterIndex(pointAt(camera, -3, 5, 10), m, gridOf(false), ssb)).toEqual([0, TILES_Y - 1, expect.any(Number)]);
    expect(clusterIndex(pointAt(camera, 0.99, -0.99, 0.01), m, gridOf(false), ssb)).toEqual([TILES_X - 1, 0, 0]);
    expect(clusterIndex(pointAt(camera, 0, 0, 1e4), m, gridOf(false), ssb)[2]).toBe(SLICES - 1);
    expect(clusterIndex([0, 0, 0], m, gridOf(false), ssb)[2]).toBe(0);
    expect(clusterIndex([0, 0, 3], m, gridOf(false), ssb)[2]).toBe(0);
  });

  it("the runtime's copy of the slice formula (clusterBins.ts) gives the twin's scale and bias", () => {
    for (const [near, far, slices, ortho] of [[0.1, 100, 24, false], [1, 2, 1, false], [-5, 5, 16, true], [0, 30, 7, true]] as const) {
      const [a, b] = clusterSliceScaleBias(near, far, slices, ortho);
      const [c, d] = sliceScaleBias(near, far, slices, ortho);
      expect(a).toBeCloseTo(c, 12);
      expect(b).toBeCloseTo(d, 12);
    }
  });
});
