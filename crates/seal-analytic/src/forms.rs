//! The closed forms of the out-of-phase and in-phase cavity pressure, each
//! written literally from its equation (docs/theory.md §4).
//!
//! All take the hat normalisation p̂ = p̃/ε (Eq. 25) and σ = 1/St (σ = 0 for
//! ND = 0). Inputs are assumed validated ([`crate::Params`]); every function
//! here is finite for every validated input except where the true value
//! itself overflows, which [`crate::evaluate`] reports as an error.
//!
//! Each is a rational function p̂ = (1 − iΩ̃ẽh′)/(a + iΩ̃ d) of the model's
//! pair (a, d); the division is done in a scaled form so that huge Ω̃ or σ
//! give 0, not ∞/∞.

use crate::auxiliary::Auxiliaries;

/// Im[(1 − iΩ̃e)/(a + iΩ̃d)] = −Ω̃ (d + e a)/(a² + Ω̃² d²), evaluated without
/// spurious overflow.
#[inline]
pub(crate) fn out_of_phase(omega_tilde: f64, a: f64, d: f64, e: f64) -> f64 {
    let t = omega_tilde * d;
    if t.abs() <= 1.0 {
        -omega_tilde * (d + e * a) / (a * a + t * t)
    } else {
        // Divide numerator and denominator by t = Ω̃d.
        -(1.0 + e * a / d) / (a * a / t + t)
    }
}

/// Re[(1 − iΩ̃e)/(a + iΩ̃d)] = (a − Ω̃² e d)/(a² + Ω̃² d²), evaluated without
/// spurious overflow.
#[inline]
pub(crate) fn in_phase(omega_tilde: f64, a: f64, d: f64, e: f64) -> f64 {
    let t = omega_tilde * d;
    if t.abs() <= 1.0 {
        (a - omega_tilde * e * t) / (a * a + t * t)
    } else {
        let u = a / t;
        (u / t - e / d) / (u * u + 1.0)
    }
}

/// Out-of-phase pressure of the higher-order model, exact solution of the
/// 3×3 system (docs/theory.md §4):
///
/// p̂_c = −Ω̃ [(Ω̂ − σ²) + ẽh′(1+α)] / [(1+α)² + Ω̃² (Ω̂ − σ²)²].
///
/// This is what Eq. 29 should read; see [`p_hat_c_eq29`] for the printed form.
#[inline]
pub fn p_hat_c_exact(omega: f64, sigma: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    p_hat_c_exact_at(&Auxiliaries::new(omega, h_prime, gamma), sigma, eh)
}

/// [`p_hat_c_exact`] from the auxiliaries of its (Ω, h′, γ).
#[inline]
pub(crate) fn p_hat_c_exact_at(x: &Auxiliaries, sigma: f64, eh: f64) -> f64 {
    out_of_phase(x.omega_tilde, 1.0 + x.alpha, x.omega_hat - sigma * sigma, eh)
}

/// In-phase pressure of the higher-order model, exact (docs/theory.md §4):
///
/// p̂_s = [(1+α) − Ω̃² ẽh′ (Ω̂ − σ²)] / [(1+α)² + Ω̃² (Ω̂ − σ²)²].
#[inline]
pub fn p_hat_s_exact(omega: f64, sigma: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    p_hat_s_exact_at(&Auxiliaries::new(omega, h_prime, gamma), sigma, eh)
}

/// [`p_hat_s_exact`] from the auxiliaries of its (Ω, h′, γ).
#[inline]
pub(crate) fn p_hat_s_exact_at(x: &Auxiliaries, sigma: f64, eh: f64) -> f64 {
    in_phase(x.omega_tilde, 1.0 + x.alpha, x.omega_hat - sigma * sigma, eh)
}

/// Eq. 29 as printed in the paper (with Eqs. 30–31):
///
/// p̂_c = −Ω̄ [ẽh′_eff + (1 − σ²)] / [Ĩ + Ω̄² (1 − σ²)²].
///
/// It equals [`p_hat_c_exact`] with σ² replaced by Ω̂σ², so it is exact only
/// for σ = 0 (ND = 0) or Ω → ∞. The paper gives no in-phase part.
#[inline]
pub fn p_hat_c_eq29(omega: f64, sigma: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    p_hat_c_eq29_at(&Auxiliaries::new(omega, h_prime, gamma), sigma, eh)
}

/// [`p_hat_c_eq29`] from the auxiliaries of its (Ω, h′, γ).
#[inline]
pub(crate) fn p_hat_c_eq29_at(x: &Auxiliaries, sigma: f64, eh: f64) -> f64 {
    let d = 1.0 - sigma * sigma;
    // −Ω̄ (e_eff + d)/(Ĩ + Ω̄² d²) is out_of_phase with Ω̃ → Ω̄, a → √Ĩ = 1+α,
    // e → e_eff/(1+α) (so that e·a = e_eff).
    out_of_phase(x.omega_bar, 1.0 + x.alpha, d, x.eh_eff(eh) / (1.0 + x.alpha))
}

