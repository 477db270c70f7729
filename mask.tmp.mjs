import { PNG } from 'pngjs';
import { readFileSync } from 'node:fs';
const rd = (f) => PNG.sync.read(readFileSync(f));
for (const n of process.argv.slice(2)) {
  const a = rd(`/tmp/lr/${n}-webgl.png`), b = rd(`/tmp/lr/${n}-gpu.png`);
  const W = a.width, H = a.height;
  const L = (p, i) => 0.2126 * p.data[i] + 0.7152 * p.data[i + 1] + 0.0722 * p.data[i + 2];
  const range = (p, x, y) => { let lo = 1e9, hi = -1e9; for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) { const xx = Math.min(W - 1, Math.max(0, x + dx)), yy = Math.min(H - 1, Math.max(0, y + dy)); const v = L(p, (yy * W + xx) * 4); lo = Math.min(lo, v); hi = Math.max(hi, v); } return hi - lo; };
  for (const T of [8, 16, 24, 32, 48]) {
    let mx = 0, masked = 0, at = null;
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const i = (y * W + x) * 4;
      if (Math.max(range(a, x, y), range(b, x, y)) > T) { masked++; continue; }
      const d = Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[i + c] - b.data[i + c])));
      if (d > mx) { mx = d; at = [x, y]; }
    }
    console.log(n, 'T', T, 'max off edges', mx, 'at', at, 'masked %', (100 * masked / (W * H)).toFixed(2));
  }
}
