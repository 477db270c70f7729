import { DataTexture, LinearFilter, LinearMipmapLinearFilter, NoColorSpace, RepeatWrapping, RGBAFormat, UnsignedByteType, type ColorSpace } from 'three';
import { toBytes, type TexImage } from '../reference/texture/image';

export interface DataTextureOptions {
  /**
   * NoColorSpace (default): the values are used as they are, which tests rely on.
   * SRGBColorSpace: the bytes are sRGB-encoded and the hardware decodes them.
   */
  colorSpace?: ColorSpace;
  /** 'generate' (default): the GPU builds the mip-maps; an array: these levels, level 0 first; 'none': level 0 only. */
  mipmaps?: 'generate' | 'none' | TexImage[];
}

/**
 * An RGBA8 THREE.DataTexture from a TexImage, set up like an image texture rather than
 * like three's DataTexture defaults (nearest, no mip-maps): repeat wrap, linear
 * magnification, trilinear minification (or linear when there are no mip-maps).
 */
export function createDataTexture(img: TexImage, options: DataTextureOptions = {}): DataTexture {
  const mip = options.mipmaps ?? 'generate';
  const tex = new DataTexture(toBytes(img), img.width, img.height, RGBAFormat, UnsignedByteType);
  tex.colorSpace = options.colorSpace ?? NoColorSpace;
  tex.wrapS = tex.wrapT = RepeatWrapping;
  tex.magFilter = LinearFilter;
  tex.minFilter = mip === 'none' ? LinearFilter : LinearMipmapLinearFilter;
  tex.generateMipmaps = mip === 'generate';
  if (Array.isArray(mip)) {
    tex.mipmaps = mip.map((level) => ({ data: toBytes(level), width: level.width, height: level.height })) as unknown as typeof tex.mipmaps;
  }
  tex.needsUpdate = true;
  return tex;
}
