//! Screening many seals at once (`seal-flutter screen`): every case file
//! evaluated in parallel, one row per seal with its least stable mode. A case
//! that fails to load or solve is reported in its own row and does not stop
//! the others.

use crate::case::CaseFile;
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
    /// The seal's decision (crate::decision): "stable", "neutral" or
    /// "unstable", net of the structure's damping where the case gives it.
    pub verdict: Option<&'static str>,
    /// What decides: `aerodynamic` or `net`.
    pub criterion: Option<crate::decision::Criterion>,
    /// The least stable mode's W per unit amplitude squared (J/rad² for a
    /// rotation): with ζ, the amplitude-free measures seals are ranked by.
    pub work_per_amplitude_squared: Option<f64>,
    /// Validity warnings fired: the verdict is advisory.
    pub advisory: Option<bool>,
    /// Its net damping ratio ζ + ζ_s, when the case gives structural damping.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_damping_ratio: Option<f64>,
    /// The verdict of ζ + ζ_s, when the case gives structural damping.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_verdict: Option<&'static str>,
    /// The least stable mode's aerodynamic verdict (W > 0 unstable).
    pub aerodynamic_verdict: Option<&'static str>,
    /// The stability margin −W, J: the energy the gas removes per cycle
    /// (negative when unstable).
    pub margin: Option<f64>,
    /// The modes unstable by the criterion, counted.
    pub unstable_modes: Option<usize>,
    /// The one-line error, when the case failed.
    pub error: Option<String>,
    /// What the row does not cover: the case's `[sweep]` and
    /// `[uncertainty]` sections, which screening does not evaluate.
    pub note: Option<String>,
    /// The case's validity warnings (inputs outside the model's
    /// assumptions, docs/theory.md §12): why the row is advisory.
    pub warnings: Vec<String>,
}

/// Whether `p` names a case file by its extension (`.toml` or `.json`, any case).
fn is_case_file(p: &Path) -> bool {
    p.extension()
        .and_then(|x| x.to_str())
        .is_some_and(|x| x.eq_ignore_ascii_case("toml") || x.eq_ignore_ascii_case("json"))
}

/// Every case file below `dir`, subfolders included (sorted by path); a
/// link that leads nowhere is kept, so that its row says so.
fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), UserError> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| UserError::new(format!("cannot read folder '{}': {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out)?;
        } else if is_case_file(&p) {
            out.push(p);
        }
    }
    Ok(())
}

/// The case files named by `paths`: files as given, folders by their
/// `*.toml` and `*.json` files (any case), subfolders included, each
/// sorted. A file named twice (by two paths, or a path and its folder) is
/// screened once, at its first place. A dangling link is screened, and its
/// row names it.
///
/// # Errors
/// A path that does not exist, or a folder without case files.
pub fn collect(paths: &[PathBuf]) -> Result<Vec<PathBuf>, UserError> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found = Vec::new();
            walk(p, &mut found)?;
            if found.is_empty() {
                return Err(UserError::new(format!(
                    "'{}' holds no case files (*.toml or *.json, in it or its subfolders): nothing to screen",
                    p.display()
                )));
            }
            out.extend(found);
        } else if p.is_file() || p.is_symlink() {
            out.push(p.clone());
        } else {
            return Err(UserError::new(format!("'{}' is neither a case file nor a folder", p.display())));
        }
    }
    if out.is_empty() {
        return Err(UserError::new("give at least one case file or folder to screen"));
    }
    let mut seen = std::collections::HashSet::new();
    out.retain(|p| seen.insert(p.canonicalize().unwrap_or_else(|_| p.clone())));
    Ok(out)
}

/// A screened seal's case, its text as read and its run, kept for a
/// report (see [`screen_detailed`]).
pub type ScreenDetail = (crate::case::Case, String, run::RunResult);

/// Evaluates one case: its least stable mode.
pub fn screen_one(path: &Path) -> ScreenRow {
    screen_case(path, false).0
}

