import type { Group, Scene } from 'three';
import type { MaterialSwitch } from './materials';
import { loadModels } from './models';
import type { Problems } from './problems';

/** Loads the models into the scene (converting their materials); resolves when done, failed or not. */
export async function addModels(scene: Scene, materials: MaterialSwitch, problems: Problems, alive: () => boolean): Promise<Group[]> {
  try {
    const { models, problems: failed } = await loadModels();
    if (!alive()) return [];
    for (const m of models) {
      materials.add(m);
      scene.add(m);
    }
    problems.set('models', failed);
    problems.set('materials', materials.problems);
    return models;
  } catch (e) {
    problems.set('models', [`The models did not load: ${(e as Error).message}`]);
    return [];
  }
}
