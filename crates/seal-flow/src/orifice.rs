//! The quasi-steady orifice function of a fin (Eq. 3, Eq. 5) and its
//! log-slope, docs/theory.md §1.

use crate::error::FlowError;
use crate::param::{ParamError, check};
use serde::Serialize;

/// A validated heat-capacity ratio γ and the constants of the orifice
/// function that depend on it only.
///
/// # Examples
/// ```
/// let o = seal_flow::Orifice::new(1.4).unwrap();
/// assert!((o.pi_star() - 1.892929).abs() < 1e-6);
/// assert!((o.f_e() - 0.684731).abs() < 1e-6);
/// assert_eq!(o.f(1.0).unwrap(), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Orifice {
    gamma: f64,
    pi_star: f64,
    /// ln π*, where a fin chokes in the logarithmic variable.
    pub(crate) ln_pi_star: f64,
    f_e: f64,
    /// (γ+1)/(2γ), the exponent of π in front of the square root.
    e1: f64,
    /// (γ−1)/γ, the exponent inside the square root.
    e2: f64,
    /// 2γ/(γ−1).
    c: f64,
}

impl Orifice {
    /// Builds the orifice function for heat-capacity ratio `gamma`.
    ///
    /// # Errors
    /// [`FlowError::Param`] naming `gamma` outside the one policy
    /// [`check::gamma`] (finite, from 1 + 1e-6 to 10).
    pub fn new(gamma: f64) -> Result<Self, FlowError> {
        let gamma = check::gamma(gamma)?;
        let e1 = (gamma + 1.0) / (2.0 * gamma);
        let e2 = (gamma - 1.0) / gamma;
        // ln((γ+1)/2) = ln1p((γ−1)/2): exact as γ → 1, where the exponents
        // γ/(γ−1) grow without bound.
        let ln_half = (0.5 * (gamma - 1.0)).ln_1p();
        let ln_pi_star = gamma / (gamma - 1.0) * ln_half;
        let pi_star = ln_pi_star.exp();
        let f_e = gamma.sqrt() * (-(gamma + 1.0) / (2.0 * (gamma - 1.0)) * ln_half).exp();
        let c = 2.0 * gamma / (gamma - 1.0);
        Ok(Self { gamma, pi_star, ln_pi_star, f_e, e1, e2, c })
    }

    /// The heat-capacity ratio γ.
    #[inline]
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The choking pressure ratio π* = ((γ+1)/2)^(γ/(γ−1)) (1.8929 for γ = 1.4).
    #[inline]
    pub fn pi_star(&self) -> f64 {
        self.pi_star
    }

    /// The choked value f_e = √γ ((γ+1)/2)^(−(γ+1)/(2(γ−1))) (Eq. 5; 0.684731 for γ = 1.4).
    #[inline]
    pub fn f_e(&self) -> f64 {
        self.f_e
    }

    /// Whether a fin with upstream-total to downstream-static ratio `pi` is
    /// choked (π ≥ π*).
    #[inline]
    pub fn is_choked(&self, pi: f64) -> bool {
        pi >= self.pi_star
    }

    /// f(π, γ) for π ≥ 1 without validation (Eq. 3, capped at f_e when choked).
    #[inline]
    pub(crate) fn f_raw(&self, pi: f64) -> f64 {
        if pi >= self.pi_star { self.f_e } else { self.f_unchoked(pi.ln()) }
    }

    /// g(π) for π > 1 without validation.
    #[inline]
    pub(crate) fn g_raw(&self, pi: f64) -> f64 {
        if pi >= self.pi_star { 0.0 } else { self.g_unchoked(pi.ln()) }
    }

    /// f of ln π ≥ 0 (Eq. 3, f_e when choked): exact however close π is to
    /// 1, where π − 1 itself would be lost to rounding.
    #[inline]
    pub(crate) fn f_ln(&self, ln_pi: f64) -> f64 {
        if ln_pi >= self.ln_pi_star { self.f_e } else { self.f_unchoked(ln_pi) }
    }

    /// g of ln π > 0 (zero when choked), as [`Orifice::f_ln`].
    #[inline]
    pub(crate) fn g_ln(&self, ln_pi: f64) -> f64 {
        if ln_pi >= self.ln_pi_star { 0.0 } else { self.g_unchoked(ln_pi) }
    }

    /// ψ = ln π + ln f and g at τ = ln π, 0 < τ < ln π* (unchoked): the
    /// function whose root gives a fin's upstream pressure, and its slope
    /// less one. One exp_m1 and one logarithm.
    #[inline]
    pub(crate) fn psi_and_g(&self, tau: f64) -> (f64, f64) {
        let xm1 = (self.e2 * tau).exp_m1();
        let psi = tau * (1.0 - self.e1) + 0.5 * (self.c * xm1).ln();
        (psi, -self.e1 + 0.5 * self.e2 * (1.0 + xm1) / xm1)
    }

    /// π^(−(γ+1)/(2γ)) √(2γ/(γ−1) (x − 1)) with x − 1 = π^((γ−1)/γ) − 1 by
    /// exp_m1: no cancellation as γ → 1 or π → 1.
    #[inline]
    fn f_unchoked(&self, ln_pi: f64) -> f64 {
        let xm1 = (self.e2 * ln_pi).exp_m1();
        (-self.e1 * ln_pi).exp() * (self.c * xm1).max(0.0).sqrt()
    }

    /// −(γ+1)/(2γ) + (γ−1)/(2γ) · x/(x − 1), x − 1 by exp_m1.
    #[inline]
    fn g_unchoked(&self, ln_pi: f64) -> f64 {
        let xm1 = (self.e2 * ln_pi).exp_m1();
        -self.e1 + 0.5 * self.e2 * (1.0 + xm1) / xm1
    }

    /// The non-dimensional mass flow f(π, γ) = ṁ √(R_g T0) / (P_up A) of a fin
    /// (Eq. 3), equal to f_e (Eq. 5) when choked (π ≥ π*). Dimensionless.
    ///
    /// # Errors
    /// [`FlowError::Param`] naming `pi` when π is NaN, infinite or below 1
    /// (reverse flow is outside the model).
    pub fn f(&self, pi: f64) -> Result<f64, FlowError> {
        let pi = check::at_least("pi", pi, 1.0, "finite and >= 1")?;
        Ok(self.f_raw(pi))
    }

    /// The log-slope g(π) = d ln f / d ln π = −(γ+1)/(2γ) + (γ−1)/(2γ) · x/(x−1),
    /// x = π^((γ−1)/γ), for 1 < π < π*; zero when choked. g(π*) = 0 from both
    /// sides, and g → ∞ as π → 1. Dimensionless.
    ///
    /// # Errors
    /// [`FlowError::Param`] naming `pi` when π is NaN, infinite or not above 1
    /// (g is infinite at π = 1).
    pub fn g(&self, pi: f64) -> Result<f64, FlowError> {
        let pi = check::greater_than("pi", pi, 1.0, "finite and > 1")?;
        let g = self.g_raw(pi);
        if g.is_finite() {
            Ok(g)
        } else {
            // π so close to 1 that x − 1 rounds to zero.
            Err(ParamError { name: "pi", value: pi, range: "finite and > 1 (far enough from 1 that g is finite)" }
                .into())
        }
    }
}
