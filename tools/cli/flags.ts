import { allowedText, OptionError, type ParamSpec } from '../../src/params/schema';
import { parseParam } from '../../src/params/url';
import type { PageSchema, Preset } from '../../src/lab/core/page';

interface Found {
  owner: string;
  name: string;
  spec: ParamSpec;
}

function findOption(key: string, schemas: PageSchema[]): Found | null {
  for (const s of schemas) {
    const name = key.slice(s.prefix.length);
    if (key.startsWith(s.prefix) && Object.hasOwn(s.schema, name)) return { owner: s.owner, name, spec: s.schema[name] };
  }
  return null;
}

/** The flags whose option name is `key`'s under another prefix (`--pattern` → `--m.pattern`). */
function nearKeys(key: string, schemas: PageSchema[]): string[] {
  const bare = key.slice(key.lastIndexOf('.') + 1);
  return schemas.flatMap((s) => Object.keys(s.schema).filter((name) => name === key || name === bare).map((name) => `--${s.prefix}${name}`));
}

function unknownOption(key: string, schemas: PageSchema[], page: string): string {
  const near = nearKeys(key, schemas);
  const hint = near.length ? ` did you mean ${near.join(' or ')}?` : '';
  return `unknown option --${key};${hint} \`npm run cli -- options ${page}\` lists them`;
}

/**
 * Command-line flags for a lab page, from the same schemas as its controls and URL:
 * `--m.shininess 80`, `--m.twoSided` (a boolean alone means true), `--probe=plane`.
 * Every flag is checked by the schema's own parser; the result is the page's URL query.
 */
export function flagsToQuery(args: string[], schemas: PageSchema[], page = '<page>'): { query: URLSearchParams; errors: string[] } {
  const query = new URLSearchParams();
  const errors: string[] = [];
  const isFlag = (a: string | undefined) => a !== undefined && a.startsWith('--');
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    if (!isFlag(arg)) {
      errors.push(`unexpected argument ${JSON.stringify(arg)}; options are --name value`);
      continue;
    }
    const eq = arg.indexOf('=');
    const key = arg.slice(2, eq < 0 ? undefined : eq);
    const hit = findOption(key, schemas);
    if (!hit) {
      errors.push(unknownOption(key, schemas, page));
      if (eq < 0 && args[i + 1] !== undefined && !isFlag(args[i + 1])) i++;
      continue;
    }
    let text: string;
    if (eq >= 0) text = arg.slice(eq + 1);
    else if (hit.spec.type === 'boolean' && (args[i + 1] === undefined || isFlag(args[i + 1]))) text = 'true';
    else if (args[i + 1] === undefined || isFlag(args[i + 1])) {
      errors.push(`--${key} needs a value: ${allowedText(hit.spec)}`);
      continue;
    } else text = args[++i];
    try {
      parseParam(hit.owner, hit.name, hit.spec, text);
      query.set(key, text);
    } catch (e) {
      if (!(e instanceof OptionError)) throw e;
      errors.push(e.message);
    }
  }
  return { query, errors };
}

function defaultText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'vector3':
      return spec.default.join(',');
    case 'list':
      return '[]';
    case 'text':
      return JSON.stringify(spec.default);
    case 'texture':
      return 'none';
    default:
      return String(spec.default);
  }
}

/** One line per option: the flag, what it takes, its default, and (indented) what it does. Textures have no text form. */
export function describeOptions(schemas: PageSchema[]): string[] {
  const lines: string[] = [];
  for (const s of schemas) {
    lines.push(`  ${s.owner}:`);
    for (const [name, spec] of Object.entries(s.schema)) {
      if (spec.type === 'texture') continue;
      lines.push(`    --${s.prefix}${name}  ${allowedText(spec)} (default ${defaultText(spec)})`, `        ${spec.doc}`);
    }
  }
  return lines;
}

/** The page's demos, for `--demo <id>`. */
export function describeDemos(presets: readonly Preset[]): string[] {
  if (!presets.length) return [];
  return ['  demos (--demo <id>):', ...presets.map((p) => `    ${p.id}  ${p.title}`)];
}
