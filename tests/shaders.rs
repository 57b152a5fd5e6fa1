//! The shader formats, checked by real compilers: naga parses and validates the
//! WGSL and GLSL, glslangValidator compiles the HLSL and GLSL to SPIR-V, rustc
//! and a C++ compiler build the Rust and C++, and the MSL is checked against
//! naga's own translation. Each language's combination is evaluated on known
//! inputs and compared with `Table::combine`, which pins down the orientation
//! of the matrices.

use specgen::emit::{EmitOptions, Format, emit, emit_frames};
use specgen::table::Table;
use specgen::{Cmf, Config, DispersionModel, Frames, Method, Mode, ReferenceLine};
use std::path::{Path, PathBuf};
use std::process::Command;

// ---------------------------------------------------------------- tables

fn table(config: Config) -> Table {
    specgen::generate(&config).expect("a valid configuration")
}

fn sized(samples: usize, mode: Mode) -> Table {
    table(Config {
        samples,
        mode,
        ..Config::default()
    })
}

/// Configurations covering N from 3 to 32, both methods, every mode, both
/// offset models and both observers.
fn configs() -> Vec<Config> {
    let mut out = vec![
        Config::default(),
        Config {
            samples: 3,
            ..Config::default()
        },
        Config {
            reference_line: ReferenceLine::HeliumD,
            correct: false,
            ..Config::default()
        },
    ];
    for samples in 3..=32 {
        for (i, mode) in [Mode::Gaussian, Mode::Linear].into_iter().enumerate() {
            let odd = (samples + i) % 2 == 1;
            out.push(Config {
                samples,
                mode,
                dispersion: if odd {
                    DispersionModel::Linear
                } else {
                    DispersionModel::Cauchy
                },
                cmf: if samples % 3 == 0 {
                    Cmf::Cie1931Table5nm
                } else {
                    Cmf::Wyman
                },
                ..Config::default()
            });
        }
        out.push(Config {
            samples,
            mode: Mode::Gaussian,
            method: Method::Spectral,
            ..Config::default()
        });
    }
    out
}

/// The tables the compiled probes run on: small, the default, and large.
fn probe_tables() -> Vec<Table> {
    vec![
        sized(3, Mode::Fraunhofer),
        sized(4, Mode::Fraunhofer),
        sized(8, Mode::Gaussian),
        sized(17, Mode::Linear),
        table(Config {
            samples: 6,
            mode: Mode::Gaussian,
            method: Method::Spectral,
            ..Config::default()
        }),
    ]
}

fn code(table: &Table, format: Format, snippet: bool) -> String {
    emit(
        table,
        format,
        EmitOptions {
            snippet,
            ..EmitOptions::default()
        },
    )
}

// ---------------------------------------------------------------- probes

/// The colours a probe shader "fetched" for each sample: positive, different per
/// sample and per channel, so a transposed matrix or a shifted index changes the
/// result.
fn probe_inputs(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let t = i as f64;
            // Exactly representable in f32, so shader and library start equal.
            let q = |x: f64| ((x.fract() * 1024.0).round() / 1024.0).max(1.0 / 64.0);
            [q(0.3 + 0.37 * t), q(0.6 + 0.21 * t), q(0.9 + 0.53 * t)]
        })
        .collect()
}

/// What every probe computes: the clamped combination, then
/// `ior(1.5, V = 40, n = 1) + iorGltf(1.6, dispersion = 0.5, n = N - 1)`.
fn probe_expected(table: &Table) -> [f64; 4] {
    let n = table.samples.len();
    let c = table.combine(&probe_inputs(n));
    let o = table.offsets();
    let ior = 1.5 + (0.5 / 40.0) * o[1] + 1.6 + 0.6 * (0.5 / 20.0) * o[n - 1];
    [c[0].max(0.0), c[1].max(0.0), c[2].max(0.0), ior]
}

fn assert_probe(language: &str, table: &Table, got: &[f64]) {
    let want = probe_expected(table);
    assert_eq!(got.len(), 4, "{language}: {got:?}");
    for k in 0..4 {
        // f32 arithmetic over up to 17 samples.
        let tolerance = 1e-6 * want[k].abs().max(1.0);
        assert!(
            (got[k] - want[k]).abs() <= tolerance,
            "{language}, N = {}: component {k} is {} where the library gives {} (all: {got:?} vs {want:?})",
            table.samples.len(),
            got[k],
            want[k]
        );
    }
    assert!(
        want[..3].iter().any(|&v| v > 0.05),
        "probe inputs exercise the matrices"
    );
}

