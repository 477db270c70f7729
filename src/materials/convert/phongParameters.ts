import { AddOperation, Color, ColorManagement, CubeReflectionMapping, FloatType, RGBAFormat, UnsignedByteType, Vector3 } from 'three';
import type {
  Euler,
  Material,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshPhongMaterial,
  MeshPhysicalMaterial,
  MeshStandardMaterial,
  MeshToonMaterial,
  Texture,
} from 'three';
import { environmentReflectance } from './environmentReflectance';
import { DIELECTRIC_F0, dielectricF0, roughnessToPhong, type PhongEquivalent } from './roughnessToPhong';

/** MeshPhongMaterial parameters, with three's names: what PhongModelMaterial also takes. */
export type PhongParameters = Record<string, unknown>;

/**
 * The scene's environment as the converter receives it: scene.environment, with
 * scene.environmentIntensity and scene.environmentRotation. MeshStandardMaterial lights
 * itself by it wherever its own envMap is null.
 */
export interface SceneEnvironment {
  texture: Texture | null;
  intensity?: number;
  rotation?: Euler;
}

/** The material types phongParametersOf converts (the `type` three gives each). */
export const SUPPORTED_MATERIAL_TYPES = [
  'MeshStandardMaterial',
  'MeshPhysicalMaterial',
  'MeshPhongMaterial',
  'MeshLambertMaterial',
  'MeshBasicMaterial',
  'MeshToonMaterial',
] as const;

/** Every parameter of THREE.Material (Material.js), carried whatever the source type. */
const BASE_KEYS = [
  'name', 'side', 'shadowSide', 'transparent', 'opacity', 'alphaTest', 'alphaHash', 'alphaToCoverage',
  'blending', 'blendSrc', 'blendDst', 'blendEquation', 'blendSrcAlpha', 'blendDstAlpha', 'blendEquationAlpha',
  'blendColor', 'blendAlpha', 'premultipliedAlpha',
  'depthTest', 'depthWrite', 'depthFunc', 'colorWrite',
  'stencilWrite', 'stencilWriteMask', 'stencilFunc', 'stencilRef', 'stencilFuncMask', 'stencilFail', 'stencilZFail', 'stencilZPass',
  'clippingPlanes', 'clipIntersection', 'clipShadows',
  'polygonOffset', 'polygonOffsetFactor', 'polygonOffsetUnits',
  'dithering', 'toneMapped', 'visible', 'vertexColors', 'forceSinglePass', 'precision', 'allowOverride', 'userData',
] as const;

/** The maps and switches Standard, Phong, Lambert and Toon share with the same meaning (a type lacking one skips it). */
const SURFACE_KEYS = [
  'color', 'map', 'lightMap', 'lightMapIntensity', 'aoMap', 'aoMapIntensity',
  'emissive', 'emissiveIntensity', 'emissiveMap', 'bumpMap', 'bumpScale',
  'normalMap', 'normalMapType', 'normalScale', 'displacementMap', 'displacementScale', 'displacementBias',
  'alphaMap', 'wireframe', 'wireframeLinewidth', 'wireframeLinecap', 'wireframeLinejoin', 'flatShading', 'fog',
] as const;

/** Phong, Lambert and Basic blend their environment map alike (envmap_fragment.glsl.js): carried as they are. */
const ENV_KEYS = ['envMap', 'envMapRotation', 'envMapIntensity', 'combine', 'reflectivity', 'refractionRatio'] as const;

/** Basic's parameters that keep their meaning on a lit material (the rest: see fromBasic). */
const BASIC_KEYS = ['alphaMap', 'specularMap', 'wireframe', 'wireframeLinewidth', 'wireframeLinecap', 'wireframeLinejoin', 'fog'] as const;

/**
 * The MeshPhongMaterial parameters (three's names) that best reproduce `material`.
 *
 * - Every THREE.Material parameter is carried (side, transparent, opacity, alphaTest, depth,
 *   blending, stencil, clipping, vertexColors, name, …); userData is a structured clone.
 *   Parameters the source leaves null (no map, no clipping planes, …) are left out.
 * - Textures are the same objects, never copies (they hold the GPU upload); clipping planes
 *   are the same Plane objects in a new array (the application may be moving them); colours,
 *   normalScale and envMapRotation are clones, so editing one material leaves the other alone.
 * - MeshPhongMaterial: everything, as is. MeshLambertMaterial and MeshToonMaterial: the same
 *   maps, specular black (they have no highlight); Toon's gradientMap has no equivalent.
 * - MeshStandardMaterial / MeshPhysicalMaterial: roughness, metalness and colour become
 *   shininess, specular and diffuse by roughnessToPhong (see there: shininess 2/α² − 2,
 *   specular = mix(F0, colour, metalness) × the lobe's energy factor, diffuse = colour ×
 *   (1 − metalness)). A roughness or metalness map is reduced to the mean of its channel
 *   (G, B: three's convention), read when the texels can be; otherwise UNREADABLE_MAP_MEAN:
 *   per-texel metalness would need new textures (diffuse and specular colours baked from
 *   map × metalnessMap), which a converter sharing the source's textures does not make.
 *   Physical's ior, specularColor and specularIntensity set the dielectric F0; clearcoat,
 *   sheen, transmission, iridescence, anisotropy and dispersion have no Phong equivalent
 *   and are dropped. The environment: see standardEnv.
 * - MeshBasicMaterial is unlit, so its colour becomes emissive = color (emissiveMap = map),
 *   with color and specular black: no light changes it. `map` is kept too, for its alpha.
 *   Its aoMap and lightMap are dropped: on Basic they scale that colour, and Phong never
 *   scales emissive; vertex colours likewise reach only the (black) diffuse colour.
 *
 * `environment` is the scene's (see SceneEnvironment); only the metallic-roughness types use it.
 * Any other material type throws an Error naming it and the supported ones.
 */
