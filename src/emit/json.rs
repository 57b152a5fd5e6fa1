//! JSON: the whole table, full double precision, schema documented in docs/shaders.md.
//! Several frames share the configuration and list their numbers under `frames`.

use crate::Choice;
use crate::config::Config;
use crate::interleave::Interleave;
use crate::methods::Method;
use crate::table::Table;
use serde::Serialize;
use std::io::{self, Write};

/// The configuration as JSON reports it: every effective setting, `null` where
/// a setting does not apply (the range outside gaussian and linear, the mode
/// and range for the spectral method, the model when a material is given).
#[derive(Serialize)]
struct ConfigOut<'a> {
    samples: usize,
    method: &'a str,
    mode: Option<&'a str>,
    min_nm: Option<f64>,
    max_nm: Option<f64>,
    dispersion: Option<&'a str>,
    material: Option<MaterialOut<'a>>,
    cmf: &'a str,
    basis: Option<&'a str>,
    correct: bool,
    reference_line: ReferenceOut<'a>,
    frames: usize,
    /// Absent for sRGB (every output before working spaces existed was sRGB).
    #[serde(skip_serializing_if = "Option::is_none")]
    colour_space: Option<crate::colour::working_space::ColourSpace>,
}

/// The material the offsets come from, with what the shader needs of it.
#[derive(Serialize)]
struct MaterialOut<'a> {
    name: &'a str,
    /// n at the reference line.
    reference_index: f64,
    /// Abbe number at the reference lines.
    abbe: f64,
    /// glTF KHR_materials_dispersion's `dispersion` = 20 / V_d (helium d,
    /// whatever the reference line).
    gltf_dispersion: f64,
    source: &'a str,
}

#[derive(Serialize)]
struct ReferenceOut<'a> {
    name: &'a str,
    reference_nm: f64,
    f_nm: f64,
    c_nm: f64,
}

/// What each table holds besides the configuration.
#[derive(Serialize)]
struct NumbersOut<'a> {
    samples: &'a [crate::table::Sample],
    sum: crate::colour::matrix::Mat3,
    xyz_weight_sum: [f64; 3],
    average_offset_distance: f64,
}

impl<'a> NumbersOut<'a> {
    fn of(table: &'a Table) -> Self {
        NumbersOut {
            samples: &table.samples,
            sum: table.sum,
            xyz_weight_sum: table.xyz_weight_sum,
            average_offset_distance: table.average_offset_distance,
        }
    }
}

#[derive(Serialize)]
struct TableOut<'a> {
    config: ConfigOut<'a>,
    #[serde(flatten)]
    numbers: NumbersOut<'a>,
}

#[derive(Serialize)]
struct FrameOut<'a> {
    frame: usize,
    #[serde(flatten)]
    numbers: NumbersOut<'a>,
}

#[derive(Serialize)]
struct SequenceOut<'a> {
    config: ConfigOut<'a>,
    /// Which set each pixel shows: `(frame + offsets[(y mod height) · width +
    /// x mod width]) mod M`.
    interleave: Interleave,
    frames: Vec<FrameOut<'a>>,
}

/// Every command writes a configuration in this one shape (the main command's
/// JSON, `eval --format json`); fields are only ever added.
impl Serialize for Config {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        config_out(self).serialize(serializer)
    }
}

fn config_out(c: &Config) -> ConfigOut<'_> {
    let (mode, range, basis) = match &c.method {
        Method::Diagonal(d) => (
            Some(d.mode.name()),
            d.mode.uses_range().then_some(d.range),
            None,
        ),
        Method::Spectral(_) => (None, None, c.basis().map(|b| b.name())),
    };
    let lines = c.reference_line.lines();
    let material = c.material;
    ConfigOut {
        samples: c.samples,
        method: c.method.name(),
        mode,
        min_nm: range.map(|r| r.min_nm),
        max_nm: range.map(|r| r.max_nm),
        dispersion: material.is_none().then(|| c.dispersion.name()),
        material: material.map(|m| MaterialOut {
            name: m.name,
            reference_index: m.reference_index(&lines),
            abbe: m.abbe(&lines),
            gltf_dispersion: m.gltf_dispersion(),
            source: m.source,
        }),
        cmf: c.cmf().name(),
        basis,
        correct: c.method.corrected(),
        frames: c.method.frames(),
        colour_space: (!c.colour_space.is_srgb()).then_some(c.colour_space),
        reference_line: ReferenceOut {
            name: c.reference_line.name(),
            reference_nm: lines.reference,
            f_nm: lines.f,
            c_nm: lines.c,
        },
    }
}

pub(super) fn write(out: &mut dyn Write, frames: &[Table]) -> io::Result<()> {
    let config = config_out(&frames[0].config);
    match frames {
        [table] => serde_json::to_writer_pretty(
            &mut *out,
            &TableOut {
                config,
                numbers: NumbersOut::of(table),
            },
        ),
        _ => serde_json::to_writer_pretty(
            &mut *out,
            &SequenceOut {
                config,
                interleave: Interleave::for_sets(frames.len()),
                frames: frames
                    .iter()
                    .enumerate()
                    .map(|(frame, table)| FrameOut {
                        frame,
                        numbers: NumbersOut::of(table),
                    })
                    .collect(),
            },
        ),
    }?;
    out.write_all(b"\n")
}
