import { AmbientLight, DirectionalLight, Mesh, MeshPhongMaterial, PerspectiveCamera, Scene, TorusKnotGeometry, type Material, type WebGLProgramParametersWithUniforms } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { renderer, renderPixels } from '../../../../tools/page/gl';

// Common onBeforeCompile recipes, written for three's own materials: each edits one of
// three's #include hook points. Applied to MeshPhongMaterial and to ours, they must draw alike.
const RECIPES: Record<string, (s: WebGLProgramParametersWithUniforms) => void> = {
  tint: (s) => {
    s.fragmentShader = s.fragmentShader.replace('#include <color_fragment>', '#include <color_fragment>\n  diffuseColor.rgb *= vec3(1.0, 0.35, 0.2);');
  },
  inflate: (s) => {
    s.vertexShader = s.vertexShader.replace('#include <begin_vertex>', '#include <begin_vertex>\n  transformed += normalize(objectNormal) * 0.08;');
  },
  wobble: (s) => {
    s.uniforms.uAmount = { value: 0.15 };
    s.vertexShader = `uniform float uAmount;\n${s.vertexShader}`.replace('#include <project_vertex>', 'transformed.x += uAmount * sin(transformed.y * 6.0);\n#include <project_vertex>');
  },
  invertOutput: (s) => {
    s.fragmentShader = s.fragmentShader.replace('#include <opaque_fragment>', 'outgoingLight = vec3(1.0) - outgoingLight;\n#include <opaque_fragment>');
  },
  flatNormal: (s) => {
    s.fragmentShader = s.fragmentShader.replace('#include <normal_fragment_maps>', '#include <normal_fragment_maps>\n  normal = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));');
  },
};

/** A torus knot lit by a directional and an ambient light, drawn by three's material or ours, with or without a recipe. */
export function renderRecipe(args: { which: 'three' | 'ours'; recipe: string | null }) {
  const r = renderer(192, 192);
  const p = { color: 0xc8743a, specular: 0xffffff, shininess: 40 };
  const material: Material = args.which === 'three' ? new MeshPhongMaterial(p) : new PhongModelMaterial({ brdf: 'three', ...p });
  if (args.recipe) {
    material.onBeforeCompile = RECIPES[args.recipe];
    material.customProgramCacheKey = () => args.recipe!;
  }
  const scene = new Scene();
  const sun = new DirectionalLight(0xffffff, 2.5);
  sun.position.set(1, 2, 3);
  scene.add(sun, new AmbientLight(0x404040, 1), new Mesh(new TorusKnotGeometry(0.8, 0.28, 128, 24), material));
  const camera = new PerspectiveCamera(40, 1, 0.1, 20);
  camera.position.set(0, 0, 4.2);
  const pixels = renderPixels(r, scene, camera);
  material.dispose();
  return pixels;
}

export const RECIPE_NAMES = Object.keys(RECIPES);