fn vec3_list(inputs: &[[f64; 3]], constructor: &str, suffix: &str) -> String {
    inputs
        .iter()
        .map(|s| {
            format!(
                "{constructor}({:?}{suffix}, {:?}{suffix}, {:?}{suffix})",
                s[0], s[1], s[2]
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

// ---------------------------------------------------------------- tools

thread_local! {
    // One directory per test thread, removed when the test ends.
    static SCRATCH: tempfile::TempDir = tempfile::Builder::new()
        .prefix("specgen-shaders-")
        .tempdir()
        .unwrap();
}

fn scratch(name: &str) -> PathBuf {
    SCRATCH.with(|dir| dir.path().join(name))
}

/// Whether an external tool is there. Missing tools fail the test on CI (which
/// installs them) and are skipped, with a note, elsewhere.
fn have(tool: &str, install_hint: &str) -> bool {
    let found = Command::new(tool).arg("--version").output().is_ok();
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "{tool} is missing; CI must install it ({install_hint})"
        );
        eprintln!("note: {tool} not found, skipping this check (install: {install_hint})");
    }
    found
}

fn have_glslang() -> bool {
    let hint = "apt-get install glslang-tools";
    have("glslangValidator", hint) && have("spirv-opt", hint) && have("spirv-dis", hint)
}

fn run(command: &mut Command, what: &str) -> String {
    let out = command.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        out.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Compile `source` with rustc (warnings are errors) into scratch file `name`, run
/// it and return what it printed.
fn run_rust_program(rustc: &str, name: &str, source: &str) -> String {
    let path = scratch(&format!("{name}.rs"));
    std::fs::write(&path, source).unwrap();
    let exe = scratch(name);
    run(
        Command::new(rustc)
            .args(["--edition", "2021", "-D", "warnings", "-o"])
            .arg(&exe)
            .arg(&path),
        &format!("rustc on\n{source}"),
    );
    run(&mut Command::new(&exe), "the compiled Rust probe")
}

/// Compile `code` with rustc as a library crate, warnings being errors.
fn check_rust_library(rustc: &str, name: &str, code: &str) {
    let lib = scratch(&format!("{name}.rs"));
    std::fs::write(&lib, code).unwrap();
    run(
        Command::new(rustc)
            .args([
                "--edition",
                "2021",
                "--crate-type",
                "lib",
                "-D",
                "warnings",
                "--out-dir",
            ])
            .arg(lib.parent().unwrap())
            .arg(&lib),
        "rustc on the constants",
    );
}

/// Compile a fragment shader with glslangValidator, `extra` naming the language.
fn glslang(source: &str, file: &str, extra: &[&str]) -> PathBuf {
    let path = scratch(file);
    std::fs::write(&path, source).unwrap();
    let spv = path.with_extension("spv");
    run(
        Command::new("glslangValidator")
            .args(extra)
            .args(["-S", "frag", "-V", "-o"])
            .arg(&spv)
            .arg(&path),
        &format!("glslangValidator on {file}:\n{source}"),
    );
    spv
}

/// Optimise a SPIR-V fragment shader until its output is (nearly) constant and
/// read the value it stores: the shader's arithmetic done by the compiler. What
/// spirv-opt leaves unfolded (a fused multiply-add, a last addition) is a
/// straight line of scalar operations, evaluated here.
fn folded_output(spv: &Path) -> Vec<f64> {
    let opt = spv.with_extension("opt.spv");
    run(
        Command::new("spirv-opt")
            .arg("-O")
            .arg(spv)
            .arg("-o")
            .arg(&opt),
        "spirv-opt",
    );
    let text = run(Command::new("spirv-dis").arg(&opt), "spirv-dis");
    let mut values: std::collections::HashMap<String, Vec<f64>> = Default::default();
    let mut stored = None;
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let get = |id: &str, values: &std::collections::HashMap<String, Vec<f64>>| {
            values
                .get(id)
                .cloned()
                .unwrap_or_else(|| panic!("{id} is not known to be constant:\n{text}"))
        };
        let binary = |a: &str, b: &str, f: fn(f64, f64) -> f64, values: &_| {
            let (a, b) = (get(a, values), get(b, values));
            a.iter()
                .zip(&b)
                .map(|(x, y)| f(*x, *y))
                .collect::<Vec<f64>>()
        };
        let value = match words.as_slice() {
            [_, "=", "OpConstant", ty, v] if ty.contains("float") => vec![v.parse().unwrap()],
            [_, "=", "OpConstantNull", ty] if ty.contains("float") => vec![0.0],
            [
                _,
                "=",
                "OpConstantComposite" | "OpCompositeConstruct",
                _,
                parts @ ..,
            ] => parts.iter().flat_map(|p| get(p, &values)).collect(),
            [_, "=", "OpFAdd", _, a, b] => binary(a, b, |x, y| x + y, &values),
            [_, "=", "OpFSub", _, a, b] => binary(a, b, |x, y| x - y, &values),
            [_, "=", "OpFMul", _, a, b] => binary(a, b, |x, y| x * y, &values),
            [_, "=", "OpFDiv", _, a, b] => binary(a, b, |x, y| x / y, &values),
            [_, "=", "OpExtInst", _, _, "Fma", a, b, c] => {
                let ab = binary(a, b, |x, y| x * y, &values);
                ab.iter().zip(get(c, &values)).map(|(x, y)| x + y).collect()
            }
            [_, "=", "OpExtInst", _, _, "FMax" | "NMax", a, b] => binary(a, b, f64::max, &values),
            ["OpStore", _, v] => {
                stored = Some(get(v, &values));
                continue;
            }
            _ => continue,
        };
        values.insert(words[0].to_string(), value);
    }
    stored.unwrap_or_else(|| panic!("the shader stores nothing:\n{text}"))
}

// ---------------------------------------------------------------- numbers

/// The float literals of emitted constants, in order (comments removed;
/// integers such as array sizes and indices skipped).
fn literals(text: &str) -> Vec<f64> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split("//").next().unwrap();
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let starts_number = chars[i].is_ascii_digit()
                || (chars[i] == '-' && chars.get(i + 1).is_some_and(|c| c.is_ascii_digit()));
            let after_identifier =
                i > 0 && (chars[i - 1].is_ascii_alphanumeric() || chars[i - 1] == '_');
            if starts_number && !after_identifier {
                let mut j = i + 1;
                while j < chars.len()
                    && (chars[j].is_ascii_digit()
                        || chars[j] == '.'
                        || chars[j] == 'e'
                        || (matches!(chars[j], '-' | '+') && chars[j - 1] == 'e'))
                {
                    j += 1;
                }
                let token: String = chars[i..j].iter().collect();
                if token.contains('.') || token.contains('e') {
                    out.push(
                        token
                            .parse()
                            .unwrap_or_else(|_| panic!("bad literal {token}")),
                    );
                }
                i = j;
            } else {
                i += 1;
            }
        }
    }
    out
}

/// What the emitted constants must hold, from the JSON output: the matrices
/// (by columns or by rows) and then the offsets.
fn expected_numbers(table: &Table, by_columns: bool) -> Vec<f64> {
    let json: serde_json::Value =
        serde_json::from_str(&emit(table, Format::Json, EmitOptions::default())).unwrap();
    let samples = json["samples"].as_array().unwrap();
    let mut out = Vec::new();
    for s in samples {
        let m = &s["matrix"];
        for a in 0..3 {
            for b in 0..3 {
                let (r, c) = if by_columns { (b, a) } else { (a, b) };
                out.push(m[r][c].as_f64().unwrap());
            }
        }
    }
    out.extend(samples.iter().map(|s| s["offset"].as_f64().unwrap()));
    out
}

fn assert_numbers(format: Format, by_columns: bool) {
    for config in configs() {
        let table = table(config);
        let got = literals(&code(&table, format, false));
        let want = expected_numbers(&table, by_columns);
        assert_eq!(
            got.len(),
            want.len(),
            "{} N = {}",
            format.name(),
            table.samples.len()
        );
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            // The literal is the JSON value rounded to f32, exactly.
            assert_eq!(
                *g as f32,
                *w as f32,
                "{} N = {}: number {i} is {g}, JSON says {w}",
                format.name(),
                table.samples.len()
            );
            assert!((g - w).abs() <= 1e-7 * w.abs().max(1.0), "{g} vs {w}");
        }
    }
}

#[test]
fn wgsl_numbers_agree_with_json() {
    assert_numbers(Format::Wgsl, true);
}

#[test]
fn hlsl_numbers_agree_with_json_listed_by_rows() {
    assert_numbers(Format::Hlsl, false);
}

#[test]
fn msl_numbers_agree_with_json() {
    assert_numbers(Format::Msl, true);
}

#[test]
fn rust_numbers_agree_with_json_listed_by_rows() {
    assert_numbers(Format::Rust, false);
}

#[test]
fn literals_are_well_formed() {
    for format in [Format::Wgsl, Format::Hlsl, Format::Msl, Format::Rust] {
        let text = code(&sized(8, Mode::Gaussian), format, true);
        assert!(!text.contains("-0.0,") && !text.contains("-0.0)"), "{text}");
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    }
    // Metal has no double: every literal of the constants carries `f`.
    let msl = code(&sized(8, Mode::Gaussian), Format::Msl, false);
    for line in msl.lines().filter(|l| !l.trim_start().starts_with("//")) {
        for token in line.split([',', '(', ')', '{', '}', ' ']) {
            if token.contains('.') {
                assert!(token.ends_with('f'), "{token} in {line}");
            }
        }
    }
}

// ---------------------------------------------------------------- naga helpers

