/**
 * The three wrap modes as WebGL applies them to an integer texel index (OpenGL ES 3.0
 * §3.8.10.2): 'repeat' (THREE.RepeatWrapping), 'clamp' (ClampToEdgeWrapping) and
 * 'mirror' (MirroredRepeatWrapping). The hardware wraps texel indices, not uv: that is
 * why bilinear filtering at a repeat seam blends the last texel with the first.
 */
export type WrapMode = 'clamp' | 'repeat' | 'mirror';

const mod = (a: number, n: number): number => ((a % n) + n) % n;

/** Texel index i of an axis n texels long, brought back inside 0..n-1. */
export function wrapTexel(i: number, n: number, mode: WrapMode): number {
  switch (mode) {
    case 'repeat':
      return mod(i, n);
    case 'clamp':
      return Math.min(Math.max(i, 0), n - 1);
    case 'mirror': {
      // (size − 1) − mirror((i mod 2·size) − size), mirror(a) = a ≥ 0 ? a : −(1 + a)
      const a = mod(i, 2 * n) - n;
      return n - 1 - (a >= 0 ? a : -(1 + a));
    }
  }
}