export function phongParametersOf(material: Material, environment?: SceneEnvironment): PhongParameters {
  // three's own is* flags, not instanceof: they hold across two copies of three.
  if (is<MeshStandardMaterial>(material, 'isMeshStandardMaterial')) return fromStandard(material, environment); // Physical too
  if (is<MeshPhongMaterial>(material, 'isMeshPhongMaterial')) return fromPhong(material);
  if (is<MeshLambertMaterial>(material, 'isMeshLambertMaterial')) return fromLambert(material);
  if (is<MeshToonMaterial>(material, 'isMeshToonMaterial')) return fromToon(material);
  if (is<MeshBasicMaterial>(material, 'isMeshBasicMaterial')) return fromBasic(material);
  const named = material.name ? ` "${material.name}"` : '';
  throw new Error(`phongParametersOf: cannot convert ${material.type}${named}; supported: ${SUPPORTED_MATERIAL_TYPES.join(', ')}`);
}

function is<T extends Material>(material: Material, flag: string): material is T {
  return (material as unknown as Record<string, unknown>)[flag] === true;
}

function fromPhong(m: MeshPhongMaterial): PhongParameters {
  return { ...pick(m, BASE_KEYS), ...pick(m, SURFACE_KEYS), ...pick(m, ['specular', 'shininess', 'specularMap']), ...envOf(m) };
}

/** Lambert has no highlight; its specularMap and envMap only scale the reflection, as on Phong. */
function fromLambert(m: MeshLambertMaterial): PhongParameters {
  return { ...pick(m, BASE_KEYS), ...pick(m, SURFACE_KEYS), specular: new Color(0, 0, 0), ...pick(m, ['specularMap']), ...envOf(m) };
}

/** Toon has no highlight and no environment map; its gradientMap (the banding) has no equivalent. */
function fromToon(m: MeshToonMaterial): PhongParameters {
  return { ...pick(m, BASE_KEYS), ...pick(m, SURFACE_KEYS), specular: new Color(0, 0, 0) };
}

function fromBasic(m: MeshBasicMaterial): PhongParameters {
  return {
    ...pick(m, BASE_KEYS),
    ...pick(m, BASIC_KEYS),
    color: new Color(0, 0, 0),
    specular: new Color(0, 0, 0),
    emissive: m.color.clone(),
    ...(m.map ? { emissiveMap: m.map, map: m.map } : {}),
    // Basic blends its envMap into its colour; Phong into a colour that is the emissive one here: the same.
    ...envOf(m),
  };
}

function envOf(m: MeshPhongMaterial | MeshLambertMaterial | MeshBasicMaterial): PhongParameters {
  return m.envMap ? pick(m, ENV_KEYS) : {};
}

function fromStandard(m: MeshStandardMaterial, environment?: SceneEnvironment): PhongParameters {
  const roughness = m.roughness * mapMean(m.roughnessMap, 1);
  const metalness = m.metalness * mapMean(m.metalnessMap, 2);
  const f0 = is<MeshPhysicalMaterial>(m, 'isMeshPhysicalMaterial')
    ? dielectricF0(m.ior, m.specularColor, m.specularIntensity)
    : new Color(DIELECTRIC_F0, DIELECTRIC_F0, DIELECTRIC_F0);
  const phong = roughnessToPhong(roughness, metalness, m.color, f0);
  const { shininess, specular, diffuse } = phong;
  return { ...pick(m, BASE_KEYS), ...pick(m, SURFACE_KEYS), color: diffuse, specular, shininess, ...standardEnv(m, roughness, phong, environment) };
}

/**
 * The environment, three's MeshPhongMaterial way: envMap with AddOperation (the lit colour
 * plus environment × reflectivity, as the standard shader adds its reflection; Phong's
 * default, MultiplyOperation, would tint the whole surface by it), reflectivity =
 * environmentReflectance(roughness, F0) × the intensity (see there for what it keeps).
 *
 * - The material's own envMap is always carried, with its envMapIntensity and rotation.
 * - scene.environment (where the material has none) is also given to a Phong material by
 *   the renderer itself, but only as diffuse light (a PMREM, which Phong's shader never
 *   reflects); set as the material's envMap, Phong reflects it and loses that diffuse light.
 *   So it is set only where the reflection is the bigger share, reflectivity > the diffuse
 *   colour's luminance (metals, mostly), and only when it is a cube map: a PMREM is
 *   never reflected by Phong's shader, and an equirectangular map three's renderer turns
 *   into a cube for its own materials only (PhongModelMaterial binds it as it is, which
 *   WebGL refuses), so those stay the renderer's diffuse light.
 */
