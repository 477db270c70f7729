// The shadowed, fogged scene (tools/page/shadowFogScene) drawn by WebGLRenderer with
// PhongModelMaterial and by WebGPURenderer with PhongModelNodeMaterial, three's PCF shadow maps on both.
import { PCFShadowMap } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PhongModelNodeMaterial } from '../../../../src/webgpu/PhongModelNodeMaterial';
import { webglShadowFilter } from '../../../../src/webgpu/webglShadowFilter';
import { buildShadowFogScene, type ShadowFogSpec } from '../../../../tools/page/shadowFogScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

type Args = { spec: ShadowFogSpec; material: Record<string, unknown> };

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/** WebGLRenderer, PhongModelMaterial; the page's shared renderer gets its shadow map back off. */
export function renderWebGLShadowFog(args: Args) {
  const r = renderer(args.spec.size, args.spec.size);
  const { scene, camera, dispose } = buildShadowFogScene(args.spec, new PhongModelMaterial(args.material));
  r.shadowMap.enabled = true;
  r.shadowMap.type = PCFShadowMap;
  try {
    return renderPixels(r, scene, camera);
  } finally {
    r.shadowMap.enabled = false;
    dispose();
  }
}

/**
 * WebGPURenderer on a backend, PhongModelNodeMaterial; the lights' shadows filtered by three's PCF
 * filter node, or by ours that takes WebGL's taps (`filter: 'webgl'`, src/webgpu/webglShadowFilter).
 */
export async function renderNodeShadowFog(args: Args & { backend: Backend; filter?: 'three' | 'webgl' }) {
  const r = await gpuRenderer(args.backend, args.spec.size, args.spec.size);
  const { scene, camera, casters, dispose } = buildShadowFogScene(args.spec, new PhongModelNodeMaterial(args.material));
  if (args.filter === 'webgl') for (const light of casters) Object.assign(light.shadow, { filterNode: webglShadowFilter });
  r.shadowMap.enabled = true;
  r.shadowMap.type = PCFShadowMap;
  try {
    // three's light and shadow nodes refresh on the renderer's animation frame: draw once, then read the next
    await nextFrame();
    renderCanvas(r, scene, camera);
    await nextFrame();
    return renderCanvas(r, scene, camera);
  } finally {
    r.shadowMap.enabled = false;
    dispose();
  }
}
