//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::{Case, CaseMode};
use crate::error::UserError;
use seal_linear::{Barotropy, Groups, Verdict};
use std::fmt::Write as _;

pub use crate::output::{digits, unsigned_zero};

/// One mode's result, for either kind of seal.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeRow {
    /// Nodal diameter (signed; ND > 0 travels toward +z).
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// St (`None` for ND = 0).
    pub st: Option<f64>,
    /// Ω (of the first cavity for N fins).
    pub omega: f64,
    /// Ω_k of every cavity.
    pub omega_cavities: Vec<f64>,
    /// k = Ω/St (first cavity), 0 for ND = 0.
    pub k: f64,
    /// The two-fin groups (`None` for N ≥ 3 fins).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// Work per cycle, J.
    pub work_per_cycle: f64,
    /// Each cavity's share of the work, J.
    pub cavity_work: Vec<f64>,
    /// Not unstable (W < 0 or neutral).
    pub stable: bool,
    /// Stable, neutral or unstable (docs/theory.md §5).
    pub verdict: Verdict,
    /// ζ, with the modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// The structure's own damping ratio ζ_s, when the case gives it.
    pub structural_damping: Option<f64>,
    /// ω_f/ω per cavity (docs/theory.md §9).
    pub doppler: Vec<f64>,
    /// Uniform swirls (m/s, relative to the vibrating part) where W changes
    /// sign, |U| ≤ 2a_c, sorted; `None` when not computed.
    pub critical_swirl: Option<Vec<f64>>,
    /// Whether the mode is a general shape (docs/theory.md §10).
    pub general_shape: bool,
}

impl ModeRow {
    /// The logarithmic decrement δ = 2πζ/√(1 − ζ²) of the aerodynamic
    /// damping (ln of the ratio of successive amplitudes; < 0 grows);
    /// `None` without ζ or for |ζ| ≥ 1 (no oscillation to decrement).
    pub fn log_decrement(&self) -> Option<f64> {
        self.damping_ratio.and_then(log_decrement)
    }

    /// The net damping ratio ζ + ζ_s, with the structure's own damping.
    pub fn net_damping_ratio(&self) -> Option<f64> {
        Some(self.damping_ratio? + self.structural_damping?)
    }

    /// The verdict with the structure's damping: stable when ζ + ζ_s > 0,
    /// unstable when < 0; without structural damping (or ζ_s = 0) the
    /// aerodynamic verdict, neutral level included.
    pub fn net_verdict(&self) -> Option<Verdict> {
        let net = self.net_damping_ratio()?;
        Some(if self.structural_damping == Some(0.0) || net == 0.0 {
            self.verdict
        } else if net > 0.0 {
            Verdict::Stable
        } else {
            Verdict::Unstable
        })
    }
}

/// δ = 2πζ/√(1 − ζ²) for |ζ| < 1 (docs/theory.md §5).
pub fn log_decrement(zeta: f64) -> Option<f64> {
    (zeta.abs() < 1.0).then(|| 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt())
}

/// Every mode of a case evaluated with one barotropy.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The barotropy.
    pub barotropy: Barotropy,
    /// One row per mode, in the case's order.
    pub modes: Vec<ModeRow>,
}

/// Evaluates every mode of `case` with `barotropy` and the case's options;
/// with `critical_swirl` also the critical swirl of every mode.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
pub fn evaluate(case: &Case, barotropy: Barotropy) -> Result<RunResult, UserError> {
    evaluate_with(case, barotropy, false)
}

/// As [`evaluate`], optionally with the critical swirl per mode.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
pub fn evaluate_with(case: &Case, barotropy: Barotropy, critical_swirl: bool) -> Result<RunResult, UserError> {
    let modes = evaluate_range(case, barotropy, critical_swirl, 0..case.modes().len())?;
    Ok(RunResult { barotropy, modes })
}

