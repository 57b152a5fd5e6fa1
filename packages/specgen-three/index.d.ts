import type { MeshPhysicalMaterial } from 'three';

/** The three.js releases whose transmission chunk this module patches. */
export const SUPPORTED_THREE: string;

/** A table: the object `generate` returns or `specgen -f json` prints. */
export interface SpecgenTable {
  samples?: Array<{ offset: number; matrix: number[][] }>;
  frames?: Array<{ samples: Array<{ offset: number; matrix: number[][] }> }>;
  /** Per-pixel choice of set: set = (frame + offsets[y mod height][x mod width]) mod M. */
  interleave?: { width: number; height: number; offsets: number[] | number[][] };
  [key: string]: unknown;
}

export interface SpecgenController {
  readonly material: MeshPhysicalMaterial;
  /** Sets in the table (1 for a single table). */
  readonly sets: number;
  /** The frame counter the app advances. */
  setFrame(frame: number): void;
  /** Back to three.js's own dispersion. */
  dispose(): void;
}

/**
 * Render `material`'s dispersion with `table`. Calling it again swaps the
 * table, without a new shader where N, the number of sets and the tile size
 * are unchanged. Throws an Error naming the expected three.js versions when
 * this three.js's transmission chunk is not the one it patches.
 */
export function applySpecgen(material: MeshPhysicalMaterial, table: SpecgenTable): SpecgenController;

/** The controller applySpecgen gave `material`, if any. */
export function specgenOf(material: MeshPhysicalMaterial): SpecgenController | undefined;

/** three.js's transmission_pars_fragment with the N-sample dispersion. */
export function patchedChunk(): string;
