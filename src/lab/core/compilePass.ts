import type { Camera, Material, Object3D, WebGLRenderer } from 'three';

type Program = { isReady(): boolean };

/**
 * A frame drawn as a compile pass: every `renderer.render(scene, camera)` the page's frame asks
 * for starts compiling that scene's programs instead (three's compileAsync: with
 * KHR_parallel_shader_compile the browser compiles them off the main thread), and nothing is
 * drawn. The first real frame then finds every program linked, instead of blocking the main
 * thread on each link in turn (a page's mount was one task of a second or more).
 */
export function compilePass(renderer: WebGLRenderer, frame: () => void): { materials: Set<Material>; done: Promise<void> } {
  const materials = new Set<Material>();
  const waits: Promise<unknown>[] = [];
  const render = renderer.render;
  renderer.render = (scene: Object3D, camera: Camera) => {
    for (const m of renderer.compile(scene, camera)) materials.add(m);
    waits.push(renderer.compileAsync(scene, camera));
  };
  try {
    frame();
  } finally {
    renderer.render = render;
  }
  return { materials, done: Promise.all(waits).then(() => undefined) };
}

/** How many of `materials`' programs are linked (a disposed material counts as done). */
export function programsReady(renderer: WebGLRenderer, materials: Set<Material>): { ready: number; total: number } {
  const programs = new Set<Program | undefined>();
  for (const m of materials) programs.add((renderer.properties.get(m) as { currentProgram?: Program }).currentProgram);
  programs.delete(undefined);
  let ready = 0;
  for (const p of programs) if (p!.isReady()) ready++;
  return { ready, total: programs.size };
}