/// The rows of the modes `range` of `case` (the critical swirl as
/// [`evaluate_with`] decides it for the whole case).
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
fn evaluate_range(
    case: &Case,
    barotropy: Barotropy,
    critical_swirl: bool,
    range: std::ops::Range<usize>,
) -> Result<Vec<ModeRow>, UserError> {
    let fail = |m: &seal_linear::Mode, e| mode_error(case, m, e);
    let seal = case.seal();
    let mut ws = seal_linear::MultiWorkspace::new();
    // The scan costs ~1600 solves per mode: within a budget of cavity-modes.
    let scan = critical_swirl && critical_swirl_scanned(seal.cavities(), case.modes().len());
    case.modes()[range]
        .iter()
        .map(|cm| {
            let m = cm.mode();
            let r = seal.evaluate_in(&mut ws, m, barotropy, case.options()).map_err(|e| fail(m, e))?;
            let crit = if scan {
                Some(seal.critical_swirl(m, barotropy, case.options()).map_err(|e| fail(m, e))?)
            } else {
                None
            };
            Ok(ModeRow {
                nd: m.nodal_diameter(),
                frequency: m.frequency(),
                st: r.st,
                omega: r.omega[0],
                k: r.groups.as_ref().map_or(r.k(), |g| g.k),
                omega_cavities: r.omega,
                groups: r.groups,
                p_hat_c: r.p_hat_c,
                w_tilde: r.w_tilde,
                work_per_cycle: r.work_per_cycle,
                cavity_work: r.cavity_work,
                stable: r.stable,
                verdict: r.verdict,
                damping_ratio: r.damping_ratio,
                structural_damping: cm.structural_damping(),
                doppler: r.doppler,
                critical_swirl: crit,
                general_shape: m.torsion_centre().is_none(),
            })
        })
        .collect()
}

/// Modes per block of [`stream`]: the rows of one block are formed,
/// written and dropped before the next.
pub const STREAM_BLOCK: usize = 1024;

/// What [`stream`] writes.
#[derive(Debug, Clone, PartialEq)]
pub enum StreamFormat {
    /// The `--csv` table.
    Csv,
    /// The `--json` document, with further top-level sections (`sweep`,
    /// `uncertainty`) by key, and what they add to the decision.
    Json(Vec<(&'static str, serde_json::Value)>, crate::decision::Beside),
}

/// Output [`stream`] holds back before writing any: while the whole
/// output fits, every mode is solved once and nothing is written until all
/// have solved.
pub const STREAM_HOLD: usize = 2 << 20;

/// The text of [`stream`], held until it exceeds `limit` bytes
/// ([`STREAM_HOLD`]). There, before the first byte goes out, the modes not
/// yet formatted are checked (solved by the summary solve: an error is
/// still an error before output); from then on blocks are written as they
/// are formed.
struct Held<'a> {
    out: &'a mut dyn std::io::Write,
    /// The pieces held (kept apart: no copy as they grow) and their bytes;
    /// `None` once written.
    pieces: Option<(Vec<String>, usize)>,
    limit: usize,
}

impl<'a> Held<'a> {
    fn new(out: &'a mut dyn std::io::Write, limit: usize) -> Self {
        Held { out, pieces: Some((Vec::new(), 0)), limit }
    }

    /// Appends `text`; `check_rest` checks the modes after it, called
    /// once, before the held text is first written.
    fn push(&mut self, text: String, check_rest: impl FnOnce() -> Result<(), UserError>) -> Result<(), UserError> {
        match &mut self.pieces {
            Some((held, bytes)) => {
                *bytes += text.len();
                held.push(text);
                if *bytes > self.limit {
                    check_rest()?;
                    for piece in held.iter() {
                        crate::output::emit(self.out, piece)?;
                    }
                    self.pieces = None;
                }
                Ok(())
            }
            None => crate::output::emit(self.out, &text),
        }
    }

