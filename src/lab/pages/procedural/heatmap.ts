import {
  HalfFloatType,
  Mesh,
  OrthographicCamera,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  ShaderMaterial,
  WebGLRenderTarget,
  type Camera,
  type Material,
  type Object3D,
  type WebGLRenderer,
} from 'three';
import { registerShadingLabChunks } from '../../../materials/glslChunks';

// The error overlay: the picture and the ground truth rendered into linear float targets,
// then slColorError (src/glsl/aa/colorError.glsl) of each pixel shown as a heatmap.
const FRAGMENT = /* glsl */ `
#include <sl_colorError>
uniform sampler2D image;
uniform sampler2D truth;
uniform float maxError;
varying vec2 vUv;
// A compact 'inferno'-like ramp: black, purple, orange, pale yellow.
vec3 heat(float t) {
  vec3 a = mix(vec3(0.0), vec3(0.34, 0.06, 0.43), smoothstep(0.0, 0.33, t));
  vec3 b = mix(a, vec3(0.93, 0.41, 0.13), smoothstep(0.33, 0.7, t));
  return mix(b, vec3(0.99, 0.97, 0.64), smoothstep(0.7, 1.0, t));
}
void main() {
  vec4 a = texture2D(image, vUv);
  vec4 b = texture2D(truth, vUv);
  float e = slColorError(a.rgb, b.rgb);
  vec3 bg = vec3(0.03);
  gl_FragColor = vec4(mix(bg, heat(clamp(e / maxError, 0.0, 1.0)), step(0.5, max(a.a, b.a))), 1.0);
}
`;

export class ErrorHeatmap {
  readonly maxError = 0.15;
  private image = new WebGLRenderTarget(1, 1, { type: HalfFloatType, format: RGBAFormat });
  private truth = new WebGLRenderTarget(1, 1, { type: HalfFloatType, format: RGBAFormat });
  private quadScene = new Scene();
  private quadCamera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private quad: Mesh<PlaneGeometry, ShaderMaterial>;
  // The ground truth costs hundreds of samples per pixel: it is redrawn only when the view or
  // the pattern changed (invalidate), not every frame.
  private truthValid = false;

  invalidate(): void {
    this.truthValid = false;
  }

  constructor() {
    registerShadingLabChunks(); // a ShaderMaterial of our own, built from the library's chunks
    const material = new ShaderMaterial({
      uniforms: { image: { value: this.image.texture }, truth: { value: this.truth.texture }, maxError: { value: this.maxError } },
      vertexShader: 'varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: FRAGMENT,
      depthTest: false,
      depthWrite: false,
    });
    this.quad = new Mesh(new PlaneGeometry(2, 2), material);
    this.quadScene.add(this.quad);
  }

  /** Renders `mesh` with `material` and with `truthMaterial` off-screen, then their error to the screen. */
  render(r: WebGLRenderer, scene: Scene, camera: Camera, mesh: Object3D & { material: Material }, material: Material, truthMaterial: Material): void {
    const w = r.domElement.width, h = r.domElement.height;
    if (this.image.width !== w || this.image.height !== h) {
      this.image.setSize(w, h);
      this.truth.setSize(w, h);
      this.truthValid = false;
    }
    const before = mesh.material;
    const bg = scene.background;
    scene.background = null;
    r.setClearColor(0x000000, 0);
    const passes: [WebGLRenderTarget, Material][] = [[this.image, material]];
    if (!this.truthValid) passes.push([this.truth, truthMaterial]);
    this.truthValid = true;
    for (const [target, mat] of passes) {
      mesh.material = mat;
      r.setRenderTarget(target);
      r.clear();
      r.render(scene, camera);
    }
    r.setRenderTarget(null);
    r.setClearColor(0x000000, 1);
    scene.background = bg;
    mesh.material = before;
    r.render(this.quadScene, this.quadCamera);
  }

  dispose(): void {
    this.image.dispose();
    this.truth.dispose();
    this.quad.geometry.dispose();
    this.quad.material.dispose();
  }
}
