import { deflateRawSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { inFlight } from '../../src/course/guard/inFlight';
import { checkSourceSize, inflateLimited, InflateLimitError, MAX_INFLATED_BYTES, MAX_SOURCE_CHARS } from '../../src/course/guard/sourceSize';
import { decodeShare, SHARE_MAX_LENGTH, SHARE_VERSION } from '../../src/lab/pages/exercises/shareLink';

const link = (json: string) => `${SHARE_VERSION}.${Buffer.from(deflateRawSync(Buffer.from(json))).toString('base64url')}`;

describe('source limits after inflating', () => {
  it('checkSourceSize says what, its size and the limit; null within it', () => {
    expect(checkSourceSize('the fragment shader', 'x'.repeat(MAX_SOURCE_CHARS))).toBeNull();
    expect(checkSourceSize('the fragment shader', 'x'.repeat(MAX_SOURCE_CHARS + 1))).toBe(`the fragment shader is too long: ${MAX_SOURCE_CHARS + 1} characters, at most ${MAX_SOURCE_CHARS}.`);
  });

  it('inflateLimited gives the text back within the limit, and stops past it without inflating the rest', async () => {
    const small = Buffer.from('void main() {}');
    expect(Buffer.from(await inflateLimited(deflateRawSync(small))).toString()).toBe('void main() {}');
    const bomb = deflateRawSync(Buffer.alloc(64 * 1024 * 1024, 32)); // 64 MB of spaces: about 64 kB compressed
    const t = performance.now();
    await expect(inflateLimited(bomb)).rejects.toThrow(InflateLimitError);
    await expect(inflateLimited(bomb)).rejects.toThrow(/^it inflates to more than 64 kB \(the most a shared exercise may hold\); \d+ kB compressed$/);
    expect(performance.now() - t).toBeLessThan(10_000); // would be the whole 64 MB otherwise; a loose bound, not a speed target
  });

  it('a share link of a few kB that inflates to megabytes is refused in words, before any code is read', async () => {
    const shader = `void main() {${' '.repeat(4_000_000)}}`; // 4 MB
    const text = link(JSON.stringify({ ex: 'diffuse-clamp', vertex: 'void main() {}', fragment: shader }));
    expect(text.length).toBeLessThanOrEqual(SHARE_MAX_LENGTH); // a link the lab takes
    const r = await decodeShare(text);
    expect(r).toEqual({ ok: false, message: expect.stringMatching(/^This link’s code was not loaded: it inflates to more than 64 kB/) });
  });

  it('a link within the inflated limit but with a stage over the source limit is refused naming the stage', async () => {
    const r = await decodeShare(link(JSON.stringify({ ex: 'x', vertex: 'void main() {}', fragment: '/'.repeat(MAX_SOURCE_CHARS + 5) })));
    expect(r).toEqual({ ok: false, message: `This link’s code was not loaded: its fragment shader is too long: ${MAX_SOURCE_CHARS + 5} characters, at most ${MAX_SOURCE_CHARS}.` });
    expect(MAX_INFLATED_BYTES).toBeGreaterThan(2 * MAX_SOURCE_CHARS);
  });

  it('a link within both limits still decodes', async () => {
    const r = await decodeShare(link(JSON.stringify({ ex: 'x', vertex: 'void main() {}', fragment: 'void main() { gl_FragColor = vec4(1); }' })));
    expect(r).toEqual({ ok: true, value: { exercise: 'x', vertex: 'void main() {}', fragment: 'void main() { gl_FragColor = vec4(1); }' } });
  });
});

const memory = () => {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v), removeItem: (k: string) => void m.delete(k), m };
};

describe('inFlight: a draft being checked when the page died is not run again', () => {
  it('begin marks, end clears; left names a marked draft of the same code only', () => {
    const store = memory();
    const f = inFlight(store, 'sl-test');
    expect(f.left('ex1', 'code')).toBeNull();
    f.begin('ex1', 'code');
    expect([...store.m.keys()]).toEqual(['sl-test:checking:ex1']);
    // the page "died" here: a new page reads the mark
    const again = inFlight(store, 'sl-test');
    expect(again.left('ex1', 'code')).toMatch(/was being checked when the page last stopped .* not run again\. Press Run to check it\.$/);
    expect(again.left('ex1', 'other code')).toBeNull(); // the draft changed since: not held back
    expect(again.left('ex2', 'code')).toBeNull();
    again.end('ex1');
    expect(again.left('ex1', 'code')).toBeNull();
    expect(store.m.size).toBe(0);
  });

  it('a storage that throws never stops a check', () => {
    const broken = { getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('quota'); }, removeItem: () => { throw new Error('denied'); } };
    const f = inFlight(broken, 'p');
    expect(() => f.begin('a', 'c')).not.toThrow();
    expect(f.left('a', 'c')).toBeNull();
    expect(() => f.end('a')).not.toThrow();
  });
});
