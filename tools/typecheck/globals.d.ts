// What the engine example pages leave on `window` for the tests that drive
// them (packages/engine-tests/tests/: babylon.rs, three.rs, playcanvas.rs).
interface Window {
  specgenFrames?: number;
}
