//! The reference tool's layout of one table, which GLSL and C++ share: a
//! constant per K_n listed column by column under its wavelength, the offsets
//! array and the average offset distance.

use super::common::{column_major_body, debug_comment, offsets_list, wavelength_label};
use super::number::fixed;
use super::options::EmitOptions;
use crate::table::Table;
use std::io::{self, Write};

/// How GLSL or C++ spells the reference layout.
pub(super) struct Spelling {
    /// A matrix constant's declaration up to its first number, given the
    /// sample index i, e.g. `const mat3 K{i} = mat3(`.
    pub matrix_open: fn(usize) -> String,
    /// What closes it, e.g. `)`.
    pub matrix_close: &'static str,
    /// The offsets' declaration up to the first offset, given N.
    pub offsets_open: fn(usize) -> String,
    /// What closes it.
    pub offsets_close: &'static str,
}

/// The reference layout of `table`, with the debug block first when asked for.
pub(super) fn write(
    out: &mut dyn Write,
    table: &Table,
    options: EmitOptions,
    spelling: &Spelling,
) -> io::Result<()> {
    if options.debug {
        out.write_all(debug_comment(table).as_bytes())?;
    }
    for s in &table.samples {
        write!(
            out,
            "{}\n{}\n{}; // {}\n",
            (spelling.matrix_open)(s.index),
            column_major_body(&s.matrix),
            spelling.matrix_close,
            wavelength_label(s.wavelength_nm)
        )?;
    }
    writeln!(
        out,
        "{}{}{};",
        (spelling.offsets_open)(table.samples.len()),
        offsets_list(table, ", "),
        spelling.offsets_close
    )?;
    writeln!(
        out,
        "// Average offset distance: {}",
        fixed(table.average_offset_distance)
    )
}
