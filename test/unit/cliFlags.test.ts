import { describe, expect, it } from 'vitest';
import { describeOptions, flagsToQuery } from '../../tools/cli/flags';
import { PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import { LIGHTING_PAGE_SCHEMA } from '../../src/lab/pages/lighting/state';

const schemas = [
  { owner: 'Lighting page', prefix: '', schema: LIGHTING_PAGE_SCHEMA },
  { owner: 'PhongModelMaterial', prefix: 'm.', schema: PHONG_MODEL_SCHEMA },
];

describe('CLI flags come from the schemas', () => {
  it('turns flags into the page URL query, booleans alone meaning true', () => {
    const { query, errors } = flagsToQuery(['--m.shininess', '80', '--probe=plane', '--m.twoSided', '--m.diffuse', '#336699'], schemas);
    expect(errors).toEqual([]);
    expect(Object.fromEntries(query)).toEqual({ 'm.shininess': '80', probe: 'plane', 'm.twoSided': 'true', 'm.diffuse': '#336699' });
  });

  it('reports every bad flag with the option, the value and what is allowed', () => {
    const { errors } = flagsToQuery(['--m.shininess', '-1', '--probe', 'cube', '--nope', '3', 'stray', '--segments'], schemas);
    expect(errors).toEqual([
      'PhongModelMaterial: option "shininess" got -1; allowed: a finite number ≥ 0',
      "Lighting page: option \"probe\" got \"cube\"; allowed: one of 'sphere', 'plane', 'torus knot'",
      'unknown option --nope; see `shading-lab options`',
      'unexpected argument "stray"; options are --name value',
      '--segments needs a value: an integer ≥ 3 and ≤ 256',
    ]);
  });

  it('lists every option with its default and doc', () => {
    const text = describeOptions(schemas).join('\n');
    expect(text).toContain('--m.specularModel  one of \'blinn\', \'phong\' (default blinn)');
    expect(text).toContain('--segments  an integer ≥ 3 and ≤ 256 (default 64)');
  });
});
