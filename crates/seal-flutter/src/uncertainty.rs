//! Uncertain inputs (`[uncertainty]`, `run --samples N --seed S`): Monte
//! Carlo over the clearances, the operating point, the swirl, the frequency
//! and the torsion centre, and a one-at-a-time sensitivity (tornado).
//!
//! ```toml
//! [uncertainty]                                  # each entry optional
//! gap_factor = { dist = "normal", mean = 1.0, sd = 0.1 }        # multiplies every gap
//! # gap_factors = [{ dist = "normal", mean = 1.0, sd = 0.05 }, ...]  # or one factor per fin
//! p0 = { dist = "normal", mean = 2.0e5, sd = 5.0e3 }           # Pa
//! pe = { dist = "uniform", low = 0.9e5, high = 1.1e5 }         # Pa
//! t0 = { dist = "lognormal", median = 300.0, sigma = 0.05 }     # K
//! frequency = { dist = "uniform", low = 2000.0, high = 2600.0 } # Hz, replaces every mode's
//! swirl = { dist = "uniform", low = 40.0, high = 90.0 }         # m/s, a uniform cavity swirl
//! torsion_centre = { dist = "normal", mean = 3.95e-3, sd = 1e-3 } # m, replaces every rigid rotation's
//! torsion_centre_radius = { dist = "normal", mean = 0.10, sd = 0.01 } # m, r_c of every rotation (stepped seals)
//! ```
//!
//! Samples are drawn from one seeded generator (`rand`'s `StdRng`, the
//! distributions of `rand_distr`) in a fixed order and evaluated in parallel
//! in blocks, so the same seed gives the same bytes whatever the thread
//! count, and memory does not grow with the sample count: the percentiles
//! are streamed by the P² algorithm (Jain and Chlamtac 1985), five markers
//! per quantile. A sample whose inputs leave the model (pe ≥ p0, a gap that
//! closes, …) is counted in `samples_rejected` and left out.
//!
//! (Longer than 400 lines on purpose: the schema, the case mutation, the
//! Monte Carlo and the sensitivity share the one order of the inputs and
//! the one evaluation of a sampled case; the quantile estimator is apart.)

use crate::case::{Case, CaseFile, Edit, centre_radius_acts, checked_entries};
pub use crate::case::{Dist, Input, UncertaintySection};
use crate::error::UserError;
use crate::evaluation;
use rand::SeedableRng;
use rand::rngs::StdRng;
use rayon::prelude::*;
use seal_linear::Verdict;
use serde::Serialize;

mod dist;
mod quantile;
mod text;
use dist::Sampler;
use quantile::P2;
pub use text::to_text;

/// Checks the `[uncertainty]` of `file` (named `source`), whose validated
/// case is `case`, without sampling it: what [`monte_carlo`] refuses, found
/// when the case is loaded.
///
/// # Errors
/// One line naming `[uncertainty]` and the entry.
pub fn check(file: &CaseFile, section: &UncertaintySection, source: &str, case: &Case) -> Result<(), UserError> {
    crate::case::check_uncertainty(file, section, source, case)
}

/// The unit the tables show the input named `name` in, and the factor from
/// its SI value: pressures in kPa and lengths in mm (the units of the
/// report's inputs table), the others as given.
pub fn shown_unit_of(name: &str) -> (&'static str, f64) {
    match unit_of(name) {
        "Pa" => ("kPa", 1e-3),
        "m" => ("mm", 1e3),
        unit => (unit, 1.0),
    }
}

/// The unit of the input named `name` as [`Input::name`] writes it ("-"
/// for a factor, a fraction or an unknown name).
pub fn unit_of(name: &str) -> &'static str {
    [Input::P0, Input::Pe, Input::T0, Input::Swirl, Input::Frequency, Input::TorsionCentre, Input::TorsionCentreRadius]
        .into_iter()
        .find(|i| i.name() == name)
        .map_or("-", Input::unit)
}

