use super::*;
use crate::emit::{EmitOptions, Format};
use crate::judge::eval::EvalOptions;
use crate::judge::plot;
use crate::judge::preview::PreviewOptions;
use crate::{Cmf, Config, Method, MethodKind};

fn request(args: &[&str]) -> Result<Request, Stop> {
    parse(std::iter::once("specgen").chain(args.iter().copied()))
}

fn refused(args: &[&str]) -> String {
    match request(args) {
        Err(Stop::Refused(line)) => line,
        other => panic!("{args:?} was not refused: {other:?}"),
    }
}

fn config(args: &[&str]) -> Config {
    match request(args) {
        Ok(Request::Table(table)) => table.config,
        other => panic!("{args:?}: {other:?}"),
    }
}

#[test]
fn the_defaults_are_the_librarys() {
    let Ok(Request::Table(table)) = request(&[]) else {
        panic!("no table")
    };
    assert_eq!(table.config, Config::default());
    assert_eq!(table.format, Format::Text);
    assert_eq!(table.options, EmitOptions::default());
    assert!(table.args.is_empty());
    assert_eq!(config(&["--method", "spectral"]), Config::spectral(4));
    let Ok(Request::Eval(eval)) = request(&["eval"]) else {
        panic!("no eval")
    };
    assert_eq!(eval.options, EvalOptions::default());
    assert_eq!(eval.format, ReportFormat::Text);
    let Ok(Request::Plot(p)) = request(&["plot"]) else {
        panic!("no plot")
    };
    assert_eq!(p.size, plot::DEFAULT_SIZE);
    let Ok(Request::Preview(p)) = request(&["preview"]) else {
        panic!("no preview")
    };
    assert_eq!(p.options, PreviewOptions::default());
}

#[test]
fn each_scope_has_each_name_once() {
    for &scope in vocabulary::EVERY {
        let mut longs = Vec::new();
        let mut shorts = Vec::new();
        for f in flags(scope) {
            longs.extend(std::iter::once(f.key).chain(f.alias));
            shorts.extend(f.short);
        }
        let count = longs.len();
        longs.sort();
        longs.dedup();
        assert_eq!(longs.len(), count, "{scope:?}: {longs:?}");
        let count = shorts.len();
        shorts.sort();
        shorts.dedup();
        assert_eq!(shorts.len(), count, "{scope:?}: {shorts:?}");
    }
    // clap's own checks of every command.
    command::specgen().debug_assert();
}

#[test]
fn every_flag_is_described() {
    for f in FLAGS {
        assert!(!f.label.is_empty() && !f.help.is_empty(), "{}", f.key);
        assert!(f.help.ends_with('.') || f.help.ends_with(')'), "{}", f.key);
        assert!(
            f.doc.split('#').next().unwrap().ends_with(".md"),
            "{}",
            f.key
        );
        let switch = matches!(f.parser, Some(values::Value::Switch(_)));
        assert_eq!(f.kind == Kind::Switch, switch, "{}", f.key);
        assert_eq!(f.kind == Kind::Switch, f.value_name.is_empty(), "{}", f.key);
        assert_eq!(f.kind == Kind::Choice, f.choices().is_some(), "{}", f.key);
        if f.group == Group::Constants {
            assert_eq!(f.scopes, vocabulary::EVERY, "{}", f.key);
        }
        if let (Some(choices), Some(default)) = (f.choices(), f.default) {
            assert!(choices.iter().any(|c| c == default), "{}", f.key);
        }
    }
}

#[test]
fn a_flag_of_the_other_method_is_refused_everywhere() {
    let cases: &[(&str, &[&str], &str)] = &[
        ("spectral", &["--no-correct"], "--no-correct"),
        ("spectral", &["-c"], "--no-correct"),
        ("spectral", &["--mode", "gaussian"], "--mode"),
        ("spectral", &["--mode", "fraunhofer"], "--mode"),
        ("spectral", &["--min", "400"], "--min"),
        ("spectral", &["-e", "700"], "--max"),
        ("diagonal", &["--basis", "mallett2019"], "--basis"),
        ("diagonal", &["--frames", "1"], "--frames"),
    ];
    for &(method, flag, name) in cases {
        let expected_start = format!("invalid {name} for --method {method}: ");
        let mut args = vec!["--method", method];
        args.extend(flag);
        // Before or after --method.
        for args in [args.clone(), [flag, &["--method", method]].concat()] {
            let line = refused(&args);
            assert!(line.starts_with(&expected_start), "{args:?}: {line}");
            assert!(line.ends_with(" only)"), "{line}");
            for sub in ["eval", "plot", "preview"] {
                let with_sub = [&[sub][..], &args].concat();
                assert_eq!(refused(&with_sub), line, "{with_sub:?}");
            }
            let compare = refused(&["preview", "--compare", &args.join(" ")]);
            assert_eq!(compare, format!("invalid --compare: {line}"));
        }
        let pairs: Vec<(&str, &str)> = vec![
            ("method", method),
            (&name[2..], if flag.len() > 1 { flag[1] } else { "" }),
        ];
        assert!(options(pairs).unwrap_err().starts_with(&expected_start));
    }
    // Without --method the diagonal method refuses the spectral method's flags.
    assert!(refused(&["--frames", "4"]).starts_with("invalid --frames for --method diagonal: "));
}

