// @ts-check
// The page's own WGSL around the code specgen emits: the frame pass (the
// emitted constants and helpers go before it), the TAA resolve and the
// display pass.
//
// Inputs (all RGBA float textures, read texel by texel):
//   background: linear sRGB, rows repeat across the width;
//   view:       per pixel, x = where the undeflected ray meets the background
//               (pixels along the row), y = the prism's deflection per unit of
//               (n - 1), 0 off the glass;
//   previous:   the running average so far;
//   tile:       the interleave tile, one offset per texel (x).
// Uniforms: ior, abbe (or glTF dispersion), frame, weight = 1 / (frame + 1),
// linear (1: mix the two nearest texels, as the verification bench does),
// sets (M), per_pixel (1: draw each pixel's own set and write the frame
// alone, for the resolve pass).

// The vertex stage of every WGSL pass: one triangle that covers the screen.
/** @param {string} name */
const fullscreenVertex = (name) => `@vertex
fn ${name}(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corners = array<vec2<f32>, 3>(vec2<f32>(-1.0, -1.0), vec2<f32>(3.0, -1.0), vec2<f32>(-1.0, 3.0));
    return vec4<f32>(corners[i], 0.0, 1.0);
}`;

/**
 * @param {number} n
 * @param {boolean} framed
 * @param {boolean} gltf
 */
export const WGSL_MAIN = (n, framed, gltf) => `
struct Params {
    ior: f32,
    dispersion: f32,
    frame: u32,
    weight: f32,
    linear: u32,
    row_width: u32,
    sets: u32,
    per_pixel: u32,
};
@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var background: texture_2d<f32>;
@group(0) @binding(2) var view: texture_2d<f32>;
@group(0) @binding(3) var previous: texture_2d<f32>;
@group(0) @binding(4) var tile: texture_2d<f32>;

${fullscreenVertex("playground_vertex")}

// Background rows repeat every row_width texels; rows wider than the
// texture are folded into consecutive texture rows.
fn playground_texel(x: i32, y: i32) -> vec3<f32> {
    let row = i32(P.row_width);
    let w = i32(textureDimensions(background).x);
    let pieces = (row + w - 1) / w;
    let wrapped = ((x % row) + row) % row;
    return textureLoad(background, vec2<i32>(wrapped % w, y * pieces + wrapped / w), 0).rgb;
}

fn playground_fetch(p: f32, y: i32) -> vec3<f32> {
    if (P.linear == 0u) {
        return playground_texel(i32(floor(p)), y);
    }
    let t = p - 0.5;
    let i = floor(t);
    let a = playground_texel(i32(i), y);
    let b = playground_texel(i32(i) + 1, y);
    return a + (b - a) * (t - i);
}

@fragment
fn playground_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let xy = vec2<i32>(position.xy);
    let v = textureLoad(view, xy, 0);
    var frame_set = P.frame;
    if (P.per_pixel == 1u) {
        let size = vec2<i32>(textureDimensions(tile));
        let t = u32(textureLoad(tile, vec2<i32>(xy.x % size.x, xy.y % size.y), 0).x);
        frame_set = (P.frame % P.sets + t) % P.sets;
    }
    var s: array<vec3<f32>, ${n}>;
    for (var n = 0u; n < ${n}u; n++) {
        let ior_n = ${gltf ? 'specgen_ior_gltf' : 'specgen_ior'}(P.ior, P.dispersion, ${framed ? 'frame_set, ' : ''}n);
        s[n] = playground_fetch(v.x + v.y * (ior_n - 1.0), xy.y);
    }
    let c = specgen_combine(${framed ? 'frame_set, ' : ''}s);
    if (P.per_pixel == 1u) {
        return vec4<f32>(c, 1.0);
    }
    let before = textureLoad(previous, xy, 0).rgb;
    return vec4<f32>(before + (c - before) * P.weight, 1.0);
}
`;

// The TAA resolve (specgen::judge::taa::History): the history rectified by
// variance clipping against the current frame's 3x3 neighbourhood (wrapped at
// the picture's edges) in YCoCg, moved toward the mean mu until it lies within
// mu +- gamma sigma, then mixed with the current frame by alpha. On the first
// frame the history is the frame itself. sigma is the neighbourhood's
// population standard deviation, sqrt(mean((q - mu)^2)): the model's
// sqrt(mean(q^2) - mu^2), summed about the mean so that f32 keeps it where a
// channel hardly varies (luma often does: 0.25 - 0.25 leaves nothing of a
// variance of 1e-7 in f32).
export const WGSL_RESOLVE = `
struct Resolve {
    alpha: f32,
    gamma: f32,
    first: u32,
    pad: u32,
};
@group(0) @binding(0) var<uniform> R: Resolve;
@group(0) @binding(1) var current: texture_2d<f32>;
@group(0) @binding(2) var history: texture_2d<f32>;

${fullscreenVertex("resolve_vertex")}

fn to_ycocg(c: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

fn from_ycocg(v: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(v.x + v.y - v.z, v.x + v.z, v.x - v.y - v.z);
}

@fragment
fn resolve_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(current));
    let xy = vec2<i32>(position.xy);
    var cells: array<vec3<f32>, 9>;
    var sum = vec3<f32>(0.0);
    for (var i = 0; i < 9; i++) {
        let q = to_ycocg(textureLoad(current, (xy + vec2<i32>(i % 3 - 1, i / 3 - 1) + size) % size, 0).rgb);
        cells[i] = q;
        sum += q;
    }
    let mean = sum / 9.0;
    var squares = vec3<f32>(0.0);
    for (var i = 0; i < 9; i++) {
        let e = cells[i] - mean;
        squares += e * e;
    }
    let c = textureLoad(current, xy, 0).rgb;
    var h = c;
    if (R.first == 0u) {
        h = textureLoad(history, xy, 0).rgb;
    }
    let extent = R.gamma * sqrt(squares / 9.0);
    var y = to_ycocg(h);
    let d = abs(y - mean);
    // How many extents the history lies from the mean along its worst
    // channel (a channel at the mean counts 0); beyond 1 it is pulled back.
    let r = select(d / max(extent, vec3<f32>(1e-30)), vec3<f32>(0.0), d == vec3<f32>(0.0));
    let reach = max(r.x, max(r.y, r.z));
    if (reach > 1.0) {
        y = mean + (y - mean) / reach;
    }
    h = from_ycocg(y);
    return vec4<f32>((1.0 - R.alpha) * h + R.alpha * c, 1.0);
}
`;

export const WGSL_DISPLAY = `
@group(0) @binding(0) var image: texture_2d<f32>;
// The working space to linear sRGB.
@group(0) @binding(1) var<uniform> to_srgb: mat3x3<f32>;

${fullscreenVertex("display_vertex")}

fn encode(v: f32) -> f32 {
    let c = clamp(v, 0.0, 1.0);
    return select(1.055 * pow(c, 1.0 / 2.4) - 0.055, 12.92 * c, c <= 0.0031308);
}

@fragment
fn display_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let c = to_srgb * textureLoad(image, vec2<i32>(position.xy), 0).rgb;
    return vec4<f32>(encode(c.r), encode(c.g), encode(c.b), 1.0);
}
`;
