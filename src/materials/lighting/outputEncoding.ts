// The lit materials' output encoding. Where three would write sRGB from linear sRGB (its
// matrix is then the identity), they write it with slSRGBTransferOETF, three's curve without
// pow() (src/glsl/lighting/sRGBTransferOETF.glsl); any other output is three's own.
//
// It is done in onBeforeCompile, because that is where three hands over the program's output
// colour space (the canvas's, or linear for a render target), which its program key holds
// already. A user's own onBeforeCompile (a recipe) runs first, on the source as we wrote it.
import { ColorManagement, LinearSRGBColorSpace, SRGBColorSpace, type Material } from 'three';

const THREE_OUTPUT = '#include <colorspace_fragment>';
const OUR_OUTPUT = 'gl_FragColor = slSRGBTransferOETF( gl_FragColor );';

type CompileHook = Material['onBeforeCompile'];
const noHook: CompileHook = () => {};
const userHooks = new WeakMap<object, CompileHook>();

/** The fragment source with our sRGB encoding in place of three's, where the output is sRGB. */
export function encodeOutput(parameters: { fragmentShader: string; outputColorSpace: string }): void {
  if (parameters.outputColorSpace !== SRGBColorSpace || ColorManagement.workingColorSpace !== LinearSRGBColorSpace) return;
  parameters.fragmentShader = parameters.fragmentShader.replace(THREE_OUTPUT, OUR_OUTPUT);
}

/** Each user hook's composite (the same function each time it is read), and each composite's user hook. */
const composites = new WeakMap<CompileHook, CompileHook>();
const usersOf = new WeakMap<CompileHook, CompileHook>();

/** The user's hook followed by encodeOutput, made once per hook; it reads as the user's own source (the program key's). */
function compositeOf(user: CompileHook): CompileHook {
  let hook = composites.get(user);
  if (!hook) {
    hook = function (this: Material, parameters, renderer) {
      user.call(this, parameters, renderer);
      encodeOutput(parameters);
    };
    hook.toString = () => user.toString();
    composites.set(user, hook);
    usersOf.set(hook, user);
  }
  return hook;
}

/**
 * Makes `onBeforeCompile` on the class's instances the user's hook followed by encodeOutput,
 * and the program key the user's hook's source, as three's default customProgramCacheKey.
 * A composite read and set back (a hook saved and restored) is its user's hook again.
 */
export function encodeOutputOnCompile(prototype: object): void {
  Object.defineProperty(prototype, 'onBeforeCompile', {
    configurable: true,
    get(this: object): CompileHook {
      return compositeOf(userHooks.get(this) ?? noHook);
    },
    set(this: object, hook: CompileHook) {
      userHooks.set(this, usersOf.get(hook) ?? hook);
    },
  });
}
