import { GLSL3, Mesh, PlaneGeometry, ShaderMaterial } from 'three';
import { BRANCH_VARIANTS, type BranchVariant } from './state';

// A full-screen quad whose colour comes from a big path (a loop of cosines) or a small one
// (a flat gradient). The three ways of choosing are the lecture's slides, written out.
const vertexShader = /* glsl */ `
out vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}`;

const fragmentShader = /* glsl */ `
precision highp float;
in vec2 vUv;
uniform int work;
uniform bool bigPath;
out vec4 fragColor;

vec3 big(vec2 p) {
  vec3 c = vec3(0.0);
  for (int i = 0; i < work; i++) {
    float t = 0.2 * float(i) / float(work);
    c += 0.5 + 0.5 * cos(6.28318 * (vec3(p, p.x * p.y) * 2.0 + vec3(0.0, 0.33, 0.67) + t));
  }
  return c / float(work);
}
vec3 small(vec2 p) { return vec3(0.12, 0.16, 0.28) + 0.25 * vec3(p.y); }

void main() {
#ifdef EVERY_OTHER_PIXEL
  float x = mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0);
#else
  float x = vUv.x;
#endif
  vec3 c;
#if VARIANT == 0
  if (x > 0.5) { c = big(vUv); } else { c = small(vUv); }
#elif VARIANT == 1
  c = mix(small(vUv), big(vUv), step(0.5, x));
#else
  if (bigPath) { c = big(vUv); } else { c = small(vUv); }
#endif
  fragColor = vec4(c, 1.0);
}`;

export interface BranchShader {
  variant: BranchVariant;
  everyOtherPixel: boolean;
  work: number;
  bigPath: boolean;
}

/** The quad drawn with one way of choosing the path (a program per variant and condition). */
export function branchMaterial(s: BranchShader): ShaderMaterial {
  return new ShaderMaterial({
    name: `branches: ${s.variant}${s.everyOtherPixel ? ', every other pixel' : ''}`,
    glslVersion: GLSL3,
    defines: { VARIANT: BRANCH_VARIANTS.indexOf(s.variant), ...(s.everyOtherPixel ? { EVERY_OTHER_PIXEL: '' } : {}) },
    uniforms: { work: { value: s.work }, bigPath: { value: s.bigPath } },
    vertexShader,
    fragmentShader,
    depthTest: false,
    depthWrite: false,
  });
}

/** A quad covering the whole viewport (positions are clip coordinates). */
export function fullScreenQuad(): Mesh<PlaneGeometry, ShaderMaterial> {
  const mesh = new Mesh(new PlaneGeometry(2, 2));
  mesh.frustumCulled = false;
  return mesh as Mesh<PlaneGeometry, ShaderMaterial>;
}
