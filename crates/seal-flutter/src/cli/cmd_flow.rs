//! `seal-flutter flow`: its arguments and its rendering.

use crate::error::{UserError, flag_err};
use crate::output::emit;
use crate::run::digits;
use clap::Args;
use seal_flow::param::show;
use seal_flow::{Orifice, two_fin};
use std::io::Write;

/// `flow`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct FlowArgs {
    /// Total pressure ratio P0/pe (> 1).
    #[arg(value_parser = super::number, long = "pi-t", value_name = "X")]
    pub(crate) pi_t: f64,
    /// Heat-capacity ratio (> 1).
    #[arg(value_parser = super::number, long, default_value_t = seal_flow::AIR_GAMMA)]
    pub(crate) gamma: f64,
    /// Effective gap ratio A2/A1 (exit/inlet, > 0).
    #[arg(value_parser = super::number, long = "area-ratio", default_value_t = 1.0)]
    pub(crate) area_ratio: f64,
    /// Print one JSON object.
    #[arg(long)]
    pub(crate) json: bool,
}

pub(super) fn cmd_flow(a: &FlowArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let o = Orifice::new(a.gamma).map_err(flag_err)?;
    let s = two_fin(&o, a.pi_t, a.area_ratio).map_err(flag_err)?;
    let text = if a.json {
        crate::documents::to_line(&crate::documents::FlowJson {
            pi_t: s.pi_t,
            gamma: a.gamma,
            area_ratio: s.area_ratio,
            pi_s: s.pi_s,
            pi_c: s.pi_c,
            h_prime: s.h_prime,
            g_inlet: s.g_inlet,
            g_exit: s.g_exit,
            inlet_choked: s.inlet_choked,
            exit_choked: s.exit_choked,
        })?
    } else {
        let yn = |b: bool| if b { "yes" } else { "no" };
        format!(
            "two-fin steady state (gamma = {}, A2/A1 = {})\n  {:<28} {:>12}  -\n  {:<28} {:>12}  -\n  {:<28} {:>12}  -\n  {:<28} {:>12}  -\n  {:<28} {:>12}\n  {:<28} {:>12}\n  {:<28} {:>12}  -\n",
            show(a.gamma),
            show(a.area_ratio),
            "pi_T = P0/pe",
            digits(s.pi_t, 6),
            "pi_s = P0/pc (inlet fin)",
            digits(s.pi_s, 6),
            "pi_c = pc/pe (exit fin)",
            digits(s.pi_c, 6),
            "h' = 1 + g(pi_s) + g(pi_c)",
            digits(s.h_prime, 6),
            "inlet fin choked",
            yn(s.inlet_choked),
            "exit fin choked",
            yn(s.exit_choked),
            "choking ratio pi*",
            digits(o.pi_star(), 6),
        )
    };
    emit(out, &text)
}
