import { Color, Mesh, MeshPhongMaterial, PerspectiveCamera, PointLight, Scene, SphereGeometry, type Material } from 'three';
import { PhongModelMaterial } from '../../../src/materials/PhongModelMaterial';
import { expandShadingLabChunks } from '../../../src/materials/glslChunks';
import { renderer } from '../../../tools/page/gl';


export interface LightingBenchArgs {
  material: 'fragment' | 'vertex' | 'fragment, unrolled' | 'MeshPhongMaterial';
  lights: number;
  frames: number;
  size: number;
  /** Terms cut out of our shader, to measure what they cost (the image is then wrong). */
  without?: (keyof typeof ABLATIONS)[];
}

// What each cut replaces in the library (src/glsl/lighting/phongSceneLights.glsl and
// phongPackedLight.glsl), in the shader with its chunks written out. A missing text fails loudly.
const ABLATIONS = {
  hemisphere: ['slHemisphereAmbient(n, slAmbientLight, slHemisphereGradient)', 'slAmbientLight'],
  spot: [' * slSpotAttenuation(dot(l, spot.xyz), 1.0, spot.w)', ''],
} as const;

function ablate(material: PhongModelMaterial, without: (keyof typeof ABLATIONS)[]): void {
  material.onBeforeCompile = (shader) => {
    // three resolves #include after this hook: write the library's chunks out to cut into them.
    shader.fragmentShader = expandShadingLabChunks(shader.fragmentShader);
    for (const cut of without) {
      const [from, to] = ABLATIONS[cut];
      if (!shader.fragmentShader.includes(from)) throw new Error(`lighting bench: "${from}" is no longer in the shader; update ABLATIONS`);
      shader.fragmentShader = shader.fragmentShader.replace(from, to);
    }
  };
  material.customProgramCacheKey = () => without.join('+');
}

/**
 * ms per frame for a sphere filling most of the viewport under `lights` point lights.
 * Each frame ends with a 1-pixel readPixels, so the time includes the GPU's work.
 */
export function lightingFrameTimes(a: LightingBenchArgs): number[] {
  const r = renderer(a.size, a.size);
  const gl = r.getContext();
  const scene = new Scene();
  scene.background = new Color(0x000000);
  for (let i = 0; i < a.lights; i++) {
    const l = new PointLight(new Color().setHSL(i / a.lights, 0.7, 0.6), 2, 0, 1);
    const t = (i / a.lights) * Math.PI * 2;
    l.position.set(Math.cos(t) * 3, Math.sin(t * 3) * 1.5, Math.sin(t) * 3 + 1);
    scene.add(l);
  }
  const material: Material =
    a.material === 'MeshPhongMaterial'
      ? new MeshPhongMaterial({ color: 0xc8743a, specular: 0xffffff, shininess: 40 })
      : new PhongModelMaterial({
          diffuse: 0xc8743a,
          specular: 0xffffff,
          shininess: 40,
          shading: a.material === 'vertex' ? 'vertex' : 'fragment',
          lightLoop: a.material === 'fragment, unrolled' ? 'unrolled' : 'uniform',
        });
  if (a.without?.length) ablate(material as PhongModelMaterial, a.without);
  const geometry = new SphereGeometry(1, 64, 32);
  scene.add(new Mesh(geometry, material));
  const camera = new PerspectiveCamera(45, 1, 0.1, 20);
  camera.position.set(0, 0, 2.7); // the sphere spans about 85% of the height
  const pixel = new Uint8Array(4);
  const frame = () => {
    r.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  for (let i = 0; i < 3; i++) frame(); // compile and warm up
  const times: number[] = [];
  for (let i = 0; i < a.frames; i++) {
    const t0 = performance.now();
    frame();
    times.push(performance.now() - t0);
  }
  geometry.dispose();
  material.dispose();
  return times;
}
