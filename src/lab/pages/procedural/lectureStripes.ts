import { Color, ShaderMaterial } from 'three';

// The lecture's stripes shader ("A Shader... Stripes" and "Step vs. SmoothStep"), as written:
// the blur is smoothstep(sw - blur, sw + blur, su) on su = fract(u·stripes), which softens the
// 0→1 edge at su = sw only; the 1→0 edge, where su wraps, stays a step ("Warning - this is one
// sided!"). The library's 'blur' smooths both (slPulseSmooth). The only change: three's output
// colour conversion at the end, so its colours are PatternMaterial's and only the edges differ.
const VERTEX = /* glsl */ `
varying vec2 v_uv;
void main() {
  v_uv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

const FRAGMENT = /* glsl */ `
varying vec2 v_uv;

uniform vec3 color1;
uniform vec3 color2;
uniform float sw;
uniform float stripes;
uniform float blur;

void main()
{
    float su = fract(v_uv.x * stripes);
    // blur 0 is the lecture's step(sw, su); smoothstep(a, a, x) is undefined in GLSL.
    float st = blur > 0.0 ? smoothstep(sw - blur, sw + blur, su) : step(sw, su);
    vec3 color = mix(color1, color2, st);
    gl_FragColor = vec4(color, 1);
    #include <colorspace_fragment>
}
`;

/** The lecture's stripes: `set` takes PatternMaterial's option values (color1, color2, width, frequency, blur). */
export class LectureStripesMaterial extends ShaderMaterial {
  constructor() {
    super({
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      uniforms: { color1: { value: new Color() }, color2: { value: new Color() }, sw: { value: 0.5 }, stripes: { value: 10 }, blur: { value: 0 } },
    });
  }

  set(o: { color1: Color; color2: Color; width: number; frequency: number; blur: number }): void {
    this.uniforms.color1.value.copy(o.color1);
    this.uniforms.color2.value.copy(o.color2);
    this.uniforms.sw.value = o.width;
    this.uniforms.stripes.value = o.frequency;
    this.uniforms.blur.value = o.blur;
  }
}
