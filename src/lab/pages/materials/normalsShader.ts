import { Color, GLSL3, ShaderMaterial, Vector3 } from 'three';

/** Which matrix takes the normal from object to view space. */
export type NormalTransform = 'normal matrix' | 'model-view matrix';

// The lecture's diffuse shader, with the one line that matters made a choice: three's
// normalMatrix is the inverse transpose of the model-view matrix's upper 3×3 (right for any
// scale); mat3(modelViewMatrix) is right only for rotations and uniform scales.
const vertexShader = /* glsl */ `
out vec3 v_normal;
void main() {
#ifdef BY_MODEL_VIEW
  v_normal = mat3(modelViewMatrix) * normal;
#else
  v_normal = normalMatrix * normal;
#endif
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

const fragmentShader = /* glsl */ `
in vec3 v_normal;
uniform vec3 lightDir;
uniform vec3 diffuseColor;
uniform vec3 ambientColor;
out vec4 fragColor;
void main() {
  vec3 n = normalize(v_normal);
  float d = max(dot(n, normalize(lightDir)), 0.0);
  fragColor = vec4(ambientColor + d * diffuseColor, 1.0);
}`;

/** A ShaderMaterial lit by one view-space directional light, its normals moved by `transform` (colour linear, output as is). */
export function normalsMaterial(transform: NormalTransform, color: Color): ShaderMaterial {
  return new ShaderMaterial({
    name: `normals by the ${transform}`,
    glslVersion: GLSL3,
    defines: transform === 'model-view matrix' ? { BY_MODEL_VIEW: '' } : {},
    uniforms: {
      lightDir: { value: new Vector3(0.6, 0.8, 0.5) },
      diffuseColor: { value: color.clone() },
      ambientColor: { value: new Color(0.06, 0.06, 0.08) },
    },
    vertexShader,
    fragmentShader,
  });
}
