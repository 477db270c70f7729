import { Matrix4, RGFormat, Uniform, Vector4, type Light, type LightShadow, type Texture, type WebGLRenderer } from 'three';
import { NO_SHADOW_SLOT, SHADOW_SLOTS_2D, SHADOW_SLOTS_POINT } from './shadowShaders';

/**
 * What shadowShaders.ts reads for each slot: the map, its matrix, and three's shadow settings.
 * The maps are each material's sampler uniforms; the rest are Uniforms of the block SlLights
 * (lightPack.ts), in the block's order.
 */
export interface ShadowUniforms {
  slShadowMap: { value: (Texture | null)[] };
  slPointShadowMap: { value: (Texture | null)[] };
  slShadowMatrix: Uniform<Matrix4[]>;
  slShadowParams: Uniform<Vector4[]>;
  slShadowMapSize: Uniform<Vector4[]>;
}

export function createShadowUniforms(): ShadowUniforms {
  return {
    slShadowMap: { value: new Array<Texture | null>(SHADOW_SLOTS_2D).fill(null) },
    slPointShadowMap: { value: new Array<Texture | null>(SHADOW_SLOTS_POINT).fill(null) },
    slShadowMatrix: new Uniform(Array.from({ length: NO_SHADOW_SLOT }, () => new Matrix4())),
    slShadowParams: new Uniform(Array.from({ length: NO_SHADOW_SLOT }, () => new Vector4())),
    slShadowMapSize: new Uniform(Array.from({ length: NO_SHADOW_SLOT }, () => new Vector4(1, 1, 0, 1))),
  };
}

type Caster = Light & { shadow: LightShadow & { map: { texture: Texture; depthTexture: Texture | null } | null } };

// Which texture three samples for a shadow (WebGLLights.setup): VSM's RG colour target, else the depth texture.
function shadowTexture(shadow: Caster['shadow']): Texture | null {
  const map = shadow.map;
  if (!map) return null;
  return map.texture.format === RGFormat ? map.texture : (map.depthTexture ?? map.texture);
}

const warned = new Set<string>();

/**
 * Gives every shadow-casting light a slot (directional and spot lights share the 2D slots,
 * point lights have their own) and writes the slots' uniforms. Returns the slot of each
 * light that got one. Over budget, a light casts no shadow on our materials (warned once).
 */
export function assignShadowSlots(lights: readonly Light[], renderer: WebGLRenderer, u: ShadowUniforms): Map<Light, number> {
  const slots = new Map<Light, number>();
  let next2D = 0;
  let nextPoint = 0;
  u.slShadowMap.value.fill(null);
  u.slPointShadowMap.value.fill(null);
  for (const p of u.slShadowParams.value) p.x = 0; // intensity 0: an empty slot shadows nothing
  if (!renderer.shadowMap.enabled) return slots;
  for (const light of lights as Caster[]) {
    if (!light.castShadow || !light.shadow) continue;
    const texture = shadowTexture(light.shadow);
    if (!texture) continue;
    const point = (light as { isPointLight?: boolean }).isPointLight === true;
    const full = point ? nextPoint >= SHADOW_SLOTS_POINT : next2D >= SHADOW_SLOTS_2D;
    if (full) {
      warnOverBudget(light, point);
      continue;
    }
    const slot = point ? SHADOW_SLOTS_2D + nextPoint : next2D;
    if (point) u.slPointShadowMap.value[nextPoint++] = texture;
    else u.slShadowMap.value[next2D++] = texture;
    writeSlot(u, slot, light.shadow);
    slots.set(light, slot);
  }
  return slots;
}

function writeSlot(u: ShadowUniforms, slot: number, s: Caster['shadow']): void {
  u.slShadowMatrix.value[slot].copy(s.matrix);
  u.slShadowParams.value[slot].set(s.intensity, s.bias, s.normalBias, s.radius);
  const camera = s.camera as { near?: number; far?: number };
  u.slShadowMapSize.value[slot].set(s.mapSize.x, s.mapSize.y, camera.near ?? 0, camera.far ?? 1);
}

function warnOverBudget(light: Light, point: boolean): void {
  const key = point ? 'point' : '2d';
  if (warned.has(key)) return;
  warned.add(key);
  const budget = point ? `${SHADOW_SLOTS_POINT} point lights` : `${SHADOW_SLOTS_2D} directional and spot lights`;
  console.warn(`shading-lab: "${light.name || light.type}" casts a shadow past the budget of ${budget}; lit materials of shading-lab do not receive it.`);
}
