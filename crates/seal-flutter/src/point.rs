//! One non-dimensional point (docs/theory.md §4–§5, §9): p̂_s, p̂_c, W̃ and
//! the verdict at (Ω, St, ẽh′, h′, γ) and a cavity swirl Mach number, by
//! the closed forms (exact) or by the 3×3 linear solve, whose answer is
//! taken only when its error bound vouches for six digits of p̂.
//! `seal-flutter point` parses its arguments, calls [`evaluate`] and
//! renders the result ([`Point::to_text`], [`Point::document`]).

use crate::documents::PointJson;
use crate::error::{UserError, flag_err};
use crate::swirl::{SWIRL_MAX_MACH, SWIRL_WARN_MACH};
use seal_analytic::{Auxiliaries, Model, Params};
use seal_flow::param::show;
use seal_linear::{Barotropy, Options, SystemParams, solve_faer};

/// The relative error bound on p̂ above which the linear solve's answer is
/// refused: it must vouch for six digits (and so for the sign of W̃).
pub const LINEAR_P_HAT_RTOL: f64 = 1e-6;

/// Which solver evaluates the point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// The closed forms (seal-analytic), exact.
    Analytic,
    /// The 3×3 system solved with faer (seal-linear), with its error bound.
    Linear,
}

impl Solver {
    /// `analytic` or `linear`.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Analytic => "analytic",
            Solver::Linear => "linear",
        }
    }
}

/// What to evaluate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Request {
    /// Ω (> 0).
    pub omega: f64,
    /// St, signed like ND; infinite for ND = 0.
    pub st: f64,
    /// ẽh′.
    pub eh: f64,
    /// h′ (≥ 1).
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// The cavity swirl Mach number M_s = U/a_c relative to the vibrating part.
    pub swirl_mach: f64,
    /// The model.
    pub model: Model,
    /// The solver.
    pub solver: Solver,
    /// The physics options (linear solver only).
    pub options: Options,
}

/// One evaluated point.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The request.
    pub request: Request,
    /// The validated groups.
    pub params: Params,
    /// Ω̂, α, Ĩ, Ω̃, Ω̄ (Eqs. 30–31).
    pub aux: Auxiliaries,
    /// The in-phase p̂_s (`None` for Eq. 29 as printed).
    pub p_hat_s: Option<f64>,
    /// The out-of-phase p̂_c.
    pub p_hat_c: f64,
    /// W̃ = sign(ẽh′) p̂_c.
    pub w_tilde: f64,
    /// W̃ < 0.
    pub stable: bool,
    /// The linear solve's condition number κ∞(A) and its bound on |Δp̂|.
    pub accuracy: Option<(f64, f64)>,
    /// Inputs outside the model's assumptions.
    pub warnings: Vec<String>,
}

