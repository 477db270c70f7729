import {
  AddEquation,
  AddOperation,
  AdditiveBlending,
  AlwaysDepth,
  BackSide,
  Color,
  CustomBlending,
  DoubleSide,
  EqualDepth,
  Euler,
  FrontSide,
  GreaterDepth,
  GreaterEqualDepth,
  LessDepth,
  LessEqualDepth,
  MaxEquation,
  MinEquation,
  MixOperation,
  MultiplyBlending,
  MultiplyOperation,
  NeverDepth,
  NoBlending,
  NormalBlending,
  NotEqualDepth,
  ObjectSpaceNormalMap,
  Plane,
  ReverseSubtractEquation,
  SubtractEquation,
  SubtractiveBlending,
  TangentSpaceNormalMap,
  Texture,
  Vector2,
} from 'three';
import { COLOR_STRING_FORMS, parseColorString } from './colorString';
import { OptionError } from './schema';

/**
 * The parameters three.js's own materials take (MeshPhongMaterial and the base Material),
 * by three's names. A lit material of ours accepts them all in its constructor and keeps
 * them as plain properties, exactly as three's materials do: the renderer reads them, and
 * later assignments work as in three (no validation then, as in three). Defaults are three's
 * own: they are read from a fresh three material, never re-typed here.
 *
 * Each entry says only what a value must be, so a bad one throws an OptionError naming the
 * parameter, the value and what is allowed.
 */
export type Kind =
  | { kind: 'number' }
  | { kind: 'boolean' }
  | { kind: 'string' }
  | { kind: 'color' }
  | { kind: 'texture' }
  | { kind: 'vector2' }
  | { kind: 'euler' }
  | { kind: 'planes' }
  | { kind: 'object' }
  | { kind: 'constant'; values: Record<string, number>; nullable?: boolean }
  | { kind: 'numberOrNull' }
  | { kind: 'stringOrNull' };

const SIDES = { FrontSide, BackSide, DoubleSide };
const BLENDINGS = { NoBlending, NormalBlending, AdditiveBlending, SubtractiveBlending, MultiplyBlending, CustomBlending };
const EQUATIONS = { AddEquation, SubtractEquation, ReverseSubtractEquation, MinEquation, MaxEquation };
const DEPTH_FUNCS = { NeverDepth, AlwaysDepth, LessDepth, LessEqualDepth, EqualDepth, GreaterEqualDepth, GreaterDepth, NotEqualDepth };
const COMBINES = { MultiplyOperation, MixOperation, AddOperation };
const NORMAL_MAP_TYPES = { TangentSpaceNormalMap, ObjectSpaceNormalMap };

const n: Kind = { kind: 'number' };
const b: Kind = { kind: 'boolean' };
const t: Kind = { kind: 'texture' };

/** Base THREE.Material parameters, and fog and wireframe: what every material of ours takes. */
export const MATERIAL_PARAMETERS = {
  name: { kind: 'string' },
  side: { kind: 'constant', values: SIDES },
  shadowSide: { kind: 'constant', values: SIDES, nullable: true },
  transparent: b,
  opacity: n,
  alphaTest: n,
  alphaHash: b,
  alphaToCoverage: b,
  blending: { kind: 'constant', values: BLENDINGS },
  blendSrc: n,
  blendDst: n,
  blendEquation: { kind: 'constant', values: EQUATIONS },
  blendSrcAlpha: { kind: 'numberOrNull' },
  blendDstAlpha: { kind: 'numberOrNull' },
  blendEquationAlpha: { kind: 'numberOrNull' },
  blendColor: { kind: 'color' },
  blendAlpha: n,
  depthTest: b,
  depthWrite: b,
  depthFunc: { kind: 'constant', values: DEPTH_FUNCS },
  colorWrite: b,
  stencilWrite: b,
  stencilWriteMask: n,
  stencilFunc: n,
  stencilRef: n,
  stencilFuncMask: n,
  stencilFail: n,
  stencilZFail: n,
  stencilZPass: n,
  clippingPlanes: { kind: 'planes' },
  clipIntersection: b,
  clipShadows: b,
  dithering: b,
  polygonOffset: b,
  polygonOffsetFactor: n,
  polygonOffsetUnits: n,
  premultipliedAlpha: b,
  forceSinglePass: b,
  toneMapped: b,
  visible: b,
  userData: { kind: 'object' },
  precision: { kind: 'stringOrNull' },
  allowOverride: b,
  // not on THREE.Material itself, but on every mesh material of three's, and of ours
  fog: b,
  wireframe: b,
  wireframeLinewidth: n,
} satisfies Record<string, Kind>;

