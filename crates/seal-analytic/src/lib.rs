//! # seal-analytic: the closed forms of the two-fin seal flutter model
//!
//! The closed-form layer of seal-flutter: the cavity's unsteady pressure and
//! the work per cycle of a two-fin straight labyrinth seal in closed form,
//! for four models, and every stability limit. All inputs are the
//! non-dimensional groups of docs/theory.md §2: Ω (discharge time × ω, Eq. 14),
//! σ = 1/St (Eq. 20; σ = 0 for ND = 0), ẽh′ (torsion centre) and h′ (Eq. 17),
//! plus γ.
//!
//! | item | formula | paper |
//! |---|---|---|
//! | [`Auxiliaries`] | Ω̂ = γ(1+γΩ²)/(1+γ²Ω²), α = γ(γ−1)Ω̃Ω/(1+γ²Ω²), Ĩ, Ω̄ = Ω̂Ω̃, ẽh′_eff | Eqs. 30–31 |
//! | [`p_hat_c_exact`], [`p_hat_s_exact`] | exact solution of the higher-order system | Eq. 29 corrected |
//! | [`p_hat_c_eq29`] | Eq. 29 as printed (σ² where Ω̂σ² belongs) | Eq. 29 |
//! | [`p_hat_c_eq35`] | Eq. 35 as printed (Ĩ dropped) | Eq. 35 |
//! | [`p_hat_c_cv`], [`p_hat_s_cv`] | isentropic Corral–Vega model | ref. \[1\] |
//! | [`p_hat_c_isothermal`], [`p_hat_s_isothermal`] | isothermal (Ehrich) limit | ref. \[16\] |
//! | [`w_tilde`] | W̃ = sign(ẽh′) p̂_c; stable iff W̃ < 0 | Eq. 33 |
//! | [`eh_critical_zero_nd`] | ND = 0 limit −Ω̂/(1+α) | Fig. 5 |
//! | [`st_critical_fixed_omega`] | St_c² = 1/(Ω̂ + ẽh′(1+α)) | Eq. 36 corrected |
//! | [`st_critical_fixed_k`] | the same with Ω = k·St, every root | Eq. 37 |
//! | [`asymptotes`] | the limits quoted in the paper's text | §4–§6 |
//! | [`kernel`] | batch and map kernels (one multiply-add per point) | — |
//! | [`swirl`] | the Doppler shift ω_f/ω = 1 − σM_s, every closed form at signed (Ω_f, σ_f), the critical swirl | docs/theory.md §9 |
//!
//! The paper's Eq. 29 is exact only for ND = 0 or Ω → ∞: the exact
//! form has (Ω̂ − σ²) where the print has Ω̂(1 − σ²). At Ω = 0.1, St = 1,
//! ẽh′ = −0.2, h′ = 2.5 the two have opposite signs (−0.00764 exact,
//! +0.00798 printed). The exact forms are checked against the direct solve
//! of the 3×3 system in `seal-linear` to 1e-12 relative.
//!
//! Validity: linear perturbations (ε ≪ 1, Eq. 25), uniform cavity pressure,
//! no swirl (see [`swirl`] for the Doppler-shifted forms), the assumptions of docs/theory.md §1. [`Params::new`] validates
//! Ω > 0, St > 0 or ∞, h′ ≥ 1, γ from 1 + 1e-6 to 10 and a finite ẽh′; no validated input
//! gives NaN.
//!
//! ```
//! use seal_analytic::{Model, Params, evaluate};
//! let p = Params::new(0.1, 1.0, -0.2, 2.5, 1.4).unwrap();
//! let exact = evaluate(Model::HigherOrder, &p).unwrap();
//! let printed = evaluate(Model::Published, &p).unwrap();
//! assert!((exact.p_hat_c + 0.00764).abs() < 1e-5);
//! assert!((printed.p_hat_c - 0.00798).abs() < 1e-5);
//! ```

pub mod asymptotes;
mod auxiliary;
mod error;
mod forms;
pub mod grid;
pub mod kernel;
mod params;
mod stability;
pub mod swirl;

pub use auxiliary::{Auxiliaries, alpha, omega_hat};
pub use error::AnalyticError;
pub use forms::{
    p_hat_c_cv, p_hat_c_eq29, p_hat_c_eq35, p_hat_c_exact, p_hat_c_isothermal, p_hat_s_cv, p_hat_s_exact,
    p_hat_s_isothermal, p_hat_with_cells, w_tilde,
};
pub use params::{Model, Params, UnknownModel, check_gamma, check_h_prime, check_omega, sigma_of_st, sigmas_of_st};
pub use stability::{eh_critical_zero_nd, st_critical_fixed_k, st_critical_fixed_omega};

use serde::Serialize;

/// One evaluated point of a model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// In-phase pressure p̂_s; `None` for Eq. 29 as printed (the paper gives none).
    pub p_hat_s: Option<f64>,
    /// Out-of-phase pressure p̂_c.
    pub p_hat_c: f64,
    /// W̃ = sign(ẽh′) p̂_c (Eq. 33).
    pub w_tilde: f64,
    /// W̃ < 0: the gas absorbs energy from the vibration.
    pub stable: bool,
    /// The auxiliary functions at this (Ω, h′, γ).
    pub aux: Auxiliaries,
}

/// Evaluates `model` at validated parameters `p`.
///
/// # Errors
/// [`AnalyticError::Overflow`] when the true value is too large for double
/// precision (only for extreme |ẽh′| or Ω).
pub fn evaluate(model: Model, p: &Params) -> Result<Point, AnalyticError> {
    // Without swirl the Doppler ratio is exactly 1: the same closed forms.
    swirl::evaluate_swirl(model, p, 0.0)
}

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