/// Evaluates one point; inputs are named by their command-line flags.
///
/// # Errors
/// An input out of range (`--omega`, `--st`, `--swirl-mach`, …), an option
/// or model the solver does not have, or a linear solve whose error bound
/// does not vouch for six digits of p̂ (the analytic solver is exact).
///
/// # Examples
/// ```
/// use seal_flutter::point::{Request, Solver, evaluate};
/// use seal_flutter::analytic::Model;
/// // Corral–Vega (docs/theory.md §4): p̂_c = −Ω̃ (ẽh′ + 1 − σ²)/(1 + Ω̃² (1 − σ²)²),
/// // Ω̃ = Ω/h′ = 4 and σ = 1/St = 0.5: −4 · 1/(1 + 16 · 0.5625) = −0.4.
/// let req = Request {
///     omega: 10.0, st: 2.0, eh: 0.25, h_prime: 2.5, gamma: 1.4, swirl_mach: 0.0,
///     model: Model::Isentropic, solver: Solver::Analytic, options: Default::default(),
/// };
/// let p = evaluate(&req).unwrap();
/// assert!((p.p_hat_c + 0.4).abs() < 1e-14 && p.stable);
/// // The 3×3 solve of the same point, vouched for to six digits.
/// let q = evaluate(&Request { solver: Solver::Linear, ..req }).unwrap();
/// assert!((q.p_hat_c + 0.4).abs() < 1e-6 * 0.4 && q.accuracy.is_some());
/// ```
pub fn evaluate(req: &Request) -> Result<Point, UserError> {
    let p = Params::new(req.omega, req.st, req.eh, req.h_prime, req.gamma).map_err(flag_err)?;
    let aux = Auxiliaries::new(p.omega(), p.h_prime(), p.gamma());
    // The swirl policy of every entry point (README, input policy).
    let m_s = req.swirl_mach;
    if !(m_s.is_finite() && m_s.abs() < SWIRL_MAX_MACH) {
        return Err(UserError::new(format!(
            "--swirl-mach = {} is out of range: |M_s| must stay below {SWIRL_MAX_MACH} (the low-Mach cavity model)",
            show(m_s)
        )));
    }
    let warnings: Vec<String> = (m_s.abs() > SWIRL_WARN_MACH)
        .then(|| format!("--swirl-mach = {} exceeds {SWIRL_WARN_MACH}: outside the low-Mach cavity model", show(m_s)))
        .into_iter()
        .collect();
    let mut accuracy = None;
    let (p_hat_s, p_hat_c, w_tilde, stable) = match req.solver {
        Solver::Analytic => {
            if req.options.exit_temperature {
                return Err(UserError::new(
                    "--exit-temperature is only available with the linear solver (--solver linear)",
                ));
            }
            if req.options.throughflow_momentum {
                return Err(UserError::new(
                    "--throughflow-momentum is only available with the linear solver (--solver linear)",
                ));
            }
            let pt = seal_analytic::swirl::evaluate_swirl(req.model, &p, m_s).map_err(flag_err)?;
            (pt.p_hat_s, pt.p_hat_c, pt.w_tilde, pt.stable)
        }
        Solver::Linear => {
            let (hat, acc) = linear_p_hat(&p, req.model, m_s, req.options)?;
            accuracy = Some(acc);
            let w = seal_analytic::w_tilde(p.eh(), hat.im);
            (Some(hat.re), hat.im, w, w < 0.0)
        }
    };
    Ok(Point { request: *req, params: p, aux, p_hat_s, p_hat_c, w_tilde, stable, accuracy, warnings })
}

/// p̂ = p̂_s + i p̂_c by the 3×3 solve, with (κ∞(A), its bound on |Δp̂|),
/// refused where the bound exceeds [`LINEAR_P_HAT_RTOL`] of |p̂|.
fn linear_p_hat(
    p: &Params,
    model: Model,
    swirl_mach: f64,
    options: Options,
) -> Result<(seal_linear::c64, (f64, f64)), UserError> {
    let Some(barotropy) = Barotropy::of_model(model) else {
        return Err(UserError::new(
            "--model published is not available with --solver linear: Eq. 29 as printed is a formula, not a barotropy (use ho, cv or isothermal)",
        ));
    };
    let sp = SystemParams::from_params(p, barotropy, options).with_swirl_mach(swirl_mach).map_err(flag_err)?;
    let x = solve_faer(&sp).map_err(flag_err)?;
    let ph = x.p_hat(&sp).ok_or_else(|| UserError::new("the hat form is singular (F_a = 0)"))?;
    // A backward-stable solve loses ~log10 κ digits; refuse a result
    // that cannot be vouched for to six digits.
    let kappa = seal_linear::condition_number(&sp);
    let bound = x.p_error_bound(kappa) / sp.epsilon().unwrap_or(1.0).abs();
    // Relative to p̂ itself, so that its sign (the verdict) is vouched
    // for; NaN (0/0) counts as too inaccurate.
    let relative = bound / (ph.re.abs() + ph.im.abs());
    if relative.is_nan() || relative > LINEAR_P_HAT_RTOL {
        let normwise = x.relative_error_bound(kappa);
        let point = format!(
            "--omega = {}, --st = {}",
            show(p.omega()),
            if p.sigma() == 0.0 { "inf".to_owned() } else { show(p.st()) }
        );
        // Two different reasons: the system is ill-conditioned, or it is
        // fine and p̂ is tiny against the rest of the solution.
        return Err(UserError::new(if normwise.is_finite() && normwise <= LINEAR_P_HAT_RTOL {
            format!(
                "{point}: p^ = {} is too small against the rest of the solution for the linear solver to vouch for six digits (condition number {kappa:.1e} is fine; absolute error bound {bound:.1e}); the analytic solver (the default) is exact",
                show(ph.re.abs() + ph.im.abs())
            )
        } else {
            format!(
                "{point}: the 3x3 system is too ill-conditioned for the linear solver here (condition number {kappa:.1e}, normwise relative error up to {}); the analytic solver (the default) is exact",
                if normwise.is_finite() { format!("{normwise:.1e}") } else { "unbounded".to_owned() }
            )
        }));
    }
    Ok((ph, (kappa, bound)))
}

