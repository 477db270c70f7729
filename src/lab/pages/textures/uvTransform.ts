import type { Texture } from 'three';

/**
 * The page's repeat / offset / rotation on a texture it owns (texture.repeat, .offset,
 * .rotation about the centre). On the square planes texels stay square whatever the image's
 * aspect; the sphere's uv is 2:1 already.
 */
export function setUvTransform(tex: Texture, p: { repeat: number; offset: number; rotation: number; probe: string }): void {
  const img = tex.image as { width?: number; height?: number } | null;
  const aspect = p.probe !== 'sphere' && img?.width && img.height ? img.width / img.height : 1;
  tex.repeat.set(p.repeat, p.repeat * aspect);
  tex.offset.set(p.offset, p.offset);
  tex.center.set(0.5, 0.5);
  tex.rotation = p.rotation;
}
