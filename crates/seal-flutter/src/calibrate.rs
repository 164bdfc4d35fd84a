//! `calibrate`: a case matched to measured cavity pressures and leakage
//! (docs/theory.md §16), through seal-calibrate.
//!
//! The data file is CSV with a header naming its columns, in any order, in
//! SI units: `p0`, `t0`, `pe` (Pa, K, Pa) and the measurements `m_dot`
//! (kg/s, the total leakage) and `p1` … `p<N−1>` (Pa, cavity 1 behind fin
//! 1); optionally `speed` (rad/s, carried along), `set` (a clearance-set
//! label), `c1` … `c<N>` (that set's clearances, m) and standard deviations
//! `sd_m_dot`, `sd_p1` …. An empty cell is a measurement not made. Lines
//! starting with `#` are comments.
//!
//! What is fitted follows the case unless the request says otherwise: a
//! case with effective gaps calibrates its gaps (per clearance set), one
//! with `clearances` its `[discharge]` model (a constant C_d per fin, or a
//! scale on the Laby3 C_d). The calibrated case is the case file with the
//! fitted inputs filled in, under a comment block naming the data's
//! SHA-256 and the fit.

use crate::case::{CaseFile, DischargeKind, DischargeSection, OneOrManyF64};
use crate::error::UserError;
use seal_calibrate::{CalibrationError, Fit, Forward};
use seal_flow::discharge::{CarryOver, Drawing};
use serde::Serialize;

mod data;
mod fits;
mod sample;
pub use data::{Row, read_points};
use fits::{GapKappa, Setup, gap_kappa, nearest_set};
pub use sample::{Draw, Flutter, parameter_draws, sample, wilson};

/// What is fitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FitKind {
    /// Per-fin effective gaps, per clearance set.
    Gaps,
    /// A constant C_d per fin (with the case's carry-over).
    Cd,
    /// One scale on the Laby3 C_d.
    Laby3Scale,
    /// C_d and μ per fin apart: never identifiable, asked for to be told so.
    CdMu,
}

impl FitKind {
    /// The name the command line and JSON use.
    pub fn name(self) -> &'static str {
        match self {
            FitKind::Gaps => "gaps",
            FitKind::Cd => "cd",
            FitKind::Laby3Scale => "laby3-scale",
            FitKind::CdMu => "cd-mu",
        }
    }
}

/// What the user asks of a calibration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Request {
    /// What to fit; `None`: what the case gives.
    pub fit: Option<FitKind>,
    /// Carry-over on every fin 2..N or none; `None`: the case's.
    pub carry_over: Option<CarryOver>,
}

/// The fit of one group of points (a clearance set, or all of them).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SetFit {
    /// The set's label (`all` without sets).
    pub label: String,
    /// The set's clearances, m, when the data give them.
    pub clearances: Option<Vec<f64>>,
    /// The data lines of its points.
    pub lines: Vec<usize>,
    /// The fit.
    pub fit: Fit,
}

/// The least stable mode of a case's run and its decision (crate::decision).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Least {
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// W, J.
    pub work_per_cycle: f64,
    /// The decision: `stable`, `neutral` or `unstable` (net of ζ_s where
    /// the case gives it for every mode).
    pub verdict: &'static str,
    /// Unstable modes of all, by the decision's criterion.
    pub unstable_modes: usize,
    /// Modes.
    pub modes: usize,
}

