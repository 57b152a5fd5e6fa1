//! Writes the dispersion constants as WGSL into OUT_DIR at build time, so the
//! shader always matches the specgen version in Cargo.lock and nobody pastes
//! generated code into the repository.

use specgen::emit::{EmitOptions, Format, emit_frames};
use std::path::Path;

/// Samples per pixel the renderer's refraction loop takes.
const SAMPLES: usize = 16;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let frames = specgen::generate_frames(&specgen::Config::spectral(SAMPLES))?;
    let options = EmitOptions {
        snippet: true,
        ..EmitOptions::default()
    };
    let wgsl = emit_frames(&frames, Format::Wgsl, options);
    let out_dir = std::env::var("OUT_DIR")?;
    std::fs::write(Path::new(&out_dir).join("dispersion.wgsl"), wgsl)?;
    println!("cargo::rerun-if-changed=build.rs");
    Ok(())
}
