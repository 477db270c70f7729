import type { ExerciseSet } from './format';
import { readUpTo } from './guard/sourceSize';
import { parseSet } from './validate';

// A teacher's set, from a URL (fetched) or a file the student picked or dropped. Every
// refusal is a list of sentences naming where the fault is; nothing of the file is ever
// shown other than as text.

export type Loaded = { ok: true; set: ExerciseSet; source: string } | { ok: false; source: string; errors: string[] };

/** Files larger than this are refused before they are read (a set is text: a few hundred kB at most). */
export const MAX_SET_BYTES = 2_000_000;

const refused = (source: string, errors: string[]): Loaded => ({ ok: false, source, errors });

export function fromText(textOfFile: string, source: string): Loaded {
  if (textOfFile.length > MAX_SET_BYTES) return refused(source, [`${source} is ${textOfFile.length} characters; a set has at most ${MAX_SET_BYTES}`]);
  const r = parseSet(textOfFile);
  return r.ok ? { ok: true, set: r.value, source } : refused(source, r.errors);
}

/**
 * The body as text, read (and inflated by the browser, for a compressed answer) only up to
 * `limit` bytes: null past it, the rest never read. A small compressed answer can inflate to
 * far more than it says (Content-Length counts the compressed bytes).
 */
async function readLimited(response: Response, limit: number): Promise<string | null> {
  if (!response.body) return '';
  const bytes = await readUpTo(response.body.getReader(), limit);
  return bytes && new TextDecoder().decode(bytes);
}

/** `url` relative to the page (`base`) or absolute, http(s) only. */
export async function fromUrl(url: string, base: string, fetcher: typeof fetch = fetch): Promise<Loaded> {
  let resolved: URL;
  try {
    resolved = new URL(url, base);
  } catch {
    return refused(url, [`set=${JSON.stringify(url)} is not a URL`]);
  }
  if (resolved.protocol !== 'http:' && resolved.protocol !== 'https:') return refused(url, [`set=${JSON.stringify(url)}: only http and https addresses are fetched, not ${resolved.protocol}`]);
  try {
    const response = await fetcher(resolved.href);
    if (!response.ok) return refused(url, [`fetching ${resolved.href} answered ${response.status} ${response.statusText}`.trim()]);
    const body = await readLimited(response, MAX_SET_BYTES);
    if (body === null) return refused(url, [`${resolved.href} is more than ${MAX_SET_BYTES} bytes once read (and inflated, when the server compressed it); a set has at most ${MAX_SET_BYTES}`]);
    return fromText(body, resolved.href);
  } catch (e) {
    return refused(url, [`fetching ${resolved.href} failed: ${(e as Error).message}`]);
  }
}

export async function fromFile(file: File): Promise<Loaded> {
  if (file.size > MAX_SET_BYTES) return refused(file.name, [`${file.name} is ${file.size} bytes; a set has at most ${MAX_SET_BYTES}`]);
  return fromText(await file.text(), file.name);
}
