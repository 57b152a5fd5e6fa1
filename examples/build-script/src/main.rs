//! A renderer's shader with the constants its build script wrote: the
//! generated module is included as text and the renderer's own code appended,
//! as it would be handed to wgpu's `create_shader_module`.
//!
//! ```sh
//! cargo run -p specgen-build-script-example
//! ```
//!
//! Here the program parses and validates the whole shader with naga (wgpu's
//! shader translator) and checks the constants' shape, exiting non-zero if
//! either fails.

use std::error::Error;

/// What the build script wrote.
const DISPERSION: &str = include_str!(concat!(env!("OUT_DIR"), "/dispersion.wgsl"));

/// The renderer's refraction pass, reduced to its use of the constants: one
/// background fetch per sample, each through the ray refracted with ior_n.
const REFRACTION: &str = r#"
@group(0) @binding(0) var background: texture_2d<f32>;
@group(0) @binding(1) var linear_sampler: sampler;

@fragment
fn refract_glass(@location(0) uv: vec2<f32>, @location(1) normal: vec3<f32>) -> @location(0) vec4<f32> {
    var s: array<vec3<f32>, 16>;
    for (var n = 0u; n < 16u; n++) {
        let ior = specgen_ior(1.5168, 64.17, n);
        let bent = refract(vec3<f32>(0.0, 0.0, -1.0), normalize(normal), 1.0 / ior);
        s[n] = textureSample(background, linear_sampler, uv + bent.xy * 0.05).rgb;
    }
    return vec4<f32>(specgen_combine(s), 1.0);
}
"#;

fn main() -> Result<(), Box<dyn Error>> {
    let source = format!("{DISPERSION}\n{REFRACTION}");
    let module = naga::front::wgsl::parse_str(&source)
        .map_err(|e| format!("the shader does not parse: {}", e.emit_to_string(&source)))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| format!("the shader does not validate: {e:?}"))?;

    let length = |name: &str| {
        let constant = module
            .constants
            .iter()
            .find(|(_, c)| c.name.as_deref() == Some(name))?;
        match module.types[constant.1.ty].inner {
            naga::TypeInner::Array {
                size: naga::ArraySize::Constant(n),
                ..
            } => Some(n.get()),
            _ => None,
        }
    };
    if length("K") != Some(16) || length("offsets") != Some(16) {
        return Err(format!(
            "expected 16 matrices and offsets, found {:?} and {:?}",
            length("K"),
            length("offsets")
        )
        .into());
    }
    println!(
        "the build script's WGSL ({} lines) and the refraction pass parse and validate: \
         16 matrices K and 16 offsets",
        DISPERSION.lines().count()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    /// `cargo test` at the root runs the example (it is a default member), so
    /// its naga build is the one the root's shader tests already made.
    #[test]
    fn the_build_scripts_wgsl_parses_and_validates() {
        if let Err(e) = super::main() {
            panic!("{e}");
        }
    }
}
