//! Every mode of a case solved: one row per mode (W, ζ, the verdict, the
//! groups and the per-cavity solution), or W, ζ and the verdict alone by
//! the summary solve. What `run`, the decision, the sweep and the
//! uncertainty all read; `run` renders it (text, JSON, CSV).

use crate::case::{Case, CaseMode};
use crate::error::UserError;
use seal_linear::{Barotropy, Groups, Verdict};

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
        net_damping_ratio(self.damping_ratio, self.structural_damping)
    }

    /// The verdict with the structure's damping: stable when ζ + ζ_s > 0,
    /// unstable when < 0; without structural damping (or ζ_s = 0) the
    /// aerodynamic verdict, neutral level included.
    pub fn net_verdict(&self) -> Option<Verdict> {
        net_verdict(self.verdict, self.damping_ratio, self.structural_damping)
    }
}

/// ζ + ζ_s of a mode of damping ratio `zeta` and structural damping
/// `structural_damping`: as [`ModeRow::net_damping_ratio`].
pub(crate) fn net_damping_ratio(zeta: Option<f64>, structural_damping: Option<f64>) -> Option<f64> {
    Some(zeta? + structural_damping?)
}

/// The verdict with the structure's damping ζ_s of a mode of aerodynamic
/// `verdict` and damping ratio `zeta`: as [`ModeRow::net_verdict`].
pub(crate) fn net_verdict(verdict: Verdict, zeta: Option<f64>, structural_damping: Option<f64>) -> Option<Verdict> {
    let net = net_damping_ratio(zeta, structural_damping)?;
    Some(if structural_damping == Some(0.0) || net == 0.0 {
        verdict
    } else if net > 0.0 {
        Verdict::Stable
    } else {
        Verdict::Unstable
    })
}

/// The k a row reports (Eq. 37): the two-fin closed form's own group
/// where the seal takes it (`groups`), `omega_over_st` (Ω/St of the first
/// cavity, equal to it to rounding) otherwise.
pub(crate) fn reported_k(groups: Option<&Groups>, omega_over_st: f64) -> f64 {
    groups.map_or(omega_over_st, |g| g.k)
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
pub(crate) fn evaluate_range(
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
                k: reported_k(r.groups.as_ref(), r.k()),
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

/// Checks that the modes `range` of `case` solve, keeping nothing: the
/// solve a row takes ([`scalars_mapped`], on the rayon pool), certified
/// in its one pass at any ND (the summary solve's a priori bound fails at
/// a high ND, where it takes the full solve after its own).
///
/// # Errors
/// A one-line [`UserError`] naming the first nodal diameter whose solve
/// failed.
pub(crate) fn check_modes(case: &Case, barotropy: Barotropy, range: std::ops::Range<usize>) -> Result<(), UserError> {
    scalars_mapped(case, barotropy, range, |_| ()).map(drop)
}

/// The summary solve of the modes `range` of `case`, one at a time in one
/// workspace: what [`summaries`] collects and `run::stream`'s check drops.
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

/// The most modes per task of [`scalars_mapped`].
const SCALARS_CHUNK: usize = 2048;

/// `f` of the one-per-mode numbers of the modes `range` of `case` with
/// `barotropy`: the full solve's, bit for bit, without its per-cavity
/// lists ([`seal_linear::Labyrinth::scalars_in`]), what the `--csv` table
/// prints. The modes are solved in chunks (eight per thread, at most
/// [`SCALARS_CHUNK`] modes each) on the rayon pool, a workspace reused
/// within each of the pool's jobs, each chunk's modes in turn
/// ([`seal_linear::Labyrinth::scalars_each`]: a run of modes of one
/// frequency and shape forms their Ω_k and forcing once); each mode's
/// numbers are the same whichever thread solves it. Returned chunk by
/// chunk in the case's order.
///
/// # Errors
/// The one-line [`UserError`] of the first mode, in the case's order,
/// whose solve failed.
pub(crate) fn scalars_mapped<T: Send>(
    case: &Case,
    barotropy: Barotropy,
    range: std::ops::Range<usize>,
    f: impl Fn(&seal_linear::ModeScalars) -> T + Sync,
) -> Result<Vec<Vec<T>>, UserError> {
    use rayon::prelude::*;
    let modes = &case.modes()[range];
    let per = (modes.len() / (8 * rayon::current_num_threads().max(1))).clamp(1, SCALARS_CHUNK);
    let chunks: Vec<Result<Vec<T>, UserError>> = modes
        .par_chunks(per)
        .map_init(seal_linear::MultiWorkspace::new, |ws, modes| {
            let solved = case.seal().scalars_each(ws, modes.iter().map(CaseMode::mode), barotropy, case.options());
            solved.zip(modes).map(|(s, cm)| s.map(|s| f(&s)).map_err(|e| mode_error(case, cm.mode(), e))).collect()
        })
        .collect();
    chunks.into_iter().collect()
}

/// The one-line error of a mode whose solve failed, naming it.
fn mode_error(case: &Case, m: &seal_linear::Mode, e: seal_linear::LinearError) -> UserError {
    UserError::new(format!(
        "{}: ND {} at {} Hz: {e}",
        case.source(),
        m.nodal_diameter(),
        seal_flow::param::show(m.frequency())
    ))
    .about("a mode's solve")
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
