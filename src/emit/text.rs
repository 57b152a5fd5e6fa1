//! The reference tool's plain-text layout: each K_n by rows, then the offsets;
//! several frames as one such block each, under a line naming the frame.

use super::common::{offsets_list, wavelength_label};
use super::number::{fixed, fixed_signed, general};
use super::options::EmitOptions;
use crate::colour::matrix::Mat3;
use crate::table::Table;
use std::io::{self, Write};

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

pub(super) fn write(out: &mut dyn Write, frames: &[Table], options: EmitOptions) -> io::Result<()> {
    if let [table] = frames {
        return out.write_all(single(table, options).as_bytes());
    }
    for (f, table) in frames.iter().enumerate() {
        if f > 0 {
            out.write_all(b"\n")?;
        }
        write!(
            out,
            "Frame {f} of {}:\n{}",
            frames.len(),
            single(table, options)
        )?;
    }
    Ok(())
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
