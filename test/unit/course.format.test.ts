import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { resolveTarget } from '../../src/course/resolve';
import { BUILT_IN } from '../../src/course/sets';
import { inLectureOrder } from '../../src/course/sets/sections';
import { brokenRules, stripComments, unsetUniforms } from '../../src/course/source';
import { parseSet, validateSet } from '../../src/course/validate';

// The exercise-set format: what validation accepts and how it refuses (the field path, the
// value, what is allowed), and the built-in course read through it.

const lecture = JSON.parse(readFileSync('src/course/sets/lecture.json', 'utf8'));
const clone = () => JSON.parse(JSON.stringify(lecture));
const refusal = (v: unknown) => {
  const r = validateSet(v);
  if (r.ok) throw new Error('accepted');
  return r.errors.join('\n');
};

describe('validateSet', () => {
  it('accepts the built-in lecture set', () => {
    const r = validateSet(lecture);
    expect(r.ok).toBe(true);
  });

  it('refuses invalid JSON with the parser’s words', () => {
    const r = parseSet('{"format": "shading-lab-exercises/1",');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]).toMatch(/^not valid JSON: /);
  });

  it('refuses a wrong format tag, naming the value and the one allowed', () => {
    expect(refusal({ ...clone(), format: 'shading-lab-exercises/2' })).toBe('format: got "shading-lab-exercises/2"; expected "shading-lab-exercises/1"');
  });

  it('refuses a missing field with its path', () => {
    const s = clone();
    delete s.exercises[2].solution;
    expect(refusal(s)).toBe('exercises[2].solution: missing; this field is required');
  });

  it('refuses a wrong value deep in a view, naming the path, the value and what is allowed', () => {
    const s = clone();
    s.exercises[0].views[1].camera = [0, 'up', 3];
    s.exercises[4].geometry = 'teapot';
    expect(refusal(s)).toBe(
      'exercises[0].views[1].camera: got [0,"up",3]; expected three finite numbers [x, y, z]\n' +
        'exercises[4].geometry: got "teapot"; expected one of "knot", "bowl", "coarseSphere", "plane", "colouredKnot", "sphere", "box"',
    );
  });

  it('refuses markup in a title or a statement (plain text only)', () => {
    const s = clone();
    s.exercises[0].title = 'Diffuse <img src=x onerror=alert(1)>';
    expect(refusal(s)).toMatch(/^exercises\[0\]\.title: holds markup \("<img src=x onerror=alert\(1\)>"\); it is plain text/);
    const t = clone();
    t.exercises[1].statement = 'Light it &amp; done';
    expect(refusal(t)).toMatch(/^exercises\[1\]\.statement: holds markup \("&amp;"\)/);
    // comparisons are not markup
    const u = clone();
    u.exercises[1].statement = 'Where n·l < 0 and x > 1, nothing: a < b is plain text.';
    expect(validateSet(u).ok).toBe(true);
  });

  it('treats __proto__ and constructor as unknown keys, and reads nothing through a prototype', () => {
    const s = JSON.parse(JSON.stringify(clone()).replace('"id":"diffuse-clamp",', '"id":"diffuse-clamp","__proto__":{"polluted":true},'));
    expect(refusal(s)).toMatch(/^exercises\[0\]: unknown field "__proto__"; allowed: id, title/);
    const c = clone();
    c.exercises[3].views[0].constructor = 1;
    expect(refusal(c)).toMatch(/^exercises\[3\]\.views\[0\]: unknown field "constructor"/);
    const o = clone();
    o.exercises[0].target.options.constructor = { x: 1 };
    expect(refusal(o)).toMatch(/^exercises\[0\]\.target\.options: unknown field "constructor"/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('refuses fewer than two views, a duplicated id and a target naming a uniform a view does not set', () => {
    const s = clone();
    s.exercises[0].views = [s.exercises[0].views[0]];
    s.exercises[1].id = 'diffuse-ambient';
    s.exercises[5].target.options.diffuse = { uniform: 'baseColour' };
    const e = refusal(s);
    expect(e).toContain('exercises[0].views: 1 item; at least 2 needed');
    expect(e).toContain('exercises[5].target.options.diffuse.uniform: got "baseColour"; expected a uniform that every view sets (views[0] sets emissive, ambient');
    const d = clone();
    d.exercises[1].id = 'diffuse-ambient';
    expect(refusal(d)).toBe('exercises[2].id: "diffuse-ambient" is the id of an earlier exercise; ids must differ');
  });

  it('refuses a uniform value that is neither a number, three numbers nor a texture', () => {
    const s = clone();
    s.exercises[0].views[0].uniforms.lightColor = [1, 1];
    s.exercises[10].views[0].uniforms.tex = { texture: 'marble' };
    const e = refusal(s);
    expect(e).toContain('exercises[0].views[0].uniforms.lightColor: got [1,1]; expected three finite numbers [x, y, z]');
    expect(e).toContain('exercises[10].views[0].uniforms.tex.texture: got "marble"; expected one of "uvGrid", "checker"');
  });
});

describe('targets that follow the view', () => {
  it('replace {"uniform": name} by the view’s value, anywhere in the options', () => {
    const ex = BUILT_IN.exercises.find((e) => e.id === 'full-model')!;
    const [a, b] = ex.views.map((v) => resolveTarget(ex.target!, v));
    expect(a.options.diffuse).toEqual(ex.views[0].uniforms.baseColor);
    expect((a.options.fixedLights as { direction: unknown }[])[1].direction).toEqual(ex.views[0].uniforms.light2Dir);
    expect((b.options.fixedLights as { direction: unknown }[])[1].direction).toEqual(ex.views[1].uniforms.light2Dir);
    expect(b.ambientLight).toEqual(ex.views[1].uniforms.ambientLight);
    const tex = BUILT_IN.exercises.find((e) => e.id === 'texture-bias')!;
    expect(resolveTarget(tex.target!, tex.views[1]).options).toEqual({ bias: 0.75, map: { texture: 'checker' } });
  });
});

describe('the built-in course', () => {
  it('is the lecture set in the lecture’s order, every exercise with at least three mistakes and two views', () => {
    expect(BUILT_IN.exercises.length).toBeGreaterThanOrEqual(15);
    expect(BUILT_IN.exercises.map((e) => e.id).slice(0, 3)).toEqual(['diffuse-clamp', 'two-sided-abs', 'diffuse-ambient']);
    for (const ex of BUILT_IN.exercises) {
      expect(ex.mistakes.length, ex.id).toBeGreaterThanOrEqual(3);
      expect(new Set(ex.mistakes.map((m) => m.message)).size, ex.id).toBe(ex.mistakes.length);
      expect(ex.views.length, ex.id).toBeGreaterThanOrEqual(2);
    }
  });

  it('the normal-matrix exercise has a view with non-uniform scale', () => {
    const ex = BUILT_IN.exercises.find((e) => e.id === 'world-space')!;
    expect(ex.views.some((v) => v.scale && new Set(v.scale).size > 1)).toBe(true);
  });

  it('orders by section, unknown sections last, stable within a section', () => {
    const got = inLectureOrder([{ section: 'fwidth: just right!', n: 1 }, { n: 2 }, { section: 'Phong Model', n: 3 }, { section: 'Phong Model', n: 4 }, { section: 'Nowhere', n: 5 }]);
    expect(got.map((x) => x.n)).toEqual([3, 4, 1, 2, 5]);
  });
});

describe('source checks', () => {
  const stripes = BUILT_IN.exercises.find((e) => e.id === 'stripes')!;
  it('a forbidden `if` is found in code, not in comments, with its stage and line', () => {
    const withIf = { vertex: stripes.solution.vertex, fragment: 'void main() {\n  // if you like\n  /* if */ float x = 1.0;\n  if (x > 0.5) gl_FragColor = vec4(1.0);\n}' };
    expect(brokenRules(stripes.rules, withIf)).toEqual(['This exercise is written without branches: pick the colour with step and mix, not an if. (“if” in the fragment shader, line 4)']);
    expect(brokenRules(stripes.rules, stripes.solution)).toEqual([]);
    expect(stripComments('a // b\nc /* d\ne */ f')).toBe('a \nc     \n     f');
  });

  it('a ternary `?:` is a branch too: found in code, not in comments, where an exercise forbids branches', () => {
    const ternary = { vertex: stripes.solution.vertex, fragment: 'void main() {\n  // a ? b : c would be shorter\n  /* why? */ float x = 1.0;\n  gl_FragColor = vec4(x > 0.5 ? 1.0 : 0.0);\n}' };
    expect(brokenRules(stripes.rules, ternary)).toEqual(['The ternary a ? b : c is a branch too: pick the colour with step and mix. (“?” in the fragment shader, line 4)']);
    const commentsOnly = { vertex: stripes.solution.vertex, fragment: '// which? a ? b : c\n/* and? */\nvoid main() { gl_FragColor = vec4(1.0); }' };
    expect(brokenRules(stripes.rules, commentsOnly)).toEqual([]);
    const builtIns = BUILT_IN.exercises.find((e) => e.id === 'built-ins')!;
    expect(brokenRules(builtIns.rules, { vertex: '', fragment: 'void main() { float t = 0.3 < 0.5 ? 1.0 : 0.0; }' })).toHaveLength(1);
    // both words and "?" in the format; anything else is refused naming the field
    const set = clone();
    set.exercises[12].rules.forbid.push({ token: '?:', message: 'no' });
    expect(refusal(set)).toMatch(/exercises\[12\]\.rules\.forbid\[2\]\.token: got "\?:"; expected a GLSL word such as "if" or "for", or "\?" \(the ternary operator\)/);
  });

  it('warns of a declared uniform no view sets, naming the likely one', () => {
    const code = { vertex: 'uniform float time;\nvoid main() {}', fragment: 'uniform vec3 color1;\nuniform vec3 colr2;\nuniform float unheard;\nuniform mat3 normalMatrix;' };
    expect(unsetUniforms(code, stripes.views)).toEqual([
      'uniform colr2 is declared, but this exercise sets no uniform of that name, so it reads 0: did you mean color2?',
      'uniform unheard is declared, but this exercise sets no uniform of that name, so it reads 0 (it sets color1, color2, sw, stripes).',
    ]);
  });
});

describe('the JSON Schema file', () => {
  const schema = JSON.parse(readFileSync('src/course/exercises.schema.json', 'utf8'));
  it('names the same fields, required fields, geometries and textures as the validator', async () => {
    const { GEOMETRIES, TEXTURES, SET_FORMAT } = await import('../../src/course/format');
    const ex = schema.$defs.exercise;
    expect(schema.properties.format.const).toBe(SET_FORMAT);
    expect(ex.properties.geometry.enum).toEqual([...GEOMETRIES]);
    expect(schema.$defs.texture.enum).toEqual([...TEXTURES]);
    // each field the schema allows is accepted by the validator (and an extra one is not)
    const base = clone().exercises[0];
    for (const key of Object.keys(ex.properties)) expect(key in base || ['section', 'doubleSided', 'vertexColors', 'lights', 'hints', 'mistakes', 'target', 'rules'].includes(key), key).toBe(true);
    for (const key of ex.required) {
      const s = clone();
      delete s.exercises[0][key];
      expect(refusal(s)).toBe(`exercises[0].${key}: missing; this field is required`);
    }
    const s = clone();
    s.exercises[0].colour = 1;
    expect(refusal(s)).toMatch(new RegExp(`unknown field "colour"; allowed: ${Object.keys(ex.properties).join(', ')}$`));
  });
});
