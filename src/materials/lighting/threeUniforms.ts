import { BackSide, Color, Matrix3, Matrix4, UniformsLib, UniformsUtils, type Euler, type Texture, type Vector2 } from 'three';

/**
 * The uniforms of three's meshphong shader that are not lights, under three's names, so
 * three's chunks (maps, fog, env map) and users' onBeforeCompile recipes find them.
 */
export function createThreeUniforms(): Record<string, { value: unknown }> {
  return UniformsUtils.merge([
    UniformsLib.common,
    UniformsLib.specularmap,
    UniformsLib.envmap,
    UniformsLib.aomap,
    UniformsLib.lightmap,
    UniformsLib.emissivemap,
    UniformsLib.bumpmap,
    UniformsLib.normalmap,
    UniformsLib.displacementmap,
    UniformsLib.fog,
    { emissive: { value: new Color(0x000000) }, specular: { value: new Color(0x111111) }, shininess: { value: 30 }, envMapIntensity: { value: 1 } },
  ]);
}

/** The material fields three's refresh reads (MeshPhongMaterial's names). */
export interface ThreeFields {
  opacity: number;
  color?: Color;
  emissive?: Color;
  emissiveIntensity?: number;
  specular?: Color;
  shininess?: number;
  side: number;
  alphaTest: number;
  normalScale?: Vector2;
  bumpScale?: number;
  displacementScale?: number;
  displacementBias?: number;
  envMap?: Texture | null;
  envMapRotation?: Euler;
  envMapIntensity?: number;
  reflectivity?: number;
  refractionRatio?: number;
  lightMapIntensity?: number;
  aoMapIntensity?: number;
  [map: string]: unknown;
}

// three's WebGLMaterials.refreshTransformUniform
function transform(map: Texture, uniform: { value: unknown }): void {
  if (map.matrixAutoUpdate) map.updateMatrix();
  (uniform.value as Matrix3).copy(map.matrix);
}

// A set map: into its uniform, its transform into `${name}Transform` (names as three's).
function refreshMap(u: Record<string, { value: unknown }>, name: string, map: Texture | null | undefined): void {
  if (!map) return;
  u[name].value = map;
  transform(map, u[`${name}Transform`]);
}
const _m4 = new Matrix4();
// three flips cube maps that are not render targets along x (WebGLMaterials' _m)
const FLIP_X = new Matrix3().set(-1, 0, 0, 0, 1, 0, 0, 0, 1);

/**
 * What three's WebGLMaterials.refreshUniformsCommon + refreshUniformsPhong do for its own
 * materials, which the renderer skips for a ShaderMaterial: the fields into the uniforms.
 * Run before each draw (cheap: copies), so in-place changes work as in three.
 */
export function refreshThreeUniforms(u: Record<string, { value: unknown }>, m: ThreeFields): void {
  u.opacity.value = m.opacity;
  if (m.color) (u.diffuse.value as Color).copy(m.color);
  if (m.emissive) (u.emissive.value as Color).copy(m.emissive).multiplyScalar(m.emissiveIntensity ?? 1);
  if (m.specular) (u.specular.value as Color).copy(m.specular);
  if (m.shininess !== undefined) u.shininess.value = Math.max(m.shininess, 1e-4); // as three: no pow(0, 0)
  // each field read by its own name, not in a loop by a key: this runs before every draw
  refreshMap(u, 'map', m.map as Texture | null);
  refreshMap(u, 'alphaMap', m.alphaMap as Texture | null);
  refreshMap(u, 'bumpMap', m.bumpMap as Texture | null);
  refreshMap(u, 'normalMap', m.normalMap as Texture | null);
  refreshMap(u, 'displacementMap', m.displacementMap as Texture | null);
  refreshMap(u, 'emissiveMap', m.emissiveMap as Texture | null);
  refreshMap(u, 'specularMap', m.specularMap as Texture | null);
  refreshMap(u, 'lightMap', m.lightMap as Texture | null);
  refreshMap(u, 'aoMap', m.aoMap as Texture | null);
  const back = m.side === BackSide;
  if (m.bumpMap) u.bumpScale.value = (m.bumpScale ?? 1) * (back ? -1 : 1);
  if (m.normalMap) (u.normalScale.value as Vector2).copy(m.normalScale!).multiplyScalar(back ? -1 : 1);
  if (m.displacementMap) {
    u.displacementScale.value = m.displacementScale;
    u.displacementBias.value = m.displacementBias;
  }
  if (m.alphaTest > 0) u.alphaTest.value = m.alphaTest;
  if (m.lightMap) u.lightMapIntensity.value = m.lightMapIntensity;
  if (m.aoMap) u.aoMapIntensity.value = m.aoMapIntensity;
  refreshEnvMap(u, m);
}

function refreshEnvMap(u: Record<string, { value: unknown }>, m: ThreeFields): void {
  const env = m.envMap;
  if (!env) return;
  u.envMap.value = env;
  const rotation = (u.envMapRotation.value as Matrix3).setFromMatrix4(_m4.makeRotationFromEuler(m.envMapRotation!)).transpose();
  if ((env as Texture & { isCubeTexture?: boolean }).isCubeTexture && env.isRenderTargetTexture === false) rotation.premultiply(FLIP_X);
  u.reflectivity.value = m.reflectivity;
  u.refractionRatio.value = m.refractionRatio;
  u.envMapIntensity.value = m.envMapIntensity;
}
