#!/usr/bin/env bash
# Which tables a shader compiler takes as constants: the `--snippet` output of
# `specgen -f wgsl` and `-f glsl` (N × frames matrices in one constant array,
# read with a run-time frame index, as an engine reads them) compiled with a
# small fragment shader around it, for frames = 1, 2, ... at a fixed N.
#
#   tools/shader_limits.sh [N] [FRAMES...]
#
# Compilers used when on the PATH: tint (WGSL, Chromium's WebGPU), naga
# (WGSL, Firefox's WebGPU and wgpu), glslangValidator (GLSL ES 3.00 as WebGL2
# takes it, and to SPIR-V with -V). ANGLE, WebGL2's compiler in Chromium, is
# measured in the browser (docs/playground.md, "Limits"). Prints one line per
# compiler and size: ok or the compiler's first error. SPIRV=0 skips
# glslang's SPIR-V build, whose time grows fast with the table (minutes at
# 4096 matrices).
set -euo pipefail
cd "$(dirname "$0")/.."
specgen=${SPECGEN:-target/release/specgen}
n=${1:-16}
shift || true
frames=("$@")
[ ${#frames[@]} -gt 0 ] || frames=(85 86 256 1024)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The helpers take the frame only when there are several.
wgsl_main() {
    local frame=""
    [ "$2" -gt 1 ] && frame="P.frame, "
    cat <<EOF
struct Params { ior: f32, dispersion: f32, frame: u32, pad: u32 };
@group(0) @binding(0) var<uniform> P: Params;
@fragment
fn main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    var s: array<vec3<f32>, $1>;
    for (var n = 0u; n < $1u; n++) {
        let ior_n = specgen_ior(P.ior, P.dispersion, ${frame}n);
        s[n] = vec3<f32>(ior_n * position.x, position.y, 1.0);
    }
    return vec4<f32>(specgen_combine(${frame}s), 1.0);
}
EOF
}

glsl_main() {
    local frame=""
    [ "$2" -gt 1 ] && frame="uFrame, "
    cat <<EOF
uniform float uIor;
uniform float uDispersion;
uniform int uFrame;
out vec4 outColour;
void main() {
    vec3 s[$1];
    for (int n = 0; n < $1; n++) {
        float iorN = specgenIor(uIor, uDispersion, ${frame}n);
        s[n] = vec3(iorN * gl_FragCoord.x, gl_FragCoord.y, 1.0);
    }
    outColour = vec4(specgenCombine(${frame}s), 1.0);
}
EOF
}

first_error() {
    grep -m1 -iE 'error|exceed|limit' || echo "failed (no message)"
}

for m in "${frames[@]}"; do
    matrices=$((n * m))
    # Constants at every size: the limits are what is measured.
    args=(--n "$n" --frames "$m" --method spectral --snippet --layout constants)
    "$specgen" "${args[@]}" -f wgsl >"$work/s.wgsl"
    wgsl_main "$n" "$m" >>"$work/s.wgsl"
    { printf '#version 300 es\nprecision highp float;\nprecision highp int;\n'
      "$specgen" "${args[@]}" -f glsl
      glsl_main "$n" "$m"; } >"$work/s.frag"
    line() { printf '%-22s N=%-5s frames=%-5s %6s matrices: %s\n' "$1" "$n" "$m" "$matrices" "$2"; }
    if command -v tint >/dev/null; then
        if out=$(tint --validate "$work/s.wgsl" -o "$work/out.wgsl" 2>&1); then line tint ok
        else line tint "$(first_error <<<"$out")"; fi
    fi
    if command -v naga >/dev/null; then
        if out=$(naga "$work/s.wgsl" "$work/out.spv" 2>&1); then line "naga (SPIR-V out)" ok
        else line "naga (SPIR-V out)" "$(first_error <<<"$out")"; fi
    fi
    if command -v glslangValidator >/dev/null; then
        if out=$(glslangValidator -S frag "$work/s.frag" 2>&1); then line "glslang (ES 3.00)" ok
        else line "glslang (ES 3.00)" "$(first_error <<<"$out")"; fi
    fi
    if command -v glslangValidator >/dev/null && [ "${SPIRV:-1}" != 0 ]; then
        # To SPIR-V as Vulkan takes it (a uniform block instead of loose uniforms).
        sed -e 's/^uniform float uIor;/layout(binding = 0) uniform P { float uIor; float uDispersion; int uFrame; };/' \
            -e '/^uniform float uDispersion;/d' -e '/^uniform int uFrame;/d' \
            -e 's/^out vec4 outColour;/layout(location = 0) out vec4 outColour;/' \
            -e 's/^#version 300 es/#version 310 es/' "$work/s.frag" >"$work/v.frag"
        if out=$(glslangValidator -V -S frag "$work/v.frag" -o "$work/v.spv" 2>&1); then
            if command -v spirv-val >/dev/null && ! vout=$(spirv-val "$work/v.spv" 2>&1); then
                line "glslang -V + spirv-val" "$(first_error <<<"$vout")"
            else line "glslang -V (SPIR-V)" ok; fi
        else line "glslang -V (SPIR-V)" "$(first_error <<<"$out")"; fi
    fi
done
