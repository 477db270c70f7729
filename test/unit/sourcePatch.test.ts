import { describe, expect, it } from 'vitest';
import { applyPatch, makePatch } from '../../src/lab/pages/editor/sourcePatch';

const ORIGINAL = ['float lambert(vec3 n, vec3 l) {', '  return max(dot(n, l), 0.0);', '}', '', 'void main() {', '  gl_FragColor = vec4(1.0);', '}'].join('\n');

describe("the Shader editor's URL patch", () => {
  it('round-trips edits anywhere: changed, inserted, removed, emptied lines, first and last lines', () => {
    const lines = ORIGINAL.split('\n');
    const edits = [
      ORIGINAL,
      ORIGINAL.replace('max(dot(n, l), 0.0)', 'abs(dot(n, l))'),
      [...lines.slice(0, 2), '  // added', ...lines.slice(2)].join('\n'),
      [...lines.slice(0, 1), ...lines.slice(3)].join('\n'),
      [...lines.slice(0, 3), ...lines.slice(4)].join('\n'), // the empty line removed
      [...lines.slice(0, 3), '', ...lines.slice(3)].join('\n'), // one more empty line
      ['// top', ...lines].join('\n'),
      [...lines, '// bottom'].join('\n'),
      '',
      'a whole other shader',
    ];
    for (const edited of edits) expect(applyPatch(ORIGINAL, makePatch(ORIGINAL, edited))).toBe(edited);
  });

  it('is short for a small edit: the changed line, not the shader', () => {
    const patch = makePatch(ORIGINAL, ORIGINAL.replace('max(dot(n, l), 0.0)', 'abs(dot(n, l))'));
    expect(patch).toMatch(/^[0-9a-f]{8}:1:1:1:  return abs\(dot\(n, l\)\);$/);
  });

  it('refuses a patch made to another source, or malformed, saying why', () => {
    const patch = makePatch(ORIGINAL, ORIGINAL.replace('1.0', '0.5'));
    expect(() => applyPatch(ORIGINAL.replace('lambert', 'lambert2'), patch)).toThrow(/another version of this shader/);
    expect(() => applyPatch(ORIGINAL, 'nonsense')).toThrow(/not of the form/);
    const [hash] = patch.split(':');
    expect(() => applyPatch(ORIGINAL, `${hash}:6:5:1:x`)).toThrow(/past the shader's 7/);
    expect(() => applyPatch(ORIGINAL, `${hash}:1:1:2:x`)).toThrow(/says 2 new lines but holds 1/);
  });
});
