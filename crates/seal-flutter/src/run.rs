//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::Case;
use crate::error::UserError;
use crate::evaluation::{check_modes, evaluate_range};
use seal_linear::{Barotropy, Verdict};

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
/// yet formatted are checked (solved as a row of the table is: an error
/// is still an error before output); from then on blocks are written as
/// they are formed.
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

/// Writes the `--csv` table or the `--json` document of `case` to `out`,
/// the same bytes as [`to_csv`] and [`to_json`] (pretty-printed,
/// newline-terminated) of [`evaluate_with`] (with the critical swirl for
/// JSON), without the per-cavity lists of every mode in memory. Nothing
/// is written before every mode is known to solve, so a mode that cannot
/// be solved is an error before output:
/// - the table solves each mode once, keeping the numbers of its row (72
///   bytes a mode), then formats and writes the rows (both on the rayon
///   pool, the rows written in order);
/// - the document is formed in blocks of [`STREAM_BLOCK`] modes; each mode
///   is solved once while the document fits in [`STREAM_HOLD`] bytes, and
///   past that the modes not yet formatted are checked first, solved as a
///   row of the table is.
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
    let rest = |from: usize| move || check_modes(case, barotropy, from..n);
    let blocks = (0..n).step_by(STREAM_BLOCK).map(|a| a..(a + STREAM_BLOCK).min(n));
    match format {
        StreamFormat::Csv => {
            // Each mode solved once, all before the first byte: its row's
            // numbers are kept (72 bytes a mode, half a `CaseMode`), then
            // the rows are formatted on the rayon pool, a few chunks at a
            // time, and written in order.
            use rayon::prelude::*;
            let numbers = crate::evaluation::scalars_mapped(case, barotropy, 0..n, CsvNumbers::of)?;
            crate::output::emit(out, CSV_HEADER)?;
            // Each chunk with the index of its first mode.
            let starts = numbers.iter().scan(0, |at, rows| Some(std::mem::replace(at, *at + rows.len())));
            let chunks: Vec<(usize, &Vec<CsvNumbers>)> = starts.zip(&numbers).collect();
            let per_write = 2 * rayon::current_num_threads().max(1);
            for window in chunks.chunks(per_write) {
                let texts: Vec<Vec<u8>> = window
                    .par_iter()
                    .map(|&(start, rows)| {
                        let mut text = CsvRows::new(Vec::with_capacity(rows.len() * 128));
                        for (cm, n) in case.modes()[start..start + rows.len()].iter().zip(rows) {
                            let m = cm.mode();
                            text.row(m.nodal_diameter(), m.frequency(), cm.structural_damping(), n);
                        }
                        text.text
                    })
                    .collect();
                for text in &texts {
                    crate::output::emit_bytes(out, text)?;
                }
            }
            Ok(())
        }
        StreamFormat::Json(extras, beside) => {
            let mut held = Held::new(out, STREAM_HOLD);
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
            held.finish()
        }
    }
}

mod json;
pub use json::{ModeJson, ModelJson, RunJson, SteadyJson, to_json, to_json_beside};
mod text;
pub use crate::output::TEXT_COLUMNS;
pub use text::{carry_over_text, motion_text, normals_text, to_text, to_text_beside};

/// The header line of the `--csv` table.
const CSV_HEADER: &str = "nd,st,omega,k,eh,p_hat_c,w_tilde,work_per_cycle_j,stable,damping_ratio,frequency_hz,verdict,log_decrement,net_damping_ratio,net_verdict\n";

/// The numbers of one `--csv` row that come from the solve: the row's
/// st, Ω, k, ẽh′, p̂_c, W̃, W and ζ, which of the optional ones are given,
/// and the verdict. What [`stream`] keeps of each mode until every mode
/// has solved; the mode itself gives ND, the frequency and ζ_s.
#[derive(Debug, Clone, Copy)]
struct CsvNumbers {
    values: [f64; 8],
    /// Bit i: `values[i]` is given (always for Ω, k and W).
    given: u8,
    verdict: Verdict,
    /// Not unstable.
    stable: bool,
}

impl CsvNumbers {
    const ST: usize = 0;
    const OMEGA: usize = 1;
    const K: usize = 2;
    const EH: usize = 3;
    const P_HAT_C: usize = 4;
    const W_TILDE: usize = 5;
    const WORK: usize = 6;
    const ZETA: usize = 7;

    fn new(cells: [Option<f64>; 8], verdict: Verdict) -> Self {
        let mut n = CsvNumbers { values: [0.0; 8], given: 0, verdict, stable: verdict != Verdict::Unstable };
        for (i, c) in cells.iter().enumerate() {
            if let Some(v) = c {
                n.values[i] = *v;
                n.given |= 1 << i;
            }
        }
        n
    }

    /// The numbers of a mode solved without its per-cavity lists.
    fn of(s: &seal_linear::ModeScalars) -> Self {
        let k = crate::evaluation::reported_k(s.groups.as_ref(), s.k());
        let eh = s.groups.and_then(|g| g.eh);
        Self::new(
            [s.st, Some(s.omega), Some(k), eh, s.p_hat_c, s.w_tilde, Some(s.work_per_cycle), s.damping_ratio],
            s.verdict,
        )
    }

