//! Output paths never destroy what is at them (issue "Hardening, round
//! two", item 1 and 2): a device or FIFO is written into, a symbolic link
//! is followed and its target replaced (the link stays a link), two
//! outputs that are one file, or an output that is the case itself, are
//! refused before any work, and `--out -` is standard output; and no
//! refused, failed or interrupted run leaves a file, or part of one, behind
//! (issue "Hardening").

mod common;

use common::*;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::Path;

const ND_MAP: [&str; 11] =
    ["map", "--omega", "10", "--h-prime", "2.5", "--eh-range=-2:1", "--st-range", "0.1:10", "--n", "3", "--out"];

fn with(base: &[&str], more: &[&str]) -> Vec<String> {
    base.iter().chain(more).map(|s| (*s).to_owned()).collect()
}

fn run_owned(args: &[String]) -> std::process::Output {
    let v: Vec<&str> = args.iter().map(String::as_str).collect();
    run(&v)
}

fn ok(args: &[String]) -> std::process::Output {
    let o = run_owned(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}

/// Every output flag of every command, each pointed at `path`.
fn every_output_flag(path: &str) -> Vec<Vec<String>> {
    let csv = tmp("flags-map.csv").display().to_string();
    vec![
        with(&ND_MAP, &[path]),
        with(&ND_MAP, &[&csv, "--svg", path]),
        with(&["run", "--svg", path], &[]),
        with(&["run", "examples/sweep.toml", "--sweep-svg", path], &[]),
        with(&["run", "examples/sweep.toml", "--campbell-svg", path], &[]),
        with(&["run", "examples/uncertainty.toml", "--samples", "20", "--tornado-svg", path], &[]),
        with(&["transient", "--nd", "0", "--amplitude", "1e-4", "--svg", path], &[]),
    ]
}

#[test]
fn a_character_device_stays_a_device_for_every_output_flag() {
    for args in every_output_flag("/dev/null") {
        ok(&args);
        let meta = std::fs::metadata("/dev/null").unwrap();
        assert!(meta.file_type().is_char_device(), "{args:?} replaced /dev/null");
    }
}

#[test]
fn a_fifo_is_written_into_and_stays_a_fifo() {
    for (i, args) in every_output_flag("FIFO").into_iter().enumerate() {
        let fifo = tmp(&format!("out-{i}.fifo"));
        let _ = std::fs::remove_file(&fifo);
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read(&fifo).unwrap())
        };
        let args: Vec<String> =
            args.iter().map(|a| if a == "FIFO" { fifo.display().to_string() } else { a.clone() }).collect();
        ok(&args);
        let bytes = reader.join().unwrap();
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "{args:?} replaced the FIFO");
        let text = String::from_utf8(bytes).unwrap();
        assert!(text.starts_with("eh,st,w_tilde,verdict\n") || text.starts_with("<svg"), "{args:?}: {text:.40}");
    }
}

#[test]
fn a_symlink_is_followed_and_its_target_replaced_with_its_permissions() {
    for (i, args) in every_output_flag("LINK").into_iter().enumerate() {
        let target = tmp(&format!("target-{i}.out"));
        let link = tmp(&format!("link-{i}.out"));
        let _ = std::fs::remove_file(&link);
        std::fs::write(&target, "old contents").unwrap();
        std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o640)).unwrap();
        std::os::unix::fs::symlink(&target, &link).unwrap();
        let args: Vec<String> =
            args.iter().map(|a| if a == "LINK" { link.display().to_string() } else { a.clone() }).collect();
        ok(&args);
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink(), "{args:?}: the link is gone");
        let text = std::fs::read_to_string(&target).unwrap();
        assert!(text.starts_with("eh,st") || text.starts_with("<svg"), "{args:?}: the target is stale: {text:.40}");
        let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640, "{args:?}: the target's permissions");
        // No temporary file is left beside the target.
        let dir = target.parent().unwrap();
        let partial = std::fs::read_dir(dir).unwrap().filter_map(Result::ok).any(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.starts_with(&format!(".target-{i}.out.partial"))
        });
        assert!(!partial, "{args:?} left a temporary file");
    }
}

#[test]
fn a_dangling_symlink_creates_its_target() {
    let target = tmp("dangling-target.csv");
    let link = tmp("dangling.csv");
    let _ = std::fs::remove_file(&target);
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&target, &link).unwrap();
    ok(&with(&ND_MAP, &[link.to_str().unwrap()]));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert!(std::fs::read_to_string(&target).unwrap().starts_with("eh,st,w_tilde,verdict\n"));
}

