//! The `seal-flutter` command line (clap). Every failure is one line on
//! stderr naming the argument and its valid range, exit code 2, nothing on
//! stdout.

use crate::case::Case;
use crate::error::{UserError, flag, param_message};
use crate::map::{DimAxis, DimMap, Frequency, MAX_N, NdMap, parse_range};
use crate::plot::{HeatMap, heat_map};
use crate::run;
use clap::{Args, Parser, Subcommand, ValueEnum};
use seal_analytic::{AnalyticError, Model, Params};
use seal_flow::param::show;
use seal_flow::{FlowError, Orifice, two_fin};
use seal_linear::{Barotropy, LinearError, Options, SystemParams, solve_faer};
use serde_json::json;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// Labyrinth-seal flutter: work per cycle, stability per nodal diameter and
/// stability maps of two-fin straight seals (the higher-order model, the
/// Corral-Vega model and the isothermal limit). SI units throughout.
/// Without a subcommand: `run` on the embedded default case.
#[derive(Debug, Parser)]
#[command(name = "seal-flutter", version, about, long_about = None)]
pub struct Cli {
    /// The command; `run` on the embedded default case when omitted.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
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
}

/// `screen`.
#[derive(Debug, Args)]
pub struct ScreenArgs {
    /// Case files, or folders of case files (*.toml, *.json).
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Print one JSON array, one object per seal.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print the rows as CSV.
    #[arg(long)]
    pub csv: bool,
    /// Exit with code 1 when any seal is unstable (for design-review pipelines).
    #[arg(long = "fail-on-unstable")]
    pub fail_on_unstable: bool,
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

/// `transient`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TransientArgs {
    /// Case file (two fins at any ND, N fins at ND 0); the embedded default when omitted.
    pub case: Option<PathBuf>,
    /// Nodal diameter (integer >= 0).
    #[arg(long)]
    pub nd: i64,
    /// Rotation amplitude, rad (default: the case's).
    #[arg(long, conflicts_with = "amplitudes")]
    pub amplitude: Option<f64>,
    /// Several amplitudes, rad, comma-separated (e.g. 1e-4,3e-5,1e-5).
    #[arg(long, value_delimiter = ',')]
    pub amplitudes: Option<Vec<f64>>,
    /// The physics options (also in the linear W), added to the case's.
    #[command(flatten)]
    pub physics: PhysicsFlags,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
    /// Write the cavity p-V loop of the last cycle (largest amplitude) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
}

/// `flow`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct FlowArgs {
    /// Total pressure ratio P0/pe (> 1).
    #[arg(long = "pi-t", value_name = "X")]
    pub pi_t: f64,
    /// Heat-capacity ratio (> 1).
    #[arg(long, default_value_t = 1.4)]
    pub gamma: f64,
    /// Effective gap ratio A2/A1 (exit/inlet, > 0).
    #[arg(long = "area-ratio", default_value_t = 1.0)]
    pub area_ratio: f64,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// The closed-form or barotropic model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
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
pub enum SolverArg {
    /// The closed forms (seal-analytic).
    Analytic,
    /// The 3x3 system solved with faer (seal-linear).
    Linear,
}

/// The physics options beyond the paper (docs/theory.md §3, §7), off by default.
#[derive(Debug, Clone, Copy, Args)]
pub struct PhysicsFlags {
    /// Exit-temperature coupling: the exit flow scales as p_c/sqrt(T_c).
    #[arg(long = "exit-temperature")]
    pub exit_temperature: bool,
    /// Through-flow momentum exchange in the circumferential momentum equation.
    #[arg(long = "throughflow-momentum")]
    pub throughflow_momentum: bool,
}

impl PhysicsFlags {
    /// These flags as linear-layer options, or-ed with `base`.
    pub fn options(self, base: Options) -> Options {
        Options {
            exit_temperature: self.exit_temperature || base.exit_temperature,
            throughflow_momentum: self.throughflow_momentum || base.throughflow_momentum,
        }
    }
}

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

/// `critical`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct CriticalArgs {
    /// Non-dimensional torsion centre e h' (not with --zero-nd).
    #[arg(
        long,
        value_name = "E",
        allow_hyphen_values = true,
        required_unless_present = "zero_nd",
        conflicts_with = "zero_nd"
    )]
    pub eh: Option<f64>,
    /// h' (>= 1).
    #[arg(long = "h-prime", value_name = "H")]
    pub h_prime: f64,
    /// Omega fixed (explicit critical St).
    #[arg(long, value_name = "W", conflicts_with = "k")]
    pub omega: Option<f64>,
    /// k = Omega/St fixed (implicit, Eq. 37; every root in St 1e-3..1e3).
    #[arg(long, value_name = "K")]
    pub k: Option<f64>,
    /// The ND = 0 critical e h' at --omega instead.
    #[arg(long = "zero-nd")]
    pub zero_nd: bool,
    /// Heat-capacity ratio (> 1).
    #[arg(long, default_value_t = 1.4)]
    pub gamma: f64,
    /// Model.
    #[arg(long, value_enum, default_value_t = ModelArg::Ho)]
    pub model: ModelArg,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// `run`.
#[derive(Debug, Args, Default)]
pub struct RunArgs {
    /// Case file (TOML, or JSON by extension; - reads TOML from standard input); the embedded default when omitted.
    pub case: Option<PathBuf>,
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print the per-ND table as CSV.
    #[arg(long)]
    pub csv: bool,
    /// With a [sweep] section: write W against speed per ND as SVG.
    #[arg(long = "sweep-svg", value_name = "FILE.svg")]
    pub sweep_svg: Option<PathBuf>,
    /// With a [sweep] section: write the Campbell chart (frequency per ND against speed, points coloured by W) as SVG.
    #[arg(long = "campbell-svg", value_name = "FILE.svg")]
    pub campbell_svg: Option<PathBuf>,
    /// With --samples: write the one-at-a-time sensitivity (tornado) of the least stable mode's W as SVG.
    #[arg(long = "tornado-svg", value_name = "FILE.svg", requires = "samples")]
    pub tornado_svg: Option<PathBuf>,
    /// Monte Carlo over the case's [uncertainty] section with N samples (adds percentiles, P(unstable) and a sensitivity table).
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// The seed of the Monte Carlo (an integer; the same seed gives the same bytes).
    #[arg(long, value_name = "S", default_value_t = 0, requires = "samples")]
    pub seed: u64,
    /// Also write an SVG chart of every mode against its ND, with the frequency on a second axis.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
    /// What the chart plots: the work per cycle W (J) or the damping ratio (needs modal_inertia or modal_mass).
    #[arg(long = "svg-quantity", value_enum, default_value_t = SvgQuantity::Work, requires = "svg")]
    pub svg_quantity: SvgQuantity,
}

