//! A GLSL snippet for one glass, in a wide-gamut working space.
//!
//! A renderer whose lighting is in linear Display P3 and whose glass is
//! Schott N-SF11 (a dense flint) asks for that material and that space: the
//! offsets then follow the glass's own Sellmeier formula rather than a Cauchy
//! model, and the matrices act on P3 colours, not on sRGB ones.
//!
//! ```sh
//! cargo run --example glass_glsl > dispersion.glsl
//! ```
//!
//! It prints the snippet and checks it against the material and the space
//! (non-zero exit on a mismatch): each sample's IOR, as the shader computes it
//! from the material's n_D and Abbe number, is the glass's refractive index at
//! that wavelength, and white in P3 stays white.

use specgen::emit::{EmitOptions, Format, emit};
use specgen::{ColourSpace, Config, Material, Rgb};
use std::error::Error;

fn main() -> Result<(), Box<dyn Error>> {
    let glass = Material::find("n-sf11")?;
    let config = Config {
        material: Some(glass),
        colour_space: ColourSpace::DisplayP3,
        ..Config::spectral(8)
    };
    let table = specgen::generate(&config)?;
    let options = EmitOptions {
        snippet: true,
        ..EmitOptions::default()
    };
    let glsl = emit(&table, Format::Glsl, options);

    // The shader's ior_n = n_D + (n_D - 1) / V_D * offsets[n].
    let lines = config.reference_line.lines();
    let (n_d, abbe) = (glass.reference_index(&lines), glass.abbe(&lines));
    for sample in &table.samples {
        let shader = n_d + (n_d - 1.0) / abbe * sample.offset;
        let glass_n = glass.refractive_index(sample.wavelength_nm);
        if (shader - glass_n).abs() > 1e-12 {
            return Err(format!(
                "at {} nm the shader's IOR is {shader}, N-SF11's is {glass_n}",
                sample.wavelength_nm
            )
            .into());
        }
    }
    let white = table.combine(&vec![Rgb([1.0; 3]); table.samples.len()]);
    if white.0.iter().any(|c| (c - 1.0).abs() > 1e-12) {
        return Err(format!("P3 white became {white:?}").into());
    }
    for expected in ["Material: N-SF11", "display-p3", "float specgenIor("] {
        if !glsl.contains(expected) {
            return Err(format!("the snippet does not say {expected:?}").into());
        }
    }
    print!("{glsl}");
    Ok(())
}
