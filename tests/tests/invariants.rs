//! Invariants of the code's layout that docs/architecture.md states, tested
//! as rust-analyzer's tidy tests do (issue 40, item 6):
//!
//! - no import circle between the modules of a crate: each source file is a
//!   module, and a `crate::…` or `super::…` path in it is an edge to the
//!   longest module that path names (a parent's `mod` lines and its
//!   relative re-exports of its children are not edges: they declare, they
//!   do not depend). The circles that remain are listed, to shrink;
//! - the validated types keep their fields private;
//! - the command line (`cli/`) holds no physics constant or limit.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable folder") {
        let path = entry.expect("dir entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `text` without its comments, its string literals and its unit-test
/// module (`#[cfg(test)] mod tests { … }` at the end of a file).
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests {") {
        Some(i) => &text[..i],
        None => text,
    };
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '"' => {
                out.push('"');
                let mut escaped = false;
                for d in chars.by_ref() {
                    if d == '"' && !escaped {
                        break;
                    }
                    escaped = d == '\\' && !escaped;
                }
                out.push('"');
            }
            // A char literal such as '"' would open a string: skip it whole.
            '\'' if chars.clone().nth(1) == Some('\'') => {
                chars.next();
                chars.next();
                out.push_str("' '");
            }
            _ => out.push(c),
        }
    }
    out
}

/// Every module of the crate whose sources are in `src`, by path (`""` for
/// the crate root), with its file.
fn modules(src: &Path) -> BTreeMap<String, PathBuf> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    files
        .into_iter()
        .filter_map(|p| {
            let rel = p.strip_prefix(src).ok()?.with_extension("");
            let mut parts: Vec<String> =
                rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
            if parts.last().is_some_and(|l| l == "mod") {
                parts.pop();
            }
            if parts == ["lib"] || parts == ["main"] {
                parts.clear();
            }
            // A file that is not part of the module tree (a bin under src/bin).
            (parts.first().is_none_or(|p| p != "bin")).then(|| (parts.join("::"), p))
        })
        .collect()
}

/// The import edges between the modules of `src` (see the crate docs): a
/// path `crate::a::b`, `super::b` or, in module `m`, `c::…` for a child `c`
/// of `m`, to the longest module it names; a module's use of its own
/// ancestors (it is part of them) is not an edge.
fn edges(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mods = modules(src);
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (name, path) in &mods {
        let text = code(&std::fs::read_to_string(path).expect("readable source"));
        let own: Vec<&str> = if name.is_empty() { Vec::new() } else { name.split("::").collect() };
        let bytes = text.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            let word = bytes[i].is_ascii_lowercase() || bytes[i] == b'_';
            let first =
                i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_' || bytes[i - 1] == b':');
            if !(word && first) {
                i += 1;
                continue;
            }
            let end = text[i..]
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                .map_or(text.len(), |e| i + e);
            let segments: Vec<&str> = text[i..end].split("::").filter(|s| !s.is_empty()).collect();
            i = end.max(i + 1);
            if segments.len() < 2 {
                continue;
            }
            let mut full: Vec<&str> = match segments[0] {
                "crate" => Vec::new(),
                "super" => own[..own.len().saturating_sub(1)].to_vec(),
                child if mods.contains_key(&[own.as_slice(), &[child]].concat().join("::")) => {
                    [own.as_slice(), &[child]].concat()
                }
                _ => continue,
            };
            full.extend(&segments[1..]);
            let target = (0..=full.len()).rev().map(|k| full[..k].join("::")).find(|m| mods.contains_key(m));
            if let Some(t) = target
                && t != *name
                && !t.is_empty()
                && !name.starts_with(&format!("{t}::"))
            {
                out.entry(name.clone()).or_default().insert(t);
            }
        }
    }
    out
}

