//! The distributions of `[uncertainty]`: their checks, nominal values,
//! standard deviations and 5 %/95 % quantiles, and their samplers
//! (`rand_distr`).

use super::Dist;
use rand::rngs::StdRng;
use rand_distr::{Distribution, LogNormal, Normal, Uniform};

/// The z of the 5 % and 95 % quantiles of the standard normal.
const Z95: f64 = 1.6448536269514722;

impl Dist {
    pub(super) fn check(&self, field: &str) -> Result<(), String> {
        let ok = |x: f64| x.is_finite();
        match *self {
            Dist::Normal { mean, sd } if ok(mean) && ok(sd) && sd > 0.0 => Ok(()),
            Dist::Normal { .. } => Err(format!("{field}: a normal needs a finite mean and sd > 0")),
            Dist::Uniform { low, high } if ok(low) && ok(high) && low < high => Ok(()),
            Dist::Uniform { .. } => Err(format!("{field}: a uniform needs finite low < high")),
            Dist::Lognormal { median, sigma } if ok(median) && median > 0.0 && ok(sigma) && sigma > 0.0 => Ok(()),
            Dist::Lognormal { .. } => Err(format!("{field}: a lognormal needs median > 0 and sigma > 0")),
        }?;
        // The sensitivity runs the case at the 5 % and 95 % quantiles: both
        // must be numbers (sd = 1.2e308 puts them at ±inf).
        let (lo, hi) = self.p5_p95();
        if !(lo.is_finite() && hi.is_finite() && self.nominal().is_finite()) {
            return Err(format!(
                "{field}: its 5 % and 95 % quantiles ({} .. {}) overflow double precision: narrow the distribution",
                seal_flow::param::show(lo),
                seal_flow::param::show(hi)
            ));
        }
        Ok(())
    }

    /// The nominal value: the mean, the midpoint or the median.
    pub fn nominal(&self) -> f64 {
        match *self {
            Dist::Normal { mean, .. } => mean,
            Dist::Uniform { low, high } => 0.5 * low + 0.5 * high,
            Dist::Lognormal { median, .. } => median,
        }
    }

    /// The standard deviation of the input: sd; (high − low)/√12; and
    /// median·e^(σ²/2)·√(e^(σ²) − 1) for the lognormal.
    pub fn sd(&self) -> f64 {
        match *self {
            Dist::Normal { sd, .. } => sd,
            // Halves first: high − low overflows for ±1e308.
            Dist::Uniform { low, high } => (0.5 * high - 0.5 * low) / 3f64.sqrt(),
            Dist::Lognormal { median, sigma } => median * (0.5 * sigma * sigma).exp() * (sigma * sigma).exp_m1().sqrt(),
        }
    }

    /// The 5 % and 95 % quantiles (the ends of a tornado bar).
    pub fn p5_p95(&self) -> (f64, f64) {
        match *self {
            Dist::Normal { mean, sd } => (mean - Z95 * sd, mean + Z95 * sd),
            // Weighted sums: high − low overflows for ±1e308.
            Dist::Uniform { low, high } => (0.95 * low + 0.05 * high, 0.05 * low + 0.95 * high),
            Dist::Lognormal { median, sigma } => (median * (-Z95 * sigma).exp(), median * (Z95 * sigma).exp()),
        }
    }

    pub(super) fn sampler(&self) -> Sampler {
        // The parameters were checked by `check`, so every constructor succeeds.
        match *self {
            Dist::Normal { mean, sd } => Normal::new(mean, sd).map(Sampler::Normal),
            Dist::Uniform { low, high } => {
                return Uniform::new(low, high).map_or(Sampler::Fixed(low), Sampler::Uniform);
            }
            Dist::Lognormal { median, sigma } => LogNormal::new(median.ln(), sigma).map(Sampler::LogNormal),
        }
        .unwrap_or(Sampler::Fixed(self.nominal()))
    }
}

pub(super) enum Sampler {
    Normal(Normal<f64>),
    Uniform(Uniform<f64>),
    LogNormal(LogNormal<f64>),
    Fixed(f64),
}

impl Sampler {
    pub(super) fn draw(&self, rng: &mut StdRng) -> f64 {
        match self {
            Sampler::Normal(d) => d.sample(rng),
            Sampler::Uniform(d) => d.sample(rng),
            Sampler::LogNormal(d) => d.sample(rng),
            Sampler::Fixed(x) => *x,
        }
    }
}
