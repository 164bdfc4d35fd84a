//! Tidy checks (in the spirit of rust-analyzer's `tidy.rs`): the repository is
//! self-contained and can be checked out on every platform.
//!
//! - No file points outside the repository: every relative path that climbs
//!   with `../` must, resolved from the file's own folder, stay inside it.
//! - No file or folder name is reserved on Windows (`aux`, `con`, `nul`,
//!   `prn`, `com1`…`com9`, `lpt1`…`lpt9`, with or without an extension).

use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// Every file of the repository except build output and git's own data.
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable folder") {
        let path = entry.expect("dir entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default().to_owned();
        if path.is_dir() {
            // Build output, git's data, virtual environments and Python caches.
            if name == "target"
                || name == ".git"
                || name == "proptest-regressions"
                || name.starts_with(".venv")
                || name == "__pycache__"
                || name == ".pytest_cache"
            {
                continue;
            }
            out.push(path.clone());
            files(&path, out);
        } else {
            out.push(path);
        }
    }
}

/// Lexically normalises `base/rel`; `None` when it climbs above `root`.
fn resolve(root: &Path, base: &Path, rel: &str) -> Option<PathBuf> {
    let mut parts: Vec<Component<'_>> = Vec::new();
    let rel_base = base.strip_prefix(root).ok()?;
    let joined = rel_base.join(rel);
    for c in joined.components() {
        match c {
            Component::ParentDir => {
                parts.pop()?;
            }
            Component::CurDir => {}
            other => parts.push(other),
        }
    }
    Some(parts.iter().collect())
}

/// The relative paths starting with `../` in `text`.
fn climbing_paths(text: &str) -> Vec<&str> {
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while let Some(pos) = text[i..].find("../") {
        let start = i + pos;
        // Only a path that starts here (not `a/../b` in the middle of a word).
        let prev = if start == 0 { b' ' } else { bytes[start - 1] };
        let mut end = start;
        while end < bytes.len() && (bytes[end].is_ascii_alphanumeric() || b"./_-".contains(&bytes[end])) {
            end += 1;
        }
        if !(prev.is_ascii_alphanumeric() || prev == b'/' || prev == b'.') {
            found.push(&text[start..end]);
        }
        i = end.max(start + 3);
    }
    found
}

fn is_reserved(name: &str) -> bool {
    let stem = name.split('.').next().unwrap_or_default().to_ascii_lowercase();
    matches!(stem.as_str(), "aux" | "con" | "nul" | "prn")
        || ((stem.starts_with("com") || stem.starts_with("lpt"))
            && stem.len() == 4
            && stem.as_bytes()[3].is_ascii_digit()
            && stem.as_bytes()[3] != b'0')
}

#[test]
fn the_checks_themselves_work() {
    assert!(is_reserved("aux.rs") && is_reserved("CON") && is_reserved("com1.txt") && is_reserved("lpt9"));
    assert!(!is_reserved("auxiliary.rs") && !is_reserved("com0") && !is_reserved("console.rs"));
    let r = Path::new("/repo");
    assert_eq!(resolve(r, Path::new("/repo/crates/a/src"), "../../../examples/x.toml"), Some("examples/x.toml".into()));
    assert_eq!(resolve(r, Path::new("/repo/benches"), "../../outside/x.py"), None);
    let outside = ["..", "/", "..", "/shared/x.md"].concat();
    assert_eq!(climbing_paths(&format!("see `{outside}` and a/../b")), vec![outside.as_str()]);
}

#[test]
fn no_path_leaves_the_repository() {
    let root = root();
    let mut all = Vec::new();
    files(&root, &mut all);
    let mut bad = Vec::new();
    for path in all.iter().filter(|p| p.is_file()) {
        let Ok(text) = std::fs::read_to_string(path) else { continue };
        // Cargo.lock holds no paths; this file holds examples of bad ones.
        if path.file_name().is_some_and(|n| n == "Cargo.lock" || n == "tidy.rs") {
            continue;
        }
        let base = path.parent().expect("file in a folder");
        for rel in climbing_paths(&text) {
            if resolve(&root, base, rel).is_none() {
                bad.push(format!("{}: {rel}", path.strip_prefix(&root).unwrap_or(path).display()));
            }
        }
    }
    assert!(bad.is_empty(), "paths that leave the repository (a clone does not have them):\n{}", bad.join("\n"));
}