/// Why a sample left the model, for counting: what its error is about
/// ([`UserError::subject`]: the field as the file names it, `[operating]
/// pe`, `[geometry] gaps`, …; a mode's check; a mode's solve). An error
/// about no one input (none is known that a sampled input reaches) is
/// counted by its message up to the first colon, the file's name left out.
fn reason(e: &UserError, source: &str) -> String {
    match e.subject() {
        Some(s) => s.to_owned(),
        None => {
            let m = e.message();
            let m = m.strip_prefix(source).and_then(|r| r.strip_prefix(": ")).unwrap_or(m);
            m.split(':').next().unwrap_or(m).to_owned()
        }
    }
}

/// One mode of one sample: W (J), ζ and the verdict.
type Sampled = (f64, Option<f64>, Verdict);

/// W (J) and ζ of every mode of the nominal case with `edits` (one
/// sample), or the error that took the sample out of the model: the summary
/// solve (W, verdict and ζ alone, with its certificate;
/// [`seal_linear::Labyrinth::summary_in`]).
fn evaluate(nominal: &Case, edits: &[Edit]) -> Result<Vec<Sampled>, UserError> {
    let case = nominal.edited(edits)?;
    let r = evaluation::summaries(&case, case.barotropy())?;
    Ok(r.iter().map(|m| (m.work_per_cycle, m.damping_ratio, m.verdict)).collect())
}

/// The 95 % Wilson score interval of `k` successes in `n` trials.
///
/// # Examples
/// ```
/// let (lo, hi) = seal_flutter::uncertainty::wilson(0, 100);
/// assert_eq!(lo, 0.0);
/// assert!((hi - 0.036994).abs() < 1e-6); // the "rule of three" is 0.03
/// assert_eq!(seal_flutter::uncertainty::wilson(100, 100).1, 1.0);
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

/// The statistics of one mode over the samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeStats {
    /// Nodal diameter.
    pub nd: i32,
    /// The nominal frequency, Hz.
    pub frequency: f64,
    /// The fraction of samples in which the mode is unstable.
    pub p_unstable: f64,
    /// Its standard error √(p(1−p)/N).
    pub p_unstable_stderr: f64,
    /// W (J): 5th, 50th and 95th percentiles.
    pub w_p5: f64,
    /// Median W, J.
    pub w_p50: f64,
    /// 95th percentile of W, J.
    pub w_p95: f64,
    /// ζ percentiles (without a modal inertia or mass: absent).
    pub zeta_p5: Option<f64>,
    /// Median ζ.
    pub zeta_p50: Option<f64>,
    /// 95th percentile of ζ.
    pub zeta_p95: Option<f64>,
}

/// One bar of the tornado: the least stable nominal mode's W (and ζ) with
/// one input at its 5 % and 95 % quantiles, the others nominal, and the
/// change per +1σ of the input: the secant slope across the bar times the
/// input's standard deviation, (W(x₉₅) − W(x₅))/(x₉₅ − x₅)·σ (from the
/// nominal point to the one end that evaluated, where the other left the
/// model).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// The input.
    pub input: String,
    /// Its 5 % quantile.
    pub low: f64,
    /// Its 95 % quantile.
    pub high: f64,
    /// Its nominal value (mean, midpoint or median).
    pub nominal: f64,
    /// Its standard deviation σ, in the input's unit.
    pub sd: f64,
    /// W at `low`, J (`None` if that input leaves the model).
    pub w_low: Option<f64>,
    /// W at `high`, J.
    pub w_high: Option<f64>,
    /// ζ at `low` (with a modal inertia or mass).
    pub zeta_low: Option<f64>,
    /// ζ at `high`.
    pub zeta_high: Option<f64>,
    /// ΔW per +1σ of the input, J (`None` where both ends left the model).
    pub w_per_sd: Option<f64>,
    /// Δζ per +1σ of the input (with a modal inertia or mass).
    pub zeta_per_sd: Option<f64>,
}

