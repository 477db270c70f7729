export declare const CANDIDATES: string[];
export declare function findChromium(): string | null;
export declare const LAUNCH_ARGS: string[];
export declare const WEBGPU_LAUNCH_ARGS: string[];
