import { LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, SRGBColorSpace, Texture } from 'three';

/** What a browser can decode as an image; anything else is refused before decoding. */
export const IMAGE_TYPES = ['image/png', 'image/jpeg', 'image/webp', 'image/gif', 'image/avif', 'image/bmp'] as const;

/** The message a refused or undecodable file gets: says which file and why, as plain text. */
export class ImageFileError extends Error {
  constructor(readonly file: string, reason: string) {
    super(`${file}: ${reason}`);
    this.name = 'ImageFileError';
  }
}

/**
 * A user's image file (file picker, drag and drop) as an sRGB colour texture with
 * GPU mip-maps, flipped as three's TextureLoader does. Rejects with ImageFileError
 * for a type that is not an image or data the browser cannot decode.
 */
export async function textureFromFile(file: Blob & { name?: string }): Promise<Texture> {
  const name = file.name || 'the file';
  if (!file.type) throw new ImageFileError(name, 'unknown file type; use a PNG, JPEG, WebP, GIF, AVIF or BMP image');
  if (!(IMAGE_TYPES as readonly string[]).includes(file.type)) {
    throw new ImageFileError(name, `"${file.type}" is not a supported image type; use a PNG, JPEG, WebP, GIF, AVIF or BMP image`);
  }
  let bitmap: ImageBitmap;
  try {
    // flipY as TextureLoader: the image's top row at v = 1.
    bitmap = await createImageBitmap(file, { imageOrientation: 'flipY', colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  } catch {
    throw new ImageFileError(name, 'the browser could not decode it (damaged or not really an image)');
  }
  if (bitmap.width === 0 || bitmap.height === 0) throw new ImageFileError(name, 'the image is empty');
  const tex = new Texture(bitmap);
  // ImageBitmaps are flipped at decode time; WebGL ignores UNPACK_FLIP_Y for them.
  tex.flipY = false;
  tex.colorSpace = SRGBColorSpace;
  tex.wrapS = tex.wrapT = RepeatWrapping;
  tex.magFilter = LinearFilter;
  tex.minFilter = LinearMipmapLinearFilter;
  tex.name = name;
  tex.needsUpdate = true;
  return tex;
}
