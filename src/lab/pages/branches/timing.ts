import { OrthographicCamera, Scene, WebGLRenderTarget, type WebGLRenderer } from 'three';
import { branchMaterial, fullScreenQuad, type BranchShader } from './shaders';

/** One measured way of choosing the path. */
export interface CostCase {
  name: string;
  shader: BranchShader;
}
/** A median with its spread: the interquartile range (the middle half of the rounds). */
export interface Spread {
  median: number;
  low: number;
  high: number;
}
export interface CostRow {
  name: string;
  /** ms per full-screen draw, one per round (a round whose GPU query was disjoint is left out). */
  samples: number[];
  median: number;
  /** ms per draw: median and interquartile range over the rounds. */
  ms: Spread;
  /**
   * × the big path everywhere, paired round by round (this case's sample over the big path's
   * sample of the same round, drawn just before or after it): drift over the run cancels out.
   */
  ratio: Spread;
}
export interface CostTable {
  rows: CostRow[];
  /** GPU time from EXT_disjoint_timer_query_webgl2 where the context offers it, else wall time to a finished frame. */
  source: 'timer query' | 'frame time';
  size: number;
  draws: number;
  rounds: number;
}

/** The measurement stopped: its context was lost (its queries belong to that context: none is read again). */
export class MeasurementAborted extends Error {}

/** The q-quantile of xs (linear between order statistics). */
function quantile(xs: number[], q: number): number {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const i = (s.length - 1) * q;
  const lo = Math.floor(i);
  return s[lo] + (s[Math.min(lo + 1, s.length - 1)] - s[lo]) * (i - lo);
}
export const spreadOf = (xs: number[]): Spread => ({ median: quantile(xs, 0.5), low: quantile(xs, 0.25), high: quantile(xs, 0.75) });
const nextFrame = () => new Promise((r) => setTimeout(r, 0));

type TimerExt = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };

/** ms for `draws` draws, by the GPU's clock (null when the query was disjoint: dropped). */
async function timed(gl: WebGL2RenderingContext, ext: TimerExt, draw: () => void, signal?: AbortSignal): Promise<number | null> {
  const q = gl.createQuery()!;
  gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
  draw();
  gl.endQuery(ext.TIME_ELAPSED_EXT);
  while (!gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) {
    await nextFrame();
    // A lost context never makes the result available; a restored one does not know this query.
    if (signal?.aborted || gl.isContextLost()) throw new MeasurementAborted('the WebGL context was lost while measuring');
  }
  const ns = gl.getQueryParameter(q, gl.QUERY_RESULT) as number;
  const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
  gl.deleteQuery(q);
  return disjoint ? null : ns / 1e6;
}

/** ms for `draws` draws, by the wall clock up to a 1-pixel readPixels, which waits for the GPU. */
function wall(gl: WebGL2RenderingContext, draw: () => void): number {
  const px = new Uint8Array(4);
  const t0 = performance.now();
  draw();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return performance.now() - t0;
}

/**
 * The cost of each case, drawn `draws` times per sample into a size × size target, the cases
 * interleaved round by round (ABC ABC …) so that drift hits them alike; per case the median and
 * interquartile range of its samples, and of its ratio to the big path (`cases[1]`) paired
 * within each round. `wallClock` times to a finished frame even where the GPU timer exists (to
 * cross-check it). `signal` (aborted when the context is lost) stops it with MeasurementAborted.
 */
