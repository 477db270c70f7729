import type { Color, ColorRepresentation, Texture, Vector3 } from 'three';

/**
 * TypeScript types derived from a schema (declared `as const satisfies Schema`), so that an
 * option's type is written once, in its schema entry, like everything else about it.
 */
export type ColorInput = ColorRepresentation | readonly [number, number, number];
type Vector3Input = Vector3 | readonly [number, number, number] | { x: number; y: number; z: number };

type InputOf<S> = S extends { type: 'color'; nullable: true }
  ? ColorInput | null
  : S extends { type: 'color' }
  ? ColorInput
  : S extends { type: 'number' }
    ? number
    : S extends { type: 'enum'; values: readonly (infer V)[] }
      ? V
      : S extends { type: 'boolean' }
        ? boolean
        : S extends { type: 'texture' }
          ? Texture | null
          : S extends { type: 'vector3' }
            ? Vector3Input
            : S extends { type: 'list'; item: infer I }
              ? OptionsOf<I>[]
              : S extends { type: 'text' }
                ? string
                : never;

type ValueOf<S> = S extends { type: 'color'; nullable: true }
  ? Color | null
  : S extends { type: 'color' }
  ? Color
  : S extends { type: 'vector3' }
    ? Vector3
    : S extends { type: 'list'; item: infer I }
      ? ValuesOf<I>[]
      : InputOf<S>;

/** What a constructor or setOptions takes: every option optional, in any accepted form. */
export type OptionsOf<S> = { -readonly [K in keyof S]?: InputOf<S[K]> };
/** What the properties hold once validated (colours as THREE.Color, vectors as THREE.Vector3). */
export type ValuesOf<S> = { -readonly [K in keyof S]: ValueOf<S[K]> };
