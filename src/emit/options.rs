//! What an emitter is asked for: the format, and what to write beside the numbers.

use super::buffer::Layout;
use crate::Choice;
use serde::Serialize;

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Human-readable matrices (rows) and offsets; the reference tool's default.
    Text,
    /// GLSL `const mat3` / `const float[]` declarations (column order).
    Glsl,
    /// C++ `const std::array<double, N>` declarations (column order).
    Cpp,
    /// One JSON object with every setting and full-precision numbers.
    Json,
    /// WGSL `const` module-scope declarations (`mat3x3<f32>` by columns).
    Wgsl,
    /// HLSL `static const float3x3` declarations (constructor by rows, `mul(K, s)`).
    Hlsl,
    /// Metal Shading Language `constant metal::float3x3` declarations (by columns).
    Msl,
    /// Rust `pub const` arrays, `K[n][row][column]`.
    Rust,
}

impl Choice for Format {
    const ALL: &'static [Format] = &[
        Format::Text,
        Format::Glsl,
        Format::Cpp,
        Format::Json,
        Format::Wgsl,
        Format::Hlsl,
        Format::Msl,
        Format::Rust,
    ];

    fn name(self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Glsl => "glsl",
            Format::Cpp => "cpp",
            Format::Json => "json",
            Format::Wgsl => "wgsl",
            Format::Hlsl => "hlsl",
            Format::Msl => "msl",
            Format::Rust => "rust",
        }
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
