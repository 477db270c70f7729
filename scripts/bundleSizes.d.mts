export declare const CASES: { label: string; name: string | null }[];
/** Bundles a consumer importing only `name` from 'shading-lab' (null: everything); the minified code. */
export declare function bundle(name: string | null, workDir: string): Promise<string>;
export declare function measure(name: string | null, workDir: string): Promise<{ min: number; gzip: number }>;
/** A fresh folder under node_modules/.cache whose node_modules/shading-lab is the repository. */
export declare function consumerDir(name?: string): string;