#[test]
fn two_outputs_that_are_one_file_are_refused_before_any_work() {
    let real = tmp("same.csv");
    let _ = std::fs::remove_file(&real);
    let link = tmp("same-link.svg");
    let hard = tmp("same-hard.svg");
    let _ = std::fs::remove_file(&link);
    let _ = std::fs::remove_file(&hard);
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let real_s = real.display().to_string();
    // Through a link to a file that does not exist yet: nothing is created.
    let args = with(&ND_MAP, &[&real_s, "--svg", link.to_str().unwrap()]);
    let v: Vec<&str> = args.iter().map(String::as_str).collect();
    rejected(&v, &["--svg", "same file as --out"]);
    assert!(!real.exists(), "refused before any work");
    // Through a hard link and through `..`.
    std::fs::write(&real, "x").unwrap();
    std::fs::hard_link(&real, &hard).unwrap();
    let dotted = real.parent().unwrap().join("..").join(real.parent().unwrap().file_name().unwrap()).join("same.csv");
    for other in [hard.display().to_string(), dotted.display().to_string()] {
        let args = with(&ND_MAP, &[&real_s, "--svg", &other]);
        let v: Vec<&str> = args.iter().map(String::as_str).collect();
        rejected(&v, &["same file as --out"]);
    }
    assert_eq!(std::fs::read_to_string(&real).unwrap(), "x", "untouched");
    // run: every pair of its chart outputs.
    let svg = tmp("run-same.svg").display().to_string();
    rejected(&["run", "examples/sweep.toml", "--svg", &svg, "--campbell-svg", &svg], &["--campbell-svg", "--svg"]);
    rejected(&["run", "examples/sweep.toml", "--sweep-svg", &svg, "--campbell-svg", &svg], &["same file"]);
    rejected(
        &["run", "examples/uncertainty.toml", "--samples", "10", "--tornado-svg", &svg, "--svg", &svg],
        &["same file"],
    );
    assert!(!Path::new(&svg).exists());
}

#[test]
fn an_output_that_is_the_case_file_is_refused() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/sweep.toml")).unwrap();
    let case = case_with("own-case.toml", &text);
    rejected(&["run", &case, "--svg", &case], &["--svg", "case file", "destroy the input"]);
    rejected(&["run", &case, "--campbell-svg", &case], &["--campbell-svg", "case file"]);
    rejected(&["transient", &case, "--nd", "0", "--svg", &case], &["--svg", "case file"]);
    let args = vec![
        "map",
        "--case",
        &case,
        "--r-range=-1:1",
        "--frequency-range",
        "100:200",
        "--nd",
        "2",
        "--n",
        "2",
        "--out",
        &case,
    ];
    rejected(&args, &["--out", "--case file"]);
    assert_eq!(std::fs::read_to_string(&case).unwrap(), text, "the case is intact");
}

#[test]
fn out_dash_is_standard_output_and_svg_dash_is_refused() {
    let o = ok(&with(&ND_MAP, &["-"]));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("eh,st,w_tilde,verdict\n"));
    assert_eq!(text.lines().count(), 10, "header and 3 x 3 rows");
    assert!(!Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../-")).exists(), "no file named '-'");
    rejected(&["run", "--svg", "-"], &["--svg", "standard output"]);
    let csv = tmp("dash.csv").display().to_string();
    rejected(&with(&ND_MAP, &[&csv, "--svg", "-"]).iter().map(String::as_str).collect::<Vec<_>>(), &["--svg"]);
}

#[test]
fn a_folder_or_a_link_to_one_is_refused() {
    let dir = tmp("a-folder");
    std::fs::create_dir_all(&dir).unwrap();
    let link = tmp("link-to-folder");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&dir, &link).unwrap();
    rejected(&["run", "--svg", dir.to_str().unwrap()], &["--svg", "is a folder"]);
    rejected(&["run", "--svg", link.to_str().unwrap()], &["--svg", "links to the folder"]);
}