#[test]
fn the_settings_of_a_method_reach_it() {
    let Method::Diagonal(d) = config(&["-m", "linear", "-s", "400", "-e", "700", "-c"]).method
    else {
        panic!("not diagonal")
    };
    assert_eq!(
        (d.mode, d.range.min_nm, d.range.max_nm, d.correct),
        (crate::Mode::Linear, 400.0, 700.0, false)
    );
    let spectral = config(&["--method", "spectral", "--basis", "fitted", "--frames", "8"]);
    let Method::Spectral(s) = spectral.method else {
        panic!("not spectral")
    };
    assert_eq!((s.basis, s.frames), (Some(crate::Basis::Fitted), 8));
    assert_eq!(spectral.cmf(), MethodKind::Spectral.default_cmf());
    // The basis follows the working space unless given.
    let wide = config(&["--method", "spectral", "--colour-space", "rec2020"]);
    assert_eq!(
        wide.basis(),
        Some(crate::Basis::default_for(&wide.colour_space))
    );
    // The reference tool's flags: Fraunhofer ignores the range it is given.
    assert_eq!(
        config(&[
            "-n",
            "4",
            "--mode",
            "fraunhofer",
            "--min",
            "420",
            "--max",
            "680"
        ]),
        Config::default()
    );
}

#[test]
fn the_defaults_that_follow_another_setting_are_the_librarys() {
    // The observer follows the method, the basis the working space, in the
    // library: the flags and a Config written out agree.
    let spectral = Config {
        method: Method::Spectral(crate::Spectral::default()),
        ..Config::default()
    };
    assert_eq!(config(&["--method", "spectral"]), spectral);
    assert_eq!(spectral.cmf(), Cmf::Cie1931);
    assert_eq!(
        config(&["-n", "8", "--method", "spectral", "--frames", "4"]),
        Config::spectral(8).with_frames(4)
    );
    let wide = config(&["--method", "spectral", "--colour-space", "rec2020"]);
    assert_eq!(
        wide,
        Config {
            colour_space: crate::ColourSpace::Rec2020,
            ..spectral.clone()
        }
    );
    // A choice given is kept as given, and resolves to the same.
    let chosen = config(&[
        "--method",
        "spectral",
        "--cmf",
        "cie1931",
        "--basis",
        "mallett2019",
    ]);
    assert_ne!(chosen, spectral);
    assert_eq!(
        (chosen.cmf(), chosen.basis()),
        (spectral.cmf(), spectral.basis())
    );
    assert_eq!(config(&["--method", "diagonal"]).cmf(), Cmf::Wyman);
}

#[test]
fn the_last_observer_flag_wins() {
    assert_eq!(
        config(&["--cmf", "cie1964", "-l"]).cmf(),
        Cmf::Cie1931Table5nm
    );
    assert_eq!(config(&["-l", "--cmf", "cie1964"]).cmf(), Cmf::Cie1964);
    assert_eq!(config(&["-l", "-a"]).cmf(), Cmf::Wyman);
    assert_eq!(
        config(&["-a", "-l", "-a", "-l"]).cmf(),
        Cmf::Cie1931Table5nm
    );
    assert_eq!(config(&["-a", "--method", "spectral"]).cmf(), Cmf::Wyman);
    let lut = options([("cmf", "cie1964"), ("lut", "1"), ("analytic", "false")]).unwrap();
    assert_eq!(lut.config.cmf(), Cmf::Cie1931Table5nm);
    assert_eq!(lut.args, ["--cmf", "cie1931-5nm"]);
}

