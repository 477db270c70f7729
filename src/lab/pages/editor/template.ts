// The lecture's template (lecture-shaders.md, "The Vertex Shader" and "Diffuse Lighting
// Shader…"), as a THREE.ShaderMaterial takes it: three declares position, normal, uv and the
// matrices itself ("you don't need to declare them"), and maps varying / gl_FragColor to
// GLSL ES 3.00. Two fixes to the slide: fPosition takes .xyz, and one `light` is declared.
// The colours are uniforms here, annotated so that the page gives them controls.

export const TEMPLATE_VERTEX = `varying vec3 fNormal;
varying vec3 fPosition;
varying vec2 fUv;

void main()
{
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);

    fNormal = normalize(normalMatrix * normal);
    fPosition = (modelViewMatrix * vec4(position, 1.0)).xyz;
    fUv = uv;
}
`;

export const TEMPLATE_FRAGMENT = `varying vec3 fNormal;
varying vec3 fPosition;
const vec3 lightDir = vec3(0, 0, 1);
uniform vec3 baseColor;    // color = 1, 0.8, 0.4
uniform vec3 lightColor;   // color = 0.5, 0.5, 0.5
uniform vec3 ambientColor; // color = 0.1, 0.1, 0.2
uniform bool twoSided;     // = false

void main()
{
    /* we need to renormalize the normal since it was interpolated */
    vec3 nhat = normalize(fNormal);
    /* deal with two sided lighting */
    float light = twoSided ? abs(dot(nhat, lightDir)) : clamp(dot(nhat, lightDir), 0.0, 1.0);

    /* brighten the base color */
    gl_FragColor = vec4((light * lightColor + ambientColor) * baseColor, 1);
}
`;

// With lights: true, three fills the uniforms of UniformsLib.lights; its own chunk declares
// them (#include <lights_pars_begin>), and the shader loops over however many there are.
// Both lights are in view coordinates, as three uploads them.
export const TEMPLATE_FRAGMENT_LIT = `#include <common>
#include <lights_pars_begin>

varying vec3 fNormal;
varying vec3 fPosition;
uniform vec3 baseColor; // color = 1, 0.8, 0.4

void main()
{
    vec3 nhat = normalize(fNormal);
    vec3 light = ambientLightColor;
#if NUM_DIR_LIGHTS > 0
    for (int i = 0; i < NUM_DIR_LIGHTS; i++) {
        light += max(dot(nhat, directionalLights[i].direction), 0.0) * directionalLights[i].color;
    }
#endif
#if NUM_POINT_LIGHTS > 0
    for (int i = 0; i < NUM_POINT_LIGHTS; i++) {
        vec3 lhat = normalize(pointLights[i].position - fPosition);
        light += max(dot(nhat, lhat), 0.0) * pointLights[i].color;
    }
#endif
    gl_FragColor = vec4(light * baseColor, 1);
}
`;

/** The template the free mode starts from. */
export const freeTemplate = (lights: boolean) => ({ vertex: TEMPLATE_VERTEX, fragment: lights ? TEMPLATE_FRAGMENT_LIT : TEMPLATE_FRAGMENT });
