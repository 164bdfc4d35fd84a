//! Fuzzing as tests: mutated case files and argument vectors, run in
//! process through the same `parse` + `execute` as the binary. For every
//! input: no panic; either success with finite output (no NaN anywhere) or
//! one error line; and never a partial output file. 10 000 cases in all.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use seal_flutter::cli;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

const EXAMPLES: [&str; 7] = [
    include_str!("../../../examples/paper-fig10.toml"),
    include_str!("../../../examples/four-fin.toml"),
    include_str!("../../../examples/fe-modes.toml"),
    include_str!("../../../examples/swirl-estimate.toml"),
    include_str!("../../../examples/fe-modes-csv.toml"),
    include_str!("../../../examples/sweep.toml"),
    include_str!("../../../examples/uncertainty.toml"),
];

/// Values that stress a field: extremes, non-finite, wrong types.
const VALUES: [&str; 22] = [
    "0",
    "-1",
    "1e300",
    "-1e300",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "2",
    "0.5",
    "-0.0",
    "1.0000000001",
    "\"text\"",
    "true",
    "[1.0, 2.0]",
    "[]",
    "{ a = 1 }",
    "7",
    "-7",
    "100000",
    "3.95e-3",
];

/// `cases` cases from a fixed seed, so that CI runs the same inputs every
/// time; `PROPTEST_RNG_SEED` and `PROPTEST_CASES` override both for a deeper
/// search (`PROPTEST_RNG_SEED=$RANDOM PROPTEST_CASES=100000 cargo test --test fuzz`).
fn config(cases: u32) -> ProptestConfig {
    let base = ProptestConfig::default();
    let rng_seed =
        if std::env::var_os("PROPTEST_RNG_SEED").is_some() { base.rng_seed } else { RngSeed::Fixed(0x5ea1_f1a7) };
    let cases = if std::env::var_os("PROPTEST_CASES").is_some() { base.cases } else { cases };
    ProptestConfig { cases, failure_persistence: None, rng_seed, ..base }
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("seal-flutter-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `args` in process; returns Ok(stdout) or Err(message). Panics are
/// test failures.
fn execute(args: &[String]) -> Result<String, String> {
    let caught = catch_unwind(AssertUnwindSafe(|| {
        let mut out = Vec::new();
        let r =
            cli::parse(std::iter::once("seal-flutter".to_owned()).chain(args.iter().cloned())).and_then(|c| match c {
                Some(c) => cli::execute(c, &mut out),
                None => Ok(cli::Outcome::Done),
            });
        r.map(|_| String::from_utf8(out).expect("UTF-8 output")).map_err(|e| e.to_string())
    }));
    match caught {
        Ok(r) => r,
        Err(_) => panic!("panicked on {args:?}"),
    }
}

/// The JSON keys that may be null (documented optional fields: absent for
/// ND 0, without a modal inertia, for N fins or general shapes, in a failed
/// row); a null anywhere else is a number that went missing (serde_json
/// writes NaN and ±inf as null).
const NULLABLE: &[&str] = &[
    "stability",
    "least_stable",
    "net_damping_ratio",
    "structural_damping",
    "nearest_swirl_flip",
    "range_edge",
    "log_decrement",
    "clearance",
    "tip_width",
    "cd",
    "carry_over_factor",
    "carry_over",
    "work_error_estimate",
    "kappa",
    "st",
    "damping_ratio",
    "eh",
    "p_c",
    "w_tilde",
    "p_hat_c",
    "h_prime",
    "p_hat_s",
    "condition_number",
    "p_hat_error_bound",
    "omega",
    "ratio",
    "zeta_p5",
    "zeta_p50",
    "zeta_p95",
    "w_low",
    "w_high",
    "zeta_low",
    "zeta_high",
    "w_per_sd",
    "zeta_per_sd",
    "error",
    "nd",
    "frequency",
    "work_per_cycle",
    "verdict",
    "margin",
    "unstable_modes",
    "note",
    "critical_swirl",
    "torsion_centre",
];

fn no_stray_null(v: &serde_json::Value, key: &str, args: &[String]) -> Result<(), TestCaseError> {
    match v {
        serde_json::Value::Null => prop_assert!(NULLABLE.contains(&key), "{args:?}: '{key}' is null"),
        serde_json::Value::Array(a) => {
            for x in a {
                no_stray_null(x, key, args)?;
            }
        }
        serde_json::Value::Object(o) => {
            for (k, x) in o {
                no_stray_null(x, k, args)?;
            }
        }
        _ => {}
    }
    Ok(())
}

/// Every CSV cell is a finite number, a known word or empty (an optional
/// value); never inf, NaN or a stray string.
fn csv_cells_are_data(text: &str, args: &[String]) -> Result<(), TestCaseError> {
    const WORDS: [&str; 6] = ["true", "false", "stable", "unstable", "neutral", ""];
    for line in text.lines().skip(1) {
        for cell in line.split(',') {
            let ok = WORDS.contains(&cell) || cell.starts_with('"') || cell.parse::<f64>().is_ok_and(f64::is_finite);
            prop_assert!(ok, "{args:?}: CSV cell '{cell}' in {line}");
        }
    }
    Ok(())
}

fn check(args: &[String], outputs: &[PathBuf]) -> Result<(), TestCaseError> {
    // The outputs are scratch files: none is there before the command runs.
    for p in outputs {
        let _ = std::fs::remove_file(p);
    }
    match execute(args) {
        Ok(text) => {
            prop_assert!(!text.contains("NaN") && !text.to_lowercase().contains(" nan"), "{args:?}: {text}");
            if args.iter().any(|a| a == "--json") {
                let doc: serde_json::Value =
                    serde_json::from_str(&text).map_err(|e| TestCaseError::fail(format!("{args:?}: not JSON: {e}")))?;
                no_stray_null(&doc, "", args)?;
            }
            if args.iter().any(|a| a == "--csv") {
                csv_cells_are_data(&text, args)?;
            }
            for p in outputs.iter().filter(|p| p.extension().is_some_and(|x| x == "csv") && p.exists()) {
                csv_cells_are_data(&std::fs::read_to_string(p).unwrap_or_default(), args)?;
            }
            for p in outputs {
                if p.exists() {
                    let body = std::fs::read_to_string(p).unwrap_or_default();
                    prop_assert!(!body.contains("NaN"), "{args:?}: NaN in {}", p.display());
                }
            }
        }
        Err(msg) => {
            prop_assert!(!msg.is_empty() && !msg.contains('\n'), "{args:?}: {msg:?}");
            prop_assert!(!msg.contains("NaN"), "{args:?}: {msg}");
            // A failed command writes no file, except a sweep with failed
            // points, whose rows (and figures) show the failures.
            if !msg.contains("[sweep] points failed") {
                for p in outputs {
                    prop_assert!(!p.exists(), "{args:?} failed ({msg}) but wrote {}", p.display());
                }
            }
        }
    }
    // Whatever happened, no temporary (partial) file is left behind.
    for p in outputs {
        if let Some(dir) = p.parent() {
            for e in std::fs::read_dir(dir).unwrap().flatten() {
                prop_assert!(!e.file_name().to_string_lossy().contains(".partial-"), "{args:?}: partial file left");
            }
        }
    }
    Ok(())
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the value of the n-th `key = value` line.
    Value(usize, usize),
    /// Drop the n-th line.
    Drop(usize),
    /// Duplicate the n-th line.
    Duplicate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (0..64usize, 0..VALUES.len()).prop_map(|(l, v)| Mutation::Value(l, v)),
        1 => (0..64usize).prop_map(Mutation::Drop),
        1 => (0..64usize).prop_map(Mutation::Duplicate),
    ]
}

fn mutate(text: &str, muts: &[Mutation]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for m in muts {
        let kv: Vec<usize> =
            (0..lines.len()).filter(|&i| lines[i].contains('=') && !lines[i].trim_start().starts_with('#')).collect();
        if kv.is_empty() {
            break;
        }
        match *m {
            Mutation::Value(l, v) => {
                let i = kv[l % kv.len()];
                let key = lines[i].split('=').next().unwrap_or_default().to_owned();
                lines[i] = format!("{key}= {}", VALUES[v]);
            }
            Mutation::Drop(l) => {
                lines.remove(kv[l % kv.len()]);
            }
            Mutation::Duplicate(l) => {
                let i = kv[l % kv.len()];
                let dup = lines[i].clone();
                lines.insert(i, dup);
            }
        }
    }
    lines.join("\n") + "\n"
}

proptest! {
    #![proptest_config(config(6000))]

    #[test]
    fn mutated_case_files_give_a_result_or_one_line(
        which in 0..EXAMPLES.len(),
        muts in prop::collection::vec(mutation(), 1..4),
        json in any::<bool>(),
    ) {
        let dir = scratch();
        // fe-modes-csv.toml reads its table relative to the case file.
        std::fs::write(dir.join("fe-modes.csv"), include_str!("../../../examples/fe-modes.csv")).unwrap();
        let path = dir.join(format!("case-{which}.toml"));
        std::fs::write(&path, mutate(EXAMPLES[which], &muts)).unwrap();
        // --csv skips the critical-swirl scan, which keeps 6000 cases fast;
        // the sweep runs in its JSON (CSV refuses it), the uncertainty with
        // a few samples; every case also through screen and transient now and then.
        let mut args = vec!["run".to_owned(), path.display().to_string(), if json { "--json" } else { "--csv" }.to_owned()];
        if json && which != 0 && which != 5 && which != 6 {
            args[2] = "--csv".to_owned();
        }
        if which == 6 && json {
            args.extend(["--samples".to_owned(), "4".to_owned()]);
        }
        check(&args, &[])?;
        // The sweep and the uncertainty now and then with a chart: an error
        // found late (an invalid [sweep] line, a failed sample) writes no file.
        if muts.len() == 1 && !json && (which == 5 || which == 6) {
            // In a folder of its own: the argument fuzz looks for partial
            // files beside its outputs, in parallel with this test.
            let charts = dir.join("charts");
            std::fs::create_dir_all(&charts).unwrap();
            let svg = charts.join(format!("case-{which}.svg"));
            let mut args = vec!["run".to_owned(), path.display().to_string(), "--svg".to_owned(), svg.display().to_string()];
            if which == 6 {
                args.extend(["--samples".to_owned(), "4".to_owned()]);
            }
            check(&args, &[svg])?;
        }
        if muts.len() == 1 && json {
            let screen = vec!["screen".to_owned(), path.display().to_string(), "--json".to_owned()];
            check(&screen, &[])?;
        }
        if muts.len() == 2 && json && which == 0 {
            let transient = vec!["transient".to_owned(), path.display().to_string(), "--nd".to_owned(), "1".to_owned(), "--json".to_owned()];
            check(&transient, &[])?;
        }
    }
}

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => prop::sample::select(VALUES.to_vec()).prop_map(str::to_owned),
        3 => (-1e3f64..1e3).prop_map(|x| x.to_string()),
        1 => Just("abc".to_owned()),
        1 => Just("".to_owned()),
    ]
}

