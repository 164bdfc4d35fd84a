//! `seal-flutter critical`: its arguments and its rendering.

use crate::cli::ModelArg;
use crate::critical::{self, Fixed};
use crate::documents::to_line;
use crate::error::UserError;
use crate::output::emit;
use clap::Args;
use seal_analytic::Model;
use std::io::Write;

/// `critical`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct CriticalArgs {
    /// Non-dimensional torsion centre e h' (not with --zero-nd).
    #[arg(
        long,
        value_name = "E",
        allow_hyphen_values = true,
        required_unless_present = "zero_nd",
        conflicts_with = "zero_nd"
    )]
    pub(crate) eh: Option<f64>,
    /// h' (>= 1).
    #[arg(value_parser = super::number, long = "h-prime", value_name = "H")]
    pub(crate) h_prime: f64,
    /// Omega fixed (explicit critical St).
    #[arg(value_parser = super::number, long, value_name = "W", conflicts_with = "k")]
    pub(crate) omega: Option<f64>,
    /// k = Omega/St fixed (implicit, Eq. 37): every root, exact wherever it lies (the positive roots of a quadratic in St^2).
    #[arg(value_parser = super::number, long, value_name = "K")]
    pub(crate) k: Option<f64>,
    /// The ND = 0 critical e h' at --omega instead.
    #[arg(long = "zero-nd")]
    pub(crate) zero_nd: bool,
    /// Heat-capacity ratio (> 1).
    #[arg(value_parser = super::number, long, default_value_t = seal_flow::AIR_GAMMA)]
    pub(crate) gamma: f64,
    /// Model.
    #[arg(long, value_enum, default_value_t = ModelArg::Ho)]
    pub(crate) model: ModelArg,
    /// Print one JSON object.
    #[arg(long)]
    pub(crate) json: bool,
}

pub(super) fn cmd_critical(a: &CriticalArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let model: Model = a.model.into();
    let text = if a.zero_nd {
        let omega = a.omega.ok_or_else(|| UserError::new("--zero-nd needs --omega W (> 0)"))?;
        if a.k.is_some() {
            return Err(UserError::new("--zero-nd takes --omega, not --k (k = Omega/St is 0 at ND = 0)"));
        }
        let z = critical::zero_nd(model, omega, a.h_prime, a.gamma)?;
        if a.json { to_line(&z.document())? } else { z.to_text() }
    } else {
        let eh = critical::check_eh(a.eh.ok_or_else(|| UserError::new("--eh E is required (or --zero-nd)"))?)?;
        let fixed = match (a.omega, a.k) {
            (Some(o), None) => Fixed::Omega(o),
            (None, Some(k)) => Fixed::K(k),
            _ => return Err(UserError::new("give exactly one of --omega W or --k K")),
        };
        let c = critical::st_critical(model, eh, a.h_prime, a.gamma, fixed)?;
        if a.json { to_line(&c.document())? } else { c.to_text() }
    };
    emit(out, &text)
}
