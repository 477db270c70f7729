import {
  FloatType,
  HalfFloatType,
  Mesh,
  OrthographicCamera,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  ShaderMaterial,
  Vector2,
  Vector4,
  WebGLRenderTarget,
  type Camera,
  type Color,
  type Material,
  type Object3D,
  type WebGLRenderer,
} from 'three';
import { registerShadingLabChunks } from '../../../index';
import { errorStats, type ErrorStats } from './errorStats';

// The quads cover the part's viewport and read the targets at the same window pixel (the
// targets are the drawing buffer's size), so a split half, a strip or a side-by-side half alike.
const QUAD_VERTEX = 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }';

// Each pixel's error (slColorError, src/glsl/aa/colorError.glsl: RMS over linear RGB) into a float
// target: R the error, G 1 where either picture has the probe. The heat map and the printed
// statistics both read this one target.
const ERROR_FRAGMENT = /* glsl */ `
#include <sl_colorError>
uniform sampler2D picture;
uniform sampler2D truth;
uniform vec2 resolution;
void main() {
  vec2 at = gl_FragCoord.xy / resolution;
  vec4 a = texture2D(picture, at);
  vec4 b = texture2D(truth, at);
  gl_FragColor = vec4(slColorError(a.rgb, b.rgb), step(0.5, max(a.a, b.a)), 0.0, 1.0);
}
`;

// The heat map over the picture: mix(picture, heat(error), opacity) on the probe, the picture elsewhere.
const DISPLAY_FRAGMENT = /* glsl */ `
uniform sampler2D picture;
uniform sampler2D errors;
uniform float maxError;
uniform float opacity;
uniform vec3 background;
uniform vec2 resolution;
// A compact 'inferno'-like ramp (display values): black, purple, orange, pale yellow — the legend's.
vec3 heat(float t) {
  vec3 a = mix(vec3(0.0), vec3(0.34, 0.06, 0.43), smoothstep(0.0, 0.33, t));
  vec3 b = mix(a, vec3(0.93, 0.41, 0.13), smoothstep(0.33, 0.7, t));
  return mix(b, vec3(0.99, 0.97, 0.64), smoothstep(0.7, 1.0, t));
}
void main() {
  vec2 at = gl_FragCoord.xy / resolution;
  vec4 p = texture2D(picture, at);
  vec2 e = texture2D(errors, at).rg;
  vec3 shown = p.a > 0.5 ? linearToOutputTexel(vec4(p.rgb, 1.0)).rgb : background;
  gl_FragColor = vec4(mix(shown, heat(clamp(e.r / maxError, 0.0, 1.0)), opacity * e.g), 1.0);
}
`;

// The statistics need a read back from the GPU: at most this often while the view moves.
const STATS_INTERVAL_MS = 250;

function quad(fragmentShader: string, uniforms: Record<string, { value: unknown }>): { scene: Scene; material: ShaderMaterial } {
  const material = new ShaderMaterial({ uniforms, vertexShader: QUAD_VERTEX, fragmentShader, depthTest: false, depthWrite: false });
  const scene = new Scene();
  scene.add(new Mesh(new PlaneGeometry(2, 2), material));
  return { scene, material };
}

/**
 * The error overlay: the picture and the ground truth rendered into linear float targets, each
 * pixel's error into a third, shown as a heat map blended over the picture, and its mean and
 * 99th percentile over the probe computed from the same target, per part of the view.
 */
export class ErrorHeatmap {
  readonly maxError = 0.15;
  private picture = new WebGLRenderTarget(1, 1, { type: HalfFloatType, format: RGBAFormat });
  private truth = new WebGLRenderTarget(1, 1, { type: HalfFloatType, format: RGBAFormat });
  private errors = new WebGLRenderTarget(1, 1, { type: FloatType, format: RGBAFormat });
  private resolution = new Vector2(1, 1);
  private errorPass = quad(ERROR_FRAGMENT, { picture: { value: this.picture.texture }, truth: { value: this.truth.texture }, resolution: { value: this.resolution } });
  private display = quad(DISPLAY_FRAGMENT, {
    picture: { value: this.picture.texture },
    errors: { value: this.errors.texture },
    maxError: { value: this.maxError },
    opacity: { value: 0.5 },
    background: { value: null },
    resolution: { value: this.resolution },
  });
  private camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  // The ground truth costs hundreds of samples per pixel: each part's is redrawn only when the
  // view or the pattern changed (invalidate), not every frame.
  private truthValid = new Set<number>();
  private statsDue = new Set<number>();
  private statsAt = new Map<number, number>();
  private boxes = new Map<number, string>();
  private readonly viewport = new Vector4();
  private readonly scissor = new Vector4();
  /** The error statistics of each part of the view (its index in render), once measured. */
  readonly stats = new Map<number, ErrorStats>();