/// What `calibrate` found.
#[derive(Debug, Clone, Serialize)]
pub struct Calibration {
    /// The case file.
    pub case: String,
    /// The data file and its SHA-256.
    pub data: String,
    /// SHA-256 of the data file's text.
    pub data_sha256: String,
    /// What was fitted.
    pub fit: FitKind,
    /// The carry-over the fit used (the drawing's fits).
    pub carry_over: Option<&'static str>,
    /// One fit per clearance set (gaps), or one for all points.
    pub sets: Vec<SetFit>,
    /// The set (index into `sets`) whose fit the calibrated case takes and
    /// `--samples` draws from.
    pub reference: usize,
    /// κ_j per fin, where known.
    pub kappa: Vec<Option<f64>>,
    /// κ_j's standard error per fin, where κ_j comes from clearance sets
    /// whose fits have a covariance.
    pub kappa_std_errors: Vec<Option<f64>>,
    /// Where κ comes from.
    pub kappa_source: String,
    /// The least stable mode before calibration.
    pub before: Least,
    /// The same with the calibrated inputs.
    pub after: Least,
    /// The calibrated case's warnings, and what the calibration could not do.
    pub warnings: Vec<String>,
    /// P(flutter) with the fitted covariance, with `--samples`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flutter: Option<Flutter>,
    /// The calibrated case file's text.
    #[serde(skip)]
    pub calibrated_text: String,
    /// Per fin, whether the fit used carry-over (what `carry_over` says).
    #[serde(skip)]
    carry: Vec<bool>,
    /// What a gaps fit on a drawing carries into `[discharge]`.
    #[serde(skip)]
    carried: Option<Carried>,
}

/// The reference clearances and κ per fin a gaps fit on a drawing writes
/// as `[discharge] model = "calibrated"` (H = gaps (c/at_clearances)^κ).
#[derive(Debug, Clone, PartialEq)]
struct Carried {
    at_clearances: Vec<f64>,
    kappa: Vec<f64>,
    /// The sets (indices into [`Calibration::sets`]) κ was fitted over;
    /// empty when it came from the discharge model.
    kappa_sets: Vec<usize>,
}

/// A calibration error as one line naming the data file and, for a bad
/// measurement, its line and column (`rows` maps the library's row).
fn message(e: CalibrationError, data: &str, rows: &[&Row]) -> UserError {
    match e {
        CalibrationError::Data { row, column, why } => {
            let line = rows.get(row - 1).map_or(0, |r| r.line);
            UserError::new(format!("{data}: line {line}, column {column}: {why}"))
        }
        other => UserError::new(format!("{data}: {other}")),
    }
}

/// The least stable mode of `case`'s run, as its decision
/// (crate::decision) tells it.
fn least(case: &crate::case::Case) -> Result<Least, UserError> {
    let run = crate::run::evaluate(case, case.barotropy())?;
    let d = crate::decision::Decision::of(case, &run, None);
    let l = d.least_stable.ok_or_else(|| UserError::new(format!("{}: the case has no mode", case.source())))?;
    Ok(Least {
        nd: l.nd,
        frequency: l.frequency,
        work_per_cycle: l.work_per_cycle,
        verdict: d.verdict.name(),
        unstable_modes: d.unstable_modes,
        modes: d.modes,
    })
}