/// Evaluates one case (read once): its row and, when it evaluated, the
/// case, its text and its run (with the critical swirl when asked).
fn screen_case(path: &Path, critical_swirl: bool) -> (ScreenRow, Option<ScreenDetail>) {
    let name = path.display().to_string();
    let failed = |e: UserError| {
        let row = ScreenRow {
            case: name.clone(),
            nd: None,
            frequency: None,
            work_per_cycle: None,
            damping_ratio: None,
            verdict: None,
            criterion: None,
            work_per_amplitude_squared: None,
            advisory: None,
            net_damping_ratio: None,
            net_verdict: None,
            aerodynamic_verdict: None,
            margin: None,
            unstable_modes: None,
            error: Some(e.to_string()),
            note: None,
            warnings: Vec::new(),
        };
        (row, None)
    };
    if path.is_symlink() && !path.exists() {
        return failed(UserError::new(format!("'{name}' is a link to nothing (a dangling symbolic link)")));
    }
    // The file is read once: its sections for the note, then validated.
    let (file, source, text) = match CaseFile::read(Some(path)) {
        Ok(loaded) => loaded,
        Err(e) => return failed(e),
    };
    // What screening does not evaluate is said in the row, not left out.
    let skipped: Vec<&str> = [("[sweep]", file.sweep.is_some()), ("[uncertainty]", file.uncertainty.is_some())]
        .into_iter()
        .filter_map(|(s, given)| given.then_some(s))
        .collect();
    let note = (!skipped.is_empty()).then(|| {
        format!("{} not evaluated: screen takes the nominal point; run the case for them", skipped.join(" and "))
    });
    let evaluated = file
        .validate(&source)
        .and_then(|case| run::evaluate_with(&case, case.barotropy(), critical_swirl).map(|r| (case, r)));
    match evaluated {
        Err(e) => failed(e),
        Ok((case, r)) => {
            let d = crate::decision::Decision::of_run(&case, &r);
            match &d.least_stable {
                None => failed(UserError::new("the case has no mode")),
                Some(worst) => {
                    let row = ScreenRow {
                        case: name.clone(),
                        nd: Some(worst.nd),
                        frequency: Some(worst.frequency),
                        work_per_cycle: Some(worst.work_per_cycle),
                        damping_ratio: worst.damping_ratio,
                        verdict: Some(d.verdict.name()),
                        criterion: Some(d.criterion),
                        work_per_amplitude_squared: Some(worst.work_per_amplitude_squared),
                        advisory: Some(d.advisory),
                        net_damping_ratio: worst.net_damping_ratio,
                        net_verdict: worst.net_damping_ratio.and(r.modes[worst.index].net_verdict()).map(Verdict::name),
                        aerodynamic_verdict: Some(worst.aerodynamic_verdict.name()),
                        margin: Some(0.0 - worst.work_per_cycle),
                        unstable_modes: Some(d.unstable_modes),
                        error: None,
                        note,
                        warnings: case.warnings().to_vec(),
                    };
                    (row, Some((case, text, r)))
                }
            }
        }
    }
}

/// The order seals are listed in, in every form of `screen`, and what it
/// ranks by: unstable seals first, then the least stable by ζ (net of ζ_s
/// where given) when every seal has one, otherwise by W per unit amplitude
/// squared (never by W at an amplitude, which moves with its square);
/// failed cases last, each group in the order given.
pub fn ranking(rows: &[ScreenRow]) -> (Vec<usize>, &'static str) {
    let ok: Vec<&ScreenRow> = rows.iter().filter(|r| r.error.is_none()).collect();
    let by_zeta = !ok.is_empty() && ok.iter().all(|r| r.net_damping_ratio.or(r.damping_ratio).is_some());
    let key = |r: &ScreenRow| -> (u8, f64) {
        match &r.error {
            Some(_) => (2, 0.0),
            None => {
                let group = u8::from(r.verdict != Some("unstable"));
                let value = if by_zeta {
                    r.net_damping_ratio.or(r.damping_ratio).unwrap_or(f64::INFINITY)
                } else {
                    -r.work_per_amplitude_squared.unwrap_or(f64::NEG_INFINITY)
                };
                (group, value)
            }
        }
    };
    let mut order: Vec<usize> = (0..rows.len()).collect();
    order.sort_by(|&a, &b| {
        let (ka, kb) = (key(&rows[a]), key(&rows[b]));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1)).then(a.cmp(&b))
    });
    (order, if by_zeta { "zeta (net of zeta_s where given)" } else { "W per unit amplitude squared" })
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

