import { AmbientLight, Color, DirectionalLight, Group, HemisphereLight, PointLight, SpotLight, type Light } from 'three';
import type { ParamValue } from '../../../index';

/** The page's scene lights, rebuilt from its state without touching the materials. */
export class LabLights extends Group {
  readonly ambient = new AmbientLight(0xffffff, 1);
  readonly hemisphere = new HemisphereLight(0x88aaff, 0x553322, 0.6);
  readonly directional = new DirectionalLight();
  readonly point = new PointLight();
  readonly spot = new SpotLight();
  readonly extras = new Group();

  constructor() {
    super();
    this.spot.angle = Math.PI / 7;
    this.spot.penumbra = 0.3;
    this.point.decay = 1;
    this.spot.decay = 1;
    this.add(this.ambient, this.hemisphere, this.directional, this.point, this.spot, this.extras);
  }

  apply(v: Record<string, ParamValue>): void {
    this.ambient.color.copy(v.ambient as Color);
    this.hemisphere.visible = v.hemisphere as boolean;
    for (const [key, light] of [
      ['dir', this.directional],
      ['point', this.point],
      ['spot', this.spot],
    ] as const) {
      light.visible = v[`${key}.on`] as boolean;
      light.color.copy(v[`${key}.color`] as Color);
      light.intensity = v[`${key}.intensity`] as number;
      light.position.set(v[`${key}.x`] as number, v[`${key}.y`] as number, v[`${key}.z`] as number);
    }
    const n = v.extraLights as number;
    while (this.extras.children.length < n) {
      const i = this.extras.children.length;
      const l = new PointLight(new Color().setHSL((i * 0.13) % 1, 0.8, 0.55), 1.2, 0, 1);
      this.extras.add(l);
    }
    while (this.extras.children.length > n) this.extras.remove(this.extras.children[this.extras.children.length - 1]);
  }

  /** Extra lights circle the probe. */
  animate(t: number): void {
    this.extras.children.forEach((l, i) => {
      const a = t * 0.0004 + (i * Math.PI * 2) / Math.max(1, this.extras.children.length);
      l.position.set(Math.cos(a) * 2.4, Math.sin(a * 1.7 + i) * 1.5, Math.sin(a) * 2.4);
    });
  }

  /** Every light, for the π compensation of three's half. */
  all(): Light[] {
    const out: Light[] = [];
    this.traverse((o) => {
      if ((o as Light).isLight) out.push(o as Light);
    });
    return out;
  }
}
