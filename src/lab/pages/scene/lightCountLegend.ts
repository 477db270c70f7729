import { LIGHT_COUNT_RAMP } from '../../../index';

const byte = (x: number) => Math.round(Math.min(1, Math.max(0, x)) * 255);
const css = (c: readonly number[]) => `rgb(${c.map(byte).join(', ')})`;

/**
 * The light-count view's legend, one swatch per stop of LIGHT_COUNT_RAMP (the colours the
 * shader blends between), and white past the last stop. Built from text and inline colours only.
 */
export function createLightCountLegend(host: HTMLElement): HTMLElement {
  const box = document.createElement('figure');
  box.className = 'scene-legend';
  const caption = document.createElement('figcaption');
  caption.textContent = 'lights per pixel';
  const list = document.createElement('ol');
  list.className = 'scene-legend-stops';
  for (const stop of LIGHT_COUNT_RAMP) {
    const item = document.createElement('li');
    item.className = 'scene-legend-stop';
    item.dataset.count = String(stop.count);
    const swatch = document.createElement('span');
    swatch.className = 'scene-legend-swatch';
    swatch.style.background = css(stop.color);
    swatch.setAttribute('aria-hidden', 'true');
    const label = document.createElement('span');
    label.textContent = String(stop.count);
    item.append(swatch, label);
    list.append(item);
  }
  const last = LIGHT_COUNT_RAMP[LIGHT_COUNT_RAMP.length - 1].count;
  const past = document.createElement('p');
  past.className = 'scene-legend-past';
  past.textContent = `blended between stops; white above ${last}`;
  box.append(caption, list, past);
  host.append(box);
  return box;
}
