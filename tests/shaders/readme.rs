//! The documented shader examples, each compiled after the block it follows.

use crate::naga_eval::{parse_wgsl, validate};
use crate::tools::{glslang, require_cxx, require_glslang, run, rustc, scratch};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Where the shader examples are documented: the shader guide.
fn readme_examples_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/shaders.md")
}

/// The documented shader examples: (language, flags of the block they follow,
/// code), every block of the guide that starts with a `// follows: specgen …` line.
fn examples() -> Vec<(String, Vec<String>, String)> {
    let path = readme_examples_path();
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut out = Vec::new();
    let mut blocks = text.split("\n```");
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
fn examples_compile() {
    let examples = examples();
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
                if require_glslang() {
                    glslang(
                        &format!("#version 450\n{block}{example}"),
                        "readme.frag",
                        &[],
                    );
                }
            }
            "hlsl" => {
                if require_glslang() {
                    glslang(
                        &format!("{block}{example}"),
                        "readme.hlsl",
                        &["-D", "-e", "main"],
                    );
                }
            }
            "rust" => {
                let rustc = rustc();
                let path = scratch("readme.rs");
                std::fs::write(&path, format!("{block}{example}")).unwrap();
                let exe = scratch("readme-rust");
                run(
                    Command::new(&rustc)
                        .args(["--edition", "2021", "-A", "dead_code", "-o"])
                        .arg(&exe)
                        .arg(&path),
                    "rustc on the README example",
                );
                run(&mut Command::new(&exe), "the README's Rust example");
            }
            "cpp" => {
                if let Some(cxx) = require_cxx() {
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
                        "the README's C++ example",
                    );
                }
            }
            // Needs Apple's compiler; its helpers are checked on a model of Metal in `msl`.
            "metal" => assert!(block.contains("specgenCombine")),
            other => panic!("no check for {other}"),
        }
    }
}
