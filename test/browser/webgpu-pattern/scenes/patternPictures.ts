// One pattern plane (tools/page/patternPlane.ts, the pattern tests' views) drawn by WebGLRenderer
// with PatternMaterial and by WebGPURenderer with PatternNodeMaterial, to the canvas (8-bit sRGB).
import { Fog } from 'three';
import { PatternMaterial } from '../../../../src/materials/PatternMaterial';
import { PatternNodeMaterial } from '../../../../src/webgpu/PatternNodeMaterial';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { patternBuildPlane, type PlaneSceneArgs } from '../../../../tools/page/patternPlane';
import { rendererFor, type Backend } from '../renderers';
import { renderCanvas } from '../../webgpu/readCanvas';

/** The plane's view, under three's linear fog [colour, near, far] where `fog` is given. */
type Args = PlaneSceneArgs & { fog?: [number, number, number] };

function plane(args: Args) {
  const s = patternBuildPlane(args);
  if (args.fog) s.scene.fog = new Fog(...args.fog);
  return s;
}

/** WebGLRenderer, PatternMaterial. */
export function patternPictureGL(args: Args): EncodedPixels {
  const s = plane(args);
  const material = new PatternMaterial(args.material);
  s.mesh.material = material;
  const pixels = renderPixels(renderer(args.width, args.height), s.scene, s.camera);
  material.dispose();
  s.mesh.geometry.dispose();
  return pixels;
}

/** WebGPURenderer on a backend, PatternNodeMaterial with the same options. */
export async function patternPictureNode(args: Args & { backend: Backend }): Promise<EncodedPixels> {
  const r = await rendererFor(args.backend);
  r.setSize(args.width, args.height, false);
  const s = plane(args);
  const material = new PatternNodeMaterial(args.material);
  s.mesh.material = material;
  const pixels = renderCanvas(r, s.scene, s.camera);
  material.dispose();
  s.mesh.geometry.dispose();
  return pixels;
}
