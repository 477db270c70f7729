import { Vector4, type Camera, type Material, type Object3D, type WebGLRenderer, type WebGLRenderTarget } from 'three';

export interface OneDraw {
  scene: Object3D;
  camera: Camera;
  target: WebGLRenderTarget | null;
  items: [Object3D & { material?: Material | Material[] }, Material | Material[]][];
  shown: Set<Object3D>;
}

/**
 * Draws `only` (with the material it had at the recorded draw) and nothing else of the draw's
 * scene, into one pixel of its target, and waits for it (finish). On SwiftShader a program's
 * first draw is the costly part after its link (the pipeline, the textures' first upload, the
 * shadow pass's own programs): made here, object by object, a task at a time, the page's first
 * real frame finds it done. Every state it touches is put back before it returns.
 */
export function drawOnce(renderer: WebGLRenderer, draw: OneDraw, only: Object3D): void {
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