/// The quantity of `run --svg`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum SvgQuantity {
    /// Work per cycle W, J.
    #[default]
    Work,
    /// Aerodynamic damping ratio ζ = −W/(4πE).
    Damping,
}

/// `map`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct MapArgs {
    /// Dimensional map over this case file (torsion centre r/L x frequency or x ND).
    #[arg(long, value_name = "CASE")]
    pub case: Option<PathBuf>,
    /// Omega fixed (non-dimensional map).
    #[arg(long, value_name = "W", conflicts_with_all = ["k", "case"])]
    pub omega: Option<f64>,
    /// k = Omega/St fixed (non-dimensional map).
    #[arg(long, value_name = "K", conflicts_with = "case")]
    pub k: Option<f64>,
    /// h' (>= 1; non-dimensional map).
    #[arg(long = "h-prime", value_name = "H", conflicts_with = "case")]
    pub h_prime: Option<f64>,
    /// Heat-capacity ratio (1 + 1e-6 to 10; non-dimensional map: a case has its own).
    #[arg(long, default_value_t = 1.4, conflicts_with = "case")]
    pub gamma: f64,
    /// Model (non-dimensional map: a case has its own [model]).
    #[arg(long, value_enum, default_value_t = ModelArg::Ho, conflicts_with = "case")]
    pub model: ModelArg,
    /// e h' range A:B, linearly spaced (non-dimensional map).
    #[arg(long = "eh-range", value_name = "A:B", allow_hyphen_values = true, conflicts_with = "case")]
    pub eh_range: Option<String>,
    /// St range C:D (1e-6 to 1e6), log-spaced (non-dimensional map).
    #[arg(long = "st-range", value_name = "C:D", conflicts_with = "case")]
    pub st_range: Option<String>,
    /// r/L range A:B (dimensional map), linearly spaced.
    #[arg(long = "r-range", value_name = "A:B", allow_hyphen_values = true, conflicts_with = "swirl_range")]
    pub r_range: Option<String>,
    /// Uniform cavity swirl range A:B in m/s relative to the vibrating part (dimensional map over the case's own mode shape), linearly spaced.
    #[arg(long = "swirl-range", value_name = "A:B", allow_hyphen_values = true)]
    pub swirl_range: Option<String>,
    /// Frequency range C:D in Hz (dimensional map), log-spaced.
    #[arg(long = "frequency-range", value_name = "C:D", conflicts_with = "nd_range")]
    pub frequency_range: Option<String>,
    /// Nodal-diameter range A:B (dimensional map), every integer.
    #[arg(long = "nd-range", value_name = "A:B", allow_hyphen_values = true)]
    pub nd_range: Option<String>,
    /// The nodal diameter of a --frequency-range map (default: the case's only ND).
    #[arg(
        long,
        value_name = "ND",
        allow_hyphen_values = true,
        conflicts_with = "nd_range",
        requires = "frequency_range"
    )]
    pub nd: Option<i32>,
    /// Points per axis (2..=100000): both axes of the non-dimensional map; the row axis (--r-range or --swirl-range) and a --frequency-range axis of the dimensional map (an --nd-range axis has every integer).
    #[arg(long, default_value_t = 200)]
    pub n: usize,
    /// Write a map larger than the size limit (2 GB of CSV).
    #[arg(long)]
    pub force: bool,
    /// Output CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// Also write an SVG heat map (non-dimensional map).
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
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

fn flow_err(e: FlowError) -> UserError {
    match e {
        FlowError::Param(p) => UserError::new(param_message(&flag(p.name), &p)),
        other => UserError::new(other.to_string()),
    }
}

fn analytic_err(e: AnalyticError) -> UserError {
    match e {
        AnalyticError::Param(p) => UserError::new(param_message(&flag(p.name), &p)),
        other => UserError::new(other.to_string()),
    }
}

fn linear_err(e: LinearError) -> UserError {
    match e {
        LinearError::Param(p) => UserError::new(param_message(&flag(p.name), &p)),
        other => UserError::new(other.to_string()),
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
        Some(Command::Map(a)) => done(cmd_map(&a)),
        Some(Command::Screen(a)) => cmd_screen(&a, out),
        Some(Command::Transient(a)) => done(cmd_transient(&a, out)),
    }
}

