// The loop guard on the harness page: every built-in exercise solution drawn by the
// exercises' own grader as written and guarded (the pictures must be the same), and the
// check draw of one fragment shader timed (what the budget was chosen from).
import { Mesh, OrthographicCamera, PlaneGeometry, Scene, ShaderMaterial, WebGLRenderTarget } from 'three';
import { guardStage } from '../../../../src/course/guard/guardShader';
import { readGuardPicture, type GuardReading } from '../../../../src/course/guard/checkPicture';
import { BUILT_IN } from '../../../../src/course/sets';
const EXERCISES = BUILT_IN.exercises;
import { Grader } from '../../../../src/course/grader';
import { grade } from '../../../../src/course/grading';
import { renderer } from '../../../../tools/page/gl';

export interface SolutionDiff {
  id: string;
  views: number;
  /** Largest channel difference between the two pictures of a view, /255, over all views. */
  max: number;
  /** Pixels that differ from the clear colour in the unguarded pictures (the test asserts they draw something). */
  drawn: number;
  loops: number;
}

export function guardSolutionDiffs(): SolutionDiff[] {
  const grader = new Grader();
  try {
    return EXERCISES.map((ex) => {
      const v = guardStage(ex.solution.vertex, 'vertex');
      const f = guardStage(ex.solution.fragment, 'fragment');
      // as written, and as the grader draws it (guarded, with its check draw first)
      const plain = grader.shaderPictures(ex, ex.solution, { guard: false });
      const guarded = grader.shaderPictures(ex, ex.solution);
      if (!plain.ok) throw new Error(`${ex.id}: the solution does not compile: ${JSON.stringify(plain)}`);
      if (!guarded.ok) throw new Error(`${ex.id}: the guarded solution was not drawn: ${JSON.stringify(guarded)}`);
      let max = 0;
      let drawn = 0;
      plain.pictures.forEach((p, i) => {
        const q = guarded.pictures[i].data;
        for (let k = 0; k < p.data.length; k++) {
          max = Math.max(max, Math.abs(p.data[k] - q[k]));
          if (k % 4 === 3 && p.data[k] !== 0) drawn++;
        }
      });
      return { id: ex.id, views: plain.pictures.length, max, drawn, loops: v.loops + f.loops };
    });
  } finally {
    grader.dispose();
  }
}

/** Every built-in solution graded as the page grades it (the guard on): what the grader said. */
export function guardSolutionGrades(): { id: string; kind: string; pass: boolean; said: string }[] {
  const grader = new Grader();
  try {
    return EXERCISES.map((ex) => {
      const o = grade(grader, { setKey: 'built-in', ex }, ex.solution);
      if (o.kind === 'verdict') return { id: ex.id, kind: o.kind, pass: o.verdict.pass, said: o.verdict.summary };
      return { id: ex.id, kind: o.kind, pass: false, said: o.kind === 'refused' ? o.message : o.failure.log };
    });
  } finally {
    grader.dispose();
  }
}

const VERTEX = 'varying vec2 vUv;\nvoid main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }';

/** Draws `fragment` (guarded with `budget`) over a size×size check target, `tiles`×`tiles` draws; times the compile and each draw. */
export function guardCheckTiming(a: { fragment: string; size: number; budget: number; tiles?: number; uniforms?: Record<string, number> }): { compileMs: number; drawMs: number[]; reading: GuardReading } {
  const r = renderer(8, 8);
  const check = { value: true };
  const uniforms: Record<string, { value: unknown }> = { slGuardCheck: check };
  for (const [k, v] of Object.entries(a.uniforms ?? {})) uniforms[k] = { value: v };
  const material = new ShaderMaterial({
    vertexShader: guardStage(VERTEX, 'vertex', { budget: a.budget }).text,
    fragmentShader: guardStage(a.fragment, 'fragment', { budget: a.budget }).text,
    uniforms,
  });
  const scene = new Scene();
  scene.add(new Mesh(new PlaneGeometry(2, 2), material));
  const camera = new OrthographicCamera();
  const target = new WebGLRenderTarget(a.size, a.size);
  const gl = r.getContext();
  const one = new Uint8Array(4);
  r.setRenderTarget(target);
  let t = performance.now();
  r.compile(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
  const compileMs = performance.now() - t;
  const tiles = a.tiles ?? 1;
  const step = a.size / tiles;
  const drawMs: number[] = [];
  const pixels = new Uint8Array(a.size * a.size * 4);
  r.setClearColor(0, 0);
  r.clear();
  for (let ty = 0; ty < tiles; ty++)
    for (let tx = 0; tx < tiles; tx++) {
      t = performance.now();
      target.scissor.set(tx * step, ty * step, step, step);
      target.scissorTest = tiles > 1;
      r.setRenderTarget(target);
      r.render(scene, camera);
      gl.readPixels(tx * step, ty * step, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one); // waits for the draw
      drawMs.push(performance.now() - t);
    }
  r.readRenderTargetPixels(target, 0, 0, a.size, a.size, pixels);
  r.setRenderTarget(null);
  target.dispose();
  material.dispose();
  return { compileMs, drawMs, reading: readGuardPicture(pixels) };
}

/** `fragment` drawn as written and guarded (check off) over a size×size target: the largest channel difference /255, and how many pixels are not black. */
export function guardPictureDiff(a: { fragment: string; size: number; uniforms?: Record<string, number> }): { max: number; lit: number; loops: number } {
  const r = renderer(8, 8);
  const target = new WebGLRenderTarget(a.size, a.size);
  const camera = new OrthographicCamera();
  const draw = (vertexShader: string, fragmentShader: string) => {
    const uniforms: Record<string, { value: unknown }> = { slGuardCheck: { value: false } };
    for (const [k, v] of Object.entries(a.uniforms ?? {})) uniforms[k] = { value: v };
    const material = new ShaderMaterial({ vertexShader, fragmentShader, uniforms });
    const scene = new Scene();
    scene.add(new Mesh(new PlaneGeometry(2, 2), material));
    r.setRenderTarget(target);
    r.setClearColor(0, 0);
    r.clear();
    r.render(scene, camera);
    const px = new Uint8Array(a.size * a.size * 4);
    r.readRenderTargetPixels(target, 0, 0, a.size, a.size, px);
    r.setRenderTarget(null);
    material.dispose();
    return px;
  };
  const f = guardStage(a.fragment, 'fragment');
  const plain = draw(VERTEX, a.fragment);
  const guarded = draw(guardStage(VERTEX, 'vertex').text, f.text);
  target.dispose();
  let max = 0;
  let lit = 0;
  for (let i = 0; i < plain.length; i++) max = Math.max(max, Math.abs(plain[i] - guarded[i]));
  for (let i = 0; i < plain.length; i += 4) if (plain[i] + plain[i + 1] + plain[i + 2] > 0) lit++;
  return { max, lit, loops: f.loops };
}
