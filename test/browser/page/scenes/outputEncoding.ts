// The lit materials' sRGB output (src/materials/lighting/outputEncoding.ts): slSRGBTransferOETF
// evaluated into a float target, and the fragment source of the program a draw used.
import { Color, FloatType, LinearSRGBColorSpace, Mesh, OrthographicCamera, PlaneGeometry, Scene, ShaderMaterial, SRGBColorSpace, WebGLRenderTarget, type Material } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { registerShadingLabChunks } from '../../../../src/materials/glslChunks';
import { renderer } from '../../../../tools/page/gl';

const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 2);
camera.position.z = 1;

/** slSRGBTransferOETF(x) for each x given, from a float target (one pixel each, x in every channel). */
export function evalSRGBTransferOETF(args: { values: number[] }): number[] {
  registerShadingLabChunks();
  const n = args.values.length;
  const r = renderer(n, 1);
  const data = new Float32Array(n * 4);
  const material = new ShaderMaterial({
    uniforms: { values: { value: args.values } },
    vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: `#include <sl_sRGBTransferOETF>
uniform float values[${n}];
void main() {
  float x = values[int(gl_FragCoord.x)];
  gl_FragColor = slSRGBTransferOETF(vec4(x, x * 0.5, -x, 0.25));
}`,
  });
  const target = new WebGLRenderTarget(n, 1, { type: FloatType });
  const scene = new Scene().add(new Mesh(new PlaneGeometry(2, 2), material));
  r.setRenderTarget(target);
  r.render(scene, camera);
  r.readRenderTargetPixels(target, 0, 0, n, 1, data);
  r.setRenderTarget(null);
  target.dispose();
  material.dispose();
  return [...data];
}

interface DrawnSource {
  /** The main() of the program's fragment shader. */
  main: string;
  /** What the user's hook saw of the output line, if there was a hook. */
  hookSaw?: boolean;
  programs: number;
}

/** The fragment main() a PhongModelMaterial's draw used: onto the canvas or a render target, with the given output colour space and an optional user hook. */
export function drawnOutput(args: { target: 'canvas' | 'renderTarget'; outputColorSpace: 'srgb' | 'srgb-linear'; hook?: string }): DrawnSource {
  const r = renderer(8, 8);
  r.outputColorSpace = args.outputColorSpace === 'srgb' ? SRGBColorSpace : LinearSRGBColorSpace;
  const material: Material = new PhongModelMaterial({ diffuse: new Color(0.5, 0.4, 0.3) });
  const result: Partial<DrawnSource> = {};
  if (args.hook) {
    const marker = args.hook;
    material.onBeforeCompile = (shader) => {
      result.hookSaw = shader.fragmentShader.includes('#include <colorspace_fragment>');
      shader.fragmentShader = shader.fragmentShader.replace('void main() {', `void main() {\n  // ${marker}`);
    };
  }
  const scene = new Scene().add(new Mesh(new PlaneGeometry(2, 2), material));
  const target = args.target === 'renderTarget' ? new WebGLRenderTarget(8, 8) : null;
  r.setRenderTarget(target);
  r.render(scene, camera);
  r.setRenderTarget(null);
  r.outputColorSpace = SRGBColorSpace;
  const gl = r.getContext();
  const program = (r.properties.get(material) as { currentProgram: { program: WebGLProgram } }).currentProgram.program;
  const shaders = gl.getAttachedShaders(program)!;
  const fragment = shaders.find((s) => gl.getShaderParameter(s, gl.SHADER_TYPE) === gl.FRAGMENT_SHADER)!;
  const source = gl.getShaderSource(fragment)!;
  result.main = source.slice(source.lastIndexOf('void main()'));
  result.programs = r.info.programs?.length ?? 0;
  target?.dispose();
  material.dispose();
  return result as DrawnSource;
}