fn validate(module: &naga::Module, what: &str) -> naga::valid::ModuleInfo {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(module)
    .unwrap_or_else(|e| panic!("{what} does not validate: {e:?}"))
}

fn parse_wgsl(source: &str) -> naga::Module {
    naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{}\n{source}", e.emit_to_string(source)))
}

fn parse_glsl(source: &str) -> naga::Module {
    naga::front::glsl::Frontend::default()
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
            source,
        )
        .unwrap_or_else(|e| panic!("{}\n{source}", e.emit_to_string(source)))
}

/// A module-scope constant, fully evaluated, as a flat list of scalars in the
/// order naga stores them (matrices by columns).
fn constant_values(module: &naga::Module, name: &str) -> Vec<f64> {
    let (_, constant) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no constant {name}"));
    let mut out = Vec::new();
    flatten(module, constant.init, &mut out);
    out
}

fn flatten(module: &naga::Module, handle: naga::Handle<naga::Expression>, out: &mut Vec<f64>) {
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

fn column_major(table: &Table) -> Vec<f64> {
    table
        .samples
        .iter()
        .flat_map(|s| (0..3).flat_map(move |c| s.matrix.column(c)))
        .collect()
}

fn assert_f32_equal(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(*g as f32, *w as f32, "{what}: value {i}");
    }
}

// ---------------------------------------------------------------- WGSL

#[test]
fn wgsl_parses_and_validates_for_every_configuration() {
    for config in configs() {
        let table = table(config);
        for snippet in [false, true] {
            let source = code(&table, Format::Wgsl, snippet);
            validate(&parse_wgsl(&source), &format!("WGSL:\n{source}"));
        }
    }
}

#[test]
fn wgsl_matrices_are_stored_by_columns_as_naga_evaluates_them() {
    for table in probe_tables() {
        let module = parse_wgsl(&code(&table, Format::Wgsl, false));
        assert_f32_equal(
            &constant_values(&module, "K"),
            &column_major(&table),
            "WGSL K",
        );
        assert_f32_equal(
            &constant_values(&module, "offsets"),
            &table.offsets(),
            "WGSL offsets",
        );
    }
}

/// The WGSL spelling of the probe's fetched colours.
fn wgsl_inputs(n: usize) -> String {
    format!(
        "array<vec3<f32>, {n}>({})",
        vec3_list(&probe_inputs(n), "vec3<f32>", "")
    )
}

#[test]
fn wgsl_combination_evaluated_by_naga_matches_the_library() {
    // naga's constant evaluator does the matrix-vector products in WGSL's own
    // semantics.
    for table in probe_tables() {
        let n = table.samples.len();
        let terms: Vec<String> = (0..n).map(|i| format!("K[{i}] * s[{i}]")).collect();
        let source = format!(
            "{}const s = {};\nconst probe = vec4<f32>(max({}, vec3<f32>(0.0)), \
             1.5 + (0.5 / 40.0) * offsets[1] + 1.6 + 0.6 * (0.5 / 20.0) * offsets[{}]);\n",
            code(&table, Format::Wgsl, false),
            wgsl_inputs(n),
            terms.join(" + "),
            n - 1
        );
        let module = parse_wgsl(&source);
        assert_probe("WGSL const", &table, &constant_values(&module, "probe"));
    }
}

/// A fragment shader calling the WGSL helpers on the probe inputs.
fn wgsl_probe(table: &Table) -> String {
    let n = table.samples.len();
    format!(
        "{}@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n    \
         let s = {};\n    \
         return vec4<f32>(specgen_combine(s), specgen_ior(1.5, 40.0, 1u) + specgen_ior_gltf(1.6, 0.5, {}u));\n}}\n",
        code(table, Format::Wgsl, true),
        wgsl_inputs(n),
        n - 1
    )
}

#[test]
fn wgsl_helpers_compiled_to_spirv_match_the_library() {
    if !have_glslang() {
        return;
    }
    for table in probe_tables() {
        let source = wgsl_probe(&table);
        let module = parse_wgsl(&source);
        let info = validate(&module, &source);
        let words = naga::back::spv::write_vec(
            &module,
            &info,
            &naga::back::spv::Options::default(),
            Some(&naga::back::spv::PipelineOptions {
                shader_stage: naga::ShaderStage::Fragment,
                entry_point: "fs_main".to_string(),
            }),
        )
        .unwrap();
        let spv = scratch(&format!("wgsl-{}.spv", table.samples.len()));
        let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
        std::fs::write(&spv, bytes).unwrap();
        assert_probe("WGSL via SPIR-V", &table, &folded_output(&spv));
    }
}

// ---------------------------------------------------------------- MSL

#[test]
fn msl_constants_agree_with_nagas_translation_of_the_wgsl() {
    for table in probe_tables() {
        let source = wgsl_probe(&table);
        let module = parse_wgsl(&source);
        let info = validate(&module, &source);
        let (naga_msl, _) = naga::back::msl::write_string(
            &module,
            &info,
            &naga::back::msl::Options::default(),
            &naga::back::msl::PipelineOptions::default(),
        )
        .unwrap();
        // naga declares the matrices as a `constant` of an array type built
        // from `metal::float3x3(metal::float3(...), ...)`, columns as ours.
        let start = naga_msl
            .find("constant type")
            .unwrap_or_else(|| panic!("no module constant in naga's MSL:\n{naga_msl}"));
        let decl_end = start + naga_msl[start..].find(";\n").unwrap();
        let naga_numbers = literals(
            &naga_msl[start..decl_end]
                .replace("f,", ",")
                .replace("f)", ")"),
        );
        let ours = code(&table, Format::Msl, false);
        let ours_k = &ours[ours.find("constant metal::float3x3 K").unwrap()
            ..ours.find("constant float offsets").unwrap()];
        let our_numbers = literals(&ours_k.replace('f', ""));
        assert!(
            naga_msl.contains("metal::float3x3(metal::float3("),
            "{naga_msl}"
        );
        assert_f32_equal(&our_numbers, &naga_numbers, "our MSL K against naga's MSL");
        assert_f32_equal(
            &our_numbers,
            &column_major(&table),
            "our MSL K against the library",
        );
    }
}

/// A stand-in for the parts of Metal the emitted block uses, with Metal's
/// semantics: `float3x3(c0, c1, c2)` takes columns and `m * v` is
/// `c0 * v.x + c1 * v.y + c2 * v.z`. Address spaces have no meaning on a CPU.
const METAL_SHIM: &str = r#"
#include <algorithm>
#include <cstdio>
#define constant const
#define thread
namespace metal {
struct float3 {
    float x, y, z;
    constexpr float3(float a, float b, float c) : x(a), y(b), z(c) {}
    constexpr explicit float3(float a) : x(a), y(a), z(a) {}
};
inline float3 operator*(float3 v, float k) { return float3(v.x * k, v.y * k, v.z * k); }
inline float3 operator+(float3 a, float3 b) { return float3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline float3& operator+=(float3& a, float3 b) { a = a + b; return a; }
inline float3 max(float3 a, float3 b) {
    return float3(std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z));
}
struct float3x3 {
    float3 c0, c1, c2;
    constexpr float3x3(float3 a, float3 b, float3 c) : c0(a), c1(b), c2(c) {}
};
inline float3 operator*(const float3x3& m, float3 v) { return m.c0 * v.x + m.c1 * v.y + m.c2 * v.z; }
}
"#;

