import type { SpecgenTable } from './index.js';

/** The model-viewer releases this module is tested with. */
export const SUPPORTED_MODEL_VIEWER: string;

/** Materials as model-viewer's bundled three.js makes them (this module imports no three.js). */
export interface ModelViewerMaterial {
  readonly isMeshPhysicalMaterial: true;
  dispersion: number;
  defines?: Record<string, unknown>;
  [key: string]: unknown;
}

export interface ModelViewerSpecgenController {
  readonly element: HTMLElement;
  /** Sets in the table (1 for a single table). */
  readonly sets: number;
  /** The dispersive MeshPhysicalMaterials the table is applied to now. */
  readonly materials: ModelViewerMaterial[];
  /** The Error that made it give up (this model-viewer's shader is not the one it patches), or null. */
  readonly error: Error | null;
  /** The frame counter of a multi-frame table; asks model-viewer for a redraw. */
  setFrame(frame: number): void;
  /** Apply the table to the model shown now (done on each `load`), and redraw. */
  refresh(): void;
  /** Back to model-viewer's own dispersion, now and after later loads. */
  dispose(): void;
}

/**
 * Render the dispersion of every dispersive MeshPhysicalMaterial of the
 * model `element` (a `<model-viewer>`) shows with `table`, now if it is
 * loaded and again after each `load`, and ask model-viewer for a redraw.
 * Calling it again for the same element replaces the table. Throws a
 * TypeError for a malformed table or another element, and an Error naming
 * the model-viewer release it expects when that model-viewer keeps no
 * three.js scene where 4.4.0 does.
 */
export function applySpecgenToModelViewer(element: HTMLElement, table: SpecgenTable): ModelViewerSpecgenController;

/** The three.js scene of a `<model-viewer>` (its bundled three.js's Scene). */
export function modelViewerScene(element: HTMLElement): { isScene: true; queueRender(): void; traverse(f: (o: unknown) => void): void };

/** A whole fragment shader with the N-sample dispersion for `table` (what the helper sends WebGL). */
export function patchFragment(source: string, table: SpecgenTable): string;
