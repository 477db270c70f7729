// binLights (src/materials/lighting/clusterBins.ts) judged by the twin of slClusterIndex and by
// an exact sphere–cluster test written here:
// - complete: every visible point sampled inside a light's sphere finds the light in the list of
//   the cluster clusterIndex gives it (zero misses), and every cluster an exact test says the
//   sphere reaches has the light;
// - reasonably tight: clusters per light against that exact count, bounded loosely;
// - well formed: offsets are the prefix sum of counts, indices ascending within a cluster,
//   buffers reused.
// Cameras, their matrices and the points made from device coordinates are three's.
import { OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { binLights, type ClusterGrid, type ClusterLists, type ClusterView } from '../../src/materials/lighting/clusterBins';
import { CLUSTER_GRID } from '../../src/materials/lighting/clusterData';
import { clusterIndex, sliceScaleBias } from '../../src/reference/lighting/clusterIndex';
import type { Vec3 } from '../../src/reference/vec3';
import { mulberry32 } from '../shared/random';


type Camera = PerspectiveCamera | OrthographicCamera;
const viewOf = (c: Camera): ClusterView => ({ projection: c.projectionMatrix.elements, near: c.near, far: c.far, orthographic: c instanceof OrthographicCamera });
// the grid the materials bin on
const GRID: ClusterGrid = CLUSTER_GRID;

const CAMERAS: Record<string, () => Camera> = {
  'perspective 60° 16:9, near 0.1, far 100': () => new PerspectiveCamera(60, 16 / 9, 0.1, 100),
  'perspective with a view offset (asymmetric), near 0.5, far 40': () => {
    const c = new PerspectiveCamera(75, 4 / 3, 0.5, 40);
    c.setViewOffset(1600, 1200, 300, -150, 1000, 900);
    return c;
  },
  'orthographic, near −5 (behind the camera), far 60': () => new OrthographicCamera(-12, 12, 6.75, -6.75, -5, 60),
};

/** The view-space point at view depth `depth` that the camera projects to (nx, ny), by three's inverse projection. */
function pointAt(camera: Camera, nx: number, ny: number, depth: number): Vec3 {
  const p = new Vector3(nx, ny, 0).applyMatrix4(camera.projectionMatrixInverse);
  if (camera instanceof OrthographicCamera) return [p.x, p.y, -depth];
  const k = depth / -p.z;
  return [p.x * k, p.y * k, -depth];
}

/** A point the camera draws: depth within [near, far], device coordinates within [−1, 1]. */
function visible(camera: Camera, p: Vec3): boolean {
  const d = -p[2];
  if (d < camera.near || d > camera.far) return false;
  const q = new Vector3(...p).applyMatrix4(camera.projectionMatrix);
  return Math.abs(q.x) <= 1 && Math.abs(q.y) <= 1;
}

const KINDS = ['inside', 'crossing the near plane', 'partly beside the frustum', 'huge', 'tiny', 'behind the camera or beyond far'] as const;

/** n spheres (x, y, z, radius) of every kind in turn, with their kinds. */
function makeLights(camera: Camera, n: number, seed: number): { spheres: Float32Array; kinds: string[] } {
  const rand = mulberry32(seed);
  const { near, far } = camera;
  const span = (a: number, b: number) => a + (b - a) * rand();
  const logSpan = (a: number, b: number) => a * (b / a) ** rand();
  const spheres = new Float32Array(4 * n);
  const kinds: string[] = [];
  const depthIn = () => (camera instanceof OrthographicCamera ? span(near, far) : logSpan(Math.max(near, 0.2), far));
  for (let i = 0; i < n; i++) {
    const kind = KINDS[i % KINDS.length];
    let nx = span(-1, 1), ny = span(-1, 1), depth = depthIn(), r = span(0.02, 0.3) * Math.max(depth, 1);
    if (kind === 'crossing the near plane') {
      r = logSpan(0.05, 5);
      depth = near + span(-0.95, 0.95) * r;
    } else if (kind === 'partly beside the frustum') {
      nx = (rand() < 0.5 ? -1 : 1) * span(1, 1.5);
      ny = span(-1.5, 1.5);
    } else if (kind === 'huge') r = logSpan(0.2, 2) * (far - near);
    else if (kind === 'tiny') r = logSpan(1e-4, 1e-2);
    else if (kind === 'behind the camera or beyond far') {
      r = logSpan(0.05, 3);
      depth = rand() < 0.5 ? near - r * span(1.01, 3) : far + r * span(1.01, 3);
    }
    const c = pointAt(camera, nx, ny, depth);
    spheres.set([c[0], c[1], c[2], r], 4 * i);
    kinds.push(kind);
  }
  return { spheres, kinds };
}

/** For each light, the set of clusters whose lists hold it. */
function clustersOfLights(lists: ClusterLists, n: number): Set<number>[] {
  const sets = Array.from({ length: n }, () => new Set<number>());
  for (let c = 0; c < lists.counts.length; c++) for (let k = 0; k < lists.counts[c]; k++) sets[lists.indices[lists.offsets[c] + k]].add(c);
  return sets;
}

const clusterId = (t: readonly number[]) => (t[2] * GRID.tilesY + t[1]) * GRID.tilesX + t[0];

// ── An exact sphere–cluster test: each cluster's cell (inside the frustum) as its 8 corners, and
// the distance from the sphere's centre to that convex cell found among its faces, edges, corners.
interface Cell { corners: Vec3[]; planes: { n: Vec3; d: number }[]; min: Vec3; max: Vec3 }
const FACES = [[0, 2, 4, 6], [1, 3, 5, 7], [0, 1, 4, 5], [2, 3, 6, 7], [0, 1, 2, 3], [4, 5, 6, 7]];
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7].flatMap((v) => [1, 2, 4].filter((b) => !(v & b)).map((b) => [v, v | b]));
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

