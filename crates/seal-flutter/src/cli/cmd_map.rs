//! `seal-flutter map`: its arguments, the grid limits, and the streamed CSV and SVG.

use crate::case::Case;
use crate::cli::ModelArg;
use crate::error::{UserError, flag_err, param_message};
use crate::map::{
    DimAxis, DimMap, EH_RANGE_MAX, Frequency, MAP_SIZE_LIMIT, MAX_N, R_RANGE_MAX, ST_RANGE, StabilityMap, parse_range,
};
use crate::output::{check_outputs, stream_atomic, write_atomic};
use crate::plot::heat_map;
use clap::Args;
use seal_analytic::Model;
use seal_flow::param::show;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// `map`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct MapArgs {
    /// Dimensional map over this case file (torsion centre r/L x frequency or x ND).
    #[arg(long, value_name = "CASE")]
    pub(crate) case: Option<PathBuf>,
    /// Omega fixed (non-dimensional map).
    #[arg(value_parser = super::number, long, value_name = "W", conflicts_with_all = ["k", "case"])]
    pub(crate) omega: Option<f64>,
    /// k = Omega/St fixed (non-dimensional map).
    #[arg(value_parser = super::number, long, value_name = "K", conflicts_with = "case")]
    pub(crate) k: Option<f64>,
    /// h' (>= 1; non-dimensional map).
    #[arg(value_parser = super::number, long = "h-prime", value_name = "H", conflicts_with = "case")]
    pub(crate) h_prime: Option<f64>,
    /// Heat-capacity ratio (1 + 1e-6 to 10; non-dimensional map: a case has its own).
    #[arg(value_parser = super::number, long, default_value_t = seal_flow::AIR_GAMMA, conflicts_with = "case")]
    pub(crate) gamma: f64,
    /// Model (non-dimensional map: a case has its own `[model]`).
    #[arg(long, value_enum, default_value_t = ModelArg::Ho, conflicts_with = "case")]
    pub(crate) model: ModelArg,
    /// e h' range A:B, linearly spaced (non-dimensional map).
    #[arg(long = "eh-range", value_name = "A:B", allow_hyphen_values = true, conflicts_with = "case")]
    pub(crate) eh_range: Option<String>,
    /// St range C:D (1e-6 to 1e6), log-spaced (non-dimensional map).
    #[arg(long = "st-range", value_name = "C:D", conflicts_with = "case")]
    pub(crate) st_range: Option<String>,
    /// r/L range A:B (dimensional map), linearly spaced.
    #[arg(long = "r-range", value_name = "A:B", allow_hyphen_values = true, conflicts_with = "swirl_range")]
    pub(crate) r_range: Option<String>,
    /// Uniform cavity swirl range A:B in m/s relative to the vibrating part (dimensional map over the case's own mode shape), linearly spaced.
    #[arg(long = "swirl-range", value_name = "A:B", allow_hyphen_values = true)]
    pub(crate) swirl_range: Option<String>,
    /// Frequency range C:D in Hz (dimensional map), log-spaced.
    #[arg(long = "frequency-range", value_name = "C:D", conflicts_with = "nd_range")]
    pub(crate) frequency_range: Option<String>,
    /// Nodal-diameter range A:B (dimensional map), every integer.
    #[arg(long = "nd-range", value_name = "A:B", allow_hyphen_values = true)]
    pub(crate) nd_range: Option<String>,
    /// The nodal diameter of a --frequency-range map (default: the case's only ND).
    #[arg(
        long,
        value_name = "ND",
        allow_hyphen_values = true,
        conflicts_with = "nd_range",
        requires = "frequency_range"
    )]
    pub(crate) nd: Option<i32>,
    /// Points per axis (2..=100000): both axes of the non-dimensional map; the row axis (--r-range or --swirl-range) and a --frequency-range axis of the dimensional map (an --nd-range axis has every integer).
    #[arg(long, default_value_t = 200)]
    pub(crate) n: usize,
    /// Write a map larger than the size limit (2 GB of CSV).
    #[arg(long)]
    pub(crate) force: bool,
    /// Output CSV file (- for standard output).
    #[arg(long, value_name = "FILE.csv", allow_hyphen_values = true)]
    pub(crate) out: PathBuf,
    /// Also write an SVG heat map (non-dimensional map).
    #[arg(long, value_name = "FILE.svg")]
    pub(crate) svg: Option<PathBuf>,
}

