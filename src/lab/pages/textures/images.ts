import type { Texture } from 'three';
import { bakePattern, checkerboardTexture, hillsTexture, siemensStarTexture, uvGridTexture, zonePlateTexture } from '../../../index';
import { loadPhoto } from '../../assets/photo';

/**
 * The page's textures, made on first use and kept (the page owns them, so it may set
 * their offset/repeat/rotation). The photo decodes asynchronously; until then, null.
 */
export class PageImages {
  private cache = new Map<string, Texture>();
  private pending = new Set<string>();
  /** The user's image, when one was loaded. */
  user: Texture | null = null;
  readonly hills = hillsTexture(128, 3);

  constructor(private readonly onReady: () => void, private readonly onError: (message: string) => void) {}

  get(image: string, pattern: string, frequency: number): Texture | null {
    if (image === 'your image') return this.user;
    const key = image === 'baked pattern' ? `${image}/${pattern}/${frequency}` : image;
    const hit = this.cache.get(key);
    if (hit) return hit;
    if (image === 'photo') {
      if (!this.pending.has(key)) {
        this.pending.add(key);
        loadPhoto('forest').then(
          (t) => {
            this.cache.set(key, t);
            this.onReady();
          },
          (e: unknown) => this.onError(`The photograph could not be decoded: ${e instanceof Error ? e.message : String(e)}`),
        );
      }
      return null;
    }
    const t = make(image, pattern, frequency);
    this.cache.set(key, t);
    return t;
  }

  dispose(): void {
    for (const t of this.cache.values()) t.dispose();
    this.user?.dispose();
    this.hills.dispose();
  }
}

function make(image: string, pattern: string, frequency: number): Texture {
  switch (image) {
    case 'uv grid':
      return uvGridTexture(512);
    case 'zone plate':
      return zonePlateTexture(512);
    case 'siemens star':
      return siemensStarTexture(512, 48);
    case 'baked pattern':
      return bakePattern({ pattern, frequency, color1: '#f2b233', color2: '#1f3a66' }, 512);
    default:
      return checkerboardTexture({ size: 512, checks: 8 });
  }
}
