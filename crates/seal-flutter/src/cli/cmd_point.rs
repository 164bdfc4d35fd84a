//! `seal-flutter point`: its arguments and its rendering.

use crate::cli::{ModelArg, PhysicsFlags, SolverArg, analytic_err, linear_err};
use crate::error::UserError;
use crate::output::emit;
use clap::Args;
use seal_analytic::{Model, Params};
use seal_flow::param::show;
use seal_linear::{Barotropy, Options, SystemParams, solve_faer};
use std::io::Write;

/// `point`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct PointArgs {
    /// Omega, the discharge time times omega (> 0).
    #[arg(long, value_name = "W")]
    pub omega: f64,
    /// Strouhal number St = omega R/(ND a_c), signed like ND (nonzero), or inf for ND = 0.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub st: f64,
    /// Cavity swirl Mach number M_s = U/a_c relative to the vibrating part (docs/theory.md section 9): omega_f/omega = 1 - M_s/St.
    #[arg(long = "swirl-mach", value_name = "M", default_value_t = 0.0, allow_hyphen_values = true)]
    pub swirl_mach: f64,
    /// Non-dimensional torsion centre e h' (finite).
    #[arg(long, value_name = "E", allow_hyphen_values = true)]
    pub eh: f64,
    /// h' (>= 1).
    #[arg(long = "h-prime", value_name = "H")]
    pub h_prime: f64,
    /// Heat-capacity ratio (> 1).
    #[arg(long, default_value_t = 1.4)]
    pub gamma: f64,
    /// Model.
    #[arg(long, value_enum, default_value_t = ModelArg::Ho)]
    pub model: ModelArg,
    /// Solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Analytic)]
    pub solver: SolverArg,
    /// The physics options (linear solver only).
    #[command(flatten)]
    pub physics: PhysicsFlags,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub(super) fn cmd_point(a: &PointArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let model: Model = a.model.into();
    let p = Params::new(a.omega, a.st, a.eh, a.h_prime, a.gamma).map_err(analytic_err)?;
    let aux = seal_analytic::Auxiliaries::new(p.omega(), p.h_prime(), p.gamma());
    // The swirl policy of every entry point (README, input policy).
    let (max, warn) = (crate::swirl::SWIRL_MAX_MACH, crate::swirl::SWIRL_WARN_MACH);
    if !(a.swirl_mach.is_finite() && a.swirl_mach.abs() < max) {
        return Err(UserError::new(format!(
            "--swirl-mach = {} is out of range: |M_s| must stay below {max} (the low-Mach cavity model)",
            show(a.swirl_mach)
        )));
    }
    let warnings: Vec<String> = (a.swirl_mach.abs() > warn)
        .then(|| format!("--swirl-mach = {} exceeds {warn}: outside the low-Mach cavity model", show(a.swirl_mach)))
        .into_iter()
        .collect();
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    // (κ(A), the bound on |Δp^|) of the linear solve; None for the analytic.
    let mut accuracy: Option<(f64, f64)> = None;
    let (p_hat_s, p_hat_c, w, stable) = match a.solver {
        SolverArg::Analytic => {
            if a.physics.exit_temperature {
                return Err(UserError::new(
                    "--exit-temperature is only available with the linear solver (--solver linear)",
                ));
            }
            if a.physics.throughflow_momentum {
                return Err(UserError::new(
                    "--throughflow-momentum is only available with the linear solver (--solver linear)",
                ));
            }
            let pt = seal_analytic::swirl::evaluate_swirl(model, &p, a.swirl_mach).map_err(analytic_err)?;
            (pt.p_hat_s, pt.p_hat_c, pt.w_tilde, pt.stable)
        }
        SolverArg::Linear => {
            let barotropy = match model {
                Model::HigherOrder => Barotropy::HigherOrder,
                Model::Isentropic => Barotropy::Isentropic,
                Model::Isothermal => Barotropy::Isothermal,
                Model::Published => {
                    return Err(UserError::new(
                        "--model published is not available with --solver linear: Eq. 29 as printed is a formula, not a barotropy (use ho, cv or isothermal)",
                    ));
                }
            };
            let opts = a.physics.options(Options::default());
            let sp =
                SystemParams::from_params(&p, barotropy, opts).with_swirl_mach(a.swirl_mach).map_err(linear_err)?;
            let x = solve_faer(&sp).map_err(linear_err)?;
            let ph = x.p_hat(&sp).ok_or_else(|| UserError::new("the hat form is singular (F_a = 0)"))?;
            // A backward-stable solve loses ~log10 κ digits; refuse a result
            // that cannot be vouched for to six digits.
            let kappa = seal_linear::condition_number(&sp);
            let bound = x.p_error_bound(kappa) / sp.epsilon().unwrap_or(1.0).abs();
            // Relative to p^ itself, so that its sign (the verdict) is
            // vouched for; NaN (0/0) counts as too inaccurate.
            let relative = bound / (ph.re.abs() + ph.im.abs());
            if relative.is_nan() || relative > 1e-6 {
                let normwise = x.relative_error_bound(kappa);
                let point = format!(
                    "--omega = {}, --st = {}",
                    show(p.omega()),
                    if p.sigma() == 0.0 { "inf".to_owned() } else { show(p.st()) }
                );
                // Two different reasons: the system is ill-conditioned, or
                // it is fine and p^ is tiny against the rest of the solution.
                return Err(UserError::new(if normwise.is_finite() && normwise <= 1e-6 {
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
            accuracy = Some((kappa, bound));
            let w = seal_analytic::w_tilde(p.eh(), ph.im);
            (Some(ph.re), ph.im, w, w < 0.0)
        }
    };
    let text = if a.json {
        crate::documents::to_line(&crate::documents::PointJson {
            model: model.name(),
            solver: if a.solver == SolverArg::Linear { "linear" } else { "analytic" },
            omega: p.omega(),
            st: (p.sigma() != 0.0).then(|| p.st()),
            eh: p.eh(),
            h_prime: p.h_prime(),
            gamma: p.gamma(),
            swirl_mach: a.swirl_mach,
            doppler: seal_analytic::swirl::doppler(p.sigma(), a.swirl_mach),
            p_hat_s,
            p_hat_c,
            w_tilde: w,
            stable,
            omega_hat: aux.omega_hat,
            alpha: aux.alpha,
            i_tilde: aux.i_tilde,
            omega_tilde: aux.omega_tilde,
            omega_bar: aux.omega_bar,
            eh_eff: aux.eh_eff(p.eh()),
            condition_number: accuracy.map(|x| x.0),
            p_hat_error_bound: accuracy.map(|x| x.1),
            warnings,
        })?
    } else {
        let st = if p.sigma() == 0.0 { "inf (ND = 0)".to_owned() } else { show(p.st()) };
        let mut t = format!(
            "model {} ({} solver): Omega = {}, St = {st}, e h' = {}, h' = {}, gamma = {}\n",
            model.name(),
            if a.solver == SolverArg::Linear { "linear" } else { "analytic" },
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
        if a.swirl_mach != 0.0 {
            t += &format!("  {:<28} {:>+14.6e}\n", "swirl Mach M_s = U/a_c", a.swirl_mach);
            t += &format!(
                "  {:<28} {:>+14.6e}\n",
                "omega_f/omega = 1 - M_s/St",
                seal_analytic::swirl::doppler(p.sigma(), a.swirl_mach)
            );
        }
        match p_hat_s {
            Some(v) => t += &format!("  {:<28} {v:>+14.6e}\n", "p^_s (in phase)"),
            None => t += &format!("  {:<28} {:>14}\n", "p^_s (in phase)", "not given"),
        }
        t += &format!("  {:<28} {p_hat_c:>+14.6e}\n", "p^_c (out of phase)");
        t += &format!("  {:<28} {w:>+14.6e}\n", "W~ = sign(e h') p^_c");
        t += &format!("  {:<28} {:>14}\n", "verdict", if stable { "stable" } else { "UNSTABLE" });
        if let Some((kappa, bound)) = accuracy {
            t += &format!("  {:<28} {kappa:>14.2e}\n", "condition number of A");
            t += &format!("  {:<28} {bound:>14.1e}\n", "error bound |dp^| (solve)");
        }
        t
    };
    emit(out, &text)
}