    /// The numbers of a row of [`RunResult`].
    fn of_row(r: &ModeRow) -> Self {
        let eh = r.groups.and_then(|g| g.eh);
        let cells = [r.st, Some(r.omega), Some(r.k), eh, r.p_hat_c, r.w_tilde, Some(r.work_per_cycle), r.damping_ratio];
        Self { stable: r.stable, ..Self::new(cells, r.verdict) }
    }

    fn get(&self, i: usize) -> Option<f64> {
        (self.given & (1 << i) != 0).then_some(self.values[i])
    }
}

/// Rows of the `--csv` table being written, and where each number
/// column's last value is spelled in them: a column whose value repeats
/// from row to row (Ω and the frequency of modes of one frequency, ζ_s of
/// one entry) copies that text instead of spelling it again. The same
/// bytes either way.
struct CsvRows {
    text: Vec<u8>,
    /// Per column: the last value's bits, and where its text is in `text`.
    last: [(u64, usize, usize); 11],
}

impl CsvRows {
    /// Rows appended to `text`.
    fn new(text: Vec<u8>) -> Self {
        // No value yet: a NaN's bits, which never match (a value that is
        // not finite is spelled by core::fmt every time).
        CsvRows { text, last: [(f64::NAN.to_bits(), 0, 0); 11] }
    }

    /// Appends `v` as [`crate::output::push_exponent_form`] spells it,
    /// copied from column `col`'s last text where `v` is its last value.
    fn number(&mut self, col: usize, v: f64) {
        let (bits, at, len) = &mut self.last[col];
        let start = self.text.len();
        if v.to_bits() == *bits && v.is_finite() {
            self.text.extend_from_within(*at..*at + *len);
        } else {
            crate::output::push_exponent_form(&mut self.text, v);
            *bits = v.to_bits();
        }
        (*at, *len) = (start, self.text.len() - start);
    }

    /// Appends one row: `{:e}` for every number, an empty cell for a null.
    fn row(&mut self, nd: i32, frequency: f64, structural_damping: Option<f64>, n: &CsvNumbers) {
        let mut col = 0;
        let mut cell = |rows: &mut CsvRows, v: Option<f64>| {
            if let Some(v) = v {
                rows.number(col, v);
            }
            col += 1;
            rows.text.push(b',');
        };
        self.text.extend_from_slice(itoa::Buffer::new().format(nd).as_bytes());
        self.text.push(b',');
        cell(self, n.get(CsvNumbers::ST));
        cell(self, n.get(CsvNumbers::OMEGA));
        cell(self, n.get(CsvNumbers::K));
        cell(self, n.get(CsvNumbers::EH));
        cell(self, n.get(CsvNumbers::P_HAT_C));
        cell(self, n.get(CsvNumbers::W_TILDE));
        cell(self, n.get(CsvNumbers::WORK));
        self.text.extend_from_slice(if n.stable { b"true," } else { b"false," });
        let zeta = n.get(CsvNumbers::ZETA);
        cell(self, zeta);
        cell(self, Some(frequency));
        self.text.extend_from_slice(n.verdict.name().as_bytes());
        self.text.push(b',');
        cell(self, zeta.and_then(log_decrement));
        cell(self, crate::evaluation::net_damping_ratio(zeta, structural_damping));
        if let Some(v) = crate::evaluation::net_verdict(n.verdict, zeta, structural_damping) {
            self.text.extend_from_slice(v.name().as_bytes());
        }
        self.text.push(b'\n');
    }
}

/// The `--csv` per-ND table (header line first; empty cells for null).
pub fn to_csv(run: &RunResult) -> String {
    let mut rows = CsvRows::new(Vec::from(CSV_HEADER));
    for r in &run.modes {
        rows.row(r.nd, r.frequency, r.structural_damping, &CsvNumbers::of_row(r));
    }
    // Every byte is ASCII: the conversion copies nothing.
    String::from_utf8(rows.text).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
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

    #[test]
    fn a_repeated_cell_is_spelled_as_core_fmt_spells_it() {
        // Runs of one value (every bit pattern, the non-finite ones and the
        // two zeros among them) in one column, a value and its neighbours,
        // and each value after itself: the bytes of `{:e}` every time.
        let values = crate::output::test_floats(0x9E37_79B9_7F4A_7C15, 30_000);
        let mut rows = CsvRows::new(Vec::new());
        let mut want = String::new();
        let mut cell = |v: f64| {
            rows.number(3, v);
            rows.text.push(b',');
            want.push_str(&format!("{v:e},"));
        };
        for (i, &v) in values.iter().enumerate() {
            for _ in 0..=(i % 3) {
                cell(v);
            }
            cell(f64::from_bits(v.to_bits() ^ 1));
            cell(v);
        }
        for v in [0.0, -0.0, -0.0, 0.0, f64::NAN, f64::NAN, f64::INFINITY, f64::INFINITY, 2450.0, 2450.0] {
            cell(v);
        }
        assert_eq!(String::from_utf8(rows.text).unwrap(), want);
    }
}
