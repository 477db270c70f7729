import { Color, type IUniform, type Texture } from 'three';
import { checkerboardTexture, uvGridTexture } from '../../../index';
import type { TextureName, UniformControl } from '../../core/uniformControls';

/** The value a control holds, as the page keeps it (plain data: the export writes it out). */
export type ControlValue = number | boolean | [number, number, number] | TextureName;

const TEXTURES: Record<TextureName, () => Texture> = { checkerboard: () => checkerboardTexture(), uvGrid: () => uvGridTexture() };

/**
 * Writes controls' values into a material's uniforms, in place: the uniforms object is the
 * one three reads each draw, so a new value needs no new program. Colours go in as they are
 * (no sRGB decoding): the lecture's shaders write their colours without conversion, so the
 * picked colour is the colour drawn.
 */
export function createUniformWriter(uniforms: Record<string, IUniform>) {
  const textures = new Map<TextureName, Texture>();
  const texture = (name: TextureName) => textures.get(name) ?? textures.set(name, TEXTURES[name]()).get(name)!;
  return {
    write(control: UniformControl, value: ControlValue): void {
      const u = (uniforms[control.name] ??= { value: null });
      if (control.kind === 'color') {
        const [r, g, b] = value as [number, number, number];
        u.value instanceof Color ? u.value.setRGB(r, g, b) : (u.value = new Color(r, g, b));
      } else if (control.kind === 'texture') u.value = texture(value as TextureName);
      else u.value = value;
    },
    /**
     * Writes each control's value now, before the program is taken (three lists a program's
     * uniforms from the material once, when it takes the program) and before the check draws
     * it (a uniform can bound a loop); returns what puts the earlier values back (a compile that failed: the last
     * good program draws with its own values).
     */
    writeAll(list: readonly { control: UniformControl; value: ControlValue }[]): () => void {
      const before = list.map(({ control }) => {
        const v = uniforms[control.name]?.value as unknown;
        return { name: control.name, had: control.name in uniforms, value: v instanceof Color ? v.clone() : v };
      });
      for (const { control, value } of list) this.write(control, value);
      return () => {
        for (const b of before) if (b.had) uniforms[b.name].value = b.value;
      };
    },
    dispose(): void {
      for (const t of textures.values()) t.dispose();
    },
  };
}
