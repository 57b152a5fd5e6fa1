//! What an emitter is asked for: the format, and what to write beside the numbers.

use super::buffer::Layout;
use crate::choice::choice;

choice! {
    /// Output formats.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Format {
        /// Human-readable matrices (rows) and offsets; the reference tool's default.
        Text = "text",
        /// GLSL `const mat3` / `const float[]` declarations (column order).
        Glsl = "glsl",
        /// C++ `const std::array<double, N>` declarations (column order).
        Cpp = "cpp",
        /// One JSON object with every setting and full-precision numbers.
        Json = "json",
        /// WGSL `const` module-scope declarations (`mat3x3<f32>` by columns).
        Wgsl = "wgsl",
        /// HLSL `static const float3x3` declarations (constructor by rows, `mul(K, s)`).
        Hlsl = "hlsl",
        /// Metal Shading Language `constant metal::float3x3` declarations (by columns).
        Msl = "msl",
        /// Rust `pub const` arrays, `K[n][row][column]`.
        Rust = "rust",
    }
}

/// Options that change what is written but not the numbers.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EmitOptions {
    /// Also print Σ W_n and Σ K_n before the constants.
    pub debug: bool,
    /// Also write the helper functions (per-sample IOR, clamped combination)
    /// beside the constants, in the code formats.
    pub snippet: bool,
    /// Whether the shader formats hold the numbers in constants or read them
    /// from the table's data ([`super::buffer::data`]); the constants unless
    /// asked. Text, JSON and the formats without a buffer form ignore
    /// [`Layout::Auto`]; [`Layout::Buffer`] is refused there.
    pub layout: Layout,
}
