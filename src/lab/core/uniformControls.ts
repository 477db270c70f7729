// The controls a shader's uniforms ask for, read from its source. An optional comment on the
// declaration's line says how: `uniform float x; // 0..10 = 2` (a slider from 0 to 10 starting
// at 2; without a range 0..1), `uniform vec3 c; // color = #ff8800` (a colour picker; also
// `= 1, 0.5, 0`), `uniform bool b; // = true` (a checkbox), `uniform int n; // 1..8 = 3` (a
// stepper), `uniform sampler2D t; // = uvGrid` (a texture chooser). Pure: no DOM, no three.

export const TEXTURE_NAMES = ['checkerboard', 'uvGrid'] as const;
export type TextureName = (typeof TEXTURE_NAMES)[number];

export type UniformControl =
  | { kind: 'slider'; name: string; min: number; max: number; value: number }
  | { kind: 'color'; name: string; value: [number, number, number] }
  | { kind: 'checkbox'; name: string; value: boolean }
  | { kind: 'stepper'; name: string; min: number; max: number; value: number }
  | { kind: 'texture'; name: string; value: TextureName };

export interface ParsedUniforms {
  controls: UniformControl[];
  /** What was wrong with an annotation, naming the uniform, the value and what is allowed. */
  problems: string[];
}

const DECLARATION = /^\s*uniform\s+(?:(?:lowp|mediump|highp)\s+)?(float|int|bool|vec3|sampler2D)\s+([\w\s,]+?)\s*;\s*(?:\/\/(.*))?$/;
const NUMBER = '[-+]?(?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][-+]?\\d+)?';
const RANGE = new RegExp(`^(${NUMBER})\\s*\\.\\.\\s*(${NUMBER})$`);
const INT_STEPPER_SPAN = 100;

/** Block comments blanked (newlines kept, so line numbers hold): a commented-out uniform is no uniform. */
const withoutBlockComments = (s: string) => s.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' '));

/** `a..b = v` → its parts; each may be absent. */
function annotation(comment: string | undefined): { range?: string; isColor: boolean; value?: string } {
  let text = (comment ?? '').trim();
  const isColor = /^colou?r\b/i.test(text);
  if (isColor) text = text.replace(/^colou?r\b/i, '').trim();
  const eq = text.indexOf('=');
  const range = (eq < 0 ? text : text.slice(0, eq)).trim();
  return { range: RANGE.test(range) ? range : undefined, isColor, value: eq < 0 ? undefined : text.slice(eq + 1).trim() };
}

function parseColor(text: string): [number, number, number] | null {
  const hex = /^#([0-9a-f]{6})$/i.exec(text);
  if (hex) {
    const n = parseInt(hex[1], 16);
    return [(n >> 16) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
  }
  const parts = text.split(',').map((p) => Number(p.trim()));
  return parts.length === 3 && parts.every((p) => Number.isFinite(p) && p >= 0 && p <= 1) ? (parts as [number, number, number]) : null;
}

function control(type: string, name: string, comment: string | undefined, problem: (m: string) => void): UniformControl | null {
  const a = annotation(comment);
  const [lo, hi] = a.range ? RANGE.exec(a.range)!.slice(1).map(Number) : [0, type === 'int' ? 10 : 1];
  if (a.range && !(lo < hi)) problem(`uniform ${name}: range "${a.range}" is empty; write min..max with min < max.`);
  const [min, max] = lo < hi ? [lo, hi] : [0, 1];
  const number = (fallback: number, int: boolean) => {
    if (a.value === undefined) return fallback;
    const v = Number(a.value);
    if (Number.isFinite(v) && v >= min && v <= max && (!int || Number.isInteger(v))) return v;
    problem(`uniform ${name}: start value "${a.value}" is not ${int ? 'an integer' : 'a number'} in ${min}..${max}; used ${fallback}.`);
    return fallback;
  };
  switch (type) {
    case 'float':
      return { kind: 'slider', name, min, max, value: number(min, false) };
    case 'int': {
      const span = a.range ? [min, max] : [-INT_STEPPER_SPAN, INT_STEPPER_SPAN];
      return { kind: 'stepper', name, min: span[0], max: span[1], value: number(Math.max(span[0], Math.min(0, span[1])), true) };
    }
    case 'bool':
      if (a.value !== undefined && a.value !== 'true' && a.value !== 'false') problem(`uniform ${name}: start value "${a.value}" is not true or false; used false.`);
      return { kind: 'checkbox', name, value: a.value === 'true' };
    case 'vec3': {
      if (!a.isColor) return null; // a direction or a position: no control says what it means
      const value = a.value === undefined ? null : parseColor(a.value);
      if (a.value !== undefined && !value) problem(`uniform ${name}: colour "${a.value}" is not #rrggbb or r, g, b in 0..1; used white.`);
      return { kind: 'color', name, value: value ?? [1, 1, 1] };
    }
    default: {
      const known = (TEXTURE_NAMES as readonly string[]).includes(a.value ?? '');
      if (a.value !== undefined && !known) problem(`uniform ${name}: texture "${a.value}" is not one of ${TEXTURE_NAMES.join(', ')}; used ${TEXTURE_NAMES[0]}.`);
      return { kind: 'texture', name, value: known ? (a.value as TextureName) : TEXTURE_NAMES[0] };
    }
  }
}

/**
 * The controls for the uniforms declared in `sources` (vertex and fragment shader: a uniform
 * in both is one control, the first declaration's annotation wins), in order of declaration.
 * Uniforms in `skip` (three's own, a material's own) get none.
 */
export function parseUniformControls(sources: readonly string[], skip: ReadonlySet<string> = new Set()): ParsedUniforms {
  const controls: UniformControl[] = [];
  const problems: string[] = [];
  const types = new Map<string, string>();
  for (const source of sources) {
    for (const line of withoutBlockComments(source).split('\n')) {
      const m = DECLARATION.exec(line);
      if (!m) continue;
      for (const name of m[2].split(',').map((n) => n.trim())) {
        if (!/^[A-Za-z_]\w*$/.test(name) || skip.has(name)) continue;
        const seen = types.get(name);
        if (seen !== undefined) {
          if (seen !== m[1]) problems.push(`uniform ${name} is declared as ${seen} and as ${m[1]}; the two shaders must agree.`);
          continue;
        }
        types.set(name, m[1]);
        const c = control(m[1], name, m[3], (p) => problems.push(p));
        if (c) controls.push(c);
      }
    }
  }
  return { controls, problems };
}