/** MeshPhongMaterial's own parameters that are not options of ours (color, emissive, specular, shininess, map and vertexColors are). */
export const PHONG_PARAMETERS = {
  emissiveIntensity: n,
  emissiveMap: t,
  specularMap: t,
  lightMap: t,
  lightMapIntensity: n,
  aoMap: t,
  aoMapIntensity: n,
  bumpMap: t,
  bumpScale: n,
  normalMap: t,
  normalMapType: { kind: 'constant', values: NORMAL_MAP_TYPES },
  normalScale: { kind: 'vector2' },
  displacementMap: t,
  displacementScale: n,
  displacementBias: n,
  alphaMap: t,
  envMap: t,
  envMapRotation: { kind: 'euler' },
  envMapIntensity: n,
  combine: { kind: 'constant', values: COMBINES },
  reflectivity: n,
  refractionRatio: n,
  wireframeLinecap: { kind: 'string' },
  wireframeLinejoin: { kind: 'string' },
  flatShading: b,
} satisfies Record<string, Kind>;

function allowed(k: Kind): string {
  switch (k.kind) {
    case 'number':
      return 'a finite number';
    case 'numberOrNull':
      return 'a finite number or null';
    case 'boolean':
      return 'true or false';
    case 'string':
      return 'a string';
    case 'stringOrNull':
      return 'a string or null';
    case 'color':
      return `a THREE.Color, 0xrrggbb number or CSS colour string (${COLOR_STRING_FORMS})`;
    case 'texture':
      return 'a THREE.Texture or null';
    case 'vector2':
      return 'a THREE.Vector2';
    case 'euler':
      return 'a THREE.Euler';
    case 'planes':
      return 'an array of THREE.Plane, or null';
    case 'object':
      return 'a plain object';
    case 'constant':
      return `one of ${Object.entries(k.values)
        .map(([name, v]) => `THREE.${name} (${v})`)
        .join(', ')}${k.nullable ? ', or null' : ''}`;
  }
}

function valid(k: Kind, v: unknown): boolean {
  switch (k.kind) {
    case 'number':
      return typeof v === 'number' && Number.isFinite(v);
    case 'numberOrNull':
      return v === null || (typeof v === 'number' && Number.isFinite(v));
    case 'boolean':
      return typeof v === 'boolean';
    case 'string':
      return typeof v === 'string';
    case 'stringOrNull':
      return v === null || typeof v === 'string';
    case 'color':
      return v instanceof Color || (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= 0xffffff) || (typeof v === 'string' && parseColorString(v) !== null);
    case 'texture':
      // this copy of three's Texture, as the options of ours take (see checkTexture in schema.ts)
      return v === null || v instanceof Texture;
    case 'vector2':
      return v instanceof Vector2;
    case 'euler':
      return v instanceof Euler;
    case 'planes':
      return v === null || (Array.isArray(v) && v.every((p) => p instanceof Plane));
    case 'object':
      return v !== null && typeof v === 'object' && !Array.isArray(v);
    case 'constant':
      return (k.nullable && v === null) || Object.values(k.values).includes(v as number);
  }
}

/** Checks one three parameter; throws OptionError naming it, the value and what is allowed. */
export function checkThreeParameter(owner: string, table: Record<string, Kind>, name: string, value: unknown): void {
  const k = table[name];
  let ok = false;
  try {
    ok = valid(k, value);
  } catch {
    // a value that throws when looked at (a Proxy, a getter) is refused like any bad one
  }
  if (!ok) throw new OptionError(owner, name, value, allowed(k));
}

/**
 * Assigns a validated three parameter the way three's setValues does: colours and vectors
 * are copied into the material's own objects (so references stay stable), the rest assigned.
 */
export function assignThreeParameter(target: Record<string, unknown>, name: string, value: unknown): void {
  const current = target[name];
  if (current instanceof Color) current.copy(value instanceof Color ? value : typeof value === 'string' ? parseColorString(value)! : new Color(value as number));
  else if (current instanceof Vector2 || current instanceof Euler) current.copy(value as Vector2 & Euler);
  else target[name] = value;
}
