import {
  Color,
  Matrix4,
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

/** The uniforms src/glsl/lighting/sceneLights.glsl reads, with fixed-size arrays. */
export function createLightUniforms() {
  const fill = <T>(n: number, make: () => T): T[] => Array.from({ length: n }, make);
  return {
    slAmbientLight: { value: new Color(0, 0, 0) },
    slDirectionalLights: { value: fill(MAX_LIGHTS.directional, () => ({ direction: new Vector3(), color: new Color() })) },
    slPointLights: { value: fill(MAX_LIGHTS.point, () => ({ position: new Vector3(), color: new Color(), distance: 0, decay: 2 })) },
    slSpotLights: {
      value: fill(MAX_LIGHTS.spot, () => ({
        position: new Vector3(),
        direction: new Vector3(),
        color: new Color(),
        distance: 0,
        decay: 2,
        coneCos: 1,
        penumbraCos: 1,
      })),
    },
    slHemisphereLights: { value: fill(MAX_LIGHTS.hemisphere, () => ({ direction: new Vector3(), skyColor: new Color(), groundColor: new Color() })) },
    slDirectionalCount: { value: 0 },
    slPointCount: { value: 0 },
    slSpotCount: { value: 0 },
    slHemisphereCount: { value: 0 },
  };
}
export type LightUniforms = ReturnType<typeof createLightUniforms>;

export const LIGHT_DEFINES = {
  SL_MAX_DIRECTIONAL: MAX_LIGHTS.directional,
  SL_MAX_POINT: MAX_LIGHTS.point,
  SL_MAX_SPOT: MAX_LIGHTS.spot,
  SL_MAX_HEMISPHERE: MAX_LIGHTS.hemisphere,
};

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

const warned = new Set<string>();
function warnOnce(kind: string, count: number): void {
  if (warned.has(kind)) return;
  warned.add(kind);
  console.warn(`shading-lab: ${count} ${kind} lights in view; lit materials take at most ${MAX_LIGHTS[kind as keyof typeof MAX_LIGHTS]}, the rest are ignored.`);
}

const IDENTITY = new Matrix4();
const _m = new Matrix4();
const _v = new Vector3();
const _c = new Color();

/**
 * Writes the scene's lights and the material's fixed lights into the uniforms, in the
 * lighting space: 'view' (camera.matrixWorldInverse) or 'world'. Only values change,
 * never the program.
 */
export function updateLightUniforms(u: LightUniforms, lights: readonly Light[], fixed: readonly FixedLight[], camera: Camera, space: 'view' | 'world'): void {
  const toSpace = space === 'view' ? camera.matrixWorldInverse : IDENTITY;
  const ambient = u.slAmbientLight.value.setRGB(0, 0, 0);
  let nd = 0;
  let np = 0;
  let ns = 0;
  let nh = 0;
  const over: Record<string, number> = {};
  const count = (kind: keyof typeof MAX_LIGHTS, n: number): boolean => {
    if (n < MAX_LIGHTS[kind]) return true;
    over[kind] = (over[kind] ?? MAX_LIGHTS[kind]) + 1;
    return false;
  };

  for (const light of lights) {
    const colour = _c.copy(light.color).multiplyScalar(light.intensity);
    if ((light as AmbientLight).isAmbientLight) {
      ambient.add(colour);
    } else if ((light as HemisphereLight).isHemisphereLight) {
      if (!count('hemisphere', nh)) continue;
      const h = u.slHemisphereLights.value[nh++];
      h.direction.setFromMatrixPosition(light.matrixWorld).transformDirection(toSpace);
      h.skyColor.copy(colour);
      h.groundColor.copy((light as HemisphereLight).groundColor).multiplyScalar(light.intensity);
    } else if ((light as DirectionalLight).isDirectionalLight) {
      if (!count('directional', nd)) continue;
      const d = u.slDirectionalLights.value[nd++];
      const target = (light as DirectionalLight).target;
      d.direction.setFromMatrixPosition(light.matrixWorld).sub(_v.setFromMatrixPosition(target.matrixWorld)).transformDirection(toSpace);
      d.color.copy(colour);
    } else if ((light as SpotLight).isSpotLight) {
      if (!count('spot', ns)) continue;
      const spot = light as SpotLight;
      const s = u.slSpotLights.value[ns++];
      s.position.setFromMatrixPosition(spot.matrixWorld);
      s.direction.copy(s.position).sub(_v.setFromMatrixPosition(spot.target.matrixWorld)).transformDirection(toSpace);
      s.position.applyMatrix4(toSpace);
      s.color.copy(colour);
      s.distance = spot.distance;
      s.decay = spot.decay;
      s.coneCos = Math.cos(spot.angle);
      s.penumbraCos = Math.cos(spot.angle * (1 - spot.penumbra));
    } else if ((light as PointLight).isPointLight) {
      if (!count('point', np)) continue;
      const point = light as PointLight;
      const p = u.slPointLights.value[np++];
      p.position.setFromMatrixPosition(point.matrixWorld).applyMatrix4(toSpace);
      p.color.copy(colour);
      p.distance = point.distance;
      p.decay = point.decay;
    }
  }

  for (const f of fixed) {
    // A fixed light's frame and the lighting space may differ: view → world through the camera.
    const frameToSpace = f.frame === space ? IDENTITY : f.frame === 'view' ? _m.copy(camera.matrixWorld) : _m.copy(camera.matrixWorldInverse);
    const colour = _c.copy(f.color).multiplyScalar(f.intensity);
    if (f.type === 'directional') {
      if (!count('directional', nd)) continue;
      const d = u.slDirectionalLights.value[nd++];
      d.direction.copy(f.direction).transformDirection(frameToSpace);
      d.color.copy(colour);
    } else {
      if (!count('point', np)) continue;
      const p = u.slPointLights.value[np++];
      p.position.copy(f.position).applyMatrix4(frameToSpace);
      p.color.copy(colour);
      p.distance = f.distance;
      p.decay = f.decay;
    }
  }

  for (const [kind, n] of Object.entries(over)) warnOnce(kind, n);
  u.slDirectionalCount.value = nd;
  u.slPointCount.value = np;
  u.slSpotCount.value = ns;
  u.slHemisphereCount.value = nh;
}