impl Point {
    /// The `--json` document.
    pub fn document(&self) -> PointJson {
        let (p, aux, r) = (&self.params, &self.aux, &self.request);
        PointJson {
            model: r.model.name(),
            solver: r.solver.name(),
            omega: p.omega(),
            st: (p.sigma() != 0.0).then(|| p.st()),
            eh: p.eh(),
            h_prime: p.h_prime(),
            gamma: p.gamma(),
            swirl_mach: r.swirl_mach,
            doppler: seal_analytic::swirl::doppler(p.sigma(), r.swirl_mach),
            p_hat_s: self.p_hat_s,
            p_hat_c: self.p_hat_c,
            w_tilde: self.w_tilde,
            stable: self.stable,
            omega_hat: aux.omega_hat,
            alpha: aux.alpha,
            i_tilde: aux.i_tilde,
            omega_tilde: aux.omega_tilde,
            omega_bar: aux.omega_bar,
            eh_eff: aux.eh_eff(p.eh()),
            condition_number: self.accuracy.map(|x| x.0),
            p_hat_error_bound: self.accuracy.map(|x| x.1),
            warnings: self.warnings.clone(),
        }
    }

    /// The lines a terminal reads.
    pub fn to_text(&self) -> String {
        let (p, aux, r) = (&self.params, &self.aux, &self.request);
        let st = if p.sigma() == 0.0 { "inf (ND = 0)".to_owned() } else { show(p.st()) };
        let mut t = format!(
            "model {} ({} solver): Omega = {}, St = {st}, e h' = {}, h' = {}, gamma = {}\n",
            r.model.name(),
            r.solver.name(),
            show(p.omega()),
            show(p.eh()),
            show(p.h_prime()),
            show(p.gamma())
        );
        let rows = [
            ("Omega~ = Omega/h'", aux.omega_tilde),
            ("Omega^ (Eq. 30)", aux.omega_hat),
            ("alpha (Eq. 31)", aux.alpha),
            ("I~ = (1+alpha)^2", aux.i_tilde),
            ("Omega_bar = Omega^ Omega~", aux.omega_bar),
            ("e h'_eff (Eq. 31)", aux.eh_eff(p.eh())),
        ];
        for (k, v) in rows {
            t += &format!("  {k:<28} {v:>+14.6e}\n");
        }
        if r.swirl_mach != 0.0 {
            t += &format!("  {:<28} {:>+14.6e}\n", "swirl Mach M_s = U/a_c", r.swirl_mach);
            t += &format!(
                "  {:<28} {:>+14.6e}\n",
                "omega_f/omega = 1 - M_s/St",
                seal_analytic::swirl::doppler(p.sigma(), r.swirl_mach)
            );
        }
        match self.p_hat_s {
            Some(v) => t += &format!("  {:<28} {v:>+14.6e}\n", "p^_s (in phase)"),
            None => t += &format!("  {:<28} {:>14}\n", "p^_s (in phase)", "not given"),
        }
        t += &format!("  {:<28} {:>+14.6e}\n", "p^_c (out of phase)", self.p_hat_c);
        t += &format!("  {:<28} {:>+14.6e}\n", "W~ = sign(e h') p^_c", self.w_tilde);
        t += &format!("  {:<28} {:>14}\n", "verdict", if self.stable { "stable" } else { "UNSTABLE" });
        if let Some((kappa, bound)) = self.accuracy {
            t += &format!("  {:<28} {kappa:>14.2e}\n", "condition number of A");
            t += &format!("  {:<28} {bound:>14.1e}\n", "error bound |dp^| (solve)");
        }
        t
    }
}
