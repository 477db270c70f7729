import { describe, expect, it } from 'vitest';
import { decodeShare, encodeShare, SHARE_MAX_LENGTH, SHARE_VERSION } from '../../src/lab/pages/exercises/shareLink';

const code = { exercise: 'stripes', vertex: 'void main() { gl_Position = vec4(position, 1.0); }\n', fragment: 'void main() {\n  gl_FragColor = vec4(1.0, 0.5, 0.25, 1.0); // ünïcode ✓\n}\n' };

describe('share links', () => {
  it('round-trip the exercise and its code, versioned and URL-safe', async () => {
    const e = await encodeShare(code);
    if (!e.ok) throw new Error(e.message);
    expect(e.text.startsWith(`${SHARE_VERSION}.`)).toBe(true);
    expect(e.text).toMatch(/^\d+\.[A-Za-z0-9_-]+$/);
    expect(await decodeShare(e.text)).toEqual({ ok: true, value: code });
  });

  it('refuse, in words, a link of another version', async () => {
    const e = await encodeShare(code);
    if (!e.ok) throw new Error(e.message);
    const d = await decodeShare(e.text.replace(/^\d+\./, `${SHARE_VERSION + 1}.`));
    expect(d).toEqual({ ok: false, message: `This link was made for another version of the exercises (link version ${SHARE_VERSION + 1}; this lab reads version ${SHARE_VERSION}): its code was not loaded.` });
  });

  it('refuse, in words, a link that is too long, damaged or not a shared exercise', async () => {
    const long = await decodeShare(`1.${'A'.repeat(SHARE_MAX_LENGTH)}`);
    expect(long.ok).toBe(false);
    if (!long.ok) expect(long.message).toBe(`This link is too long (${SHARE_MAX_LENGTH + 2} characters; a shared exercise has at most ${SHARE_MAX_LENGTH}): its code was not loaded.`);
    for (const bad of ['1.AAAA', 'hello', '1.a+b']) {
      const d = await decodeShare(bad);
      expect(d.ok, bad).toBe(false);
      if (!d.ok) expect(d.message, bad).toMatch(/damaged/);
    }
  });

  it('will not make a link for code too long to share', async () => {
    // random text does not compress: far more than a link holds
    let noise = '';
    for (let i = 0; i < 8000; i++) noise += String.fromCharCode(33 + ((i * 7919 + (i * i) % 97) % 90));
    const e = await encodeShare({ ...code, fragment: noise });
    expect(e.ok).toBe(false);
    if (!e.ok) expect(e.message).toMatch(new RegExp(`too long to share as a link: \\d+ characters compressed, a link holds at most ${SHARE_MAX_LENGTH}`));
  });
});

