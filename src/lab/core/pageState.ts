import { OptionError, defaults, validateParam, type ParamValue, type Schema } from '../../params/schema';
import { readQuery, writeQuery } from '../../params/url';
import type { PageContext } from './page';

export interface PageState {
  values: Record<string, ParamValue>;
  /** What was wrong with the URL (bad values, unknown keys); the page reports these once mounted. */
  problems: string[];
  /** Validates and stores one value; a bad one is reported and the last good value kept. Returns whether it was taken. */
  set(name: string, value: unknown): boolean;
  /** Writes the state to the URL (only values that differ from the defaults). */
  save(): void;
  /** A control's onChange: validate and store, then `apply` and save; a bad value is reported and dropped. */
  control(apply: () => void): (name: string, value: unknown) => void;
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
  if (prefix === '' || known.length) {
    for (const key of ctx.query.keys()) {
      if (key === 'demo') continue;
      const mine = key.startsWith(prefix) && key.slice(prefix.length) in schema;
      if (!mine && !known.some((k) => key.startsWith(k))) messages.push(`URL: unknown setting "${key}" ignored.`);
    }
  }
  const defaultValues = defaults(owner, schema);
  const state: PageState = {
    values,
    problems: messages,
    set(name, value) {
      try {
        values[name] = validateParam(owner, name, schema[name], value);
        return true;
      } catch (e) {
        if (e instanceof OptionError) {
          ctx.report([`${e.message} — kept ${String(values[name])}.`]);
          return false;
        }
        throw e;
      }
    },
    save() {
      const q = new URLSearchParams(location.hash.split('?')[1] ?? '');
      writeQuery(schema, values, defaultValues, q, prefix);
      ctx.setQuery(q);
    },
    control(apply) {
      return (name, value) => {
        if (!state.set(name, value)) return;
        apply();
        state.save();
      };
    },
  };
  return state;
}