/// Eq. 35 as printed (ND = 0): p̂_c = −(1 + ẽh′_eff) Ω̄ / (Ω̄² + 1).
///
/// It drops Ĩ from the denominator, so it overstates |p̂_c| (by up to ~14 %
/// at h′ = 2.5, Ω ≈ 1.4) but never changes its sign. The paper writes it as
/// W̃ = sign(ẽh′) p̂_c, which only holds for ẽh′ > 0.
#[inline]
pub fn p_hat_c_eq35(omega: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    let x = Auxiliaries::new(omega, h_prime, gamma);
    out_of_phase(x.omega_bar, 1.0, 1.0, x.eh_eff(eh))
}

/// Out-of-phase pressure of the isentropic Corral–Vega model \[1\]:
///
/// p̂_c = −Ω̃ (ẽh′ + 1 − σ²) / (1 + Ω̃² (1 − σ²)²).
#[inline]
pub fn p_hat_c_cv(omega: f64, sigma: f64, eh: f64, h_prime: f64) -> f64 {
    out_of_phase(omega / h_prime, 1.0, 1.0 - sigma * sigma, eh)
}

/// In-phase pressure of the Corral–Vega model:
///
/// p̂_s = (1 − Ω̃² ẽh′ (1 − σ²)) / (1 + Ω̃² (1 − σ²)²).
#[inline]
pub fn p_hat_s_cv(omega: f64, sigma: f64, eh: f64, h_prime: f64) -> f64 {
    in_phase(omega / h_prime, 1.0, 1.0 - sigma * sigma, eh)
}

/// Out-of-phase pressure of the isothermal (Ehrich) limit:
///
/// p̂_c = −Ω̃ (ẽh′ + γ − σ²) / (1 + Ω̃² (γ − σ²)²).
#[inline]
pub fn p_hat_c_isothermal(omega: f64, sigma: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    out_of_phase(omega / h_prime, 1.0, gamma - sigma * sigma, eh)
}

/// In-phase pressure of the isothermal limit:
///
/// p̂_s = (1 − Ω̃² ẽh′ (γ − σ²)) / (1 + Ω̃² (γ − σ²)²).
#[inline]
pub fn p_hat_s_isothermal(omega: f64, sigma: f64, eh: f64, h_prime: f64, gamma: f64) -> f64 {
    in_phase(omega / h_prime, 1.0, gamma - sigma * sigma, eh)
}

/// The non-dimensional work per cycle W̃ = sign(ẽh′) p̂_c (Eq. 33; Eq. 35
/// for ND = 0). W̃ > 0: the gas feeds the vibration (unstable). At ẽh′ = 0
/// (torsion centre at the cavity midpoint) the cavity volume does not change
/// and W̃ = 0.
#[inline]
pub fn w_tilde(eh: f64, p_hat_c: f64) -> f64 {
    if eh > 0.0 {
        p_hat_c
    } else if eh < 0.0 {
        -p_hat_c
    } else {
        0.0
    }
}

/// (p̂_c, p̂_s) of a cavity over honeycomb cells (docs/theory.md §15), no
/// swirl: the mass row's diagonal h′ gains i Ω c, c = (ω_land/ω)(γ/n) φ the
/// cells' storage ratio, which in every model's rational form
/// p̂ = (1 − iΩ̃ẽh′)/(a + iΩ̃ d) is d → d + c: the cells stiffen the cavity
/// as a negative σ² would (HO d = Ω̂ − σ², CV 1 − σ², isothermal γ − σ²).
/// `c = 0` is [`p_hat_c_exact`] and [`p_hat_s_exact`] (and their CV and
/// isothermal twins) exactly. Eq. 29 as printed ([`crate::Model::Published`])
/// is a formula, not a barotropy: it takes the HO form here.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, p_hat_c_exact, p_hat_with_cells};
/// let (pc, _) = p_hat_with_cells(Model::HigherOrder, 3.0, 0.5, -0.75, 2.5, 1.4, 0.0);
/// assert_eq!(pc, p_hat_c_exact(3.0, 0.5, -0.75, 2.5, 1.4));
/// ```
pub fn p_hat_with_cells(
    model: crate::Model,
    omega: f64,
    sigma: f64,
    eh: f64,
    h_prime: f64,
    gamma: f64,
    cells: f64,
) -> (f64, f64) {
    let s2 = sigma * sigma;
    let (omega_tilde, a, d) = match model {
        crate::Model::HigherOrder | crate::Model::Published => {
            let x = Auxiliaries::new(omega, h_prime, gamma);
            (x.omega_tilde, 1.0 + x.alpha, x.omega_hat - s2 + cells)
        }
        crate::Model::Isentropic => (omega / h_prime, 1.0, 1.0 - s2 + cells),
        crate::Model::Isothermal => (omega / h_prime, 1.0, gamma - s2 + cells),
    };
    (out_of_phase(omega_tilde, a, d, eh), in_phase(omega_tilde, a, d, eh))
}