fn have_cxx() -> Option<&'static str> {
    let found = ["c++", "g++", "clang++"]
        .into_iter()
        .find(|c| Command::new(c).arg("--version").output().is_ok());
    if found.is_none() {
        eprintln!("note: no C++ compiler found, skipping this check");
    }
    found
}

fn compile_and_run_cxx(compiler: &str, source: &str, name: &str) -> Vec<f64> {
    let path = scratch(&format!("{name}.cpp"));
    std::fs::write(&path, source).unwrap();
    let exe = scratch(name);
    run(
        Command::new(compiler)
            .args(["-std=c++17", "-Wall", "-Wextra", "-Werror", "-o"])
            .arg(&exe)
            .arg(&path),
        &format!("{compiler} on\n{source}"),
    );
    let out = run(&mut Command::new(&exe), name);
    out.split_whitespace().map(|w| w.parse().unwrap()).collect()
}

#[test]
fn msl_helpers_on_a_model_of_metal_match_the_library() {
    let Some(cxx) = have_cxx() else { return };
    for table in probe_tables() {
        let n = table.samples.len();
        let source = format!(
            "{METAL_SHIM}{}int main() {{\n    \
             metal::float3 s[{n}] = {{{}}};\n    \
             metal::float3 c = specgenCombine(s);\n    \
             std::printf(\"%.9g %.9g %.9g %.9g\\n\", c.x, c.y, c.z, \
             specgenIor(1.5f, 40.0f, 1) + specgenIorGltf(1.6f, 0.5f, {}));\n}}\n",
            code(&table, Format::Msl, true),
            vec3_list(&probe_inputs(n), "metal::float3", "f"),
            n - 1
        );
        let got = compile_and_run_cxx(cxx, &source, &format!("msl-{n}"));
        assert_probe("MSL model", &table, &got);
    }
}

// ---------------------------------------------------------------- GLSL

/// The emitted GLSL inside a minimal fragment shader that uses every constant.
fn glsl_shader(table: &Table, snippet: bool) -> String {
    let n = table.samples.len();
    let inputs = format!("vec3[{n}]({})", vec3_list(&probe_inputs(n), "vec3", ""));
    let body = if snippet {
        format!(
            "    vec3 s[{n}] = {inputs};\n    \
             o = vec4(specgenCombine(s), specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n",
            n - 1
        )
    } else {
        let terms: Vec<String> = (0..n).map(|i| format!("K{i} * vec3(0.5)")).collect();
        format!("    o = vec4({}, offsets[{}]);\n", terms.join(" + "), n - 1)
    };
    format!(
        "#version 450\n{}layout(location = 0) out vec4 o;\nvoid main() {{\n{body}}}\n",
        code(table, Format::Glsl, snippet)
    )
}

#[test]
fn glsl_parses_and_validates_in_a_fragment_shader() {
    for config in configs() {
        let table = table(config);
        for snippet in [false, true] {
            let source = glsl_shader(&table, snippet);
            validate(&parse_glsl(&source), &format!("GLSL:\n{source}"));
        }
    }
}

#[test]
fn glsl_matrices_are_columns_as_naga_evaluates_them() {
    for table in probe_tables() {
        let module = parse_glsl(&glsl_shader(&table, true));
        for s in &table.samples {
            let want: Vec<f64> = (0..3).flat_map(|c| s.matrix.column(c)).collect();
            let got = constant_values(&module, &format!("K{}", s.index));
            // The reference layout prints 8 decimals.
            assert_eq!(got.len(), 9);
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 5e-9 + 1e-7 * w.abs(),
                    "K{}: {got:?} vs {want:?}",
                    s.index
                );
            }
        }
    }
}

#[test]
fn glsl_helpers_compiled_by_glslang_match_the_library() {
    if !have_glslang() {
        return;
    }
    for config in configs().into_iter().step_by(7) {
        let table = table(config);
        glslang(&glsl_shader(&table, false), "plain.frag", &[]);
    }
    for table in probe_tables() {
        let spv = glslang(
            &glsl_shader(&table, true),
            &format!("glsl-{}.frag", table.samples.len()),
            &[],
        );
        let got = folded_output(&spv);
        // The reference layout's 8 decimals limit the agreement.
        let want = probe_expected(&table);
        for k in 0..4 {
            assert!(
                (got[k] - want[k]).abs() <= 1e-6,
                "GLSL: {got:?} vs {want:?}"
            );
        }
    }
}

// ---------------------------------------------------------------- HLSL

fn hlsl_shader(table: &Table) -> String {
    let n = table.samples.len();
    format!(
        "{}float4 main() : SV_Target0\n{{\n    \
         float3 s[{n}] = {{ {} }};\n    \
         return float4(specgenCombine(s), specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n}}\n",
        code(table, Format::Hlsl, true),
        vec3_list(&probe_inputs(n), "float3", ""),
        n - 1
    )
}

#[test]
fn hlsl_compiles_with_glslang_for_every_configuration() {
    if !have_glslang() {
        return;
    }
    for (i, config) in configs().into_iter().enumerate() {
        let table = table(config);
        let constants_only = format!(
            "{}float4 main() : SV_Target0\n{{\n    return float4(mul(K[0], float3(1.0, 1.0, 1.0)), offsets[{}]);\n}}\n",
            code(&table, Format::Hlsl, false),
            table.samples.len() - 1
        );
        glslang(
            &constants_only,
            &format!("plain-{i}.hlsl"),
            &["-D", "-e", "main"],
        );
        glslang(
            &hlsl_shader(&table),
            &format!("full-{i}.hlsl"),
            &["-D", "-e", "main"],
        );
    }
}

#[test]
fn hlsl_helpers_compiled_by_glslang_match_the_library() {
    // Folding mul(K[n], s[n]) shows HLSL reads the constructor by rows.
    if !have_glslang() {
        return;
    }
    for table in probe_tables() {
        let spv = glslang(
            &hlsl_shader(&table),
            &format!("hlsl-{}.hlsl", table.samples.len()),
            &["-D", "-e", "main"],
        );
        assert_probe("HLSL via glslang", &table, &folded_output(&spv));
    }
}

#[test]
fn hlsl_lists_each_matrix_by_rows() {
    for table in probe_tables() {
        let text = code(&table, Format::Hlsl, false);
        let blocks: Vec<&str> = text.split("float3x3(").skip(1).collect();
        assert_eq!(blocks.len(), table.samples.len());
        for (s, block) in table.samples.iter().zip(blocks) {
            let rows: Vec<Vec<f64>> = block
                .split(')')
                .next()
                .unwrap()
                .lines()
                .map(literals)
                .filter(|r| !r.is_empty())
                .collect();
            assert_eq!(rows.len(), 3, "{block}");
            for r in 0..3 {
                let want: Vec<f64> = s.matrix.0[r].to_vec();
                assert_f32_equal(&rows[r], &want, &format!("K[{}] row {r}", s.index));
            }
        }
    }
}

