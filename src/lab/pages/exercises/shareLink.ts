import { checkSourceSize, inflateLimited, InflateLimitError } from '../../../course/guard/sourceSize';
import type { ShaderPair } from '../../../course/format';

/**
 * A shared exercise in the URL: `<version>.<base64url of the deflated JSON {ex, vertex, fragment}>`.
 * The version says how to read the rest; a link of another version is refused rather than
 * guessed at, and a link too long for the lab's URLs is refused before it is decoded.
 */
export const SHARE_VERSION = 1;
/** The most characters a link's code may have (browsers and chat tools cut longer URLs). */
export const SHARE_MAX_LENGTH = 6000;

export interface SharedExercise extends ShaderPair {
  exercise: string;
}

export type Decoded = { ok: true; value: SharedExercise } | { ok: false; message: string };

const toBase64Url = (bytes: Uint8Array): string => {
  let s = '';
  for (const b of bytes) s += String.fromCharCode(b);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};
const fromBase64Url = (text: string): Uint8Array => {
  const s = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(s, (c) => c.charCodeAt(0));
};

async function through(bytes: Uint8Array, stream: CompressionStream | DecompressionStream): Promise<Uint8Array> {
  const out = new Response(new Blob([bytes as BlobPart]).stream().pipeThrough(stream));
  return new Uint8Array(await out.arrayBuffer());
}

/** The link text for an exercise and its code, or why there is none (too long). */
export async function encodeShare(value: SharedExercise): Promise<{ ok: true; text: string } | { ok: false; message: string }> {
  const json = JSON.stringify({ ex: value.exercise, vertex: value.vertex, fragment: value.fragment });
  const text = `${SHARE_VERSION}.${toBase64Url(await through(new TextEncoder().encode(json), new CompressionStream('deflate-raw')))}`;
  if (text.length > SHARE_MAX_LENGTH) {
    return { ok: false, message: `Your code is too long to share as a link: ${text.length} characters compressed, a link holds at most ${SHARE_MAX_LENGTH}.` };
  }
  return { ok: true, text };
}

/** Reads a link's code; every refusal says why in words. */
export async function decodeShare(text: string): Promise<Decoded> {
  if (text.length > SHARE_MAX_LENGTH) {
    return { ok: false, message: `This link is too long (${text.length} characters; a shared exercise has at most ${SHARE_MAX_LENGTH}): its code was not loaded.` };
  }
  const m = /^(\d+)\.([A-Za-z0-9_-]+)$/.exec(text);
  if (!m) return { ok: false, message: 'This link’s code is damaged (it is not a shared exercise): its code was not loaded.' };
  if (Number(m[1]) !== SHARE_VERSION) {
    return { ok: false, message: `This link was made for another version of the exercises (link version ${m[1]}; this lab reads version ${SHARE_VERSION}): its code was not loaded.` };
  }
  try {
    const json = new TextDecoder().decode(await inflateLimited(fromBase64Url(m[2])));
    const v = JSON.parse(json) as Record<string, unknown>;
    if (typeof v.ex !== 'string' || typeof v.vertex !== 'string' || typeof v.fragment !== 'string') throw new Error('fields');
    const tooLong = checkSourceSize('its vertex shader', v.vertex) ?? checkSourceSize('its fragment shader', v.fragment);
    if (tooLong) return { ok: false, message: `This link’s code was not loaded: ${tooLong}` };
    return { ok: true, value: { exercise: v.ex, vertex: v.vertex, fragment: v.fragment } };
  } catch (e) {
    if (e instanceof InflateLimitError) return { ok: false, message: `This link’s code was not loaded: ${e.message}.` };
    return { ok: false, message: 'This link’s code is damaged (it does not decode): its code was not loaded.' };
  }
}
