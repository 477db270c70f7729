import { Color, SRGBColorSpace } from 'three';

/**
 * The CSS colour strings three's Color.setStyle parses, parsed strictly: the whole string
 * must be one of these forms, with every component in range, or it is refused (null).
 * setStyle itself only warns and leaves the colour as it was (white, for a new Color), and
 * reads a prefix ('rgb(1,2,3)junk'), clamps out-of-range components and drops an alpha: a
 * colour option must never silently become something else than what was written.
 */
const NUM = String.raw`(\d+(?:\.\d+)?|\.\d+)`;
const INT = String.raw`(\d+)`;
// An alpha is only allowed when it is 1: the colour has no alpha, and three would drop it.
const ALPHA = String.raw`(?:\s*,\s*${NUM})?`;
const RGB = new RegExp(String.raw`^rgba?\(\s*${INT}\s*,\s*${INT}\s*,\s*${INT}${ALPHA}\s*\)$`, 'i');
const RGB_PERCENT = new RegExp(String.raw`^rgba?\(\s*${NUM}%\s*,\s*${NUM}%\s*,\s*${NUM}%${ALPHA}\s*\)$`, 'i');
const HSL = new RegExp(String.raw`^hsla?\(\s*([+-]?(?:\d+(?:\.\d+)?|\.\d+))\s*,\s*${NUM}%\s*,\s*${NUM}%${ALPHA}\s*\)$`, 'i');
const HEX = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i;

/** What a colour string may be, in words (for the error's "allowed"). */
export const COLOR_STRING_FORMS = '#rgb, #rrggbb, rgb(r, g, b) with 0..255, rgb(r%, g%, b%), hsl(h, s%, l%), rgba()/hsla() with alpha 1, or a CSS colour name';

const alphaIsOne = (alpha: string | undefined) => alpha === undefined || Number(alpha) === 1;

/** The colour a string names (sRGB, as three reads CSS colours), or null when it is not a colour. */
export function parseColorString(text: string): Color | null {
  if (text.length > 200) return null; // no colour is that long; keeps the regular expressions cheap
  const s = text.trim();
  let m: RegExpExecArray | null;
  if ((m = HEX.exec(s))) {
    const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
    return new Color().setHex(parseInt(h, 16), SRGBColorSpace);
  }
  if ((m = RGB.exec(s))) {
    const c = [m[1], m[2], m[3]].map(Number);
    if (!alphaIsOne(m[4]) || c.some((v) => v > 255)) return null;
    return new Color().setRGB(c[0] / 255, c[1] / 255, c[2] / 255, SRGBColorSpace);
  }
  if ((m = RGB_PERCENT.exec(s))) {
    const c = [m[1], m[2], m[3]].map(Number);
    if (!alphaIsOne(m[4]) || c.some((v) => v > 100)) return null;
    return new Color().setRGB(c[0] / 100, c[1] / 100, c[2] / 100, SRGBColorSpace);
  }
  if ((m = HSL.exec(s))) {
    const [h, sat, light] = [m[1], m[2], m[3]].map(Number);
    if (!alphaIsOne(m[4]) || !Number.isFinite(h) || sat > 100 || light > 100) return null;
    return new Color().setHSL(h / 360, sat / 100, light / 100, SRGBColorSpace);
  }
  const name = s.toLowerCase();
  // Own names only: Color.NAMES is a plain object, so 'constructor' would be found through its prototype.
  if (Object.prototype.hasOwnProperty.call(Color.NAMES, name)) return new Color().setHex(Color.NAMES[name as keyof typeof Color.NAMES], SRGBColorSpace);
  return null;
}
