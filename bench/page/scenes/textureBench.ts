// Bench scenes for bench/textures.bench.ts: the cost of each filter / LOD mode, and (from
// tools/page/textureMinification.ts, shared with a test) the error of each filter under minification.
import { materialFor, textureOf } from '../../../tools/page/textureMinification';
import { textureBenchRenderer, textureGrazingView, textureTimeFrames } from '../../../tools/page/textureView';

export { textureMaxAnisotropy, textureMinificationErrors } from '../../../tools/page/textureMinification';

export async function textureFrameTimes(a: { mode: string; texture: string; size: number; frames: number }): Promise<number[]> {
  const r = textureBenchRenderer(a.size, a.size);
  const material = materialFor(a.mode, await textureOf(a.texture));
  const view = textureGrazingView(material);
  const times = textureTimeFrames(r, view.scene, view.camera, a.frames);
  view.dispose();
  material.dispose();
  return times;
}