#[test]
fn no_file_name_is_reserved_on_windows() {
    let root = root();
    let mut all = Vec::new();
    files(&root, &mut all);
    let bad: Vec<String> = all
        .iter()
        .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(is_reserved))
        .map(|p| p.strip_prefix(&root).unwrap_or(p).display().to_string())
        .collect();
    assert!(bad.is_empty(), "names Windows cannot check out: {bad:?}");
}

/// The README's `cargo run --release` needs exactly one binary among the
/// workspace's default members (the root manifest is virtual, so cargo picks
/// from them), and a plain `cargo test` must run the product's tests.
#[test]
fn a_plain_cargo_run_has_one_binary_and_cargo_test_runs_the_product() {
    let root = root();
    let manifest: toml::Table = std::fs::read_to_string(root.join("Cargo.toml")).unwrap().parse().unwrap();
    let members = manifest["workspace"]["default-members"].as_array().expect("workspace.default-members");
    let members: Vec<&str> = members.iter().map(|m| m.as_str().unwrap()).collect();
    assert!(members.contains(&"crates/seal-flutter"), "{members:?}");
    let with_binaries: Vec<&str> = members
        .iter()
        .copied()
        .filter(|m| {
            let dir = root.join(m);
            let cargo = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
            dir.join("src/main.rs").exists() || dir.join("src/bin").exists() || cargo.contains("[[bin]]")
        })
        .collect();
    assert_eq!(with_binaries, ["crates/seal-flutter"], "binaries among the default members");
}

/// A machine timing in a doc comment (`~75 ns`, `2.5 µs`, `8 ms`), if any:
/// the README's speed table is the one place for timings, re-measured in
/// one run; rustdoc that quotes them goes stale on the next machine.
fn timing_in(line: &str) -> Option<&str> {
    let doc = line.trim_start();
    if !(doc.starts_with("///") || doc.starts_with("//!")) {
        return None;
    }
    for unit in [" ns", " µs", " ms", "ns)", "µs)"] {
        let mut from = 0;
        while let Some(at) = doc[from..].find(unit) {
            let at = from + at;
            let before = doc[..at].trim_end_matches(' ');
            let after = doc[at + unit.len()..].chars().next();
            let word_ends = unit.ends_with(')') || after.is_none_or(|c| !c.is_alphanumeric());
            if before.chars().next_back().is_some_and(|c| c.is_ascii_digit()) && word_ends {
                return Some(doc);
            }
            from = at + unit.len();
        }
    }
    None
}

#[test]
fn no_machine_timings_in_rustdoc() {
    assert!(timing_in("/// costs ~75 ns on this machine").is_some());
    assert!(timing_in("//! (10 000 fins in 2.5 ms)").is_some());
    assert!(timing_in("/// Ω ≈ 22, ns = 3").is_none() && timing_in("let t = 5; // 5 ms").is_none());
    assert!(timing_in("/// 3 nsamples").is_none());
    let root = root();
    let mut all = Vec::new();
    files(&root.join("crates"), &mut all);
    let mut bad = Vec::new();
    for path in all.iter().filter(|p| p.extension().is_some_and(|e| e == "rs")) {
        let Ok(text) = std::fs::read_to_string(path) else { continue };
        for (n, line) in text.lines().enumerate() {
            if let Some(doc) = timing_in(line) {
                bad.push(format!("{}:{}: {doc}", path.strip_prefix(&root).unwrap_or(path).display(), n + 1));
            }
        }
    }
    assert!(bad.is_empty(), "timings in rustdoc (they belong in the README's speed table):\n{}", bad.join("\n"));
}

#[test]
fn the_embedded_default_case_is_examples_paper_fig10() {
    // The crate embeds its own copy (a published crate cannot reach outside
    // its folder); the README and users read examples/paper-fig10.toml.
    let root = root();
    let embedded = std::fs::read_to_string(root.join("crates/seal-flutter/src/default_case.toml")).unwrap();
    let example = std::fs::read_to_string(root.join("examples/paper-fig10.toml")).unwrap();
    assert_eq!(embedded, example, "copy examples/paper-fig10.toml to crates/seal-flutter/src/default_case.toml");
}

