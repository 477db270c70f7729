import {
  Color,
  DataTexture,
  FloatType,
  Matrix3,
  Matrix4,
  RGBAFormat,
  Uniform,
  UniformsGroup,
  Vector3,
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
import { MAX_LIGHTS } from '../../params/lighting';
import { PACKED_LIGHT_FLOATS } from '../../reference/lighting/sceneLights';
import type { Vec3 } from '../../reference/vec3';
import { describeDropped, packLights, writeLightTexels, type LightSet } from './packLights';
import { NO_SHADOW_SLOT } from './shadowShaders';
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

/** The uniforms the lit shaders read for lights (sceneLights.glsl, lightProbe.glsl, shadowShaders.ts). */
export function createLightUniforms() {
  // RGBA float texels read with texelFetch only: no filtering, no mip-maps, no colour space.
  const lightData = new DataTexture(new Float32Array(PACKED_LIGHT_FLOATS * MAX_LIGHTS), PACKED_LIGHT_FLOATS / 4, MAX_LIGHTS, RGBAFormat, FloatType);
  lightData.needsUpdate = true;
  const { slShadowMap, slPointShadowMap, ...shadowBlock } = createShadowUniforms();
  const block = {
    slAmbientLight: new Uniform(new Color(0, 0, 0)),
    slHemisphereGradient: new Uniform(new Matrix3().set(0, 0, 0, 0, 0, 0, 0, 0, 0)),
    slProbeQuadratic: new Uniform(Array.from({ length: 6 }, () => new Vector3())),
    ...shadowBlock, // slShadowMatrix, slShadowParams, slShadowMapSize
  };
  return {
    ...block,
    slLightData: { value: lightData },
    slLightCount: { value: 0 },
    slShadowMap,
    slPointShadowMap,
    /** The uniform block SlLights (litShaders.ts declares it in this order). */
    block: lightBlock(block),
  };
}
export type LightUniforms = ReturnType<typeof createLightUniforms>;

/** The uniforms of LightUniforms that each material holds itself (samplers cannot live in a uniform block). */
export const MATERIAL_LIGHT_UNIFORMS = ['slLightData', 'slLightCount', 'slShadowMap', 'slPointShadowMap'] as const;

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
function gatherLights(scene: Object3D, camera: Camera): Light[] {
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
      set.spot.push({ position: position(s), direction: direction(s, s.target), color, distance: s.distance, decay: s.decay, coneCos: Math.cos(s.angle), penumbraCos: Math.cos(s.angle * (1 - s.penumbra)), shadowSlot, name: s.name });
    } else if ((light as PointLight).isPointLight) {
      const p = light as PointLight;
      set.point.push({ position: position(p), color, distance: p.distance, decay: p.decay, shadowSlot, name: p.name });
    }
  }
  for (const f of fixed) {
    // A fixed light's frame and the lighting space may differ: view ↔ world through the camera.
    const frameToSpace = f.frame === space ? IDENTITY : f.frame === 'view' ? _m.copy(camera.matrixWorld) : _m.copy(camera.matrixWorldInverse);
    const color = rgb(f.color, f.intensity);
    if (f.type === 'directional') set.directional.push({ direction: tuple(_a.copy(f.direction).transformDirection(frameToSpace)), color });
    else set.point.push({ position: tuple(_a.copy(f.position).applyMatrix4(frameToSpace)), color, distance: f.distance, decay: f.decay });
  }
  return set;
}

let warnedCount = false;
const _scratch = new Float32Array(PACKED_LIGHT_FLOATS * MAX_LIGHTS);

