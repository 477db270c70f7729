import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MAX_SOURCE_CHARS } from '../../src/course/guard/sourceSize';
import { guardStudentCode } from '../../src/course/guardHook';
import { fromFile, fromText, fromUrl, MAX_SET_BYTES } from '../../src/course/load';

// Exercise files have size limits after they are read, and after they are inflated: a set
// that is too big, and a shader in it that is too long, are refused in words with the size
// and the limit, before anything is compiled.

const lecture = JSON.parse(readFileSync('src/course/sets/lecture.json', 'utf8'));
const clone = () => JSON.parse(JSON.stringify(lecture));
const errorsOf = (l: Awaited<ReturnType<typeof fromUrl>>) => (l.ok ? [] : l.errors);

/** A Response whose body is what `text` gzipped and inflated again gives: as fetch hands a compressed answer. */
async function inflatingResponse(text: string): Promise<{ response: Response; compressed: number }> {
  const gz = new Uint8Array(await new Response(new Blob([text]).stream().pipeThrough(new CompressionStream('gzip'))).arrayBuffer());
  const body = new Blob([gz]).stream().pipeThrough(new DecompressionStream('gzip'));
  return { response: new Response(body, { status: 200 }), compressed: gz.length };
}

describe('exercise file limits', () => {
  it('a shader in a file longer than the limit is refused, naming the field, its length and the limit', () => {
    const set = clone();
    set.exercises[1].solution.fragment = `${set.exercises[1].solution.fragment}\n${'//'.padEnd(MAX_SOURCE_CHARS, 'x')}`;
    const l = fromText(JSON.stringify(set), 'long.json');
    expect(l.ok).toBe(false);
    const length = set.exercises[1].solution.fragment.length;
    expect(errorsOf(l)).toEqual([`exercises[1].solution.fragment is too long: ${length} characters, at most ${MAX_SOURCE_CHARS}.`]);
  });

  it('a shader at the limit is read', () => {
    const set = clone();
    const f = set.exercises[0].starter.fragment as string;
    set.exercises[0].starter.fragment = `${f}\n${'//'.padEnd(MAX_SOURCE_CHARS - f.length - 1, 'x')}`;
    expect(set.exercises[0].starter.fragment.length).toBe(MAX_SOURCE_CHARS);
    expect(fromText(JSON.stringify(set), 'edge.json').ok).toBe(true);
  });

  it('a set text over the limit is refused before it is parsed', () => {
    const l = fromText(' '.repeat(MAX_SET_BYTES + 1), 'big.json');
    expect(errorsOf(l)).toEqual([`big.json is ${MAX_SET_BYTES + 1} characters; a set has at most ${MAX_SET_BYTES}`]);
  });

  it('a file over the limit is refused by its size, unread', async () => {
    const l = await fromFile(new File([new Uint8Array(MAX_SET_BYTES + 10)], 'huge.json'));
    expect(errorsOf(l)).toEqual([`huge.json is ${MAX_SET_BYTES + 10} bytes; a set has at most ${MAX_SET_BYTES}`]);
  });

  it('a fetched set that inflates past the limit is refused in words, the rest not read', async () => {
    const { response, compressed } = await inflatingResponse(' '.repeat(3 * MAX_SET_BYTES));
    expect(compressed).toBeLessThan(MAX_SET_BYTES / 100); // small on the wire
    const l = await fromUrl('sets/bomb.json', 'http://lab.test/', async () => response);
    expect(errorsOf(l)).toEqual([`http://lab.test/sets/bomb.json is more than ${MAX_SET_BYTES} bytes once read (and inflated, when the server compressed it); a set has at most ${MAX_SET_BYTES}`]);
  });

  it('a fetched set within the limit, compressed, is read', async () => {
    const { response } = await inflatingResponse(JSON.stringify(lecture));
    const l = await fromUrl('sets/lecture.json', 'http://lab.test/', async () => response);
    expect(l.ok).toBe(true);
  });

  it('the grader refuses a stage too long (as a link or an editor can give it), in words, before compiling', () => {
    const r = guardStudentCode({ vertex: 'void main() {}', fragment: `void main() {}\n${'x'.repeat(MAX_SOURCE_CHARS)}` });
    expect(r).toEqual({ ok: false, message: `The fragment shader is too long: ${MAX_SOURCE_CHARS + 15} characters, at most ${MAX_SOURCE_CHARS}. It was not run.` });
  });

  it('the grader refuses a loop the guard cannot reach (in a #define), in words', () => {
    const r = guardStudentCode({ vertex: 'void main() {}', fragment: '#define LOOP for (int i = 0; i < 9; i++)\nvoid main() { LOOP {} }' });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^The fragment shader was not run: line 1: a #define holds a loop, which the loop guard cannot reach/);
  });
});