#[test]
fn options_read_as_their_flags() {
    let o = options([
        ("n", "8"),
        ("method", "spectral"),
        ("material", "bk7"),
        ("frames", "16"),
        ("snippet", "true"),
        ("debug", "0"),
        ("format", "wgsl"),
        ("n", "12"),
    ])
    .unwrap();
    assert_eq!(o.config.samples, 12, "the last value wins");
    assert_eq!(o.config.method.frames(), 16);
    assert_eq!(o.config.material.map(|m| m.name), Some("N-BK7"));
    assert_eq!(
        (o.format, o.options.snippet, o.options.debug),
        (Format::Wgsl, true, false)
    );
    assert_eq!(
        o.args,
        [
            "--n",
            "12",
            "--method",
            "spectral",
            "--material",
            "N-BK7",
            "--frames",
            "16",
            "--format",
            "wgsl",
            "--snippet"
        ]
    );
    let same = match request(&o.args.iter().map(String::as_str).collect::<Vec<_>>()) {
        Ok(Request::Table(t)) => t,
        other => panic!("{other:?}"),
    };
    assert_eq!((same.config, same.args), (o.config, o.args));
    assert_eq!(
        options([("samples", "5"), ("mode", "linear")])
            .unwrap()
            .args[..2],
        ["--n", "5"]
    );
}

#[test]
fn options_refuse_as_the_command_line() {
    let refusal = |pairs: &[(&str, &str)]| options(pairs.iter().copied()).unwrap_err();
    assert_eq!(
        refusal(&[("n", "2")]),
        refused(&["--n", "2"]),
        "a bad value reads as the command line's"
    );
    assert_eq!(
        refusal(&[("n", "")]),
        "invalid value '' for '--n <INT>': expected an integer from 3 to 1024"
    );
    assert_eq!(
        refusal(&[("snippet", "yes")]),
        "unexpected value 'yes' for '--snippet' found; no more were expected"
    );
    for key in [
        "bogus",
        "output",
        "list-materials",
        "help",
        "version",
        "",
        "-n",
        "a b",
    ] {
        let line = refusal(&[(key, "1")]);
        assert!(
            line.starts_with("unexpected argument '--"),
            "{key:?}: {line}"
        );
    }
    assert!(refusal(&[("snipet", "")]).ends_with("(did you mean '--snippet'?)"));
    assert!(refusal(&[("material", &"x".repeat(100))]).contains(&format!("'{}…'", "x".repeat(40))));
}

#[test]
fn list_materials_takes_text_or_json() {
    let Ok(Request::ListMaterials { format, .. }) = request(&["--list-materials", "-f", "json"])
    else {
        panic!("no list")
    };
    assert_eq!(format, Format::Json);
    assert_eq!(
        refused(&["--list-materials", "-f", "glsl"]),
        "invalid --format for --list-materials: 'glsl' (allowed: text, json)"
    );
}

#[test]
fn help_and_version_stop_before_any_work() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["eval", "--help"],
        &["--version"],
    ] {
        match request(args) {
            Err(Stop::Help { text, .. }) => assert!(text.contains("specgen"), "{args:?}"),
            other => panic!("{args:?}: {other:?}"),
        }
    }
}

#[test]
fn words_split_on_space_and_keep_quoted_names() {
    assert_eq!(
        command_line::split_words(" -n 8  --material 'fused quartz' --x \"\"").unwrap(),
        ["-n", "8", "--material", "fused quartz", "--x", ""]
    );
    assert_eq!(command_line::split_words("-n 'open"), None);
    assert!(command_line::split_words("   ").unwrap().is_empty());
}

#[test]
fn a_number_flag_alone_reads_and_refuses_as_the_command_line() {
    use crate::judge::TaaOptions;
    let defaults = TaaOptions::default();
    assert_eq!(number(Scope::Eval, "alpha", None), Ok(defaults.alpha));
    assert_eq!(number(Scope::Eval, "gamma", None), Ok(defaults.gamma));
    assert_eq!(number(Scope::Eval, "gamma", Some("0.25")), Ok(0.25));
    for (key, value) in [
        ("alpha", "0"),
        ("alpha", "1.5"),
        ("gamma", "9"),
        ("gamma", "x"),
    ] {
        assert_eq!(
            number(Scope::Eval, key, Some(value)).unwrap_err(),
            refused(&["eval", "--taa", &format!("--{key}"), value]),
            "--{key} {value}"
        );
    }
}

/// Keys worth trying: every key and alias of an options object, and names
/// that are not (near misses, other scopes' flags, a key with `=` or a space).
fn trial_keys() -> Vec<String> {
    let mut keys: Vec<String> = flags(Scope::Options)
        .flat_map(|f| std::iter::once(f.key).chain(f.alias))
        .map(String::from)
        .collect();
    keys.extend(
        [
            "",
            "bogus",
            "output",
            "data",
            "layout",
            "list-materials",
            "help",
            "version",
            "-n",
            "a b",
            "snipet",
            "sample",
            "colour",
            "primarie",
            "n=4",
            "snippet=x",
            "mode=",
            "é",
            "N",
            "taa",
            "cmf\n",
            "debu",
            "whit",
        ]
        .map(String::from),
    );
    keys
}