/// As [`screen`], keeping every evaluated case, its text and its run with
/// the critical swirl (what `screen --report` shows per seal).
pub fn screen_detailed(files: &[PathBuf], tick: &(dyn Fn() + Sync)) -> Vec<(ScreenRow, Option<ScreenDetail>)> {
    files
        .par_iter()
        .map(|f| {
            let done = screen_case(f, true);
            tick();
            done
        })
        .collect()
}

/// The rows as CSV (header first; empty cells for what a failed case
/// lacks), in [`ranking`]'s order.
pub fn to_csv(rows: &[ScreenRow]) -> String {
    let cell = |v: Option<f64>| v.map_or_else(String::new, |x| format!("{x:e}"));
    let mut o = String::from(
        "case,nd,frequency_hz,work_per_cycle_j,damping_ratio,verdict,margin_j,unstable_modes,error,note,net_damping_ratio,net_verdict,criterion,work_per_amplitude_squared,aerodynamic_verdict,advisory,warnings\n",
    );
    let (order, _) = ranking(rows);
    for r in order.iter().map(|&i| &rows[i]) {
        let quote = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
        o += &format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            quote(&r.case),
            r.nd.map_or_else(String::new, |n| n.to_string()),
            cell(r.frequency),
            cell(r.work_per_cycle),
            cell(r.damping_ratio),
            r.verdict.unwrap_or(""),
            cell(r.margin),
            r.unstable_modes.map_or_else(String::new, |n| n.to_string()),
            r.error.as_deref().map_or_else(String::new, quote),
            r.note.as_deref().map_or_else(String::new, quote),
            cell(r.net_damping_ratio),
            r.net_verdict.unwrap_or(""),
            r.criterion.map_or("", |c| match c {
                crate::decision::Criterion::Net => "net",
                crate::decision::Criterion::Aerodynamic => "aerodynamic",
            }),
            cell(r.work_per_amplitude_squared),
            r.aerodynamic_verdict.unwrap_or(""),
            r.advisory.map_or_else(String::new, |a| a.to_string()),
            if r.warnings.is_empty() { String::new() } else { quote(&r.warnings.join("; ")) },
        );
    }
    o
}

/// The rows as a human table, in [`ranking`]'s order (as the report's).
pub fn to_text(rows: &[ScreenRow]) -> String {
    let d = |x: f64| run::digits(x, 3);
    let (order, by) = ranking(rows);
    let mut o = format!(
        "{:<40} {:>5} {:>11} {:>13} {:>13} {:>12} {:>9}  modes unstable\n",
        "case", "ND", "f (Hz)", "W (J)", "W/a^2", "zeta", "verdict"
    );
    for r in order.iter().map(|&i| &rows[i]) {
        match &r.error {
            Some(e) => o += &format!("{:<40} error: {e}\n", r.case),
            None => {
                let zeta = r.net_damping_ratio.or(r.damping_ratio);
                o += &format!(
                    "{:<40} {:>5} {:>11} {:>+13.5e} {:>+13.5e} {:>12} {:>9}  {}{}\n",
                    r.case,
                    r.nd.unwrap_or_default(),
                    d(r.frequency.unwrap_or_default()),
                    r.work_per_cycle.unwrap_or_default(),
                    r.work_per_amplitude_squared.unwrap_or_default(),
                    zeta.map_or_else(|| "-".to_owned(), |z| format!("{z:+.3e}")),
                    r.verdict.unwrap_or(""),
                    r.unstable_modes.unwrap_or_default(),
                    match (r.criterion, r.advisory) {
                        (Some(crate::decision::Criterion::Net), Some(true)) => " (net of zeta_s; advisory)",
                        (Some(crate::decision::Criterion::Net), _) => " (net of zeta_s)",
                        (_, Some(true)) => " (advisory)",
                        _ => "",
                    }
                );
                if let Some(n) = &r.note {
                    o += &format!("{:<40} note: {n}\n", "");
                }
            }
        }
    }
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    let unstable = rows.iter().filter(|r| r.verdict == Some("unstable")).count();
    // The zeta column is net of ζ_s where given: said once.
    let zeta_note = if by.starts_with("zeta") { "" } else { "; zeta is net of zeta_s where given" };
    o += &format!(
        "{}: {unstable} unstable, {failed} failed (unstable first, then ranked by {by}{zeta_note})\n",
        crate::output::count(rows.len(), "seal", "seals")
    );
    o
}
