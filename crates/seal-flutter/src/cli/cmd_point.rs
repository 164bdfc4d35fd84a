//! `seal-flutter point`: its arguments and its rendering.

use crate::cli::{ModelArg, PhysicsFlags, SolverArg};
use crate::error::UserError;
use crate::output::emit;
use clap::Args;
use seal_linear::Options;
use std::io::Write;

/// `point`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct PointArgs {
    /// Omega, the discharge time times omega (> 0).
    #[arg(value_parser = super::number, long, value_name = "W")]
    pub(crate) omega: f64,
    /// Strouhal number St = omega R/(ND a_c), signed like ND (nonzero), or inf for ND = 0.
    #[arg(value_parser = super::number, long, value_name = "S", allow_hyphen_values = true)]
    pub(crate) st: f64,
    /// Cavity swirl Mach number M_s = U/a_c relative to the vibrating part (docs/theory.md section 9): omega_f/omega = 1 - M_s/St.
    #[arg(value_parser = super::number, long = "swirl-mach", value_name = "M", default_value_t = 0.0, allow_hyphen_values = true)]
    pub(crate) swirl_mach: f64,
    /// Non-dimensional torsion centre e h' (finite).
    #[arg(value_parser = super::number, long, value_name = "E", allow_hyphen_values = true)]
    pub(crate) eh: f64,
    /// h' (>= 1).
    #[arg(value_parser = super::number, long = "h-prime", value_name = "H")]
    pub(crate) h_prime: f64,
    /// Heat-capacity ratio (> 1).
    #[arg(value_parser = super::number, long, default_value_t = seal_flow::AIR_GAMMA)]
    pub(crate) gamma: f64,
    /// Model.
    #[arg(long, value_enum, default_value_t = ModelArg::Ho)]
    pub(crate) model: ModelArg,
    /// Solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Analytic)]
    pub(crate) solver: SolverArg,
    /// The physics options (linear solver only).
    #[command(flatten)]
    pub(crate) physics: PhysicsFlags,
    /// Print one JSON object.
    #[arg(long)]
    pub(crate) json: bool,
}

pub(super) fn cmd_point(a: &PointArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let point = crate::point::evaluate(&crate::point::Request {
        omega: a.omega,
        st: a.st,
        eh: a.eh,
        h_prime: a.h_prime,
        gamma: a.gamma,
        swirl_mach: a.swirl_mach,
        model: a.model.into(),
        solver: match a.solver {
            SolverArg::Analytic => crate::point::Solver::Analytic,
            SolverArg::Linear => crate::point::Solver::Linear,
        },
        options: a.physics.options(Options::default()),
    })?;
    for w in &point.warnings {
        eprintln!("warning: {w}");
    }
    let text = if a.json { crate::documents::to_line(&point.document())? } else { point.to_text() };
    emit(out, &text)
}
