//! The buffer form of the shader formats: for tables too large for a
//! compiler's constant arrays, the shader reads K and the offsets from a
//! buffer or a texture instead, filled from [`data`].
//!
//! Compilers limit constant arrays well below what specgen builds (up to
//! 1024 × 1024 matrices). Chromium's WebGPU (Tint, SPIR-V writer) refuses more
//! than 65 536 bytes in one constant (1365 `mat3x3<f32>`), Chromium's WebGL2
//! (ANGLE) more than 65 536 bytes of private data (1820 `mat3`); measured with
//! `tools/shader_limits.sh` and in Chromium 156 (docs/playground.md, "Limits of
//! the shader compilers"). Past those limits, [`Layout::Auto`] chooses
//! the buffer form.
//!
//! # The data
//!
//! Little-endian IEEE 754 f32, in 16-byte texels of four floats. With L = M·N
//! entries (frame f's sample n is entry i = f·N + n):
//! - texel 3i + c is column c of K_i: (K_i\[0\]\[c\], K_i\[1\]\[c\], K_i\[2\]\[c\], 0);
//! - from texel 3L (byte 48L) on, the L offsets, one float each, four to a texel;
//! - zeros after them, up to a whole number of rows of [`TEXELS_PER_ROW`] texels.
//!
//! The same bytes are a WGSL storage buffer of
//! `struct { K: array<mat3x3<f32>, L>, offsets: array<f32, L> }` (std430 in
//! GLSL: `mat3 K[L]; float offsets[L];`, each `mat3` three columns padded to 16
//! bytes), an HLSL `ByteAddressBuffer`, and an RGBA32F texture
//! [`TEXELS_PER_ROW`] texels wide, row after row.

use super::options::{EmitOptions, Format};
use crate::Choice;
use crate::choice::choice;
use crate::table::Frames;
use std::io::{self, Write};
use thiserror::Error;

/// The width of the data as a texture, in texels (WebGL2 guarantees 2048).
pub const TEXELS_PER_ROW: usize = 2048;

choice! {
    /// How the shader formats hold the table ([`EmitOptions::layout`]).
    #[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
    pub enum Layout {
        /// Constants up to the format's compiler limit, the buffer form past it
        /// (the command line's default).
        Auto = "auto",
        /// Constant arrays whatever the size (for a compiler known to take them);
        /// the library's default, so that [`super::emit`] writes constants
        /// unless asked otherwise.
        #[default]
        Constants = "constants",
        /// The buffer form, whose numbers are in [`data`].
        Buffer = "buffer",
    }
}

impl Layout {
    /// Whether a table of `matrices` (N × frames) entries is written in the
    /// buffer form in `format`.
    pub fn uses_buffer(self, format: Format, matrices: usize) -> Result<bool, LayoutError> {
        match self {
            Layout::Constants => Ok(false),
            Layout::Buffer if has_buffer_form(format) => Ok(true),
            Layout::Buffer => Err(LayoutError::NoBufferForm { format }),
            Layout::Auto => Ok(constant_limit(format).is_some_and(|l| matrices > l.matrices)),
        }
    }
}

/// Why a layout cannot be written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum LayoutError {
    /// The format has no buffer form.
    #[error("the {} format has no buffer form (glsl, wgsl and hlsl have one)", format.name())]
    NoBufferForm {
        /// The format asked for.
        format: Format,
    },
}

/// The largest table a format's constants are known to compile in, and the
/// compiler that sets it: past it [`Layout::Auto`] writes the buffer form.
/// The playground's renderers switch at the same sizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ConstantLimit {
    /// Matrices (N × frames) in one constant array.
    pub matrices: usize,
    /// Which compiler refuses more.
    pub compiler: &'static str,
}

/// [`ConstantLimit`] of `format`: 1365 matrices in wgsl (Tint), 1820 in glsl
/// (ANGLE); `None` where no compiler met was found to refuse the largest
/// table (C++, Rust, MSL, which is not measured here) or where there is no
/// shader (text, JSON).
pub fn constant_limit(format: Format) -> Option<ConstantLimit> {
    match format {
        // Measured in Chromium 156: 1365 compile, 1368 do not (65 536 bytes at
        // 48 per mat3x3<f32>).
        Format::Wgsl => Some(ConstantLimit {
            matrices: 1365,
            compiler: "Tint, Chromium's WebGPU",
        }),
        // Measured in Chromium 156: 1820 compile, 1824 do not (65 536 bytes at
        // 36 per mat3).
        Format::Glsl => Some(ConstantLimit {
            matrices: 1820,
            compiler: "ANGLE, Chromium's WebGL2",
        }),
        _ => None,
    }
}

