import { Vector4, type Object3D, type WebGLRenderer } from 'three';
import { materialsOf, nextTask, programKey, TASK_BUDGET_MS, type Draw, type PassState } from './passDraws';


/**
 * Draws `only` (with the material it had at the recorded draw) and nothing else of the draw's
 * scene, into one pixel of its target, and waits for it (finish). On SwiftShader a program's
 * first draw is the costly part after its link (the pipeline, the textures' first upload, the
 * shadow pass's own programs): made here, object by object, a task at a time, the page's first
 * real frame finds it done. Every state it touches is put back before it returns.
 */
export function drawOnce(renderer: WebGLRenderer, draw: Draw, only: Object3D): void {
  const saved = draw.items.map(([o]) => [o, o.visible, o.material] as const);
  const target = draw.target;
  const before = renderer.getRenderTarget();
  const shadowsDue = renderer.shadowMap.needsUpdate;
  const scissorTest = renderer.getScissorTest();
  const scissor = renderer.getScissor(new Vector4());
  const rtScissor = target ? [target.scissor.clone(), target.scissorTest] as const : null;
  try {
    for (const [o, m] of draw.items) {
      o.visible = o === only;
      o.material = m;
    }
    renderer.setRenderTarget(target);
    if (target) {
      target.scissor.set(0, 0, 1, 1);
      target.scissorTest = true;
      renderer.setRenderTarget(target);
    } else {
      renderer.setScissorTest(true);
      renderer.setScissor(0, 0, 1, 1);
    }
    renderer.render(draw.scene, draw.camera);
    renderer.getContext().finish();
  } finally {
    for (const [o, visible, material] of saved) {
      o.visible = visible;
      o.material = material;
    }
    if (target && rtScissor) {
      target.scissor.copy(rtScissor[0]);
      target.scissorTest = rtScissor[1];
    } else {
      renderer.setScissor(scissor);
      renderer.setScissorTest(scissorTest);
    }
    renderer.setRenderTarget(before);
    renderer.shadowMap.needsUpdate = shadowsDue;
  }
}

/**
 * Then each shown object drawn once, alone, into one pixel (drawOnce), as many a task as fit
 * TASK_BUDGET_MS: what a program's first draw costs besides its link is paid a task at a time.
 * Objects of one draw that share a program and a geometry layout are drawn once for all.
 */
export async function drawEachOnce(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const work = draws.flatMap((d) => {
    const seen = new Set<string>();
    return d.items
      .filter(([o, m]) => {
        if (!d.shown.has(o)) return false;
        const key = [materialsOf(m).map((x) => programKey(x, o)).join(','), Object.keys((o as Object3D & { geometry?: { attributes: object } }).geometry?.attributes ?? {}).join(','), o.castShadow].join(' ');
        if (seen.has(key)) return false;
        seen.add(key);
        return true;
      })
      .map(([o]) => [d, o] as const);
  });
  Object.assign(state, { phase: 'draws', ready: 0, total: work.length });
  let started = performance.now();
  for (const [draw, object] of work) {
    if (state.cancelled) return;
    drawOnce(renderer, draw, object);
    state.ready++;
    if (performance.now() - started > TASK_BUDGET_MS) {
      await nextTask();
      started = performance.now();
    }
  }
}

