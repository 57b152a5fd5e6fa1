import type { MeshPhysicalMaterial } from 'three';
import type { MeshPhysicalNodeMaterial } from 'three/webgpu';
import type { SpecgenTable } from './index.js';

export type { SpecgenTable };

/** The three.js releases whose node lighting model this module extends. */
export const SUPPORTED_THREE: string;

export interface SpecgenNodeController {
  readonly material: MeshPhysicalMaterial | MeshPhysicalNodeMaterial;
  /** Sets in the table (1 for a single table). */
  readonly sets: number;
  /** The frame counter the app advances. */
  setFrame(frame: number): void;
  /** Back to three.js's own dispersion. */
  dispose(): void;
}

/**
 * Render `material`'s dispersion with `table` in WebGPURenderer (WebGPU or
 * its WebGL2 fallback). Calling it again swaps the table, without a new
 * shader where N, the number of sets and the tile size are unchanged.
 * Throws an Error naming the expected three.js versions when this three.js's
 * lighting model is not the one it extends, and a TypeError for another
 * material type or a malformed table.
 */
export function applySpecgen(
  material: MeshPhysicalMaterial | MeshPhysicalNodeMaterial,
  table: SpecgenTable,
): SpecgenNodeController;

/** The controller applySpecgen gave `material`, if any. */
export function specgenOf(material: MeshPhysicalMaterial | MeshPhysicalNodeMaterial): SpecgenNodeController | undefined;
