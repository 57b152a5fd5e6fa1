import type { MaterialPluginBase } from '@babylonjs/core/Materials/materialPluginBase.js';
import type { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';

/** The Babylon.js releases whose pbrBlockSubSurface this module patches. */
export const SUPPORTED_BABYLON: string;

/** A table: the object `generate` returns or `specgen -f json` prints. */
export interface SpecgenTable {
  samples?: Array<{ offset: number; matrix: number[][] }>;
  frames?: Array<{ samples: Array<{ offset: number; matrix: number[][] }> }>;
  /** Per-pixel choice of set: set = (frame + offsets[y mod height][x mod width]) mod M. */
  interleave?: { width: number; height: number; offsets: number[] | number[][] };
  [key: string]: unknown;
}

export interface SpecgenOptions {
  /** glTF's dispersion d (20 / Abbe number); default 20 / subSurface.dispersion. */
  dispersion?: number;
}

/** The plugin on one PBRMaterial. */
export class SpecgenPlugin extends MaterialPluginBase {
  /** The glTF dispersion d the samples are spread with. */
  readonly dispersion: number;
  /** The frame counter the app advances; the set is chosen from it per pixel. */
  setFrame(frame: number): void;
  /** Back to Babylon's own dispersion. */
  dispose(): void;
}

/**
 * Render `material`'s dispersion with `table`. Calling it again swaps the
 * table, without a new shader where N, the number of sets and the tile are
 * unchanged. Throws an Error naming the expected Babylon.js version when its
 * pbrBlockSubSurface (GLSL or WGSL) is not the one it patches, and a clear
 * Error for a malformed table.
 */
export function applySpecgen(material: PBRMaterial, table: SpecgenTable, options?: SpecgenOptions): SpecgenPlugin;

/**
 * Every PBRMaterial created from now on (a glTF loader's too) gets the table
 * (or the table the function returns for it; null leaves it stock). Returns
 * a function that stops it for materials created afterwards.
 */
export function registerSpecgen(
  tableOrFn: SpecgenTable | ((material: PBRMaterial) => SpecgenTable | null),
  options?: SpecgenOptions,
): () => void;

/** The plugin on `material`, if any. */
export function specgenOf(material: PBRMaterial): SpecgenPlugin | undefined;

/** Throws unless both languages' pbrBlockSubSurface hold the loop this module replaces. */
export function checkShaders(): void;

/** The sets of a table, checked (throws a clear Error when malformed). */
export function readTable(table: SpecgenTable): { n: number; sets: unknown[]; tile: { width: number; height: number; offsets: number[] } | null };
