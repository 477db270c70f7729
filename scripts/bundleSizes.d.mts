/** An entry of the package: the WebGL side ('shading-lab') or the WebGPU side ('shading-lab/webgpu', 'shading-lab/tsl'). */
export type Family = 'webgl' | 'webgpu';
export declare const CASES: { label: string; name: string | null; from?: string; family: Family }[];
export declare const GROUPS: { name: string; test: RegExp }[];
export declare const FAMILY_MODULES: Record<Family, RegExp>;
/** Bundles a consumer importing only `name` from `from` ('shading-lab' unless given; null: everything); the minified code. */
export declare function bundle(name: string | null, workDir: string, from?: string): Promise<string>;
/** One consumer's bundle: its sizes, per group (GROUPS) an estimate of each, the library modules (paths under dist/) and bare imports it holds. */
export declare function measure(
  name: string | null,
  workDir: string,
  from?: string,
): Promise<{ min: number; gzip: number; groups: Record<string, { modules: number; min: number; gzip: number }>; modules: string[]; imports: string[] }>;
/** The modules or imports of the other family in a bundle of `family` ([] when none). */
export declare function familyViolations(family: Family, bundle: { modules: string[]; imports: string[] }): string[];
/** A fresh folder under node_modules/.cache whose node_modules/shading-lab is the repository. */
export declare function consumerDir(name?: string): string;
