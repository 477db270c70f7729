import type { ExerciseView, Rules, ShaderPair } from './format';

// What is read from the student's source text itself, before anything is drawn: the set's
// rules (forbidden words), and uniforms declared that the exercise never sets.

/** The source without comments (kept line for line, so positions stay meaningful). */
export function stripComments(src: string): string {
  return src.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, '');
}

/**
 * A forbidden token as found in code: a word as a whole word (`if`, not `gif`), and `?`, the
 * ternary operator, as itself (it is a branch too; GLSL has no strings, so outside comments a
 * `?` is always one).
 */
const tokenPattern = (token: string) => (token === '?' ? /\?/ : new RegExp(`\\b${token}\\b`));

/** The messages of the rules the code breaks, each once, with the stage and line of the first use. */
export function brokenRules(rules: Rules | undefined, code: ShaderPair): string[] {
  const out: string[] = [];
  for (const rule of rules?.forbid ?? []) {
    const word = tokenPattern(rule.token);
    for (const stage of ['vertex', 'fragment'] as const) {
      const lines = stripComments(code[stage]).split('\n');
      const at = lines.findIndex((l) => word.test(l));
      if (at >= 0) {
        out.push(`${rule.message} (“${rule.token}” in the ${stage} shader, line ${at + 1})`);
        break;
      }
    }
  }
  return out;
}

/** three's ShaderMaterial built-ins, and the lab's `time`: declared without a view setting them. */
const PROVIDED = new Set(['modelMatrix', 'modelViewMatrix', 'projectionMatrix', 'viewMatrix', 'normalMatrix', 'cameraPosition', 'isOrthographic', 'time']);

function distance(a: string, b: string): number {
  const d = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    let prev = d[0];
    d[0] = i;
    for (let j = 1; j <= b.length; j++) {
      const keep = d[j];
      d[j] = Math.min(d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] === b[j - 1] ? 0 : 1));
      prev = keep;
    }
  }
  return d[b.length];
}

/**
 * A warning for each uniform the code declares that no view sets (it reads 0, silently),
 * with the likely intended name where one is close.
 */
export function unsetUniforms(code: ShaderPair, views: readonly ExerciseView[]): string[] {
  const set = new Set(views.flatMap((v) => Object.keys(v.uniforms)));
  const declared = new Set<string>();
  for (const stage of ['vertex', 'fragment'] as const) {
    for (const m of stripComments(code[stage]).matchAll(/\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)/g)) declared.add(m[1]);
  }
  const out: string[] = [];
  for (const name of declared) {
    if (set.has(name) || PROVIDED.has(name)) continue;
    const near = [...set].filter((s) => distance(s.toLowerCase(), name.toLowerCase()) <= 2).sort((a, b) => distance(a, name) - distance(b, name))[0];
    out.push(`uniform ${name} is declared, but this exercise sets no uniform of that name, so it reads 0${near ? `: did you mean ${near}?` : ` (it sets ${[...set].join(', ') || 'none'}).`}`);
  }
  return out;
}
