// @ts-check
// Diagnostic (not pinned; noclamp.html under `cargo xtask babylon`): the TAA
// figures with the plugin's max(sum, 0) taken out of its GLSL.
import { SpecgenPlugin } from '../index.js';
import { measureTaa } from './measure.js';

export async function measureNoClamp() {
  const original = SpecgenPlugin.prototype.getCustomCode;
  SpecgenPlugin.prototype.getCustomCode = function (shaderType, language) {
    const code = original.call(this, shaderType, language);
    if (!code) return code;
    const out = {};
    for (const [k, v] of Object.entries(code)) out[k] = v.replace('max(specgenSum, vec3(0.0))', 'specgenSum');
    return out;
  };
  const m = await measureTaa({ size: 96, frames: 64 });
  return { results: m.results.map((r) => ({ name: r.name, clamp: r.clamp, all: r.all.mean, p99: r.all.p99 })) };
}
