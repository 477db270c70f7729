import type { OptionsOf } from '../../params/types';
import { Color, Matrix4, Vector2, Vector4, type BufferGeometry, type Camera, type Object3D, type WebGLRenderer } from 'three';
import { GROUND_TRUTH_SCHEMA } from '../../params/pattern';
import type { ParamValue } from '../../params/schema';
import { SchemaMaterial } from '../SchemaMaterial';
import { registerChunks } from '../glslChunks';
import { AA_SOURCES, PATTERN_SOURCES } from '../glslSources';
import { PATTERNS, patternDefine, patternSelection, POINT_VARIANT } from './patternChunk';

const VERTEX = /* glsl */ `
void main() {
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

// Point samples only (SL_POINT, generated from the list of patterns), through the exact plane map.
const FRAGMENT = /* glsl */ `
${/* @__PURE__ */ patternSelection([POINT_VARIANT])}
#include <sl_planeUv>
uniform vec3 slColor1;
uniform vec3 slColor2;
uniform float slFrequency;
uniform float slWidth;
uniform int slTruthSamples;
uniform float slJitter;
uniform mat4 slClipToObject;
uniform vec4 slViewport;
uniform vec2 slPlaneSize;

// PCG3D (Jarzynski & Olano 2020): an integer hash with no visible structure, so jittered
// samples average to noise, never to a pattern of their own (a float hash made moiré here).
vec2 slHash(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return vec2(v.xy) * (1.0 / 4294967296.0);
}

void main() {
  // Each sample's uv comes from its own window position through the plane's projective map.
  vec2 corner = gl_FragCoord.xy - 0.5 - slViewport.xy;
  float n = float(slTruthSamples);
  float sum = 0.0;
  for (int j = 0; j < 64; j++) {
    if (j >= slTruthSamples) break;
    for (int i = 0; i < 64; i++) {
      if (i >= slTruthSamples) break;
      vec2 cell = vec2(float(i), float(j));
      vec2 jit = mix(vec2(0.5), slHash(uvec3(uvec2(gl_FragCoord.xy), uint(i + 64 * j))), slJitter);
      vec2 frag = corner + (cell + jit) / n;
      sum += SL_POINT(slPlaneUv(frag, slViewport.zw, slClipToObject, slPlaneSize));
    }
  }
  gl_FragColor = vec4(mix(slColor2, slColor1, sum / (n * n)), 1.0);
#include <tonemapping_fragment>
#include <colorspace_fragment>
}
`;

const _m = new Matrix4();
const _v = new Vector4();

/**
 * The ground truth for a pattern on a THREE.PlaneGeometry: each pixel averages N×N
 * (≥ 16×16) point samples of the pattern over its exact footprint — the pixel square mapped
 * through the plane's projective map, the uv of each sample computed from its window position
 * by intersecting the ray with the plane (slPlaneUv, src/glsl/aa/planeUv.glsl), not from derivatives.
 * The average is of linear colours. Used by the aa benchmark and the lab's error overlay.
 */
/** PatternGroundTruthMaterial's options: GROUND_TRUTH_SCHEMA's entries, each optional. */
export type GroundTruthOptions = OptionsOf<typeof GROUND_TRUTH_SCHEMA>;

export class PatternGroundTruthMaterial extends SchemaMaterial<GroundTruthOptions> {
  declare pattern: string;
  declare color1: Color;
  declare color2: Color;
  declare frequency: number;
  declare width: number;
  declare samples: number;
  declare jitter: boolean;

  // null and undefined are no options, as three's materials take them.
  constructor(options: GroundTruthOptions | null = {}) {
    super('PatternGroundTruthMaterial', GROUND_TRUTH_SCHEMA, options ?? {});
    registerChunks(AA_SOURCES, PATTERN_SOURCES); // its shader includes the pattern and AA chunks
  }

  protected initShader(): void {
    this.uniforms = {
      slColor1: { value: new Color() },
      slColor2: { value: new Color() },
      slFrequency: { value: 10 },
      slWidth: { value: 0.5 },
      slTruthSamples: { value: 16 },
      slJitter: { value: 1 },
      slClipToObject: { value: new Matrix4() },
      slViewport: { value: new Vector4(0, 0, 1, 1) },
      slPlaneSize: { value: new Vector2(1, 1) },
    };
    this.defines = {};
    this.vertexShader = VERTEX;
    this.fragmentShader = FRAGMENT;
  }

  protected applyParam(name: string, value: ParamValue): void {
    const u = this.uniforms;
    if (name === 'color1') (u.slColor1.value as Color).copy(value as Color);
    else if (name === 'color2') (u.slColor2.value as Color).copy(value as Color);
    else if (name === 'frequency') u.slFrequency.value = value;
    else if (name === 'width') u.slWidth.value = value;
    else if (name === 'samples') u.slTruthSamples.value = value;
    else if (name === 'jitter') u.slJitter.value = value ? 1 : 0;
    else if (name === 'pattern') for (const p of PATTERNS) this.setPatternDefine(patternDefine(p), p === value);
  }

  private setPatternDefine(name: string, on: boolean): void {
    if (on) this.defines[name] = '';
    else delete this.defines[name];
  }

  override onBeforeRender(renderer: WebGLRenderer, _scene: Object3D, camera: Camera, geometry: BufferGeometry, object: Object3D): void {
    const params = (geometry as BufferGeometry & { parameters?: { width?: number; height?: number } }).parameters;
    if (!params || typeof params.width !== 'number' || typeof params.height !== 'number') {
      throw new Error('PatternGroundTruthMaterial: the geometry must be a THREE.PlaneGeometry (its exact footprint is derived from the plane)');
    }
    (this.uniforms.slPlaneSize.value as Vector2).set(params.width, params.height);
    _m.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).multiply(object.matrixWorld);
    (this.uniforms.slClipToObject.value as Matrix4).copy(_m).invert();
    renderer.getCurrentViewport(_v);
    (this.uniforms.slViewport.value as Vector4).copy(_v);
  }
}