function standardEnv(m: MeshStandardMaterial, roughness: number, phong: PhongEquivalent, environment?: SceneEnvironment): PhongParameters {
  const reflectivity = environmentReflectance(roughness, phong.reflectance);
  if (m.envMap) return { envMap: m.envMap, envMapRotation: m.envMapRotation.clone(), combine: AddOperation, reflectivity: reflectivity * m.envMapIntensity };
  const texture = environment?.texture;
  if (!texture || !isCubeMap(texture) || reflectivity <= luminance(phong.diffuse)) return {};
  return {
    envMap: texture,
    ...(environment.rotation ? { envMapRotation: environment.rotation.clone() } : {}),
    combine: AddOperation,
    reflectivity: reflectivity * (environment.intensity ?? 1),
  };
}

/** A cube texture that Phong's shader reflects as it is: cube-reflection mapped, not a PMREM. */
function isCubeMap(texture: Texture): boolean {
  return texture.mapping === CubeReflectionMapping && (texture as Texture & { isPMREMTexture?: boolean }).isPMREMTexture !== true;
}

function luminance(c: Color): number {
  const k = ColorManagement.getLuminanceCoefficients(new Vector3());
  return c.r * k.x + c.g * k.y + c.b * k.z;
}

/**
 * The source's values for `keys`, each as carried() makes it. Undefined (a key the type
 * lacks) and null are left out: null is MeshPhongMaterial's default wherever it is allowed
 * (maps, clippingPlanes, shadowSide, blendSrcAlpha, precision), so leaving it out changes nothing.
 */
function pick(material: Material, keys: readonly string[]): PhongParameters {
  const source = material as unknown as Record<string, unknown>;
  const out: PhongParameters = {};
  for (const key of keys) if (source[key] != null) out[key] = carried(key, source[key]);
  return out;
}

function carried(key: string, value: unknown): unknown {
  if (key === 'userData') return cloneUserData(value);
  if (key === 'clippingPlanes') return Array.isArray(value) ? [...value] : value;
  const object = value as { isTexture?: boolean; clone?: () => unknown } | null;
  // Colours, Vector2, Euler: cloned. Textures: shared.
  if (object && typeof object === 'object' && !object.isTexture && typeof object.clone === 'function') return object.clone();
  return value;
}

/** A structured clone; a shallow copy when that cannot be had (a function in userData, say). */
function cloneUserData(userData: unknown): unknown {
  try {
    return structuredClone(userData);
  } catch {
    return { ...(userData as object) };
  }
}

// ---- a texture's mean channel value, for roughnessMap and metalnessMap ----

/**
 * What an unreadable map is taken to average: the middle of [0, 1], the guess never more
 * than half wrong. It matters: glTF's metallicFactor defaults to 1 with the map carrying the
 * real values, and taking the map as all-1 would make every such surface a black metal.
 */
export const UNREADABLE_MAP_MEAN = 0.5;

/** The factor a map multiplies its scalar by, on average: 1 with no map. */
function mapMean(texture: Texture | null, channel: number): number {
  return texture ? channelMean(texture, channel) ?? UNREADABLE_MAP_MEAN : 1;
}

/** Mean of channel 0–3 of an RGBA texture in [0, 1]: from its data (DataTexture) or, in a browser, drawn small. */
function channelMean(texture: Texture, channel: number): number | undefined {
  const image = texture.image as { data?: ArrayLike<number>; width?: number } | null | undefined;
  if (!image) return undefined;
  if (image.data) {
    const scale = texture.type === UnsignedByteType ? 255 : texture.type === FloatType ? 1 : undefined;
    return texture.format === RGBAFormat && scale !== undefined ? meanOf(image.data, channel, scale) : undefined;
  }
  const drawn = drawnTexels(image);
  return drawn ? meanOf(drawn, channel, 255) : undefined;
}

function meanOf(rgba: ArrayLike<number>, channel: number, scale: number): number | undefined {
  const texels = Math.floor(rgba.length / 4);
  if (texels === 0) return undefined;
  let sum = 0;
  for (let i = 0; i < texels; i++) sum += rgba[i * 4 + channel];
  return sum / texels / scale;
}

/** An image, bitmap or canvas drawn at 32×32 (an estimate of the mean is all that is needed); undefined where it cannot be. */
function drawnTexels(image: { width?: number }): Uint8ClampedArray | undefined {
  if (typeof OffscreenCanvas === 'undefined' || !image.width) return undefined;
  try {
    const context = new OffscreenCanvas(32, 32).getContext('2d');
    context?.drawImage(image as CanvasImageSource, 0, 0, 32, 32);
    return context?.getImageData(0, 0, 32, 32).data;
  } catch {
    return undefined; // not drawable, or cross-origin (tainted): the caller falls back
  }
}
