//! `seal-flutter run`: its arguments and its rendering (report, JSON, CSV, charts, sweep, uncertainty).

use super::*;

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
    /// With a `[sweep]` section: write W against speed per ND as SVG.
    #[arg(long = "sweep-svg", value_name = "FILE.svg")]
    pub sweep_svg: Option<PathBuf>,
    /// With a `[sweep]` section: write the Campbell chart (frequency per ND against speed, points coloured by W) as SVG.
    #[arg(long = "campbell-svg", value_name = "FILE.svg")]
    pub campbell_svg: Option<PathBuf>,
    /// With --samples: write the one-at-a-time sensitivity (tornado) of the least stable mode's W as SVG.
    #[arg(long = "tornado-svg", value_name = "FILE.svg", requires = "samples")]
    pub tornado_svg: Option<PathBuf>,
    /// Monte Carlo over the case's `[uncertainty]` section with N samples (adds percentiles, P(unstable) and a sensitivity table).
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

pub(super) fn cmd_run(a: &RunArgs, out: &mut dyn Write) -> Result<(), UserError> {
    // The raw case file (for its [sweep] and [uncertainty] sections), read
    // once and validated into the case; standard input has only the case.
    let file = match a.case.as_deref() {
        Some(p) if p.as_os_str() == "-" => None,
        other => Some(crate::case::CaseFile::load(other)?),
    };
    let case = match &file {
        Some((f, source)) => f.validate(source)?,
        None => Case::from_stdin()?,
    };
    // Every output is checked before any work: distinct files, none the case itself.
    let outputs: Vec<(&str, &std::path::Path)> = [
        ("--svg", &a.svg),
        ("--sweep-svg", &a.sweep_svg),
        ("--campbell-svg", &a.campbell_svg),
        ("--tornado-svg", &a.tornado_svg),
    ]
    .into_iter()
    .filter_map(|(flag, p)| Some((flag, p.as_deref()?)))
    .collect();
    let inputs: Vec<(&str, &std::path::Path)> = a.case.iter().map(|c| ("case file", c.as_path())).collect();
    check_outputs(&outputs, &inputs)?;
    // CSV is one table of the nominal modes: refuse what it cannot carry
    // before any work instead of computing it and throwing it away.
    if a.csv && a.samples.is_some() {
        return Err(UserError::new(
            "--csv carries the per-mode table only, not the Monte Carlo of --samples: use --json (or drop --samples)",
        ));
    }
    if a.csv && file.as_ref().is_some_and(|(f, _)| f.sweep.is_some()) {
        return Err(UserError::new(format!(
            "--csv carries the per-mode table only, but {} has a [sweep] operating line: use --json for both, or the text report",
            case.source
        )));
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
    let sweep = match &file {
        Some((file, source)) => match &file.sweep {
            Some(sec) => Some(crate::sweep::evaluate(file, sec, source)?),
            None => None,
        },
        None => None,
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
                title: format!("{}: work per cycle along the operating line (> 0 unstable)", file_name(&case.source)),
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
                title: format!("{}: Campbell chart with the work per cycle", file_name(&case.source)),
                speed_label: label,
                lines: by_nd.iter().map(|(nd, v)| (format!("ND {nd}"), v.clone())).collect(),
            };
            write_atomic(path, crate::plot::campbell_chart(&chart)?.as_bytes())?;
        }
    }
    let uncertainty = match a.samples {
        None => None,
        Some(n) => {
            let Some((file, source)) = &file else {
                return Err(UserError::new("--samples needs a case file, not standard input"));
            };
            let section = file.uncertainty.clone().ok_or_else(|| {
                UserError::new(format!(
                    "{source}: --samples needs an [uncertainty] section (see the README, Screening an engine)"
                ))
            })?;
            let bar = std::io::stderr().is_terminal().then(|| indicatif::ProgressBar::new(n as u64));
            let u = crate::uncertainty::monte_carlo(file, &section, source, n, a.seed, &|done| {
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
                        "{}: sensitivity of W, ND {} at {} Hz (one input at a time)",
                        file_name(source),
                        u.sensitivity_mode.0,
                        show(u.sensitivity_mode.1)
                    ),
                    value_label: "W (J per cycle, > 0 unstable)".into(),
                    nominal: worst.map_or(0.0, |m| m.work_per_cycle),
                    bars: u.sensitivity.iter().filter_map(|b| Some((b.input.clone(), b.w_low?, b.w_high?))).collect(),
                    inputs: u
                        .sensitivity
                        .iter()
                        .filter(|b| b.w_low.is_some() && b.w_high.is_some())
                        .map(|b| (b.low, b.high))
                        .collect(),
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
    emit(out, &text)?;
    // Every row is printed; a failed operating point still fails the run.
    sweep.as_ref().map_or(Ok(()), crate::sweep::check_points)
}

/// A case's name for a chart title: its file name, not the whole path.
fn file_name(source: &str) -> String {
    std::path::Path::new(source).file_name().map_or_else(|| source.to_owned(), |n| n.to_string_lossy().into_owned())
}
