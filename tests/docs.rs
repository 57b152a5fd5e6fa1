//! The docs against the tree: docs/cli.md's flag tables are the flag
//! vocabulary's (`specgen::cli::FLAGS`), every flag's docs anchor exists, and
//! every repository path the README, docs/ and tools/ name exists.
//!
//! After a change to the vocabulary, rewrite the tables and review the diff:
//!
//!     SPECGEN_BLESS=1 cargo test --test docs
//!     git diff docs/cli.md

use specgen::Choice;
use specgen::cli::{FLAGS, Flag, Group, Kind, Scope};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

// --- The flag tables -------------------------------------------------------

/// The tables docs/cli.md holds, by the name in their markers
/// (`<!-- flags:NAME -->` … `<!-- /flags -->`).
fn tables() -> Vec<(&'static str, Vec<&'static Flag>)> {
    let of = |pick: &dyn Fn(&Flag) -> bool| FLAGS.iter().filter(|f| pick(f)).collect();
    vec![
        ("constants", of(&|f| f.group == Group::Constants)),
        (
            "table",
            of(&|f| f.group != Group::Constants && f.in_scope(Scope::Table)),
        ),
        (
            "eval",
            of(&|f| f.group != Group::Constants && f.in_scope(Scope::Eval)),
        ),
        (
            "plot",
            of(&|f| f.group != Group::Constants && f.in_scope(Scope::Plot)),
        ),
        (
            "preview",
            of(&|f| f.group != Group::Constants && f.in_scope(Scope::Preview)),
        ),
        ("compare", of(&|f| f.in_scope(Scope::CompareImages))),
    ]
}

/// One table of flags in Markdown, linking each flag to where it is explained.
fn markdown(flags: &[&Flag]) -> String {
    let mut out =
        String::from("| flag | value (default) | method | meaning |\n|---|---|---|---|\n");
    for f in flags {
        let doc = match f.doc.strip_prefix("cli.md") {
            Some(anchor) if !anchor.is_empty() => anchor.to_string(),
            Some(_) => "#".to_string(),
            None => f.doc.to_string(),
        };
        let mut names: Vec<String> = f.short.iter().map(|c| format!("`-{c}`")).collect();
        names.push(format!("[`--{}`]({doc})", f.key));
        names.extend(f.alias.map(|a| format!("`--{a}`")));
        let value = match (f.kind, f.choices()) {
            (Kind::Switch, _) => String::new(),
            (_, Some(choices)) => choices
                .iter()
                .map(|c| format!("`{c}`"))
                .collect::<Vec<_>>()
                .join(", "),
            _ => format!("`{}`", f.value_name),
        };
        let value = match f.default {
            Some(d) => format!("{value} (`{d}`)"),
            None => value,
        };
        let method = f.only.map_or("", |o| o.method.name());
        out.push_str(&format!(
            "| {} | {value} | {method} | {} |\n",
            names.join(", "),
            f.help.replace('|', "\\|")
        ));
    }
    out
}

/// `text` with each marked table replaced by `render(name)`.
fn with_tables(text: &str, render: impl Fn(&str) -> Option<String>) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(start) = rest.find("<!-- flags:") {
        let open_end = start + rest[start..].find("-->").expect("a closed marker") + 3;
        let name = rest[start + "<!-- flags:".len()..open_end - 3].trim();
        let close = open_end
            + rest[open_end..]
                .find("<!-- /flags -->")
                .expect("an end marker");
        let table = render(name).unwrap_or_else(|| panic!("no table named {name}"));
        out.push_str(&rest[..open_end]);
        out.push('\n');
        out.push_str(&table);
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

#[test]
fn the_flag_tables_of_the_cli_guide_are_the_vocabularys() {
    let path = root().join("docs/cli.md");
    let text = read(&path);
    let tables = tables();
    let render = |name: &str| {
        let (_, flags) = tables.iter().find(|(n, _)| *n == name)?;
        Some(markdown(flags))
    };
    let expected = with_tables(&text, render);
    let marked: BTreeSet<&str> = text
        .match_indices("<!-- flags:")
        .map(|(i, _)| text[i + 11..].split("-->").next().unwrap().trim())
        .collect();
    assert_eq!(
        marked,
        tables.iter().map(|t| t.0).collect(),
        "docs/cli.md holds every table once"
    );
    if std::env::var_os("SPECGEN_BLESS").is_some() {
        std::fs::write(&path, &expected).unwrap();
        return;
    }
    assert!(
        text == expected,
        "docs/cli.md's flag tables differ from specgen::cli::FLAGS; \
         run SPECGEN_BLESS=1 cargo test --test docs and review the diff"
    );
}

// --- Anchors ---------------------------------------------------------------

/// The anchors of a Markdown file's headings, as GitHub writes them.
fn anchors(markdown: &str) -> BTreeSet<String> {
    let mut in_code = false;
    let mut out = BTreeSet::new();
    for line in markdown.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
        }
        if in_code {
            continue;
        }
        if let Some(heading) = line.strip_prefix('#') {
            let heading = heading.trim_start_matches('#').trim();
            let slug: String = heading
                .to_lowercase()
                .chars()
                .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
                .map(|c| if c == ' ' { '-' } else { c })
                .collect();
            out.insert(slug);
        }
    }
    out
}

