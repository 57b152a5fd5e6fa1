//! Writers every format shares: notes on the space and the material, the debug
//! block, the flattened entries of a sequence, labels and lists.

use crate::Choice;
use crate::table::Table;
use std::fmt::{self, Write};

/// The working space the matrices act on, one line; `None` for sRGB.
pub(super) fn space_note(config: &crate::config::Config) -> Option<String> {
    let space = config.colour_space;
    (!space.is_srgb()).then(|| format!("K_n act on linear RGB of {}", space.describe()))
}

/// What the shader needs of the material the offsets come from, one line:
/// its name, n at the reference line, Abbe number and glTF `dispersion`
/// (always 20/V_d, helium d, as `KHR_materials_dispersion` defines it).
pub(super) fn material_note(config: &crate::config::Config) -> Option<String> {
    let material = config.material?;
    let lines = config.reference_line.lines();
    let (n, v) = (material.reference_index(&lines), material.abbe(&lines));
    let line = config.reference_line.name();
    Some(format!(
        "Material: {} (n_{line} = {n:.5}, V_{line} = {v:.2}, glTF dispersion = 20/V_d = {:.4}): ior_n = {n:.5} + {:.6} * offsets[n]",
        material.name,
        material.gltf_dispersion(),
        (n - 1.0) / v
    ))
}

/// The notes on the material and the working space, as the reference
/// layouts (text, GLSL, C++) end with them so that their usual lines keep
/// their places.
pub(super) fn closing_notes(config: &crate::config::Config) -> impl Iterator<Item = String> {
    [material_note(config), space_note(config)]
        .into_iter()
        .flatten()
}

/// The `// Debug Info` block shared by the code formats, written as comments so the
/// output still compiles.
pub(super) fn debug_comment(table: &Table) -> String {
    use super::number::{fixed_signed, general};
    let s = table.xyz_weight_sum;
    let mut out = format!(
        "// Debug Info:\n// Sum Wn: {}, {}, {}\n// Sum Kn (rows):\n",
        general(s[0]),
        general(s[1]),
        general(s[2])
    );
    for row in &table.sum.0 {
        let cells: Vec<String> = row.iter().map(|&v| fixed_signed(v)).collect();
        out.push_str(&format!("// {}\n", cells.join(" ")));
    }
    out
}

/// [`debug_comment`] of a single table, or of each frame under a line naming it.
pub(super) fn write_debug_comments(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    if let [table] = frames {
        return out.write_str(&debug_comment(table));
    }
    for (f, table) in frames.iter().enumerate() {
        write!(
            out,
            "// Frame {f} of {}:\n{}",
            frames.len(),
            debug_comment(table)
        )?;
    }
    Ok(())
}

/// Every sample of a sequence in the order of the flattened arrays, as
/// (entry, frame, sample): entry f·N + n is frame f's sample n.
pub(super) fn entries(
    frames: &[Table],
) -> impl Iterator<Item = (usize, usize, &crate::table::Sample)> {
    let n = frames[0].samples.len();
    frames.iter().enumerate().flat_map(move |(f, table)| {
        table
            .samples
            .iter()
            .enumerate()
            .map(move |(i, s)| (f * n + i, f, s))
    })
}

/// The wavelength label of a sample, e.g. `486.1nm`.
pub(super) fn wavelength_label(lambda_nm: f64) -> String {
    format!("{lambda_nm:.1}nm")
}

/// The matrices listed column by column (GLSL's constructor order), with the
/// layout shared by the GLSL and C++ emitters.
pub(super) fn column_major_body(m: &crate::colour::matrix::Mat3) -> String {
    use super::number::fixed_signed;
    let cols: Vec<String> = (0..3)
        .map(|c| {
            let col = m.column(c);
            format!(
                "    {}, {}, {}",
                fixed_signed(col[0]),
                fixed_signed(col[1]),
                fixed_signed(col[2])
            )
        })
        .collect();
    cols.join(",\n")
}

/// Offsets joined as the reference tool prints them (fixed, 8 decimals).
pub(super) fn offsets_list(table: &Table, separator: &str) -> String {
    table
        .samples
        .iter()
        .map(|s| super::number::fixed(s.offset))
        .collect::<Vec<_>>()
        .join(separator)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Config, Method, Spectral};

    /// The three rows of Σ K_n a debug block prints.
    fn sum_rows(block: &str) -> Vec<[f64; 3]> {
        block
            .lines()
            .skip_while(|l| *l != "// Sum Kn (rows):")
            .skip(1)
            .take(3)
            .map(|l| {
                let v: Vec<f64> = l[3..]
                    .split_whitespace()
                    .map(|x| x.parse().unwrap())
                    .collect();
                [v[0], v[1], v[2]]
            })
            .collect()
    }

    #[test]
    fn the_debug_block_prints_the_weight_sums_and_the_sum_of_the_matrices() {
        // The reference tool's default table: unit weight sums, Σ K_n = I.
        let table = crate::generate(&Config::default()).unwrap();
        let block = debug_comment(&table);
        assert!(
            block.starts_with("// Debug Info:\n// Sum Wn: 1, 1, 1\n// Sum Kn (rows):\n"),
            "{block}"
        );
        assert_eq!(block.lines().count(), 6, "{block}");
        let rows = sum_rows(&block);
        for (r, row) in rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                let identity = if r == c { 1.0 } else { 0.0 };
                assert!((v - identity).abs() < 1e-6, "{block}");
            }
        }
    }

    #[test]
    fn a_sequence_has_a_debug_block_per_frame() {
        let config = Config {
            method: Method::Spectral(Spectral {
                frames: 3,
                ..Spectral::default()
            }),
            ..Config::default()
        };
        let frames = crate::generate_frames(&config).unwrap().into_tables();
        let mut text = String::new();
        write_debug_comments(&mut text, &frames).unwrap();
        let mut want = String::new();
        for (f, table) in frames.iter().enumerate() {
            want.push_str(&format!("// Frame {f} of 3:\n{}", debug_comment(table)));
        }
        assert_eq!(text, want);
        // Each frame's matrices sum to I on their own.
        for block in text.split("// Frame ").skip(1) {
            for (r, row) in sum_rows(block).iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    let identity = if r == c { 1.0 } else { 0.0 };
                    assert!((v - identity).abs() < 1e-6, "{block}");
                }
            }
        }
    }
}