// ---------------------------------------------------------------- Rust, C++

#[test]
fn rust_compiles_and_its_combination_matches_the_library() {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    for table in probe_tables() {
        let n = table.samples.len();
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("[{:?}, {:?}, {:?}]", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "{}\nfn main() {{\n    \
             let s: [[f32; 3]; {n}] = [{}];\n    \
             let c = specgen_combine(&s);\n    \
             let ior = specgen_ior(1.5, 40.0, 1) + specgen_ior_gltf(1.6, 0.5, {});\n    \
             println!(\"{{:e}} {{:e}} {{:e}} {{:e}}\", c[0], c[1], c[2], ior);\n}}\n",
            code(&table, Format::Rust, true),
            inputs.join(", "),
            n - 1
        );
        let out = run_rust_program(&rustc, &format!("rust-{n}"), &source);
        let got: Vec<f64> = out.split_whitespace().map(|w| w.parse().unwrap()).collect();
        assert_probe("Rust", &table, &got);

        // Without the helpers it is still a warning-free library module.
        check_rust_library(
            &rustc,
            &format!("rust-lib-{n}"),
            &code(&table, Format::Rust, false),
        );
    }
}

#[test]
fn cpp_helpers_compile_and_match_the_library() {
    let Some(cxx) = have_cxx() else { return };
    for table in probe_tables() {
        let n = table.samples.len();
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("{{{:?}, {:?}, {:?}}}", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "#include <algorithm>\n#include <array>\n#include <cstddef>\n#include <cstdio>\n{}\
             int main() {{\n    \
             const std::array<std::array<double, 3>, {n}> s = {{{{{}}}}};\n    \
             const std::array<double, 3> c = specgenCombine(s);\n    \
             std::printf(\"%.17g %.17g %.17g %.17g\\n\", c[0], c[1], c[2], \
             specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n}}\n",
            code(&table, Format::Cpp, true),
            inputs.join(", "),
            n - 1
        );
        let got = compile_and_run_cxx(cxx, &source, &format!("cpp-{n}"));
        // The reference layout's 8 decimals limit the agreement.
        let want = probe_expected(&table);
        for k in 0..4 {
            assert!((got[k] - want[k]).abs() <= 1e-6, "C++: {got:?} vs {want:?}");
        }
    }
}

// ---------------------------------------------------------------- CLI

#[test]
fn the_command_line_writes_the_same_as_the_library() {
    for format in [
        Format::Wgsl,
        Format::Hlsl,
        Format::Msl,
        Format::Rust,
        Format::Glsl,
        Format::Cpp,
    ] {
        for snippet in [false, true] {
            let mut args = vec!["-n", "8", "-m", "gaussian", "--format", format.name()];
            if snippet {
                args.push("--snippet");
            }
            let out = assert_cmd::Command::cargo_bin("specgen")
                .unwrap()
                .args(&args)
                .output()
                .unwrap();
            assert!(out.status.success());
            assert_eq!(
                String::from_utf8(out.stdout).unwrap(),
                code(&sized(8, Mode::Gaussian), format, snippet),
                "{args:?}"
            );
        }
    }
}

#[test]
fn snippet_only_appends_to_the_reference_layouts() {
    for format in [Format::Glsl, Format::Cpp] {
        for config in configs().into_iter().step_by(5) {
            let table = table(config);
            let plain = code(&table, format, false);
            let with = code(&table, format, true);
            assert!(with.starts_with(&plain) && with.len() > plain.len());
        }
    }
    for format in [Format::Text, Format::Json] {
        let table = sized(4, Mode::Fraunhofer);
        assert_eq!(code(&table, format, true), code(&table, format, false));
    }
}

// ---------------------------------------------------------------- docs/shaders.md

/// The shader guide's examples: (language, flags of the block they follow, code).
fn guide_examples() -> Vec<(String, Vec<String>, String)> {
    let guide =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/shaders.md"))
            .unwrap();
    let mut out = Vec::new();
    let mut blocks = guide.split("\n```");
    blocks.next();
    while let (Some(block), Some(_prose)) = (blocks.next(), blocks.next()) {
        let (language, code) = block.split_once('\n').unwrap();
        let first = code.lines().next().unwrap_or_default();
        if let Some(command) = first.strip_prefix("// follows: specgen ") {
            let flags = command.split_whitespace().map(str::to_string).collect();
            out.push((language.to_string(), flags, code.to_string()));
        }
    }
    out
}

