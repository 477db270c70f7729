import {
  CubeReflectionMapping,
  CubeRefractionMapping,
  EquirectangularReflectionMapping,
  EquirectangularRefractionMapping,
  PMREMGenerator,
  type CubeTexture,
  type Texture,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';

interface Converted {
  target: WebGLRenderTarget;
  version: number;
}
const perRenderer = new WeakMap<WebGLRenderer, { generator: PMREMGenerator; maps: WeakMap<Texture, Converted> }>();

const ready = (t: Texture, cube: boolean): boolean => {
  const image = t.image as { height?: number; length?: number } | (HTMLImageElement | null)[] | undefined;
  if (!image) return false;
  return cube ? Array.isArray(image) && image.length === 6 && image.every(Boolean) : (image as { height?: number }).height! > 0;
};

/**
 * scene.environment as MeshPhongMaterial sees it: the renderer pre-filters it into a PMREM
 * (WebGLEnvironments.getPMREM) for three's own materials only, so ours makes the same one
 * with three's PMREMGenerator, once per texture and renderer (again when the texture changes).
 * null while the image is still loading, as three does.
 */
export function environmentPMREM(renderer: WebGLRenderer, texture: Texture | null): Texture | null {
  if (!texture) return null;
  if ((texture as Texture & { isPMREMTexture?: boolean }).isPMREMTexture) return texture;
  const equirect = texture.mapping === EquirectangularReflectionMapping || texture.mapping === EquirectangularRefractionMapping;
  const cube = texture.mapping === CubeReflectionMapping || texture.mapping === CubeRefractionMapping;
  if (!equirect && !cube) return texture;
  let r = perRenderer.get(renderer);
  if (!r) perRenderer.set(renderer, (r = { generator: new PMREMGenerator(renderer), maps: new WeakMap() }));
  const hit = r.maps.get(texture);
  if (hit && hit.version === texture.version) return hit.target.texture;
  if (!ready(texture, cube)) return hit?.target.texture ?? null;
  const target = equirect ? r.generator.fromEquirectangular(texture, hit?.target as never) : r.generator.fromCubemap(texture as CubeTexture, hit?.target as never);
  r.maps.set(texture, { target, version: texture.version });
  return target.texture;
}