pub(super) fn check_n(n: usize) -> Result<usize, UserError> {
    if (2..=MAX_N).contains(&n) {
        Ok(n)
    } else {
        Err(UserError::new(format!("--n = {n} is out of range: must be an integer from 2 to {MAX_N}")))
    }
}

/// Checks that both ends of `range` lie within ±`limit`, naming `flag`.
pub(super) fn within(flag: &str, range: (f64, f64), limit: f64) -> Result<(f64, f64), UserError> {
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

/// Refuses a map above [`MAP_SIZE_LIMIT`] unless `force` (`bytes` is an
/// upper bound on its size), and says how big it will be when it is large.
pub(super) fn check_size(rows: f64, bytes: f64, force: bool, out: &std::path::Path) -> Result<(), UserError> {
    if bytes > MAP_SIZE_LIMIT && !force {
        return Err(UserError::new(format!(
            "--n: the map would have {rows:.3e} rows (up to {:.2} GB of CSV), above the {:.0} GB limit: lower --n or add --force",
            bytes / 1e9,
            MAP_SIZE_LIMIT / 1e9
        )));
    }
    if bytes > crate::map::MAP_NOTE_BYTES {
        let to = if out.as_os_str() == "-" { "standard output".to_owned() } else { format!("'{}'", out.display()) };
        eprintln!("seal-flutter: map: {rows:.3e} rows, up to {:.0} MB, to {to}", bytes / 1e6);
    }
    Ok(())
}

pub(super) fn cmd_map(a: &MapArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let n = check_n(a.n)?;
    let mut outputs = vec![("--out", a.out.as_path())];
    if let Some(svg) = &a.svg {
        outputs.push(("--svg", svg.as_path()));
    }
    let inputs: Vec<(&str, &std::path::Path)> = a.case.iter().map(|c| ("--case file", c.as_path())).collect();
    check_outputs(&outputs, &inputs)?;
    let progress = std::io::stderr().is_terminal();
    if let Some(case_path) = &a.case {
        let case = Case::load(Some(case_path))?;
        let rows = match (&a.r_range, &a.swirl_range) {
            (Some(t), None) => {
                let (x, y) = within("--r-range", parse_range("--r-range", t)?, R_RANGE_MAX)?;
                crate::map::RowAxis::TorsionCentre(x, y)
            }
            (None, Some(t)) => {
                let (x, y) = parse_range("--swirl-range", t)?;
                crate::map::RowAxis::Swirl(x, y)
            }
            _ => return Err(UserError::new("--case needs --r-range A:B (r/L) or --swirl-range A:B (m/s)")),
        };
        let axis = match (&a.frequency_range, &a.nd_range) {
            (Some(f), None) => {
                let (c, d) = parse_range("--frequency-range", f)?;
                DimAxis::Frequency(c, d)
            }
            (None, Some(t)) => {
                let max = crate::case::MAX_ND;
                let bad = || {
                    UserError::new(format!(
                        "--nd-range = '{t}' is out of range: expected A:B with integers -{max} <= A < B <= {max}"
                    ))
                };
                let (x, y) = t.rsplit_once(':').ok_or_else(bad)?;
                let (x, y): (i32, i32) = (x.trim().parse().map_err(|_| bad())?, y.trim().parse().map_err(|_| bad())?);
                if x >= y || i64::from(y) > max || i64::from(x) < -max {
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
        let map = DimMap::of_case(&case, rows, axis, a.nd, n)?;
        check_size(map.row_count(), map.size_bound(), a.force, &a.out)?;
        // The map's numbers are the case's: its warnings are said with them
        // (once the arguments are known good: a refusal stays one line).
        for w in case.warnings() {
            eprintln!("warning: {w}");
        }
        return stream_atomic(&a.out, out, |file| map.write_csv(file, progress));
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
        (Some(o), None) => Frequency::Omega(seal_analytic::check_omega(o).map_err(flag_err)?),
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
            .map_err(flag_err)?;
    let gamma = seal_analytic::check_gamma(a.gamma).map_err(flag_err)?;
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
    let map = StabilityMap { model, frequency, h_prime, gamma, eh, st, n };
    check_size(n as f64 * n as f64, map.size_bound(), a.force, &a.out)?;
    // The heat map is drawn before the CSV is written, so that its error
    // leaves no CSV behind.
    let svg = match &a.svg {
        Some(path) => Some((path, heat_map(&map.heat_map()?)?)),
        None => None,
    };
    stream_atomic(&a.out, out, |file| map.write_csv(file, progress))?;
    if let Some((path, svg)) = svg {
        write_atomic(path, svg.as_bytes())?;
    }
    Ok(())
}
