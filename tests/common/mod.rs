//! What the integration tests that run the real binary share.

use assert_cmd::Command;

/// The binary under test.
pub(crate) fn specgen() -> Command {
    Command::cargo_bin("specgen").unwrap()
}

/// Run with `args`, expect a refusal whose single stderr line mentions `needle`.
pub(crate) fn refused(args: &[&str], needle: &str) {
    let out = specgen().args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    assert_eq!(
        stderr.lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
    assert!(
        stderr.contains(needle),
        "{args:?}: {stderr:?} lacks {needle:?}"
    );
}

/// Image files for `specgen compare`, written as each format stores them.
#[allow(dead_code)] // Not every test binary writes every format.
pub(crate) mod images {
    use std::path::Path;

    /// A PFM of `pixels` (row by row, top row first), little-endian.
    pub(crate) fn pfm(path: &Path, width: usize, pixels: &[[f32; 3]]) {
        let height = pixels.len() / width;
        let mut bytes = format!("PF\n{width} {height}\n-1.0\n").into_bytes();
        // PFM stores the bottom row first.
        for row in pixels.chunks(width).rev() {
            bytes.extend(row.iter().flatten().flat_map(|v| v.to_le_bytes()));
        }
        std::fs::write(path, bytes).unwrap();
    }

    /// An OpenEXR of f32 RGBA `pixels`, alpha 1 unless `alpha` is given.
    pub(crate) fn exr(path: &Path, width: usize, pixels: &[[f32; 3]], alpha: Option<&[f32]>) {
        let height = pixels.len() / width;
        exr::prelude::write_rgba_file(path, width, height, |x, y| {
            let [r, g, b] = pixels[y * width + x];
            (r, g, b, alpha.map_or(1.0, |a| a[y * width + x]))
        })
        .unwrap();
    }

    /// A PNG of `samples` (each sample's bits in the low end).
    pub(crate) fn png(
        path: &Path,
        (width, height): (u32, u32),
        colour: png::ColorType,
        depth: png::BitDepth,
        samples: &[u16],
    ) {
        let data: Vec<u8> = match depth {
            png::BitDepth::Sixteen => samples.iter().flat_map(|s| s.to_be_bytes()).collect(),
            _ => samples.iter().map(|&s| s as u8).collect(),
        };
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(colour);
        encoder.set_depth(depth);
        if colour == png::ColorType::Indexed {
            encoder.set_palette(vec![0, 0, 0, 255, 255, 255]);
        }
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(&data).unwrap();
        writer.finish().unwrap();
        std::fs::write(path, out).unwrap();
    }

    /// Width and height of a PNG file.
    pub(crate) fn png_size(path: &Path) -> (u32, u32) {
        let bytes = std::fs::read(path).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(&bytes[..]))
            .read_info()
            .unwrap();
        reader.info().size()
    }
}
