import {
  Color,
  Matrix3,
  Matrix4,
  Uniform,
  UniformsGroup,
  Vector3,
  Vector4,
  type AmbientLight,
  type Camera,
  type DirectionalLight,
  type HemisphereLight,
  type Light,
  type Object3D,
  type PointLight,
  type SpotLight,
  type WebGLRenderer,
} from 'three';
import { INLINE_LIGHTS } from '../../params/lighting';
import { lightShape } from '../../reference/lighting/lightShape';
import { PACKED_LIGHT_FLOATS } from '../../reference/lighting/sceneLights';
import type { Vec3 } from '../../reference/vec3';
import { ClusterData, createClusterUniforms } from './clusterData';
import { NO_FEATURES, type LightFeatures } from './lightFeatures';
import { createLightTexture, lightTextureFor } from './lightTexture';
import { packLights, writeLightTexels, type LightSet, type SourcedLight } from './packLights';
import { NO_SHADOW_SLOT, SHADOW_SLOTS_2D } from './shadowShaders';
import { assignShadowSlots, createShadowUniforms } from './shadowSlots';
import { applyFoldedProbes, foldProbes, probeCoefficients } from './probeFold';

const _toWorld = new Matrix3();

/** A validated fixed light (see FIXED_LIGHT_SCHEMA). */
export interface FixedLight {
  type: 'directional' | 'point';
  frame: 'view' | 'world';
  direction: Vector3;
  position: Vector3;
  color: Color;
  intensity: number;
  distance: number;
  decay: number;
}

/** The uniforms the lit shaders read for lights (sceneLights.glsl, lightProbe.glsl, shadowShaders.ts, clusters). */
export function createLightUniforms() {
  const { slShadowMap, slPointShadowMap, ...shadowBlock } = createShadowUniforms();
  const { slClusterTable, slClusterIndices, ...clusterBlock } = createClusterUniforms();
  const block = {
    slAmbientLight: new Uniform(new Color(0, 0, 0)),
    slHemisphereGradient: new Uniform(new Matrix3().set(0, 0, 0, 0, 0, 0, 0, 0, 0)),
    slProbeQuadratic: new Uniform(Array.from({ length: 6 }, () => new Vector3())),
    ...shadowBlock, // slShadowMatrix, slShadowParams, slShadowMapSize
    // the first INLINE_LIGHTS lights' texels again, for the programs that unroll them (lightLoop 'auto')
    slLightRows: new Uniform(Array.from({ length: INLINE_LIGHTS * 4 }, () => new Vector4())),
    ...clusterBlock, // slClusterGrid, slClusterParams
  };
  return {
    ...block,
    slLightData: { value: createLightTexture() },
    slLightCount: { value: 0 },
    slShadowMap,
    slPointShadowMap,
    slClusterTable,
    slClusterIndices,
    /** The uniform block SlLights (litShaders.ts declares it in this order). */
    block: lightBlock(block),
  };
}
export type LightUniforms = ReturnType<typeof createLightUniforms>;

/** The uniforms of LightUniforms that each material holds itself (samplers cannot live in a uniform block). */
export const MATERIAL_LIGHT_UNIFORMS = ['slLightData', 'slLightCount', 'slShadowMap', 'slPointShadowMap', 'slClusterTable', 'slClusterIndices'] as const;

/**
 * The lights' vectors and matrices as one uniform block, shared by every material that reads
 * the pack: three uploads a block once per frame, and only what changed, where plain uniform
 * arrays would be uploaded again before every draw (three caches no array uniform).
 */
function lightBlock(block: Record<string, Uniform>): UniformsGroup {
  const group = new UniformsGroup();
  group.setName('SlLights');
  for (const u of Object.values(block)) group.add(u);
  return group;
}

const KNOWN = ['isAmbientLight', 'isHemisphereLight', 'isDirectionalLight', 'isSpotLight', 'isPointLight', 'isLightProbe'];
const warnedTypes = new Set<string>();

