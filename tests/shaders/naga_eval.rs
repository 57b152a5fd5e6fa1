//! naga as a checker: parse and validate WGSL and GLSL, and read back the
//! module-scope constants it evaluates.

pub(crate) fn validate(module: &naga::Module, what: &str) -> naga::valid::ModuleInfo {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(module)
    .unwrap_or_else(|e| panic!("{what} does not validate: {e:?}"))
}

pub(crate) fn parse_wgsl(source: &str) -> naga::Module {
    naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{}\n{source}", e.emit_to_string(source)))
}

pub(crate) fn parse_glsl(source: &str) -> naga::Module {
    naga::front::glsl::Frontend::default()
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
            source,
        )
        .unwrap_or_else(|e| panic!("{}\n{source}", e.emit_to_string(source)))
}

/// A module-scope constant, fully evaluated, as a flat list of scalars in the
/// order naga stores them (matrices by columns).
pub(crate) fn constant_values(module: &naga::Module, name: &str) -> Vec<f64> {
    let (_, constant) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no constant {name}"));
    let mut out = Vec::new();
    flatten(module, constant.init, &mut out);
    out
}

pub(crate) fn flatten(
    module: &naga::Module,
    handle: naga::Handle<naga::Expression>,
    out: &mut Vec<f64>,
) {
    use naga::{Expression, Literal};
    match &module.global_expressions[handle] {
        Expression::Literal(Literal::F32(v)) => out.push(f64::from(*v)),
        Expression::Literal(Literal::F64(v) | Literal::AbstractFloat(v)) => out.push(*v),
        Expression::Compose { components, .. } => {
            for &c in components {
                flatten(module, c, out);
            }
        }
        Expression::Splat { size, value } => {
            for _ in 0..*size as usize {
                flatten(module, *value, out);
            }
        }
        Expression::Constant(c) => flatten(module, module.constants[*c].init, out),
        Expression::ZeroValue(ty) => {
            let count = match module.types[*ty].inner {
                naga::TypeInner::Scalar(_) => 1,
                naga::TypeInner::Vector { size, .. } => size as usize,
                naga::TypeInner::Matrix { columns, rows, .. } => columns as usize * rows as usize,
                ref other => panic!("zero value of {other:?}"),
            };
            out.extend(std::iter::repeat_n(0.0, count));
        }
        other => panic!("not evaluated: {other:?}"),
    }
}