/// The change per +1σ of a quantity `y` across a bar: the secant from the
/// 5 % to the 95 % quantile, or from the nominal point to the one end that
/// evaluated, times σ.
fn per_sd(x: (f64, f64, f64), y: (Option<f64>, Option<f64>, Option<f64>), sd: f64) -> Option<f64> {
    let (lo, nom, hi) = x;
    let slope = match y {
        (Some(a), _, Some(b)) => (b - a) / (hi - lo),
        (Some(a), Some(n), None) => (n - a) / (nom - lo),
        (None, Some(n), Some(b)) => (b - n) / (hi - nom),
        _ => return None,
    };
    Some(slope * sd).filter(|v| v.is_finite())
}

/// The result of `run --samples`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Uncertainty {
    /// Samples drawn.
    pub samples: usize,
    /// Samples whose inputs left the model (left out of the statistics).
    pub samples_rejected: usize,
    /// The rejected samples per reason: the field the error named
    /// (`[operating] pe`, `[geometry] gaps`, …) and the count, sorted by
    /// the field.
    pub samples_rejected_by: std::collections::BTreeMap<String, usize>,
    /// The seed.
    pub seed: u64,
    /// Per mode, in the case's order.
    pub modes: Vec<ModeStats>,
    /// The fraction of the counted samples in which any mode is unstable,
    /// by the decision's criterion (net of ζ_s where every mode gives it).
    pub p_any_unstable: f64,
    /// Its 95 % Wilson interval (at 0 of n, the upper end is the bound).
    pub p_any_unstable_interval95: (f64, f64),
    /// The least stable nominal mode (ND, frequency) the tornado is about.
    pub sensitivity_mode: (i32, f64),
    /// One bar per uncertain input.
    pub sensitivity: Vec<Sensitivity>,
}

impl Uncertainty {
    /// The 95 % Wilson interval of mode `m`'s P(unstable) over the samples
    /// counted (at 0 of n its upper end is the bound).
    pub fn interval95(&self, m: &ModeStats) -> (f64, f64) {
        let counted = self.samples.saturating_sub(self.samples_rejected);
        wilson((m.p_unstable * counted as f64).round() as usize, counted)
    }
}

/// Samples per block: drawn in order, evaluated in parallel.
const BLOCK: usize = 1024;