function makeCells(camera: Camera): Cell[] {
  const { tilesX, tilesY, slices } = GRID;
  const { near, far } = camera;
  // slice k of S starts at near·(far/near)^(k/S) (perspective) or near + (far − near)·k/S
  const depthOf = (k: number) => (camera instanceof OrthographicCamera ? near + ((far - near) * k) / slices : near * (far / near) ** (k / slices));
  const cells: Cell[] = [];
  for (let s = 0; s < slices; s++) {
    for (let ty = 0; ty < tilesY; ty++) {
      for (let tx = 0; tx < tilesX; tx++) {
        const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((v) => pointAt(camera, -1 + (2 * (tx + (v & 1))) / tilesX, -1 + (2 * (ty + ((v >> 1) & 1))) / tilesY, depthOf(s + (v >> 2))));
        const centre = corners.reduce((a, c) => [a[0] + c[0] / 8, a[1] + c[1] / 8, a[2] + c[2] / 8] as Vec3, [0, 0, 0] as Vec3);
        const planes = FACES.map(([a, b, c]) => {
          let n = cross(sub(corners[b], corners[a]), sub(corners[c], corners[a]));
          const len = Math.hypot(...n);
          n = [n[0] / len, n[1] / len, n[2] / len];
          if (dot(n, sub(centre, corners[a])) > 0) n = [-n[0], -n[1], -n[2]]; // outwards
          return { n, d: dot(n, corners[a]) };
        });
        const min = [0, 1, 2].map((i) => Math.min(...corners.map((c) => c[i]))) as unknown as Vec3;
        const max = [0, 1, 2].map((i) => Math.max(...corners.map((c) => c[i]))) as unknown as Vec3;
        cells.push({ corners, planes, min, max });
      }
    }
  }
  return cells;
}

function distanceToCell(cell: Cell, p: Vec3): number {
  const out = cell.planes.map((pl) => dot(pl.n, p) - pl.d);
  if (out.every((o) => o <= 0)) return 0;
  let best = Infinity;
  const tol = 1e-9 * (1 + Math.hypot(...p));
  cell.planes.forEach((pl, f) => {
    const q: Vec3 = [p[0] - out[f] * pl.n[0], p[1] - out[f] * pl.n[1], p[2] - out[f] * pl.n[2]];
    if (cell.planes.every((o) => dot(o.n, q) - o.d <= tol)) best = Math.min(best, Math.abs(out[f]));
  });
  for (const [a, b] of EDGES) {
    const ab = sub(cell.corners[b], cell.corners[a]);
    const t = Math.min(Math.max(dot(sub(p, cell.corners[a]), ab) / dot(ab, ab), 0), 1);
    best = Math.min(best, Math.hypot(...sub(p, [cell.corners[a][0] + t * ab[0], cell.corners[a][1] + t * ab[1], cell.corners[a][2] + t * ab[2]])));
  }
  return best;
}

/** The clusters a sphere truly reaches (margin: a sphere that only grazes a cell, within 1e-6 of its radius, is left out). */
function exactClusters(cells: Cell[], c: Vec3, r: number): number[] {
  const hit: number[] = [];
  cells.forEach((cell, id) => {
    const gap = Math.hypot(...[0, 1, 2].map((i) => Math.max(cell.min[i] - c[i], c[i] - cell.max[i], 0)));
    if (gap < r && distanceToCell(cell, c) < r * (1 - 1e-6)) hit.push(id);
  });
  return hit;
}