proptest! {
    #![proptest_config(config(4000))]

    #[test]
    fn mutated_argument_vectors_give_a_result_or_one_line(
        cmd in 0..5usize,
        v in prop::collection::vec(number(), 6),
        flags in prop::collection::vec(any::<bool>(), 4),
    ) {
        let dir = scratch();
        let out = dir.join(format!("m-{}.csv", v.len() + cmd));
        let svg = dir.join("m.svg");
        let s = |x: &str| x.to_owned();
        let mut args: Vec<String> = match cmd {
            0 => vec![s("flow"), s("--pi-t"), v[0].clone(), s("--gamma"), v[1].clone(), s("--area-ratio"), v[2].clone()],
            1 => vec![s("point"), s("--omega"), v[0].clone(), s("--st"), v[1].clone(), s("--eh"), v[2].clone(),
                      s("--h-prime"), v[3].clone(), s("--swirl-mach"), v[4].clone()],
            2 => vec![s("critical"), s("--eh"), v[0].clone(), s("--h-prime"), v[1].clone(), s("--k"), v[2].clone()],
            3 => vec![s("map"), s("--omega"), v[0].clone(), s("--h-prime"), v[1].clone(),
                      format!("--eh-range={}:{}", v[2], v[3]), format!("--st-range={}:{}", v[4], v[5]),
                      s("--n"), s("4"), s("--out"), out.display().to_string()],
            _ => vec![s("map"), s("--case"), s("examples/four-fin.toml"), format!("--r-range={}:{}", v[0], v[1]),
                      format!("--nd-range={}:{}", v[2], v[3]), s("--n"), s("3"), s("--out"), out.display().to_string()],
        };
        if flags[0] && cmd == 1 { args.extend([s("--solver"), s("linear")]); }
        if flags[1] { args.push(s("--json")); }
        if flags[2] && cmd == 3 { args.extend([s("--svg"), svg.display().to_string()]); }
        if flags[3] { args.extend([s("--model"), s("cv")]); }
        // Run from the workspace root so relative example paths resolve.
        let _ = std::env::set_current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        check(&args, &[out, svg])?;
    }
}

