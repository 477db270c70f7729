import { describe, expect, it } from 'vitest';
import { parseShaderLog, prependedLines, withLineNumbers } from '../../src/lab/core/glslErrors';

// ANGLE's log, as Chromium gives it (SwiftShader and GPUs alike).
const LOG = "ERROR: 0:12: 'undefinedThing' : undeclared identifier\nERROR: 0:12: '' : compilation terminated\nWARNING: 0:3: 'x' : unused\n2 compilation errors.  No code generated.";

describe('GLSL compile errors in the user’s own line numbers', () => {
  it('reads ERROR and WARNING lines, drops ANGLE’s trailers, subtracts the prepended lines', () => {
    expect(parseShaderLog(LOG)).toEqual([
      { line: 12, message: "'undefinedThing' : undeclared identifier", severity: 'error' },
      { line: 3, message: "'x' : unused", severity: 'warning' },
    ]);
    expect(parseShaderLog(LOG, { lineOffset: 2 })[0].line).toBe(10);
  });

  it('a line in the code three adds goes to line 1 and says so', () => {
    const [d] = parseShaderLog("ERROR: 0:5: 'a' : syntax error", { lineOffset: 9, lineCount: 40 });
    expect(d).toEqual({ line: 1, message: "'a' : syntax error (at line 5 of the code three adds around yours)", severity: 'error' });
    expect(parseShaderLog("ERROR: 0:60: 'a' : x", { lineCount: 40 })[0].line).toBe(1);
  });

  it('prependedLines counts the lines in front of the user text', () => {
    expect(prependedLines('#version 300 es\nprecision highp float;\nvoid main() {}', 'void main() {}')).toBe(2);
    expect(prependedLines('abc', 'xyz')).toBe(-1);
  });

  it('withLineNumbers numbers the line after every directive by the user’s count, except unroll_loop_start and continued lines', () => {
    const text = 'a\n#include <x>\nb\n#pragma unroll_loop_start\nfor\n#define M \\\n 1\nc';
    const out = withLineNumbers(text).split('\n');
    expect(out).toEqual(['#line 1', 'a', '#include <x>', '#line 3', 'b', '#pragma unroll_loop_start', 'for', '#define M \\', ' 1', 'c']);
  });
});