/** A point uniformly inside the unit ball. */
function inBall(rand: () => number): Vec3 {
  for (;;) {
    const p: Vec3 = [2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1];
    if (dot(p, p) <= 1) return p;
  }
}

const sameWords = (a: Uint32Array, b: Uint32Array) => a.length === b.length && a.every((v, i) => v === b[i]);

const LIGHTS = 300;
const SAMPLES = 2000;

describe('binLights', () => {
  Object.entries(CAMERAS).forEach(([name, makeCamera], at) => {
    const seed = 1000 + at;
    describe(`${name}, ${GRID.tilesX}×${GRID.tilesY}×${GRID.slices}, ${LIGHTS} lights, seed ${seed}`, () => {
      const camera = makeCamera();
      camera.updateProjectionMatrix();
      const { spheres, kinds } = makeLights(camera, LIGHTS, seed);
      const lists = binLights(spheres, LIGHTS, GRID, viewOf(camera));
      const ofLight = clustersOfLights(lists, LIGHTS);
      const grid = [GRID.tilesX, GRID.tilesY, GRID.slices, camera instanceof OrthographicCamera ? 1 : 0] as const;
      const ssb = sliceScaleBias(camera.near, camera.far, GRID.slices, camera instanceof OrthographicCamera);
      const sphere = (i: number) => ({ c: [spheres[4 * i], spheres[4 * i + 1], spheres[4 * i + 2]] as Vec3, r: spheres[4 * i + 3] });

      it(`complete: ${SAMPLES} points in each sphere (in its volume, on its surface, in the frustum), each visible one finds its light (seed ${seed})`, () => {
        const rand = mulberry32(seed * 7 + 1);
        const misses: string[] = [];
        const tested = new Map<string, number>();
        for (let i = 0; i < LIGHTS; i++) {
          const { c, r } = sphere(i);
          for (let k = 0; k < SAMPLES; k++) {
            let p: Vec3;
            const u = inBall(rand);
            if (k % 3 === 0) p = [c[0] + r * u[0], c[1] + r * u[1], c[2] + r * u[2]]; // in the volume
            else if (k % 3 === 1) {
              const len = Math.hypot(...u) || 1; // on the surface, just inside
              const s = (r * (1 - 1e-6)) / len;
              p = [c[0] + s * u[0], c[1] + s * u[1], c[2] + s * u[2]];
            } else {
              // in the frustum, within the sphere's depth range: a huge sphere is seen mostly from inside
              const depth = Math.min(Math.max(-c[2] + r * (2 * rand() - 1), camera.near), camera.far);
              p = pointAt(camera, 2 * rand() - 1, 2 * rand() - 1, depth);
              if (Math.hypot(...sub(p, c)) > r) continue;
            }
            if (!visible(camera, p)) continue;
            tested.set(kinds[i], (tested.get(kinds[i]) ?? 0) + 1);
            const cluster = clusterId(clusterIndex(p, camera.projectionMatrix.elements, grid, ssb));
            if (!ofLight[i].has(cluster) && misses.length < 10) misses.push(`light ${i} (${kinds[i]}) at ${p.map((v) => v.toFixed(4))}: cluster ${cluster}`);
          }
        }
        expect(misses).toEqual([]);
        // every kind that can be seen was sampled where it is seen
        for (const kind of KINDS.slice(0, 5)) expect(tested.get(kind) ?? 0, kind).toBeGreaterThan(5000);
        expect(tested.get('behind the camera or beyond far') ?? 0).toBe(0);
      });

      it(`complete and tight against an exact sphere–cluster test, kind by kind (seed ${seed})`, () => {
        const cells = makeCells(camera);
        const exact = new Map<string, number>(), binned = new Map<string, number>();
        const missing: string[] = [];
        for (let i = 0; i < LIGHTS; i++) {
          const { c, r } = sphere(i);
          const truth = exactClusters(cells, c, r);
          for (const id of truth) if (!ofLight[i].has(id) && missing.length < 10) missing.push(`light ${i} (${kinds[i]}) misses cluster ${id}`);
          exact.set(kinds[i], (exact.get(kinds[i]) ?? 0) + truth.length);
          binned.set(kinds[i], (binned.get(kinds[i]) ?? 0) + ofLight[i].size);
        }
        expect(missing).toEqual([]);
        expect(binned.get('behind the camera or beyond far'), 'lights nothing of which is seen are dropped').toBe(0);
        const perKind = LIGHTS / KINDS.length;
        const report = KINDS.slice(0, 5).map((k) => `${k} ${(binned.get(k)! / perKind).toFixed(1)} / ${(exact.get(k)! / perKind).toFixed(1)}`);
        console.info(`binLights, ${name}, seed ${seed}: clusters per light, binned / exact: ${report.join('; ')}`);
        // loose bounds: the box per slice overshoots most where a sphere is small against a cluster or close to the eye
        for (const kind of KINDS.slice(0, 5)) expect(binned.get(kind)! / exact.get(kind)!, kind).toBeLessThan(2);
      });

      it(`well formed: offsets are the running sum of counts, indices ascending and in range (seed ${seed})`, () => {
        let sum = 0;
        const wrong: string[] = [];
        for (let c = 0; c < lists.counts.length; c++) {
          if (lists.offsets[c] !== sum) wrong.push(`offsets[${c}] = ${lists.offsets[c]}, the counts before sum to ${sum}`);
          const list = lists.indices.subarray(sum, sum + lists.counts[c]);
          for (let k = 0; k < list.length; k++) if (list[k] >= LIGHTS || (k > 0 && list[k] <= list[k - 1])) wrong.push(`cluster ${c}: ${[...list].join(',')}`);
          sum += lists.counts[c];
        }
        expect(wrong.slice(0, 10)).toEqual([]);
        expect(lists.total).toBe(sum);
        expect(lists.total).toBeGreaterThan(LIGHTS);
        expect(lists.indices.length).toBeGreaterThanOrEqual(sum);
        expect(lists.offsets.length).toBe(GRID.tilesX * GRID.tilesY * GRID.slices);
      });
    });
  });

  it('reuses the buffers of `out`: the same arrays, the same lists as a fresh call, for more or fewer lights (seed 77)', () => {
    const camera = new PerspectiveCamera(50, 1.5, 0.2, 80);
    const { spheres } = makeLights(camera, 600, 77);
    const view = viewOf(camera);
    const out = binLights(spheres, 600, GRID, view);
    const { offsets, counts, indices } = out;
    for (const n of [100, 600, 0, 350]) {
      const again = binLights(spheres, n, GRID, view, out);
      const fresh = binLights(spheres.slice(0, 4 * n), n, GRID, view);
      expect(again).toBe(out);
      // no new array: the first call sized them for 600 lights
      expect(again.offsets).toBe(offsets);
      expect(again.counts).toBe(counts);
      expect(again.indices).toBe(indices);
      expect(again.total).toBe(fresh.total);
      expect(sameWords(again.offsets, fresh.offsets) && sameWords(again.counts, fresh.counts), `offsets and counts for ${n} lights`).toBe(true);
      expect(sameWords(again.indices.subarray(0, again.total), fresh.indices.subarray(0, fresh.total)), `indices for ${n} lights`).toBe(true);
    }
    // a grid of another size gets cluster arrays of its size
    const other = binLights(spheres, 600, { tilesX: 8, tilesY: 4, slices: 12 }, view, out);
    expect(other.offsets.length).toBe(8 * 4 * 12);
    expect(other.counts.length).toBe(8 * 4 * 12);
  });

  it('names what is wrong with its input', () => {
    const camera = new PerspectiveCamera(50, 1, 0.1, 10);
    const view = viewOf(camera);
    const one = new Float32Array([0, 0, -2, 1]);
    expect(() => binLights(one, 1, { ...GRID, tilesX: 0 }, view)).toThrow(/grid\.tilesX is 0; expected a whole number from 1/);
    expect(() => binLights(one, 1, { ...GRID, slices: 2.5 }, view)).toThrow(/grid\.slices is 2\.5/);
    expect(() => binLights(one, 2, GRID, view)).toThrow(/n is 2 with 4 floats/);
    expect(() => binLights(one, 1, GRID, { ...view, near: 0 })).toThrow(/near 0, far 10; expected finite near < far, near > 0 for a perspective camera/);
    expect(() => binLights(one, 1, GRID, { ...view, far: 0.05 })).toThrow(/near 0\.1, far 0\.05/);
    expect(() => binLights(one, 1, GRID, { ...view, projection: [1, 0, 0] })).toThrow(/view\.projection has 3 elements/);
    expect(() => binLights(new Float32Array([0, 0, -2, Infinity]), 1, GRID, view)).toThrow(/sphere 0 is \(0, 0, -2, radius Infinity\); expected a finite centre and a finite radius/);
    expect(() => binLights(new Float32Array([0, NaN, -2, 1]), 1, GRID, view)).toThrow(/sphere 0/);
    expect(() => binLights(new Float32Array([0, 0, -2, -1]), 1, GRID, view)).toThrow(/radius -1/);
  });
});
