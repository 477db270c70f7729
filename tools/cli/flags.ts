import { allowedText, OptionError } from '../../src/params/schema';
import { parseParam } from '../../src/params/url';
import type { PageSchema } from '../../src/lab/core/page';

/**
 * Command-line flags for a lab page, from the same schemas as its controls and URL:
 * `--m.shininess 80`, `--m.twoSided` (a boolean alone means true), `--probe=plane`.
 * Every flag is checked; the result is the page's URL query.
 */
export function flagsToQuery(args: string[], schemas: PageSchema[]): { query: URLSearchParams; errors: string[] } {
  const query = new URLSearchParams();
  const errors: string[] = [];
  const find = (key: string) => {
    for (const s of schemas) {
      if (key.startsWith(s.prefix) && s.schema[key.slice(s.prefix.length)]) return { ...s, name: key.slice(s.prefix.length), spec: s.schema[key.slice(s.prefix.length)] };
    }
    return null;
  };
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    if (!arg.startsWith('--')) {
      errors.push(`unexpected argument ${JSON.stringify(arg)}; options are --name value`);
      continue;
    }
    const eq = arg.indexOf('=');
    const key = arg.slice(2, eq < 0 ? undefined : eq);
    const hit = find(key);
    if (!hit) {
      errors.push(`unknown option --${key}; see \`shading-lab options\``);
      if (eq < 0 && args[i + 1] && !args[i + 1].startsWith('--')) i++;
      continue;
    }
    let text: string;
    if (eq >= 0) text = arg.slice(eq + 1);
    else if (hit.spec.type === 'boolean' && (args[i + 1] === undefined || args[i + 1].startsWith('--'))) text = 'true';
    else if (args[i + 1] === undefined) {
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

/** One line per option: the flag, what it takes, its default and what it does. */
export function describeOptions(schemas: PageSchema[]): string[] {
  const lines: string[] = [];
  for (const s of schemas) {
    lines.push(`  ${s.owner}:`);
    for (const [name, spec] of Object.entries(s.schema)) {
      if (spec.type === 'texture') continue;
      const def = spec.type === 'vector3' ? spec.default.join(',') : spec.type === 'list' ? '[]' : spec.type === 'text' ? JSON.stringify(spec.default) : String(spec.default);
      lines.push(`    --${s.prefix}${name}  ${allowedText(spec)} (default ${def})`, `        ${spec.doc}`);
    }
  }
  return lines;
}