#[test]
fn run_text_fits_100_columns_and_starts_with_the_decision_on_every_example() {
    let files = seal_flutter::screen::collect(&[std::path::PathBuf::from("../../examples")]).unwrap();
    assert!(files.len() >= 15);
    // (The binary runs in the workspace's root.)
    let rel = |f: &std::path::PathBuf| f.strip_prefix("../../").unwrap().display().to_string();
    let mut cases: Vec<Vec<String>> = files.iter().map(|f| vec!["run".into(), rel(f)]).collect();
    cases.push(["run", "examples/uncertainty.toml", "--samples", "32"].map(String::from).to_vec());
    for args in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run(&args);
        assert!(o.status.success(), "{args:?}");
        let text = String::from_utf8(o.stdout).unwrap();
        for line in text.lines() {
            assert!(line.chars().count() <= 100, "{args:?}: {} columns: {line}", line.chars().count());
            assert!(line == line.trim_end(), "{args:?}: trailing blanks: {line:?}");
        }
        let first = text.lines().position(|l| l.starts_with("decision: ")).unwrap();
        assert!(first <= 4, "{args:?}: the decision comes first");
    }
}

fn nd_map(out: &str, extra: &[&str]) -> std::process::Output {
    let mut args =
        vec!["map", "--omega", "10", "--h-prime", "2.5", "--eh-range=-2:1", "--st-range", "0.1:10", "--out", out];
    args.extend_from_slice(extra);
    run(&args)
}

fn leftovers(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.contains(".partial-"))
        .collect()
}

#[test]
fn a_run_refused_after_its_solve_writes_none_of_its_files() {
    // The [sweep] line is checked after the nominal solve, and --svg was
    // once written before it: a run that fails writes no chart or report.
    let sweep = include_str!("../../../examples/sweep.toml");
    assert!(sweep.contains("speed = [4000.0, 7000.0,"));
    let case = case_with("late-sweep.toml", &sweep.replace("speed = [4000.0, 7000.0,", "speed = [4000.0, 2.0,"));
    let dir = tmp("late-refusal");
    std::fs::create_dir_all(&dir).unwrap();
    let files: Vec<String> = ["mode.svg", "sweep.svg", "campbell.svg", "report.html"]
        .iter()
        .map(|f| dir.join(f).display().to_string())
        .collect();
    for f in &files {
        let _ = std::fs::remove_file(f);
    }
    let args = |case: &str| -> Vec<String> {
        let flags = ["--svg", "--sweep-svg", "--campbell-svg", "--report"];
        let mut v = vec!["run".to_owned(), case.to_owned()];
        v.extend(flags.iter().zip(&files).flat_map(|(flag, f)| [(*flag).to_owned(), f.clone()]));
        v
    };
    let refused = args(&case);
    rejected(&refused.iter().map(String::as_str).collect::<Vec<_>>(), &["[sweep] speed", "strictly increasing"]);
    for f in &files {
        assert!(!std::path::Path::new(f).exists(), "{f} written by a failed run");
    }
    // The same with the case's own line: every file is written.
    let good = args("examples/sweep.toml");
    assert!(run(&good.iter().map(String::as_str).collect::<Vec<_>>()).status.success());
    for f in &files {
        assert!(std::fs::metadata(f).unwrap().len() > 1000, "{f}");
    }
}

#[test]
fn outputs_are_checked_before_any_work_and_never_left_partial() {
    let dir = tmp("outputs");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("m.csv");
    let csv_s = csv.display().to_string();
    // A bad --svg folder once failed only after the CSV was written.
    let o = nd_map(&csv_s, &["--svg", "/nonexistent-folder/m.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--svg"));
    assert!(!csv.exists(), "no CSV before the outputs are known to be writable");
    // --out and --svg the same file: refused, not overwritten.
    let o = nd_map(&csv_s, &["--svg", &csv_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("same file"));
    // A map above the size limit is refused unless --force, before writing.
    let o = nd_map(&csv_s, &["--n", "100000"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--force") && err.contains("GB"), "{err}");
    assert!(!csv.exists());
    // Grid ends near the overflow limit are refused instead of written as ±1.8e308.
    let o = run(&[
        "map",
        "--omega",
        "10",
        "--h-prime",
        "2.5",
        "--eh-range=-1e308:1e308",
        "--st-range",
        "0.1:10",
        "--n",
        "5",
        "--out",
        &csv_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--eh-range"));
    assert!(leftovers(csv.parent().unwrap()).is_empty());
}

#[test]
fn ctrl_c_leaves_no_partial_map() {
    let dir = tmp("ctrl-c");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("big.csv");
    let child = bin()
        .args(words("map --omega 10 --h-prime 2.5 --eh-range=-2:1 --st-range 0.1:10 --n 30000 --force --out"))
        .arg(&csv)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(600));
    let killed = std::process::Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    // 128 + SIGINT, as run exits when Ctrl-C ends it.
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(!csv.exists(), "the target was never written");
    assert!(leftovers(csv.parent().unwrap()).is_empty(), "the temporary file was removed");
}