/// Check a link target relative to `dir`: the file exists and so does its anchor.
fn check_link(dir: &Path, target: &str, from: &str, problems: &mut Vec<String>) {
    let (file, anchor) = target.split_once('#').unwrap_or((target, ""));
    let path = if file.is_empty() {
        root().join(from)
    } else {
        dir.join(file)
    };
    if !path.exists() {
        problems.push(format!("{from}: {target}: no such file"));
    } else if !anchor.is_empty() && !anchors(&read(&path)).contains(anchor) {
        problems.push(format!("{from}: {target}: no such heading"));
    }
}

#[test]
fn every_flag_points_at_a_section_that_exists() {
    let mut problems = Vec::new();
    for f in FLAGS {
        check_link(
            &root().join("docs"),
            f.doc,
            "specgen::cli::FLAGS",
            &mut problems,
        );
    }
    assert!(problems.is_empty(), "{problems:#?}");
}

// --- Paths -----------------------------------------------------------------

/// The files whose paths are checked: the README, the guides, the tools.
fn documents() -> Vec<PathBuf> {
    let mut files = vec![root().join("README.md")];
    for dir in ["docs", "tools"] {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e != "png"))
            .collect();
        entries.sort();
        files.extend(entries);
    }
    files
}

/// What a build or a run writes, and other projects' paths named beside ours.
const NOT_OURS: &[&str] = &[
    // Built by `cargo xtask web`, `cargo mutants`, the fuzzer, the tests.
    "web/dist",
    "mutants.out",
    "fuzz/artifacts",
    "target",
    // Google Filament's tool, whose outputs tests/data/reference holds.
    "tools/specgen",
    // What wasm-bindgen writes into web/dist.
    "specgen_web.js",
    // A file inside colour-science's package.
    "colour/quality/datasets/tcs_cfi2017_5_nm.csv.gz",
];

/// The top-level entries of the repository and the folders of src/: a word
/// that starts with one of them is read as a path.
fn roots() -> (BTreeSet<String>, BTreeSet<String>) {
    let names = |dir: &Path, dirs_only: bool| -> BTreeSet<String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap())
            .filter(|e| !dirs_only || e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n != "target" && n != ".git")
            .collect()
    };
    (names(&root(), false), names(&root().join("src"), true))
}

/// The words of `text`, outside fenced code, that name a path of this
/// repository: a word that starts with a top-level entry or a folder of src/
/// (`methods/spectral/`), or a file name with a source extension quoted as
/// code (a bare `adaptation.rs`).
fn named_paths(text: &str) -> Vec<String> {
    let (top, src) = roots();
    let mut out = Vec::new();
    let mut in_fence = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
        }
        if in_fence {
            continue;
        }
        // Odd pieces between backticks are code.
        for (piece, code) in line.split('`').zip([false, true].into_iter().cycle()) {
            for word in piece.split(|c: char| {
                c.is_whitespace()
                    || matches!(
                        c,
                        '(' | ')' | '[' | ']' | '"' | '\'' | ',' | ';' | '<' | '>' | '|'
                    )
            }) {
                let word = word.trim_end_matches([':', '.']);
                if word.contains("://") || word.contains(['*', '$', '{', '…', '=']) {
                    continue;
                }
                let first = word.split('/').next().unwrap();
                let path_like = word.contains('/') && (top.contains(first) || src.contains(first));
                let file_like = code
                    && !word.contains('/')
                    && [".rs", ".md", ".py", ".js", ".html", ".toml"]
                        .iter()
                        .any(|e| word.len() > e.len() && word.ends_with(e));
                if path_like || file_like {
                    out.push(word.to_string());
                }
            }
        }
    }
    out
}

/// Every file of the repository (outside target/ and .git/), by path.
fn all_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            if name != "target" && name != ".git" && name != "node_modules" {
                all_files(&path, out);
            }
        } else {
            out.push(path);
        }
    }
}

