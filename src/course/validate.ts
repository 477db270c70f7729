import { GEOMETRIES, LIGHT_TYPES, SET_FORMAT, TEXTURES, type Exercise, type SceneLight, type ExerciseSet, type ExerciseView, type Mistake, type Rules, type ShaderPair, type UniformValue } from './format';
import { code, fail, FieldError, has, id, list, object, oneOf, own, shown, text, triple, type Obj } from './fields';
import { targetSpec } from './validateTarget';

// Hand-written validation of an exercise set (no dependency): every refusal names the field
// path, the value found and what is allowed, so a teacher can fix the file from the message
// alone. Objects with fixed fields refuse any other key — `__proto__` and `constructor`
// included — and nothing is read through a prototype.

export type Validated<T> = { ok: true; value: T } | { ok: false; errors: string[] };

function pair(v: unknown, path: string): ShaderPair {
  const o = object(v, path, ['vertex', 'fragment'], ['vertex', 'fragment']);
  return { vertex: code(own(o, 'vertex'), `${path}.vertex`), fragment: code(own(o, 'fragment'), `${path}.fragment`) };
}

/** A GLSL identifier the lab may set (not reserved: no gl_ prefix, no "__"). */
const UNIFORM_NAME = /^(?!gl_)(?!.*__)[A-Za-z_][A-Za-z0-9_]{0,63}$/;

function uniformValue(v: unknown, path: string): UniformValue {
  if (typeof v === 'number' && Number.isFinite(v)) return v;
  if (Array.isArray(v)) return triple(v, path);
  if (typeof v === 'object' && v !== null) {
    const o = object(v, path, ['texture'], ['texture']);
    return { texture: oneOf(own(o, 'texture'), `${path}.texture`, TEXTURES) };
  }
  return fail(path, v, 'a number, three numbers [r, g, b] or {"texture": name}');
}

function uniforms(v: unknown, path: string): Record<string, UniformValue> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return fail(path, v, 'an object of uniform values by name');
  const out: Record<string, UniformValue> = Object.create(null);
  for (const [k, x] of Object.entries(v as Obj)) {
    if (!UNIFORM_NAME.test(k)) throw new FieldError(`${path}: ${shown(k)} is not a uniform name the lab may set; a GLSL identifier, not starting with gl_ and without "__"`);
    out[k] = uniformValue(x, `${path}.${k}`);
  }
  return out;
}

const LIGHT_FIELDS = { ambient: ['type', 'color', 'intensity'], directional: ['type', 'color', 'intensity', 'position'], point: ['type', 'color', 'intensity', 'position', 'distance', 'decay'] } as const;

function nonNegative(o: Obj, k: string, path: string): number | undefined {
  if (!has(o, k)) return undefined;
  const x = own(o, k);
  if (typeof x !== 'number' || !Number.isFinite(x) || x < 0) fail(`${path}.${k}`, x, 'a number ≥ 0');
  return x as number;
}

/** One of three's lights (format.ts SceneLight), its fields those of its type. */
function sceneLight(v: unknown, path: string): SceneLight {
  const type = oneOf(own(object(v, path, ['type', 'color', 'intensity', 'position', 'distance', 'decay'], ['type']), 'type'), `${path}.type`, LIGHT_TYPES);
  const o = object(v, path, LIGHT_FIELDS[type], type === 'ambient' ? ['type', 'color'] : ['type', 'color', 'position']);
  const color = triple(own(o, 'color'), `${path}.color`);
  const intensity = nonNegative(o, 'intensity', path);
  const base = intensity === undefined ? { color } : { color, intensity };
  if (type === 'ambient') return { type, ...base };
  const position = triple(own(o, 'position'), `${path}.position`);
  if (type === 'directional') {
    if (Math.hypot(...position) === 0) throw new FieldError(`${path}.position: got [0, 0, 0]; a directional light shines from its position towards the origin, so it must be away from it`);
    return { type, ...base, position };
  }
  const light: SceneLight = { type, ...base, position };
  const distance = nonNegative(o, 'distance', path);
  const decay = nonNegative(o, 'decay', path);
  if (distance !== undefined) light.distance = distance;
  if (decay !== undefined) light.decay = decay;
  return light;
}

function view(v: unknown, path: string): ExerciseView {
  const o = object(v, path, ['label', 'camera', 'rotation', 'scale', 'uniforms', 'sceneLights'], ['label', 'camera', 'uniforms']);
  const out: ExerciseView = { label: text(own(o, 'label'), `${path}.label`, 120), camera: triple(own(o, 'camera'), `${path}.camera`), uniforms: uniforms(own(o, 'uniforms'), `${path}.uniforms`) };
  if (has(o, 'rotation')) out.rotation = triple(own(o, 'rotation'), `${path}.rotation`);
  if (has(o, 'scale')) out.scale = triple(own(o, 'scale'), `${path}.scale`);
  if (has(o, 'sceneLights')) out.sceneLights = list(own(o, 'sceneLights'), `${path}.sceneLights`, 0, sceneLight);
  if (Math.hypot(...out.camera) < 0.2) throw new FieldError(`${path}.camera: got ${shown(out.camera)}; the camera looks at the origin from at least 0.2 away`);
  return out;
}

function mistake(v: unknown, path: string): Mistake {
  const o = object(v, path, ['id', 'message', 'code'], ['id', 'message', 'code']);
  return { id: id(own(o, 'id'), `${path}.id`), message: text(own(o, 'message'), `${path}.message`, 600), code: pair(own(o, 'code'), `${path}.code`) };
}