    /// Writes what is still held.
    fn finish(self) -> Result<(), UserError> {
        for piece in self.pieces.map(|(held, _)| held).unwrap_or_default() {
            crate::output::emit(self.out, &piece)?;
        }
        Ok(())
    }
}

/// Writes the `--csv` table or the `--json` document of `case` to `out`
/// in blocks of [`STREAM_BLOCK`] modes, the same bytes as [`to_csv`] and
/// [`to_json`] (pretty-printed, newline-terminated) of [`evaluate_with`]
/// (with the critical swirl for JSON): memory stays flat in the number of
/// modes. Nothing is written before every mode is known to solve, so a
/// mode that cannot be solved is an error before output: each mode is
/// solved once while the output fits in [`STREAM_HOLD`] bytes, and past
/// that the modes not yet formatted are checked by the summary solve first.
///
/// # Errors
/// A one-line [`UserError`]: a mode's solve, or the output.
pub fn stream(
    case: &Case,
    barotropy: Barotropy,
    format: &StreamFormat,
    out: &mut dyn std::io::Write,
) -> Result<(), UserError> {
    let n = case.modes().len();
    let mut held = Held::new(out, STREAM_HOLD);
    let rest = |from: usize| move || check_modes(case, barotropy, from..n);
    let blocks = (0..n).step_by(STREAM_BLOCK).map(|a| a..(a + STREAM_BLOCK).min(n));
    match format {
        StreamFormat::Csv => {
            held.push(CSV_HEADER.to_owned(), rest(0))?;
            for range in blocks {
                let end = range.end;
                let mut text = String::new();
                for r in &evaluate_range(case, barotropy, false, range)? {
                    csv_row(&mut text, r);
                }
                held.push(text, rest(end))?;
            }
        }
        StreamFormat::Json(extras, beside) => {
            // The document without its modes, pretty-printed as to_json's
            // is, and the modes written in its place one block at a time.
            let empty = RunResult { barotropy, modes: Vec::new() };
            let mut doc = to_json(case, &empty);
            for (key, value) in extras {
                doc[*key] = value.clone();
            }
            let text = serde_json::to_string_pretty(&doc).map_err(|e| UserError::new(e.to_string()))? + "\n";
            let (head, _) = text
                .split_once("\"modes\": []")
                .ok_or_else(|| UserError::new("internal: the JSON document has no modes key"))?;
            held.push(format!("{head}\"modes\": [\n"), rest(0))?;
            // The decision follows the modes (its key sorts after theirs),
            // built as they pass.
            let mut decision = crate::decision::Builder::new(case);
            for range in blocks {
                let (start, end) = (range.start, range.end);
                let mut text = String::new();
                for (j, r) in evaluate_range(case, barotropy, true, range)?.iter().enumerate() {
                    decision.push(start + j, r, None);
                    let value = serde_json::to_value(json::mode_json(case, start + j, r))
                        .map_err(|e| UserError::new(e.to_string()))?;
                    let item = serde_json::to_string_pretty(&value).map_err(|e| UserError::new(e.to_string()))?;
                    if start + j > 0 {
                        text.push_str(",\n");
                    }
                    for (k, line) in item.lines().enumerate() {
                        if k > 0 {
                            text.push('\n');
                        }
                        text.push_str("    ");
                        text.push_str(line);
                    }
                }
                held.push(text, rest(end))?;
            }
            if !case.modes().is_empty() {
                doc["stability"] = serde_json::to_value(decision.finish().beside(beside))
                    .map_err(|e| UserError::new(e.to_string()))?;
            }
            let text = serde_json::to_string_pretty(&doc).map_err(|e| UserError::new(e.to_string()))? + "\n";
            let tail = text
                .split_once("\"modes\": []")
                .map(|(_, t)| t)
                .ok_or_else(|| UserError::new("internal: the JSON document has no modes key"))?;
            held.push(format!("\n  ]{tail}"), rest(n))?;
        }
    }
    held.finish()
}

/// Checks that the modes `range` of `case` solve, by the summary solve,
/// keeping nothing.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
fn check_modes(case: &Case, barotropy: Barotropy, range: std::ops::Range<usize>) -> Result<(), UserError> {
    summaries_of(case, barotropy, range).try_for_each(|s| s.map(drop))
}

/// The summary solve of the modes `range` of `case`, one at a time in one
/// workspace: what [`summaries`] collects and [`stream`]'s check drops.
fn summaries_of(
    case: &Case,
    barotropy: Barotropy,
    range: std::ops::Range<usize>,
) -> impl Iterator<Item = Result<seal_linear::ModeSummary, UserError>> {
    let mut ws = seal_linear::MultiWorkspace::new();
    case.modes()[range]
        .iter()
        .map(CaseMode::mode)
        .map(move |m| case.seal().summary_in(&mut ws, m, barotropy, case.options()).map_err(|e| mode_error(case, m, e)))
}

/// The one-line error of a mode whose solve failed, naming it.
fn mode_error(case: &Case, m: &seal_linear::Mode, e: seal_linear::LinearError) -> UserError {
    UserError::new(format!(
        "{}: ND {} at {} Hz: {e}",
        case.source(),
        m.nodal_diameter(),
        seal_flow::param::show(m.frequency())
    ))
}

/// W, the verdict and ζ of every mode of `case` with `barotropy`, by the
/// summary solve ([`seal_linear::Labyrinth::summary_in`]): what the
/// uncertainty and sweeps need, without the per-cavity solution `run`
/// reports.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
pub fn summaries(case: &Case, barotropy: Barotropy) -> Result<Vec<seal_linear::ModeSummary>, UserError> {
    summaries_of(case, barotropy, 0..case.modes().len()).collect()
}

/// Above this many cavities `run` does not scan for the critical swirl (the
/// scan solves the labyrinth ~1600 times per mode); JSON then has no
/// `critical_swirl` and the report says so.
pub const CRITICAL_SWIRL_MAX_CAVITIES: usize = 200;

/// Above this many cavities times modes `run` does not scan for the
/// critical swirl either: a case with thousands of FE modes then reports
/// in about the time of its CSV table (`map --swirl-range` maps the swirl
/// of any one mode instead).
pub const CRITICAL_SWIRL_BUDGET: usize = 2_000;

/// Whether `run` scans the critical swirl of a case with `cavities`
/// cavities and `modes` modes.
pub fn critical_swirl_scanned(cavities: usize, modes: usize) -> bool {
    cavities <= CRITICAL_SWIRL_MAX_CAVITIES && cavities.saturating_mul(modes) <= CRITICAL_SWIRL_BUDGET
}

/// The least stable mode: the largest work per cycle.
pub fn least_stable(run: &RunResult) -> Option<&ModeRow> {
    run.modes.iter().max_by(|a, b| a.work_per_cycle.total_cmp(&b.work_per_cycle))
}

mod json;
pub use json::{ModeJson, ModelJson, RunJson, SteadyJson, to_json, to_json_beside};
mod text;
pub use text::{TEXT_COLUMNS, carry_over_text, motion_text, normals_text, to_text, to_text_beside};

fn cell(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x:e}"))
}