fn specgen_output(flags: &[String]) -> String {
    let out = assert_cmd::Command::cargo_bin("specgen")
        .unwrap()
        .args(flags)
        .output()
        .unwrap();
    assert!(out.status.success(), "specgen {flags:?}");
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn guide_examples_compile() {
    let examples = guide_examples();
    let languages: Vec<&str> = examples.iter().map(|(l, _, _)| l.as_str()).collect();
    assert_eq!(
        languages,
        ["glsl", "wgsl", "hlsl", "metal", "rust", "cpp", "wgsl"],
        "one example per language, then one with several frames"
    );
    for (language, flags, example) in &examples {
        let block = specgen_output(flags);
        match language.as_str() {
            "wgsl" => {
                let source = format!("{block}{example}");
                validate(&parse_wgsl(&source), &source);
            }
            "glsl" => {
                if have_glslang() {
                    glslang(
                        &format!("#version 450\n{block}{example}"),
                        "readme.frag",
                        &[],
                    );
                }
            }
            "hlsl" => {
                if have_glslang() {
                    glslang(
                        &format!("{block}{example}"),
                        "readme.hlsl",
                        &["-D", "-e", "main"],
                    );
                }
            }
            "rust" => {
                let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
                let path = scratch("readme.rs");
                std::fs::write(&path, format!("{block}{example}")).unwrap();
                let exe = scratch("readme-rust");
                run(
                    Command::new(&rustc)
                        .args(["--edition", "2021", "-A", "dead_code", "-o"])
                        .arg(&exe)
                        .arg(&path),
                    "rustc on the guide's Rust example",
                );
                run(&mut Command::new(&exe), "the guide's Rust example");
            }
            "cpp" => {
                if let Some(cxx) = have_cxx() {
                    let source = format!(
                        "#include <algorithm>\n#include <array>\n#include <cstddef>\n{block}{example}"
                    );
                    let path = scratch("readme.cpp");
                    std::fs::write(&path, source).unwrap();
                    run(
                        Command::new(cxx)
                            .args(["-std=c++17", "-Wall", "-Werror", "-o"])
                            .arg(scratch("readme-cpp"))
                            .arg(&path),
                        "the guide's C++ example",
                    );
                }
            }
            // Needs Apple's compiler; its helpers are checked on a model above.
            "metal" => assert!(block.contains("specgenCombine")),
            other => panic!("no check for {other}"),
        }
    }
}

#[test]
fn debug_comments_keep_the_modules_valid() {
    let table = sized(5, Mode::Linear);
    let options = EmitOptions {
        debug: true,
        snippet: true,
    };
    let wgsl = emit(&table, Format::Wgsl, options);
    assert!(wgsl.starts_with("// Debug Info:"), "{wgsl}");
    validate(&parse_wgsl(&wgsl), &wgsl);
    if have_glslang() {
        let hlsl = format!(
            "{}float4 main() : SV_Target0 {{\n    return float4(mul(K[1], float3(1.0, 1.0, 1.0)), offsets[4]);\n}}\n",
            emit(&table, Format::Hlsl, options)
        );
        glslang(&hlsl, "debug.hlsl", &["-D", "-e", "main"]);
    }
}

// ---------------------------------------------------------------- frames

/// Temporal sequences: M in {2, 5} frames of N in {3, 4, 8} spectral samples.
fn sequences() -> Vec<Frames> {
    let mut out = Vec::new();
    for frames in [2, 5] {
        for samples in [3, 4, 8] {
            let config = Config {
                frames,
                ..Config::spectral(samples)
            };
            out.push(specgen::generate_frames(&config).expect("a valid configuration"));
        }
    }
    out
}

fn frames_code(frames: &Frames, format: Format, snippet: bool) -> String {
    emit_frames(
        frames,
        format,
        EmitOptions {
            snippet,
            ..EmitOptions::default()
        },
    )
}

/// What a probe passes as the frame counter to draw frame `f` of `m`: past the
/// first cycle, so that the helpers' `frame % M` is exercised.
fn counter(f: usize, m: usize) -> usize {
    f + 2 * m
}

fn describe(frames: &[Table]) -> String {
    format!("M = {}, N = {}", frames.len(), frames[0].samples.len())
}

/// Every frame's matrices, by columns, in the order of the flattened arrays.
fn frames_column_major(frames: &[Table]) -> Vec<f64> {
    frames.iter().flat_map(column_major).collect()
}

fn frames_offsets(frames: &[Table]) -> Vec<f64> {
    frames.iter().flat_map(Table::offsets).collect()
}

/// The probe results printed one frame per line, four numbers each, checked
/// against the library's frames.
fn assert_frame_probes(language: &str, frames: &[Table], got: &[f64]) {
    assert_eq!(
        got.len(),
        4 * frames.len(),
        "{language}, {}: {got:?}",
        describe(frames)
    );
    for (table, got) in frames.iter().zip(got.chunks(4)) {
        assert_probe(language, table, got);
    }
}

/// What the emitted constants of a sequence must hold, from the JSON output:
/// every frame's matrices (by columns or by rows), then every frame's offsets.
/// The numbers are read from the JSON text with `str::parse`, which rounds
/// correctly (serde_json's own parser, without its `float_roundtrip` feature,
/// may be an ulp off), so that doubles can be compared exactly.
fn expected_frame_numbers(frames: &Frames, by_columns: bool) -> Vec<f64> {
    let json = emit_frames(frames, Format::Json, EmitOptions::default());
    let mut matrices = Vec::new();
    let mut offsets = Vec::new();
    let mut lines = json.lines();
    while let Some(line) = lines.next() {
        let key = line.trim_start();
        if key.starts_with("\"offset\":") {
            offsets.extend(literals(key.trim_start_matches("\"offset\":")));
        } else if key.starts_with("\"matrix\":") {
            let mut m = Vec::new();
            while m.len() < 9 {
                m.extend(literals(lines.next().unwrap()));
            }
            for a in 0..3 {
                for b in 0..3 {
                    let (r, c) = if by_columns { (b, a) } else { (a, b) };
                    matrices.push(m[3 * r + c]);
                }
            }
        }
    }
    let samples = frames.len() * frames[0].samples.len();
    assert_eq!((matrices.len(), offsets.len()), (9 * samples, samples));
    matrices.extend(offsets);
    matrices
}

#[test]
fn frames_json_lists_every_frame_under_one_configuration() {
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let json: serde_json::Value =
            serde_json::from_str(&frames_code(&frames, Format::Json, false)).unwrap();
        assert_eq!(json["config"]["samples"], n);
        assert!(json.get("samples").is_none(), "no top-level samples");
        let list = json["frames"].as_array().unwrap();
        assert_eq!(list.len(), m);
        for (f, (frame, table)) in list.iter().zip(&frames).enumerate() {
            assert_eq!(frame["frame"], f);
            let samples = frame["samples"].as_array().unwrap();
            assert_eq!(samples.len(), n);
            for (s, want) in samples.iter().zip(&table.samples) {
                // serde_json's parser may be an ulp off; the literal tests
                // read the numbers exactly.
                let close = |v: &serde_json::Value, w: f64| {
                    (v.as_f64().unwrap() - w).abs() <= 1e-15 * w.abs().max(1.0)
                };
                assert!(close(&s["wavelength_nm"], want.wavelength_nm));
                assert!(close(&s["offset"], want.offset));
            }
            for r in 0..3 {
                for c in 0..3 {
                    let v = frame["sum"][r][c].as_f64().unwrap();
                    let identity = if r == c { 1.0 } else { 0.0 };
                    assert!(
                        (v - identity).abs() <= 1e-9,
                        "{}, frame {f}: sum[{r}][{c}] = {v}",
                        describe(&frames)
                    );
                }
            }
            assert_eq!(frame["xyz_weight_sum"].as_array().unwrap().len(), 3);
            assert!(frame["average_offset_distance"].as_f64().unwrap() > 0.0);
        }
        // Each frame's entry is the single-table object of that frame, less
        // its configuration.
        for (frame, table) in list.iter().zip(&frames) {
            let mut single: serde_json::Value =
                serde_json::from_str(&emit(table, Format::Json, EmitOptions::default())).unwrap();
            let single = single.as_object_mut().unwrap();
            assert_eq!(single.remove("config").unwrap(), json["config"]);
            let mut entry = frame.as_object().unwrap().clone();
            entry.remove("frame");
            assert_eq!(&entry, single);
        }
    }
}

#[test]
fn frames_text_is_each_frames_table_under_its_header() {
    for options in [
        EmitOptions::default(),
        EmitOptions {
            debug: true,
            snippet: false,
        },
    ] {
        for frames in sequences() {
            let m = frames.len();
            let text = emit_frames(&frames, Format::Text, options);
            let blocks: Vec<String> = frames
                .iter()
                .enumerate()
                .map(|(f, t)| format!("Frame {f} of {m}:\n{}", emit(t, Format::Text, options)))
                .collect();
            assert_eq!(text, blocks.join("\n"));
        }
    }
}

#[test]
fn frames_literals_agree_with_json() {
    for frames in sequences() {
        for (format, by_columns) in [
            (Format::Wgsl, true),
            (Format::Hlsl, false),
            (Format::Msl, true),
            (Format::Rust, false),
            (Format::Glsl, true),
            (Format::Cpp, true),
        ] {
            let got = literals(&frames_code(&frames, format, false));
            let want = expected_frame_numbers(&frames, by_columns);
            let what = format!("{} {}", format.name(), describe(&frames));
            assert_eq!(got.len(), want.len(), "{what}");
            for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                if format == Format::Cpp {
                    // Doubles written with the fewest digits that read back exactly.
                    assert_eq!(g, w, "{what}: number {i}");
                } else {
                    assert_eq!(
                        *g as f32, *w as f32,
                        "{what}: number {i} is {g}, JSON says {w}"
                    );
                    assert!(
                        (g - w).abs() <= 1e-7 * w.abs().max(1.0),
                        "{what}: {g} vs {w}"
                    );
                }
            }
        }
    }
}

