// slClusterIndex on the GPU against its twin, clusterIndex, at the same view-space points (the
// float32 values the GPU reads): the same cluster everywhere but where the twin's value lies
// within 1e-4 of a tile or slice edge (float32 against float64 rounding), and there one apart.
import { OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { clusterIndex, sliceScaleBias } from '../../src/reference/lighting/clusterIndex';
import type { Vec3 } from '../../src/reference/vec3';
import { mulberry32 } from '../shared/random';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());


const SIZE = 64;
const GRID = [16, 9, 24] as const;
const CASES = {
  'perspective 60° 16:9, near 0.1, far 100': new PerspectiveCamera(60, 16 / 9, 0.1, 100),
  'orthographic, near −5, far 60': new OrthographicCamera(-12, 12, 6.75, -6.75, -5, 60),
};

describe('slClusterIndex on the GPU', () => {
  Object.entries(CASES).forEach(([name, camera], at) => {
    const seed = 500 + at;
    it(`is its twin at ${SIZE * SIZE} points in and around the frustum, ${name} (seed ${seed})`, async () => {
      camera.updateProjectionMatrix();
      const ortho = camera instanceof OrthographicCamera;
      const rand = mulberry32(seed);
      const points: number[] = [];
      for (let i = 0; i < SIZE * SIZE; i++) {
        // device coordinates a little beyond ±1 and depths a little beyond [near, far], to see the clamping
        const depth = ortho ? camera.near - 5 + (camera.far - camera.near + 10) * rand() : 0.05 * (150 / 0.05) ** rand();
        const p = new Vector3(2.4 * rand() - 1.2, 2.4 * rand() - 1.2, 0).applyMatrix4(camera.projectionMatrixInverse);
        const k = ortho ? 1 : depth / -p.z;
        points.push(Math.fround(p.x * k), Math.fround(p.y * k), Math.fround(ortho ? -depth : p.z * k));
      }
      const projection = camera.projectionMatrix.elements.map(Math.fround);
      const grid = [...GRID, ortho ? 1 : 0] as const;
      const ssb = sliceScaleBias(camera.near, camera.far, GRID[2], ortho).map(Math.fround) as [number, number];
      const px = decodePixels(await h.call<EncodedPixels>('renderClusterIndex', { size: SIZE, points, projection, grid, sliceScaleBias: ssb }));
      let same = 0;
      const wrong: string[] = [];
      const tiles = new Set<string>();
      for (let i = 0; i < SIZE * SIZE; i++) {
        const p: Vec3 = [points[3 * i], points[3 * i + 1], points[3 * i + 2]];
        const twin = clusterIndex(p, projection, grid, ssb);
        // pixel i is at (i mod SIZE, i div SIZE) from the bottom; the decoded rows run from the top
        const row = SIZE - 1 - Math.floor(i / SIZE), col = i % SIZE;
        const gpu = [0, 1, 2].map((c) => px.data[4 * (row * SIZE + col) + c]);
        tiles.add(twin.join(','));
        if (gpu.every((v, c) => v === twin[c])) {
          same++;
          continue;
        }
        // the twin's values before floor(): a mismatch is allowed only on an edge
        const q = new Vector3(...p).applyMatrix4(camera.projectionMatrix);
        const z = -p[2];
        const raw = [(q.x * 0.5 + 0.5) * GRID[0], (q.y * 0.5 + 0.5) * GRID[1], (ortho ? z : Math.log(z)) * ssb[0] + ssb[1]];
        const onEdge = gpu.every((v, c) => v === twin[c] || (Math.abs(v - twin[c]) === 1 && Math.abs(raw[c] - Math.round(raw[c])) < 1e-4));
        if (!onEdge) wrong.push(`point ${p.join(', ')}: GPU ${gpu}, twin ${twin}`);
      }
      expect(wrong.slice(0, 10)).toEqual([]);
      expect(same / (SIZE * SIZE)).toBeGreaterThanOrEqual(0.999);
      expect(tiles.size, 'the points reach many clusters').toBeGreaterThan(1000);
    });
  });
});