/// The strongly connected components of more than one module (Tarjan).
fn circles(edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct State<'a> {
        edges: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on.insert(v);
        let edges = s.edges;
        for w in edges.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                s.low.insert(v, s.low[v].min(lw));
            } else if s.on.contains(w) {
                let iw = s.index[w];
                s.low.insert(v, s.low[v].min(iw));
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on.remove(w);
                comp.push(w.to_owned());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let nodes: BTreeSet<&str> =
        edges.keys().map(String::as_str).chain(edges.values().flatten().map(String::as_str)).collect();
    let mut s = State {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in nodes {
        if !s.index.contains_key(v) {
            visit(&mut s, v);
        }
    }
    s.out.sort();
    s.out
}

/// The import circles still standing, per crate: a ratchet, as the long
/// files are. A circle not listed fails; a listed one that is gone must
/// leave the list. None stands: the last one (the case's study-section
/// checks, `run` and the decision, the decision and the Monte Carlo's
/// tornado) was broken by `case/sections.rs`, `evaluation` and `ranking`.
const ALLOWED_CIRCLES: &[(&str, &[&str])] = &[];

#[test]
fn the_circle_finder_finds_circles_and_only_them() {
    let e = |pairs: &[(&str, &str)]| {
        let mut m: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in pairs {
            m.entry((*a).to_owned()).or_default().insert((*b).to_owned());
        }
        m
    };
    assert!(circles(&e(&[("a", "b"), ("b", "c")])).is_empty());
    assert_eq!(circles(&e(&[("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")])), vec![vec!["a", "b", "c"]]);
    assert_eq!(code("let s = \"crate::x\"; // crate::y\nuse crate::z;"), "let s = \"\"; \nuse crate::z;");
}

#[test]
fn no_crate_has_an_import_circle_between_its_modules() {
    let mut found = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("crates"))
        .expect("crates folder")
        .filter_map(|e| Some(e.ok()?.path().join("src")))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    for src in dirs {
        let krate = src.parent().and_then(Path::file_name).expect("crate folder").to_string_lossy().into_owned();
        let graph = edges(&src);
        for comp in circles(&graph) {
            let allowed = ALLOWED_CIRCLES.iter().any(|(k, c)| *k == krate && c.iter().eq(comp.iter()));
            if !allowed {
                let lines: Vec<String> = comp
                    .iter()
                    .map(|m| {
                        let to: Vec<&str> = graph[m].iter().filter(|t| comp.contains(t)).map(String::as_str).collect();
                        format!("  {m} -> {}", to.join(", "))
                    })
                    .collect();
                found.push(format!("{krate}: modules import each other in a circle:\n{}", lines.join("\n")));
            }
        }
        for (k, c) in ALLOWED_CIRCLES.iter().filter(|(k, _)| *k == krate) {
            if !circles(&graph).iter().any(|comp| c.iter().eq(comp.iter())) {
                found.push(format!("{k}: the circle {c:?} is gone: take it off ALLOWED_CIRCLES"));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The validated types, each in its file: constructors check every field,
/// so no field is public (docs/architecture.md, "Validated types keep their
/// promises").
const VALIDATED: &[(&str, &str)] = &[
    ("crates/seal-flutter/src/case.rs", "Case"),
    ("crates/seal-flutter/src/case/modes.rs", "CaseMode"),
    ("crates/seal-linear/src/labyrinth.rs", "Labyrinth"),
    ("crates/seal-linear/src/geometry.rs", "MultiGeometry"),
    ("crates/seal-linear/src/mode.rs", "Mode"),
    ("crates/seal-linear/src/mode.rs", "GeneralShape"),
    ("crates/seal-linear/src/honeycomb.rs", "Honeycomb"),
    ("crates/seal-flow/src/steady.rs", "Gas"),
];

#[test]
fn validated_types_have_no_public_fields() {
    let mut bad = Vec::new();
    for (file, name) in VALIDATED {
        let text = std::fs::read_to_string(root().join(file)).expect("readable source");
        let head = format!("pub struct {name} {{");
        let start = text.find(&head).unwrap_or_else(|| panic!("{file}: no `{head}`"));
        let body = &text[start + head.len()..];
        let body = &body[..body.find("\n}").expect("the struct's closing brace")];
        for line in body.lines().map(str::trim_start).filter(|l| l.starts_with("pub")) {
            bad.push(format!("{file}: {name} has a public field: {line}"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Float literals the command line may hold: zero, one, and the powers of
/// ten that convert units (kB, MB, GB; mm). Anything else, a default γ or a
/// limit, lives in the library, where every caller shares it.
const CLI_NUMBERS: &[&str] = &["0.0", "1.0", "1e3", "1e6", "1e9", "1e-3"];

#[test]
fn the_command_line_holds_no_physics_constant_or_limit() {
    let mut files = Vec::new();
    rust_files(&root().join("crates/seal-flutter/src/cli"), &mut files);
    files.sort();
    let mut bad = Vec::new();
    for f in files {
        let text = code(&std::fs::read_to_string(&f).expect("readable source"));
        for (n, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("const ") || line.contains(" const ") {
                bad.push(format!("{}:{}: a constant: {}", f.display(), n + 1, line.trim()));
            }
            // Float literals: digits with a '.' or an exponent.
            let b = line.as_bytes();
            let mut i = 0;
            while i < b.len() {
                let starts = b[i].is_ascii_digit()
                    && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.'));
                if !starts {
                    i += 1;
                    continue;
                }
                let mut j = i;
                while j < b.len()
                    && (b[j].is_ascii_alphanumeric()
                        || b[j] == b'.'
                        || b[j] == b'_'
                        || (b[j] == b'-' && b[j - 1] == b'e'))
                {
                    j += 1;
                }
                let lit = &line[i..j];
                let float = lit.contains('.') && !lit.ends_with('.')
                    || lit.contains('e') && lit.chars().all(|c| c.is_ascii_digit() || "e-.".contains(c));
                if float && !CLI_NUMBERS.contains(&lit) {
                    bad.push(format!("{}:{}: the number {lit}: {}", f.display(), n + 1, line.trim()));
                }
                i = j;
            }
        }
    }
    assert!(bad.is_empty(), "move these to the library:\n{}", bad.join("\n"));
}
