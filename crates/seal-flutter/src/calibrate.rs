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
use seal_calibrate::{CalibrationError, Drawn, Fit, Forward, Point, Unknowns, direct_gaps, fit, kappa_from_sets};
use seal_flow::discharge::CarryOver;
use serde::Serialize;

mod data;
use data::sets;
pub use data::{Row, read_points};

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

/// The least stable mode of a case's run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Least {
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// W, J.
    pub work_per_cycle: f64,
    /// `stable`, `neutral` or `unstable`.
    pub verdict: &'static str,
    /// Unstable modes of all.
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
    /// κ_j per fin, where known.
    pub kappa: Vec<Option<f64>>,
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

/// The least stable mode of `case`'s run.
fn least(case: &crate::case::Case) -> Result<Least, UserError> {
    let run = crate::run::evaluate(case, case.barotropy)?;
    let l = crate::run::least_stable(&run)
        .ok_or_else(|| UserError::new(format!("{}: the case has no mode", case.source)))?;
    let unstable = run.modes.iter().filter(|m| m.verdict == seal_linear::Verdict::Unstable).count();
    Ok(Least {
        nd: l.nd,
        frequency: l.frequency,
        work_per_cycle: l.work_per_cycle,
        verdict: l.verdict.name(),
        unstable_modes: unstable,
        modes: run.modes.len(),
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
    let seal = &case.seal;
    let fins = seal.fins();
    let rows = read_points(data, data_name, fins)?;
    let forward = if seal.is_stepped() {
        Forward::stepped(*seal.gas(), seal.tip_radii().to_vec())
    } else {
        Forward::straight(*seal.gas(), seal.radius(), fins)
    };
    let drawing = case.drawing.as_ref();
    let kind = request.fit.unwrap_or(match (drawing, file.discharge.as_ref().map(|d| d.model)) {
        (None, _) => FitKind::Gaps,
        (Some(_), Some(DischargeKind::Constant)) => FitKind::Cd,
        (Some(_), _) => FitKind::Laby3Scale,
    });
    let carry: Vec<bool> = match (request.carry_over, drawing) {
        (Some(CarryOver::Vermes), _) => (0..fins).map(|j| j > 0).collect(),
        (Some(CarryOver::None), _) => vec![false; fins],
        (None, Some(d)) => d.fins.iter().map(|f| f.carry_over).collect(),
        (None, None) => vec![false; fins],
    };
    let drawn = |what: &str| -> Result<Drawn, UserError> {
        let d = drawing.ok_or_else(|| {
            UserError::new(format!(
                "{source}: --fit {what} fits the discharge model of [geometry] clearances (with tip_width), which the case does not give: fit its effective gaps (--fit gaps)"
            ))
        })?;
        Ok(Drawn {
            clearances: d.fins.iter().map(|f| f.clearance).collect(),
            tip_widths: d.fins.iter().map(|f| f.tip_width).collect(),
            pitch: seal.pitch(),
            carry_over: carry.clone(),
        })
    };
    let groups = sets(&rows);
    let mut warnings = Vec::new();
    let mut fits = Vec::new();
    let fit_of = |unknowns: &Unknowns, members: &[&Row], start: &[f64]| -> Result<Fit, UserError> {
        let points: Vec<Point> = members.iter().map(|r| r.point.clone()).collect();
        fit(&forward, &points, unknowns, start).map_err(|e| message(e, data_name, members))
    };
    match kind {
        FitKind::Gaps => {
            for (label, members) in &groups {
                // Start from the direct inversion of the set's first complete point.
                let start = members
                    .iter()
                    .find_map(|r| direct_gaps(&forward, &r.point).ok())
                    .unwrap_or_else(|| seal.gaps().to_vec());
                let f = fit_of(&Unknowns::Gaps, members, &start)?;
                fits.push(SetFit {
                    label: label.clone(),
                    clearances: members[0].point.clearances.clone(),
                    lines: members.iter().map(|r| r.line).collect(),
                    fit: f,
                });
            }
        }
        FitKind::Cd | FitKind::Laby3Scale | FitKind::CdMu => {
            let d = drawn(kind.name())?;
            let cd: Vec<f64> = drawing.map(|w| w.fins.iter().map(|f| f.cd).collect()).unwrap_or_default();
            let (unknowns, start) = match kind {
                FitKind::Cd => (Unknowns::ConstantCd(d), cd),
                FitKind::Laby3Scale => {
                    (Unknowns::Laby3Scale(d), vec![file.discharge.as_ref().and_then(|s| s.cd_scale).unwrap_or(1.0)])
                }
                _ => {
                    // C_d over the drawing's μ, and μ's factor 1.
                    let start = cd.iter().copied().chain(std::iter::repeat_n(1.0, fins)).collect();
                    (Unknowns::CdAndMu(d), start)
                }
            };
            let all: Vec<&Row> = rows.iter().collect();
            let f = fit_of(&unknowns, &all, &start)?;
            fits.push(SetFit {
                label: "all".into(),
                clearances: None,
                lines: all.iter().map(|r| r.line).collect(),
                fit: f,
            });
        }
    }
    // The calibrated case file.
    let first = &fits[0].fit;
    let calibrated = filled(file, kind, &first.values, &carry);
    if kind == FitKind::Gaps && file.geometry.clearances.is_some() {
        warnings.push("the calibrated case gives effective gaps in place of the clearances: its modes' gap changes are the geometric ones (kappa (H/c) = 1); fit the discharge model (--fit cd or laby3-scale) to keep the drawing's kappa".into());
    }
    if kind == FitKind::Gaps && fits.len() > 1 {
        warnings.push(format!(
            "the calibrated case takes the gaps of clearance set '{}' (the first of {})",
            fits[0].label,
            fits.len()
        ));
    }
    if kind != FitKind::Gaps && carry.iter().skip(1).any(|&c| !c) && carry.iter().any(|&c| c) {
        warnings.push("carry-over was fitted on some fins only (the case's default for a stepped seal); the calibrated case's [discharge] carry_over = \"vermes\" forces it on every fin: check".into());
    }
    // κ: from clearance sets, or from the calibrated discharge model.
    let with_clearances: Vec<(Vec<f64>, Vec<f64>)> =
        fits.iter().filter_map(|s| s.clearances.clone().map(|c| (c, s.fit.values.clone()))).collect();
    let calibrated_case = calibrated.validate(source)?;
    let (kappa, kappa_source) = if kind == FitKind::Gaps && with_clearances.len() >= 2 {
        (
            kappa_from_sets(&with_clearances),
            format!("from the gaps of {} clearance sets (d ln H/d ln c)", with_clearances.len()),
        )
    } else if let Some(d) = &calibrated_case.drawing {
        (
            d.fins.iter().map(|f| Some(f.kappa)).collect(),
            "from the calibrated discharge model (docs/theory.md §13)".into(),
        )
    } else {
        (vec![None; fins], "not known: no data at a second clearance set and no discharge model (steady data at one clearance cannot give kappa)".into())
    };
    let data_sha256 = crate::report::sha256_hex(data);
    let mut head = format!(
        "# Calibrated by seal-flutter calibrate (docs/theory.md section 16) from\n# {data_name}, SHA-256 {data_sha256}:\n# fit {}, {} measurements, residual norm {:.6e}, condition {:.3e}\n",
        kind.name(),
        first.residuals.len(),
        first.residual_norm,
        first.condition
    );
    for (k, n) in first.names.iter().enumerate() {
        let se = first.std_errors.as_ref().map_or("-".to_owned(), |s| format!("{:.4e}", s[k]));
        head += &format!("#   {n} = {:.9e} (standard error {se})\n", first.values[k]);
    }
    head += &format!("# kappa {kappa_source}\n");
    let body = toml::to_string(&calibrated)
        .map_err(|e| UserError::new(format!("the calibrated case cannot be written: {e}")))?;
    let (before, after) = (least(&case)?, least(&calibrated_case)?);
    warnings.extend(calibrated_case.warnings.iter().cloned());
    Ok(Calibration {
        case: source.to_owned(),
        data: data_name.to_owned(),
        data_sha256,
        fit: kind,
        carry_over: (kind != FitKind::Gaps).then(|| if carry.iter().any(|&c| c) { "vermes" } else { "none" }),
        carry,
        sets: fits,
        kappa,
        kappa_source,
        before,
        after,
        warnings,
        flutter: None,
        calibrated_text: format!("{head}\n{body}"),
    })
}

/// `file` with the fitted `values` of `kind` filled in: the gaps (in place
/// of any clearances), or `[discharge]` with the constant C_d per fin or the
/// Laby3 scale and the carry-over `carry` used.
fn filled(file: &CaseFile, kind: FitKind, values: &[f64], carry: &[bool]) -> CaseFile {
    let mut out = file.clone();
    match kind {
        FitKind::Gaps => {
            let g = &mut out.geometry;
            (g.gaps, g.gap_inlet, g.gap_exit) = (Some(values.to_vec()), None, None);
            if g.clearances.is_some() {
                (g.clearances, g.tip_width, g.tip_widths) = (None, None, None);
                out.discharge = None;
            }
        }
        FitKind::Cd | FitKind::Laby3Scale => {
            let carry_over = Some(if carry.iter().any(|&c| c) { CarryOver::Vermes } else { CarryOver::None });
            let (model, cd, cd_scale) = match kind {
                FitKind::Cd => (DischargeKind::Constant, Some(OneOrManyF64::Many(values.to_vec())), None),
                _ => (DischargeKind::Laby3, None, Some(values[0])),
            };
            out.discharge = Some(DischargeSection { model, cd, carry_over, cd_scale });
        }
        FitKind::CdMu => {}
    }
    out
}

/// P(flutter) of the calibrated case with its parameters drawn from the
/// fit's covariance (docs/theory.md §16).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flutter {
    /// Samples drawn.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// Samples whose parameters left the model (not counted).
    pub samples_rejected: usize,
    /// The fraction of the counted samples with any mode unstable.
    pub p_flutter: f64,
    /// Its 95 % Wilson interval.
    pub interval95: (f64, f64),
    /// Per mode (ND, frequency in Hz): the fraction in which it is unstable.
    pub modes: Vec<(i32, f64, f64)>,
}

impl Flutter {
    /// P(flutter) in words, as the text and the page say it.
    pub fn sentence(&self) -> String {
        format!(
            "P(flutter) of the calibrated case with the fitted covariance: {:.4} (95 % Wilson {:.4} to {:.4}) over {} samples (seed {}{})",
            self.p_flutter,
            self.interval95.0,
            self.interval95.1,
            self.samples - self.samples_rejected,
            self.seed,
            if self.samples_rejected > 0 {
                format!(", {} left the model", self.samples_rejected)
            } else {
                String::new()
            }
        )
    }
}

/// The 95 % Wilson score interval of `k` successes in `n` trials.
///
/// # Examples
/// ```
/// let (lo, hi) = seal_flutter::calibrate::wilson(0, 100);
/// assert_eq!(lo, 0.0);
/// assert!((hi - 0.036994).abs() < 1e-6); // the "rule of three" is 0.03
/// assert_eq!(seal_flutter::calibrate::wilson(100, 100).1, 1.0);
/// ```
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (z, n, p) = (1.959_963_984_540_054, n as f64, k as f64 / n as f64);
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / (1.0 + z * z / n);
    // The interval holds p itself (rounding at 0 of n or n of n must not
    // put p outside it).
    ((centre - half).clamp(0.0, p), (centre + half).clamp(p, 1.0))
}

