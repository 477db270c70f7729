// A user's code, type-checked by test/package/types.test.ts with each tsconfig here (moduleResolution
// nodenext, node16 and bundler; strict; skipLibCheck false) against the packed package in
// node_modules/shading-lab. It must compile with no error, and every `@ts-expect-error` line must
// be an error (an unneeded one is itself an error, TS2578): that is what proves a misspelt option
// is caught. Not part of the root tsconfig.json (a dot folder is outside its "include" globs).
import * as THREE from 'three';
import {
  bakePattern,
  checkerboardTexture,
  convertToPhongModel,
  INLINE_LIGHTS,
  OptionError,
  PATTERN_COVERAGE_GLSL,
  PatternGroundTruthMaterial,
  PatternMaterial,
  PHONG_MODEL_SCHEMA,
  PhongModelMaterial,
  SHADOW_BUDGET,
  TextureMaterial,
  toPhongModel,
  type FixedLightInput,
  type OptionsOf,
  type PatternOptions,
  type PhongModelOptions,
  type TextureMaterialOptions,
} from 'shading-lab';
import { lambert, pattern, phongSpecular, type Vec3 } from 'shading-lab/reference';

// The README's examples
const phong = new PhongModelMaterial({ brdf: 'three', color: 0xc8743a, specular: 0xffffff, shininess: 40, normalMap: null, side: THREE.DoubleSide });
const lecture = new PhongModelMaterial({ color: '#c8743a', ambient: '#3355aa', specularModel: 'phong', shading: 'vertex', space: 'world' });
lecture.shininess = 80;
lecture.specularModel = 'blinn';
const stripes = new PatternMaterial({ pattern: 'stripes', frequency: 40, width: 0.4, antialias: 'box' });
stripes.lit = true;
const textured = new TextureMaterial({ map: checkerboardTexture(), minFilter: 'linearMipmapLinear', anisotropy: 8, lod: 'auto', bias: 1 });
textured.display = 'mipColors';
const truth = new PatternGroundTruthMaterial({ pattern: 'checker' });

// Options as values of their own types
const light: FixedLightInput = { type: 'point', frame: 'world', position: [0, 2, 3], intensity: 2 };
const phongOptions: PhongModelOptions = { fixedLights: [light], twoSided: true, emissiveIntensity: 0.5 };
const patternOptions: PatternOptions = { pattern: 'rings', color1: [1, 0.5, 0], lit: true, shininess: 8 };
const textureOptions: TextureMaterialOptions = { wrap: 'mirror', displacementMap: null, displacementScale: 0.2 };
const sameAsPattern: OptionsOf<typeof PatternMaterial.schema> = patternOptions;
phong.setOptions(phongOptions);

// Values read back are three's types
const diffuse: THREE.Color = lecture.diffuse;
const ambient: THREE.Color | null = lecture.ambient;
const shininess: number = phong.shininess;
const map: THREE.Texture | null = textured.map;

// The converter, the limits, the GLSL, the schemas, the errors
const converted: number = convertToPhongModel(new THREE.Scene(), { dispose: true });
const one: PhongModelMaterial = toPhongModel(new THREE.MeshStandardMaterial(), { brdf: 'classic' });
const baked: THREE.DataTexture = bakePattern(stripes, 256);
const limits: number = INLINE_LIGHTS + SHADOW_BUDGET.directionalAndSpot + SHADOW_BUDGET.point;
const glsl: string = PATTERN_COVERAGE_GLSL;
const shininessDoc: string = PHONG_MODEL_SCHEMA.shininess.doc;
try {
  new PhongModelMaterial({ shininess: -1 });
} catch (e) {
  if (e instanceof OptionError) console.log(e.option, e.allowed);
}

// The twins, from the subpath
const n: Vec3 = [0, 0, 1];
const twins: number = lambert(n, n) + phongSpecular(n, n, n, 30) + pattern.stripes([0.25, 0.5], 10, 0.5);

// Misspelt options, wrong values: each is an error.
// @ts-expect-error 'shinines' is not an option
new PhongModelMaterial({ shinines: 4 });
// @ts-expect-error 'patern' is not an option
new PatternMaterial({ patern: 'dots' });
// @ts-expect-error 'lodd' is not an option
new TextureMaterial({ lodd: 'grad' });
// @ts-expect-error 'nearest' is not a value of lod
new TextureMaterial({ lod: 'nearest' });
// @ts-expect-error 'intensty' is not an option of a fixed light
new PhongModelMaterial({ fixedLights: [{ intensty: 2 }] });
// @ts-expect-error three's own parameters are typed as three types them
new PhongModelMaterial({ side: 'double' });
// @ts-expect-error a property takes the option's values only
lecture.specularModel = 'phongg';
// @ts-expect-error setOptions takes the material's options only
lecture.setOptions({ shinines: 4 });

export { ambient, baked, converted, diffuse, glsl, limits, map, one, sameAsPattern, shininess, shininessDoc, textureOptions, truth, twins };