/// Monte Carlo over the `[uncertainty]` of `file` (named `source`) with
/// `samples` draws from `seed`, plus the one-at-a-time sensitivity.
///
/// # Errors
/// No `[uncertainty]` section, an invalid distribution, zero samples, or a
/// nominal case that does not evaluate.
pub fn monte_carlo(
    file: &CaseFile,
    section: &UncertaintySection,
    source: &str,
    samples: usize,
    seed: u64,
    tick: &(dyn Fn(usize) + Sync),
) -> Result<Uncertainty, UserError> {
    let err = |m: String| UserError::new(format!("{source}: [uncertainty] {m}"));
    if samples == 0 {
        return Err(UserError::new("--samples = 0 is out of range: must be an integer >= 1"));
    }
    let entries = checked_entries(file, section, source)?;
    let inputs: Vec<Input> = entries.iter().map(|(n, _)| *n).collect();
    let mut nominal_file = file.clone();
    nominal_file.uncertainty = None;
    let nominal_case = nominal_file.validate(source)?;
    centre_radius_acts(file, &nominal_case, &inputs, source)?;
    let nominal = evaluation::evaluate(&nominal_case, nominal_case.barotropy())?;
    let nm = nominal.modes.len();
    let samplers: Vec<(Input, Sampler)> = entries.iter().map(|(n, d)| (*n, d.sampler())).collect();
    let mut rng = StdRng::seed_from_u64(seed);
    let quant = || [P2::new(0.05), P2::new(0.5), P2::new(0.95)];
    let mut w_q: Vec<[P2; 3]> = (0..nm).map(|_| quant()).collect();
    let mut z_q: Vec<[P2; 3]> = (0..nm).map(|_| quant()).collect();
    let mut unstable = vec![0usize; nm];
    // Any mode unstable per sample, by the decision's criterion: net of
    // ζ_s where every nominal mode has it (crate::decision).
    let structural: Option<Vec<f64>> =
        nominal.modes.iter().map(|m| m.net_damping_ratio().and(m.structural_damping)).collect();
    let mut any_unstable = 0usize;
    let (mut ok, mut done) = (0usize, 0usize);
    // Rejected samples per reason (their total is the count rejected).
    let mut by_reason: std::collections::BTreeMap<String, usize> = std::collections::BTreeMap::new();
    while done < samples {
        let k = BLOCK.min(samples - done);
        // Drawn in a fixed order from the one generator: reproducible.
        let block: Vec<Vec<f64>> = (0..k).map(|_| samplers.iter().map(|(_, s)| s.draw(&mut rng)).collect()).collect();
        let results: Vec<Result<Vec<Sampled>, String>> = block
            .par_iter()
            .map(|values| {
                let edits: Vec<Edit> = samplers.iter().zip(values).map(|((input, _), &x)| input.edit(x)).collect();
                match evaluate(&nominal_case, &edits) {
                    Ok(r) if r.len() == nm => Ok(r),
                    Ok(_) => Err("a different number of modes".to_owned()),
                    Err(e) => Err(reason(&e, source)),
                }
            })
            .collect();
        for r in &results {
            match r {
                Err(why) => *by_reason.entry(why.clone()).or_insert(0) += 1,
                Ok(modes) => {
                    ok += 1;
                    let unstable = |(i, &(_, z, v)): (usize, &Sampled)| match (&structural, z) {
                        (Some(zs), Some(z)) => z + zs[i] < 0.0,
                        _ => v == Verdict::Unstable,
                    };
                    any_unstable += usize::from(modes.iter().enumerate().any(unstable));
                }
            }
        }
        // Each mode's estimators take the block's samples in order, the
        // modes in parallel (the estimates are those of one thread).
        (&mut w_q, &mut z_q, &mut unstable).into_par_iter().enumerate().for_each(|(i, (w_q, z_q, unstable))| {
            for &(w, z, v) in results.iter().filter_map(|r| r.as_ref().ok()).map(|modes| &modes[i]) {
                w_q.iter_mut().for_each(|q| q.add(w));
                if let Some(z) = z {
                    z_q.iter_mut().for_each(|q| q.add(z));
                }
                if v == Verdict::Unstable {
                    *unstable += 1;
                }
            }
        });
        done += k;
        tick(done);
    }
    if ok == 0 {
        return Err(err(format!(
            "every one of the {samples} samples left the model (pe >= p0, a closing gap, ...): narrow the distributions"
        )));
    }
    let modes = nominal
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let p = unstable[i] as f64 / ok as f64;
            ModeStats {
                nd: m.nd,
                frequency: m.frequency,
                p_unstable: p,
                p_unstable_stderr: (p * (1.0 - p) / ok as f64).sqrt(),
                w_p5: w_q[i][0].value().unwrap_or(f64::NAN),
                w_p50: w_q[i][1].value().unwrap_or(f64::NAN),
                w_p95: w_q[i][2].value().unwrap_or(f64::NAN),
                zeta_p5: z_q[i][0].value(),
                zeta_p50: z_q[i][1].value(),
                zeta_p95: z_q[i][2].value(),
            }
        })
        .collect();
    let (sensitivity_mode, sensitivity) = one_at_a_time(&nominal_case, &nominal, &entries);
    Ok(Uncertainty {
        samples,
        samples_rejected: by_reason.values().sum(),
        samples_rejected_by: by_reason,
        seed,
        modes,
        p_any_unstable: any_unstable as f64 / ok as f64,
        p_any_unstable_interval95: wilson(any_unstable, ok),
        sensitivity_mode,
        sensitivity,
    })
}

