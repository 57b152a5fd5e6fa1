// What the engine example pages leave on `window` for the tests that drive
// them (tests/babylon.rs, tests/three.rs, tests/playcanvas.rs).
interface Window {
  specgenFrames?: number;
}