#[test]
fn one_frame_is_the_single_table_in_every_format() {
    let mut cases = vec![Config::default(), Config::spectral(6)];
    cases.extend(configs().into_iter().step_by(9));
    for config in cases {
        let single = table(config.clone());
        let frames = specgen::generate_frames(&config).unwrap();
        assert_eq!(frames.len(), 1);
        for format in Format::ALL {
            for (debug, snippet) in [(false, false), (false, true), (true, true)] {
                let options = EmitOptions { debug, snippet };
                assert_eq!(
                    emit_frames(&frames, format, options),
                    emit(&single, format, options),
                    "{} with {options:?}",
                    format.name()
                );
            }
        }
    }
}

#[test]
fn frames_command_line_writes_what_the_library_does() {
    let config = |frames| Config {
        frames,
        ..Config::spectral(4)
    };
    let three = specgen::generate_frames(&config(3)).unwrap();
    let one = table(config(1));
    for format in Format::ALL {
        for snippet in [false, true] {
            for (m, want) in [
                ("3", frames_code(&three, format, snippet)),
                ("1", code(&one, format, snippet)),
            ] {
                let mut args = vec![
                    "-n",
                    "4",
                    "--method",
                    "spectral",
                    "--frames",
                    m,
                    "--format",
                    format.name(),
                ];
                if snippet {
                    args.push("--snippet");
                }
                let out = assert_cmd::Command::cargo_bin("specgen")
                    .unwrap()
                    .args(&args)
                    .output()
                    .unwrap();
                assert!(out.status.success(), "{args:?}");
                assert_eq!(String::from_utf8(out.stdout).unwrap(), want, "{args:?}");
            }
        }
    }
}

