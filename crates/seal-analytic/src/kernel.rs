//! The allocation-free kernel behind the batch API and the stability map.
//!
//! Every model's out-of-phase pressure has the form (docs/theory.md §4)
//!
//! p̂_c = −Ω̃ (d + ẽh′ a) / (a² + Ω̃² d²),   d = d0 − d1 σ²,
//!
//! with the model's (a, d0, d1):
//!
//! | model | a | d0 | d1 |
//! |---|---|---|---|
//! | higher-order (exact) | 1 + α | Ω̂ | 1 |
//! | Eq. 29 as printed | 1 + α | Ω̂ | Ω̂ |
//! | Corral–Vega (isentropic) | 1 | 1 | 1 |
//! | isothermal | 1 | γ | 1 |
//!
//! At fixed (Ω, St) the denominator does not depend on ẽh′, so p̂_c is affine
//! in ẽh′: p̂_c = C_d + ẽh′ C_a. A map over an (ẽh′, St) grid computes the
//! pair (C_d, C_a) once per St column and then spends one multiply-add per
//! point.

use crate::auxiliary::Auxiliaries;
use crate::forms::w_tilde;
use crate::params::Model;

/// The coefficients (Ω̃, a, d0, d1) of one model at one (Ω, h′, γ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelCoefficients {
    /// Ω̃ = Ω/h′.
    pub omega_tilde: f64,
    /// a: 1 + α (higher-order, printed) or 1.
    pub a: f64,
    /// d0: Ω̂, 1 or γ.
    pub d0: f64,
    /// d1: 1, or Ω̂ for Eq. 29 as printed.
    pub d1: f64,
}

impl ModelCoefficients {
    /// The coefficients of `model` at Ω ≥ 0, h′ ≥ 1, γ > 1 (validated by the caller).
    #[inline]
    pub fn new(model: Model, omega: f64, h_prime: f64, gamma: f64) -> Self {
        let omega_tilde = omega / h_prime;
        match model {
            Model::HigherOrder | Model::Published => {
                let x = Auxiliaries::new(omega, h_prime, gamma);
                let d1 = if model == Model::Published { x.omega_hat } else { 1.0 };
                Self { omega_tilde, a: 1.0 + x.alpha, d0: x.omega_hat, d1 }
            }
            Model::Isentropic => Self { omega_tilde, a: 1.0, d0: 1.0, d1: 1.0 },
            Model::Isothermal => Self { omega_tilde, a: 1.0, d0: gamma, d1: 1.0 },
        }
    }

    /// (Ω̃, a, d, t) at σ = 1/St: d = d0 − d1 σ² and t = Ω̃ d, which both
    /// column pairs read.
    #[inline]
    fn at(&self, sigma: f64) -> (f64, f64, f64, f64) {
        let d = self.d0 - self.d1 * sigma * sigma;
        (self.omega_tilde, self.a, d, self.omega_tilde * d)
    }

    /// The column pair (C_d, C_a) at σ = 1/St.
    #[inline]
    pub fn column(&self, sigma: f64) -> Column {
        let (w, a, d, t) = self.at(sigma);
        if t.abs() <= 1.0 {
            let s = -w / (a * a + t * t);
            Column { cd: s * d, ca: s * a }
        } else {
            // Scaled by t = Ω̃d so that huge Ω̃ or σ give 0 rather than ∞/∞.
            let s = -1.0 / (a * a / t + t);
            Column { cd: s, ca: s * a / d }
        }
    }

    /// The in-phase pair: p̂_s = (a − ẽh′ Ω̃² d)/(a² + Ω̃² d²) = C_d + ẽh′ C_a
    /// at σ = 1/St (affine in ẽh′ like [`ModelCoefficients::column`]).
    #[inline]
    pub fn in_phase_column(&self, sigma: f64) -> Column {
        let (w, a, _, t) = self.at(sigma);
        if t.abs() <= 1.0 {
            let den = a * a + t * t;
            Column { cd: a / den, ca: -w * t / den }
        } else {
            let u = a / t;
            let q = u * u + 1.0;
            Column { cd: (u / t) / q, ca: -(w / t) / q }
        }
    }

    /// The stability function d0 + ẽh′ a − d1 σ², whose sign is the sign of
    /// −p̂_c (docs/theory.md §5): zero on the stability limit.
    #[inline]
    pub fn criterion(&self, sigma: f64, eh: f64) -> f64 {
        self.d0 + eh * self.a - self.d1 * sigma * sigma
    }
}

/// p̂_c = C_d + ẽh′ C_a at one (Ω, St) for every ẽh′.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    /// The ẽh′-independent part of p̂_c.
    pub cd: f64,
    /// The coefficient of ẽh′ in p̂_c.
    pub ca: f64,
}

impl Column {
    /// p̂_c at this column for torsion-centre parameter `eh`.
    #[inline]
    pub fn p_hat_c(&self, eh: f64) -> f64 {
        self.cd + eh * self.ca
    }

    /// W̃ = sign(ẽh′) p̂_c at this column.
    #[inline]
    pub fn w_tilde(&self, eh: f64) -> f64 {
        w_tilde(eh, self.p_hat_c(eh))
    }
}

/// Fills `out[j]` with W̃ at ẽh′ = `eh` and column `columns[j]`; the hot loop
/// of the stability map. Writes `min(columns.len(), out.len())` values.
#[inline]
pub fn fill_w_tilde(columns: &[Column], eh: f64, out: &mut [f64]) {
    let s = if eh > 0.0 {
        1.0
    } else if eh < 0.0 {
        -1.0
    } else {
        0.0
    };
    for (o, c) in out.iter_mut().zip(columns) {
        *o = s * (c.cd + eh * c.ca);
    }
}

/// Fills `out[i]` with p̂_c of `model` at (Ω, σ_i, ẽh′_i) for fixed h′ and
/// γ: the batch form of the scalar closed forms. Writes
/// `min(sigma.len(), eh.len(), out.len())` values. Inputs are assumed
/// validated.
pub fn fill_p_hat_c(model: Model, omega: f64, h_prime: f64, gamma: f64, sigma: &[f64], eh: &[f64], out: &mut [f64]) {
    let m = ModelCoefficients::new(model, omega, h_prime, gamma);
    for ((o, &s), &e) in out.iter_mut().zip(sigma).zip(eh) {
        *o = m.column(s).p_hat_c(e);
    }
}

/// The affine coefficients of (p̂_c, p̂_s) in ẽh′ at one (Ω, σ) with the
/// cavity swirling at M_s (docs/theory.md §9): the closed forms at
/// Ω_f = Ω(1 − σM_s), σ_f = σ/(1 − σM_s), zero where the wave is frozen.
/// `p_hat_s` is `None` for Eq. 29 as printed. Inputs are assumed validated.
#[inline]
pub fn affine_swirl(
    model: Model,
    omega: f64,
    sigma: f64,
    h_prime: f64,
    gamma: f64,
    swirl_mach: f64,
) -> (Column, Option<Column>) {
    let d = 1.0 - sigma * swirl_mach;
    let zero = Column { cd: 0.0, ca: 0.0 };
    if d == 0.0 {
        return (zero, (model != Model::Published).then_some(zero));
    }
    let c = ModelCoefficients::new(model, omega * d, h_prime, gamma);
    let s = sigma / d;
    (c.column(s), (model != Model::Published).then(|| c.in_phase_column(s)))
}
