import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { apiNames } from '../../scripts/apiNames';
import { REPO_ROOT } from '../../tools/browser/server';

// The public API, name by name: a change here is a change for every user, so it is made on
// purpose (this list and src/index.ts together), never by an `export *` picking up a new
// internal name. `npx tsx scripts/apiNames.ts` prints the current lists.
const VALUES = [
  // materials
  'PhongModelMaterial', 'PatternMaterial', 'PatternGroundTruthMaterial', 'TextureMaterial',
  // the converter
  'toPhongModel', 'convertToPhongModel',
  // schemas, limits, errors
  'LIGHTING_SCHEMA', 'PHONG_MODEL_SCHEMA', 'FIXED_LIGHT_SCHEMA', 'PATTERN_SCHEMA', 'GROUND_TRUTH_SCHEMA', 'TEXTURE_SCHEMA', 'TEXTURE_SAMPLER_SCHEMA',
  'INLINE_LIGHTS', 'CLUSTER_THRESHOLD', 'SHADOW_BUDGET', 'OptionError',
  // lights: the light-count view's colours, the light packs a renderer holds
  'LIGHT_COUNT_RAMP', 'lightPackCount',
  // GLSL
  'LIGHTING_GLSL', 'LIGHTING_SOURCES', 'PATTERN_GLSL', 'PATTERN_SOURCES', 'AA_GLSL', 'AA_SOURCES', 'GROUND_TRUTH_GLSL', 'PATTERN_COVERAGE_GLSL', 'TEXTURE_GLSL', 'TEXTURE_SOURCES',
  'registerShadingLabChunks', 'expandShadingLabChunks',
  // textures made in code
  'bakePattern', 'checkerboardTexture', 'uvGridTexture', 'zonePlateTexture', 'siemensStarTexture', 'mipColorTexture', 'hillsTexture',
].sort();
const TYPES = [
  'PhongModelOptions', 'FixedLightInput', 'ColorInput', 'PatternOptions', 'PatternName', 'AntialiasMode', 'GroundTruthOptions',
  'TextureMaterialOptions', 'MagFilterOption', 'MinFilterOption', 'WrapOption', 'ToPhongModelOptions',
  'Schema', 'ParamSpec', 'ParamValue', 'OptionsOf', 'ValuesOf', 'BakeSource', 'CheckerboardOptions', 'DataTextureOptions',
].sort();

describe("shading-lab's public API", () => {
  const [root, reference] = apiNames(['src/index.ts', 'src/reference/index.ts']);

  it('exports exactly the listed names', () => {
    expect(root.values).toEqual(VALUES);
    expect(root.types).toEqual(TYPES);
  });

  it('exports at run time what its declarations say', async () => {
    const lib = await import('../../src/index');
    expect(Object.keys(lib).sort()).toEqual(VALUES);
  });

  it('names every export (no export *), and the lab, the CLI and the URL helpers stay out', () => {
    const source = readFileSync(join(REPO_ROOT, 'src', 'index.ts'), 'utf8');
    expect(source).not.toMatch(/^export \*/m);
    expect(source).not.toMatch(/from '\.\/(lab|cli)\/|params\/url'/);
    for (const name of ['describe', 'readQuery', 'writeQuery', 'formatParam', 'parseParam', 'reference', 'LitMaterial', 'SchemaMaterial']) expect(root.values).not.toContain(name);
  });

  it("gives the twins on the subpath 'shading-lab/reference', with types", () => {
    const pkg = JSON.parse(readFileSync(join(REPO_ROOT, 'package.json'), 'utf8'));
    expect(pkg.exports['./reference']).toEqual({ types: './dist/types/reference/index.d.ts', import: './dist/reference/index.js' });
    expect(pkg.exports['.']).toEqual({ types: './dist/types/index.d.ts', import: './dist/index.js' });
    expect(reference.values).toEqual(expect.arrayContaining(['lambert', 'blinnSpecular', 'phongSpecular', 'pattern', 'aa', 'texture']));
    // the twins are functions of numbers, not materials
    expect(reference.values.filter((n) => /Material$/.test(n))).toEqual([]);
  });
});
