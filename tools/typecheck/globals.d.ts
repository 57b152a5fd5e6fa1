// What the engine example pages leave on `window` for the tests that drive
// them (packages/engine-tests/tests/: babylon.rs, three.rs, playcanvas.rs).
interface Window {
  specgenFrames?: number;
}

// three.js ships no declarations: its modules are `any`, said here so that
// noImplicitAny accepts importing them.
declare module 'three';
declare module 'three/webgpu';
declare module 'three/tsl';
declare module 'three/addons/*';
