import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { LabPage, PageSchema } from '../../src/lab/core/page';
import type { ParamSpec } from '../../src/params/schema';
import { PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import { LIGHTING_PAGE_SCHEMA } from '../../src/lab/pages/lighting/state';
import { REPO_ROOT } from '../../tools/browser/server';
import { describeDemos, describeOptions, flagsToQuery } from '../../tools/cli/flags';
import { labPages } from '../../tools/cli/labPages';
import { RENDER_FLAGS, renderRequest } from '../../tools/cli/renderRequest';

const schemas = [
  { owner: 'Lighting page', prefix: '', schema: LIGHTING_PAGE_SCHEMA },
  { owner: 'PhongModelMaterial', prefix: 'm.', schema: PHONG_MODEL_SCHEMA },
];

const page = (id: string): LabPage => {
  const p = labPages.find((x) => x.id === id);
  if (!p) throw new Error(`no lab page ${id}`);
  return p;
};

/** Every flag of every page: [page, schema, option name, spec]. Textures have no text form. */
const everyFlag = labPages.flatMap((p) =>
  (p.schemas ?? []).flatMap((s) => Object.entries(s.schema).filter(([, spec]) => spec.type !== 'texture').map(([name, spec]) => ({ page: p, s, name, spec }))),
);

/** A valid text for the option other than its default, written from the spec by hand (not by the code under test). */
function validText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'enum':
      return spec.values[spec.values.length - 1];
    case 'number':
      return String(spec.max ?? (spec.min ?? 0) + 1);
    case 'boolean':
      return String(!spec.default);
    case 'color':
      return '#123456';
    case 'vector3':
      return '1,2,3';
    case 'text':
      return 'x';
    case 'list':
      return '[]';
    case 'texture':
      throw new Error('no text form');
  }
}

/** A wrong text for the option, and words its error must contain (what is allowed). */
function badText(spec: ParamSpec): { text: string; allowed: string[] } {
  switch (spec.type) {
    case 'enum':
      return { text: 'not-a-value', allowed: spec.values.map((v) => `'${v}'`) };
    case 'number':
      return spec.max !== undefined ? { text: String(spec.max + 1), allowed: [`≤ ${spec.max}`] } : { text: 'twelve', allowed: ['number'] };
    case 'boolean':
      return { text: 'maybe', allowed: ['true', 'false'] };
    case 'color':
      return { text: 'notacolour', allowed: ['colour'] };
    case 'vector3':
      return { text: '1,2', allowed: ['x,y,z'] };
    case 'text':
      return { text: 'y'.repeat(spec.maxLength + 1), allowed: [`${spec.maxLength} characters`] };
    case 'list':
      return { text: '{', allowed: ['JSON array'] };
    case 'texture':
      throw new Error('no text form');
  }
}

describe('CLI flags come from the schemas', () => {
  it('turns flags into the page URL query, booleans alone meaning true', () => {
    const { query, errors } = flagsToQuery(['--m.shininess', '80', '--probe=plane', '--m.twoSided', '--m.diffuse', '#336699'], schemas);
    expect(errors).toEqual([]);
    expect(Object.fromEntries(query)).toEqual({ 'm.shininess': '80', probe: 'plane', 'm.twoSided': 'true', 'm.diffuse': '#336699' });
  });

  it('reports every bad flag with the option, the value and what is allowed', () => {
    const { errors } = flagsToQuery(['--m.shininess', '-1', '--probe', 'cube', '--nope', '3', 'stray', '--segments', '--shininess', '3'], schemas, 'lighting');
    expect(errors).toEqual([
      'PhongModelMaterial: option "shininess" got -1; allowed: a finite number ≥ 0',
      "Lighting page: option \"probe\" got \"cube\"; allowed: one of 'sphere', 'plane', 'torus knot'",
      'unknown option --nope; `npm run cli -- options lighting` lists them',
      'unexpected argument "stray"; options are --name value',
      '--segments needs a value: an integer ≥ 3 and ≤ 256',
      'unknown option --shininess; did you mean --m.shininess? `npm run cli -- options lighting` lists them',
    ]);
  });

  it('lists every option with its default and doc', () => {
    const text = describeOptions(schemas).join('\n');
    expect(text).toContain('--m.specularModel  one of \'blinn\', \'phong\' (default blinn)');
    expect(text).toContain('--segments  an integer ≥ 3 and ≤ 256 (default 64)');
  });
});

