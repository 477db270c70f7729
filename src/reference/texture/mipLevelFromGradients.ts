/**
 * Twin of slMipLevelFromGradients (src/glsl/texture/mipLevelFromGradients.glsl): the level of detail λ that the
 * hardware derives from how far uv moves to the next pixel (OpenGL ES 3.0 §3.8.10,
 * the isotropic form): ρ = max(|∂uv/∂x · size|, |∂uv/∂y · size|), λ = log2 ρ.
 * λ ≤ 0 is magnification (one texel covers a pixel or more); each +1 halves the
 * resolution. A fragment shader feeds it dFdx(uv) and dFdy(uv); here the
 * derivatives are arguments (for an affine view they are exact: uv per pixel).
 */
export function mipLevelFromGradients(dx: readonly [number, number], dy: readonly [number, number], size: readonly [number, number]): number {
  const ax = dx[0] * size[0];
  const ay = dx[1] * size[1];
  const bx = dy[0] * size[0];
  const by = dy[1] * size[1];
  return 0.5 * Math.log2(Math.max(ax * ax + ay * ay, bx * bx + by * by));
}

/** The last mip level of a full chain for a width × height base: floor(log2(max(w, h))). */
export const maxMipLevel = (width: number, height: number): number => Math.floor(Math.log2(Math.max(width, height)));