export async function measureCosts(
  renderer: WebGLRenderer,
  cases: CostCase[],
  { size = 256, rounds = 15, draws = 4, wallClock = false, signal }: { size?: number; rounds?: number; draws?: number; wallClock?: boolean; signal?: AbortSignal } = {},
): Promise<CostTable> {
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const ext = wallClock ? null : (gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerExt | null);
  const target = new WebGLRenderTarget(size, size);
  const camera = new OrthographicCamera();
  const quad = fullScreenQuad();
  const scene = new Scene().add(quad);
  const materials = cases.map((c) => branchMaterial(c.shader));
  // perRound[round][case]: ms per draw, null where the GPU query was disjoint.
  const perRound: (number | null)[][] = [];
  const previous = renderer.getRenderTarget();
  const check = () => {
    if (signal?.aborted || gl.isContextLost()) throw new MeasurementAborted('the WebGL context was lost while measuring');
  };
  // The target is bound only while this measurement draws: between its awaits the page draws its picture to the canvas.
  const into = <T>(f: () => T): T => {
    renderer.setRenderTarget(target);
    try {
      return f();
    } finally {
      renderer.setRenderTarget(previous);
    }
  };
  try {
    // Compiled in parallel first (three's compileAsync, KHR_parallel_shader_compile): the
    // warm-up round then does not block the page on each program's link.
    for (const m of materials) {
      quad.material = m;
      await into(() => renderer.compileAsync(scene, camera));
      check();
    }
    for (let round = -1; round < rounds; round++) {
      const row: (number | null)[] = cases.map(() => null);
      // ABCDE then EDCBA: a drift within a round hits every case alike over two rounds.
      for (const i of cases.map((_, k) => (round % 2 ? cases.length - 1 - k : k))) {
        quad.material = materials[i];
        const draw = () => {
          for (let d = 0; d < draws; d++) renderer.render(scene, camera);
        };
        check();
        if (round < 0) {
          // warms up, untimed, one case a task: a CPU rasteriser builds each program's pipeline at its first draw
          into(() => wall(gl, () => renderer.render(scene, camera)));
          await nextFrame();
          continue;
        }
        // The query's result is awaited with the target unbound: the GPU's clock counted only the draws.
        const ms = ext ? await into(() => timed(gl, ext, draw, signal)) : into(() => wall(gl, draw));
        check();
        row[i] = ms === null ? null : ms / draws;
        await nextFrame();
      }
      if (round >= 0) perRound.push(row);
    }
  } finally {
    materials.forEach((m) => m.dispose());
    quad.geometry.dispose();
    target.dispose();
  }
  const rows = cases.map((c, i) => {
    const samples = perRound.map((r) => r[i]).filter((x): x is number => x !== null);
    const ratios = perRound.filter((r) => r[i] !== null && r[1] !== null && r[1] > 0).map((r) => r[i]! / r[1]!);
    const ms = spreadOf(samples);
    return { name: c.name, samples, median: ms.median, ms, ratio: spreadOf(ratios) };
  });
  return { rows, source: ext ? 'timer query' : 'frame time', size, draws, rounds };
}

/** The ways the lecture orders, each cheaper than the next (by the median of its paired ratios): the table's verdict. */
export const VERDICT_ORDER = [
  { cheaper: 0, dearer: 2, why: 'the small path everywhere is cheaper than the halves' },
  { cheaper: 2, dearer: 3, why: 'the halves (groups that agree run one path) are cheaper than every other pixel (every group runs both)' },
  { cheaper: 2, dearer: 4, why: 'the if on halves is cheaper than the built-ins on halves (which compute both paths everywhere)' },
] as const;

/** Which of the lecture's orderings the table shows (true: holds), in words. */
export function verdictOf(t: CostTable): { holds: boolean; why: string }[] {
  return VERDICT_ORDER.map((v) => ({ holds: t.rows[v.cheaper].ratio.median < t.rows[v.dearer].ratio.median, why: v.why }));
}

/** The lecture's comparison: one path everywhere, both paths by a branch (coherent and divergent), and by built-ins. */
export function lectureCases(work: number): CostCase[] {
  const s = (variant: BranchShader['variant'], everyOtherPixel: boolean, bigPath: boolean): BranchShader => ({ variant, everyOtherPixel, work, bigPath });
  return [
    { name: 'small path only (if on a uniform, false)', shader: s('if on a uniform', false, false) },
    { name: 'big path only (if on a uniform, true)', shader: s('if on a uniform', false, true) },
    { name: 'if on a pixel value — halves', shader: s('if on a pixel value', false, true) },
    { name: 'if on a pixel value — every other pixel', shader: s('if on a pixel value', true, true) },
    { name: 'built-ins (step, mix) — halves', shader: s('built-ins (step, mix)', false, true) },
  ];
}