/// Whether `format` has a buffer form.
pub(crate) fn has_buffer_form(format: Format) -> bool {
    matches!(format, Format::Glsl | Format::Wgsl | Format::Hlsl)
}

/// The number of 16-byte texels of the data of `entries` matrices, padding
/// included.
pub(crate) fn texels(entries: usize) -> usize {
    let used = 3 * entries + entries.div_ceil(4);
    used.div_ceil(TEXELS_PER_ROW) * TEXELS_PER_ROW
}

/// The table's numbers in the layout of the [module docs](self), as f32.
pub fn data(frames: &Frames) -> Vec<u8> {
    let entries = frames.len() * frames.samples_per_frame();
    let mut floats = vec![0.0f32; 4 * texels(entries)];
    for (i, (_, _, s)) in super::common::entries(frames).enumerate() {
        for c in 0..3 {
            let column = s.matrix.column(c);
            for r in 0..3 {
                floats[4 * (3 * i + c) + r] = column[r] as f32;
            }
        }
        floats[12 * entries + i] = s.offset as f32;
    }
    floats.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// The buffer form of `frames` in `format`: the opening comment, the counts,
/// the declaration of the buffer or texture and the functions that read entry
/// i of K and of the offsets (`specgen_k(i)`, `specgen_offset(i)`; `specgenK`,
/// `specgenOffset` in GLSL and HLSL), then with [`EmitOptions::snippet`] the
/// helpers of the constant form, with the same signatures. This is
/// [`super::write_frames`] with [`Layout::Buffer`].
///
/// Fails with [`io::ErrorKind::InvalidInput`] when `format` has no buffer form
/// (glsl, wgsl and hlsl have one), with [`io::ErrorKind::InvalidData`] when a table holds
/// a number that is not finite as an f32 (both before writing anything), and
/// with `out`'s errors.
pub fn write_buffer_frames(
    frames: &Frames,
    format: Format,
    options: EmitOptions,
    out: &mut dyn Write,
) -> io::Result<()> {
    let options = EmitOptions {
        layout: Layout::Buffer,
        ..options
    };
    super::write_frames(frames, format, options, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_fills_whole_rows_and_holds_every_entry() {
        assert_eq!(texels(1), TEXELS_PER_ROW);
        // 3 · 682 + 171 = 2217 texels: two rows.
        assert_eq!(texels(682), 2 * TEXELS_PER_ROW);
        assert_eq!(texels(16384), 26 * TEXELS_PER_ROW);
    }

    #[test]
    fn auto_switches_past_the_limit_only_where_one_is_known() {
        let limit = constant_limit(Format::Wgsl).unwrap().matrices;
        assert_eq!(Layout::Auto.uses_buffer(Format::Wgsl, limit), Ok(false));
        assert_eq!(Layout::Auto.uses_buffer(Format::Wgsl, limit + 1), Ok(true));
        assert_eq!(Layout::Auto.uses_buffer(Format::Glsl, 1821), Ok(true));
        assert_eq!(Layout::Auto.uses_buffer(Format::Hlsl, 1 << 20), Ok(false));
        assert_eq!(
            Layout::Constants.uses_buffer(Format::Wgsl, 1 << 20),
            Ok(false)
        );
        assert_eq!(Layout::Buffer.uses_buffer(Format::Hlsl, 4), Ok(true));
        assert_eq!(
            Layout::Buffer.uses_buffer(Format::Cpp, 4),
            Err(LayoutError::NoBufferForm {
                format: Format::Cpp
            })
        );
    }

    fn two_frames_of_three() -> Frames {
        let config = crate::Config {
            method: crate::Method::Spectral(crate::Spectral {
                frames: 2,
                ..crate::Spectral::default()
            }),
            ..crate::Config::spectral(3)
        };
        crate::generate_frames(&config).unwrap()
    }

    fn written(frames: &Frames, format: Format, snippet: bool) -> io::Result<String> {
        let mut out = Vec::new();
        let options = EmitOptions {
            snippet,
            ..EmitOptions::default()
        };
        write_buffer_frames(frames, format, options, &mut out)?;
        Ok(String::from_utf8(out).unwrap())
    }

    #[test]
    fn the_data_holds_each_matrix_by_columns_then_the_offsets() {
        let frames = two_frames_of_three();
        let bytes = data(&frames);
        assert_eq!(bytes.len(), 16 * TEXELS_PER_ROW);
        let floats: Vec<f32> = bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        let tables = frames.clone().into_tables();
        for (f, table) in tables.iter().enumerate() {
            for (n, sample) in table.samples.iter().enumerate() {
                let i = 3 * f + n;
                for c in 0..3 {
                    let texel = &floats[4 * (3 * i + c)..4 * (3 * i + c) + 4];
                    for r in 0..3 {
                        assert_eq!(texel[r], sample.matrix.0[r][c] as f32, "K_{i}[{r}][{c}]");
                    }
                    assert_eq!(texel[3], 0.0);
                }
                // The offsets start at texel 3L = 18, byte 48L.
                assert_eq!(floats[4 * 18 + i], sample.offset as f32, "offset {i}");
            }
        }
        assert_ne!(floats[4 * 18 + 5], 0.0);
        assert!(floats[4 * 18 + 6..].iter().all(|&v| v == 0.0));
    }

    #[test]
    fn each_language_declares_the_counts_and_reads_the_data() {
        let frames = two_frames_of_three();
        let wgsl = written(&frames, Format::Wgsl, false).unwrap();
        assert!(wgsl.contains("// Buffer form: the numbers are in the table's data"));
        for line in [
            "const SPECGEN_FRAMES: u32 = 2;",
            "const SPECGEN_SAMPLES: u32 = 3;",
            "const SPECGEN_ENTRIES: u32 = 6;",
            "storage buffer of at least 52 * 6 bytes",
            "K: array<mat3x3<f32>, 6>,",
        ] {
            assert!(wgsl.contains(line), "{line}");
        }
        // Without the snippet, the readers close the output.
        assert!(
            wgsl.trim_end()
                .ends_with("return specgen_table.offsets[i];\n}")
        );
        let wgsl = written(&frames, Format::Wgsl, true).unwrap();
        assert!(wgsl.contains("specgen_offset((frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n)"));
        assert!(wgsl.contains("c += specgen_k(first + n) * seen[n];"));
        let glsl = written(&frames, Format::Glsl, true).unwrap();
        for line in [
            "const int SPECGEN_ENTRIES = 6;",
            "const int SPECGEN_TEXELS_PER_ROW = 2048;",
            "float specgenIor(float baseIor, float abbe, highp int frame, highp int n)",
            "specgenOffset((frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n)",
            "c += specgenK(first + n) * s[n];",
        ] {
            assert!(glsl.contains(line), "{line}");
        }
        let hlsl = written(&frames, Format::Hlsl, true).unwrap();
        for line in [
            "static const int SPECGEN_ENTRIES = 6;",
            "specgenOffset((frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n)",
            "c += mul(specgenK(first + n), s[n]);",
        ] {
            assert!(hlsl.contains(line), "{line}");
        }
    }

    #[test]
    fn a_format_without_a_buffer_form_or_a_table_past_f32_writes_nothing() {
        let frames = two_frames_of_three();
        let mut out = Vec::new();
        let e = write_buffer_frames(&frames, Format::Cpp, EmitOptions::default(), &mut out);
        let e = e.unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert!(
            e.to_string().contains("cpp format has no buffer form"),
            "{e}"
        );
        let mut tables = frames.into_tables();
        tables[1].samples[2].offset = f64::NAN;
        let broken = Frames::new(tables).unwrap();
        let e = write_buffer_frames(&broken, Format::Wgsl, EmitOptions::default(), &mut out);
        assert_eq!(e.unwrap_err().kind(), io::ErrorKind::InvalidData);
        assert!(out.is_empty());
    }
}
