// A textured plane at a grazing angle (the pattern tests' grazing view) drawn by WebGLRenderer with
// TextureMaterial and by WebGPURenderer with TextureNodeMaterial, to the canvas (8-bit sRGB).
import { RepeatWrapping, type Material } from 'three';
import { TextureMaterial, type TextureMaterialOptions } from '../../../../src/materials/TextureMaterial';
import { TextureNodeMaterial } from '../../../../src/webgpu/TextureNodeMaterial';
import { checkerboardTexture } from '../../../../src/textures/checkerboard';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { patternBuildPlane, type PlaneView } from '../../../../tools/page/patternPlane';
import { rendererFor, type Backend } from '../renderers';
import { renderCanvas } from '../readCanvas';

export interface TexturePictureArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** The map's repeats over the plane. */
  repeat: number;
  material: Omit<TextureMaterialOptions, 'map'>;
}

function scene(args: TexturePictureArgs, make: (options: TextureMaterialOptions) => Material) {
  const map = checkerboardTexture({ size: 64, checks: 8 });
  map.wrapS = map.wrapT = RepeatWrapping;
  map.repeat.set(args.repeat, args.repeat);
  const s = patternBuildPlane(args);
  const material = make({ ...args.material, map });
  s.mesh.material = material;
  const done = () => {
    material.dispose();
    map.dispose();
    s.mesh.geometry.dispose();
  };
  return { s, done };
}

/** WebGLRenderer, TextureMaterial. */
export function texturePictureGL(args: TexturePictureArgs): EncodedPixels {
  const { s, done } = scene(args, (o) => new TextureMaterial(o));
  const pixels = renderPixels(renderer(args.width, args.height), s.scene, s.camera);
  done();
  return pixels;
}

/** WebGPURenderer on a backend, TextureNodeMaterial with the same options. */
export async function texturePictureNode(args: TexturePictureArgs & { backend: Backend }): Promise<EncodedPixels> {
  const r = await rendererFor(args.backend);
  r.setSize(args.width, args.height, false);
  const { s, done } = scene(args, (o) => new TextureNodeMaterial(o));
  const pixels = renderCanvas(r, s.scene, s.camera);
  done();
  return pixels;
}
