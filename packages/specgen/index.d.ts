/**
 * Options keyed by the command line's long flags without dashes, e.g.
 * `{ n: 8, method: "spectral", material: "N-BK7", frames: 16 }`. A switch is on
 * for `true`, `"true"`, `"1"` or `""` and off for `false`, `"false"` or `"0"`;
 * `undefined` leaves a flag out.
 */
export type Options = Record<string, string | number | boolean | undefined>;

/** One sample of a table. */
export interface Sample {
  index: number;
  wavelength_nm: number;
  weight: number;
  xyz_weight: [number, number, number];
  /** ior_n = ior + (ior - 1) * (dispersion / 20) * offset (dispersion as in glTF). */
  offset: number;
  /** K_n, row-major: matrix[r][c] is how much input channel c adds to output channel r. */
  matrix: [[number, number, number], [number, number, number], [number, number, number]];
}

/** What a table holds besides its configuration. */
export interface Numbers {
  samples: Sample[];
  sum: [[number, number, number], [number, number, number], [number, number, number]];
  xyz_weight_sum: [number, number, number];
  average_offset_distance: number;
}

/** The object `specgen ... -f json` prints (schema in docs/shaders.md). */
export interface Table extends Partial<Numbers> {
  /** Every effective setting; `null` where a setting does not apply. */
  config: { samples: number; method: string; frames: number; [key: string]: unknown };
  /** With --frames M > 1: one entry per frame instead of top-level numbers. */
  frames?: Array<Numbers & { frame: number }>;
  [key: string]: unknown;
}

/**
 * The table as `specgen ... -f json` prints it, parsed. `format` in the options
 * is overridden. Throws an Error whose message is the line the command line
 * prints after `specgen: ` for the same flags.
 */
export function generate(options?: Options): Table;

/**
 * The text `specgen ... -f FORMAT` prints: `format` ("glsl", "wgsl", "hlsl",
 * "msl", "cpp", "rust", "json", "text"), else `options.format`, else the
 * command line's default. Throws as {@link generate} does.
 */
export function emit(options?: Options, format?: string): string;
