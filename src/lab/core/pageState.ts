import { OptionError, defaults, validateParam, type ParamSpec, type ParamValue, type Schema } from '../../params/schema';
import { formatParam, parseParam, readQuery } from '../../params/url';
import type { PageContext } from './page';

export interface PageState {
  values: Record<string, ParamValue>;
  /** What was wrong with the URL (bad values, unknown keys); the page reports these once mounted. */
  problems: string[];
  /** Validates and stores one value; a bad one is reported and the last good value kept. Returns whether it was taken. */
  set(name: string, value: unknown): boolean;
  /** Writes the state to the URL: only the values a reload would not give back by itself (see below). */
  save(): void;
  /** A control's onChange: validate and store, then `apply` and save; a bad value is reported and dropped (returns false: the control shows the last good value). */
  control(apply: () => void): (name: string, value: unknown) => boolean;
}

/**
 * The text a reload gives a key that is absent from the URL: the demo's, else the page's own
 * starting state (entries a page puts under the link, e.g. the Lighting page's look), else the
 * schema's default. Keys the link itself gave have no such text: they are always written.
 */
function impliedTexts(ctx: PageContext, schema: Schema, prefix: string, defaultValues: Record<string, ParamValue>): Map<string, string | undefined> {
  const implied = new Map<string, string | undefined>();
  const normal = (spec: ParamSpec, name: string, text: string): string | undefined => {
    try {
      return formatParam(spec, parseParam('', name, spec, text));
    } catch {
      return undefined; // a bad text never equals a value: the value is written
    }
  };
  for (const [name, spec] of Object.entries(schema)) {
    const key = prefix + name;
    const demo = ctx.demoState?.[key];
    if (demo !== undefined) implied.set(key, normal(spec, name, demo));
    else if (!ctx.fromLink || ctx.fromLink.has(key)) implied.set(key, ctx.query.has(key) ? undefined : formatParam(spec, defaultValues[name]));
    else if (ctx.query.has(key)) implied.set(key, normal(spec, name, ctx.query.get(key)!));
    else implied.set(key, formatParam(spec, defaultValues[name]));
  }
  return implied;
}

/**
 * A page's state, declared by a schema: read from the URL (bad or unknown entries are
 * listed in `problems`, defaults kept), edited through `set`, written back to the URL.
 * Several schemas can share one URL through key prefixes (e.g. 'm.' for the material).
 */
export function createPageState(ctx: PageContext, owner: string, schema: Schema, prefix = '', known: readonly string[] = []): PageState {
  const values = defaults(owner, schema);
  const { values: fromUrl, errors } = readQuery(owner, schema, ctx.query, prefix);
  Object.assign(values, fromUrl);
  const messages = errors.map((e) => `${e.message} — kept the default.`);
  // Each key is reported by the state that owns its prefix: the page's own state (prefix '') the
  // keys of no known prefix, a prefixed state (a material's 'm.') the keys under its prefix.
  // Own keys only: `constructor`, `__proto__`, `toString` are unknown like any other name.
  for (const key of ctx.query.keys()) {
    if (key === 'demo' || !key.startsWith(prefix)) continue;
    if (Object.hasOwn(schema, key.slice(prefix.length))) continue;
    if (prefix === '' && known.some((k) => key.startsWith(k))) continue;
    messages.push(`URL: unknown setting "${shownKey(key)}" ignored.`);
  }
  ctx.linkProblems?.(messages);
  const implied = impliedTexts(ctx, schema, prefix, defaults(owner, schema));
  // A refusal this state reported: the next value it takes clears it from the status line.
  let refused = false;
  const state: PageState = {
    values,
    problems: messages,
    set(name, value) {
      try {
        values[name] = validateParam(owner, name, schema[name], value);
        if (refused) ctx.report([]);
        refused = false;
        return true;
      } catch (e) {
        if (e instanceof OptionError) {
          ctx.report([`${e.message} — kept ${String(shown(schema[name], values[name]))}.`]);
          refused = true;
          return false;
        }
        throw e;
      }
    },
    save() {
      const cut = location.hash.indexOf('?');
      const q = new URLSearchParams(cut < 0 ? '' : location.hash.slice(cut + 1));
      for (const [name, spec] of Object.entries(schema)) {
        const key = prefix + name;
        const text = formatParam(spec, values[name]);
        if (text === undefined) continue;
        if (text === implied.get(key)) q.delete(key);
        else q.set(key, text);
      }
      ctx.setQuery(q);
    },
    control(apply) {
      return (name, value) => {
        if (!state.set(name, value)) return false;
        apply();
        state.save();
        return true;
      };
    },
  };
  return state;
}

/** A key as a message shows it: a hostile link's key can be any length. */
const shownKey = (key: string) => (key.length > 60 ? `${key.slice(0, 60)}… (${key.length} characters)` : key);

/** A kept value as the user sees it (a colour as its hex text, not "a Color"). */
function shown(spec: ParamSpec | undefined, value: ParamValue): string {
  return (spec && formatParam(spec, value)) ?? String(value);
}
