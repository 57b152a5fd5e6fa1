//! Reading a table back from `specgen --format json` with serde.
//!
//! A renderer that loads its constants at run time (a material editor, a tool
//! that uploads them to a uniform buffer) reads the JSON rather than pasting
//! code. The closed sets (`method`, `cmf`, `dispersion`, `basis`) deserialise
//! straight into specgen's own types, by the names the command line takes.
//!
//! ```sh
//! specgen --format json -n 16 --method spectral > table.json
//! cargo run --example read_json -- table.json
//! ```
//!
//! It checks what it read (Σ K_n against the file's `sum`, white staying white,
//! and every number against the library's own table for the same settings) and
//! exits non-zero on a mismatch.

use serde::Deserialize;
use specgen::{
    Basis, Cmf, ColourSpace, Config, Diagonal, DispersionModel, Mat3, Method, MethodKind, Mode,
    ReferenceLine, Spectral, WavelengthRange,
};
use std::error::Error;

/// The part of the JSON a renderer needs: `config` and one frame's samples.
#[derive(Debug, Deserialize)]
struct TableFile {
    config: Settings,
    samples: Vec<Sample>,
    sum: [[f64; 3]; 3],
}

#[derive(Debug, Deserialize)]
struct Settings {
    samples: usize,
    method: MethodKind,
    dispersion: DispersionModel,
    cmf: Cmf,
    basis: Option<Basis>,
    mode: Option<Mode>,
    min_nm: Option<f64>,
    max_nm: Option<f64>,
    correct: bool,
    reference_line: Line,
    material: Option<String>,
    /// Absent for linear sRGB.
    colour_space: Option<Space>,
}

#[derive(Debug, Deserialize)]
struct Line {
    name: ReferenceLine,
}

#[derive(Debug, Deserialize)]
struct Space {
    name: String,
}

#[derive(Debug, Deserialize)]
struct Sample {
    wavelength_nm: f64,
    offset: f64,
    /// Row-major: `matrix[row][column]`.
    matrix: [[f64; 3]; 3],
}

fn main() -> Result<(), Box<dyn Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: read_json TABLE.json (specgen --format json output)")?;
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
    let file: TableFile = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
    let settings = &file.config;
    println!(
        "{path}: {} samples, {} method, {} observer, {} offsets",
        file.samples.len(),
        specgen::Choice::name(settings.method),
        specgen::Choice::name(settings.cmf),
        specgen::Choice::name(settings.dispersion),
    );

    let sum: Mat3 = file.samples.iter().map(|s| Mat3(s.matrix)).sum();
    let stated = Mat3(file.sum);
    if sum.max_abs_diff(&stated) > 1e-12 {
        return Err(format!("Σ K_n = {sum:?}, but the file's sum is {stated:?}").into());
    }
    // Σ K_n = I (to the published sRGB matrices' rounding): white stays white.
    if sum.max_abs_diff(&Mat3::IDENTITY) > 1e-6 {
        return Err(format!("Σ K_n = {sum:?} is not the identity").into());
    }

    // The same settings through the library give the same numbers.
    if settings.material.is_some() {
        return Err("this example rebuilds tables without a material".into());
    }
    let method = match settings.method {
        MethodKind::Spectral => Method::Spectral(Spectral {
            basis: Some(settings.basis.ok_or("a spectral table names its basis")?),
            frames: 1,
        }),
        MethodKind::Diagonal => Method::Diagonal(Diagonal {
            mode: settings.mode.ok_or("a diagonal table names its mode")?,
            range: match (settings.min_nm, settings.max_nm) {
                (Some(min_nm), Some(max_nm)) => WavelengthRange { min_nm, max_nm },
                _ => WavelengthRange::default(),
            },
            correct: settings.correct,
        }),
    };
    let colour_space = match &settings.colour_space {
        None => ColourSpace::Srgb,
        Some(space) => ColourSpace::NAMED
            .into_iter()
            .find(|s| s.name() == space.name)
            .ok_or_else(|| format!("this example reads named colour spaces, not {}", space.name))?,
    };
    let config = Config {
        samples: settings.samples,
        method,
        dispersion: settings.dispersion,
        cmf: Some(settings.cmf),
        reference_line: settings.reference_line.name,
        colour_space,
        ..Config::default()
    };
    let table = specgen::generate(&config)?;
    for (n, (read, made)) in file.samples.iter().zip(&table.samples).enumerate() {
        let matrix = Mat3(read.matrix).max_abs_diff(&made.matrix);
        let offset = (read.offset - made.offset).abs();
        let wavelength = (read.wavelength_nm - made.wavelength_nm).abs();
        if matrix > 1e-15 || offset > 1e-15 || wavelength > 1e-12 {
            return Err(format!(
                "sample {n} differs from the library's: K by {matrix:e}, offset by {offset:e}, \
                 wavelength by {wavelength:e} nm"
            )
            .into());
        }
    }
    if file.samples.len() != table.samples.len() {
        return Err(format!(
            "{} samples read, {} made",
            file.samples.len(),
            table.samples.len()
        )
        .into());
    }
    println!("read back: Σ K_n is the identity and every sample matches the library's");
    Ok(())
}