describe('the CLI covers every lab page', () => {
  it('finds the pages the lab finds: every src/lab/pages/<id>/index.ts', () => {
    const dirs = readdirSync(join(REPO_ROOT, 'src/lab/pages')).filter((d) => existsSync(join(REPO_ROOT, 'src/lab/pages', d, 'index.ts')));
    expect(labPages.length).toBe(dirs.length);
    for (const id of ['lighting', 'procedural', 'textures', 'scene', 'editor']) expect(labPages.map((p) => p.id)).toContain(id);
  });

  it('every page declares its schemas, and none of its own keys is one of render’s flags', () => {
    for (const p of labPages) {
      expect(p.schemas?.length ?? 0, `${p.id} declares no schemas`).toBeGreaterThan(0);
      const keys = (p.schemas ?? []).flatMap((s: PageSchema) => Object.keys(s.schema).map((k) => s.prefix + k));
      for (const flag of RENDER_FLAGS) expect(keys, `${p.id} has a --${flag} of its own`).not.toContain(flag);
      expect(new Set(keys).size, `${p.id}: two schemas give the same key`).toBe(keys.length);
    }
  });

  it('options lists every flag of every page, with its doc', () => {
    for (const p of labPages) {
      const text = describeOptions(p.schemas ?? []).join('\n');
      for (const f of everyFlag.filter((x) => x.page === p)) {
        expect(text).toContain(`    --${f.s.prefix}${f.name}  `);
        expect(text).toContain(f.spec.doc);
      }
    }
    expect(everyFlag.filter((f) => f.page.id === 'procedural').map((f) => f.s.prefix + f.name)).toEqual(expect.arrayContaining(['m.pattern', 'm.antialias', 'probe', 'zoom']));
    expect(everyFlag.filter((f) => f.page.id === 'textures').map((f) => f.s.prefix + f.name)).toEqual(expect.arrayContaining(['m.minFilter', 'm.bias', 'image', 'probe']));
  });

  it('every flag of every page takes a valid value into the URL query, as the URL would', () => {
    for (const f of everyFlag) {
      const key = f.s.prefix + f.name;
      const text = validText(f.spec);
      const { query, errors } = flagsToQuery([`--${key}`, text], f.page.schemas ?? [], f.page.id);
      expect(errors, `${f.page.id} --${key} ${text}`).toEqual([]);
      expect(query.get(key)).toBe(text);
    }
  });

  it('every flag of every page refuses a bad value, naming the owner, the option, the value and what is allowed', () => {
    for (const f of everyFlag) {
      const key = f.s.prefix + f.name;
      const bad = badText(f.spec);
      const { query, errors } = flagsToQuery([`--${key}=${bad.text}`], f.page.schemas ?? [], f.page.id);
      expect(errors, `${f.page.id} --${key}=${bad.text.slice(0, 20)}`).toHaveLength(1);
      expect(errors[0].startsWith(`${f.s.owner}: option "${f.name}" got `)).toBe(true);
      expect(errors[0]).toContain(bad.text.slice(0, 20));
      for (const word of bad.allowed) expect(errors[0]).toContain(word);
      expect(query.has(key)).toBe(false);
    }
  });

  it('render takes a demo: its state, then the flags over it', () => {
    for (const p of labPages) {
      for (const preset of p.presets ?? []) {
        const { request, errors } = renderRequest(p, ['--demo', preset.id]);
        expect(errors, `${p.id} --demo ${preset.id}`).toEqual([]);
        expect(Object.fromEntries(request!.query)).toEqual({ demo: preset.id, ...preset.state });
      }
    }
    const procedural = page('procedural');
    const demo = procedural.presets![0];
    const { request } = renderRequest(procedural, [`--demo=${demo.id}`, '--m.pattern', 'checker', '--out', 'x.png', '--width', '320', '--height=200']);
    expect(request!.query.get('m.pattern')).toBe('checker');
    expect(request!.query.get('demo')).toBe(demo.id);
    expect([request!.out, request!.width, request!.height]).toEqual(['x.png', 320, 200]);
    expect(describeDemos(procedural.presets!)).toContain(`    ${demo.id}  ${demo.title}`);
  });

  it('render refuses an unknown demo, a bad size and a bad page flag, with what is allowed', () => {
    const textures = page('textures');
    const ids = textures.presets!.map((p) => `'${p.id}'`);
    const { request, errors } = renderRequest(textures, ['--demo', 'nope', '--width', '10', '--m.minFilter', 'blurry', '--height']);
    expect(request).toBeNull();
    expect(errors).toContain(`render textures: option "--demo" got "nope"; allowed: one of ${ids.join(', ')}`);
    expect(errors).toContain('--height needs a value');
    expect(errors).toContain('render: option "--width" got "10"; allowed: a whole number of pixels from 64 to 4096');
    expect(errors.find((e) => e.startsWith('TextureMaterial: option "minFilter" got "blurry"; allowed: one of'))).toBeDefined();
    expect(errors).toHaveLength(4);
  });
});
