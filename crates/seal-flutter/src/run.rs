//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::Case;
use crate::error::UserError;
use seal_linear::{Barotropy, Groups, Verdict};
use std::fmt::Write as _;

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
    let modes = evaluate_range(case, barotropy, critical_swirl, 0..case.modes.len())?;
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
    let seal = &case.seal;
    let mut ws = seal_linear::MultiWorkspace::new();
    // The scan costs ~1600 solves per mode: within a budget of cavity-modes.
    let scan = critical_swirl && critical_swirl_scanned(seal.cavities(), case.modes.len());
    let start = range.start;
    case.modes[range]
        .iter()
        .enumerate()
        .map(|(j, m)| {
            let i = start + j;
            let r = seal.evaluate_in(&mut ws, m, barotropy, case.options).map_err(|e| fail(m, e))?;
            let crit = if scan {
                Some(seal.critical_swirl(m, barotropy, case.options).map_err(|e| fail(m, e))?)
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
                structural_damping: case.structural_damping.get(i).copied().flatten(),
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

/// Writes the `--csv` table or the `--json` document of `case` to `out`
/// in blocks of [`STREAM_BLOCK`] modes, the same bytes as [`to_csv`] and
/// [`to_json`] (pretty-printed, newline-terminated) of [`evaluate_with`]
/// (with the critical swirl for JSON): memory stays flat in the number of
/// modes. Every mode is solved once by the summary solve before anything
/// is written, so a mode that cannot be solved is an error before output.
///
/// # Errors
/// A one-line [`UserError`]: a mode's solve, or the output.
pub fn stream(
    case: &Case,
    barotropy: Barotropy,
    format: &StreamFormat,
    out: &mut dyn std::io::Write,
) -> Result<(), UserError> {
    summaries(case, barotropy)?;
    let write = |out: &mut dyn std::io::Write, text: &str| crate::output::emit(out, text);
    let n = case.modes.len();
    let blocks = (0..n).step_by(STREAM_BLOCK).map(|a| a..(a + STREAM_BLOCK).min(n));
    match format {
        StreamFormat::Csv => {
            write(out, CSV_HEADER)?;
            for range in blocks {
                let mut text = String::new();
                for r in &evaluate_range(case, barotropy, false, range)? {
                    csv_row(&mut text, r);
                }
                write(out, &text)?;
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
            write(out, head)?;
            write(out, "\"modes\": [\n")?;
            // The decision follows the modes (its key sorts after theirs),
            // built as they pass.
            let mut decision = crate::decision::Builder::new(case);
            for range in blocks {
                let start = range.start;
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
                write(out, &text)?;
            }
            write(out, "\n  ]")?;
            if !case.modes.is_empty() {
                doc["stability"] = serde_json::to_value(decision.finish().beside(beside))
                    .map_err(|e| UserError::new(e.to_string()))?;
            }
            let text = serde_json::to_string_pretty(&doc).map_err(|e| UserError::new(e.to_string()))? + "\n";
            let tail = text
                .split_once("\"modes\": []")
                .map(|(_, t)| t)
                .ok_or_else(|| UserError::new("internal: the JSON document has no modes key"))?;
            write(out, tail)?;
        }
    }
    Ok(())
}

/// The one-line error of a mode whose solve failed, naming it.
fn mode_error(case: &Case, m: &seal_linear::Mode, e: seal_linear::LinearError) -> UserError {
    UserError::new(format!(
        "{}: ND {} at {} Hz: {e}",
        case.source,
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
    let mut ws = seal_linear::MultiWorkspace::new();
    case.modes
        .iter()
        .map(|m| case.seal.summary_in(&mut ws, m, barotropy, case.options).map_err(|e| mode_error(case, m, e)))
        .collect()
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

fn fmt_opt(v: Option<f64>, width: usize, prec: usize) -> String {
    match v {
        Some(x) => format!("{x:>width$.prec$}"),
        None => format!("{:>width$}", if width > 0 { "-" } else { "" }),
    }
}

fn verdict(v: Verdict) -> &'static str {
    match v {
        Verdict::Stable => "stable",
        Verdict::Neutral => "neutral",
        Verdict::Unstable => "UNSTABLE",
    }
}

/// A number for a report: fixed with `decimals` decimals between 1e-3 and
/// 1e9, exponent form outside (no 300-digit numbers).
pub fn digits(x: f64, decimals: usize) -> String {
    let text =
        if x == 0.0 || (1e-3..1e9).contains(&x.abs()) { format!("{x:.decimals$}") } else { format!("{x:.decimals$e}") };
    unsigned_zero(text)
}

/// `-0.000` and `-0.00e0` (a negative zero, or a negative number that
/// rounds to zero) without the sign, which reads as a result of its own.
pub fn unsigned_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().take_while(|b| *b != b'e').all(|b| b == b'0' || b == b'.') => rest.to_owned(),
        _ => text,
    }
}

fn row(o: &mut String, name: &str, v: String, unit: &str) {
    let _ = writeln!(o, "  {name:<30} {v:>14} {unit}");
}

/// Land normals as `run` and the report print them: `[0.000, 1.000], …`.
pub fn normals_text(normals: &[[f64; 2]]) -> String {
    let text: Vec<String> = normals.iter().map(|n| format!("[{}, {}]", digits(n[0], 3), digits(n[1], 3))).collect();
    text.join(", ")
}

/// Which fins of a drawing have Vermes' carry-over, as `run` and the
/// report say it (docs/theory.md §13, §14): "carry-over (Vermes): fins 2,
/// 3, 4", with the fins the stepped default left without it.
pub fn carry_over_text(d: &seal_flow::discharge::Drawing) -> String {
    let list = |v: &[usize]| v.iter().map(usize::to_string).collect::<Vec<_>>().join(", ");
    if matches!(d.model, seal_flow::discharge::DischargeModel::Calibrated { .. }) {
        return "calibrated gaps (docs/theory.md section 16): H = gaps (c/at_clearances)^kappa as measured, carry-over included, so C_d here is the product C_d mu".to_owned();
    }
    let with = d.carry_over_fins();
    let without: Vec<usize> = (2..=d.fins.len()).filter(|j| !with.contains(j)).collect();
    match (with.is_empty(), without.is_empty()) {
        (true, _) => "carry-over: none (mu = 1 at every fin)".to_owned(),
        (false, true) => format!("carry-over (Vermes): fins {}", list(&with)),
        (false, false) => format!(
            "carry-over (Vermes): fins {}; none at fins {} (a step larger than the clearance or a riser breaks the jet; carry_over = \"vermes\" forces it)",
            list(&with),
            list(&without)
        ),
    }
}

/// The honeycomb block of `run`'s text (docs/theory.md §15), when the land
/// has cells.
fn honeycomb_text(o: &mut String, case: &Case) {
    let g = case.seal.geometry();
    let Some(h) = g.honeycomb() else { return };
    let list = |v: &[f64], d: usize| v.iter().map(|x| digits(*x, d)).collect::<Vec<_>>().join(", ");
    let ratios: Vec<f64> = (0..g.cavities()).map(|c| g.cell_ratio(c)).collect();
    let _ = writeln!(o, "\nhoneycomb lands (docs/theory.md section 15): cells at the cavity pressure, a capacitance");
    let _ = writeln!(o, "  {:<30} {} m", "cell depth d_k", list(h.depths(), 4));
    let _ = writeln!(o, "  {:<30} {}", "open fraction", digits(h.open_fraction(), 5));
    let _ = writeln!(o, "  {:<30} {}", "cell volume ratio phi_k", list(&ratios, 5));
    let process = match h.process() {
        seal_linear::CellProcess::Isentropic => "isentropic (n = gamma)",
        seal_linear::CellProcess::Isothermal => "isothermal (n = 1)",
    };
    let _ = writeln!(o, "  {:<30} {process}", "cell gas");
    match h.land_speed() {
        Some(u) => {
            let _ = writeln!(o, "  {:<30} {} m/s relative to the vibrating part", "land speed U_land_k", list(u, 4));
        }
        None => {
            let _ = writeln!(o, "  {:<30} not known (ND 0 only)", "land speed U_land_k");
        }
    }
    let _ = writeln!(o, "  {:<30} that of a smooth land (the cells' effect is not modelled)", "leakage");
}

/// A rigid motion per unit modal amplitude as `run` and the report print
/// it (docs/theory.md §14).
pub fn motion_text(mo: &seal_linear::Motion) -> String {
    format!(
        "axial {} m, radial {} m, rotation {} rad about (z_c, r_c) = ({}, {}) m",
        digits(mo.axial, 6),
        digits(mo.radial, 6),
        digits(mo.rotation, 6),
        digits(mo.centre[0], 6),
        digits(mo.centre[1], 6)
    )
}

/// The rigid motions the modes were made from and the gap and area changes
/// the chord rule gives (docs/theory.md §14), one block per distinct motion.
fn motion_shapes(o: &mut String, case: &Case) {
    let mut seen: Vec<seal_linear::Motion> = Vec::new();
    for (mode, motion) in case.modes.iter().zip(&case.motions) {
        let (Some(mo), seal_linear::Shape::General(shape)) = (motion, mode.shape()) else { continue };
        if seen.contains(mo) {
            continue;
        }
        seen.push(*mo);
        let nds: Vec<String> = case
            .modes
            .iter()
            .zip(&case.motions)
            .filter(|(_, m)| m.as_ref() == Some(mo))
            .map(|(m, _)| m.nodal_diameter().to_string())
            .collect();
        let _ = writeln!(
            o,
            "\nrigid motion of the fin carrier (docs/theory.md section 14), ND {}: per unit modal amplitude",
            nds.join(", ")
        );
        let _ = writeln!(o, "  {}", motion_text(mo));
        let gap: Vec<String> = shape.gap_change().iter().map(|z| format!("{:.6e}", z.re)).collect();
        let area: Vec<String> = shape.area_change().iter().map(|z| format!("{:.6e}", z.re)).collect();
        let _ = writeln!(o, "  {:<30} {} m", "gap change dH_j (+ opening)", gap.join(", "));
        let _ = writeln!(o, "  {:<30} {} m^2/m", "area change dA_k (chord rule)", area.join(", "));
    }
}

/// The human report: steady state, groups, the per-ND table with the
/// case's model and the Corral–Vega model side by side, and the least
/// stable nodal diameter.
pub fn to_text(case: &Case, run: &RunResult, cv: &RunResult) -> String {
    to_text_beside(case, run, cv, &crate::decision::Beside::default())
}

/// [`to_text`] with what the run has `beside` the nominal point in its
/// decision.
pub fn to_text_beside(case: &Case, run: &RunResult, cv: &RunResult, beside: &crate::decision::Beside) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "seal-flutter run: {}", case.source);
    let _ = writeln!(
        o,
        "model: {} (exit temperature {}, through-flow momentum {}); compared with cv (isentropic Corral-Vega)",
        run.barotropy.name(),
        if case.options.exit_temperature { "on" } else { "off" },
        if case.options.throughflow_momentum { "on" } else { "off" },
    );
    let decision = crate::decision::Decision::of(case, run, Some(cv)).beside(beside);
    let _ = writeln!(o, "\ndecision: {}", decision.headline());
    for note in decision.notes() {
        let _ = writeln!(o, "  {note}");
    }
    let (op, pitch) = (case.seal.operating(), case.seal.pitch());
    let section = if case.seal.fins() == 2 { "1" } else { "8" };
    let _ = writeln!(o, "\nsteady state (docs/theory.md section {section})");
    row(&mut o, "supply total pressure p0", format!("{:.6e}", op.p0), "Pa");
    row(&mut o, "exit static pressure pe", format!("{:.6e}", op.pe), "Pa");
    row(&mut o, "supply total temperature T0", digits(op.t0, 3), "K");
    row(&mut o, "pressure ratio pi_T = p0/pe", digits(op.pi_t(), 6), "-");
    match case.seal.two_fin() {
        Some(seal) => {
            let s = seal.steady();
            row(&mut o, "inlet fin ratio pi_s = p0/pc", digits(s.state.pi_s, 6), "-");
            row(&mut o, "exit fin ratio pi_c = pc/pe", digits(s.state.pi_c, 6), "-");
            row(&mut o, "cavity pressure pc", format!("{:.6e}", s.p_c), "Pa");
            row(&mut o, "cavity density rho_c", digits(s.rho_c, 6), "kg/m^3");
            row(&mut o, "cavity sound speed a_c", digits(s.a_c, 3), "m/s");
            row(&mut o, "h' = 1 + g(pi_s) + g(pi_c)", digits(s.state.h_prime, 6), "-");
            row(&mut o, "leakage per unit length", format!("{:.6e}", s.m_dot_per_length), "kg/(s m)");
            row(&mut o, "leakage total", format!("{:.6e}", s.m_dot), "kg/s");
            let choked = match (s.state.inlet_choked, s.state.exit_choked) {
                (false, false) => "none",
                (true, false) => "inlet (fin 1)",
                (false, true) => "exit (fin 2)",
                (true, true) => "both",
            };
            row(&mut o, "choked fins", choked.to_owned(), "");
        }
        None => {
            let (seal, st) = (&case.seal, case.seal.state());
            let n = st.fins();
            row(&mut o, "fins", n.to_string(), "");
            row(&mut o, "cavity sound speed a_c", digits(seal.a_c(), 3), "m/s");
            row(&mut o, "leakage per unit length", format!("{:.6e}", seal.m_dot_per_length()), "kg/(s m)");
            row(&mut o, "leakage total", format!("{:.6e}", seal.m_dot()), "kg/s");
            let choked: Vec<String> = (1..=n).filter(|&j| st.choked[j - 1]).map(|j| j.to_string()).collect();
            row(&mut o, "choked fins", if choked.is_empty() { "none".into() } else { choked.join(", ") }, "");
            let _ = writeln!(o, "  {:>6} {:>14} {:>12} {:>12}", "cavity", "p_k (Pa)", "fin ratio", "h'_k");
            for (k, h) in (1..n).zip(st.h_primes()) {
                let _ = writeln!(
                    o,
                    "  {:>6} {:>14.6e} {:>12} {:>12}",
                    k,
                    seal.cavity_pressures()[k - 1],
                    digits(st.fin_ratios[k - 1], 6),
                    digits(h, 6)
                );
            }
            let _ = writeln!(o, "  {:>6} {:>14} {:>12}   (exit fin)", "", "", digits(st.fin_ratios[n - 1], 6));
        }
    }
    if let Some(fins) = case.drawing.as_ref().map(|d| &d.fins) {
        let _ = writeln!(
            o,
            "\neffective gaps from the drawing (docs/theory.md section 13): H = C_d mu c, dH = kappa (H/c) dc"
        );
        let _ = writeln!(
            o,
            "  {:>4} {:>12} {:>12} {:>8} {:>9} {:>9} {:>9} {:>12} {:>9}",
            "fin", "c (m)", "w (m)", "w/c", "C_d", "mu", "kappa", "H (m)", "dH/dc"
        );
        for (j, f) in fins.iter().enumerate() {
            let _ = writeln!(
                o,
                "  {:>4} {:>12} {:>12} {:>8} {:>9} {:>9} {:>9} {:>12} {:>9}",
                j + 1,
                digits(f.clearance, 4),
                digits(f.tip_width, 4),
                digits(f.tip_width / f.clearance, 3),
                digits(f.cd, 5),
                digits(f.mu, 5),
                digits(f.kappa, 5),
                digits(f.effective_gap, 4),
                digits(f.gap_sensitivity(), 4)
            );
        }
        if let Some(d) = &case.drawing {
            let _ = writeln!(o, "  {}", carry_over_text(d));
        }
        let _ = writeln!(
            o,
            "  (the modes move the clearances; every mode's gap changes are dH, so it reads as a general shape)"
        );
    }
    if case.seal.is_stepped() {
        let radii = case.seal.tip_radii();
        let _ = writeln!(o, "\nstepped seal (docs/theory.md section 14): flows 2 pi R_j H_j, volumes 2 pi Rbar_k A_k");
        let list = |v: &[f64]| v.iter().map(|x| digits(*x, 5)).collect::<Vec<_>>().join(", ");
        let _ = writeln!(o, "  {:<30} {} m", "tip radii R_j", list(radii));
        let _ = writeln!(o, "  {:<30} {} m", "cavity mean radii Rbar_k", list(&case.seal.cavity_radii()));
        let _ =
            writeln!(o, "  {:<30} {} m (the mean tip radius)", "St and k quoted at R", digits(case.seal.radius(), 5));
    }
    honeycomb_text(&mut o, case);
    if let Some(normals) = case.seal.geometry().land_normals() {
        let side = case.seal.geometry().land().name();
        let _ = writeln!(
            o,
            "\nland normals [n_z, n_r] per fin, absolute (docs/theory.md section 14; the land {side} the tips)\n  {}",
            normals_text(normals)
        );
    }
    motion_shapes(&mut o, case);
    if let (Some(first), Some(m)) = (run.modes.first(), case.modes.first()) {
        let _ = writeln!(o, "\nmode and groups (docs/theory.md sections 2, 10)");
        let freqs: std::collections::BTreeSet<u64> = case.modes.iter().map(|m| m.frequency().to_bits()).collect();
        if freqs.len() == 1 {
            let _ = writeln!(o, "  {:<30} {:>14} Hz", "frequency", digits(m.frequency(), 3));
        } else {
            let _ = writeln!(o, "  {:<30} {:>14} (one per mode, in the table)", "frequencies", freqs.len());
        }
        // A rotation from the drawing is solved as its κ-scaled shape (§13).
        let centre = case.torsion_centres.first().copied().flatten();
        match centre {
            Some(r) => {
                let _ = writeln!(o, "  {:<30} {:>14.6e} m (r/L = {})", "torsion centre r", r, digits(r / pitch, 4));
                if m.torsion_centre().is_none() {
                    let _ = writeln!(
                        o,
                        "  {:<30} {:>14}",
                        "mode shape", "the rotation's clearance changes times dH/dc (docs/theory.md section 13)"
                    );
                }
            }
            None => {
                let _ =
                    writeln!(o, "  {:<30} {:>14}", "mode shape", "general (gap and area changes per unit amplitude)");
            }
        }
        let _ = writeln!(
            o,
            "  {:<30} {:>14.3e} {}",
            "amplitude",
            m.amplitude(),
            if centre.is_some() { "rad" } else { "(modal)" }
        );
        match (first.groups, case.seal.two_fin()) {
            (Some(gr), Some(seal)) if m.torsion_centre().is_some() => {
                let h = seal.steady().state.h_prime;
                let _ = writeln!(o, "  {:<30} {:>14}", "Omega (Eq. 14)", digits(gr.omega, 6));
                let _ = writeln!(o, "  {:<30} {:>14}", "Omega~ = Omega/h'", digits(gr.omega / h, 6));
                let _ = writeln!(o, "  {:<30} {:>14} per rad", "F_a (gap forcing)", digits(gr.f_a, 6));
                let _ = writeln!(o, "  {:<30} {:>14} per rad", "F_v = r/s (volume forcing)", digits(gr.f_v, 6));
                let _ = writeln!(
                    o,
                    "  {:<30} {:>14}",
                    "e h' = gamma h' F_v/F_a",
                    gr.eh.map_or("-".into(), |e| digits(e, 6))
                );
                let _ = writeln!(
                    o,
                    "  {:<30} {:>14}",
                    "epsilon = F_a dtheta/h'",
                    gr.epsilon.map_or("-".into(), |e| digits(e, 6))
                );
            }
            _ => {
                let list: Vec<String> = first.omega_cavities.iter().map(|x| digits(*x, 4)).collect();
                let _ = writeln!(o, "  {:<30} {}", "Omega_k per cavity", list.join(", "));
            }
        }
    }
    let scanned = run.modes.iter().any(|r| r.critical_swirl.is_some());
    if !scanned && !case.swirl.iter().any(|&u| u != 0.0) && run.modes.iter().any(|r| r.nd != 0) {
        let _ = writeln!(
            o,
            "\ncritical uniform swirl: not scanned ({} cavities x {} modes; the scan runs up to {CRITICAL_SWIRL_MAX_CAVITIES} cavities and {CRITICAL_SWIRL_BUDGET} cavities x modes): map --case FILE --swirl-range A:B maps W over the swirl",
            case.seal.cavities(),
            run.modes.len()
        );
    }
    if scanned || case.swirl.iter().any(|&u| u != 0.0) {
        let _ = writeln!(o, "\ncavity swirl (docs/theory.md section 9), m/s per cavity, + toward +z");
        let rel: Vec<String> = case.swirl.iter().map(|u| digits(*u, 4)).collect();
        let _ = writeln!(o, "  {:<30} {}", "relative to the vibrating part", rel.join(", "));
        if let Some(st) = &case.swirl_stationary {
            let v: Vec<String> = st.iter().map(|u| digits(*u, 4)).collect();
            let _ = writeln!(o, "  {:<30} {}", "stationary frame (estimated)", v.join(", "));
        }
        let _ = writeln!(o, "  {:>4} {:>12}  omega_f/omega per cavity; critical uniform swirl (m/s)", "ND", "f (Hz)");
        for r in &run.modes {
            let d: Vec<String> = r.doppler.iter().map(|x| digits(*x, 4)).collect();
            let c = r.critical_swirl.as_ref().map_or_else(
                || {
                    format!(
                        "; not scanned (over {CRITICAL_SWIRL_MAX_CAVITIES} cavities, or over {CRITICAL_SWIRL_BUDGET} cavities x modes: use map --swirl-range)"
                    )
                },
                |c| {
                    if c.is_empty() && r.verdict == Verdict::Neutral && r.nd != 0 {
                        "; none: W = 0 at every swirl (no net forcing)".into()
                    } else if c.is_empty() {
                        "; none".into()
                    } else {
                        format!("; {}", c.iter().map(|u| digits(*u, 3)).collect::<Vec<_>>().join(", "))
                    }
                },
            );
            let _ = writeln!(o, "  {:>4} {:>12} {}{c}", r.nd, digits(r.frequency, 3), d.join(", "));
        }
    }
    let _ = writeln!(o, "\nper nodal diameter (W > 0: the gas feeds the vibration)");
    // The damping ratio ζ = −W/(4πE) per mode, when the case gives the
    // modal inertia or mass (ζ < 0: unstable).
    let zeta = run.modes.iter().any(|r| r.damping_ratio.is_some());
    let net = run.modes.iter().any(|r| r.structural_damping.is_some());
    let zeta_head = match (zeta, net) {
        (false, _) => String::new(),
        (true, false) => format!(" {:>12} {:>12}", "zeta", "log dec"),
        (true, true) => format!(" {:>12} {:>12} {:>10} {:>12} {:>8}", "zeta", "log dec", "zeta_s", "net zeta", "net"),
    };
    let _ = writeln!(
        o,
        "  {:>4} {:>10} {:>9} {:>9} {:>9} | {:>12} {:>13} {:>8}{zeta_head} | {:>12} {:>13} {:>8}",
        "ND",
        "f (Hz)",
        "St",
        "Omega",
        "e h'",
        format!("W~ {}", run.barotropy.name()),
        "W (J)",
        "verdict",
        "W~ cv",
        "W (J)",
        "verdict"
    );
    let wt = |w: Option<f64>| w.map_or_else(|| format!("{:>12}", "-"), |w| format!("{w:>+12.5e}"));
    for (r, c) in run.modes.iter().zip(&cv.modes) {
        let st = r.st.map_or_else(|| format!("{:>9}", "inf"), |x| format!("{:>9}", digits(x, 4)));
        let e = |v: Option<f64>| v.map_or_else(|| "-".to_owned(), |z| format!("{z:+.4e}"));
        let z = match (zeta, net) {
            (false, _) => String::new(),
            (true, false) => format!(" {:>12} {:>12}", e(r.damping_ratio), e(r.log_decrement())),
            (true, true) => format!(
                " {:>12} {:>12} {:>10} {:>12} {:>8}",
                e(r.damping_ratio),
                e(r.log_decrement()),
                r.structural_damping.map_or_else(|| "-".to_owned(), |z| digits(z, 4)),
                e(r.net_damping_ratio()),
                r.net_verdict().map_or("-", verdict)
            ),
        };
        let _ = writeln!(
            o,
            "  {:>4} {:>10} {} {:>9} {} | {} {:>+13.5e} {:>8}{z} | {} {:>+13.5e} {:>8}",
            r.nd,
            digits(r.frequency, 2),
            st,
            digits(r.omega, 4),
            fmt_opt(r.groups.and_then(|g| g.eh), 9, 4),
            wt(r.w_tilde),
            r.work_per_cycle,
            verdict(r.verdict),
            wt(c.w_tilde),
            c.work_per_cycle,
            verdict(c.verdict),
        );
    }
    if case.seal.fins() > 2 || run.modes.iter().any(|r| r.general_shape) {
        let _ = writeln!(o, "\nwork per cavity ({}), J", run.barotropy.name());
        for r in &run.modes {
            let cells: Vec<String> = r.cavity_work.iter().map(|w| format!("{w:+.4e}")).collect();
            let _ = writeln!(o, "  ND {:>4} {:>10} Hz: {}", r.nd, digits(r.frequency, 2), cells.join("  "));
        }
    }
    if decision.modes > 0 {
        let _ = writeln!(
            o,
            "\nunstable modes ({}): {} of {} aerodynamically (W > 0){}",
            run.barotropy.name(),
            decision.aerodynamically_unstable_modes,
            decision.modes,
            if decision.criterion == crate::decision::Criterion::Net {
                format!(", {} with the structure's damping (the decision above)", decision.unstable_modes)
            } else {
                String::new()
            }
        );
    }
    for w in &case.warnings {
        let _ = writeln!(o, "warning: {w}");
    }
    o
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
    let amplitude = |i: usize| case.modes.get(i).map_or(1.0, seal_linear::Mode::amplitude);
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
    let unit = if case.rotations { "J/rad^2" } else { "J per unit amplitude^2" };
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
