//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::Case;
use crate::error::UserError;
use crate::evaluation::{check_modes, evaluate_range};
use seal_linear::{Barotropy, Verdict};
use std::fmt::Write as _;

pub use crate::evaluation::{
    CRITICAL_SWIRL_BUDGET, CRITICAL_SWIRL_MAX_CAVITIES, ModeRow, RunResult, critical_swirl_scanned, evaluate,
    evaluate_with, least_stable, log_decrement, summaries,
};
pub use crate::output::{digits, unsigned_zero};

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

mod json;
pub use json::{ModeJson, ModelJson, RunJson, SteadyJson, to_json, to_json_beside};
mod text;
pub use crate::output::TEXT_COLUMNS;
pub use text::{carry_over_text, motion_text, normals_text, to_text, to_text_beside};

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
