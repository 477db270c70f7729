import type { Exercise, ExerciseSet } from '../../../course/format';
import type { Graded } from '../../../course/grader';
import { BUILT_IN, BUILT_IN_KEY } from '../../../course/sets';

/** A set on the page: its key (progress, results, cache), and where it came from, in words. */
export interface ShownSet {
  key: string;
  set: ExerciseSet;
  source: string;
}

/** The sets the page shows: the built-in course first, then each set loaded (a set loaded again replaces itself). */
export function createCatalog() {
  const sets: ShownSet[] = [{ key: BUILT_IN_KEY, set: BUILT_IN, source: 'built in' }];
  return {
    sets: (): readonly ShownSet[] => sets,
    add(s: ShownSet): void {
      const at = sets.findIndex((x) => x.key === s.key);
      if (at >= 0) sets[at] = s;
      else sets.push(s);
    },
    /** An exercise by id: in the set asked first, then the loaded sets (newest first), then the built-in one. */
    find(id: string, preferKey?: string): Graded | null {
      const order = [...sets.filter((s) => s.key === preferKey), ...sets.slice(1).reverse(), sets[0]];
      for (const s of order) {
        const ex = s.set.exercises.find((e) => e.id === id);
        if (ex) return { setKey: s.key, ex };
      }
      return null;
    },
    first: (): Graded => ({ setKey: sets[sets.length - 1].key, ex: sets[sets.length - 1].set.exercises[0] }),
    setOf: (key: string): ShownSet => sets.find((s) => s.key === key) ?? sets[0],
    position(g: Graded): { index: number; count: number; title: string } {
      const s = sets.find((x) => x.key === g.setKey) ?? sets[0];
      return { index: s.set.exercises.indexOf(g.ex as Exercise), count: s.set.exercises.length, title: s.set.title };
    },
  };
}
export type Catalog = ReturnType<typeof createCatalog>;
