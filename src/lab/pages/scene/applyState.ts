import type { DirectionalLight, Fog, Scene, SpotLight } from 'three';
import { SHADOW_BUDGET } from '../../../index';
import type { PageState } from '../../core/pageState';
import type { SplitView } from '../../core/splitView';
import type { AddedLights } from './addedLights';
import type { MaterialSwitch, ThreeKind } from './materials';

const LABELS: Record<ThreeKind, string> = { MeshPhongMaterial: 'three.js — MeshPhongMaterial', 'as loaded': 'three.js — as loaded (MeshStandardMaterial)' };
const OURS_LABEL = "ours — PhongModelMaterial, brdf 'three'";

export interface SceneParts {
  state: PageState;
  scene: Scene;
  fog: Fog;
  added: AddedLights;
  materials: MaterialSwitch;
  split: SplitView;
}

/** Pushes the page's state into the scene: which three material, added lights, shadows, fog, the split. */
export function stateApplier({ state, scene, fog, added, materials, split }: SceneParts): () => void {
  return () => {
    const v = state.values;
    materials.three = v.three as ThreeKind;
    for (const k of ['point', 'spot', 'dir'] as const) added.set(k, v[`add.${k}`] as number);
    // The scene's own casters come first in the graph; added ones cast while our budget lasts.
    let casters = 0;
    scene.traverse((o) => {
      const l = o as Partial<SpotLight & DirectionalLight>;
      if (l.isSpotLight || l.isDirectionalLight) l.castShadow = !!v.shadows && casters++ < SHADOW_BUDGET.directionalAndSpot;
    });
    scene.fog = v.fog ? fog : null;
    split.setEnabled(v.view === 'split');
    split.setLabels(v.view === 'PhongModelMaterial' ? OURS_LABEL : LABELS[materials.three], OURS_LABEL);
  };
}
