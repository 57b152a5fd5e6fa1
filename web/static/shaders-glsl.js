// @ts-check
// The page's own GLSL ES 3.00 around the code specgen emits, as
// shaders-wgsl.js's WGSL: the frame pass, the TAA resolve and the display.

export const GLSL_HEAD = `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
`;

/**
 * @param {number} n
 * @param {boolean} framed
 * @param {boolean} gltf
 */
export const GLSL_MAIN = (n, framed, gltf) => `
uniform float uIor;
uniform float uDispersion;
uniform int uFrame;
uniform float uWeight;
uniform int uLinear;
uniform int uRowWidth;
uniform int uSets;
uniform int uPerPixel;
uniform sampler2D uBackground;
uniform sampler2D uView;
uniform sampler2D uPrevious;
uniform sampler2D uTile;
out vec4 outColour;

// Background rows repeat every uRowWidth texels; rows wider than the
// texture are folded into consecutive texture rows.
vec3 playgroundTexel(int x, int y) {
    int w = textureSize(uBackground, 0).x;
    int pieces = (uRowWidth + w - 1) / w;
    int wrapped = x - uRowWidth * int(floor(float(x) / float(uRowWidth)));
    return texelFetch(uBackground, ivec2(wrapped % w, y * pieces + wrapped / w), 0).rgb;
}

vec3 playgroundFetch(float p, int y) {
    if (uLinear == 0) {
        return playgroundTexel(int(floor(p)), y);
    }
    float t = p - 0.5;
    float i = floor(t);
    vec3 a = playgroundTexel(int(i), y);
    vec3 b = playgroundTexel(int(i) + 1, y);
    return a + (b - a) * (t - i);
}

void main() {
    // Row y of every texture is drawn at gl_FragCoord.y = y, so a read-back
    // row is the model's row; the display pass turns the picture upright.
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec4 v = texelFetch(uView, xy, 0);
    int frameSet = uFrame;
    if (uPerPixel == 1) {
        ivec2 size = textureSize(uTile, 0);
        int t = int(texelFetch(uTile, ivec2(xy.x % size.x, xy.y % size.y), 0).x);
        frameSet = (uFrame % uSets + t) % uSets;
    }
    vec3 s[${n}];
    for (int n = 0; n < ${n}; n++) {
        float iorN = ${gltf ? 'specgenIorGltf' : 'specgenIor'}(uIor, uDispersion, ${framed ? 'frameSet, ' : ''}n);
        s[n] = playgroundFetch(v.x + v.y * (iorN - 1.0), xy.y);
    }
    vec3 c = specgenCombine(${framed ? 'frameSet, ' : ''}s);
    if (uPerPixel == 1) {
        outColour = vec4(c, 1.0);
        return;
    }
    vec3 before = texelFetch(uPrevious, xy, 0).rgb;
    outColour = vec4(before + (c - before) * uWeight, 1.0);
}
`;

export const GLSL_VERTEX = `#version 300 es
void main() {
    vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
`;

// The same resolve as WGSL_RESOLVE (sigma summed about the mean likewise).
export const GLSL_RESOLVE = GLSL_HEAD + `
uniform float uAlpha;
uniform float uGamma;
uniform int uFirst;
uniform sampler2D uCurrent;
uniform sampler2D uHistory;
out vec4 outColour;
vec3 toYcocg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}
vec3 fromYcocg(vec3 v) {
    return vec3(v.x + v.y - v.z, v.x + v.z, v.x - v.y - v.z);
}
void main() {
    ivec2 size = textureSize(uCurrent, 0);
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec3 cells[9];
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 9; i++) {
        vec3 q = toYcocg(texelFetch(uCurrent, (xy + ivec2(i % 3 - 1, i / 3 - 1) + size) % size, 0).rgb);
        cells[i] = q;
        sum += q;
    }
    vec3 mean = sum / 9.0;
    vec3 squares = vec3(0.0);
    for (int i = 0; i < 9; i++) {
        vec3 e = cells[i] - mean;
        squares += e * e;
    }
    vec3 c = texelFetch(uCurrent, xy, 0).rgb;
    vec3 h = uFirst == 1 ? c : texelFetch(uHistory, xy, 0).rgb;
    vec3 extent = uGamma * sqrt(squares / 9.0);
    vec3 y = toYcocg(h);
    vec3 d = abs(y - mean);
    vec3 r = mix(d / max(extent, vec3(1e-30)), vec3(0.0), equal(d, vec3(0.0)));
    float reach = max(r.x, max(r.y, r.z));
    if (reach > 1.0) {
        y = mean + (y - mean) / reach;
    }
    h = fromYcocg(y);
    outColour = vec4((1.0 - uAlpha) * h + uAlpha * c, 1.0);
}
`;

export const GLSL_DISPLAY = GLSL_HEAD + `
uniform sampler2D uImage;
uniform mat3 uToSrgb;  // the working space to linear sRGB
out vec4 outColour;
float encode(float v) {
    float c = clamp(v, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
void main() {
    ivec2 size = textureSize(uImage, 0);
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec3 c = uToSrgb * texelFetch(uImage, ivec2(xy.x, size.y - 1 - xy.y), 0).rgb;
    outColour = vec4(encode(c.r), encode(c.g), encode(c.b), 1.0);
}
`;