/// The header line of the `--csv` table.
const CSV_HEADER: &str = "nd,st,omega,k,eh,p_hat_c,w_tilde,work_per_cycle_j,stable,damping_ratio,frequency_hz,verdict,log_decrement,net_damping_ratio,net_verdict\n";

/// One row of the `--csv` table, appended to `out`.
fn csv_row(out: &mut String, r: &ModeRow) {
    let _ = writeln!(
        out,
        "{},{},{:e},{:e},{},{},{},{:e},{},{},{:e},{},{},{},{}",
        r.nd,
        cell(r.st),
        r.omega,
        r.k,
        cell(r.groups.and_then(|g| g.eh)),
        cell(r.p_hat_c),
        cell(r.w_tilde),
        r.work_per_cycle,
        r.stable,
        cell(r.damping_ratio),
        r.frequency,
        r.verdict.name(),
        cell(r.log_decrement()),
        cell(r.net_damping_ratio()),
        r.net_verdict().map_or("", Verdict::name),
    );
}

/// The `--csv` per-ND table (header line first; empty cells for null).
pub fn to_csv(run: &RunResult) -> String {
    let mut out = String::from(CSV_HEADER);
    for r in &run.modes {
        csv_row(&mut out, r);
    }
    out
}

/// The per-ND chart of `run --svg` and the report, the aero-damping chart
/// (docs/theory.md §5, §10): with `damping` ζ of every mode, the structure's
/// ζ_s as the threshold −ζ_s where every mode gives the same one, and the
/// points coloured by the decision (net of ζ_s where it decides);
/// otherwise W per unit amplitude squared (> 0 unstable), never W at an
/// amplitude. The unstable side is shaded, the least stable mode of the
/// decision marked, each mode's frequency on the right axis.
///
/// # Errors
/// `--svg-quantity damping` on a mode without a modal inertia or mass.
#[cfg(feature = "report")]
pub fn mode_chart(case: &Case, run: &RunResult, damping: bool) -> Result<seal_plot::ModeChart, UserError> {
    let decision = crate::decision::Decision::of(case, run, None);
    let net = decision.criterion == crate::decision::Criterion::Net;
    let amplitude = |i: usize| case.modes().get(i).map_or(1.0, |m| m.mode().amplitude());
    let modes = run
        .modes
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let value = if damping {
                r.damping_ratio.ok_or_else(|| {
                    UserError::new(format!(
                        "--svg-quantity damping needs modal_inertia (or modal_mass) for every mode: ND {} at {} Hz has none",
                        r.nd,
                        digits(r.frequency, 3)
                    ))
                })?
            } else {
                r.work_per_cycle / (amplitude(i) * amplitude(i))
            };
            let verdict = if damping && net { r.net_verdict().unwrap_or(r.verdict) } else { r.verdict };
            Ok(seal_plot::ModePoint { nd: r.nd, frequency: r.frequency, value, unstable: verdict == Verdict::Unstable })
        })
        .collect::<Result<Vec<_>, UserError>>()?;
    // One ζ_s for every mode: its threshold.
    let zs: Option<f64> = run.modes.first().and_then(|m| m.structural_damping);
    let uniform = zs.filter(|z| *z > 0.0 && run.modes.iter().all(|m| m.structural_damping == Some(*z)));
    let threshold = match (damping, uniform) {
        (true, Some(z)) => (-z, format!("-zeta_s = {}: net unstable below", digits(-z, 4))),
        _ => (0.0, String::new()),
    };
    let unit = if case.rotations() { "J/rad^2" } else { "J per unit amplitude^2" };
    Ok(seal_plot::ModeChart {
        title: format!(
            "{}: {} per mode ({})",
            case.file_name(),
            if damping { "aerodynamic damping ratio" } else { "work per amplitude squared" },
            run.barotropy.name()
        ),
        value_label: if damping {
            "damping ratio ζ (-, < 0 unstable)".into()
        } else {
            format!("W per amplitude² ({unit}, > 0 unstable)")
        },
        modes,
        threshold,
        unstable_above: !damping,
        least_stable: decision.least_stable.map(|l| l.nd),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_output_is_written_only_after_the_rest_is_checked() {
        // Within the limit nothing is written before finish, and the check
        // of the rest is never needed.
        let mut out = Vec::new();
        let mut held = Held::new(&mut out, 10);
        held.push("abcd".into(), || Err(UserError::new("not called"))).unwrap();
        held.push("efgh".into(), || Err(UserError::new("not called"))).unwrap();
        held.finish().unwrap();
        assert_eq!(out, b"abcdefgh");
        // Past the limit a failing check leaves the output empty.
        let mut out = Vec::new();
        let mut held = Held::new(&mut out, 10);
        held.push("abcdef".into(), || Ok(())).unwrap();
        let e = held.push("ghijkl".into(), || Err(UserError::new("ND 7 fails"))).unwrap_err();
        assert!(e.to_string().contains("ND 7"), "{e}");
        assert!(out.is_empty());
        // Past the limit a passing check writes what is held, then every
        // later piece at once, and checks once.
        let mut out = Vec::new();
        let mut held = Held::new(&mut out, 10);
        let mut checks = 0;
        held.push("abcdef".into(), || Ok(())).unwrap();
        held.push("ghijkl".into(), || {
            checks += 1;
            Ok(())
        })
        .unwrap();
        held.push("mn".into(), || Err(UserError::new("not called"))).unwrap();
        held.finish().unwrap();
        assert_eq!((out.as_slice(), checks), (b"abcdefghijklmn".as_slice(), 1));
    }
}
