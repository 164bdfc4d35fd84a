//! The `seal-flutter` command line (clap). Every failure is one line on
//! stderr naming the argument and its valid range, exit code 2, nothing on
//! stdout.

use crate::error::UserError;
use clap::{Args, Parser, Subcommand, ValueEnum};
use seal_analytic::Model;
use seal_linear::Options;
use std::io::Write;

mod cmd_calibrate;
mod cmd_critical;
mod cmd_flow;
mod cmd_map;
mod cmd_point;
mod cmd_run;
mod cmd_screen;
mod cmd_transient;
pub mod signals;

use cmd_calibrate::{CalibrateArgs, cmd_calibrate};
use cmd_critical::{CriticalArgs, cmd_critical};
use cmd_flow::{FlowArgs, cmd_flow};
use cmd_map::{MapArgs, cmd_map};
use cmd_point::{PointArgs, cmd_point};
use cmd_run::{RunArgs, cmd_run};
use cmd_screen::{ScreenArgs, cmd_screen};
use cmd_transient::{TransientArgs, cmd_transient};

/// Labyrinth-seal flutter: work per cycle, stability per nodal diameter and
/// stability maps of two-fin straight seals (the higher-order model, the
/// Corral-Vega model and the isothermal limit). SI units throughout.
/// Without a subcommand: `run` on the embedded default case.
#[derive(Debug, Parser)]
#[command(name = "seal-flutter", version, about, long_about = None)]
pub struct Cli {
    /// The command; `run` on the embedded default case when omitted.
    #[command(subcommand)]
    command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Steady flow of a two-fin seal: pi_s, pi_c, h', choking (docs/theory.md section 1).
    Flow(FlowArgs),
    /// One non-dimensional point: p^_s, p^_c, W~ and the verdict.
    Point(PointArgs),
    /// Stability limits: the critical St (Omega or k fixed) or the ND = 0 critical e h'.
    Critical(CriticalArgs),
    /// A seal from a case file (TOML or JSON): steady state, groups and verdict per ND.
    Run(RunArgs),
    /// A stability map streamed to CSV (non-dimensional, or over a case with --case).
    Map(MapArgs),
    /// Screen many seals: every case file (or folder of them) in parallel, one row per seal with its least stable mode.
    Screen(ScreenArgs),
    /// Nonlinear time-domain run of a case at one ND (two fins; N fins at ND 0), against the linear W (docs/theory.md section 7).
    Transient(TransientArgs),
    /// Calibrate a case to measured cavity pressures and leakage: effective gaps or the discharge model, with their uncertainty (docs/theory.md section 16).
    Calibrate(CalibrateArgs),
}

/// A number argument: what Rust reads as an `f64`, except a literal that
/// overflows to infinity (`1e400`), which would otherwise be taken as `inf`
/// without a word. `inf`, `-inf` and `nan` written as such are passed on
/// (each command says whether it takes them).
pub(crate) fn number(s: &str) -> Result<f64, String> {
    let v: f64 = s.trim().parse().map_err(|_| format!("'{s}' is not a number"))?;
    let spelled = s.trim().trim_start_matches(['+', '-']).to_ascii_lowercase();
    if v.is_infinite() && !matches!(spelled.as_str(), "inf" | "infinity") {
        return Err(format!("{s} overflows double precision (|x| > 1.8e308): give a finite number"));
    }
    Ok(v)
}

/// How a successful command ends: the binary exits 0, or 1 for
/// `screen --fail-on-unstable` with an unstable seal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Everything passed.
    Done,
    /// `screen --fail-on-unstable` found an unstable seal.
    Unstable,
}

/// The closed-form or barotropic model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum ModelArg {
    /// Higher-order model, exact.
    Ho,
    /// Eq. 29 as printed in the paper.
    Published,
    /// Isentropic Corral-Vega model.
    Cv,
    /// Isothermal limit.
    Isothermal,
}

impl From<ModelArg> for Model {
    fn from(m: ModelArg) -> Self {
        match m {
            ModelArg::Ho => Model::HigherOrder,
            ModelArg::Published => Model::Published,
            ModelArg::Cv => Model::Isentropic,
            ModelArg::Isothermal => Model::Isothermal,
        }
    }
}

/// Which solver evaluates a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum SolverArg {
    /// The closed forms (seal-analytic).
    Analytic,
    /// The 3x3 system solved with faer (seal-linear).
    Linear,
}

/// The physics options beyond the paper (docs/theory.md §3, §7), off by default.
#[derive(Debug, Clone, Copy, Args)]
pub(crate) struct PhysicsFlags {
    /// Exit-temperature coupling: the exit flow scales as p_c/sqrt(T_c).
    #[arg(long = "exit-temperature")]
    pub(crate) exit_temperature: bool,
    /// Through-flow momentum exchange in the circumferential momentum equation.
    #[arg(long = "throughflow-momentum")]
    pub(crate) throughflow_momentum: bool,
}

impl PhysicsFlags {
    /// These flags as linear-layer options, or-ed with `base`.
    pub(crate) fn options(self, base: Options) -> Options {
        Options {
            exit_temperature: self.exit_temperature || base.exit_temperature,
            throughflow_momentum: self.throughflow_momentum || base.throughflow_momentum,
        }
    }
}

/// Parses the arguments; on a usage error returns its first line only.
///
/// # Errors
/// A [`UserError`] (usage), or `Ok(None)` after printing help or version.
pub fn parse<I, T>(args: I) -> Result<Option<Cli>, UserError>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    match Cli::try_parse_from(args) {
        Ok(cli) => Ok(Some(cli)),
        Err(e) => match e.kind() {
            clap::error::ErrorKind::DisplayHelp
            | clap::error::ErrorKind::DisplayVersion
            | clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                let _ = e.print();
                Ok(None)
            }
            _ => {
                // clap's message up to its first blank line (the usage and
                // help hints follow), as one line.
                let text = e.to_string();
                let head: Vec<&str> = text.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
                let msg = head.join(" ");
                Err(UserError::new(msg.trim_start_matches("error: ").to_owned()))
            }
        },
    }
}

/// Runs a parsed command, writing its output to `out`.
///
/// # Errors
/// A one-line [`UserError`] for every failure.
pub fn execute(cli: Cli, out: &mut dyn Write) -> Result<Outcome, UserError> {
    let done = |r: Result<(), UserError>| r.map(|()| Outcome::Done);
    match cli.command {
        None => done(cmd_run(&RunArgs::default(), out)),
        Some(Command::Flow(a)) => done(cmd_flow(&a, out)),
        Some(Command::Point(a)) => done(cmd_point(&a, out)),
        Some(Command::Critical(a)) => done(cmd_critical(&a, out)),
        Some(Command::Run(a)) => done(cmd_run(&a, out)),
        Some(Command::Map(a)) => done(cmd_map(&a, out)),
        Some(Command::Screen(a)) => cmd_screen(&a, out),
        Some(Command::Transient(a)) => done(cmd_transient(&a, out)),
        Some(Command::Calibrate(a)) => done(cmd_calibrate(&a, out)),
    }
}