/// `samples` draws of the calibrated parameters from the fit's covariance
/// (ln p ~ N(ln p̂, C), correlated through C's Cholesky factor; `seed`
/// seeds the one generator), each the case `file` with those parameters
/// filled in and solved by the summary solve: P(any mode unstable) with
/// its Wilson interval, and per mode.
///
/// # Errors
/// A fit without a covariance (no degrees of freedom and no standard
/// deviations), `samples` = 0, or a nominal case that does not run.
pub fn sample(c: &Calibration, file: &CaseFile, source: &str, samples: usize, seed: u64) -> Result<Flutter, UserError> {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    if samples == 0 {
        return Err(UserError::new("--samples = 0 is out of range: must be an integer >= 1"));
    }
    let fit = &c.sets[0].fit;
    fit.covariance_ln.as_ref().ok_or_else(|| {
        UserError::new(format!(
            "{}: --samples needs the fit's covariance, which an exact fit without standard deviations lacks: give more measurements than parameters, or sd_ columns",
            c.data
        ))
    })?;
    let n = fit.values.len();
    if fit.draw(&vec![0.0; n]).is_none() {
        return Err(UserError::new(format!("{}: the fit's covariance is not positive definite", c.data)));
    }
    let carry = &c.carry;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let nominal = filled(file, c.fit, &fit.values, carry).validate(source)?;
    let modes: Vec<(i32, f64)> = nominal.modes.iter().map(|m| (m.nodal_diameter(), m.frequency())).collect();
    let (mut any, mut counted, mut rejected) = (0usize, 0usize, 0usize);
    let mut per_mode = vec![0usize; modes.len()];
    for _ in 0..samples {
        let z: Vec<f64> = (0..n).map(|_| StandardNormal.sample(&mut rng)).collect();
        let Some(values) = fit.draw(&z) else {
            return Err(UserError::new("the fit's covariance is not positive definite"));
        };
        let Ok(case) = filled(file, c.fit, &values, carry).validate(source) else {
            rejected += 1;
            continue;
        };
        let Ok(summary) = crate::run::summaries(&case, case.barotropy) else {
            rejected += 1;
            continue;
        };
        counted += 1;
        let unstable: Vec<bool> = summary.iter().map(|s| s.verdict == seal_linear::Verdict::Unstable).collect();
        any += usize::from(unstable.iter().any(|&u| u));
        for (k, u) in unstable.iter().enumerate() {
            per_mode[k] += usize::from(*u);
        }
    }
    let frac = |k: usize| if counted == 0 { 0.0 } else { k as f64 / counted as f64 };
    Ok(Flutter {
        samples,
        seed,
        samples_rejected: rejected,
        p_flutter: frac(any),
        interval95: wilson(any, counted),
        modes: modes.iter().zip(&per_mode).map(|(&(nd, f), &k)| (nd, f, frac(k))).collect(),
    })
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
    let kappa: Vec<String> = c.kappa.iter().map(|k| k.map_or("-".into(), |k| format!("{k:.5}"))).collect();
    let _ = writeln!(o, "\nkappa = d ln H/d ln c per fin: {} ({})", kappa.join(", "), c.kappa_source);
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
