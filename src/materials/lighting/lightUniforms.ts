import {
  Color,
  DataTexture,
  FloatType,
  Matrix3,
  Matrix4,
  RGBAFormat,
  Vector3,
  type AmbientLight,
  type Camera,
  type DirectionalLight,
  type HemisphereLight,
  type Light,
  type Object3D,
  type PointLight,
  type SpotLight,
} from 'three';
import { MAX_LIGHTS } from '../../params/lighting';
import { PACKED_LIGHT_FLOATS, packLights, writeLightTexels, type LightSet } from '../../reference/lighting/packLights';
import type { Vec3 } from '../../reference/vec3';

/** The uniforms src/glsl/lighting/sceneLights.glsl reads; the lights are rows of slLightData. */
export function createLightUniforms() {
  // RGBA float texels read with texelFetch only: no filtering, no mip-maps, no colour space.
  const lightData = new DataTexture(new Float32Array(PACKED_LIGHT_FLOATS * MAX_LIGHTS), PACKED_LIGHT_FLOATS / 4, MAX_LIGHTS, RGBAFormat, FloatType);
  lightData.needsUpdate = true;
  return {
    slAmbientLight: { value: new Color(0, 0, 0) },
    slHemisphereGradient: { value: new Matrix3().set(0, 0, 0, 0, 0, 0, 0, 0, 0) },
    slLightData: { value: lightData },
    slLightCount: { value: 0 },
  };
}
export type LightUniforms = ReturnType<typeof createLightUniforms>;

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

// The lights three itself would use for this camera: visible all the way up and on a
// layer the camera sees (as WebGLRenderer.projectObject). Gathered once per frame per scene.
const gathered = new WeakMap<Object3D, { frame: number; camera: Camera; lights: Light[] }>();

export function sceneLightsFor(scene: Object3D, camera: Camera, frame: number): Light[] {
  const hit = gathered.get(scene);
  if (hit && hit.frame === frame && hit.camera === camera) return hit.lights;
  const lights: Light[] = [];
  const visit = (o: Object3D): void => {
    if (!o.visible) return;
    if ((o as Light).isLight && o.layers.test(camera.layers)) lights.push(o as Light);
    for (const child of o.children) visit(child);
  };
  visit(scene);
  gathered.set(scene, { frame, camera, lights });
  return lights;
}

let warned = false;
const _scratch = new Float32Array(PACKED_LIGHT_FLOATS * MAX_LIGHTS);
const IDENTITY = new Matrix4();
const _m = new Matrix4();
const _a = new Vector3();
const _b = new Vector3();
const tuple = (v: Vector3): Vec3 => [v.x, v.y, v.z];
const rgb = (c: Color, k: number): Vec3 => [c.r * k, c.g * k, c.b * k];

/** three's lights and the material's fixed lights, by kind, in the lighting space. */
export function lightSet(lights: readonly Light[], fixed: readonly FixedLight[], camera: Camera, space: 'view' | 'world'): LightSet {
  const toSpace = space === 'view' ? camera.matrixWorldInverse : IDENTITY;
  const set: LightSet = { ambient: [0, 0, 0], hemisphere: [], directional: [], point: [], spot: [] };
  const position = (o: Object3D) => tuple(_a.setFromMatrixPosition(o.matrixWorld).applyMatrix4(toSpace));
  // direction from `to` towards `from`, as three computes light directions
  const direction = (from: Object3D, to: Object3D) => tuple(_a.setFromMatrixPosition(from.matrixWorld).sub(_b.setFromMatrixPosition(to.matrixWorld)).transformDirection(toSpace));
  for (const light of lights) {
    const color = rgb(light.color, light.intensity);
    if ((light as AmbientLight).isAmbientLight) {
      set.ambient = [set.ambient[0] + color[0], set.ambient[1] + color[1], set.ambient[2] + color[2]];
    } else if ((light as HemisphereLight).isHemisphereLight) {
      const up = tuple(_a.setFromMatrixPosition(light.matrixWorld).transformDirection(toSpace));
      set.hemisphere.push({ direction: up, skyColor: color, groundColor: rgb((light as HemisphereLight).groundColor, light.intensity) });
    } else if ((light as DirectionalLight).isDirectionalLight) {
      set.directional.push({ direction: direction(light, (light as DirectionalLight).target), color });
    } else if ((light as SpotLight).isSpotLight) {
      const s = light as SpotLight;
      set.spot.push({
        position: position(s),
        direction: direction(s, s.target),
        color,
        distance: s.distance,
        decay: s.decay,
        coneCos: Math.cos(s.angle),
        penumbraCos: Math.cos(s.angle * (1 - s.penumbra)),
      });
    } else if ((light as PointLight).isPointLight) {
      const p = light as PointLight;
      set.point.push({ position: position(p), color, distance: p.distance, decay: p.decay });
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

/** Writes the lights into the uniforms (only values change, never the program); returns how many. */
export function updateLightUniforms(u: LightUniforms, set: LightSet): number {
  const packed = packLights(set);
  if (packed.lights.length > MAX_LIGHTS && !warned) {
    warned = true;
    console.warn(`shading-lab: ${packed.lights.length} directional/point/spot lights in view; lit materials take at most ${MAX_LIGHTS}, the rest are ignored.`);
  }
  u.slAmbientLight.value.setRGB(...packed.ambient);
  u.slHemisphereGradient.value.fromArray(packed.hemisphereGradient);
  const texture = u.slLightData.value;
  const data = texture.image.data as Float32Array;
  _scratch.set(data);
  const n = writeLightTexels(packed.lights, data);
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
