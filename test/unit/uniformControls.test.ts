import { describe, expect, it } from 'vitest';
import { parseUniformControls } from '../../src/lab/core/uniformControls';

const one = (src: string) => parseUniformControls([src]);

describe('uniform controls parsed from GLSL', () => {
  it('float → slider: default range 0..1 from 0, a `// min..max = v` comment sets range and start', () => {
    expect(one('uniform float a;').controls).toEqual([{ kind: 'slider', name: 'a', min: 0, max: 1, value: 0 }]);
    expect(one('uniform highp float shine; // 1..128 = 32').controls).toEqual([{ kind: 'slider', name: 'shine', min: 1, max: 128, value: 32 }]);
    expect(one('uniform float k; // -2.5..1e1').controls).toEqual([{ kind: 'slider', name: 'k', min: -2.5, max: 10, value: -2.5 }]);
  });

  it('vec3 marked as colour → colour picker (#rrggbb or r, g, b); an unmarked vec3 gets no control', () => {
    expect(one('uniform vec3 base; // color = #ff8000').controls).toEqual([{ kind: 'color', name: 'base', value: [1, 128 / 255, 0] }]);
    expect(one('uniform vec3 tint; // colour = 0.5, 0.25, 1').controls).toEqual([{ kind: 'color', name: 'tint', value: [0.5, 0.25, 1] }]);
    expect(one('uniform vec3 c; // color').controls).toEqual([{ kind: 'color', name: 'c', value: [1, 1, 1] }]);
    expect(one('uniform vec3 lightDir;').controls).toEqual([]);
  });

  it('bool → checkbox, int → stepper (range optional), sampler2D → texture chooser', () => {
    expect(one('uniform bool twoSided; // = true').controls).toEqual([{ kind: 'checkbox', name: 'twoSided', value: true }]);
    expect(one('uniform bool b;').controls).toEqual([{ kind: 'checkbox', name: 'b', value: false }]);
    expect(one('uniform int n; // 1..8 = 3').controls).toEqual([{ kind: 'stepper', name: 'n', min: 1, max: 8, value: 3 }]);
    expect(one('uniform int m;').controls).toEqual([{ kind: 'stepper', name: 'm', min: -100, max: 100, value: 0 }]);
    expect(one('uniform sampler2D map; // = uvGrid').controls).toEqual([{ kind: 'texture', name: 'map', value: 'uvGrid' }]);
    expect(one('uniform sampler2D tex;').controls).toEqual([{ kind: 'texture', name: 'tex', value: 'checkerboard' }]);
  });

  it('several names in one declaration, both shaders merged in order, skipped names and commented-out uniforms ignored', () => {
    const vs = 'uniform float a, b; // 0..2\nuniform mat4 modelViewMatrix;\n';
    const fs = '/* uniform float hidden; */\nuniform float b; // 5..6\nuniform float time;\n// uniform float off;\nuniform vec4 v;';
    const { controls, problems } = parseUniformControls([vs, fs], new Set(['time']));
    expect(controls.map((c) => c.name)).toEqual(['a', 'b']);
    expect(controls[1]).toEqual({ kind: 'slider', name: 'b', min: 0, max: 2, value: 0 });
    expect(problems).toEqual([]);
  });

  it('bad annotations are reported naming the uniform, the value and what is allowed; a sensible control is still made', () => {
    const r = parseUniformControls(['uniform float x; // 10..0\nuniform float y; // 0..1 = 3\nuniform int n; // 0..4 = 1.5\nuniform vec3 c; // color = red\nuniform sampler2D t; // = photo\nuniform bool b; // = yes']);
    expect(r.controls.map((c) => c.kind)).toEqual(['slider', 'slider', 'stepper', 'color', 'texture', 'checkbox']);
    expect(r.controls[0]).toMatchObject({ min: 0, max: 1 });
    expect(r.controls[1]).toMatchObject({ value: 0 });
    expect(r.problems).toEqual([
      'uniform x: range "10..0" is empty; write min..max with min < max.',
      'uniform y: start value "3" is not a number in 0..1; used 0.',
      'uniform n: start value "1.5" is not an integer in 0..4; used 0.',
      'uniform c: colour "red" is not #rrggbb or r, g, b in 0..1; used white.',
      'uniform t: texture "photo" is not one of checkerboard, uvGrid; used checkerboard.',
      'uniform b: start value "yes" is not true or false; used false.',
    ]);
  });

  it('the same name declared with two types is a problem, not two controls', () => {
    const r = parseUniformControls(['uniform float q;', 'uniform int q;']);
    expect(r.controls).toHaveLength(1);
    expect(r.problems).toEqual(['uniform q is declared as float and as int; the two shaders must agree.']);
  });
});
