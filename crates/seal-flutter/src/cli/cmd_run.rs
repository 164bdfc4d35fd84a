//! `seal-flutter run`: its arguments and its rendering (report, JSON, CSV, charts, sweep, uncertainty).

use crate::error::UserError;
use crate::output::{check_outputs, emit, write_atomic};
use crate::run;
use clap::{Args, ValueEnum};
use seal_linear::Barotropy;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// `run`.
#[derive(Debug, Args, Default)]
pub(crate) struct RunArgs {
    /// Case file (TOML, or JSON by extension; - reads TOML from standard input); the embedded default when omitted.
    pub(crate) case: Option<PathBuf>,
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    pub(crate) json: bool,
    /// Print the per-ND table as CSV.
    #[arg(long)]
    pub(crate) csv: bool,
    /// With a `[sweep]` section: write W against speed per ND as SVG.
    #[arg(long = "sweep-svg", value_name = "FILE.svg")]
    pub(crate) sweep_svg: Option<PathBuf>,
    /// With a `[sweep]` section: write the Campbell chart (frequency per ND against speed, points coloured by W) as SVG.
    #[arg(long = "campbell-svg", value_name = "FILE.svg")]
    pub(crate) campbell_svg: Option<PathBuf>,
    /// With --samples: write the one-at-a-time sensitivity (tornado) of the least stable mode's W as SVG.
    #[arg(long = "tornado-svg", value_name = "FILE.svg", requires = "samples")]
    pub(crate) tornado_svg: Option<PathBuf>,
    /// Monte Carlo over the case's `[uncertainty]` section with N samples (adds percentiles, P(unstable) and a sensitivity table).
    #[arg(long, value_name = "N")]
    pub(crate) samples: Option<usize>,
    /// The seed of the Monte Carlo (an integer; the same seed gives the same bytes).
    #[arg(long, value_name = "S", default_value_t = 0, requires = "samples")]
    pub(crate) seed: u64,
    /// Also write an SVG chart of every mode against its ND, with the frequency on a second axis.
    #[arg(long, value_name = "FILE.svg")]
    pub(crate) svg: Option<PathBuf>,
    /// Write the design-review report: one self-contained HTML page (verdict, inputs, steady state, modes, figures, provenance).
    #[arg(long, value_name = "FILE.html")]
    pub(crate) report: Option<PathBuf>,
    /// What the chart plots: the work per cycle W (J) or the damping ratio (needs modal_inertia or modal_mass).
    #[arg(long = "svg-quantity", value_enum, default_value_t = SvgQuantity::Work, requires = "svg")]
    pub(crate) svg_quantity: SvgQuantity,
}

/// The quantity of `run --svg`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub(crate) enum SvgQuantity {
    /// Work per cycle W, J.
    #[default]
    Work,
    /// Aerodynamic damping ratio ζ = −W/(4πE).
    Damping,
}

