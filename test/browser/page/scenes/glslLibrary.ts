// The GLSL library used without our materials: a user's own THREE.ShaderMaterial built from
// its chunks (the README's example), and every chunk compiled on its own.
import { Color, Mesh, OrthographicCamera, PlaneGeometry, Scene, ShaderMaterial, Vector3 } from 'three';
import { registerShadingLabChunks } from '../../../../src/materials/glslChunks';
import { buildLightingScene, makeLight, type LightingSceneSpec } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';

/** The README's example ("The GLSL library"), word for word but for where the values come from. */
export function userMaterial(u: { lightDirection: Vector3; lightColor: Color; ambient: Color; diffuse: Color; specular: Color; shininess: number }): ShaderMaterial {
  registerShadingLabChunks(); // once: #include <sl_…> now resolves in any ShaderMaterial
  return new ShaderMaterial({
    uniforms: {
      lightDirection: { value: u.lightDirection }, // unit vector towards the light, world space
      lightColor: { value: u.lightColor }, // colour × intensity
      ambient: { value: u.ambient }, // c_a × l_a
      diffuse: { value: u.diffuse },
      specular: { value: u.specular },
      shininess: { value: u.shininess },
    },
    vertexShader: /* glsl */ `
      varying vec3 vNormal;
      varying vec3 vPosition;
      void main() {
        vNormal = mat3(modelMatrix) * normal; // no non-uniform scale here
        vec4 world = modelMatrix * vec4(position, 1.0);
        vPosition = world.xyz;
        gl_Position = projectionMatrix * viewMatrix * world;
      }`,
    fragmentShader: /* glsl */ `
      #include <sl_lambert>
      #include <sl_blinnSpecular>
      uniform vec3 lightDirection, lightColor, ambient, diffuse, specular;
      uniform float shininess;
      varying vec3 vNormal;
      varying vec3 vPosition;
      void main() {
        vec3 n = normalize(vNormal);
        vec3 e = normalize(cameraPosition - vPosition);
        vec3 l = lightDirection;
        vec3 c = ambient + lightColor * (slLambert(n, l) * diffuse + slBlinnSpecular(n, l, e, shininess) * specular);
        gl_FragColor = vec4(c, 1.0);
        #include <colorspace_fragment>
      }`,
  });
}

/**
 * A lighting scene (one directional light, ambient lights; material colours as numbers)
 * drawn with the user's material: its uniforms read from the spec as a user would set them.
 */
export function renderUserShader(spec: LightingSceneSpec) {
  const m = spec.material as { diffuse: number; ambient: number; specular: number; shininess: number };
  const ambientLight = new Color(0, 0, 0);
  let sun: { direction: Vector3; color: Color } | null = null;
  for (const s of spec.lights) {
    const light = makeLight(s);
    const color = light.color.clone().multiplyScalar(light.intensity);
    if (s.kind === 'ambient') ambientLight.add(color);
    else if (s.kind === 'directional' && !sun) sun = { direction: new Vector3(...s.position!).sub(new Vector3(...(s.target ?? [0, 0, 0]))).normalize(), color };
    else throw new Error(`renderUserShader: one directional light and ambient lights only, got ${s.kind}`);
  }
  if (!sun) throw new Error('renderUserShader: needs a directional light');
  const material = userMaterial({ lightDirection: sun.direction, lightColor: sun.color, ambient: new Color(m.ambient).multiply(ambientLight), diffuse: new Color(m.diffuse), specular: new Color(m.specular), shininess: m.shininess });
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  const pixels = renderPixels(renderer(spec.size, spec.size), scene, camera);
  mesh.geometry.dispose();
  material.dispose();
  return pixels;
}

/**
 * Each chunk alone in a plain ShaderMaterial: `prelude` (what the material would declare
 * first, by chunk), the include, a main that draws black. Returns the chunks that did not
 * compile, with three's log.
 */
export function compileChunks(args: { chunks: string[]; preludes: Record<string, string> }) {
  registerShadingLabChunks();
  const r = renderer(4, 4);
  const failed: { chunk: string; log: string }[] = [];
  let current = '';
  const previous = r.debug.onShaderError;
  r.debug.onShaderError = (gl, _program, vs, fs) => failed.push({ chunk: current, log: `${gl.getShaderInfoLog(fs)} ${gl.getShaderInfoLog(vs)}`.trim() });
  const scene = new Scene();
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  const quad = new Mesh(new PlaneGeometry(2, 2));
  scene.add(quad);
  for (const chunk of args.chunks) {
    current = chunk;
    const material = new ShaderMaterial({ fragmentShader: `${args.preludes[chunk] ?? ''}\n#include <${chunk}>\nvoid main() { gl_FragColor = vec4(0.0); }` });
    quad.material = material;
    r.render(scene, camera);
    material.dispose();
  }
  r.debug.onShaderError = previous;
  quad.geometry.dispose();
  return failed;
}
