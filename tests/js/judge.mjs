// @ts-check
// Prints, as one JSON object, what the specgen package's judging helpers (its
// specgen/judge entry) give for the images on stdin ({ truth, approx }:
// arrays of RGBA floats): { deltaE: deltaE2000(truth, approx), patches: patches() }.
import { readFileSync } from 'node:fs';

const { deltaE2000, patches } = await import(new URL('../../packages/specgen/judge.js', import.meta.url).href);
const { truth, approx } = JSON.parse(readFileSync(0, 'utf8'));
console.log(
  JSON.stringify({
    deltaE: Array.from(deltaE2000(Float32Array.from(truth), Float32Array.from(approx))),
    patches: Array.from(patches()),
  }),
);
