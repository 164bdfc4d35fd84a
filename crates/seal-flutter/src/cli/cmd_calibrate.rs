//! `seal-flutter calibrate`: its arguments and its rendering.

use crate::calibrate::{FitKind, Request, calibrate, to_text};
use crate::case::CaseFile;
use crate::error::UserError;
use crate::output::{check_outputs, emit, write_atomic};
use clap::{Args, ValueEnum};
use seal_flow::discharge::CarryOver;
use std::io::Write;
use std::path::PathBuf;

/// What `--fit` fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum FitArg {
    /// Per-fin effective gaps (per clearance set).
    Gaps,
    /// A constant C_d per fin (needs [geometry] clearances).
    Cd,
    /// One scale on the Laby3 C_d (needs [geometry] clearances).
    Laby3Scale,
    /// C_d and the carry-over factor mu per fin apart: reported unidentifiable.
    CdMu,
}

/// What `--carry-over` sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum CarryArg {
    /// Vermes' carry-over on fins 2..N.
    Vermes,
    /// None.
    None,
}

/// `calibrate`.
#[derive(Debug, Args)]
pub(crate) struct CalibrateArgs {
    /// Case file (TOML or JSON) of the seal the data were taken on.
    pub(crate) case: PathBuf,
    /// Measured points, CSV with a header: p0, t0, pe (Pa, K, Pa), m_dot (kg/s), p1 ... p<N-1> (Pa); optionally set, c1 ... c<N> (m), speed (rad/s), sd_m_dot, sd_p1 ... (docs/theory.md section 16).
    #[arg(long, value_name = "POINTS.csv")]
    pub(crate) data: PathBuf,
    /// Write the calibrated case file here.
    #[arg(long, value_name = "CALIBRATED.toml")]
    pub(crate) out: Option<PathBuf>,
    /// What to fit; by default the case's own form: effective gaps, or its [discharge] model (constant: C_d per fin; laby3: a scale).
    #[arg(long, value_enum)]
    pub(crate) fit: Option<FitArg>,
    /// Carry-over for the drawing's fits; by default the case's.
    #[arg(long = "carry-over", value_enum)]
    pub(crate) carry_over: Option<CarryArg>,
    /// Write the calibration page (the fit, every measurement against the model, the pressure lines, the verdict before and after) as HTML.
    #[arg(long, value_name = "FILE.html")]
    pub(crate) report: Option<PathBuf>,
    /// Also draw this many samples of the fitted parameters from their covariance (correlated normals in their logarithms) and give P(flutter) of the calibrated case.
    #[arg(long)]
    pub(crate) samples: Option<usize>,
    /// The seed of --samples (the same seed gives the same numbers).
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Print one JSON document.
    #[arg(long)]
    pub(crate) json: bool,
}

pub(super) fn cmd_calibrate(a: &CalibrateArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let outputs: Vec<(&str, &std::path::Path)> = [("--out", &a.out), ("--report", &a.report)]
        .into_iter()
        .filter_map(|(flag, p)| p.as_deref().map(|p| (flag, p)))
        .collect();
    check_outputs(&outputs, &[("case file", a.case.as_path()), ("--data", a.data.as_path())])?;
    let (file, source) = CaseFile::load(Some(&a.case))?;
    let data_name = a.data.display().to_string();
    let data = std::fs::read_to_string(&a.data)
        .map_err(|e| UserError::new(format!("--data '{data_name}' cannot be read: {e}")))?;
    let request = Request {
        fit: a.fit.map(|f| match f {
            FitArg::Gaps => FitKind::Gaps,
            FitArg::Cd => FitKind::Cd,
            FitArg::Laby3Scale => FitKind::Laby3Scale,
            FitArg::CdMu => FitKind::CdMu,
        }),
        carry_over: a.carry_over.map(|c| match c {
            CarryArg::Vermes => CarryOver::Vermes,
            CarryArg::None => CarryOver::None,
        }),
    };
    let mut c = calibrate(&file, &source, &data, &data_name, &request)?;
    if let Some(n) = a.samples {
        c.flutter = Some(crate::calibrate::sample(&c, &file, &source, n, a.seed)?);
    }
    for w in &c.warnings {
        eprintln!("warning: {w}");
    }
    // Every output is made before the first is written.
    let page = a.report.as_ref().map(|_| crate::report::calibration_report(&c)).transpose()?;
    if let Some(path) = &a.out {
        write_atomic(path, c.calibrated_text.as_bytes())?;
    }
    if let (Some(path), Some(page)) = (&a.report, &page) {
        write_atomic(path, page.as_bytes())?;
    }
    let text = if a.json { crate::documents::to_pretty(&c)? } else { to_text(&c) };
    emit(out, &text)
}
