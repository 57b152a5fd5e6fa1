//! The reference tool's plain-text layout: each K_n by rows, then the offsets;
//! several frames as one such block each, under a line naming the frame.

use super::number::{fixed, fixed_signed, general};
use super::{EmitOptions, offsets_list, wavelength_label};
use crate::colour::matrix::Mat3;
use crate::table::Table;

fn matrix_rows(out: &mut String, m: &Mat3) {
    for row in &m.0 {
        out.push_str(&format!(
            "{} {} {}\n",
            fixed_signed(row[0]),
            fixed_signed(row[1]),
            fixed_signed(row[2])
        ));
    }
}

pub(super) fn emit(frames: &[Table], options: EmitOptions) -> String {
    if let [table] = frames {
        return single(table, options);
    }
    let blocks: Vec<String> = frames
        .iter()
        .enumerate()
        .map(|(f, table)| format!("Frame {f} of {}:\n{}", frames.len(), single(table, options)))
        .collect();
    blocks.join("\n")
}

fn single(table: &Table, options: EmitOptions) -> String {
    let mut out = String::new();
    if options.debug {
        let s = table.xyz_weight_sum;
        out.push_str("// Debug Info:\n");
        out.push_str(&format!(
            "// Sum Wn: {}, {}, {}\n",
            general(s[0]),
            general(s[1]),
            general(s[2])
        ));
        out.push_str("Sum Kn:\n");
        matrix_rows(&mut out, &table.sum);
    }
    for s in &table.samples {
        out.push_str(&format!(
            "K{} ({}):\n",
            s.index,
            wavelength_label(s.wavelength_nm)
        ));
        matrix_rows(&mut out, &s.matrix);
    }
    out.push_str(&format!("Offsets: {} \n", offsets_list(table, " ")));
    out.push_str(&format!(
        "Average offset distance: {}\n",
        fixed(table.average_offset_distance)
    ));
    out
}
