import { Color } from 'three';
import { describe, expect, it } from 'vitest';
import { PHONG_MODEL_SCHEMA } from '../../src/params/lighting';
import { defaults, OptionError } from '../../src/params/schema';
import { parseParam, readQuery, writeQuery } from '../../src/params/url';

describe('schema text forms (URL state)', () => {
  it('round-trips every option that has a text form', () => {
    const values = {
      ...defaults('t', PHONG_MODEL_SCHEMA),
      diffuse: new Color('#3366cc'),
      shininess: 12.5,
      specularModel: 'phong',
      twoSided: true,
      fixedLights: [{ type: 'point', frame: 'world', direction: [0, 0, 1], position: [1, 2, 3], color: '#ff0000', intensity: 2, distance: 0, decay: 1 }].map((f) => ({ ...f, color: new Color(f.color) })),
    };
    const q = new URLSearchParams();
    writeQuery(PHONG_MODEL_SCHEMA, values, defaults('t', PHONG_MODEL_SCHEMA), q, 'm.');
    expect(q.get('m.diffuse')).toBe('3366cc');
    expect(q.has('m.ambient')).toBe(false);
    const back = readQuery('t', PHONG_MODEL_SCHEMA, new URLSearchParams(q.toString()), 'm.');
    expect(back.errors).toEqual([]);
    expect((back.values.diffuse as Color).getHexString()).toBe('3366cc');
    expect(back.values.shininess).toBe(12.5);
    expect(back.values.twoSided).toBe(true);
    const fixed = back.values.fixedLights as { position: { x: number } }[];
    expect(fixed[0].position.x).toBe(1);
  });

  it('bad text comes back as errors naming the option, never as a throw', () => {
    const q = new URLSearchParams({ shininess: '-3', specularModel: 'gouraud', diffuse: '<script>', twoSided: 'yes', fixedLights: '{not json' });
    const { values, errors } = readQuery('Lab', PHONG_MODEL_SCHEMA, q);
    expect(values).toEqual({});
    expect(errors.map((e) => e.option).sort()).toEqual(['diffuse', 'fixedLights', 'shininess', 'specularModel', 'twoSided']);
    expect(errors.every((e) => e instanceof OptionError)).toBe(true);
    expect(errors.find((e) => e.option === 'twoSided')!.message).toMatch(/allowed: 'true' or 'false'/);
  });

  it('numbers must be plain decimals', () => {
    expect(() => parseParam('t', 'shininess', PHONG_MODEL_SCHEMA.shininess, '1e400')).toThrow(/finite number/);
    expect(() => parseParam('t', 'shininess', PHONG_MODEL_SCHEMA.shininess, '0x10')).toThrow(/decimal number/);
    expect(parseParam('t', 'shininess', PHONG_MODEL_SCHEMA.shininess, ' 8 ')).toBe(8);
  });

  it('text options: any characters round-trip through the URL; too long is refused in one short line', () => {
    const schema = { edit: { type: 'text', default: '', maxLength: 60, doc: '' } } as const;
    const q = new URLSearchParams();
    const edit = 'a1b2c3d4:3:1:1:  return abs(dot(n, l)); // & ? = #';
    writeQuery(schema, { edit }, { edit: '' }, q);
    expect(readQuery('t', schema, new URLSearchParams(q.toString())).values.edit).toBe(edit);
    const long = 'x'.repeat(500);
    const { errors } = readQuery('t', schema, new URLSearchParams({ edit: long }));
    expect(errors[0].message).toMatch(/option "edit" got "x{60}"… \(500 characters\); allowed: text of at most 60 characters/);
    expect(errors[0].message.length).toBeLessThan(160);
  });
});
