import type { Camera, Material, Object3D, WebGLRenderTarget } from 'three';

// What the stages of a compile pass (compilePass.ts, firstUploads.ts, drawOnce.ts) share: the
// draws a frame asked for, as they were then, and how a stage yields.

export type Program = { isReady(): boolean; getUniforms(): unknown };
export type Renderable = Object3D & { material?: Material | Material[] };

/** One draw the page's frame asked for: what it would have drawn with, as it was at that moment. */
export interface Draw {
  scene: Object3D;
  camera: Camera;
  target: WebGLRenderTarget | null;
  /** Each renderable object with the material(s) it had then (a page may swap materials between two draws). */
  items: [Renderable, Material | Material[]][];
  /** The objects the draw would show (visible, as are all their parents). */
  shown: Set<Object3D>;
}

export interface PassState {
  phase: 'programs' | 'textures' | 'draws';
  ready: number;
  total: number;
  cancelled: boolean;
}

/** A task's work before it yields (besides the one program or texture it must do whole). */
export const TASK_BUDGET_MS = 30;

export const isRenderable = (o: Object3D): o is Renderable => {
  const r = o as Renderable & { isMesh?: boolean; isPoints?: boolean; isLine?: boolean; isSprite?: boolean };
  return !!(r.isMesh || r.isPoints || r.isLine || r.isSprite) && !!r.material;
};

/** The next task of the event loop (a timeout: the browser may paint the progress line between two). */
export const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * What decides a material's program, as far as can be told without compiling it: materials
 * with the same key almost always share one, so the progress line counts keys, not materials.
 */
export function programKey(m: Material, o: Object3D): string {
  const x = m as Material & { defines?: Record<string, unknown>; customProgramCacheKey(): string };
  const obj = o as Object3D & { isSkinnedMesh?: boolean; isInstancedMesh?: boolean; morphTargetInfluences?: number[] };
  return [m.type, x.customProgramCacheKey(), JSON.stringify(x.defines ?? {}), obj.isSkinnedMesh, obj.isInstancedMesh, !!obj.morphTargetInfluences, o.receiveShadow].join('|');
}

export function snapshot(scene: Object3D, camera: Camera, target: WebGLRenderTarget | null): Draw {
  const items: Draw['items'] = [];
  scene.traverse((o) => {
    if (isRenderable(o)) items.push([o, o.material!]);
  });
  const shown = new Set<Object3D>();
  scene.traverseVisible((o) => shown.add(o));
  return { scene, camera, target, items, shown };
}

/** A material slot's materials. */
export const materialsOf = (m: Material | Material[]): Material[] => (Array.isArray(m) ? m : [m]);
