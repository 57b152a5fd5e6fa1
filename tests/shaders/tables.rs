//! What the language checks share: the tables they run on, the probe every
//! compiled shader evaluates, and the numbers the emitted constants must hold.

use specgen::Choice;
use specgen::Material;
use specgen::Table;
use specgen::emit::{EmitOptions, Format, emit, emit_frames};
use specgen::{
    Cmf, Config, Diagonal, DispersionModel, Frames, Method, Mode, ReferenceLine, Spectral,
};

pub(crate) fn table(config: Config) -> Table {
    specgen::generate(&config).expect("a valid configuration")
}

pub(crate) fn sized(samples: usize, mode: Mode) -> Table {
    table(Config::diagonal(samples, mode))
}

/// The spectral method with the diagonal method's observer.
fn spectral_wyman(samples: usize) -> Config {
    Config {
        samples,
        method: Method::Spectral(Spectral::default()),
        cmf: Some(Cmf::Wyman),
        ..Config::default()
    }
}

/// Configurations covering N from 3 to 32, both methods, every mode, both
/// offset models and both observers.
pub(crate) fn configs() -> Vec<Config> {
    let mut out = vec![
        Config::default(),
        Config {
            samples: 3,
            ..Config::default()
        },
        Config {
            reference_line: ReferenceLine::HeliumD,
            method: Method::Diagonal(Diagonal {
                correct: false,
                ..Diagonal::default()
            }),
            ..Config::default()
        },
    ];
    for samples in 3..=32 {
        for (i, mode) in [Mode::Gaussian, Mode::Linear].into_iter().enumerate() {
            let odd = (samples + i) % 2 == 1;
            out.push(Config {
                dispersion: if odd {
                    DispersionModel::Linear
                } else {
                    DispersionModel::Cauchy
                },
                cmf: Some(if samples % 3 == 0 {
                    Cmf::Cie1931Table5nm
                } else {
                    Cmf::Wyman
                }),
                ..Config::diagonal(samples, mode)
            });
        }
        out.push(spectral_wyman(samples));
    }
    out
}

/// The tables the compiled probes run on: small, the default, and large.
pub(crate) fn probe_tables() -> Vec<Table> {
    vec![
        sized(3, Mode::Fraunhofer),
        sized(4, Mode::Fraunhofer),
        sized(8, Mode::Gaussian),
        sized(17, Mode::Linear),
        table(spectral_wyman(6)),
        // glTF's line: the helpers' `iorGltf` is exact there.
        table(Config {
            material: Material::find("N-BK7").ok(),
            reference_line: ReferenceLine::HeliumD,
            ..Config::diagonal(5, Mode::Gaussian)
        }),
    ]
}

pub(crate) fn code(table: &Table, format: Format, snippet: bool) -> String {
    emit(
        table,
        format,
        EmitOptions {
            snippet,
            ..EmitOptions::default()
        },
    )
}

/// The colours a probe shader "fetched" for each sample: positive, different per
/// sample and per channel, so a transposed matrix or a shifted index changes the
/// result.
pub(crate) fn probe_inputs(n: usize) -> Vec<[f64; 3]> {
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
pub(crate) fn probe_expected(table: &Table) -> [f64; 4] {
    let n = table.samples.len();
    let inputs: Vec<specgen::Rgb> = probe_inputs(n).into_iter().map(specgen::Rgb).collect();
    let c = table.combine(&inputs).0;
    let o = table.offsets();
    let ior = 1.5 + (0.5 / 40.0) * o[1] + 1.6 + 0.6 * (0.5 / 20.0) * o[n - 1];
    [c[0].max(0.0), c[1].max(0.0), c[2].max(0.0), ior]
}

pub(crate) fn assert_probe(language: &str, table: &Table, got: &[f64]) {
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

pub(crate) fn vec3_list(inputs: &[[f64; 3]], constructor: &str, suffix: &str) -> String {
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

/// The float literals of emitted constants, in order (comments removed;
/// integers such as array sizes and indices skipped).
pub(crate) fn literals(text: &str) -> Vec<f64> {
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
pub(crate) fn expected_numbers(table: &Table, by_columns: bool) -> Vec<f64> {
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

pub(crate) fn assert_numbers(format: Format, by_columns: bool) {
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

pub(crate) fn column_major(table: &Table) -> Vec<f64> {
    table
        .samples
        .iter()
        .flat_map(|s| (0..3).flat_map(move |c| s.matrix.column(c)))
        .collect()
}

pub(crate) fn assert_f32_equal(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(*g as f32, *w as f32, "{what}: value {i}");
    }
}

/// Temporal sequences: M in {2, 5} frames of N in {3, 4, 8} spectral samples.
pub(crate) fn sequences() -> Vec<Frames> {
    let mut out = Vec::new();
    for frames in [2, 5] {
        for samples in [3, 4, 8] {
            let config = Config {
                method: Method::Spectral(Spectral {
                    frames,
                    ..Spectral::default()
                }),
                ..Config::spectral(samples)
            };
            out.push(specgen::generate_frames(&config).expect("a valid configuration"));
        }
    }
    out
}

pub(crate) fn frames_code(frames: &Frames, format: Format, snippet: bool) -> String {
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
pub(crate) fn counter(f: usize, m: usize) -> usize {
    f + 2 * m
}

pub(crate) fn describe(frames: &[Table]) -> String {
    format!("M = {}, N = {}", frames.len(), frames[0].samples.len())
}

/// Every frame's matrices, by columns, in the order of the flattened arrays.
pub(crate) fn frames_column_major(frames: &[Table]) -> Vec<f64> {
    frames.iter().flat_map(column_major).collect()
}

pub(crate) fn frames_offsets(frames: &[Table]) -> Vec<f64> {
    frames.iter().flat_map(Table::offsets).collect()
}

/// The probe results printed one frame per line, four numbers each, checked
/// against the library's frames.
pub(crate) fn assert_frame_probes(language: &str, frames: &[Table], got: &[f64]) {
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
pub(crate) fn expected_frame_numbers(frames: &Frames, by_columns: bool) -> Vec<f64> {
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
