//! The external tools the shader checks run: glslangValidator, spirv-opt and
//! spirv-dis (Debian's glslang-tools), rustc and a C++ compiler.
//!
//! A missing tool fails the test when the environment variable `CI` is set
//! (`.ci/run` sets it and installs every tool). Elsewhere the check that needs
//! it is skipped and a `SKIPPED` line naming the test, the tool and how to
//! install it is written straight to the process's standard error, which the
//! test harness does not capture, so `cargo test` shows it although the test
//! passes.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

thread_local! {
    // One directory per test thread, removed when the test ends.
    static SCRATCH: tempfile::TempDir = tempfile::Builder::new()
        .prefix("specgen-shaders-")
        .tempdir()
        .unwrap();
}

pub(crate) fn scratch(name: &str) -> PathBuf {
    SCRATCH.with(|dir| dir.path().join(name))
}

/// Whether the tests run on CI: `CI` set to anything but empty, `0` or `false`.
pub(crate) fn on_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !matches!(v.as_str(), "" | "0" | "false"))
}

/// What to do about a missing tool: fail on CI, otherwise say that the check is
/// skipped where the developer will see it.
fn missing(tool: &str, install: &str) {
    // Not `eprintln!`: the harness captures that and shows it only on failure.
    report_missing(on_ci(), tool, install, &mut std::io::stderr());
}

fn report_missing(ci: bool, tool: &str, install: &str, out: &mut dyn Write) {
    assert!(!ci, "{tool} is missing; CI must install it ({install})");
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("a shader test");
    let _ = writeln!(
        out,
        "SKIPPED part of {test}: {tool} not found (install: {install}; with CI set this fails)"
    );
}

#[test]
fn a_missing_tool_fails_on_ci_and_is_reported_elsewhere() {
    let on_ci = std::panic::catch_unwind(|| report_missing(true, "frob", "apt", &mut Vec::new()));
    assert!(on_ci.is_err(), "a missing tool must fail the test on CI");
    let mut line = Vec::new();
    report_missing(false, "frob", "apt-get install frob", &mut line);
    let line = String::from_utf8(line).unwrap();
    assert!(line.starts_with("SKIPPED part of "), "{line}");
    assert!(
        line.ends_with(
            ": frob not found (install: apt-get install frob; with CI set this fails)\n"
        ),
        "{line}"
    );
    assert_eq!(line.lines().count(), 1);
}

/// Whether `tool` runs (`tool --version` starts); see [`missing`] when not.
pub(crate) fn require(tool: &str, install: &str) -> bool {
    let found = Command::new(tool).arg("--version").output().is_ok();
    if !found {
        missing(tool, install);
    }
    found
}

/// glslangValidator, spirv-opt and spirv-dis, all three.
pub(crate) fn require_glslang() -> bool {
    let install = "apt-get install glslang-tools";
    require("glslangValidator", install)
        && require("spirv-opt", install)
        && require("spirv-dis", install)
}

/// A C++17 compiler: `$CXX`, else the first of c++, g++ and clang++ that runs.
pub(crate) fn require_cxx() -> Option<String> {
    let candidates: Vec<String> = std::env::var("CXX")
        .into_iter()
        .filter(|c| !c.is_empty())
        .chain(["c++", "g++", "clang++"].map(String::from))
        .collect();
    let found = candidates
        .into_iter()
        .find(|c| Command::new(c).arg("--version").output().is_ok());
    if found.is_none() {
        missing(
            "a C++ compiler (c++, g++ or clang++)",
            "apt-get install g++",
        );
    }
    found
}

/// rustc: `$RUSTC` (cargo sets it for build scripts, not tests) or the one on
/// the path. The toolchain running the tests has it, so it is never skipped.
pub(crate) fn rustc() -> String {
    std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string())
}

pub(crate) fn run(command: &mut Command, what: &str) -> String {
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
pub(crate) fn run_rust_program(rustc: &str, name: &str, source: &str) -> String {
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
pub(crate) fn check_rust_library(rustc: &str, name: &str, code: &str) {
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
pub(crate) fn glslang(source: &str, file: &str, extra: &[&str]) -> PathBuf {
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
pub(crate) fn folded_output(spv: &Path) -> Vec<f64> {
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

pub(crate) fn compile_and_run_cxx(compiler: &str, source: &str, name: &str) -> Vec<f64> {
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
