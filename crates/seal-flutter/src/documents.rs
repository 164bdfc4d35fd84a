//! The `--json` documents of the small commands, one serde type each
//! (`run`'s is [`crate::run::RunJson`], the sweep's [`crate::sweep::Sweep`],
//! the Monte Carlo's [`crate::uncertainty::Uncertainty`]). They are written
//! through a `serde_json::Value`, whose keys are sorted: the order every
//! published document has had.

use crate::error::UserError;
use serde::Serialize;

/// `point --json`: one point of the closed form or the linear solve.
#[derive(Debug, Clone, Serialize)]
pub struct PointJson {
    /// `ho`, `published`, `cv` or `isothermal`.
    pub model: &'static str,
    /// `analytic` or `linear`.
    pub solver: &'static str,
    /// Ω.
    pub omega: f64,
    /// St, signed like ND (null for ND = 0).
    pub st: Option<f64>,
    /// ẽh′.
    pub eh: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// The swirl Mach number M_s relative to the vibrating part.
    pub swirl_mach: f64,
    /// ω_f/ω = 1 − σ M_s (docs/theory.md §9).
    pub doppler: f64,
    /// In-phase p̂_s (null for Eq. 29 as printed).
    pub p_hat_s: Option<f64>,
    /// Out-of-phase p̂_c.
    pub p_hat_c: f64,
    /// W̃ = sign(ẽh′) p̂_c (> 0 unstable).
    pub w_tilde: f64,
    /// W̃ < 0.
    pub stable: bool,
    /// Ω̂ (Eq. 30).
    pub omega_hat: f64,
    /// α (Eq. 31).
    pub alpha: f64,
    /// Ĩ = (1 + α)².
    pub i_tilde: f64,
    /// Ω̃ = Ω/h′.
    pub omega_tilde: f64,
    /// Ω̄ = Ω̂ Ω̃.
    pub omega_bar: f64,
    /// ẽh′_eff (Eq. 31).
    pub eh_eff: f64,
    /// κ∞(A) of the linear solve (null for the analytic solver).
    pub condition_number: Option<f64>,
    /// The bound on |Δp̂| it gives (null for the analytic solver).
    pub p_hat_error_bound: Option<f64>,
    /// Inputs outside the model's assumptions.
    pub warnings: Vec<String>,
}

/// `critical --json`: the critical St of a torsion centre.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalJson {
    /// The model.
    pub model: &'static str,
    /// ẽh′.
    pub eh: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// Ω when fixed.
    pub omega: Option<f64>,
    /// k = Ω/St when fixed.
    pub k: Option<f64>,
    /// Every St where W̃ changes sign, ascending.
    pub st_critical: Vec<f64>,
    /// The unstable St intervals [low, high] (high null for +∞).
    pub unstable_st: Vec<[Option<f64>; 2]>,
}

/// `critical --zero-nd --json`: the critical ẽh′ at ND = 0.
#[derive(Debug, Clone, Serialize)]
pub struct ZeroNdCriticalJson {
    /// The model.
    pub model: &'static str,
    /// Ω.
    pub omega: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// ẽh′ at the edge of the unstable band (ẽh′_crit < ẽh′ < 0).
    pub eh_critical: f64,
}

/// `flow --json`: the two-fin steady state.
#[derive(Debug, Clone, Serialize)]
pub struct FlowJson {
    /// π_T = P0/p_e.
    pub pi_t: f64,
    /// γ.
    pub gamma: f64,
    /// A2/A1.
    pub area_ratio: f64,
    /// π_s = P0/p_c (inlet fin).
    pub pi_s: f64,
    /// π_c = p_c/p_e (exit fin).
    pub pi_c: f64,
    /// h′ = 1 + g(π_s) + g(π_c).
    pub h_prime: f64,
    /// g of the inlet fin.
    pub g_inlet: f64,
    /// g of the exit fin.
    pub g_exit: f64,
    /// Inlet fin choked.
    pub inlet_choked: bool,
    /// Exit fin choked.
    pub exit_choked: bool,
}

/// `transient --json`: the nonlinear run at each amplitude.
#[derive(Debug, Clone, Serialize)]
pub struct TransientJson {
    /// The case file.
    pub case: String,
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// The torsion centre, m (null for a general mode shape).
    pub torsion_centre: Option<f64>,
    /// docs/theory.md §7.
    pub exit_temperature: bool,
    /// docs/theory.md §7.
    pub throughflow_momentum: bool,
    /// The cavity swirl, m/s per cavity.
    pub swirl: Vec<f64>,
    /// One run per amplitude.
    pub runs: Vec<TransientRunJson>,
    /// Inputs outside the model's assumptions.
    pub warnings: Vec<String>,
}

/// One amplitude of [`TransientJson`].
#[derive(Debug, Clone, Serialize)]
pub struct TransientRunJson {
    /// The rotation amplitude, rad.
    pub amplitude: f64,
    /// W of the nonlinear run, J.
    pub work_per_cycle: f64,
    /// The linear W, J.
    pub work_per_cycle_linear: f64,
    /// Their ratio (null where the linear W is neutral).
    pub ratio: Option<f64>,
    /// The linear verdict.
    pub verdict_linear: &'static str,
    /// Periods integrated in all (start-up, Newton, error estimate).
    pub cycles: usize,
    /// Time steps per period (`shooting`), or collocation points per
    /// period (`collocation`).
    pub steps_per_period: usize,
    /// The periodicity residual of the periodic state found by shooting,
    /// max_i |Φ(x)_i − x_i|/s_i, or the scaled residual of the collocation
    /// equations, each relative to the oscillation (docs/theory.md §7).
    pub periodicity_residual: f64,
    /// Newton iterations on the period map or the collocation equations.
    pub newton_iterations: usize,
    /// The discretisation error of W, J: from twice the steps (shooting)
    /// or half the points (collocation); null where that run did not
    /// reach the tolerance.
    pub work_error_estimate: Option<f64>,
    /// `shooting` (ND 0) or `collocation` (the travelling wave, ND ≠ 0).
    pub method: &'static str,
}

/// `doc` on one line, keys sorted, newline-terminated.
///
/// # Errors
/// A [`UserError`] if serde cannot serialise it.
pub fn to_line<T: Serialize>(doc: &T) -> Result<String, UserError> {
    let value = serde_json::to_value(doc).map_err(|e| UserError::new(e.to_string()))?;
    Ok(value.to_string() + "\n")
}

/// `doc` pretty-printed, keys sorted, newline-terminated.
///
/// # Errors
/// A [`UserError`] if serde cannot serialise it.
pub fn to_pretty<T: Serialize>(doc: &T) -> Result<String, UserError> {
    let value = serde_json::to_value(doc).map_err(|e| UserError::new(e.to_string()))?;
    Ok(serde_json::to_string_pretty(&value).map_err(|e| UserError::new(e.to_string()))? + "\n")
}