/** What a rule may forbid: a GLSL word, or `?` (the ternary `a ? b : c`, a branch too). */
const FORBIDDEN_TOKEN = /^(?:[A-Za-z_][A-Za-z0-9_]*|\?)$/;

function rules(v: unknown, path: string): Rules {
  const o = object(v, path, ['forbid'], []);
  if (!has(o, 'forbid')) return {};
  const forbid = list(own(o, 'forbid'), `${path}.forbid`, 1, (x, p) => {
    const r = object(x, p, ['token', 'message'], ['token', 'message']);
    const token = own(r, 'token');
    if (typeof token !== 'string' || !FORBIDDEN_TOKEN.test(token)) fail(`${p}.token`, token, 'a GLSL word such as "if" or "for", or "?" (the ternary operator)');
    return { token: token as string, message: text(own(r, 'message'), `${p}.message`, 600) };
  });
  return { forbid };
}


const EXERCISE_FIELDS = ['id', 'title', 'statement', 'section', 'geometry', 'doubleSided', 'vertexColors', 'lights', 'starter', 'solution', 'views', 'hints', 'mistakes', 'target', 'rules'] as const;
const EXERCISE_REQUIRED = ['id', 'title', 'statement', 'geometry', 'starter', 'solution', 'views'] as const;

function flag(o: Obj, k: string, path: string): boolean | undefined {
  if (!has(o, k)) return undefined;
  const v = own(o, k);
  if (typeof v !== 'boolean') fail(`${path}.${k}`, v, 'true or false');
  return v as boolean;
}

/** One exercise, at `path` (e.g. "exercises[2]"). */
export function validateExercise(v: unknown, path: string): Exercise {
  const o = object(v, path, EXERCISE_FIELDS, EXERCISE_REQUIRED);
  const views = list(own(o, 'views'), `${path}.views`, 2, view);
  const ex: Exercise = {
    id: id(own(o, 'id'), `${path}.id`),
    title: text(own(o, 'title'), `${path}.title`, 120),
    statement: text(own(o, 'statement'), `${path}.statement`, 3000),
    geometry: oneOf(own(o, 'geometry'), `${path}.geometry`, GEOMETRIES),
    starter: pair(own(o, 'starter'), `${path}.starter`),
    solution: pair(own(o, 'solution'), `${path}.solution`),
    views,
    hints: has(o, 'hints') ? list(own(o, 'hints'), `${path}.hints`, 0, (x, p) => text(x, p, 600)) : [],
    mistakes: has(o, 'mistakes') ? list(own(o, 'mistakes'), `${path}.mistakes`, 0, mistake) : [],
  };
  if (has(o, 'section')) ex.section = text(own(o, 'section'), `${path}.section`, 120);
  const doubleSided = flag(o, 'doubleSided', path);
  const vertexColors = flag(o, 'vertexColors', path);
  if (doubleSided !== undefined) ex.doubleSided = doubleSided;
  if (vertexColors !== undefined) ex.vertexColors = vertexColors;
  const lights = flag(o, 'lights', path);
  if (lights !== undefined) ex.lights = lights;
  const unlit = views.findIndex((w) => w.sceneLights?.length);
  if (!lights && unlit >= 0) throw new FieldError(`${path}.views[${unlit}].sceneLights: three's lights reach the shaders only with "lights": true on the exercise`);
  if (has(o, 'target')) ex.target = targetSpec(own(o, 'target'), `${path}.target`, views);
  if (has(o, 'rules')) ex.rules = rules(own(o, 'rules'), `${path}.rules`);
  uniqueIds(ex.mistakes.map((m) => m.id), `${path}.mistakes`, 'mistake');
  return ex;
}

function uniqueIds(ids: string[], path: string, what: string): void {
  const seen = new Set<string>();
  ids.forEach((x, i) => {
    if (seen.has(x)) throw new FieldError(`${path}[${i}].id: ${shown(x)} is the id of an earlier ${what}; ids must differ`);
    seen.add(x);
  });
}

/**
 * An exercise set from parsed JSON. Every exercise is checked, so one reading of the
 * errors lists each faulty exercise (the first fault in each).
 */
export function validateSet(v: unknown): Validated<ExerciseSet> {
  try {
    const o = object(v, '(set)', ['format', 'title', 'exercises', '$schema'], ['format', 'title', 'exercises']);
    if (own(o, 'format') !== SET_FORMAT) fail('format', own(o, 'format'), `"${SET_FORMAT}"`);
    const title = text(own(o, 'title'), 'title', 120);
    const raw = own(o, 'exercises');
    if (!Array.isArray(raw) || raw.length === 0) fail('exercises', raw, 'an array of at least one exercise');
    const errors: string[] = [];
    const exercises = (raw as unknown[]).flatMap((x, i) => {
      try {
        return [validateExercise(x, `exercises[${i}]`)];
      } catch (e) {
        if (!(e instanceof FieldError)) throw e;
        errors.push(e.message);
        return [];
      }
    });
    if (!errors.length) uniqueIds(exercises.map((e) => e.id), 'exercises', 'exercise');
    return errors.length ? { ok: false, errors } : { ok: true, value: { format: SET_FORMAT, title, exercises } };
  } catch (e) {
    if (e instanceof FieldError) return { ok: false, errors: [e.message] };
    throw e;
  }
}

/** A set file's text: JSON first (its error said as the parser says it), then the fields. */
export function parseSet(textOfFile: string): Validated<ExerciseSet> {
  let value: unknown;
  try {
    value = JSON.parse(textOfFile);
  } catch (e) {
    return { ok: false, errors: [`not valid JSON: ${(e as Error).message}`] };
  }
  return validateSet(value);
}