/// Calibrates the case `file` (read from `source`) to the data `data`
/// (read from `data_name`) as `request` asks.
///
/// # Errors
/// One line naming the file and field: bad data (line and column), a fit
/// the case cannot take (C_d without clearances), an unidentifiable
/// problem, or a fit that does not converge.
pub fn calibrate(
    file: &CaseFile,
    source: &str,
    data: &str,
    data_name: &str,
    request: &Request,
) -> Result<Calibration, UserError> {
    let case = file.validate(source)?;
    let seal = case.seal();
    let fins = seal.fins();
    let rows = read_points(data, data_name, fins)?;
    let forward = if seal.is_stepped() {
        Forward::stepped(*seal.gas(), seal.tip_radii().to_vec())
    } else {
        Forward::straight(*seal.gas(), seal.radius(), fins)
    };
    let drawing = case.drawing();
    let kind = request.fit.unwrap_or(match (drawing, file.discharge.as_ref().map(|d| d.model)) {
        (None, _) | (Some(_), Some(DischargeKind::Calibrated)) => FitKind::Gaps,
        (Some(_), Some(DischargeKind::Constant)) => FitKind::Cd,
        (Some(_), _) => FitKind::Laby3Scale,
    });
    let carry: Vec<bool> = match (request.carry_over, drawing) {
        (Some(CarryOver::Vermes), _) => (0..fins).map(|j| j > 0).collect(),
        (Some(CarryOver::None), _) => vec![false; fins],
        (None, Some(d)) => d.fins.iter().map(|f| f.carry_over).collect(),
        (None, None) => vec![false; fins],
    };
    let fits = Setup { case: &case, file, source, data_name, forward: &forward, carry: &carry }.fits(kind, &rows)?;
    let mut warnings = Vec::new();
    let case_c: Option<Vec<f64>> = drawing.map(Drawing::clearances);
    let reference = case_c.as_deref().map_or(0, |c0| nearest_set(&fits, c0));
    let at: Vec<f64> = fits[reference].clearances.clone().or(case_c).unwrap_or_default();
    let kappa_sets: Vec<usize> = (0..fits.len()).filter(|&k| fits[k].clearances.is_some()).collect();
    let with_clearances = kappa_sets.len();
    let GapKappa { kappa, std_errors: kappa_se, source: kappa_source } = if kind == FitKind::Gaps {
        gap_kappa(&fits, &kappa_sets, drawing, &at)
    } else {
        GapKappa { kappa: vec![None; fins], std_errors: vec![None; fins], source: String::new() }
    };
    // A gaps fit on a drawing carries κ as [discharge] model = "calibrated".
    let carried = (kind == FitKind::Gaps && drawing.is_some() && kappa.iter().all(Option::is_some)).then(|| Carried {
        at_clearances: at.clone(),
        kappa: kappa.iter().flatten().copied().collect(),
        kappa_sets: if with_clearances >= 2 { kappa_sets.clone() } else { Vec::new() },
    });
    let reference_fit = &fits[reference].fit;
    let calibrated = filled(file, kind, &reference_fit.values, &carry, carried.as_ref());
    warnings.extend(fit_warnings(kind, &fits, reference, carried.is_some(), with_clearances, &carry));
    let calibrated_case = calibrated.validate(source)?;
    let (kappa, kappa_source) = match (&calibrated_case.drawing(), kind) {
        (Some(d), k) if k != FitKind::Gaps => (
            d.fins.iter().map(|f| Some(f.kappa)).collect(),
            "from the calibrated discharge model (docs/theory.md §13)".into(),
        ),
        _ => (kappa, kappa_source),
    };
    let data_sha256 = crate::output::sha256_hex(data);
    let mut head = header(data_name, &data_sha256, kind, &fits, reference);
    let body = toml::to_string(&calibrated)
        .map_err(|e| UserError::new(format!("the calibrated case cannot be written: {e}")))?;
    let (before, after) = (least(&case)?, least(&calibrated_case)?);
    warnings.extend(calibrated_case.warnings().iter().cloned());
    let mut out = Calibration {
        case: source.to_owned(),
        data: data_name.to_owned(),
        data_sha256,
        fit: kind,
        carry_over: (kind != FitKind::Gaps).then(|| if carry.iter().any(|&c| c) { "vermes" } else { "none" }),
        carry,
        sets: fits,
        reference,
        kappa,
        kappa_std_errors: kappa_se,
        kappa_source,
        before,
        after,
        warnings,
        flutter: None,
        calibrated_text: String::new(),
        carried,
    };
    head += &format!("# kappa = {} ({})\n", kappa_list(&out), out.kappa_source);
    out.calibrated_text = format!("{head}\n{body}");
    Ok(out)
}

