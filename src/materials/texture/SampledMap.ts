import type { Texture } from 'three';
import { mipColorTexture } from '../../textures/mipColors';
import { applyOverrides, copySampler, imageSize, overridesNothing, type SamplerOverrides } from './samplerSettings';

/**
 * Decides which texture the shader samples for a map, without ever modifying the map:
 *  - no overrides: the map itself;
 *  - sampler overrides: a copy the material owns (Texture.copy shares the map's Source,
 *    so it is the same image), re-synced whenever the map's version changes;
 *  - 'mipColors': a coloured mip chain of the map's size, with the map's effective
 *    sampler settings, so it shows the levels this map would be read at.
 * The uv transform always comes from the map itself (texture.matrix).
 */
export class SampledMap {
  private copy: Texture | null = null;
  private copyOf: Texture | null = null;
  private copyVersion = -1;
  private copyKey = '';
  private colors: Texture | null = null;

  resolve(map: Texture | null, o: SamplerOverrides, mipColors: boolean): Texture | null {
    if (!map) return null;
    if (mipColors) return this.mipColors(map, o);
    if (overridesNothing(o)) return map;
    const key = `${o.magFilter}|${o.minFilter}|${o.wrap}|${o.anisotropy}`;
    if (this.copyOf !== map) {
      // A fresh clone per map: the copy must be of the map's own class (a DataTexture
      // uploads from .data, an image texture from the element or bitmap).
      this.copy?.dispose();
      this.copy = map.clone();
      this.copyVersion = -1;
    }
    if (this.copyOf !== map || this.copyVersion !== map.version || this.copyKey !== key) {
      // copy() takes the map's image, mip-maps, format and colour space, and bumps version (re-upload).
      this.copy!.copy(map);
      applyOverrides(this.copy!, o);
      this.copyOf = map;
      this.copyVersion = map.version;
      this.copyKey = key;
    }
    return this.copy;
  }

  private mipColors(map: Texture, o: SamplerOverrides): Texture | null {
    const size = imageSize(map) ?? { width: 256, height: 256 };
    const img = this.colors?.image as { width: number; height: number } | undefined;
    if (!this.colors || img?.width !== size.width || img?.height !== size.height) {
      this.colors?.dispose();
      this.colors = mipColorTexture(size.width, size.height);
    }
    const fromMap = copySampler(this.colors, map);
    const fromOptions = applyOverrides(this.colors, o);
    if (fromMap || fromOptions) this.colors.needsUpdate = true;
    return this.colors;
  }

  dispose(): void {
    this.copy?.dispose();
    this.colors?.dispose();
    this.copy = this.copyOf = this.colors = null;
    this.copyVersion = -1;
  }
}
