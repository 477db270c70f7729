// Size limits for code that arrives from outside (a share link, an exercise file): a short
// deflated text can inflate to megabytes (5.5 kB of link made a 4 MB shader, graded in 5.3 s
// with the page blocked), so the limit holds after inflating, and inflating stops there.

/** The most characters of GLSL one stage of a shader from a link or a file may have (the largest built-in one has under 3 000). */
export const MAX_SOURCE_CHARS = 20_000;
/** The most bytes a link's or a file's inflated text may have: both stages and the JSON around them. */
export const MAX_INFLATED_BYTES = 64 * 1024;

const kB = (n: number) => (n < 1024 ? `${n} bytes` : `${(n / 1024).toFixed(n < 10 * 1024 ? 1 : 0)} kB`);

/** null, or why `text` (the `what`, e.g. "the fragment shader") is too long, in words with its size and the limit. */
export function checkSourceSize(what: string, text: string, limit = MAX_SOURCE_CHARS): string | null {
  return text.length > limit ? `${what} is too long: ${text.length} characters, at most ${limit}.` : null;
}

export class InflateLimitError extends Error {}

/**
 * A stream's bytes, read only up to `limit`: null as soon as it passes it (the reader is
 * cancelled, the rest never read).
 */
export async function readUpTo(reader: ReadableStreamDefaultReader<Uint8Array>, limit: number): Promise<Uint8Array | null> {
  const chunks: Uint8Array[] = [];
  let size = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    size += value.length;
    if (size > limit) {
      await reader.cancel();
      return null;
    }
    chunks.push(value);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/**
 * Inflates `bytes` (deflate-raw by default) and stops as soon as the output passes `limit`
 * bytes: throws InflateLimitError saying so, without inflating the rest.
 */
export async function inflateLimited(bytes: Uint8Array, limit = MAX_INFLATED_BYTES, format: CompressionFormat = 'deflate-raw'): Promise<Uint8Array> {
  const out = await readUpTo(new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream(format)).getReader(), limit);
  if (!out) throw new InflateLimitError(`it inflates to more than ${kB(limit)} (the most a shared exercise may hold); ${kB(bytes.length)} compressed`);
  return out;
}