// The lights three itself would use for this camera: visible all the way up and on a
// layer the camera sees (as WebGLRenderer.projectObject).
export function gatherLights(scene: Object3D, camera: Camera): Light[] {
  const lights: Light[] = [];
  const visit = (o: Object3D): void => {
    if (!o.visible) return;
    if ((o as Light).isLight && o.layers.test(camera.layers)) lights.push(o as Light);
    for (const child of o.children) visit(child);
  };
  visit(scene);
  for (const l of lights) {
    if (KNOWN.some((k) => (l as unknown as Record<string, boolean>)[k]) || warnedTypes.has(l.type)) continue;
    warnedTypes.add(l.type);
    console.warn(`shading-lab: ${l.type} is not supported by shading-lab's lit materials; it is ignored.`);
  }
  return lights;
}

const IDENTITY = new Matrix4();
const _m = new Matrix4();
const _a = new Vector3();
const _b = new Vector3();
const tuple = (v: Vector3): Vec3 => [v.x, v.y, v.z];
const rgb = (c: Color, k: number): Vec3 => [c.r * k, c.g * k, c.b * k];

/** three's lights and the material's fixed lights, by kind, in the lighting space, with their shadow slots. */
export function lightSet(lights: readonly Light[], fixed: readonly FixedLight[], camera: Camera, space: 'view' | 'world', slots = new Map<Light, number>()): LightSet {
  const toSpace = space === 'view' ? camera.matrixWorldInverse : IDENTITY;
  const set: LightSet = { ambient: [0, 0, 0], hemisphere: [], directional: [], point: [], spot: [] };
  const position = (o: Object3D) => tuple(_a.setFromMatrixPosition(o.matrixWorld).applyMatrix4(toSpace));
  const view = (o: Object3D) => tuple(_a.setFromMatrixPosition(o.matrixWorld).applyMatrix4(camera.matrixWorldInverse));
  // direction from `to` towards `from`, as three computes light directions
  const direction = (from: Object3D, to: Object3D) => tuple(_a.setFromMatrixPosition(from.matrixWorld).sub(_b.setFromMatrixPosition(to.matrixWorld)).transformDirection(toSpace));
  for (const light of lights) {
    const color = rgb(light.color, light.intensity);
    const shadowSlot = slots.get(light);
    if ((light as AmbientLight).isAmbientLight) {
      set.ambient = [set.ambient[0] + color[0], set.ambient[1] + color[1], set.ambient[2] + color[2]];
    } else if ((light as HemisphereLight).isHemisphereLight) {
      const up = tuple(_a.setFromMatrixPosition(light.matrixWorld).transformDirection(toSpace));
      set.hemisphere.push({ direction: up, skyColor: color, groundColor: rgb((light as HemisphereLight).groundColor, light.intensity) });
    } else if ((light as DirectionalLight).isDirectionalLight) {
      set.directional.push({ direction: direction(light, (light as DirectionalLight).target), color, shadowSlot, name: light.name });
    } else if ((light as SpotLight).isSpotLight) {
      const s = light as SpotLight;
      set.spot.push({ position: position(s), direction: direction(s, s.target), color, distance: s.distance, decay: s.decay, coneCos: Math.cos(s.angle), penumbraCos: Math.cos(s.angle * (1 - s.penumbra)), shadowSlot, name: s.name, view: view(s) });
    } else if ((light as PointLight).isPointLight) {
      const p = light as PointLight;
      set.point.push({ position: position(p), color, distance: p.distance, decay: p.decay, shadowSlot, name: p.name, view: view(p) });
    }
  }
  for (const f of fixed) {
    // A fixed light's frame and the lighting space may differ: view ↔ world through the camera.
    const frameToSpace = f.frame === space ? IDENTITY : f.frame === 'view' ? _m.copy(camera.matrixWorld) : _m.copy(camera.matrixWorldInverse);
    const color = rgb(f.color, f.intensity);
    if (f.type === 'directional') set.directional.push({ direction: tuple(_a.copy(f.direction).transformDirection(frameToSpace)), color });
    else {
      const inView = f.frame === 'view' ? tuple(f.position) : tuple(_a.copy(f.position).applyMatrix4(camera.matrixWorldInverse));
      set.point.push({ position: tuple(_a.copy(f.position).applyMatrix4(frameToSpace)), color, distance: f.distance, decay: f.decay, view: inView });
    }
  }
  return set;
}

