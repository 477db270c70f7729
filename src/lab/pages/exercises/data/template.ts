// The lecture's ShaderMaterial template, the pieces every exercise starts from. three.js
// provides position, normal, uv, the matrices and cameraPosition: they are not declared.

/** The lecture's vertex shader: the normal and the position in view (camera) coordinates. */
export const VIEW_VERTEX = /* glsl */ `varying vec3 fNormal;
varying vec3 fPosition;

void main() {
  fNormal = normalize(normalMatrix * normal);
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  fPosition = viewPosition.xyz;
  gl_Position = projectionMatrix * viewPosition;
}
`;

/** The texture slides' vertex shader: the uv passed on. */
export const UV_VERTEX = /* glsl */ `varying vec2 v_uv;

void main() {
  v_uv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

/** A fragment shader: its declarations, then main's body (indented for you). */
export function fragment(declarations: string, body: string): string {
  const indented = body
    .trim()
    .split('\n')
    .map((line) => (line ? `  ${line}` : line))
    .join('\n');
  return `${declarations.trim()}\n\nvoid main() {\n${indented}\n}\n`;
}