pub(super) fn cmd_run(a: &RunArgs, out: &mut dyn Write) -> Result<(), UserError> {
    // The raw case file (for its [sweep] and [uncertainty] sections), read
    // once and validated into the case; standard input has only the case.
    let (raw, source, case_text) = crate::case::CaseFile::read(a.case.as_deref())?;
    let case = raw.validate(&source)?;
    // Standard input has only the case: no [sweep] or [uncertainty] is run from it.
    let file = (source != "-").then(|| (raw, source.clone()));
    // Every output is checked before any work: distinct files, none the case itself.
    let outputs: Vec<(&str, &std::path::Path)> = [
        ("--svg", &a.svg),
        ("--sweep-svg", &a.sweep_svg),
        ("--campbell-svg", &a.campbell_svg),
        ("--tornado-svg", &a.tornado_svg),
        ("--report", &a.report),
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
            case.source()
        )));
    }
    for w in case.warnings() {
        eprintln!("warning: {w}");
    }
    // JSON and CSV alone are streamed in blocks of modes (memory flat in
    // the number of modes); the charts and the report need every row.
    let streamed = (a.json || a.csv) && a.svg.is_none() && a.report.is_none() && a.tornado_svg.is_none();
    // The critical swirl is part of every report and JSON document (the CSV
    // table has one row per mode and no room for a list).
    let main = if streamed { None } else { Some(run::evaluate_with(&case, case.barotropy(), !a.csv)?) };
    let rows = || main.as_ref().ok_or_else(|| UserError::new("internal: the run was streamed"));
    // Everything is computed before the first file is written, so that an
    // error (an invalid [sweep] line, a failed sample) leaves no output:
    // the [sweep] operating line and the Monte Carlo, in one library call.
    if (a.sweep_svg.is_some() || a.campbell_svg.is_some()) && file.as_ref().is_none_or(|(f, _)| f.sweep.is_none()) {
        return Err(UserError::new("--sweep-svg and --campbell-svg need a case with a [sweep] section"));
    }
    let bar = a.samples.filter(|_| std::io::stderr().is_terminal()).map(|n| indicatif::ProgressBar::new(n as u64));
    let request = crate::study::Request { samples: a.samples, seed: a.seed, samples_name: "--samples" };
    let studied = crate::study::beside(file.as_ref().map(|(f, s)| (f, s.as_str())), &request, &|done| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let (sweep, uncertainty) = (&studied.sweep, &studied.uncertainty);
    // The figures, each with the file it goes to.
    let mut figures: Vec<(&std::path::Path, String)> = Vec::new();
    if let Some(path) = &a.svg {
        let chart = run::mode_chart(&case, rows()?, a.svg_quantity == SvgQuantity::Damping)?;
        figures.push((path, crate::plot::mode_chart(&chart)?));
    }
    if let Some(sw) = &sweep
        && (a.sweep_svg.is_some() || a.campbell_svg.is_some())
    {
        let (sweep_svg, campbell_svg) = crate::report::sweep_figures(&case, sw)?;
        figures.extend(a.sweep_svg.as_deref().map(|p| (p, sweep_svg)));
        figures.extend(a.campbell_svg.as_deref().map(|p| (p, campbell_svg)));
    }
    if let (Some(path), Some(u)) = (&a.tornado_svg, &uncertainty) {
        figures.push((path, crate::report::tornado_figure(&case, rows()?, u)?));
    }
    let beside = studied.decision(&case);
    if streamed {
        // The sweep's figures are the only files a streamed run writes.
        let format =
            if a.json { run::StreamFormat::Json(studied.json_sections()?, beside) } else { run::StreamFormat::Csv };
        run::stream(&case, case.barotropy(), &format, out)?;
        write_figures(&figures)?;
        return sweep.as_ref().map_or(Ok(()), crate::sweep::check_points);
    }
    let main = rows()?;
    let text = if a.json {
        let doc = studied.document(&case, main)?;
        serde_json::to_string_pretty(&doc).map_err(|e| UserError::new(e.to_string()))? + "\n"
    } else if a.csv {
        run::to_csv(main)
    } else {
        let cv = run::evaluate(&case, Barotropy::Isentropic)?;
        run::to_text_beside(&case, main, &cv, &beside)
            + &sweep.as_ref().map(crate::sweep::to_text).unwrap_or_default()
            + &uncertainty.as_ref().map(crate::uncertainty::to_text).unwrap_or_default()
    };
    if let Some(path) = &a.report {
        let html = crate::report::run_report(&crate::report::ReportInput {
            case: &case,
            case_text: &case_text,
            run: main,
            sweep: sweep.as_ref(),
            uncertainty: uncertainty.as_ref(),
        })?;
        figures.push((path, html));
    }
    write_figures(&figures)?;
    emit(out, &text)?;
    // Every row is printed; a failed operating point still fails the run.
    sweep.as_ref().map_or(Ok(()), crate::sweep::check_points)
}

/// Writes every figure (and the report) to its file, each atomically.
fn write_figures(figures: &[(&std::path::Path, String)]) -> Result<(), UserError> {
    figures.iter().try_for_each(|(path, text)| write_atomic(path, text.as_bytes()))
}
