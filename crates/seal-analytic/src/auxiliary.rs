//! The auxiliary functions of the higher-order model (Eqs. 30–31).

use serde::Serialize;

/// Ω̂, α, Ĩ, Ω̃, Ω̄ and the ratio ẽh′_eff/ẽh′ at one (Ω, h′, γ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Auxiliaries {
    /// Ω̃ = Ω/h′.
    pub omega_tilde: f64,
    /// Ω̂ = γ(1 + γΩ²)/(1 + γ²Ω²) = 1 + (γ−1)/(1 + γ²Ω²) (Eq. 30); γ at Ω = 0, 1 as Ω → ∞.
    pub omega_hat: f64,
    /// α = γ(γ−1) Ω̃ Ω/(1 + γ²Ω²) (Eq. 31); 0 ≤ α < (γ−1)/(γh′).
    pub alpha: f64,
    /// Ĩ = (1 + α)² (Eq. 31).
    pub i_tilde: f64,
    /// Ω̄ = Ω̂ Ω̃ (Eq. 30; the OCR prints it as "Ω̃ = Ω̂ Ω̃").
    pub omega_bar: f64,
    /// ẽh′_eff/ẽh′ = (1 + α)/Ω̂ (Eq. 31).
    pub eh_eff_ratio: f64,
}

/// Ω̂ (Eq. 30) in the overflow-free form 1 + (γ−1)/(1 + (γΩ)²). Valid for
/// every Ω ≥ 0, γ > 1.
#[inline]
pub fn omega_hat(omega: f64, gamma: f64) -> f64 {
    let go = gamma * omega;
    1.0 + (gamma - 1.0) / (1.0 + go * go)
}

/// α (Eq. 31) in the overflow-free form α∞/(1 + 1/(γΩ)²) with
/// α∞ = (γ−1)/(γh′), which equals γ(γ−1)Ω̃Ω/(1 + γ²Ω²). Valid for every
/// Ω ≥ 0, h′ ≥ 1, γ > 1.
#[inline]
pub fn alpha(omega: f64, h_prime: f64, gamma: f64) -> f64 {
    let go = gamma * omega;
    let alpha_inf = (gamma - 1.0) / (gamma * h_prime);
    if go == 0.0 { 0.0 } else { alpha_inf / (1.0 + 1.0 / (go * go)) }
}

impl Auxiliaries {
    /// Evaluates Eqs. 30–31 at Ω ≥ 0, h′ ≥ 1, γ > 1 (validated by the caller;
    /// see [`crate::Params`]).
    ///
    /// # Examples
    /// ```
    /// let a = seal_analytic::Auxiliaries::new(10.0, 2.5, 1.4);
    /// assert!((a.omega_hat - (1.0 + 0.4 / 197.0)).abs() < 1e-15);
    /// assert!((a.alpha - 0.56 * 40.0 / 197.0).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn new(omega: f64, h_prime: f64, gamma: f64) -> Self {
        let omega_tilde = omega / h_prime;
        let omega_hat = omega_hat(omega, gamma);
        let alpha = alpha(omega, h_prime, gamma);
        Self {
            omega_tilde,
            omega_hat,
            alpha,
            i_tilde: (1.0 + alpha) * (1.0 + alpha),
            omega_bar: omega_hat * omega_tilde,
            eh_eff_ratio: (1.0 + alpha) / omega_hat,
        }
    }

    /// ẽh′_eff = ẽh′ (1 + α)/Ω̂ (Eq. 31).
    #[inline]
    pub fn eh_eff(&self, eh: f64) -> f64 {
        eh * self.eh_eff_ratio
    }
}
