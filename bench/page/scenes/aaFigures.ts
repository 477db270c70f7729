// The aa benchmark's figures, drawn with Canvas 2D in the page (it has fonts) and returned as PNG.

const COLOURS: Record<string, string> = {
  none: '#e4572e',
  blur: '#f3a712',
  fwidth: '#a8c256',
  box: '#29b6f6',
  'supersample 4×4': '#c77dff',
};
const colourOf = (label: string, i: number) => COLOURS[label] ?? ['#ffffff', '#888888', '#ff88cc'][i % 3];

const pngBase64 = (c: HTMLCanvasElement) => c.toDataURL('image/png').split(',')[1];

export interface PlotArgs {
  title: string;
  /** x: log2(pixels per period) bin centres, left (magnified) to right (minified). */
  x: number[];
  series: { label: string; y: (number | null)[] }[];
  xLabel: string;
  yLabel: string;
  panels: { title: string; series: { label: string; y: (number | null)[] }[] }[];
}

/** One panel per pattern: error against zoom, one line per mode, log-scale y. */
export function aaPlot(args: PlotArgs): string {
  const cols = 3;
  const rows = Math.ceil(args.panels.length / cols);
  const pw = 420, ph = 300;
  const c = document.createElement('canvas');
  c.width = pw * cols;
  c.height = ph * rows + 40;
  const g = c.getContext('2d')!;
  g.fillStyle = '#15171c';
  g.fillRect(0, 0, c.width, c.height);
  g.fillStyle = '#e8e8e8';
  g.font = 'bold 18px sans-serif';
  g.fillText(args.title, 16, 26);
  const all = args.panels.flatMap((p) => p.series.flatMap((s) => s.y.filter((v): v is number => v !== null && v > 0)));
  const yMin = Math.pow(10, Math.floor(Math.log10(Math.max(Math.min(...all), 1e-4))));
  const yMax = Math.pow(10, Math.ceil(Math.log10(Math.max(...all))));
  const xMin = Math.max(...args.x), xMax = Math.min(...args.x);
  args.panels.forEach((panel, pi) => {
    const ox = (pi % cols) * pw, oy = 40 + Math.floor(pi / cols) * ph;
    const L = ox + 60, R = ox + pw - 16, T = oy + 28, B = oy + ph - 44;
    const X = (v: number) => L + ((xMin - v) / (xMin - xMax)) * (R - L);
    const Y = (v: number) => B - ((Math.log10(v) - Math.log10(yMin)) / (Math.log10(yMax) - Math.log10(yMin))) * (B - T);
    g.strokeStyle = '#3a3f4b';
    g.lineWidth = 1;
    g.font = '11px sans-serif';
    g.fillStyle = '#9aa0aa';
    for (let e = Math.log10(yMin); e <= Math.log10(yMax) + 1e-9; e++) {
      const y = Y(Math.pow(10, e));
      g.beginPath(); g.moveTo(L, y); g.lineTo(R, y); g.stroke();
      g.fillText(`1e${e}`, ox + 20, y + 4);
    }
    for (let v = Math.ceil(xMax); v <= Math.floor(xMin); v++) {
      const x = X(v);
      g.beginPath(); g.moveTo(x, T); g.lineTo(x, B); g.stroke();
      g.fillText(v >= 0 ? `${2 ** v}` : `1/${2 ** -v}`, x - 8, B + 14);
    }
    // one period per pixel: the magnified / minified boundary
    g.strokeStyle = '#777';
    g.setLineDash([4, 4]);
    g.beginPath(); g.moveTo(X(0), T); g.lineTo(X(0), B); g.stroke();
    g.setLineDash([]);
    g.fillStyle = '#e8e8e8';
    g.font = 'bold 13px sans-serif';
    g.fillText(panel.title, L, oy + 18);
    g.font = '11px sans-serif';
    g.fillStyle = '#9aa0aa';
    g.fillText(args.xLabel, L + 40, B + 30);
    panel.series.forEach((s, si) => {
      g.strokeStyle = colourOf(s.label, si);
      g.lineWidth = 2;
      g.beginPath();
      let pen = false;
      s.y.forEach((v, i) => {
        if (v === null || v <= 0) { pen = false; return; }
        const x = X(args.x[i]), y = Y(v);
        if (pen) g.lineTo(x, y); else g.moveTo(x, y);
        pen = true;
      });
      g.stroke();
      if (pi === 0) {
        g.fillStyle = colourOf(s.label, si);
        g.fillRect(R - 110, T + 4 + si * 15, 10, 10);
        g.fillStyle = '#e8e8e8';
        g.fillText(s.label, R - 95, T + 13 + si * 15);
      }
    });
    g.save();
    g.translate(ox + 12, (T + B) / 2 + 40);
    g.rotate(-Math.PI / 2);
    g.fillStyle = '#9aa0aa';
    g.fillText(args.yLabel, 0, 0);
    g.restore();
  });
  return pngBase64(c);
}

/** Error heatmaps (one per mode, side by side), magma-like colour map, 0 .. maxError. */
export function aaHeatmaps(args: { title: string; width: number; height: number; maxError: number; images: { label: string; errors: number[] }[] }): string {
  const { width, height } = args;
  const pad = 24;
  const c = document.createElement('canvas');
  c.width = args.images.length * (width + 8) + 8;
  c.height = height + pad + 30;
  const g = c.getContext('2d')!;
  g.fillStyle = '#15171c';
  g.fillRect(0, 0, c.width, c.height);
  g.fillStyle = '#e8e8e8';
  g.font = 'bold 13px sans-serif';
  g.fillText(args.title, 8, 16);
  args.images.forEach((im, k) => {
    const data = g.createImageData(width, height);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const e = im.errors[(height - 1 - y) * width + x]; // bottom row first → top row first
        const o = (y * width + x) * 4;
        if (e < 0) { data.data[o] = 40; data.data[o + 1] = 42; data.data[o + 2] = 48; data.data[o + 3] = 255; continue; }
        const t = Math.min(Math.sqrt(e / args.maxError), 1);
        data.data[o] = Math.round(255 * Math.min(1, 1.6 * t));
        data.data[o + 1] = Math.round(255 * Math.max(0, Math.min(1, 2.2 * t - 1.0)) );
        data.data[o + 2] = Math.round(255 * Math.max(0, Math.min(1, t < 0.5 ? 0.2 + t : 2.8 * t - 1.8)));
        data.data[o + 3] = 255;
      }
    }
    const ox = 8 + k * (width + 8);
    g.putImageData(data, ox, pad);
    g.fillStyle = '#e8e8e8';
    g.font = '12px sans-serif';
    g.fillText(im.label, ox, pad + height + 16);
  });
  return pngBase64(c);
}
