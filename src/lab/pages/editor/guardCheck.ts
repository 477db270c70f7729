import { Color, Vector2, Vector4, type Camera, type Scene, type WebGLRenderer } from 'three';
import { guardVerdict, readGuardPicture } from '../../../course/guard/checkPicture';
import { GUARD_BUDGET, guardStage } from '../../../course/guard/guardShader';
import { guardLoops } from '../../../course/guard/loopGuard';
import { withLineNumbers } from '../../core/glslErrors';
import type { Sources } from './compiler';
import type { Stage } from './state';

// Every program the page compiles from the user's text is guarded (src/course/guard): its
// loops stop after a budget per vertex and per pixel, and before the view draws a new
// program (or new uniform values) at full size, a small check draw reads back what the
// loops did. Figures (SwiftShader, 2 busy cores): a loop iteration of `a += sin(a + x)`
// costs 15–60 ns a pixel, so the check of a never-ending loop, 32×32 pixels at 1024
// iterations, takes 25–200 ms, and a full view (~0.5 M pixels) can afford about 20
// iterations a pixel (1e7 a frame, 0.15–0.6 s): hence the frame limit below. Drawing the
// check in tiles was measured too (guard.test.ts's figures): it shortens the longest task
// but costs more in all (each tile runs every vertex again), and no tiling bounds a pixel
// whose loop never ends; with the guard, one small draw is already short.

/** A vertex's budget: a mesh has thousands of vertices (the torus knot 7 300), all run at every check and frame. */
export const VERTEX_GUARD_BUDGET = 256;
export const FRAGMENT_GUARD_BUDGET = GUARD_BUDGET;
/** Loop iterations a frame of the view may run, estimated from the check. */
export const FRAME_ITERATION_LIMIT = 10_000_000;
/** The check draw's width in pixels (its height follows the view's shape). */
export const CHECK_WIDTH = 32;

/** The uniform object every guarded program of the page reads (true only during the check draw). */
export const GUARD_CHECK = { value: false };

const budgetOf = (stage: Stage) => (stage === 'vertex' ? VERTEX_GUARD_BUDGET : FRAGMENT_GUARD_BUDGET);

/** The text three compiles for a stage of the user's: guarded, its lines numbered as the user's. */
export const guardedText = (text: string, stage: Stage): string => guardStage(text, stage, { budget: budgetOf(stage), numberLines: withLineNumbers }).text;

export interface GuardProblem {
  stage: Stage;
  message: string;
  /** Where to mark it: the lines of that stage's loops. */
  lines: number[];
}

/** Loops the guard could not rewrite: refused before anything draws them. */
export function unguardedProblem(sources: Sources): GuardProblem | null {
  for (const stage of ['fragment', 'vertex'] as const) {
    const r = guardLoops(sources[stage]);
    if (r.unguarded.length) return { stage, message: `The ${stage} shader was not run: ${r.unguarded.map((u) => u.reason).join('; ')}.`, lines: r.unguarded.map((u) => u.line) };
  }
  return null;
}

/** Resolves once the GPU process has done every command issued so far (a fence polled between tasks: the page answers meanwhile). */
function gpuDone(gl: WebGL2RenderingContext): Promise<void> {
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0)!;
  gl.flush();
  return new Promise((resolve, reject) => {
    const poll = () => {
      const status = gl.clientWaitSync(sync, 0, 0);
      if (status === gl.TIMEOUT_EXPIRED) return void setTimeout(poll, 4);
      gl.deleteSync(sync);
      if (status === gl.WAIT_FAILED) reject(new Error('the GPU did not answer (the WebGL context was lost?)'));
      else resolve();
    };
    poll();
  });
}

/**
 * Reads `width`×`height` pixels of the canvas without waiting for the GPU: into a pixel
 * buffer, read once the fence behind it has passed, so that the page answers while the GPU
 * process draws (a synchronous readPixels would hold the page for the whole draw).
 */
async function readPixelsLater(gl: WebGL2RenderingContext, width: number, height: number): Promise<Uint8Array> {
  const buffer = gl.createBuffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, width * height * 4, gl.STREAM_READ);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, 0);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  try {
    await gpuDone(gl);
    const pixels = new Uint8Array(width * height * 4);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, pixels);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    return pixels;
  } finally {
    gl.deleteBuffer(buffer);
  }
}

/**
 * The check: the program compiled off the page's thread (three's compileAsync, then a fence;
 * three's onShaderError fires at the check's draw), then the
 * scene drawn small (CHECK_WIDTH device pixels wide) into the corner of the view's own
 * canvas with GUARD_CHECK on and read back without waiting. The canvas, not a render
 * target, so that the program is the view's own (three keys a program by its output: a
 * target would make it compile a second one). The view must not draw meanwhile (the
 * session pauses it) and draws over the corner after. Says what was too long, or null.
 */
export function createGuardCheck(renderer: WebGLRenderer, scene: Scene, camera: Camera) {
  const clear = new Color();
  const viewport = new Vector4();
  let gone = false;
  const draw = (width: number, height: number): Promise<Uint8Array> => {
    const ratio = renderer.getPixelRatio();
    const background = scene.background;
    const alpha = renderer.getClearAlpha();
    renderer.getClearColor(clear);
    renderer.getViewport(viewport);
    try {
      scene.background = null;
      renderer.setRenderTarget(null);
      renderer.setClearColor(0x000000, 0);
      renderer.setViewport(0, 0, width / ratio, height / ratio);
      renderer.setScissor(0, 0, width / ratio, height / ratio);
      renderer.setScissorTest(true);
      GUARD_CHECK.value = true;
      renderer.clear();
      renderer.render(scene, camera);
      return readPixelsLater(renderer.getContext() as WebGL2RenderingContext, width, height);
    } finally {
      GUARD_CHECK.value = false;
      renderer.setScissorTest(false);
      renderer.setViewport(viewport);
      renderer.setClearColor(clear, alpha);
      scene.background = background;
    }
  };
  return {
    async run(sources: Sources): Promise<GuardProblem | null> {
      // Without KHR_parallel_shader_compile (SwiftShader has none), three's first use of a
      // program asks for its link status, which waits for the compile: wait on a fence first.
      await renderer.compileAsync(scene, camera);
      await gpuDone(renderer.getContext() as WebGL2RenderingContext);
      if (gone) throw new Error('the page was left');
      const buffer = renderer.getDrawingBufferSize(new Vector2());
      const width = Math.min(CHECK_WIDTH, buffer.x);
      const height = Math.max(1, Math.min(buffer.y, Math.round((width * buffer.y) / Math.max(1, buffer.x))));
      const reading = readGuardPicture(await draw(width, height));
      const stage: Stage = reading.vertexTripped ? 'vertex' : 'fragment';
      const message = guardVerdict(reading, {
        budget: budgetOf(stage),
        frameIterations: (reading.totalIterations * buffer.x * buffer.y) / (width * height),
        frameLimit: FRAME_ITERATION_LIMIT,
      });
      return message ? { stage, message, lines: guardLoops(sources[stage]).lines } : null;
    },
    dispose() {
      gone = true;
    },
  };
}
