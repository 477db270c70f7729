// PatternNodeMaterial's options against PatternMaterial's, in the page (three/webgpu needs a
// browser): defaults, the errors bad options give, JSON and clones. Returns what each class did.
import { PatternMaterial } from '../../../../src/materials/PatternMaterial';
import { PatternNodeMaterial } from '../../../../src/webgpu/PatternNodeMaterial';

type Options = Record<string, unknown>;
type Made = { getOptions(): Record<string, unknown>; toJSON(): unknown; setParam(n: string, v: unknown): void };

// Plain data for the Node side (a Color becomes its hex number, by its own toJSON).
const plain = (options: Record<string, unknown>) => JSON.parse(JSON.stringify(options));

function attempt(f: () => unknown): string {
  try {
    f();
    return 'no error';
  } catch (e) {
    return (e as Error).message;
  }
}

/** For each options object: the error message (or 'no error') from each class's constructor. */
export function patternNodeErrors(list: Options[]) {
  return list.map((o) => ({ gl: attempt(() => new PatternMaterial(o as never)), node: attempt(() => new PatternNodeMaterial(o as never)) }));
}

/** For a property assignment: the error each class gives. */
export function patternNodeSetErrors(list: { name: string; value: unknown }[]) {
  return list.map(({ name, value }) => ({
    gl: attempt(() => ((new PatternMaterial() as unknown as Record<string, unknown>)[name] = value)),
    node: attempt(() => ((new PatternNodeMaterial() as unknown as Record<string, unknown>)[name] = value)),
  }));
}

/** Defaults, options after construction, JSON block, clone and fromJSON round trips. */
export function patternNodeRoundTrips(options: Options) {
  const gl = new PatternMaterial(options as never) as unknown as Made;
  const node = new PatternNodeMaterial(options as never);
  const json = node.toJSON() as unknown as Record<string, unknown>;
  const clone = node.clone();
  clone.color1.set('#ff0000'); // the clone's colour is its own
  const restored = new PatternNodeMaterial().fromJSON(json as never, {});
  return {
    defaults: { gl: plain(new PatternMaterial().getOptions()), node: plain(new PatternNodeMaterial().getOptions()) },
    options: { gl: plain(gl.getOptions()), node: plain(node.getOptions()) },
    json: { gl: (gl.toJSON() as Record<string, unknown>).shadingLab, node: json.shadingLab, type: json.type },
    clone: { isNode: clone instanceof PatternNodeMaterial, options: plain({ ...clone.getOptions(), color1: node.color1 }), color1: `#${node.color1.getHexString()}`, side: clone.side },
    restored: plain(restored.getOptions()),
    needsUpdateAfterPattern: (() => {
      const m = new PatternNodeMaterial();
      const v = m.version;
      m.pattern = 'dots';
      return m.version > v;
    })(),
  };
}