#[test]
fn every_path_the_docs_and_tools_name_exists() {
    let mut files = Vec::new();
    all_files(&root(), &mut files);
    let mut problems = Vec::new();
    let (mut paths, mut links) = (0, 0);
    for doc in documents() {
        let from = doc.strip_prefix(root()).unwrap().display().to_string();
        let text = read(&doc);
        for word in named_paths(&text) {
            paths += 1;
            let path = word.trim_end_matches('/');
            if NOT_OURS
                .iter()
                .any(|n| path == *n || path.starts_with(&format!("{n}/")))
            {
                continue;
            }
            let exists = if word.contains('/') {
                // From the root, beside the document, or within src/.
                [
                    root(),
                    doc.parent().unwrap().to_path_buf(),
                    root().join("src"),
                ]
                .iter()
                .any(|base| base.join(path).exists())
            } else {
                files.iter().any(|f| f.file_name().unwrap() == path)
            };
            if !exists {
                problems.push(format!("{from}: {word}"));
            }
        }
        // Markdown links, with their anchors.
        for (i, _) in text.match_indices("](") {
            let target = text[i + 2..].split(')').next().unwrap();
            if !target.contains("://") && !target.starts_with("mailto:") {
                links += 1;
                check_link(doc.parent().unwrap(), target, &from, &mut problems);
            }
        }
    }
    assert!(
        paths > 100 && links > 30,
        "only {paths} paths and {links} links read"
    );
    assert!(
        problems.is_empty(),
        "paths that do not exist: {problems:#?}"
    );
}

/// docs/architecture.md's tree of the source, entry by entry.
#[test]
fn the_architecture_tree_is_the_tree() {
    let text = read(&root().join("docs/architecture.md"));
    let tree = text
        .split("## The tree")
        .nth(1)
        .and_then(|t| t.split("```text\n").nth(1))
        .and_then(|t| t.split("```").next())
        .expect("a tree");
    let mut problems = Vec::new();
    let mut stack: Vec<(usize, String)> = Vec::new();
    let mut count = 0;
    for line in tree.lines().filter(|l| !l.trim().is_empty()) {
        let indent = line.len() - line.trim_start().len();
        let names = line.trim_start().split("  ").next().unwrap();
        while stack.last().is_some_and(|(i, _)| *i >= indent) {
            stack.pop();
        }
        let parent: String = stack.iter().map(|(_, d)| d.as_str()).collect();
        for name in names.split(", ") {
            let path = format!("{parent}{name}");
            count += 1;
            if !root().join(&path).exists() {
                problems.push(path);
            }
        }
        if names.ends_with('/') {
            stack.push((indent, names.to_string()));
        }
    }
    assert!(count > 40, "only {count} entries read");
    assert!(problems.is_empty(), "the tree names: {problems:#?}");
}

// --- The public API ------------------------------------------------------------

/// The crate root's own items in a cargo-public-api listing (`pub struct
/// specgen::Config`, `pub fn specgen::generate(…) -> …`, `pub mod
/// specgen::emit`, …), by name; the items of its modules and types are not.
fn root_items(listing: &str) -> BTreeSet<String> {
    let kinds = [
        "struct", "enum", "trait", "type", "fn", "mod", "const", "static", "union",
    ];
    let mut items = BTreeSet::new();
    for line in listing.lines() {
        let words: Vec<&str> = line.split(' ').collect();
        let Some(at) = words.iter().position(|w| w.starts_with("specgen::")) else {
            continue;
        };
        if !words[..at].iter().any(|w| kinds.contains(w)) {
            continue;
        }
        let path = &words[at]["specgen::".len()..];
        let name: String = path
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !path[name.len()..].starts_with("::") {
            items.insert(name);
        }
    }
    items
}

/// docs/public-api.txt is the whole API (`.ci/run` compares it with what
/// cargo-public-api reads from the library); the architecture guide's summary
/// names every item of the crate root it lists, and nothing else.
#[test]
fn the_architecture_guide_names_the_public_api_of_the_crate_root() {
    let listing = read(&root().join("docs/public-api.txt"));
    let guide = read(&root().join("docs/architecture.md"));
    let summary = guide
        .split_once("## The public API")
        .and_then(|(_, rest)| rest.split_once("The stage modules are private"))
        .expect("docs/architecture.md summarises the public API")
        .0;
    let named: BTreeSet<String> = summary
        .split('`')
        .skip(1)
        .step_by(2)
        .filter(|w| w.chars().all(|c| c.is_alphanumeric() || c == '_'))
        .map(str::to_string)
        .collect();
    let listed = root_items(&listing);
    assert!(listed.len() > 20, "only {} root items read", listed.len());
    assert_eq!(
        listed, named,
        "docs/architecture.md against docs/public-api.txt"
    );
}
