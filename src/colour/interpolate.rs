//! Linear interpolation in published tables.

/// Linear interpolation between the rows of a table whose first column is an
/// ascending wavelength; `None` outside the table (and for NaN). At a node the
/// row comes back exactly, so tests can compare with the published digits.
pub(crate) fn interpolate_row<const W: usize>(table: &[[f64; W]], lambda: f64) -> Option<[f64; W]> {
    let (first, last) = (table.first()?, table.last()?);
    if !(first[0]..=last[0]).contains(&lambda) {
        return None;
    }
    // First row whose wavelength is not below lambda.
    let hi = table.partition_point(|row| row[0] < lambda);
    if hi == 0 {
        return Some(*first);
    }
    let (p1, p2) = (table[hi - 1], table[hi]);
    let t = (lambda - p1[0]) / (p2[0] - p1[0]);
    Some(std::array::from_fn(|k| p1[k] * (1.0 - t) + p2[k] * t))
}
