//! P(flutter) of a calibrated case with its fitted parameters drawn from
//! their covariance (docs/theory.md §16).

use super::{Calibration, Carried, filled};
use crate::case::CaseFile;
use crate::error::UserError;
use seal_calibrate::kappa_from_sets;
use serde::Serialize;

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

pub use crate::uncertainty::wilson;

/// One draw of the calibrated parameters ([`parameter_draws`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Draw {
    /// The reference set's parameters (as [`seal_calibrate::Fit::values`]).
    pub values: Vec<f64>,
    /// κ per fin, where the calibrated case carries κ of its own.
    pub kappa: Option<Vec<f64>>,
}

/// `samples` draws of the calibrated parameters from the fit's covariance
/// (ln p ~ N(ln p̂, C), correlated through C's Cholesky factor; `seed`
/// seeds the one generator): per draw the reference set's parameters and,
/// for a gaps fit carrying κ from clearance sets, κ per fin fitted again
/// from every such set drawn from its own fit (their points are apart, so
/// the sets are independent): the gaps' and κ's uncertainties both reach
/// the verdict. κ is `None` where the calibrated case carries none of its
/// own (or it comes from the discharge model, fixed).
///
/// # Errors
/// A fit without a covariance (no degrees of freedom and no standard
/// deviations) or not positive definite.
pub fn parameter_draws(c: &Calibration, samples: usize, seed: u64) -> Result<Vec<Draw>, UserError> {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let kappa_sets: &[usize] = c.carried.as_ref().map_or(&[], |k| &k.kappa_sets);
    let drawn: Vec<usize> =
        std::iter::once(c.reference).chain(kappa_sets.iter().copied().filter(|&k| k != c.reference)).collect();
    for &k in &drawn {
        let set = &c.sets[k];
        set.fit.covariance_ln.as_ref().ok_or_else(|| {
            UserError::new(format!(
                "{}: --samples needs the fit's covariance{}, which an exact fit without standard deviations lacks: give more measurements than parameters, or sd_ columns",
                c.data,
                if c.sets.len() > 1 { format!(" in clearance set '{}'", set.label) } else { String::new() }
            ))
        })?;
        if set.fit.draw(&vec![0.0; set.fit.values.len()]).is_none() {
            return Err(UserError::new(format!("{}: the fit's covariance is not positive definite", c.data)));
        }
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..samples)
        .map(|_| {
            let mut values: Vec<Vec<f64>> = Vec::with_capacity(drawn.len());
            for &k in &drawn {
                let f = &c.sets[k].fit;
                let z: Vec<f64> = (0..f.values.len()).map(|_| StandardNormal.sample(&mut rng)).collect();
                values.push(f.draw(&z).ok_or_else(|| UserError::new("the fit's covariance is not positive definite"))?);
            }
            let kappa = c.carried.as_ref().map(|k| {
                let mut kappa = k.kappa.clone();
                if !kappa_sets.is_empty() {
                    let pairs: Vec<(Vec<f64>, Vec<f64>)> = kappa_sets
                        .iter()
                        .map(|&s| {
                            let at = drawn.iter().position(|&d| d == s).unwrap_or(0);
                            (c.sets[s].clearances.clone().unwrap_or_default(), values[at].clone())
                        })
                        .collect();
                    for (j, kj) in kappa_from_sets(&pairs).into_iter().enumerate() {
                        kappa[j] = kj.unwrap_or(kappa[j]);
                    }
                }
                kappa
            });
            Ok(Draw { values: values.swap_remove(0), kappa })
        })
        .collect()
}

/// `samples` draws of [`parameter_draws`], each the case `file` with those
/// parameters filled in and solved by the summary solve: P(any mode
/// unstable) with its Wilson interval, and per mode.
///
/// # Errors
/// As [`parameter_draws`], `samples` = 0, or a nominal case that does not
/// run.
pub fn sample(c: &Calibration, file: &CaseFile, source: &str, samples: usize, seed: u64) -> Result<Flutter, UserError> {
    if samples == 0 {
        return Err(UserError::new("--samples = 0 is out of range: must be an integer >= 1"));
    }
    let draws = parameter_draws(c, samples, seed)?;
    let fit = &c.sets[c.reference].fit;
    let carry = &c.carry;
    let nominal = filled(file, c.fit, &fit.values, carry, c.carried.as_ref()).validate(source)?;
    let modes: Vec<(i32, f64)> =
        nominal.modes().iter().map(|m| (m.mode().nodal_diameter(), m.mode().frequency())).collect();
    let (mut any, mut counted, mut rejected) = (0usize, 0usize, 0usize);
    let mut per_mode = vec![0usize; modes.len()];
    for Draw { values, kappa } in draws {
        let carried = c.carried.as_ref().zip(kappa).map(|(k, kappa)| Carried { kappa, ..k.clone() });
        let Ok(case) = filled(file, c.fit, &values, carry, carried.as_ref()).validate(source) else {
            rejected += 1;
            continue;
        };
        let Ok(summary) = crate::run::summaries(&case, case.barotropy()) else {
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