fn cmd_screen(a: &ScreenArgs, out: &mut dyn Write) -> Result<Outcome, UserError> {
    let files = crate::screen::collect(&a.paths)?;
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(files.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} seals {elapsed_precise}") {
            b.set_style(style);
        }
        b
    });
    let rows = crate::screen::screen(&files, &|| {
        if let Some(b) = &bar {
            b.inc(1);
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let text = if a.json {
        serde_json::to_string_pretty(&rows).map_err(|e| UserError::new(e.to_string()))? + "\n"
    } else if a.csv {
        crate::screen::to_csv(&rows)
    } else {
        crate::screen::to_text(&rows)
    };
    emit(out, &text)?;
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    if failed > 0 {
        return Err(UserError::new(format!("{failed} of {} cases failed (see their rows)", rows.len())));
    }
    let unstable = rows.iter().any(|r| r.verdict == Some("unstable"));
    Ok(if a.fail_on_unstable && unstable { Outcome::Unstable } else { Outcome::Done })
}

fn emit(out: &mut dyn Write, text: &str) -> Result<(), UserError> {
    out.write_all(text.as_bytes()).map_err(|e| UserError::new(format!("cannot write output: {e}")))
}

fn cmd_flow(a: &FlowArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let o = Orifice::new(a.gamma).map_err(flow_err)?;
    let s = two_fin(&o, a.pi_t, a.area_ratio).map_err(flow_err)?;
    let text = if a.json {
        json!({
            "pi_t": s.pi_t, "gamma": a.gamma, "area_ratio": s.area_ratio,
            "pi_s": s.pi_s, "pi_c": s.pi_c, "h_prime": s.h_prime,
            "g_inlet": s.g_inlet, "g_exit": s.g_exit,
            "inlet_choked": s.inlet_choked, "exit_choked": s.exit_choked,
        })
        .to_string()
            + "\n"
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

fn cmd_point(a: &PointArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let model: Model = a.model.into();
    let p = Params::new(a.omega, a.st, a.eh, a.h_prime, a.gamma).map_err(analytic_err)?;
    let aux = seal_analytic::Auxiliaries::new(p.omega, p.h_prime, p.gamma);
    // (κ(A), the bound on |Δp^|) of the linear solve; None for the analytic.
    let mut accuracy: Option<(f64, f64)> = None;
    let (p_hat_s, p_hat_c, w, stable) = match a.solver {
        SolverArg::Analytic => {
            if a.physics.exit_temperature {
                return Err(analytic_err(AnalyticError::LinearOnly { option: "--exit-temperature" }));
            }
            if a.physics.throughflow_momentum {
                return Err(analytic_err(AnalyticError::LinearOnly { option: "--throughflow-momentum" }));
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
            let sp = SystemParams::from_hat(p.omega, p.sigma, p.eh, p.h_prime, p.gamma, barotropy, opts)
                .and_then(|sp| sp.with_swirl_mach(a.swirl_mach))
                .map_err(linear_err)?;
            let x = solve_faer(&sp).map_err(linear_err)?;
            let ph = x.p_hat(&sp).ok_or_else(|| UserError::new("the hat form is singular (F_a = 0)"))?;
            // A backward-stable solve loses ~log10 κ digits; refuse a result
            // that cannot be vouched for to six digits.
            let kappa = seal_linear::condition_number(&sp);
            let bound = x.p_error_bound(kappa) / sp.epsilon().unwrap_or(1.0).abs();
            let relative = bound / (ph.re.abs() + ph.im.abs());
            // NaN (0/0) counts as too inaccurate.
            if relative.is_nan() || relative > 1e-6 {
                return Err(UserError::new(format!(
                    "--omega = {}, --st = {}: the 3x3 system is too ill-conditioned for the linear solver here (condition number {kappa:.1e}, relative error in p^ up to {}); the analytic solver (the default) is exact",
                    show(p.omega),
                    if p.sigma == 0.0 { "inf".to_owned() } else { show(p.st()) },
                    if relative.is_finite() { format!("{relative:.1e}") } else { "100 %".to_owned() },
                )));
            }
            accuracy = Some((kappa, bound));
            let w = seal_analytic::w_tilde(p.eh, ph.im);
            (Some(ph.re), ph.im, w, w < 0.0)
        }
    };
    let text = if a.json {
        json!({
            "model": model.name(),
            "solver": if a.solver == SolverArg::Linear { "linear" } else { "analytic" },
            "omega": p.omega, "st": if p.sigma == 0.0 { serde_json::Value::Null } else { json!(p.st()) },
            "eh": p.eh, "h_prime": p.h_prime, "gamma": p.gamma,
            "swirl_mach": a.swirl_mach, "doppler": seal_analytic::swirl::doppler(p.sigma, a.swirl_mach),
            "p_hat_s": p_hat_s, "p_hat_c": p_hat_c, "w_tilde": w, "stable": stable,
            "omega_hat": aux.omega_hat, "alpha": aux.alpha, "i_tilde": aux.i_tilde,
            "omega_tilde": aux.omega_tilde, "omega_bar": aux.omega_bar, "eh_eff": aux.eh_eff(p.eh),
            "condition_number": accuracy.map(|x| x.0), "p_hat_error_bound": accuracy.map(|x| x.1),
        })
        .to_string()
            + "\n"
    } else {
        let st = if p.sigma == 0.0 { "inf (ND = 0)".to_owned() } else { show(p.st()) };
        let mut t = format!(
            "model {} ({} solver): Omega = {}, St = {st}, e h' = {}, h' = {}, gamma = {}\n",
            model.name(),
            if a.solver == SolverArg::Linear { "linear" } else { "analytic" },
            show(p.omega),
            show(p.eh),
            show(p.h_prime),
            show(p.gamma)
        );
        let rows = [
            ("Omega~ = Omega/h'", aux.omega_tilde),
            ("Omega^ (Eq. 30)", aux.omega_hat),
            ("alpha (Eq. 31)", aux.alpha),
            ("I~ = (1+alpha)^2", aux.i_tilde),
            ("Omega_bar = Omega^ Omega~", aux.omega_bar),
            ("e h'_eff (Eq. 31)", aux.eh_eff(p.eh)),
        ];
        for (k, v) in rows {
            t += &format!("  {k:<28} {v:>+14.6e}\n");
        }
        if a.swirl_mach != 0.0 {
            t += &format!("  {:<28} {:>+14.6e}\n", "swirl Mach M_s = U/a_c", a.swirl_mach);
            t += &format!(
                "  {:<28} {:>+14.6e}\n",
                "omega_f/omega = 1 - M_s/St",
                seal_analytic::swirl::doppler(p.sigma, a.swirl_mach)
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

fn cmd_critical(a: &CriticalArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let model: Model = a.model.into();
    if a.zero_nd {
        let omega = a.omega.ok_or_else(|| UserError::new("--zero-nd needs --omega W (> 0)"))?;
        if a.k.is_some() {
            return Err(UserError::new("--zero-nd takes --omega, not --k (k = Omega/St is 0 at ND = 0)"));
        }
        let e = seal_analytic::eh_critical_zero_nd(model, omega, a.h_prime, a.gamma).map_err(analytic_err)?;
        let text = if a.json {
            json!({"model": model.name(), "omega": omega, "h_prime": a.h_prime, "gamma": a.gamma, "eh_critical": e})
                .to_string()
                + "\n"
        } else {
            format!(
                "ND = 0 critical e h' ({}, Omega = {}, h' = {}): {}\n  unstable for {} < e h' < 0; stable otherwise\n",
                model.name(),
                show(omega),
                show(a.h_prime),
                digits(e, 9),
                digits(e, 6)
            )
        };
        return emit(out, &text);
    }
    let eh = a.eh.ok_or_else(|| UserError::new("--eh E is required (or --zero-nd)"))?;
    let (roots, what) = match (a.omega, a.k) {
        (Some(o), None) => {
            (seal_analytic::st_critical_fixed_omega(model, o, eh, a.h_prime, a.gamma), format!("Omega = {}", show(o)))
        }
        (None, Some(k)) => (
            seal_analytic::st_critical_fixed_k(model, k, eh, a.h_prime, a.gamma),
            format!("k = Omega/St = {}", show(k)),
        ),
        _ => return Err(UserError::new("give exactly one of --omega W or --k K")),
    };
    let roots = if eh == 0.0 { Vec::new() } else { roots.map_err(analytic_err)? };
    // The unstable St intervals, from the sign of W~ at a point inside each
    // interval between the roots (always right, whatever the model and form).
    let mut unstable: Vec<(f64, f64)> = Vec::new();
    if eh != 0.0 {
        let mut edges = vec![0.0];
        edges.extend(&roots);
        edges.push(f64::INFINITY);
        for w in edges.windows(2) {
            let st = match (w[0] == 0.0, w[1].is_infinite()) {
                (true, true) => 1.0,
                (true, false) => 0.5 * w[1],
                (false, true) => 2.0 * w[0],
                (false, false) => (w[0] * w[1]).sqrt(),
            };
            let omega = a.omega.unwrap_or_else(|| a.k.unwrap_or(1.0) * st);
            let pt = Params::new(omega, st, eh, a.h_prime, a.gamma)
                .and_then(|p| seal_analytic::evaluate(model, &p))
                .map_err(analytic_err)?;
            if pt.w_tilde > 0.0 {
                unstable.push((w[0], w[1]));
            }
        }
    }
    let text = if a.json {
        let intervals: Vec<serde_json::Value> = unstable
            .iter()
            .map(|&(lo, hi)| json!([lo, if hi.is_finite() { json!(hi) } else { json!(null) }]))
            .collect();
        json!({"model": model.name(), "eh": eh, "h_prime": a.h_prime, "gamma": a.gamma,
               "omega": a.omega, "k": a.k, "st_critical": roots, "unstable_st": intervals})
        .to_string()
            + "\n"
    } else {
        let list = if eh == 0.0 {
            "none (W~ = 0 at every St)".to_owned()
        } else if roots.is_empty() {
            "none (no sign change of W~)".to_owned()
        } else {
            roots.iter().map(|&r| digits(r, 9)).collect::<Vec<_>>().join(", ")
        };
        let side = if eh == 0.0 {
            "e h' = 0 (torsion centre at the cavity midpoint): W~ = 0 at every St, neutral".to_owned()
        } else if unstable.is_empty() {
            "stable at every St".to_owned()
        } else {
            let parts: Vec<String> = unstable
                .iter()
                .map(|&(lo, hi)| match (lo == 0.0, hi.is_infinite()) {
                    (true, true) => "every St".to_owned(),
                    (true, false) => format!("St < {}", digits(hi, 6)),
                    (false, true) => format!("St > {}", digits(lo, 6)),
                    (false, false) => format!("{} < St < {} (between the two roots)", digits(lo, 6), digits(hi, 6)),
                })
                .collect();
            format!("unstable for {}; stable elsewhere", parts.join(" and "))
        };
        format!(
            "critical St ({}, {what}, e h' = {}, h' = {}): {list}\n  {side}\n",
            model.name(),
            show(eh),
            show(a.h_prime)
        )
    };
    emit(out, &text)
}

/// A result with `decimals` decimals, in exponent form (with as many
/// significant digits) when it is below 1e-3 or from 1e9 up in magnitude.
fn digits(x: f64, decimals: usize) -> String {
    if x == 0.0 || (1e-3..1e9).contains(&x.abs()) { format!("{x:.decimals$}") } else { format!("{x:.decimals$e}") }
}

fn cmd_run(a: &RunArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let case = match a.case.as_deref() {
        Some(p) if p.as_os_str() == "-" => Case::from_stdin()?,
        other => Case::load(other)?,
    };
    if let Some(svg) = &a.svg {
        check_outputs(&[("--svg", svg.as_path())])?;
    }
    for w in &case.warnings {
        eprintln!("warning: {w}");
    }
    // The critical swirl is part of every report and JSON document (the CSV
    // table has one row per mode and no room for a list).
    let main = run::evaluate_with(&case, case.barotropy, !a.csv)?;
    if let Some(path) = &a.svg {
        let svg = crate::plot::mode_chart(&run::mode_chart(&case, &main, a.svg_quantity == SvgQuantity::Damping)?)?;
        write_atomic(path, svg.as_bytes())?;
    }
    // The operating line of a [sweep] section, when the case has one.
    let sweep = if a.case.as_deref().is_some_and(|p| p.as_os_str() == "-") {
        None
    } else {
        let (file, source) = crate::case::CaseFile::load(a.case.as_deref())?;
        match &file.sweep {
            Some(sec) => Some(crate::sweep::evaluate(&file, sec, &source)?),
            None => None,
        }
    };
    if (a.sweep_svg.is_some() || a.campbell_svg.is_some()) && sweep.is_none() {
        return Err(UserError::new("--sweep-svg and --campbell-svg need a case with a [sweep] section"));
    }
    if let Some(sw) = &sweep {
        let mut by_nd: Vec<(i32, Vec<crate::plot::CampbellPoint>)> = Vec::new();
        for p in &sw.points {
            for m in &p.modes {
                match by_nd.iter_mut().find(|(nd, _)| *nd == m.nd) {
                    Some((_, v)) => v.push((p.speed, m.frequency, m.work_per_cycle)),
                    None => by_nd.push((m.nd, vec![(p.speed, m.frequency, m.work_per_cycle)])),
                }
            }
        }
        let label = format!("rotor speed ({})", sw.speed_unit);
        if let Some(path) = &a.sweep_svg {
            let series: Vec<crate::plot::Series> = by_nd
                .iter()
                .map(|(nd, v)| crate::plot::Series::solid(format!("ND {nd}"), v.iter().map(|p| (p.0, p.2)).collect()))
                .collect();
            let all: Vec<(f64, f64, f64)> = by_nd.iter().flat_map(|(_, v)| v.iter().copied()).collect();
            let (lo, hi) = all.iter().fold((0.0f64, 0.0f64), |acc, p| (acc.0.min(p.2), acc.1.max(p.2)));
            let (s0, s1) = (sw.points[0].speed, sw.points[sw.points.len() - 1].speed);
            let pad = 0.05 * (hi - lo).max(1e-30);
            let chart = crate::plot::Chart {
                title: format!("{}: work per cycle along the operating line (> 0 unstable)", case.source),
                x_label: label.clone(),
                y_label: "W (J per cycle)".into(),
                log_x: false,
                log_y: false,
                x: (s0, s1),
                y: (lo - pad, hi + pad),
                legend_low: false,
            };
            write_atomic(path, crate::plot::line_chart(&chart, &series)?.as_bytes())?;
        }
        if let Some(path) = &a.campbell_svg {
            let chart = crate::plot::Campbell {
                title: format!("{}: Campbell chart with the work per cycle", case.source),
                speed_label: label,
                lines: by_nd.iter().map(|(nd, v)| (format!("ND {nd}"), v.clone())).collect(),
            };
            write_atomic(path, crate::plot::campbell_chart(&chart)?.as_bytes())?;
        }
    }
    let uncertainty = match a.samples {
        None => None,
        Some(n) => {
            let (file, source) = match a.case.as_deref() {
                Some(p) if p.as_os_str() == "-" => {
                    return Err(UserError::new("--samples needs a case file, not standard input"));
                }
                other => crate::case::CaseFile::load(other)?,
            };
            let section = file.uncertainty.clone().ok_or_else(|| {
                UserError::new(format!(
                    "{source}: --samples needs an [uncertainty] section (see the README, Screening an engine)"
                ))
            })?;
            let bar = std::io::stderr().is_terminal().then(|| indicatif::ProgressBar::new(n as u64));
            let u = crate::uncertainty::monte_carlo(&file, &section, &source, n, a.seed, &|done| {
                if let Some(b) = &bar {
                    b.set_position(done as u64);
                }
            })?;
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            if let Some(path) = &a.tornado_svg {
                let worst = main.modes.iter().find(|m| (m.nd, m.frequency) == u.sensitivity_mode);
                let chart = crate::plot::Tornado {
                    title: format!(
                        "{source}: sensitivity of W, ND {} at {} Hz (one input at a time)",
                        u.sensitivity_mode.0,
                        show(u.sensitivity_mode.1)
                    ),
                    value_label: "W (J per cycle, > 0 unstable)".into(),
                    nominal: worst.map_or(0.0, |m| m.work_per_cycle),
                    bars: u.sensitivity.iter().filter_map(|b| Some((b.input.clone(), b.w_low?, b.w_high?))).collect(),
                };
                write_atomic(path, crate::plot::tornado_chart(&chart)?.as_bytes())?;
            }
            Some(u)
        }
    };
    let text = if a.json {
        let mut doc = run::to_json(&case, &main);
        if let Some(u) = &uncertainty {
            doc["uncertainty"] = serde_json::to_value(u).map_err(|e| UserError::new(e.to_string()))?;
        }
        if let Some(sw) = &sweep {
            doc["sweep"] = serde_json::to_value(sw).map_err(|e| UserError::new(e.to_string()))?;
        }
        serde_json::to_string_pretty(&doc).map_err(|e| UserError::new(e.to_string()))? + "\n"
    } else if a.csv {
        run::to_csv(&main)
    } else {
        let cv = run::evaluate(&case, Barotropy::Isentropic)?;
        run::to_text(&case, &main, &cv)
            + &sweep.as_ref().map(crate::sweep::to_text).unwrap_or_default()
            + &uncertainty.as_ref().map(crate::uncertainty::to_text).unwrap_or_default()
    };
    emit(out, &text)
}

/// Writes `bytes` to a temporary file beside `path` and renames it over
/// `path`, so that a failure never leaves a partial file.
fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), UserError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let fail = |e: std::io::Error| UserError::new(format!("cannot write '{}': {e}", path.display()));
    std::fs::write(&tmp, bytes).map_err(fail)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })
}

fn check_n(n: usize) -> Result<usize, UserError> {
    if (2..=MAX_N).contains(&n) {
        Ok(n)
    } else {
        Err(UserError::new(format!("--n = {n} is out of range: must be an integer from 2 to {MAX_N}")))
    }
}

/// The Ω range over which the nonlinear run's agreement with the linear W
/// was shown (docs/theory.md §7, §12); outside it `transient` warns.
pub const TRANSIENT_OMEGA_SHOWN: (f64, f64) = (0.05, 100.0);

/// The largest |value| of an --eh-range end: beyond it W̃ leaves double
/// precision's comfortable range and ẽh′ means a torsion centre that zeroes
/// the gap forcing.
pub const EH_RANGE_MAX: f64 = 1e12;
/// The largest |r/L| of an --r-range end.
pub const R_RANGE_MAX: f64 = 1e6;
/// The St range of the non-dimensional map: 1e-6 ≤ C < D ≤ 1e6.
pub const ST_RANGE: (f64, f64) = (1e-6, 1e6);

/// Checks that both ends of `range` lie within ±`limit`, naming `flag`.
fn within(flag: &str, range: (f64, f64), limit: f64) -> Result<(f64, f64), UserError> {
    if range.0.abs().max(range.1.abs()) <= limit {
        Ok(range)
    } else {
        Err(UserError::new(format!(
            "{flag} = {}:{} is out of range: both ends must lie within -{limit:e}..{limit:e}",
            show(range.0),
            show(range.1)
        )))
    }
}

/// The largest map written without `--force`, bytes of CSV.
pub const MAP_SIZE_LIMIT: f64 = 2e9;

/// Checks every output path before any work: its folder exists, it is not
/// a folder itself, and no two outputs are the same file.
fn check_outputs(outputs: &[(&str, &std::path::Path)]) -> Result<(), UserError> {
    let mut seen: Vec<(std::path::PathBuf, &str)> = Vec::new();
    for &(flag, path) in outputs {
        let bad = |why: String| UserError::new(format!("{flag} = '{}': {why}", path.display()));
        let parent = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => std::path::Path::new("."),
        };
        let dir =
            parent.canonicalize().map_err(|e| bad(format!("its folder '{}' is not usable: {e}", parent.display())))?;
        if !dir.is_dir() {
            return Err(bad(format!("'{}' is not a folder", parent.display())));
        }
        if path.is_dir() {
            return Err(bad("is a folder, not a file".into()));
        }
        let full = dir.join(path.file_name().ok_or_else(|| bad("has no file name".into()))?);
        if let Some((_, other)) = seen.iter().find(|(p, _)| *p == full) {
            return Err(bad(format!("is the same file as {other}: give distinct outputs")));
        }
        seen.push((full, flag));
    }
    Ok(())
}

/// Streams an output through `write` into a temporary file beside `path`
/// and renames it over `path` on success; on an error or Ctrl-C the
/// temporary file is removed, so no partial file is ever left.
fn stream_atomic(
    path: &std::path::Path,
    write: impl FnOnce(std::fs::File) -> std::io::Result<()>,
) -> Result<(), UserError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let file =
        std::fs::File::create(&tmp).map_err(|e| UserError::new(format!("cannot create '{}': {e}", path.display())))?;
    let done = write(file).and_then(|()| std::fs::rename(&tmp, path));
    done.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        if e.kind() == std::io::ErrorKind::Interrupted {
            UserError::new(format!("interrupted: nothing was written to '{}'", path.display()))
        } else {
            UserError::new(format!("cannot write '{}': {e}", path.display()))
        }
    })
}

/// Refuses a map above [`MAP_SIZE_LIMIT`] unless `force`, and says how big
/// it will be when it is large.
fn check_size(rows: f64, bytes_per_row: f64, force: bool, out: &std::path::Path) -> Result<(), UserError> {
    let bytes = rows * bytes_per_row;
    if bytes > MAP_SIZE_LIMIT && !force {
        return Err(UserError::new(format!(
            "--n: the map would have {rows:.3e} rows (about {:.1} GB of CSV), above the {:.0} GB limit: lower --n or add --force",
            bytes / 1e9,
            MAP_SIZE_LIMIT / 1e9
        )));
    }
    if bytes > 1e7 {
        eprintln!("seal-flutter: map: {rows:.3e} rows, about {:.0} MB, to '{}'", bytes / 1e6, out.display());
    }
    Ok(())
}

fn cmd_map(a: &MapArgs) -> Result<(), UserError> {
    let n = check_n(a.n)?;
    let mut outputs = vec![("--out", a.out.as_path())];
    if let Some(svg) = &a.svg {
        outputs.push(("--svg", svg.as_path()));
    }
    check_outputs(&outputs)?;
    // Ctrl-C stops the stream at the next block; the partial file is removed.
    let _ = ctrlc::set_handler(|| crate::map::INTERRUPTED.store(true, std::sync::atomic::Ordering::Relaxed));
    let progress = std::io::stderr().is_terminal();
    if let Some(case_path) = &a.case {
        let case = Case::load(Some(case_path))?;
        let rows = match (&a.r_range, &a.swirl_range) {
            (Some(t), None) => {
                if case.modes.iter().any(|m| m.torsion_centre().is_none()) {
                    return Err(UserError::new(format!(
                        "--r-range maps rigid rotations about a torsion centre, but {} has general mode shapes: map them over --swirl-range A:B (m/s) instead",
                        case.source
                    )));
                }
                let (x, y) = within("--r-range", parse_range("--r-range", t)?, R_RANGE_MAX)?;
                crate::map::RowAxis::TorsionCentre(x, y)
            }
            (None, Some(t)) => {
                let (x, y) = parse_range("--swirl-range", t)?;
                let a_c = match &case.seal {
                    crate::case::CaseSeal::Two(s) => s.steady.a_c,
                    crate::case::CaseSeal::Multi(s) => s.a_c,
                };
                let limit = crate::swirl::SWIRL_MAX_MACH * a_c;
                if x.abs().max(y.abs()) >= limit {
                    return Err(UserError::new(format!(
                        "--swirl-range = '{t}' is out of range: |U| must stay below {} a_c = {} m/s",
                        crate::swirl::SWIRL_MAX_MACH,
                        show(limit)
                    )));
                }
                crate::map::RowAxis::Swirl(x, y)
            }
            _ => return Err(UserError::new("--case needs --r-range A:B (r/L) or --swirl-range A:B (m/s)")),
        };
        let axis = match (&a.frequency_range, &a.nd_range) {
            (Some(f), None) => {
                let (c, d) = parse_range("--frequency-range", f)?;
                if c <= 0.0 {
                    return Err(UserError::new(format!(
                        "--frequency-range = '{f}' is out of range: frequencies must be > 0 Hz"
                    )));
                }
                DimAxis::Frequency(c, d)
            }
            (None, Some(t)) => {
                let bad = || {
                    UserError::new(format!(
                        "--nd-range = '{t}' is out of range: expected A:B with integers -100000 <= A < B <= 100000"
                    ))
                };
                let (x, y) = t.rsplit_once(':').ok_or_else(bad)?;
                let (x, y): (i32, i32) = (x.trim().parse().map_err(|_| bad())?, y.trim().parse().map_err(|_| bad())?);
                if x >= y || y > 100_000 || x < -100_000 {
                    return Err(bad());
                }
                DimAxis::NodalDiameter(x, y)
            }
            _ => {
                return Err(UserError::new("--case needs one of --frequency-range C:D (Hz) or --nd-range A:B"));
            }
        };
        if a.svg.is_some() {
            return Err(UserError::new("--svg is only available for the non-dimensional map"));
        }
        // A frequency axis maps one ND: the one asked for, or the case's only one.
        let base = match (&axis, a.nd) {
            (DimAxis::Frequency(..), Some(nd)) => case
                .modes
                .iter()
                .find(|m| m.nodal_diameter() == nd)
                .cloned()
                .or_else(|| case.modes.first().map(|m| m.with_nodal_diameter(nd))),
            (DimAxis::Frequency(..), None) => {
                let mut nds: Vec<i32> = case.modes.iter().map(|m| m.nodal_diameter()).collect();
                nds.sort_unstable();
                nds.dedup();
                if nds.len() > 1 {
                    return Err(UserError::new(format!(
                        "--frequency-range maps one nodal diameter: give --nd N ({} has NDs {})",
                        case.source,
                        nds.iter().map(i32::to_string).collect::<Vec<_>>().join(", ")
                    )));
                }
                case.modes.first().cloned()
            }
            _ => case.modes.first().cloned(),
        }
        .ok_or_else(|| UserError::new("the case has no mode"))?;
        let map = DimMap {
            seal: case.seal,
            base,
            modes: case.modes.clone(),
            barotropy: case.barotropy,
            options: case.options,
            rows,
            axis,
            n,
        };
        let cols = match map.axis {
            DimAxis::Frequency(..) => n as f64,
            DimAxis::NodalDiameter(x, y) => f64::from(y) - f64::from(x) + 1.0,
        };
        check_size(n as f64 * cols, 60.0, a.force, &a.out)?;
        return stream_atomic(&a.out, |file| map.write_csv(file, progress));
    }
    // The dimensional axes mean nothing without a case: say so instead of ignoring them.
    for (flag, given) in [
        ("--r-range", a.r_range.is_some()),
        ("--swirl-range", a.swirl_range.is_some()),
        ("--frequency-range", a.frequency_range.is_some()),
        ("--nd-range", a.nd_range.is_some()),
    ] {
        if given {
            return Err(UserError::new(format!(
                "{flag} applies to the dimensional map only: give --case FILE, or use --eh-range and --st-range"
            )));
        }
    }
    let model: Model = a.model.into();
    let frequency = match (a.omega, a.k) {
        (Some(o), None) => Frequency::Omega(seal_analytic::check_omega(o).map_err(analytic_err)?),
        (None, Some(k)) => Frequency::K(
            seal_flow::param::check::positive("k", k).map_err(|p| UserError::new(param_message("--k", &p)))?,
        ),
        _ => {
            return Err(UserError::new(
                "give exactly one of --omega W or --k K (or --case FILE for a dimensional map)",
            ));
        }
    };
    let h_prime =
        seal_analytic::check_h_prime(a.h_prime.ok_or_else(|| UserError::new("--h-prime H (>= 1) is required"))?)
            .map_err(analytic_err)?;
    let gamma = seal_analytic::check_gamma(a.gamma).map_err(analytic_err)?;
    let eh =
        parse_range("--eh-range", a.eh_range.as_deref().ok_or_else(|| UserError::new("--eh-range A:B is required"))?)?;
    let eh = within("--eh-range", eh, EH_RANGE_MAX)?;
    let st =
        parse_range("--st-range", a.st_range.as_deref().ok_or_else(|| UserError::new("--st-range C:D is required"))?)?;
    if st.0 < ST_RANGE.0 || st.1 > ST_RANGE.1 {
        return Err(UserError::new(format!(
            "--st-range = '{}' is out of range: St must lie within {:e}..{:e} (log-spaced)",
            a.st_range.as_deref().unwrap_or(""),
            ST_RANGE.0,
            ST_RANGE.1
        )));
    }
    let map = NdMap { model, frequency, h_prime, gamma, eh, st, n };
    check_size(n as f64 * n as f64, 45.0, a.force, &a.out)?;
    stream_atomic(&a.out, |file| map.write_csv(file, progress))?;
    if let Some(svg) = &a.svg {
        write_atomic(svg, heat_map(&nd_heat_map(&map)?)?.as_bytes())?;
    }
    Ok(())
}

/// The heat map of a non-dimensional map on at most 160×160 cells, with the
/// critical-St curve.
///
/// # Errors
/// A [`UserError`] if a critical-St solve fails.
pub fn nd_heat_map(map: &NdMap) -> Result<HeatMap, UserError> {
    let m = map.n.min(160);
    let coarse = NdMap { n: m, ..map.clone() };
    let x: Vec<f64> = (0..m).map(|j| coarse.st_at(j)).collect();
    let y: Vec<f64> = (0..m).map(|i| coarse.eh_at(i)).collect();
    let cols = coarse.columns_for(&x);
    let mut values = vec![0.0; m * m];
    for (i, row) in values.chunks_mut(m).enumerate() {
        seal_analytic::kernel::fill_w_tilde(&cols, y[i], row);
    }
    let mut curve = Vec::new();
    for i in 0..400 {
        let e = crate::map::linspace(map.eh.0, map.eh.1, 400, i);
        let roots = match map.frequency {
            Frequency::Omega(o) => seal_analytic::st_critical_fixed_omega(map.model, o, e, map.h_prime, map.gamma),
            Frequency::K(k) => seal_analytic::st_critical_fixed_k(map.model, k, e, map.h_prime, map.gamma),
        }
        .map_err(analytic_err)?;
        curve.extend(roots.into_iter().filter(|s| (map.st.0..=map.st.1).contains(s)).map(|s| (s, e)));
    }
    let what = match map.frequency {
        Frequency::Omega(o) => format!("Omega = {o}"),
        Frequency::K(k) => format!("k = {k}"),
    };
    Ok(HeatMap {
        title: format!("W~ ({}, {what}, h' = {}, gamma = {})", map.model.name(), map.h_prime, map.gamma),
        x_label: "St = omega R/(ND a_c) (-)".into(),
        y_label: "e h' (-)".into(),
        legend: ("unstable (W~ > 0)", "stable (W~ < 0)"),
        x,
        y,
        values,
        curve,
    })
}

fn cmd_transient(a: &TransientArgs, out: &mut dyn Write) -> Result<(), UserError> {
    use crate::case::CaseSeal;
    use seal_linear::Verdict;
    use seal_transient::{TransientSettings, simulate_multi, simulate_with_progress};
    let case = Case::load(a.case.as_deref())?;
    if !(-crate::case::MAX_ND..=crate::case::MAX_ND).contains(&a.nd) {
        return Err(UserError::new(format!(
            "--nd = {} is out of range: must be an integer with |nd| <= {}",
            a.nd,
            crate::case::MAX_ND
        )));
    }
    let nd = i32::try_from(a.nd).unwrap_or_default();
    if matches!(case.seal, CaseSeal::Multi(_)) && nd != 0 {
        return Err(UserError::new(format!(
            "--nd = {nd} is out of range for {} (N fins): the chained N-fin cavities run at ND 0 only",
            case.source
        )));
    }
    if let Some(path) = &a.svg {
        check_outputs(&[("--svg", path.as_path())])?;
    }
    let Some(base) = case.modes.first().cloned() else {
        return Err(UserError::new(format!("{}: the case has no mode", case.source)));
    };
    let amps = match (&a.amplitudes, a.amplitude) {
        (Some(v), None) => v.clone(),
        (None, Some(x)) => vec![x],
        _ => vec![base.amplitude()],
    };
    if amps.is_empty() {
        return Err(UserError::new("--amplitudes needs at least one value"));
    }
    let opts = a.physics.options(case.options);
    let settings = TransientSettings {
        exit_temperature: opts.exit_temperature,
        throughflow_momentum: opts.throughflow_momentum,
        ..TransientSettings::default()
    };
    // Every amplitude is checked before the first run starts.
    let modes = amps
        .iter()
        .map(|&amp| {
            base.with_nodal_diameter(nd).with_amplitude(amp).map_err(|e| match e {
                LinearError::Param(p) if p.name == "amplitude" => {
                    let flag = if a.amplitudes.is_some() { "--amplitudes" } else { "--amplitude" };
                    UserError::new(param_message(flag, &p))
                }
                other => linear_err(other),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let omega = match &case.seal {
        CaseSeal::Two(s) => s.groups(&base).omega,
        CaseSeal::Multi(s) => s.omegas(base.omega()).into_iter().fold(0.0, f64::max),
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new_spinner();
        if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {msg} cycle {pos} {elapsed}") {
            b.set_style(style);
        }
        b
    });
    // (amplitude, W nonlinear, W linear, verdict of the linear W, cycles)
    let mut rows: Vec<(f64, f64, f64, Verdict, usize)> = Vec::new();
    let mut loop_pv = Vec::new();
    for (&amp, mode) in amps.iter().zip(&modes) {
        if let Some(b) = &bar {
            b.set_message(format!("amplitude {amp:e}"));
            b.set_position(0);
        }
        let progress = |c: usize| {
            if let Some(b) = &bar {
                b.set_position(c as u64);
            }
        };
        let fail = |e: seal_transient::TransientError| {
            UserError::new(format!("{}: ND {nd}, amplitude {amp:e}: {e}", case.source))
        };
        let (nl, lin_w, verdict) = match &case.seal {
            CaseSeal::Two(seal) => {
                let nl = simulate_with_progress(seal, mode, &settings, progress).map_err(fail)?;
                let lin = seal.evaluate(mode, Barotropy::HigherOrder, opts).map_err(linear_err)?;
                (nl, lin.work_per_cycle, lin.verdict)
            }
            CaseSeal::Multi(seal) => {
                let nl = simulate_multi(seal, mode, &settings).map_err(fail)?;
                let lin = seal.evaluate(mode, Barotropy::HigherOrder, opts).map_err(linear_err)?;
                (nl, lin.work_per_cycle, lin.verdict)
            }
        };
        if loop_pv.is_empty() || amp >= rows.iter().map(|r| r.0).fold(0.0, f64::max) {
            loop_pv = nl.last_cycle.iter().map(|&(_, p, v)| (v, p)).collect();
        }
        rows.push((amp, nl.work_per_cycle, lin_w, verdict, nl.cycles));
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if !(TRANSIENT_OMEGA_SHOWN.0..=TRANSIENT_OMEGA_SHOWN.1).contains(&omega) {
        eprintln!(
            "warning: Omega = {omega:.4} is outside {}..{}, where the nonlinear run's agreement with the linear W was shown (docs/theory.md section 12)",
            TRANSIENT_OMEGA_SHOWN.0, TRANSIENT_OMEGA_SHOWN.1
        );
    }
    // The ratio of a neutral linear W (0/0 at a torsion centre at the cavity
    // midpoint) is not defined: absent, not NaN.
    let ratio = |w: f64, wl: f64, v: Verdict| (v != Verdict::Neutral).then(|| w / wl);
    if let Some(path) = &a.svg {
        let (vx, px): (Vec<f64>, Vec<f64>) = loop_pv.iter().copied().unzip();
        let span = |v: &[f64]| {
            let (lo, hi) =
                (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max));
            let pad = 0.05 * (hi - lo).max(hi.abs() * 1e-12);
            (lo - pad, hi + pad)
        };
        let chart = crate::plot::Chart {
            title: format!("cavity p-V loop (cavity 1), last cycle, ND {nd} (clockwise: the gas does work)"),
            x_label: "cavity volume per unit length (m^2)".into(),
            y_label: "cavity pressure (Pa)".into(),
            log_x: false,
            log_y: false,
            x: span(&vx),
            y: span(&px),
            legend_low: false,
        };
        let mut pts = loop_pv.clone();
        if let Some(&first) = pts.first() {
            pts.push(first);
        }
        let svg = crate::plot::line_chart(&chart, &[crate::plot::Series::solid("nonlinear HO", pts)])?;
        write_atomic(path, svg.as_bytes())?;
    }
    let centre = base.torsion_centre();
    let text = if a.json {
        let list: Vec<serde_json::Value> = rows
            .iter()
            .map(|&(amp, w, wl, v, cycles)| {
                json!({"amplitude": amp, "work_per_cycle": w, "work_per_cycle_linear": wl, "ratio": ratio(w, wl, v),
                       "verdict_linear": v.name(), "cycles": cycles})
            })
            .collect();
        serde_json::to_string_pretty(&json!({
            "case": case.source, "nd": nd, "frequency": base.frequency(), "torsion_centre": centre,
            "exit_temperature": opts.exit_temperature, "throughflow_momentum": opts.throughflow_momentum,
            "swirl": case.swirl, "runs": list,
        }))
        .map_err(|e| UserError::new(e.to_string()))?
            + "\n"
    } else {
        let shape = centre.map_or_else(|| "general mode shape".to_owned(), |r| format!("r = {r:e} m"));
        let mut t = format!(
            "nonlinear time-domain run (docs/theory.md section 7): {}, ND {nd}, {} Hz, {shape}\n",
            case.source,
            show(base.frequency()),
        );
        t += &format!(
            "  {:>12} {:>16} {:>16} {:>14} {:>7}\n",
            "amplitude", "W nonlinear (J)", "W linear (J)", "ratio", "cycles"
        );
        for &(amp, w, wl, v, cycles) in &rows {
            let r = ratio(w, wl, v).map_or_else(|| "- (neutral)".to_owned(), |r| format!("{r:.10}"));
            t += &format!("  {amp:>12.3e} {w:>+16.8e} {wl:>+16.8e} {r:>14} {cycles:>7}\n");
        }
        t
    };
    emit(out, &text)
}