/// What a calibration of `kind` warns of: a gaps fit that does not carry κ
/// (`carried`), the clearance set the calibrated case takes of several
/// (`reference`; `with_clearances` of them have clearances), carry-over
/// fitted on some fins only.
fn fit_warnings(
    kind: FitKind,
    fits: &[SetFit],
    reference: usize,
    carried: bool,
    with_clearances: usize,
    carry: &[bool],
) -> Vec<String> {
    let mut warnings = Vec::new();
    if kind == FitKind::Gaps && !carried {
        warnings.push(if with_clearances >= 2 {
            "the calibrated case gives effective gaps without the drawing, so its modes' gap changes are the geometric ones (kappa (H/c) = 1), not the kappa the clearance sets give: add [geometry] clearances and tip_width to the case to carry it".into()
        } else {
            "the calibrated case gives effective gaps: its modes' gap changes are the geometric ones (kappa (H/c) = 1); data at a second clearance set, or a case with clearances, give kappa".into()
        });
    }
    if kind == FitKind::Gaps && fits.len() > 1 {
        warnings.push(format!(
            "the calibrated case takes the gaps of clearance set '{}' (of {}), {}",
            fits[reference].label,
            fits.len(),
            if carried {
                "the nearest the case's clearances, and follows the others by the fitted kappa"
            } else {
                "the first"
            }
        ));
    }
    if kind != FitKind::Gaps && carry.iter().skip(1).any(|&c| !c) && carry.iter().any(|&c| c) {
        warnings.push("carry-over was fitted on some fins only (the case's default for a stepped seal); the calibrated case's [discharge] carry_over = \"vermes\" forces it on every fin: check".into());
    }
    warnings
}

/// The comment lines that open the calibrated case file: the data and its
/// SHA-256, the fit, and every fitted value of the `reference` set.
fn header(data_name: &str, data_sha256: &str, kind: FitKind, fits: &[SetFit], reference: usize) -> String {
    let reference_fit = &fits[reference].fit;
    let mut head = format!(
        "# Calibrated by seal-flutter calibrate (docs/theory.md section 16) from\n# {data_name}, SHA-256 {data_sha256}:\n# fit {}, {} measurements, residual norm {:.6e}, condition {:.3e}\n",
        kind.name(),
        reference_fit.residuals.len(),
        reference_fit.residual_norm,
        reference_fit.condition
    );
    if fits.len() > 1 {
        head += &format!("# (clearance set '{}', {} of {})\n", fits[reference].label, reference + 1, fits.len());
    }
    for (k, n) in reference_fit.names.iter().enumerate() {
        let se = reference_fit.std_errors.as_ref().map_or("-".to_owned(), |s| format!("{:.4e}", s[k]));
        head += &format!("#   {n} = {:.9e} (standard error {se})\n", reference_fit.values[k]);
    }
    head
}

/// `file` with the fitted `values` of `kind` filled in: the gaps (as
/// `[discharge] model = "calibrated"` with `carried`'s κ on a drawing, in
/// place of any clearances without it), or `[discharge]` with the constant
/// C_d per fin or the Laby3 scale and the carry-over `carry` used.
fn filled(file: &CaseFile, kind: FitKind, values: &[f64], carry: &[bool], carried: Option<&Carried>) -> CaseFile {
    let mut out = file.clone();
    match kind {
        FitKind::Gaps => match carried {
            Some(k) => {
                out.discharge = Some(DischargeSection {
                    model: DischargeKind::Calibrated,
                    gaps: Some(values.to_vec()),
                    at_clearances: Some(k.at_clearances.clone()),
                    kappa: Some(k.kappa.clone()),
                    ..DischargeSection::default()
                });
            }
            None => {
                let g = &mut out.geometry;
                (g.gaps, g.gap_inlet, g.gap_exit) = (Some(values.to_vec()), None, None);
                if g.clearances.is_some() {
                    (g.clearances, g.tip_width, g.tip_widths) = (None, None, None);
                    out.discharge = None;
                }
            }
        },
        FitKind::Cd | FitKind::Laby3Scale => {
            let carry_over = Some(if carry.iter().any(|&c| c) { CarryOver::Vermes } else { CarryOver::None });
            let (model, cd, cd_scale) = match kind {
                FitKind::Cd => (DischargeKind::Constant, Some(OneOrManyF64::Many(values.to_vec())), None),
                _ => (DischargeKind::Laby3, None, Some(values[0])),
            };
            out.discharge = Some(DischargeSection { model, cd, carry_over, cd_scale, ..DischargeSection::default() });
        }
        FitKind::CdMu => {}
    }
    out
}