#[test]
fn every_published_crate_has_its_readme_and_stays_inside_its_folder() {
    // cargo publish packages a crate's own folder only.
    let root = root();
    for krate in
        ["seal-flow", "seal-calibrate", "seal-analytic", "seal-linear", "seal-transient", "seal-plot", "seal-flutter"]
    {
        let dir = root.join("crates").join(krate);
        let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        assert!(manifest.contains("readme = \"README.md\""), "{krate}: readme");
        assert!(dir.join("README.md").is_file(), "{krate}: README.md");
        let mut srcs = Vec::new();
        files(&dir.join("src"), &mut srcs);
        for f in srcs.iter().filter(|f| f.extension().is_some_and(|e| e == "rs")) {
            let text = std::fs::read_to_string(f).unwrap();
            for (i, _) in text.match_indices("include_str!(\"") {
                let rel = &text[i + 14..];
                assert!(!rel.starts_with("../../"), "{}: includes a file outside its crate", f.display());
            }
        }
    }
}

/// Source files over [`MAX_FILE_LINES`] lines and functions over
/// [`MAX_FN_LINES`], each with the length it may not exceed: a ratchet.
/// Issue 40 split them by concept until both lists were empty; no entry may
/// join them (split the file or the function instead).
const MAX_FILE_LINES: usize = 600;
const MAX_FN_LINES: usize = 120;
const LONG_FILES: &[(&str, usize)] = &[];
const LONG_FNS: &[(&str, &str, usize)] = &[];

/// Every function of `text` (rustfmt's layout: the closing brace at the
/// signature's indent) as (name, lines from signature to closing brace).
fn functions(text: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let body = line.trim_start();
        let indent = &line[..line.len() - body.len()];
        let rest = ["pub(crate) ", "pub(super) ", "pub "].iter().find_map(|p| body.strip_prefix(p)).unwrap_or(body);
        let rest = rest.strip_prefix("const ").unwrap_or(rest);
        let Some(sig) = rest.strip_prefix("fn ") else { continue };
        if line.trim_end().ends_with(';') {
            continue;
        }
        let name: String = sig.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        let close = format!("{indent}}}");
        if let Some(end) = lines[i..].iter().position(|l| *l == close) {
            out.push((name, end + 1));
        }
    }
    out
}

/// The Rust sources of every crate's `src` (and xtask's), relative to the root.
fn sources() -> Vec<(String, String)> {
    let root = root();
    let mut all = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root.join("crates")).unwrap().map(|e| e.unwrap().path()).collect();
    dirs.push(root.join("xtask"));
    for dir in dirs.iter().map(|d| d.join("src")).filter(|d| d.is_dir()) {
        let mut found = Vec::new();
        files(&dir, &mut found);
        for f in found.into_iter().filter(|f| f.extension().is_some_and(|e| e == "rs")) {
            let rel = f.strip_prefix(&root).unwrap().display().to_string();
            all.push((rel, std::fs::read_to_string(&f).unwrap()));
        }
    }
    all.sort();
    all
}

#[test]
fn files_and_functions_fit_their_limits_or_do_not_grow() {
    let mut problems = Vec::new();
    for (path, text) in sources() {
        let n = text.lines().count();
        let cap = LONG_FILES.iter().find(|(p, _)| *p == path).map_or(MAX_FILE_LINES, |(_, c)| *c);
        if n > cap {
            problems.push(format!("{path}: {n} lines (at most {cap}: split it by concept)"));
        }
        for (name, len) in functions(&text) {
            let cap = LONG_FNS.iter().find(|(p, f, _)| *p == path && *f == name).map_or(MAX_FN_LINES, |(_, _, c)| *c);
            if len > cap {
                problems.push(format!("{path}: fn {name} is {len} lines (at most {cap})"));
            }
        }
    }
    // A listed item that now fits leaves the list (the ratchet tightens).
    let all = sources();
    for (path, _) in LONG_FILES {
        let n = all.iter().find(|(p, _)| p == path).map_or(0, |(_, t)| t.lines().count());
        if n <= MAX_FILE_LINES {
            problems.push(format!("{path}: {n} lines fits now: take it off LONG_FILES"));
        }
    }
    for (path, name, _) in LONG_FNS {
        let len = all
            .iter()
            .filter(|(p, _)| p == path)
            .flat_map(|(_, t)| functions(t))
            .filter(|(f, _)| f == name)
            .map(|(_, l)| l)
            .max()
            .unwrap_or(0);
        if len <= MAX_FN_LINES {
            problems.push(format!("{path}: fn {name} ({len} lines) fits now: take it off LONG_FNS"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // The counter itself: a two-line function, a declaration skipped.
    let f = functions("fn a() {\n}\n    pub(crate) fn b(x: u8) -> u8 {\n        x\n    }\n    fn c();\n");
    assert_eq!(f, [("a".to_owned(), 2), ("b".to_owned(), 3)]);
}
