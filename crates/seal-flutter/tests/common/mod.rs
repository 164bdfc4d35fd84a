//! What the end-to-end tests share: spawning the real binary from the
//! workspace root, JSON output, one-line refusals, scratch files.

#![allow(dead_code)]

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// The seal-flutter program, run from the workspace root.
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_seal-flutter"));
    c.current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    c
}

/// Runs the program with `args`.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("spawn seal-flutter")
}

/// Runs the program and parses its standard output as JSON (exit 0 asserted).
pub fn json(args: &[&str]) -> Value {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

/// A rejected input: exit 2, nothing on stdout, one line on stderr
/// containing every `needle`, no panic and no NaN.
pub fn rejected(args: &[&str], needles: &[&str]) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?} printed to stdout");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(!err.contains("panicked") && !err.contains("NaN"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{n}' not in: {err}");
    }
}

/// A scratch path, one folder per test binary and process.
pub fn tmp(name: &str) -> PathBuf {
    let exe = std::env::current_exe().ok().and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()));
    let dir = std::env::temp_dir().join(format!("seal-flutter-{}-{}", exe.unwrap_or_default(), std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Writes `text` to a scratch case file; returns its path.
pub fn case_with(name: &str, text: &str) -> String {
    let p = tmp(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// Runs `map` with `args` and `--out out` (exit 0 asserted); returns the CSV.
pub fn map_csv(out: &std::path::Path, args: &[&str]) -> String {
    let mut all = vec!["map"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = run(&all);
    assert!(o.status.success(), "{all:?}: {}", String::from_utf8_lossy(&o.stderr));
    std::fs::read_to_string(out).unwrap()
}

/// Every mode's `work_per_cycle` (J) of a `run --json` document, in order.
pub fn works(v: &Value) -> Vec<f64> {
    v["modes"].as_array().unwrap().iter().map(|m| m["work_per_cycle"].as_f64().unwrap()).collect()
}

/// The largest `work_per_cycle` (J) of a `run --json` document: its least stable mode's.
pub fn worst_work(v: &Value) -> f64 {
    works(v).into_iter().fold(f64::MIN, f64::max)
}

/// The `warnings` of a `--json` document that contain `needle`.
pub fn warnings_with(v: &Value, needle: &str) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_owned())
        .filter(|w| w.contains(needle))
        .collect()
}

/// A command line as typed, split at white space: `words("map --n 5")`.
pub fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}
