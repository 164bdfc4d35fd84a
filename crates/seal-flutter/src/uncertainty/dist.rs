//! The samplers of `[uncertainty]`'s distributions (`rand_distr`); their
//! checks, nominal values, standard deviations and quantiles are the
//! case's (`case/sections.rs`).

use super::Dist;
use rand::rngs::StdRng;
use rand_distr::{Distribution, LogNormal, Normal, Uniform};

impl Dist {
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