/// The tornado: the decision's least stable mode of the nominal case (ND,
/// frequency), and its W and ζ with each input at its 5 % and 95 %
/// quantiles, the others nominal, with the change per +1σ.
fn one_at_a_time(
    nominal_case: &Case,
    nominal: &evaluation::RunResult,
    entries: &[(Input, Dist)],
) -> ((i32, f64), Vec<Sensitivity>) {
    // The tornado: the decision's least stable nominal mode (by its
    // amplitude-free measure, crate::ranking), one input at a time.
    let worst = crate::ranking::least_stable(nominal_case, nominal).map_or(0, |l| l.index);
    let sensitivity: Vec<Sensitivity> = entries
        .iter()
        .map(|(input, d)| {
            let (low, high) = d.p5_p95();
            let at = |x: f64| {
                evaluate(nominal_case, &[input.edit(x)])
                    .ok()
                    .and_then(|r| r.get(worst).copied())
                    .filter(|m| m.0.is_finite())
            };
            let (a, b) = (at(low), at(high));
            let (nominal, sd) = (d.nominal(), d.sd());
            let x = (low, nominal, high);
            let (w_low, w_high) = (a.map(|m| m.0), b.map(|m| m.0));
            let (zeta_low, zeta_high) = (a.and_then(|m| m.1), b.and_then(|m| m.1));
            // Where one end left the model, the secant runs from the
            // input's own nominal value (which need not be the case's).
            let mid = if a.is_none() || b.is_none() { at(nominal) } else { None };
            let (w0, z0) = (mid.map(|m| m.0), mid.and_then(|m| m.1));
            Sensitivity {
                input: input.name(),
                low,
                high,
                nominal,
                sd,
                w_low,
                w_high,
                zeta_low,
                zeta_high,
                w_per_sd: per_sd(x, (w_low, w0, w_high), sd),
                zeta_per_sd: per_sd(x, (zeta_low, z0, zeta_high), sd),
            }
        })
        .collect();
    let sensitivity_mode = nominal.modes.get(worst).map_or((0, 0.0), |m| (m.nd, m.frequency));
    (sensitivity_mode, sensitivity)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distribution_quantiles_and_checks() {
        let n = Dist::Normal { mean: 1.0, sd: 0.1 };
        let (lo, hi) = n.p5_p95();
        assert!((lo - 0.8355146).abs() < 1e-6 && (hi - 1.1644854).abs() < 1e-6);
        assert_eq!(Dist::Uniform { low: 0.0, high: 10.0 }.p5_p95(), (0.5, 9.5));
        assert!(Dist::Normal { mean: 1.0, sd: 0.0 }.check("p0").is_err());
        // σ: the normal's sd; (b − a)/√12; the lognormal's
        // m·e^(σ²/2)·√(e^(σ²) − 1) (m = 300, σ = 0.05: 15.0282 K).
        assert_eq!(n.sd(), 0.1);
        assert!((Dist::Uniform { low: 0.0, high: 12.0 }.sd() - 12f64.sqrt()).abs() < 1e-12);
        let ln = Dist::Lognormal { median: 300.0, sigma: 0.05 }.sd();
        assert!(
            (ln - 300.0 * 0.00125f64.exp() * 0.0025f64.exp_m1().sqrt()).abs() < 1e-9 && (ln - 15.0282).abs() < 1e-4
        );
        // Per +1σ: the secant across the bar, or to the nominal point.
        assert_eq!(per_sd((0.0, 1.0, 2.0), (Some(1.0), Some(2.0), Some(5.0)), 0.5), Some(1.0));
        assert_eq!(per_sd((0.0, 1.0, 2.0), (None, Some(2.0), Some(5.0)), 0.5), Some(1.5));
        assert_eq!(per_sd((0.0, 1.0, 2.0), (Some(1.0), Some(2.0), None), 0.5), Some(0.5));
        assert_eq!(per_sd((0.0, 1.0, 2.0), (None, Some(2.0), None), 0.5), None);
        assert!(Dist::Uniform { low: 2.0, high: 1.0 }.check("p0").is_err());
        assert!(Dist::Lognormal { median: -1.0, sigma: 0.1 }.check("t0").is_err());
    }
}
