//! Fuzzing as tests: mutated case files and argument vectors, run in
//! process through the same `parse` + `execute` as the binary. For every
//! input: no panic; either success with finite output (no NaN anywhere) or
//! one error line; and never a partial output file. 10 000 cases in all.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use seal_flutter::cli;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

const EXAMPLES: [&str; 5] = [
    include_str!("../../../examples/paper-fig10.toml"),
    include_str!("../../../examples/four-fin.toml"),
    include_str!("../../../examples/fe-modes.toml"),
    include_str!("../../../examples/swirl-estimate.toml"),
    include_str!("../../../examples/fe-modes-csv.toml"),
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

fn check(args: &[String], outputs: &[PathBuf]) -> Result<(), TestCaseError> {
    match execute(args) {
        Ok(text) => {
            prop_assert!(!text.contains("NaN") && !text.to_lowercase().contains(" nan"), "{args:?}: {text}");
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
        // --csv skips the critical-swirl scan, which keeps 6000 cases fast.
        let args = vec!["run".to_owned(), path.display().to_string(), if json { "--json" } else { "--csv" }.to_owned()];
        let args = if json && which != 0 { vec![args[0].clone(), args[1].clone(), "--csv".to_owned()] } else { args };
        check(&args, &[])?;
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