/// What an output path is, before the command runs.
#[derive(Debug, Clone, Copy)]
enum Target {
    /// A name that does not exist yet.
    New,
    /// An existing regular file.
    Existing,
    /// A symbolic link to an existing file.
    Link,
    /// A symbolic link to a file that does not exist.
    Dangling,
    /// `/dev/null`.
    Device,
    /// A folder.
    Folder,
    /// A name in a folder that does not exist.
    NoFolder,
    /// The other output of the same command, through a link.
    SameThroughLink,
    /// `-` (standard output).
    Dash,
    /// A named pipe with a reader on the other end.
    Fifo,
}

const TARGETS: [Target; 10] = [
    Target::Fifo,
    Target::New,
    Target::Existing,
    Target::Link,
    Target::Dangling,
    Target::Device,
    Target::Folder,
    Target::NoFolder,
    Target::SameThroughLink,
    Target::Dash,
];

proptest! {
    #![proptest_config(config(400))]

    /// Every output flag pointed at every kind of path: the command either
    /// writes its output where the path leads (a device stays a device, a
    /// link stays a link) or refuses in one line and leaves what was there.
    #[test]
    fn output_paths_of_every_kind_never_destroy_what_is_there(
        cmd in 0..4usize,
        first in 0..TARGETS.len(),
        second in 0..TARGETS.len(),
        k in 0..u32::MAX,
    ) {
        let dir = scratch().join(format!("out-{k}"));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let make = |t: Target, name: &str, other: &std::path::Path| -> PathBuf {
            let p = dir.join(name);
            match t {
                Target::New => p,
                Target::Existing => {
                    std::fs::write(&p, "old").unwrap();
                    p
                }
                Target::Link => {
                    let target = dir.join(format!("{name}.target"));
                    std::fs::write(&target, "old").unwrap();
                    std::os::unix::fs::symlink(&target, &p).unwrap();
                    p
                }
                Target::Dangling => {
                    std::os::unix::fs::symlink(dir.join(format!("{name}.missing")), &p).unwrap();
                    p
                }
                Target::Device => PathBuf::from("/dev/null"),
                Target::Folder => {
                    std::fs::create_dir_all(&p).unwrap();
                    p
                }
                Target::NoFolder => dir.join("no-such-folder").join(name),
                Target::SameThroughLink => {
                    std::os::unix::fs::symlink(other, &p).unwrap();
                    p
                }
                Target::Dash => PathBuf::from("-"),
                Target::Fifo => {
                    assert!(std::process::Command::new("mkfifo").arg(&p).status().unwrap().success());
                    p
                }
            }
        };
        let a = make(TARGETS[first], "a.out", &dir.join("unused"));
        let b = make(TARGETS[second], "b.out", &a);
        let s = |x: &str| x.to_owned();
        let (a_s, b_s) = (a.display().to_string(), b.display().to_string());
        let args: Vec<String> = match cmd {
            0 => vec![s("map"), s("--omega"), s("10"), s("--h-prime"), s("2.5"), s("--eh-range=-2:1"),
                      s("--st-range"), s("0.1:10"), s("--n"), s("3"), s("--out"), a_s.clone(), s("--svg"), b_s.clone()],
            1 => vec![s("run"), s("examples/sweep.toml"), s("--svg"), a_s.clone(), s("--campbell-svg"), b_s.clone()],
            2 => vec![s("run"), s("examples/uncertainty.toml"), s("--samples"), s("5"), s("--tornado-svg"), a_s.clone(),
                      s("--svg"), b_s.clone()],
            _ => vec![s("map"), s("--case"), s("examples/paper-fig10.toml"), s("--r-range=-1:1"), s("--nd-range"), s("0:2"),
                      s("--n"), s("2"), s("--out"), a_s.clone()],
        };
        let _ = std::env::set_current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        use std::os::unix::fs::FileTypeExt;
        let before: Vec<Option<std::fs::Metadata>> = [&a, &b].iter().map(|p| std::fs::symlink_metadata(p).ok()).collect();
        // A FIFO's reader: opened without blocking (so a command that refuses
        // before opening the pipe does not hang the test), drained until done.
        let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let readers: Vec<_> = [(&a, TARGETS[first]), (&b, TARGETS[second])]
            .into_iter()
            .filter(|(_, t)| matches!(t, Target::Fifo))
            .map(|(p, _)| {
                use std::os::unix::fs::OpenOptionsExt;
                let mut f = std::fs::OpenOptions::new().read(true).custom_flags(0o4000).open(p).unwrap();
                let done = done.clone();
                std::thread::spawn(move || {
                    let mut buf = [0u8; 1 << 16];
                    loop {
                        match std::io::Read::read(&mut f, &mut buf) {
                            Ok(0) if done.load(std::sync::atomic::Ordering::Relaxed) => break,
                            Ok(_) => {}
                            Err(_) if done.load(std::sync::atomic::Ordering::Relaxed) => break,
                            Err(_) => std::thread::sleep(std::time::Duration::from_millis(1)),
                        }
                    }
                })
            })
            .collect();
        let result = execute(&args);
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        for r in readers {
            r.join().unwrap();
        }
        for (p, t) in [(&a, TARGETS[first]), (&b, TARGETS[second])] {
            if matches!(t, Target::Fifo) {
                prop_assert!(std::fs::symlink_metadata(p).unwrap().file_type().is_fifo(), "{args:?}: the FIFO was replaced");
            }
        }
        prop_assert!(std::fs::metadata("/dev/null").unwrap().file_type().is_char_device(), "{args:?}");
        for (p, was) in [&a, &b].iter().zip(&before) {
            if let Some(was) = was {
                let now = std::fs::symlink_metadata(p).unwrap();
                prop_assert_eq!(was.file_type().is_symlink(), now.file_type().is_symlink(), "{:?}: {}", args, p.display());
                prop_assert_eq!(was.is_dir(), now.is_dir());
            }
        }
        match result {
            Ok(_) => {
                // Where a regular file (or a link's target) was named, it now holds the output.
                for (p, t) in [(&a, TARGETS[first]), (&b, TARGETS[second])] {
                    if matches!(t, Target::Existing | Target::Link) && args.contains(&p.display().to_string()) {
                        let body = std::fs::read_to_string(p).unwrap();
                        prop_assert!(body != "old", "{:?}: {} is stale", args, p.display());
                    }
                }
            }
            Err(msg) => {
                prop_assert!(!msg.contains('\n') && !msg.is_empty(), "{args:?}: {msg:?}");
                for (p, t) in [(&a, TARGETS[first]), (&b, TARGETS[second])] {
                    if matches!(t, Target::Existing | Target::Link) {
                        prop_assert_eq!(std::fs::read_to_string(p).unwrap(), "old", "{:?}: {}", args, p.display());
                    }
                }
            }
        }
        for e in std::fs::read_dir(&dir).unwrap().flatten() {
            prop_assert!(!e.file_name().to_string_lossy().contains(".partial-"), "{args:?}: partial file left");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
