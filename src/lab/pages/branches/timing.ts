import { OrthographicCamera, Scene, WebGLRenderTarget, type WebGLRenderer } from 'three';
import { branchMaterial, fullScreenQuad, type BranchShader } from './shaders';

/** One measured way of choosing the path. */
export interface CostCase {
  name: string;
  shader: BranchShader;
}
export interface CostRow {
  name: string;
  /** ms per full-screen draw, one per round. */
  samples: number[];
  median: number;
}
export interface CostTable {
  rows: CostRow[];
  /** GPU time from EXT_disjoint_timer_query_webgl2 where the context offers it, else wall time to a finished frame. */
  source: 'timer query' | 'frame time';
  size: number;
  draws: number;
}

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const nextFrame = () => new Promise((r) => setTimeout(r, 0));

type TimerExt = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };

/** ms for `draws` draws, by the GPU's clock (null when the query was disjoint: dropped). */
async function timed(gl: WebGL2RenderingContext, ext: TimerExt, draw: () => void): Promise<number | null> {
  const q = gl.createQuery()!;
  gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
  draw();
  gl.endQuery(ext.TIME_ELAPSED_EXT);
  while (!gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) await nextFrame();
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
 * interleaved round by round (ABC ABC …) so that drift hits them alike; medians per case.
 * `wallClock` times to a finished frame even where the GPU timer exists (to cross-check it).
 */
export async function measureCosts(renderer: WebGLRenderer, cases: CostCase[], { size = 256, rounds = 9, draws = 4, wallClock = false } = {}): Promise<CostTable> {
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const ext = wallClock ? null : (gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerExt | null);
  const target = new WebGLRenderTarget(size, size);
  const camera = new OrthographicCamera();
  const quad = fullScreenQuad();
  const scene = new Scene().add(quad);
  const materials = cases.map((c) => branchMaterial(c.shader));
  const samples = cases.map((): number[] => []);
  const previous = renderer.getRenderTarget();
  renderer.setRenderTarget(target);
  try {
    for (let round = -1; round < rounds; round++) {
      for (let i = 0; i < cases.length; i++) {
        quad.material = materials[i];
        const draw = () => {
          for (let d = 0; d < draws; d++) renderer.render(scene, camera);
        };
        if (round < 0) {
          wall(gl, draw); // compiles and warms up, untimed
          continue;
        }
        const ms = ext ? await timed(gl, ext, draw) : wall(gl, draw);
        if (ms !== null) samples[i].push(ms / draws);
        await nextFrame();
      }
    }
  } finally {
    renderer.setRenderTarget(previous);
    materials.forEach((m) => m.dispose());
    quad.geometry.dispose();
    target.dispose();
  }
  return { rows: cases.map((c, i) => ({ name: c.name, samples: samples[i], median: median(samples[i]) })), source: ext ? 'timer query' : 'frame time', size, draws };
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
