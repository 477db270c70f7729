import { describe, expect, it } from 'vitest';
import { GUARD_DISCARD, GUARD_STEP, guardLoops } from '../../src/course/guard/loopGuard';
import { guardStage } from '../../src/course/guard/guardShader';
import { withLineNumbers } from '../../src/lab/core/glslErrors';
import { BUILT_IN } from '../../src/course/sets';
const EXERCISES = BUILT_IN.exercises;

const G = GUARD_STEP;
const lines = (s: string) => s.split('\n').length;

describe('guardLoops: each loop form gets the guard first in its body, on the same lines', () => {
  it('while (true) with a break far away', () => {
    const src = 'void main() {\n  float a = 0.0;\n  while (true) { a += sin(a); if (a > 1e30) break; }\n  gl_FragColor = vec4(a);\n}';
    const r = guardLoops(src);
    expect(r.loops).toBe(1);
    expect(r.unguarded).toEqual([]);
    expect(r.text.split('\n')[2]).toBe(`  while (true) { ${G} a += sin(a); if (a > 1e30) break; }`);
    expect(lines(r.text)).toBe(lines(src));
  });

  it('a for loop of 10^7, for(;;) and a bound that is a uniform', () => {
    const src = 'uniform int n;\nvoid f() {\n  for (int i = 0; i < 10000000; i++) { x += 1.0; }\n  for(;;){}\n  for (int i = 0; i < n; ++i)\n  {\n    x *= 2.0;\n  }\n}';
    const r = guardLoops(src);
    expect(r.loops).toBe(3);
    const out = r.text.split('\n');
    expect(out[2]).toBe(`  for (int i = 0; i < 10000000; i++) { ${G} x += 1.0; }`);
    expect(out[3]).toBe(`  for(;;){ ${G}}`);
    expect(out[5]).toBe(`  { ${G}`);
    expect(lines(r.text)).toBe(lines(src));
  });

  it('do … while: the guard in the body, the tail while is not a second loop', () => {
    const r = guardLoops('void f() {\n  int i = 0;\n  do {\n    i++;\n  } while (++i < count);\n}');
    expect(r.loops).toBe(1);
    expect(r.text.split('\n')[2]).toBe(`  do { ${G}`);
    expect(r.text.split('\n')[4]).toBe('  } while (++i < count);');
  });

  it('loops without braces (nested, do, an if/else body, an empty body) get braces on their own lines', () => {
    const src = [
      'void f() {',
      '  for (int i = 0; i < 4; i++)',
      '    for (int j = 0; j < 4; j++) s += float(i * j);',
      '  while (x < 1.0) if (y) x += 0.1; else x += 0.2;',
      '  do x *= 0.5; while (x > 1.0);',
      '  while (g(x));',
      '}',
    ].join('\n');
    const r = guardLoops(src);
    expect(r.loops).toBe(5);
    expect(r.unguarded).toEqual([]);
    expect(r.text.split('\n')).toEqual([
      'void f() {',
      '  for (int i = 0; i < 4; i++)',
      `    { ${G} for (int j = 0; j < 4; j++) { ${G} s += float(i * j); } }`,
      `  while (x < 1.0) { ${G} if (y) x += 0.1; else x += 0.2; }`,
      `  do { ${G} x *= 0.5; } while (x > 1.0);`,
      `  while (g(x)){ ${G} ; }`,
      '}',
    ]);
  });

  it('nested braced loops each count; continue needs nothing (it passes the guard at the next iteration)', () => {
    const r = guardLoops('for (int i = 0; i < 3; i++) {\n  for (int j = 0; j < 3; j++) {\n    if (j == 1) continue;\n  }\n}');
    expect(r.loops).toBe(2);
    expect(r.text).toBe(`for (int i = 0; i < 3; i++) { ${G}\n  for (int j = 0; j < 3; j++) { ${G}\n    if (j == 1) continue;\n  }\n}`);
  });

  it('comments and preprocessor lines are left alone; the for after three’s unroll pragma too', () => {
    const src = [
      '// for (;;) in a comment',
      '/* while (true)',
      '   do */',
      '#define N 4',
      '#if N > 2 // for',
      'void f() {',
      '  #pragma unroll_loop_start',
      '  for ( int i = 0; i < 4; i ++ ) { g( UNROLLED_LOOP_INDEX ); }',
      '  #pragma unroll_loop_end',
      '  for (int k = 0; k < N; k++) { h(k); } // formula, whileX, dot',
      '}',
      '#endif',
    ].join('\n');
    const r = guardLoops(src);
    expect(r.loops).toBe(1);
    const out = r.text.split('\n');
    expect(out.slice(0, 9)).toEqual(src.split('\n').slice(0, 9));
    expect(out[9]).toBe(`  for (int k = 0; k < N; k++) { ${G} h(k); } // formula, whileX, dot`);
    expect(out.slice(10)).toEqual(['}', '#endif']);
  });

  it('a loop in a #define is reported as unguarded, at its line', () => {
    const r = guardLoops('float x;\n#define LOOP(n) for (int i = 0; i < n; i++)\nvoid main() { LOOP(3) x += 1.0; }');
    expect(r.unguarded).toHaveLength(1);
    expect(r.unguarded[0].line).toBe(2);
    expect(r.unguarded[0].reason).toMatch(/#define holds a loop/);
  });

  it('discard lets the check go on; main is renamed sl_main', () => {
    const r = guardLoops('void main() {\n  if (a < 0.5) discard;\n  gl_FragColor = vec4(1);\n}');
    expect(r.mainRenamed).toBe(true);
    expect(r.text).toBe(`void sl_main() {\n  if (a < 0.5) ${GUARD_DISCARD}\n  gl_FragColor = vec4(1);\n}`);
  });

  it('is idempotent: its own output comes back unchanged, for every form above and every built-in solution', () => {
    const forms = [
      'void main() { while (true) { a += 1.0; } for(;;) x; do y; while (z); for (int i=0;i<n;i++) for (;;) { if (q) discard; } }',
      'void main() { do { i++; } while (i < 3); while (a) while (b) c; }',
    ];
    const solutions = EXERCISES.flatMap((e) => [e.solution.vertex, e.solution.fragment]);
    for (const s of [...forms, ...solutions]) {
      const once = guardLoops(s).text;
      expect(guardLoops(once).text).toBe(once);
      expect(lines(once)).toBe(lines(s));
    }
  });

  it('a syntax error in a loop leaves that loop as written (the compiler reports it at its line) and says so', () => {
    const src = 'void main() {\n  float a;\n  for (int i = 0; i < 3; i++ {\n    a += 1.0;\n  }\n}';
    const r = guardLoops(src);
    expect(r.text.split('\n').slice(1)).toEqual(src.split('\n').slice(1));
    expect(r.unguarded.map((u) => u.line)).toEqual([3]);
    expect(r.unguarded[0].reason).toMatch(/line 3: the for loop was not guarded/);
  });
});

describe('guardStage: the compiled text', () => {
  it('keeps every user line at its number under #line (withLineNumbers), with the declarations above and main below', () => {
    const src = '#include <common>\nuniform int n;\nvoid main() {\n  for (int i = 0; i < n; i++) { x += 1.0; }\n  oops\n}';
    const g = guardStage(src, 'fragment', { numberLines: withLineNumbers });
    // What the driver counts: the line after `#line k` is k; the user's line 5 (`oops`) must be line 5.
    let line = 0;
    const at: Record<string, number> = {};
    for (const l of g.text.split('\n')) {
      const m = /^#line (\d+)$/.exec(l);
      if (m) {
        line = Number(m[1]);
        continue;
      }
      at[l.trim()] ??= line++;
    }
    expect(at['oops']).toBe(5);
    expect(at[`for (int i = 0; i < n; i++) { ${G} x += 1.0; }`]).toBe(4);
    expect(g.text.indexOf('highp int sl_guardN')).toBeLessThan(g.text.indexOf('#line 1'));
    expect(g.text).toMatch(/void main\(\) \{\n {2}sl_main\(\);/);
    expect(g.loops).toBe(1);
  });

  it('refuses a budget out of range, naming the option, the value and what is allowed', () => {
    expect(() => guardStage('void main(){}', 'vertex', { budget: 0 })).toThrow('guardStage: option "budget" got 0; allowed: an integer from 1 to 65535');
    expect(() => guardStage('void main(){}', 'vertex', { budget: 70000 })).toThrow(/got 70000/);
  });
});
