//! Every terminating signal ends the program as Ctrl-C does: the temporary
//! output removed, the old output untouched, 128 + the signal's number.
//! SIGTERM, SIGHUP and SIGQUIT once left the hidden partial file of a map
//! behind (3.7 GB after two seconds); after SIGKILL, which no program can
//! catch, the next run writing to the same output removes it.

#![cfg(unix)]

mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.contains(".partial-"))
        .collect()
}

const BIG_MAP: &str = "map --omega 10 --h-prime 2.5 --eh-range=-2:1 --st-range 0.1:10 --n 30000 --force --out";

/// Starts a map far too large to finish into `csv` and waits until its
/// temporary file has data (so the signal lands mid-write).
fn start_big_map(csv: &Path) -> std::process::Child {
    let mut child = bin().args(words(BIG_MAP)).arg(csv).stderr(std::process::Stdio::piped()).spawn().unwrap();
    let dir = csv.parent().unwrap();
    let t = Instant::now();
    while t.elapsed() < Duration::from_secs(20) {
        let writing = std::fs::read_dir(dir).unwrap().flatten().any(|e| {
            e.file_name().to_string_lossy().contains(".partial-") && e.metadata().is_ok_and(|m| m.len() > 1 << 16)
        });
        if writing {
            return child;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
    panic!("the map never started writing");
}

fn signal(child: &std::process::Child, name: &str) {
    let ok = std::process::Command::new("kill").args([&format!("-{name}"), &child.id().to_string()]).status().unwrap();
    assert!(ok.success());
}

fn folder(name: &str) -> PathBuf {
    let dir = tmp(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_terminating_signal_leaves_no_partial_file_and_the_old_output_intact() {
    for (name, number) in [("TERM", 15), ("HUP", 1), ("QUIT", 3), ("INT", 2)] {
        let dir = folder(&format!("sig-{name}"));
        let csv = dir.join("m.csv");
        std::fs::write(&csv, "the old map\n").unwrap();
        let child = start_big_map(&csv);
        signal(&child, name);
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(128 + number), "SIG{name}: {err}");
        assert!(err.contains(&format!("interrupted by SIG{name}: nothing was written to")), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert_eq!(std::fs::read_to_string(&csv).unwrap(), "the old map\n", "SIG{name}");
        assert!(leftovers(&dir).is_empty(), "SIG{name}: {:?}", leftovers(&dir));
    }
}

#[test]
fn the_next_run_removes_what_a_killed_one_left_and_says_so() {
    let dir = folder("sig-KILL");
    let csv = dir.join("m.csv");
    let mut child = start_big_map(&csv);
    signal(&child, "KILL");
    child.wait().unwrap();
    let left = leftovers(&dir);
    assert_eq!(left.len(), 1, "SIGKILL cannot be caught: {left:?}");
    // A partial file of a process that still runs (this test's) is not touched.
    let alive = dir.join(format!(".m.csv.partial-{}-0", std::process::id()));
    std::fs::write(&alive, "being written").unwrap();
    // Another output's partial file is not touched either.
    let other = dir.join(".other.csv.partial-999999999-0");
    std::fs::write(&other, "x").unwrap();
    let mut args = words("map --omega 10 --h-prime 2.5 --eh-range=-2:1 --st-range 0.1:10 --n 5 --out");
    args.push(csv.to_str().unwrap());
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(&format!("removed '{}'", dir.join(&left[0]).display())), "{err}");
    assert!(err.contains("which no longer runs"), "{err}");
    let mut now = leftovers(&dir);
    now.sort();
    let mut want = vec![format!(".m.csv.partial-{}-0", std::process::id()), ".other.csv.partial-999999999-0".into()];
    want.sort();
    assert_eq!(now, want);
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 26, "the new map: a header and 25 rows");
}

#[test]
fn a_signal_during_a_run_that_writes_a_report_leaves_nothing() {
    // `run --samples` computes before it writes: a signal then ends it with
    // its code and no file at all.
    let dir = folder("sig-run");
    let html = dir.join("r.html");
    let child = bin()
        .args(["run", "examples/uncertainty.toml", "--samples", "200000", "--report"])
        .arg(&html)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(300));
    signal(&child, "TERM");
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(143), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted by SIGTERM"));
    assert!(!html.exists() && leftovers(&dir).is_empty());
}

mod fuzz {
    //! The signal class: a random terminating signal at a random moment of
    //! a long map or a long Monte Carlo with a report. Whenever it lands,
    //! the program ends with 128 + its number, the outputs that were there
    //! are as they were, and no partial file is left.

    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 12,
            failure_persistence: None,
            rng_seed: RngSeed::Fixed(0x5ea1_5167),
            ..ProptestConfig::default()
        })]

        #[test]
        fn a_signal_at_any_moment_leaves_the_outputs_as_they_were(
            which in 0..4usize,
            delay_ms in 0u64..400,
            map in any::<bool>(),
        ) {
            let (name, number) = [("TERM", 15), ("HUP", 1), ("QUIT", 3), ("INT", 2)][which];
            let dir = folder(&format!("fuzz-{name}-{delay_ms}-{map}"));
            let out = dir.join(if map { "m.csv" } else { "r.html" });
            std::fs::write(&out, "what was there\n").unwrap();
            let mut cmd = bin();
            if map {
                cmd.args(words(BIG_MAP)).arg(&out);
            } else {
                cmd.args(["run", "examples/uncertainty.toml", "--samples", "1000000", "--report"]).arg(&out);
            }
            let child = cmd.stderr(std::process::Stdio::piped()).spawn().unwrap();
            std::thread::sleep(Duration::from_millis(delay_ms));
            signal(&child, name);
            let o = child.wait_with_output().unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            // 128 + its number; or, when it landed before the program had
            // set up its handling (the first milliseconds), ended by it.
            use std::os::unix::process::ExitStatusExt;
            prop_assert!(
                o.status.code() == Some(128 + number) || o.status.signal() == Some(number),
                "{:?}: {}",
                o.status,
                err
            );
            prop_assert!(!err.contains("panicked"), "{}", err);
            prop_assert_eq!(std::fs::read_to_string(&out).unwrap(), "what was there\n");
            prop_assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
        }
    }
}
