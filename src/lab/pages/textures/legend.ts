import { linearToSRGB, texture } from '../../../reference';

/** The mip-colour legend: one swatch per level (the chain's colours), shown while a view uses them. */
export function createLevelLegend(host: HTMLElement): { show(levels: number | null): void; dispose(): void } {
  const box = document.createElement('div');
  box.className = 'textures-legend';
  host.append(box);
  let shown = -1;
  return {
    show(levels) {
      box.style.display = levels === null ? 'none' : '';
      if (levels === null || levels === shown) return;
      shown = levels;
      const title = document.createElement('span');
      title.className = 'textures-legend-title';
      title.textContent = 'mip level';
      const swatches = texture.LEVEL_COLORS.slice(0, levels + 1).map((c, k) => {
        const s = document.createElement('span');
        s.className = 'textures-swatch';
        s.textContent = String(k);
        const [r, g, b] = c.map((x) => Math.round(linearToSRGB(x) * 255));
        s.style.background = `rgb(${r}, ${g}, ${b})`;
        s.style.color = r * 0.3 + g * 0.59 + b * 0.11 > 140 ? '#111' : '#fff';
        return s;
      });
      box.replaceChildren(title, ...swatches);
    },
    dispose: () => box.remove(),
  };
}
