import { Mesh, PlaneGeometry, SphereGeometry, type Material, type Scene } from 'three';

/** Where the camera starts for each probe. */
export const VIEWS: Record<string, { position: [number, number, number]; target: [number, number, number] }> = {
  plane: { position: [0, 1.5, 6], target: [0, 0, -1] },
  sphere: { position: [0, 0.4, 3.4], target: [0, 0, 0] },
  'height map': { position: [0, 2.6, 4.2], target: [0, 0, 0] },
};

export interface Probes {
  /** Shows one probe, hides the others. */
  show(name: string): void;
  /** Draws every probe with `material` (the split view's left half swaps it in and back). */
  use(material: Material): void;
  /** Runs `draw` with every probe in `material`, then puts back the one they had. */
  drawWith(material: Material, draw: () => void): void;
  dispose(): void;
}

/** The page's probes: a floor at a grazing angle, a sphere and a displaced plane. */
export function createProbes(scene: Scene, material: Material): Probes {
  const meshes: Record<string, Mesh> = {
    // Many segments: one huge triangle clipped by the near plane loses uv precision far away.
    plane: new Mesh(new PlaneGeometry(40, 40, 64, 64), material),
    sphere: new Mesh(new SphereGeometry(1, 128, 64), material),
    'height map': new Mesh(new PlaneGeometry(4, 4, 160, 160), material),
  };
  meshes.plane.rotation.x = -Math.PI / 2;
  meshes['height map'].rotation.x = -Math.PI / 2;
  for (const m of Object.values(meshes)) scene.add(m);
  return {
    show(name) {
      for (const [n, m] of Object.entries(meshes)) m.visible = n === name;
    },
    use(m) {
      for (const mesh of Object.values(meshes)) mesh.material = m;
    },
    drawWith(m, draw) {
      const before = meshes.plane.material as Material;
      this.use(m);
      draw();
      this.use(before);
    },
    dispose() {
      for (const m of Object.values(meshes)) m.geometry.dispose();
    },
  };
}
