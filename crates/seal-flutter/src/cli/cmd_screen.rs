//! `seal-flutter screen`: its arguments and its rendering.

use crate::cli::Outcome;
use crate::error::UserError;
use crate::output::{check_outputs, emit, write_atomic};
use clap::Args;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// `screen`.
#[derive(Debug, Args)]
pub(crate) struct ScreenArgs {
    /// Case files, or folders of case files (*.toml, *.json).
    #[arg(required = true)]
    pub(crate) paths: Vec<PathBuf>,
    /// Print one JSON array, one object per seal.
    #[arg(long, conflicts_with = "csv")]
    pub(crate) json: bool,
    /// Print the rows as CSV.
    #[arg(long)]
    pub(crate) csv: bool,
    /// Exit with code 1 when any seal's decision is unstable (net of its structural_damping when the case gives it for every mode, as the verdict column says).
    #[arg(long = "fail-on-unstable")]
    pub(crate) fail_on_unstable: bool,
    /// Write the design-review report: one HTML page with every seal sorted by margin and a section per seal.
    #[arg(long, value_name = "FILE.html")]
    pub(crate) report: Option<PathBuf>,
}

pub(super) fn cmd_screen(a: &ScreenArgs, out: &mut dyn Write) -> Result<Outcome, UserError> {
    let files = crate::screen::collect(&a.paths)?;
    if let Some(path) = &a.report {
        let inputs: Vec<(&str, &std::path::Path)> = files.iter().map(|f| ("case file", f.as_path())).collect();
        check_outputs(&[("--report", path.as_path())], &inputs)?;
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(files.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} seals {elapsed_precise}") {
            b.set_style(style);
        }
        b
    });
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    // With --report every case is kept (read and solved once) for its section.
    let (rows, details): (Vec<_>, Vec<_>) = if a.report.is_some() {
        crate::screen::screen_detailed(&files, &tick).into_iter().unzip()
    } else {
        (crate::screen::screen(&files, &tick), Vec::new())
    };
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
    if let Some(path) = &a.report {
        let seals: Vec<crate::report::ScreenedSeal> = rows
            .iter()
            .cloned()
            .zip(details)
            .map(|(row, detail)| crate::report::ScreenedSeal { row, detail })
            .collect();
        write_atomic(path, crate::report::screen_report(&seals)?.as_bytes())?;
    }
    emit(out, &text)?;
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    if failed > 0 {
        return Err(UserError::new(format!("{failed} of {} cases failed (see their rows)", rows.len())));
    }
    // The decision of every row (net of the structure's damping where the
    // case gives it), as every form of the output tells it.
    let unstable = rows.iter().any(|r| r.verdict == Some("unstable"));
    Ok(if a.fail_on_unstable && unstable { Outcome::Unstable } else { Outcome::Done })
}
