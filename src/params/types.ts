import type { Color, ColorRepresentation, Texture, Vector3 } from 'three';
import type { DocumentedSchemas } from './optionDocs.generated';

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

/**
 * The documented twin of a schema of src/params (optionDocs.generated.ts): the same entries,
 * each property carrying its `doc` as TSDoc; S itself for any other schema. Mapping over the
 * twin is what makes an editor show an option's doc on hover, since a mapped type keeps the
 * comments of the properties it maps over. The types are the same either way.
 */
type Documented<S> = {
  [N in keyof DocumentedSchemas]: [S] extends [DocumentedSchemas[N]['schema']] ? ([DocumentedSchemas[N]['schema']] extends [S] ? DocumentedSchemas[N]['docs'] : never) : never;
}[keyof DocumentedSchemas];
type DocumentedOrSelf<S> = [Documented<S>] extends [never] ? S : Documented<S>;

type Options<D> = { -readonly [K in keyof D]?: InputOf<D[K]> };
type Values<D> = { -readonly [K in keyof D]: ValueOf<D[K]> };

/** What a constructor or setOptions takes: every option optional, in any accepted form. */
export type OptionsOf<S> = Options<DocumentedOrSelf<S>>;
/** What the properties hold once validated (colours as THREE.Color, vectors as THREE.Vector3). */
export type ValuesOf<S> = Values<DocumentedOrSelf<S>>;
/** OptionsOf and ValuesOf without the docs (test/package/optionDocs.test.ts: the types are the same). */
export type UndocumentedOptionsOf<S> = Options<S>;
export type UndocumentedValuesOf<S> = Values<S>;