/// κ per fin as the text and the calibrated file show it: the value, ± its
/// standard error where known, `-` where κ is not known.
pub fn kappa_list(c: &Calibration) -> String {
    c.kappa
        .iter()
        .zip(&c.kappa_std_errors)
        .map(|(k, se)| match (k, se) {
            (Some(k), Some(se)) => format!("{k:.5} +- {se:.2e}"),
            (Some(k), None) => format!("{k:.5}"),
            _ => "-".into(),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The calibration as `calibrate` prints it.
pub fn to_text(c: &Calibration) -> String {
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(o, "seal-flutter calibrate: {} with {} (SHA-256 {})", c.case, c.data, &c.data_sha256[..16]);
    let _ = writeln!(
        o,
        "fit: {}{} (docs/theory.md section 16)",
        c.fit.name(),
        c.carry_over.map_or(String::new(), |k| format!(", carry-over {k}"))
    );
    for s in &c.sets {
        let f = &s.fit;
        let _ = writeln!(
            o,
            "\nset {} (data lines {}): {} measurements, {} parameters, residual norm {:.4e}, condition {:.3e}, {}",
            s.label,
            s.lines.iter().map(usize::to_string).collect::<Vec<_>>().join(", "),
            f.residuals.len(),
            f.values.len(),
            f.residual_norm,
            f.condition,
            if f.weighted {
                "weighted by the given standard deviations"
            } else {
                "unweighted (errors from the residual variance)"
            }
        );
        let _ = writeln!(o, "  {:<10} {:>14} {:>14}", "parameter", "value", "std error");
        for (k, n) in f.names.iter().enumerate() {
            let se = f.std_errors.as_ref().map_or("-".to_owned(), |s| format!("{:.4e}", s[k]));
            let _ = writeln!(o, "  {:<10} {:>14.6e} {:>14}", n, f.values[k], se);
        }
        if let Some(r) = &f.correlation {
            let _ = writeln!(o, "  correlation");
            for row in r {
                let _ = writeln!(o, "   {}", row.iter().map(|x| format!("{x:+.3}")).collect::<Vec<_>>().join(" "));
            }
        }
        let _ = writeln!(o, "  {:>5} {:<8} {:>14} {:>14} {:>10}", "line", "quantity", "measured", "model", "residual");
        for (r, line) in f.residuals.iter().map(|r| (r, s.lines.get(r.row - 1).copied().unwrap_or(0))) {
            let _ = writeln!(
                o,
                "  {:>5} {:<8} {:>14.6e} {:>14.6e} {:>+10.3e}",
                line, r.quantity, r.measured, r.model, r.normalised
            );
        }
    }
    let _ = writeln!(o, "\nkappa = d ln H/d ln c per fin: {} ({})", kappa_list(c), c.kappa_source);
    let show = |l: &Least| {
        format!(
            "{} (ND {} at {:.3} Hz, W = {:+.5e} J; {} of {} modes unstable)",
            l.verdict.to_uppercase(),
            l.nd,
            l.frequency,
            l.work_per_cycle,
            l.unstable_modes,
            l.modes
        )
    };
    let _ = writeln!(o, "verdict before: {}", show(&c.before));
    let _ = writeln!(o, "verdict after:  {}", show(&c.after));
    if let Some(f) = &c.flutter {
        let _ = writeln!(o, "{}", f.sentence());
        for (nd, freq, p) in &f.modes {
            let _ = writeln!(o, "  ND {nd:>4} at {freq:.3} Hz: P(unstable) {p:.4}");
        }
    }
    o
}