#[test]
fn frames_declare_their_counts_and_label_every_matrix() {
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        for (format, declarations) in [
            (
                Format::Wgsl,
                [
                    format!("const SPECGEN_FRAMES: u32 = {m};"),
                    format!("const SPECGEN_SAMPLES: u32 = {n};"),
                ],
            ),
            (
                Format::Glsl,
                [
                    format!("const int SPECGEN_FRAMES = {m};"),
                    format!("const int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Hlsl,
                [
                    format!("static const int SPECGEN_FRAMES = {m};"),
                    format!("static const int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Msl,
                [
                    format!("constant int SPECGEN_FRAMES = {m};"),
                    format!("constant int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Rust,
                [
                    format!("pub const FRAMES: usize = {m};"),
                    format!("pub const SAMPLES: usize = {n};"),
                ],
            ),
            (
                Format::Cpp,
                [
                    format!("const std::size_t SPECGEN_FRAMES = {m};"),
                    format!("const std::size_t SPECGEN_SAMPLES = {n};"),
                ],
            ),
        ] {
            let text = frames_code(&frames, format, false);
            for line in &declarations {
                assert!(
                    text.lines().any(|l| l == line),
                    "{}: no {line}",
                    format.name()
                );
            }
            for (f, table) in frames.iter().enumerate() {
                for s in &table.samples {
                    let label = format!(
                        "// K[{}]: frame {f}, sample {}: {:.1} nm",
                        f * n + s.index,
                        s.index,
                        s.wavelength_nm
                    );
                    assert!(text.contains(&label), "{}: no {label}", format.name());
                }
            }
        }
    }
}

#[test]
fn frames_wgsl_validates_and_naga_evaluates_each_frame() {
    for frames in sequences() {
        let n = frames[0].samples.len();
        for snippet in [false, true] {
            let source = frames_code(&frames, Format::Wgsl, snippet);
            validate(&parse_wgsl(&source), &format!("WGSL:\n{source}"));
        }
        let mut source = frames_code(&frames, Format::Wgsl, false);
        source.push_str(&format!("const s = {};\n", wgsl_inputs(n)));
        for f in 0..frames.len() {
            let k = f * n;
            let terms: Vec<String> = (0..n).map(|i| format!("K[{}] * s[{i}]", k + i)).collect();
            source.push_str(&format!(
                "const probe{f} = vec4<f32>(max({}, vec3<f32>(0.0)), \
                 1.5 + (0.5 / 40.0) * offsets[{}] + 1.6 + 0.6 * (0.5 / 20.0) * offsets[{}]);\n",
                terms.join(" + "),
                k + 1,
                k + n - 1
            ));
        }
        let module = parse_wgsl(&source);
        assert_f32_equal(
            &constant_values(&module, "K"),
            &frames_column_major(&frames),
            &format!("WGSL K, {}", describe(&frames)),
        );
        assert_f32_equal(
            &constant_values(&module, "offsets"),
            &frames_offsets(&frames),
            &format!("WGSL offsets, {}", describe(&frames)),
        );
        for (f, table) in frames.iter().enumerate() {
            assert_probe(
                &format!("WGSL const, frame {f}"),
                table,
                &constant_values(&module, &format!("probe{f}")),
            );
        }
    }
}

#[test]
fn frames_wgsl_helpers_compiled_to_spirv_match_each_frame() {
    if !have_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        for (f, table) in frames.iter().enumerate() {
            let frame = counter(f, m);
            let source = format!(
                "{}@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n    \
                 let s = {};\n    \
                 return vec4<f32>(specgen_combine({frame}u, s), \
                 specgen_ior(1.5, 40.0, {frame}u, 1u) + specgen_ior_gltf(1.6, 0.5, {frame}u, {}u));\n}}\n",
                frames_code(&frames, Format::Wgsl, true),
                wgsl_inputs(n),
                n - 1
            );
            let module = parse_wgsl(&source);
            let info = validate(&module, &source);
            let words = naga::back::spv::write_vec(
                &module,
                &info,
                &naga::back::spv::Options::default(),
                Some(&naga::back::spv::PipelineOptions {
                    shader_stage: naga::ShaderStage::Fragment,
                    entry_point: "fs_main".to_string(),
                }),
            )
            .unwrap();
            let spv = scratch(&format!("wgsl-frames-{m}-{n}-{f}.spv"));
            let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
            std::fs::write(&spv, bytes).unwrap();
            assert_probe(
                &format!("WGSL via SPIR-V, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}

/// The emitted GLSL of a sequence inside a minimal fragment shader: the
/// helpers drawing frame `f`, or (without them) a use of the last entries.
fn glsl_frames_shader(frames: &Frames, snippet: bool, f: usize) -> String {
    let (m, n) = (frames.len(), frames[0].samples.len());
    let body = if snippet {
        let frame = counter(f, m);
        format!(
            "    vec3 s[{n}] = vec3[{n}]({});\n    \
             o = vec4(specgenCombine({frame}, s), \
             specgenIor(1.5, 40.0, {frame}, 1) + specgenIorGltf(1.6, 0.5, {frame}, {}));\n",
            vec3_list(&probe_inputs(n), "vec3", ""),
            n - 1
        )
    } else {
        let last = m * n - 1;
        format!("    o = vec4(K[0] * vec3(0.5) + K[{last}] * vec3(0.5), offsets[{last}]);\n")
    };
    format!(
        "#version 450\n{}layout(location = 0) out vec4 o;\nvoid main() {{\n{body}}}\n",
        frames_code(frames, Format::Glsl, snippet)
    )
}

#[test]
fn frames_glsl_validates_with_naga_and_holds_every_frame() {
    for frames in sequences() {
        for snippet in [false, true] {
            let source = glsl_frames_shader(&frames, snippet, frames.len() - 1);
            let module = parse_glsl(&source);
            validate(&module, &format!("GLSL:\n{source}"));
            assert_f32_equal(
                &constant_values(&module, "K"),
                &frames_column_major(&frames),
                &format!("GLSL K, {}", describe(&frames)),
            );
            assert_f32_equal(
                &constant_values(&module, "offsets"),
                &frames_offsets(&frames),
                &format!("GLSL offsets, {}", describe(&frames)),
            );
        }
    }
}

#[test]
fn frames_glsl_helpers_compiled_by_glslang_match_each_frame() {
    if !have_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        glslang(
            &glsl_frames_shader(&frames, false, 0),
            &format!("frames-plain-{m}-{n}.frag"),
            &[],
        );
        for (f, table) in frames.iter().enumerate() {
            let spv = glslang(
                &glsl_frames_shader(&frames, true, f),
                &format!("frames-{m}-{n}-{f}.frag"),
                &[],
            );
            assert_probe(
                &format!("GLSL via glslang, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}

#[test]
fn frames_hlsl_compiles_with_glslang_and_matches_each_frame() {
    if !have_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let last = m * n - 1;
        let constants_only = format!(
            "{}float4 main() : SV_Target0\n{{\n    \
             return float4(mul(K[{last}], float3(1.0, 1.0, 1.0)), offsets[{last}]);\n}}\n",
            frames_code(&frames, Format::Hlsl, false),
        );
        glslang(
            &constants_only,
            &format!("frames-plain-{m}-{n}.hlsl"),
            &["-D", "-e", "main"],
        );
        for (f, table) in frames.iter().enumerate() {
            let frame = counter(f, m);
            let source = format!(
                "{}float4 main() : SV_Target0\n{{\n    \
                 float3 s[{n}] = {{ {} }};\n    \
                 return float4(specgenCombine({frame}, s), \
                 specgenIor(1.5, 40.0, {frame}, 1) + specgenIorGltf(1.6, 0.5, {frame}, {}));\n}}\n",
                frames_code(&frames, Format::Hlsl, true),
                vec3_list(&probe_inputs(n), "float3", ""),
                n - 1
            );
            let spv = glslang(
                &source,
                &format!("frames-{m}-{n}-{f}.hlsl"),
                &["-D", "-e", "main"],
            );
            assert_probe(
                &format!("HLSL via glslang, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}

#[test]
fn frames_msl_constants_and_helpers_match_the_library() {
    for frames in sequences() {
        let text = frames_code(&frames, Format::Msl, false);
        let k = &text[text.find("constant metal::float3x3 K").unwrap()
            ..text.find("constant float offsets").unwrap()];
        assert_f32_equal(
            &literals(&k.replace('f', "")),
            &frames_column_major(&frames),
            &format!("MSL K, {}", describe(&frames)),
        );
    }
    let Some(cxx) = have_cxx() else { return };
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let source = format!(
            "{METAL_SHIM}{}int main() {{\n    \
             metal::float3 s[{n}] = {{{}}};\n    \
             for (int f = 0; f < SPECGEN_FRAMES; ++f) {{\n        \
             const int frame = f + 2 * SPECGEN_FRAMES;\n        \
             metal::float3 c = specgenCombine(frame, s);\n        \
             std::printf(\"%.9g %.9g %.9g %.9g\\n\", c.x, c.y, c.z, \
             specgenIor(1.5f, 40.0f, frame, 1) + specgenIorGltf(1.6f, 0.5f, frame, {}));\n    }}\n}}\n",
            frames_code(&frames, Format::Msl, true),
            vec3_list(&probe_inputs(n), "metal::float3", "f"),
            n - 1
        );
        let got = compile_and_run_cxx(cxx, &source, &format!("msl-frames-{m}-{n}"));
        assert_frame_probes("MSL model", &frames, &got);
    }
}

#[test]
fn frames_rust_compiles_and_matches_each_frame() {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("[{:?}, {:?}, {:?}]", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "{}\nfn main() {{\n    \
             assert_eq!(SAMPLES, {n});\n    \
             let s: [[f32; 3]; {n}] = [{}];\n    \
             for f in 0..FRAMES {{\n        \
             let frame = f + 2 * FRAMES;\n        \
             let c = specgen_combine(frame, &s);\n        \
             let ior = specgen_ior(1.5, 40.0, frame, 1) + specgen_ior_gltf(1.6, 0.5, frame, {});\n        \
             println!(\"{{:e}} {{:e}} {{:e}} {{:e}}\", c[0], c[1], c[2], ior);\n    }}\n}}\n",
            frames_code(&frames, Format::Rust, true),
            inputs.join(", "),
            n - 1
        );
        let out = run_rust_program(&rustc, &format!("rust-frames-{m}-{n}"), &source);
        let got: Vec<f64> = out.split_whitespace().map(|w| w.parse().unwrap()).collect();
        assert_frame_probes("Rust", &frames, &got);

        check_rust_library(
            &rustc,
            &format!("rust-frames-lib-{m}-{n}"),
            &frames_code(&frames, Format::Rust, false),
        );
    }
}

#[test]
fn frames_cpp_compiles_and_matches_each_frame() {
    let Some(cxx) = have_cxx() else { return };
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("{{{:?}, {:?}, {:?}}}", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "#include <algorithm>\n#include <array>\n#include <cstddef>\n#include <cstdio>\n{}\
             int main() {{\n    \
             const std::array<std::array<double, 3>, {n}> s = {{{{{}}}}};\n    \
             for (std::size_t f = 0; f < SPECGEN_FRAMES; ++f) {{\n        \
             const std::size_t frame = f + 2 * SPECGEN_FRAMES;\n        \
             const std::array<double, 3> c = specgenCombine(frame, s);\n        \
             std::printf(\"%.17g %.17g %.17g %.17g\\n\", c[0], c[1], c[2], \
             specgenIor(1.5, 40.0, frame, 1) + specgenIorGltf(1.6, 0.5, frame, {}));\n    }}\n}}\n",
            frames_code(&frames, Format::Cpp, true),
            inputs.join(", "),
            n - 1
        );
        let got = compile_and_run_cxx(cxx, &source, &format!("cpp-frames-{m}-{n}"));
        assert_eq!(got.len(), 4 * m);
        for (f, (table, got)) in frames.iter().zip(got.chunks(4)).enumerate() {
            // Exact doubles: only the order of the additions differs.
            let want = probe_expected(table);
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-12,
                    "C++, {}, frame {f}: {got:?} vs {want:?}",
                    describe(&frames)
                );
            }
        }
    }
}
