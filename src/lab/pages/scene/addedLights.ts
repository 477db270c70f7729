import { Color, DirectionalLight, Group, PointLight, SpotLight, type Light } from 'three';
import { castShadows } from './stage';
import type { AddedKind } from './state';

const HUES: Record<AddedKind, number> = { point: 0.08, spot: 0.58, dir: 0.13 };

/** The n-th added light of a kind: spread around the models, coloured so each can be told apart. */
function makeLight(kind: AddedKind, i: number): Light {
  const color = new Color().setHSL((HUES[kind] + i * 0.19) % 1, 0.75, 0.62);
  const a = (i / 4) * Math.PI * 2 + (kind === 'spot' ? 0.8 : kind === 'dir' ? 2.2 : 0);
  if (kind === 'point') {
    const l = new PointLight(color, 5, 0, 2);
    l.position.set(Math.cos(a) * 2.6, 1.2 + 0.3 * i, Math.sin(a) * 2.6);
    return l;
  }
  if (kind === 'spot') {
    const l = new SpotLight(color, 35, 0, Math.PI / 8, 0.4, 2);
    l.position.set(Math.cos(a) * 3, 6.5, Math.sin(a) * 3);
    castShadows(l);
    return l;
  }
  const l = new DirectionalLight(color, 0.8);
  l.position.set(Math.cos(a) * 3.5, 7, Math.sin(a) * 3.5);
  castShadows(l);
  return l;
}

/** Lights added and removed by the page's buttons, one group per kind. */
export class AddedLights extends Group {
  private readonly groups: Record<AddedKind, Group> = { point: new Group(), spot: new Group(), dir: new Group() };

  constructor() {
    super();
    this.name = 'added lights';
    this.add(this.groups.point, this.groups.spot, this.groups.dir);
  }

  countOf(kind: AddedKind): number {
    return this.groups[kind].children.filter((o) => (o as Light).isLight).length;
  }

  /** Adds or removes lights of `kind` until there are `n`. */
  set(kind: AddedKind, n: number): void {
    const g = this.groups[kind];
    while (this.countOf(kind) < n) {
      const l = makeLight(kind, this.countOf(kind));
      g.add(l);
      if (l instanceof SpotLight || l instanceof DirectionalLight) g.add(l.target);
    }
    while (this.countOf(kind) > n) {
      const l = g.children.filter((o) => (o as Light).isLight).pop() as Light;
      g.remove(l);
      if (l instanceof SpotLight || l instanceof DirectionalLight) g.remove(l.target);
      l.dispose();
    }
  }
}
