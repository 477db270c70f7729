import { BufferAttribute, CanvasTexture, PlaneGeometry, RepeatWrapping, SRGBColorSpace, SphereGeometry, TorusKnotGeometry, type BufferGeometry } from 'three';

/** The probe geometry, with a colour attribute (0.5 + 0.5·normal) for the vertex-colour demo. */
export function probeGeometry(kind: string, segments: number): BufferGeometry {
  const g =
    kind === 'plane'
      ? new PlaneGeometry(2.4, 2.4, Math.max(1, Math.round(segments / 8)), Math.max(1, Math.round(segments / 8)))
      : kind === 'torus knot'
        ? new TorusKnotGeometry(0.7, 0.26, segments * 2, Math.max(3, Math.round(segments / 4)))
        : new SphereGeometry(1, segments, Math.max(2, Math.round(segments / 2)));
  const n = g.getAttribute('normal');
  const colors = new Float32Array(n.count * 3);
  for (let i = 0; i < n.count; i++) {
    colors[i * 3] = 0.5 + 0.5 * n.getX(i);
    colors[i * 3 + 1] = 0.5 + 0.5 * n.getY(i);
    colors[i * 3 + 2] = 0.5 + 0.5 * n.getZ(i);
  }
  g.setAttribute('color', new BufferAttribute(colors, 3));
  return g;
}

/** A UV-grid texture drawn in code (nothing is downloaded), sRGB like any colour map. */
export function probeTexture(): CanvasTexture {
  const size = 512;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const g = canvas.getContext('2d')!;
  const cells = 8;
  const hues = ['#e4572e', '#f3a712', '#a8c686', '#669bbc', '#8e7dbe', '#f0f0f0', '#29335c', '#db2b39'];
  for (let y = 0; y < cells; y++) {
    for (let x = 0; x < cells; x++) {
      g.fillStyle = (x + y) % 2 ? hues[(x + 2 * y) % hues.length] : '#f4efe6';
      g.fillRect((x * size) / cells, (y * size) / cells, size / cells, size / cells);
    }
  }
  g.strokeStyle = '#1a1a1a';
  g.lineWidth = 3;
  for (let i = 0; i <= cells; i++) {
    g.beginPath();
    g.moveTo((i * size) / cells, 0);
    g.lineTo((i * size) / cells, size);
    g.moveTo(0, (i * size) / cells);
    g.lineTo(size, (i * size) / cells);
    g.stroke();
  }
  const t = new CanvasTexture(canvas);
  t.colorSpace = SRGBColorSpace;
  t.wrapS = t.wrapT = RepeatWrapping;
  t.anisotropy = 4;
  return t;
}
