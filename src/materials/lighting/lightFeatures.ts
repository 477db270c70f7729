import { CLUSTER_THRESHOLD, INLINE_LIGHTS, SHADOW_BUDGET } from '../../params/lighting';

/** What a pack's lights hold: what a specialised program is made for. */
export interface LightFeatures {
  /** Directional + point + spot lights (rows of the light texture). */
  count: number;
  /** Of which the first `global` every pixel reads (directional, and lights of unlimited range); the rest have a finite range. */
  global: number;
  /** A hemisphere light or a probe's linear part (the gradient is not zero). */
  hemisphere: boolean;
  /** A light probe's quadratic part. */
  probe: boolean;
  /** Shadow slots in use: 2D maps (directional and spot), cube maps (point). */
  shadows2D: number;
  shadowsPoint: number;
  /** The lights' shapes (lightShape) in row order, when there are at most INLINE_LIGHTS of them (else empty). */
  shapes: readonly number[];
  /** The shape every light of finite range has, or -1 when they differ (or there are none). */
  finiteShape: number;
}

export const NO_FEATURES: LightFeatures = { count: 0, global: 0, hemisphere: false, probe: false, shadows2D: 0, shadowsPoint: 0, shapes: [], finiteShape: -1 };

/** The options of a material that choose its program for a light set. */
export interface LoopOptions {
  lightLoop: 'auto' | 'uniform' | 'unrolled';
  lightCulling: 'auto' | 'clustered' | 'off';
}

/** A program for a light set: its defines (on top of the material's own) and a key naming them. */
export interface LightVariant {
  key: string;
  defines: Record<string, string>;
  clustered: boolean;
}

/** The general program: every light kind, the whole shadow budget; clustered only when the material asks for it. */
export function generalVariant(o: LoopOptions): LightVariant {
  return o.lightCulling === 'clustered' ? GENERAL_CLUSTERED : GENERAL;
}
const GENERAL: LightVariant = { key: 'general', defines: {}, clustered: false };
const GENERAL_CLUSTERED: LightVariant = { key: 'general clustered', defines: { SL_CLUSTERED: '' }, clustered: true };

/**
 * The program made for exactly what the scene holds (lightLoop 'auto'): up to INLINE_LIGHTS
 * lights unrolled from the uniform block, each with its shape compiled in (kind, decay,
 * cut-off: slPhongShapedLight), or clusters from CLUSTER_THRESHOLD lights of finite range
 * (lightCulling 'auto'; their shape compiled in when they all have one), else the texture
 * loop; and only the terms and shadow slots in use.
 */
export function specialisedVariant(f: LightFeatures, o: LoopOptions): LightVariant {
  // every material of a pack asks, every frame: made once per features and options
  let byOptions = made.get(f);
  if (!byOptions) made.set(f, (byOptions = new Map()));
  const options = `${o.lightLoop} ${o.lightCulling}`;
  let variant = byOptions.get(options);
  if (!variant) byOptions.set(options, (variant = makeVariant(f, o)));
  return variant;
}
const made = new WeakMap<LightFeatures, Map<string, LightVariant>>();

function makeVariant(f: LightFeatures, o: LoopOptions): LightVariant {
  if (o.lightLoop !== 'auto') return generalVariant(o);
  const finite = f.count - f.global;
  const clustered = o.lightCulling === 'clustered' || (o.lightCulling === 'auto' && finite >= CLUSTER_THRESHOLD);
  const defines: Record<string, string> = {
    SL_SPECIALISED: '',
    SL_SHADOW_2D_USED: String(Math.min(f.shadows2D, SHADOW_BUDGET.directionalAndSpot)),
    SL_SHADOW_POINT_USED: String(Math.min(f.shadowsPoint, SHADOW_BUDGET.point)),
  };
  if (f.hemisphere) defines.SL_HEMISPHERE = '';
  if (f.probe) defines.SL_PROBE = '';
  if (clustered) {
    defines.SL_CLUSTERED = '';
    if (f.finiteShape >= 0) defines.SL_CLUSTER_SHAPE = String(f.finiteShape);
  } else if (f.count <= INLINE_LIGHTS) {
    defines.SL_INLINE_LIGHTS = String(f.count);
    f.shapes.forEach((shape, i) => (defines[`SL_SHAPE_${i}`] = String(shape)));
  }
  const key = Object.entries(defines).map(([k, v]) => (v ? `${k}=${v}` : k)).join(' ');
  return { key, defines, clustered };
}