/** Writes the lights into the uniforms (only values change, never the program); returns them as packed. */
export function updateLightUniforms(u: LightUniforms, set: LightSet, renderer: WebGLRenderer): { lights: SourcedLight[]; global: number } {
  const packed = packLights(set);
  u.slAmbientLight.value.setRGB(...packed.ambient);
  u.slHemisphereGradient.value.fromArray(packed.hemisphereGradient);
  const texture = (u.slLightData.value = lightTextureFor(u.slLightData.value, packed.lights.length, renderer));
  const data = texture.image.data as Float32Array;
  const used = Math.max(packed.lights.length, 1) * PACKED_LIGHT_FLOATS;
  const before = data.slice(0, used);
  u.slLightCount.value = writeLightTexels(packed.lights, data, NO_SHADOW_SLOT);
  // Upload only when a light changed: static scenes cost nothing per frame.
  for (let i = 0; i < used; i++) {
    if (data[i] !== before[i]) {
      texture.needsUpdate = true;
      break;
    }
  }
  const rows = u.slLightRows.value;
  for (let r = 0; r < rows.length; r++) rows[r].fromArray(data, r * 4);
  return packed;
}

/** The features as they were when nothing changed (the same object: what is made from it is kept), else the new ones. */
function sameOr(old: LightFeatures, next: LightFeatures): LightFeatures {
  const same = (Object.keys(next) as (keyof LightFeatures)[]).every((k) => {
    const a = old[k];
    const b = next[k];
    return Array.isArray(a) && Array.isArray(b) ? a.length === b.length && a.every((x, i) => x === b[i]) : a === b;
  });
  return same ? old : next;
}

/** The shape all the lights have, or -1 when they differ or there are none. */
function commonShape(lights: readonly SourcedLight[]): number {
  const first = lights.length ? lightShape(lights[0]) : -1;
  return lights.every((L) => lightShape(L) === first) ? first : -1;
}

const isZero = (values: ArrayLike<number>) => Array.prototype.every.call(values, (v: number) => v === 0);

/** The lights of one scene seen by one camera (or a material's own), packed once a frame for every material that reads them. */
export class LightPack {
  readonly uniforms = createLightUniforms();
  /** What the scene holds, as the specialised programs are chosen by (lightFeatures.ts). */
  features: LightFeatures = NO_FEATURES;
  readonly clusters = new ClusterData();
  get count(): number {
    return this.uniforms.slLightCount.value;
  }

  update(lights: readonly Light[], renderer: WebGLRenderer, camera: Camera, space: 'view' | 'world', fixed: readonly FixedLight[]): void {
    const u = this.uniforms;
    const slots = assignShadowSlots(lights, renderer, u);
    const packed = updateLightUniforms(u, lightSet(lights, fixed, camera, space, slots), renderer);
    const toWorld = space === 'view' ? _toWorld.setFromMatrix4(camera.matrixWorld) : _toWorld.identity();
    applyFoldedProbes(foldProbes(probeCoefficients(lights), toWorld), u.slAmbientLight.value, u.slHemisphereGradient.value, u.slProbeQuadratic.value);
    let shadows2D = 0;
    let shadowsPoint = 0;
    for (const slot of slots.values()) slot < SHADOW_SLOTS_2D ? shadows2D++ : shadowsPoint++;
    this.features = sameOr(this.features, {
      count: packed.lights.length,
      global: packed.global,
      hemisphere: !isZero(u.slHemisphereGradient.value.elements),
      probe: u.slProbeQuadratic.value.some((v) => v.x !== 0 || v.y !== 0 || v.z !== 0),
      shadows2D,
      shadowsPoint,
      shapes: packed.lights.length <= INLINE_LIGHTS ? packed.lights.map(lightShape) : [],
      finiteShape: commonShape(packed.lights.slice(packed.global)),
    });
    this.clusters.invalidate(packed.lights, packed.global, camera);
  }

  dispose(): void {
    this.uniforms.slLightData.value.dispose();
    this.uniforms.block.dispose();
    this.clusters.dispose(this.uniforms);
  }
}
