import { readFileSync } from 'node:fs';
import { describe, expect, expectTypeOf, it } from 'vitest';
import { generateOptionDocs, OUTPUT } from '../../scripts/genOptionDocs';
import type { FIXED_LIGHT_SCHEMA, LIGHTING_SCHEMA, PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import type { GROUND_TRUTH_SCHEMA, PATTERN_SCHEMA } from '../../src/params/pattern';
import type { TEXTURE_SAMPLER_SCHEMA, TEXTURE_SCHEMA } from '../../src/params/texture';
import type { OptionsOf, UndocumentedOptionsOf, UndocumentedValuesOf, ValuesOf } from '../../src/params/types';

// src/params/optionDocs.generated.ts gives every option its schema doc as TSDoc (what an
// editor shows on hover; test/package/package.test.ts hovers the published package).
describe('option docs', () => {
  it('the generated file is what the schemas give now (else: npm run gen:docs)', async () => {
    expect(readFileSync(OUTPUT, 'utf8')).toBe(await generateOptionDocs());
  });

  it('documenting the options changes no type: OptionsOf and ValuesOf are the schema’s own', () => {
    // checked by tsc (npm test runs it): a difference is a type error here
    expectTypeOf<OptionsOf<typeof LIGHTING_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof LIGHTING_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof PHONG_MODEL_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof PHONG_MODEL_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof FIXED_LIGHT_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof FIXED_LIGHT_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof PATTERN_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof PATTERN_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof GROUND_TRUTH_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof GROUND_TRUTH_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof TEXTURE_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof TEXTURE_SCHEMA>>();
    expectTypeOf<OptionsOf<typeof TEXTURE_SAMPLER_SCHEMA>>().toEqualTypeOf<UndocumentedOptionsOf<typeof TEXTURE_SAMPLER_SCHEMA>>();
    expectTypeOf<ValuesOf<typeof PHONG_MODEL_SCHEMA>>().toEqualTypeOf<UndocumentedValuesOf<typeof PHONG_MODEL_SCHEMA>>();
    expectTypeOf<ValuesOf<typeof PATTERN_SCHEMA>>().toEqualTypeOf<UndocumentedValuesOf<typeof PATTERN_SCHEMA>>();
    expectTypeOf<ValuesOf<typeof TEXTURE_SCHEMA>>().toEqualTypeOf<UndocumentedValuesOf<typeof TEXTURE_SCHEMA>>();
    // a schema with no generated twin (the lab's own) maps as before
    const other = { size: { type: 'number', default: 1, doc: 'A size.' } } as const;
    expectTypeOf<OptionsOf<typeof other>>().toEqualTypeOf<{ size?: number }>();
  });
});
