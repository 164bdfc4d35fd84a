//! `seal-flutter transient`: its arguments and its rendering.

use crate::case::Case;
use crate::cli::PhysicsFlags;
use crate::error::UserError;
use crate::output::{check_outputs, emit, write_atomic};
use clap::Args;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// `transient`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct TransientArgs {
    /// Case file (any N at any ND; honeycomb cells at ND 0; - reads TOML from standard input); the embedded default when omitted.
    pub(crate) case: Option<PathBuf>,
    /// Nodal diameter (signed integer, |ND| <= 100000; with honeycomb cells: 0).
    #[arg(long)]
    pub(crate) nd: i64,
    /// Rotation amplitude, rad (default: the case's).
    #[arg(value_parser = super::number, long, conflicts_with = "amplitudes")]
    pub(crate) amplitude: Option<f64>,
    /// Several amplitudes, rad, comma-separated (e.g. 1e-4,3e-5,1e-5).
    #[arg(value_parser = super::number, long, value_delimiter = ',')]
    pub(crate) amplitudes: Option<Vec<f64>>,
    /// The physics options (also in the linear W), added to the case's.
    #[command(flatten)]
    pub(crate) physics: PhysicsFlags,
    /// Print one JSON document.
    #[arg(long)]
    pub(crate) json: bool,
    /// Write the cavity p-V loop of the last cycle (largest amplitude) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub(crate) svg: Option<PathBuf>,
}

pub(super) fn cmd_transient(a: &TransientArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let case = match a.case.as_deref() {
        Some(p) if p.as_os_str() == "-" => Case::from_stdin()?,
        other => Case::load(other)?,
    };
    if let Some(path) = &a.svg {
        let inputs: Vec<(&str, &std::path::Path)> = a.case.iter().map(|c| ("case file", c.as_path())).collect();
        check_outputs(&[("--svg", path.as_path())], &inputs)?;
    }
    let (amps, label) = match (&a.amplitudes, a.amplitude) {
        (Some(v), None) => (v.clone(), "--amplitudes"),
        (None, Some(x)) => (vec![x], "--amplitude"),
        _ => (case.modes().first().map(|m| m.mode().amplitude()).into_iter().collect(), "--amplitude"),
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new_spinner();
        if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {msg} periods {pos} {elapsed}") {
            b.set_style(style);
        }
        b
    });
    let progress = |run: usize, cycle: usize| {
        if let Some(b) = &bar {
            b.set_message(format!("amplitude {:e}", amps[run]));
            b.set_position(cycle as u64);
        }
    };
    let study = crate::nonlinear::study(&case, a.nd, &amps, label, a.physics.options(case.options()), &progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    for w in &study.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(path) = &a.svg {
        write_atomic(path, study.loop_chart()?.as_bytes())?;
    }
    let text = if a.json { crate::documents::to_pretty(&study.document())? } else { study.to_text() };
    emit(out, &text)
}
