import type { LabPage } from '../../src/lab/core/page';
import { flagsToQuery } from './flags';

/** The render command's own flags; every other flag is the page's (its schemas). */
export const RENDER_FLAGS = ['out', 'width', 'height', 'demo'] as const;
type RenderFlag = (typeof RENDER_FLAGS)[number];

export interface RenderRequest {
  out: string;
  width: number;
  height: number;
  /** The page's URL query: the demo's state (if any), then the flags over it. */
  query: URLSearchParams;
}

const SIZE = { min: 64, max: 4096 };

/** Takes the render command's own flags out of the arguments, leaving the page's. */
function splitOwnFlags(args: string[]): { own: Partial<Record<RenderFlag, string>>; rest: string[]; errors: string[] } {
  const own: Partial<Record<RenderFlag, string>> = {};
  const rest: string[] = [];
  const errors: string[] = [];
  const pattern = new RegExp(`^--(${RENDER_FLAGS.join('|')})(?:=(.*))?$`);
  for (let i = 0; i < args.length; i++) {
    const m = pattern.exec(args[i]);
    if (!m) {
      rest.push(args[i]);
      continue;
    }
    const next = args[i + 1];
    if (m[2] !== undefined) own[m[1] as RenderFlag] = m[2];
    else if (next !== undefined && !next.startsWith('--')) own[m[1] as RenderFlag] = args[++i];
    else errors.push(`--${m[1]} needs a value`);
  }
  return { own, rest, errors };
}

function sizeOf(flag: 'width' | 'height', text: string | undefined, fallback: number, errors: string[]): number {
  if (text === undefined) return fallback;
  const n = Number(text);
  if (!/^\d+$/.test(text) || n < SIZE.min || n > SIZE.max) errors.push(`render: option "--${flag}" got ${JSON.stringify(text)}; allowed: a whole number of pixels from ${SIZE.min} to ${SIZE.max}`);
  return n;
}

/**
 * What `render <page> …` asks for, checked: the demo (one of the page's presets), the size,
 * and every page flag through the page's schemas. Errors name the option, the value and what
 * is allowed; with any error there is no request.
 */
export function renderRequest(page: LabPage, args: string[]): { request: RenderRequest | null; errors: string[] } {
  const { own, rest, errors } = splitOwnFlags(args);
  const width = sizeOf('width', own.width, 1280, errors);
  const height = sizeOf('height', own.height, 800, errors);
  const query = new URLSearchParams();
  if (own.demo !== undefined) {
    const presets = page.presets ?? [];
    const preset = presets.find((p) => p.id === own.demo);
    if (preset) for (const [k, v] of Object.entries({ demo: preset.id, ...preset.state })) query.set(k, v);
    else errors.push(`render ${page.id}: option "--demo" got ${JSON.stringify(own.demo)}; allowed: ${presets.length ? `one of ${presets.map((p) => `'${p.id}'`).join(', ')}` : 'nothing (this page has no demos)'}`);
  }
  const flags = flagsToQuery(rest, page.schemas ?? [], page.id);
  errors.push(...flags.errors);
  for (const [k, v] of flags.query) query.set(k, v);
  if (errors.length) return { request: null, errors };
  return { request: { out: own.out ?? `${page.id}.png`, width, height, query }, errors };
}