  constructor() {
    registerShadingLabChunks(); // the error pass is a ShaderMaterial of our own, built from the library's chunks
  }

  /** The view, the pattern or a material changed: the truth is redrawn and the statistics measured again. */
  invalidate(): void {
    this.truthValid.clear();
    for (const k of this.stats.keys()) this.statsDue.add(k);
    this.statsDue.add(0);
  }

  /** 0: the picture alone; 1: the heat map alone. */
  set opacity(v: number) {
    this.display.material.uniforms.opacity.value = v;
  }

  /**
   * Draws part `part` of the view (the renderer's current scissor: a split half, a strip, or
   * all of it): `mesh` with `material` and, when stale, with `truthMaterial` off-screen, then
   * their error over the picture to the screen.
   */
  render(r: WebGLRenderer, scene: Scene, camera: Camera, mesh: Object3D & { material: Material }, material: Material, truthMaterial: Material, part: number): void {
    this.fit(r);
    const { viewport, scissor } = this.partBox(r);
    // A part that moved (the divider dragged, another layout) has no truth there yet.
    const key = `${viewport.toArray()}/${scissor.toArray()}`;
    if (this.boxes.get(part) !== key) {
      this.boxes.set(part, key);
      this.truthValid.delete(part);
      this.statsDue.add(part);
    }
    const before = mesh.material;
    const background = scene.background;
    this.display.material.uniforms.background.value = (background as Color | null)?.clone().convertLinearToSRGB() ?? null;
    scene.background = null;
    r.setClearColor(0x000000, 0);
    const pass = (target: WebGLRenderTarget, what: Material | null) => {
      target.viewport.copy(viewport);
      target.scissor.copy(scissor);
      target.scissorTest = true;
      r.setRenderTarget(target);
      r.clear();
      if (what) {
        mesh.material = what;
        r.render(scene, camera);
      } else {
        r.render(this.errorPass.scene, this.camera);
      }
    };
    pass(this.picture, material);
    if (!this.truthValid.has(part)) pass(this.truth, truthMaterial);
    this.truthValid.add(part);
    pass(this.errors, null);
    this.measure(r, part, scissor);
    r.setRenderTarget(null);
    r.setClearColor(0x000000, 1);
    scene.background = background;
    mesh.material = before;
    r.render(this.display.scene, this.camera);
  }

  private fit(r: WebGLRenderer): void {
    const w = r.domElement.width;
    const h = r.domElement.height;
    if (this.picture.width === w && this.picture.height === h) return;
    for (const t of [this.picture, this.truth, this.errors]) t.setSize(w, h);
    this.resolution.set(w, h);
    this.invalidate();
  }

  // The part's viewport and scissor in drawing-buffer pixels (the renderer keeps them in CSS pixels).
  private partBox(r: WebGLRenderer): { viewport: Vector4; scissor: Vector4 } {
    const ratio = r.getPixelRatio();
    const viewport = r.getViewport(this.viewport).multiplyScalar(ratio).floor();
    const scissor = r.getScissorTest() ? r.getScissor(this.scissor).multiplyScalar(ratio).floor() : this.scissor.copy(viewport);
    return { viewport, scissor };
  }

  private measure(r: WebGLRenderer, part: number, box: Vector4): void {
    const now = performance.now();
    const due = this.statsDue.has(part) || !this.stats.has(part);
    if (!due || now - (this.statsAt.get(part) ?? -Infinity) < STATS_INTERVAL_MS || box.z <= 0 || box.w <= 0) return;
    const rgba = new Float32Array(box.z * box.w * 4);
    r.readRenderTargetPixels(this.errors, box.x, box.y, box.z, box.w, rgba);
    this.stats.set(part, errorStats(rgba));
    this.statsAt.set(part, now);
    this.statsDue.delete(part);
  }

  dispose(): void {
    for (const t of [this.picture, this.truth, this.errors]) t.dispose();
    for (const q of [this.errorPass, this.display]) {
      q.material.dispose();
      (q.scene.children[0] as Mesh).geometry.dispose();
    }
  }
}
