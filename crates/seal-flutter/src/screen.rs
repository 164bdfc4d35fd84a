//! Screening many seals at once (`seal-flutter screen`): every case file
//! evaluated in parallel, one row per seal with its least stable mode. A case
//! that fails to load or solve is reported in its own row and does not stop
//! the others.

use crate::case::Case;
use crate::error::UserError;
use crate::run;
use rayon::prelude::*;
use seal_linear::Verdict;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// One seal's row: its least stable mode, or the error that stopped it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScreenRow {
    /// The case file.
    pub case: String,
    /// The least stable mode's nodal diameter.
    pub nd: Option<i32>,
    /// Its frequency, Hz.
    pub frequency: Option<f64>,
    /// Its work per cycle, J (> 0 unstable).
    pub work_per_cycle: Option<f64>,
    /// Its damping ratio, with a modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// Its verdict: "stable", "neutral" or "unstable".
    pub verdict: Option<&'static str>,
    /// The stability margin −W, J: the energy the gas removes per cycle
    /// (negative when unstable).
    pub margin: Option<f64>,
    /// Every mode unstable, counted.
    pub unstable_modes: Option<usize>,
    /// The one-line error, when the case failed.
    pub error: Option<String>,
}

/// The case files named by `paths`: files as given, folders by their
/// `*.toml` and `*.json` files (sorted, not recursive).
///
/// # Errors
/// A path that does not exist, or a folder without case files.
pub fn collect(paths: &[PathBuf]) -> Result<Vec<PathBuf>, UserError> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| UserError::new(format!("cannot read folder '{}': {e}", p.display())))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.is_file() && f.extension().is_some_and(|x| x == "toml" || x == "json"))
                .collect();
            if found.is_empty() {
                return Err(UserError::new(format!(
                    "'{}' holds no case files (*.toml or *.json): nothing to screen",
                    p.display()
                )));
            }
            found.sort();
            out.extend(found);
        } else if p.is_file() {
            out.push(p.clone());
        } else {
            return Err(UserError::new(format!("'{}' is neither a case file nor a folder", p.display())));
        }
    }
    if out.is_empty() {
        return Err(UserError::new("give at least one case file or folder to screen"));
    }
    Ok(out)
}

/// Evaluates one case: its least stable mode.
pub fn screen_one(path: &Path) -> ScreenRow {
    let name = path.display().to_string();
    let failed = |e: UserError| ScreenRow {
        case: name.clone(),
        nd: None,
        frequency: None,
        work_per_cycle: None,
        damping_ratio: None,
        verdict: None,
        margin: None,
        unstable_modes: None,
        error: Some(e.to_string()),
    };
    let result = Case::load(Some(path)).and_then(|case| run::evaluate(&case, case.barotropy));
    match result {
        Err(e) => failed(e),
        Ok(r) => match run::least_stable(&r) {
            None => failed(UserError::new("the case has no mode")),
            Some(worst) => ScreenRow {
                case: name.clone(),
                nd: Some(worst.nd),
                frequency: Some(worst.frequency),
                work_per_cycle: Some(worst.work_per_cycle),
                damping_ratio: worst.damping_ratio,
                verdict: Some(worst.verdict.name()),
                margin: Some(-worst.work_per_cycle),
                unstable_modes: Some(r.modes.iter().filter(|m| m.verdict == Verdict::Unstable).count()),
                error: None,
            },
        },
    }
}

/// Every case of `files` in parallel, in the order given; `tick` is called
/// once per finished case (for a progress bar).
pub fn screen(files: &[PathBuf], tick: &(dyn Fn() + Sync)) -> Vec<ScreenRow> {
    files
        .par_iter()
        .map(|f| {
            let row = screen_one(f);
            tick();
            row
        })
        .collect()
}

/// The rows as CSV (header first; empty cells for what a failed case lacks).
pub fn to_csv(rows: &[ScreenRow]) -> String {
    let cell = |v: Option<f64>| v.map_or_else(String::new, |x| format!("{x:e}"));
    let mut o =
        String::from("case,nd,frequency_hz,work_per_cycle_j,damping_ratio,verdict,margin_j,unstable_modes,error\n");
    for r in rows {
        let quote = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
        o += &format!(
            "{},{},{},{},{},{},{},{},{}\n",
            quote(&r.case),
            r.nd.map_or_else(String::new, |n| n.to_string()),
            cell(r.frequency),
            cell(r.work_per_cycle),
            cell(r.damping_ratio),
            r.verdict.unwrap_or(""),
            cell(r.margin),
            r.unstable_modes.map_or_else(String::new, |n| n.to_string()),
            r.error.as_deref().map_or_else(String::new, quote),
        );
    }
    o
}

/// The rows as a human table.
pub fn to_text(rows: &[ScreenRow]) -> String {
    let d = |x: f64| run::digits(x, 3);
    let mut o = format!(
        "{:<40} {:>5} {:>11} {:>13} {:>12} {:>9} {:>13}  modes unstable\n",
        "case", "ND", "f (Hz)", "W (J)", "damping", "verdict", "margin -W (J)"
    );
    for r in rows {
        match &r.error {
            Some(e) => o += &format!("{:<40} error: {e}\n", r.case),
            None => {
                o += &format!(
                    "{:<40} {:>5} {:>11} {:>+13.5e} {:>12} {:>9} {:>+13.5e}  {}\n",
                    r.case,
                    r.nd.unwrap_or_default(),
                    d(r.frequency.unwrap_or_default()),
                    r.work_per_cycle.unwrap_or_default(),
                    r.damping_ratio.map_or_else(|| "-".to_owned(), |z| format!("{z:+.3e}")),
                    r.verdict.unwrap_or(""),
                    r.margin.unwrap_or_default(),
                    r.unstable_modes.unwrap_or_default(),
                );
            }
        }
    }
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    let unstable = rows.iter().filter(|r| r.verdict == Some("unstable")).count();
    o += &format!("{} seals: {unstable} unstable, {failed} failed\n", rows.len());
    o
}
