import { Color } from 'three';
import { describe, expect, it } from 'vitest';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { PatternGroundTruthMaterial } from '../../src/materials/pattern/PatternGroundTruthMaterial';
import { PATTERN_SCHEMA } from '../../src/params/pattern';
import { OptionError } from '../../src/params/schema';
import { readQuery } from '../../src/params/url';

describe('PatternMaterial options', () => {
  it('defaults, properties and defines', () => {
    const m = new PatternMaterial();
    expect(m.pattern).toBe('stripes');
    expect(m.antialias).toBe('box');
    expect(m.lit).toBe(false);
    expect(m.defines.SL_PATTERN_STRIPES).toBe('');
    expect(m.defines.SL_AA_BOX).toBe('');
    expect('SL_LIT' in m.defines).toBe(false);
    m.pattern = 'dots';
    m.antialias = 'supersample';
    m.samples = 6;
    m.lit = true;
    expect(m.defines.SL_PATTERN_DOTS).toBe('');
    expect('SL_PATTERN_STRIPES' in m.defines).toBe(false);
    expect(m.defines.SL_AA_SUPERSAMPLE).toBe('');
    expect(m.defines.SL_LIT).toBe('');
    expect(m.uniforms.slSamples.value).toBe(6);
    (m as unknown as { color1: unknown }).color1 = '#ff0000'; // any colour input, stored as THREE.Color
    expect(m.color1).toBeInstanceOf(Color);
    expect((m.uniforms.slColor1.value as Color).r).toBeCloseTo(1, 6);
    m.frequency = 42;
    expect(m.uniforms.slFrequency.value).toBe(42);
  });

  it('copy and clone keep every option', () => {
    const a = new PatternMaterial({ pattern: 'rings', antialias: 'fwidth', frequency: 7, width: 0.2, color2: 0x00ff00, lit: true, shininess: 64 });
    const b = a.clone() as PatternMaterial;
    expect(b.pattern).toBe('rings');
    expect(b.antialias).toBe('fwidth');
    expect(b.frequency).toBe(7);
    expect(b.width).toBe(0.2);
    expect(b.lit).toBe(true);
    expect(b.shininess).toBe(64);
    expect(b.color2.equals(a.color2)).toBe(true);
    expect(b.defines.SL_AA_FWIDTH).toBe('');
  });

  const bad: [string, unknown, RegExp][] = [
    ['pattern', 'zigzag', /one of 'stripes', 'checker', 'grid', 'dots', 'rings'/],
    ['antialias', 'msaa', /one of 'none', 'blur', 'fwidth', 'box', 'supersample'/],
    ['frequency', 0, /> 0/],
    ['frequency', -3, /> 0/],
    ['frequency', Number.NaN, /finite number/],
    ['frequency', '10', /finite number/],
    ['width', -0.1, /≥ 0 and ≤ 1/],
    ['width', 1.5, /≥ 0 and ≤ 1/],
    ['blur', -0.01, /≥ 0 and ≤ 0.5/],
    ['blur', 0.6, /≥ 0 and ≤ 0.5/],
    ['samples', 0, /integer ≥ 1 and ≤ 8/],
    ['samples', 9, /integer ≥ 1 and ≤ 8/],
    ['samples', 2.5, /integer ≥ 1 and ≤ 8/],
    ['color1', 'not-a-colour', /a colour/],
    ['color2', [1, 2], /a colour/],
    ['lit', 'yes', /true or false/],
    ['shininess', -1, /≥ 0/],
    ['specularModel', 'cook-torrance', /'blinn', 'phong'/],
  ];
  for (const [name, value, allowed] of bad) {
    it(`rejects ${name} = ${String(value)} (constructor and property) naming option, value and what is allowed`, () => {
      const expectClear = (fn: () => void) => {
        try {
          fn();
        } catch (e) {
          expect(e).toBeInstanceOf(OptionError);
          const err = e as OptionError;
          expect(err.message).toContain('PatternMaterial');
          expect(err.message).toContain(`"${name}"`);
          expect(err.message).toMatch(allowed);
          return;
        }
        throw new Error('did not throw');
      };
      expectClear(() => new PatternMaterial({ [name]: value } as never));
      const m = new PatternMaterial();
      const before = m.getParam(name);
      expectClear(() => ((m as unknown as Record<string, unknown>)[name] = value));
      expect(m.getParam(name)).toEqual(before); // the last good value stays
    });
  }

  it('rejects an unknown option, listing the known ones', () => {
    expect(() => new PatternMaterial({ frequncy: 3 } as never)).toThrow(/option "frequncy".*a known option: pattern, color1, color2, frequency/);
  });

  it('URL text: bad entries are reported, good ones read', () => {
    const q = new URLSearchParams('pattern=grid&frequency=abc&width=2&antialias=box&samples=3');
    const { values, errors } = readQuery('PatternMaterial', PATTERN_SCHEMA, q);
    expect(values).toMatchObject({ pattern: 'grid', antialias: 'box', samples: 3 });
    expect(errors.map((e) => e.option).sort()).toEqual(['frequency', 'width']);
  });

  it('the ground truth takes at least 16×16 samples', () => {
    expect(() => new PatternGroundTruthMaterial({ samples: 8 })).toThrow(/option "samples" got 8; allowed: an integer ≥ 16 and ≤ 64/);
    expect(new PatternGroundTruthMaterial({ samples: 24 }).samples).toBe(24);
  });
});