/// Values worth trying: every name a flag of an options object takes, its
/// defaults, and bounds, non-numbers, control characters and long text.
fn trial_values() -> Vec<String> {
    let mut values: Vec<String> = flags(Scope::Options)
        .flat_map(|f| {
            f.choices()
                .unwrap_or_default()
                .into_iter()
                .chain(f.default.map(String::from))
        })
        .collect();
    values.extend(
        [
            "",
            "true",
            "false",
            "1",
            "0",
            "yes",
            "2",
            "3",
            "8",
            "1025",
            "-1",
            "4\n5",
            "a\u{7}b",
            " 8",
            "8 ",
            "1e-20",
            "380",
            "700",
            "1e5",
            "nan",
            "inf",
            "-inf",
            "0.5",
            "bk7",
            "FUSED QUARTZ",
            "fused quartz",
            "rec709",
            "p3",
            "0.68,0.32,0.265,0.69,0.15,0.06",
            "0.3127,0.329",
            "0,0,0,0,0,0",
            "1,2",
            "x=y",
            "--n",
            "-",
            "é",
            "é\u{301}",
        ]
        .map(String::from),
    );
    values.push("x".repeat(100));
    values.sort();
    values.dedup();
    values
}

#[test]
fn the_options_parser_reads_and_refuses_every_pair_as_clap() {
    let (keys, values) = (trial_keys(), trial_values());
    let mut cases = 0;
    for key in &keys {
        for value in &values {
            let pair = [(key, value)];
            assert_eq!(options(pair), options_by_clap(pair), "{pair:?}");
            cases += 1;
        }
    }
    // Two to five pairs at a time, drawn by a fixed linear congruential
    // sequence; with the pairs that conflict or need another spelt out.
    let mut state: u64 = 0x5eed;
    let mut next = |n: usize| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as usize % n
    };
    let mut sets: Vec<Vec<(String, String)>> = (0..4000)
        .map(|_| {
            let len = 2 + next(4);
            (0..len)
                .map(|_| {
                    (
                        keys[next(keys.len())].clone(),
                        values[next(values.len())].clone(),
                    )
                })
                .collect()
        })
        .collect();
    let primaries = "0.68,0.32,0.265,0.69,0.15,0.06";
    for set in [
        &[("primaries", primaries), ("colour-space", "srgb")][..],
        &[("colour-space", "srgb"), ("primaries", primaries)],
        &[("colour-space", "x"), ("primaries", primaries)],
        &[("white", "0.3127,0.329")],
        &[("white", "0.3127,0.329"), ("colour-space", "srgb")],
        &[
            ("white", "0.3127,0.329"),
            ("primaries", primaries),
            ("colour-space", "p3"),
        ],
        &[
            ("primaries", primaries),
            ("colour-space", "srgb"),
            ("primaries", primaries),
        ],
        &[
            ("white", "0.3,0.3"),
            ("primaries", primaries),
            ("white", "0.3127,0.329"),
        ],
        &[
            ("lut", "1"),
            ("cmf", "cie1964"),
            ("analytic", ""),
            ("lut", "true"),
        ],
        &[("n", "8"), ("samples", "6"), ("n", "x"), ("bogus", "1")],
    ] {
        sets.push(
            set.iter()
                .map(|&(k, v)| (k.to_string(), v.to_string()))
                .collect(),
        );
    }
    for set in &sets {
        let pairs = || set.iter().map(|(k, v)| (k, v));
        assert_eq!(options(pairs()), options_by_clap(pairs()), "{set:?}");
        cases += 1;
    }
    assert!(cases > 5000, "{cases} cases");
}

#[test]
fn a_number_alone_reads_and_refuses_as_clap() {
    for key in ["alpha", "gamma", "phase", "ior-jitter"] {
        let flag = flag(Scope::Eval, key).unwrap();
        for value in trial_values()
            .iter()
            .map(String::as_str)
            .chain(["0.25", "0.99", "1e0"])
        {
            let by_clap = command::single(flag)
                .try_get_matches_from([format!("--{key}={value}")])
                .map(|m| m.get_one::<String>(key).unwrap().clone())
                .map_err(|e| message::one_line(&e));
            let by_clap = by_clap.map(|v| v.parse::<f64>().unwrap());
            assert_eq!(
                number(Scope::Eval, key, Some(value)),
                by_clap,
                "--{key}={value}"
            );
        }
    }
}