/** Writes the lights into the uniforms (only values change, never the program); returns how many. */
export function updateLightUniforms(u: LightUniforms, set: LightSet): number {
  const packed = packLights(set);
  if (packed.lights.length > MAX_LIGHTS && !warnedCount) {
    warnedCount = true;
    console.warn(`shading-lab: ${packed.lights.length} directional/point/spot lights in view; lit materials take at most ${MAX_LIGHTS} (directional first, then point, then spot); ignored: ${describeDropped(packed.lights, MAX_LIGHTS)}.`);
  }
  u.slAmbientLight.value.setRGB(...packed.ambient);
  u.slHemisphereGradient.value.fromArray(packed.hemisphereGradient);
  const texture = u.slLightData.value;
  const data = texture.image.data as Float32Array;
  _scratch.set(data);
  const n = writeLightTexels(packed.lights, data, NO_SHADOW_SLOT);
  // Upload only when a light changed: static scenes cost nothing per frame.
  for (let i = 0; i < data.length; i++) {
    if (data[i] !== _scratch[i]) {
      texture.needsUpdate = true;
      break;
    }
  }
  u.slLightCount.value = n;
  return n;
}

/** The lights of one scene seen by one camera, packed once, for every material that reads them. */
export class LightPack {
  readonly uniforms = createLightUniforms();
  count = 0;

  update(lights: readonly Light[], renderer: WebGLRenderer, camera: Camera, space: 'view' | 'world', fixed: readonly FixedLight[]): void {
    const slots = assignShadowSlots(lights, renderer, this.uniforms);
    this.count = updateLightUniforms(this.uniforms, lightSet(lights, fixed, camera, space, slots));
    const u = this.uniforms;
    const toWorld = space === 'view' ? _toWorld.setFromMatrix4(camera.matrixWorld) : _toWorld.identity();
    applyFoldedProbes(foldProbes(probeCoefficients(lights), toWorld), u.slAmbientLight.value, u.slHemisphereGradient.value, u.slProbeQuadratic.value);
  }

  dispose(): void {
    this.uniforms.slLightData.value.dispose();
    this.uniforms.block.dispose();
  }
}

interface FramePacks {
  frame: number;
  lights: Light[];
  packs: Partial<Record<'view' | 'world', LightPack>>;
  fresh: Set<LightPack>;
}
// Per scene and camera: three uploads a uniform block once per frame, so each camera of a
// frame (an ArrayCamera's, say) needs its own.
const perScene = new WeakMap<Object3D, WeakMap<Camera, FramePacks>>();

/** The scene's lights for this camera and frame, gathered once. */
function framePacks(scene: Object3D, camera: Camera, renderer: WebGLRenderer): FramePacks {
  const frame = renderer.info.render.frame;
  let cameras = perScene.get(scene);
  if (!cameras) perScene.set(scene, (cameras = new WeakMap()));
  let f = cameras.get(camera);
  if (!f) cameras.set(camera, (f = { frame: -1, lights: [], packs: {}, fresh: new Set() }));
  if (f.frame !== frame) {
    f.frame = frame;
    f.lights = gatherLights(scene, camera);
    f.fresh.clear();
  }
  return f;
}

function ownPack(own: Map<Camera, LightPack>, camera: Camera): LightPack {
  let pack = own.get(camera);
  if (!pack) own.set(camera, (pack = new LightPack()));
  return pack;
}

/**
 * The pack a material reads: shared by every material of the scene in this lighting space,
 * or the material's own pack for this camera (kept in `own`) when it has fixed lights of its own;
 * either is packed (and uploaded if changed) once per scene, camera and frame, however many
 * meshes it draws.
 */
export function lightPackFor(scene: Object3D, camera: Camera, renderer: WebGLRenderer, space: 'view' | 'world', fixed: readonly FixedLight[], own: Map<Camera, LightPack>): LightPack {
  const f = framePacks(scene, camera, renderer);
  const pack = fixed.length > 0 ? ownPack(own, camera) : (f.packs[space] ??= new LightPack());
  if (!f.fresh.has(pack)) {
    pack.update(f.lights, renderer, camera, space, fixed);
    f.fresh.add(pack);
  }
  return pack;
}
