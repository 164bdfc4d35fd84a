//! A case file's studies (`seal_flutter.run`, `report`, `calibrate`) and
//! the drawing's effective gaps (`effective_gaps`): each one library call of
//! the `seal-flutter` crate, with the command line's messages.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::py_message;

/// One case as `run` and `report` take it, evaluated: the case, its text
/// as read, the run with the critical swirl, the `[sweep]` operating line
/// when the case has one and, with `samples`, the Monte Carlo.
struct Evaluated {
    case: seal_flutter::case::Case,
    case_text: String,
    main: seal_flutter::run::RunResult,
    sweep: Option<seal_flutter::sweep::Sweep>,
    uncertainty: Option<seal_flutter::uncertainty::Uncertainty>,
}

fn evaluate_case(
    text: Option<String>,
    name: &str,
    path: Option<&std::path::Path>,
    samples: Option<usize>,
    seed: u64,
) -> Result<Evaluated, seal_flutter::UserError> {
    use seal_flutter::case::CaseFile;
    let (file, source, case_text) = match (text, path) {
        (_, Some(p)) => CaseFile::read(Some(p)),
        (Some(t), None) => CaseFile::parse(&t, name).map(|f| (f, name.to_owned(), t)),
        (None, None) => CaseFile::read(None),
    }?;
    let case = file.validate(&source)?;
    let main = seal_flutter::run::evaluate_with(&case, case.barotropy(), true)?;
    // The sections beside the run: the library's one study call, as `run`'s.
    let request = seal_flutter::study::Request { samples, seed, samples_name: "samples" };
    let seal_flutter::study::Beside { sweep, uncertainty } =
        seal_flutter::study::beside(Some((&file, &source)), &request, &|_| {})?;
    Ok(Evaluated { case, case_text, main, sweep, uncertainty })
}

/// `run --json` of a case given as text (`name` ending in .json for JSON)
/// or, with `path`, read from a file; returns the JSON document as text,
/// with the `[sweep]` operating line when the case has one and, with
/// `samples`, the Monte Carlo of its `[uncertainty]` section (`seed`).
#[pyfunction]
#[pyo3(signature = (text, name, path, samples, seed))]
pub(crate) fn run(
    py: Python<'_>,
    text: Option<String>,
    name: &str,
    path: Option<std::path::PathBuf>,
    samples: Option<usize>,
    seed: u64,
) -> PyResult<String> {
    let name = name.to_owned();
    py.detach(move || {
        let e = evaluate_case(text, &name, path.as_deref(), samples, seed)?;
        let beside = seal_flutter::study::Beside { sweep: e.sweep, uncertainty: e.uncertainty };
        let doc = beside.document(&e.case, &e.main)?;
        serde_json::to_string(&doc).map_err(|e| seal_flutter::UserError::new(e.to_string()))
    })
    .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The design-review report of a case (as `run` takes it) written to `out`
/// (`seal-flutter run CASE --report OUT`): one self-contained HTML page,
/// with the `[sweep]` and, with `samples`, the Monte Carlo figures.
#[pyfunction]
#[pyo3(signature = (text, name, path, out, samples, seed))]
pub(crate) fn report(
    py: Python<'_>,
    text: Option<String>,
    name: &str,
    path: Option<std::path::PathBuf>,
    out: std::path::PathBuf,
    samples: Option<usize>,
    seed: u64,
) -> PyResult<()> {
    let name = name.to_owned();
    py.detach(move || {
        // The output may not be the case file it reports on.
        let inputs: Vec<(&str, &std::path::Path)> = path.iter().map(|p| ("case file", p.as_path())).collect();
        seal_flutter::output::check_outputs(&[("path", out.as_path())], &inputs)?;
        let e = evaluate_case(text, &name, path.as_deref(), samples, seed)?;
        let html = seal_flutter::report::run_report(&seal_flutter::report::ReportInput {
            case: &e.case,
            case_text: &e.case_text,
            run: &e.main,
            sweep: e.sweep.as_ref(),
            uncertainty: e.uncertainty.as_ref(),
        })?;
        seal_flutter::output::write_atomic(&out, html.as_bytes())
    })
    .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// Effective gaps from the drawing (docs/theory.md §13): per fin
/// (C_d, μ, κ, H, dH/dc) as five lists, and the warning for fins whose
/// w/c lies outside the range the Laby3 polynomial was fitted on.
#[pyfunction]
#[pyo3(signature = (clearances, tip_widths, pitch, model, cd, carry_over))]
#[allow(clippy::type_complexity)]
pub(crate) fn effective_gaps(
    clearances: Vec<f64>,
    tip_widths: Vec<f64>,
    pitch: f64,
    model: &str,
    cd: Option<Vec<f64>>,
    carry_over: &str,
) -> PyResult<(Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Option<String>)> {
    use seal_flow::FlowError;
    use seal_flow::discharge::{CarryOver, DischargeModel, from_drawing, laby3_fit_warning};
    let model = DischargeModel::from_name(model, cd).map_err(PyValueError::new_err)?;
    let carry = CarryOver::from_name(carry_over).map_err(PyValueError::new_err)?;
    let fins = from_drawing(&clearances, &tip_widths, pitch, &model, carry).map_err(|e| match e {
        FlowError::Correlation { .. } => PyValueError::new_err(format!(
            "clearances: {e}; check the clearance and tip width, or give model=\"constant\" with a C_d from CFD"
        )),
        e => PyValueError::new_err(py_message(&e)),
    })?;
    let warning = match model {
        DischargeModel::Laby3 | DischargeModel::ScaledLaby3(_) => laby3_fit_warning(&fins),
        DischargeModel::Constant(_) | DischargeModel::Calibrated { .. } => None,
    };
    let col = |f: fn(&seal_flow::discharge::FinDischarge) -> f64| fins.iter().map(f).collect::<Vec<f64>>();
    Ok((
        col(|f| f.cd),
        col(|f| f.mu),
        col(|f| f.kappa),
        col(|f| f.effective_gap),
        col(|f| f.gap_sensitivity()),
        warning,
    ))
}

/// `calibrate --json` of a case (as `run` takes it) against CSV data
/// (`data`, named `data_name`): the JSON document, with the calibrated
/// case file's text as `calibrated_case`.
#[pyfunction]
#[pyo3(signature = (text, name, path, data, data_name, fit, carry_over, samples, seed))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn calibrate(
    py: Python<'_>,
    text: Option<String>,
    name: &str,
    path: Option<std::path::PathBuf>,
    data: String,
    data_name: &str,
    fit: Option<String>,
    carry_over: Option<String>,
    samples: Option<usize>,
    seed: u64,
) -> PyResult<String> {
    use seal_flutter::calibrate::{FitKind, Request};
    let fit = match fit.as_deref() {
        None => None,
        Some("gaps") => Some(FitKind::Gaps),
        Some("cd") => Some(FitKind::Cd),
        Some("laby3-scale") => Some(FitKind::Laby3Scale),
        Some("cd-mu") => Some(FitKind::CdMu),
        Some(other) => {
            return Err(PyValueError::new_err(format!(
                "fit = '{other}' is unknown: expected 'gaps', 'cd', 'laby3-scale' or 'cd-mu'"
            )));
        }
    };
    let carry_over = match carry_over.as_deref() {
        None => None,
        Some("vermes") => Some(seal_flow::discharge::CarryOver::Vermes),
        Some("none") => Some(seal_flow::discharge::CarryOver::None),
        Some(other) => {
            return Err(PyValueError::new_err(format!(
                "carry_over = '{other}' is unknown: expected 'vermes' or 'none'"
            )));
        }
    };
    let (name, data_name) = (name.to_owned(), data_name.to_owned());
    py.detach(move || {
        use seal_flutter::case::CaseFile;
        let (file, source, _) = match (text, path.as_deref()) {
            (_, Some(p)) => CaseFile::read(Some(p)),
            (Some(t), None) => CaseFile::parse(&t, &name).map(|f| (f, name.clone(), t)),
            (None, None) => CaseFile::read(None),
        }?;
        let mut c =
            seal_flutter::calibrate::calibrate(&file, &source, &data, &data_name, &Request { fit, carry_over })?;
        if let Some(n) = samples {
            c.flutter = Some(seal_flutter::calibrate::sample(&c, &file, &source, n, seed)?);
        }
        let json_err = |e: serde_json::Error| seal_flutter::UserError::new(e.to_string());
        let mut doc = serde_json::to_value(&c).map_err(json_err)?;
        doc["calibrated_case"] = serde_json::Value::String(c.calibrated_text.clone());
        serde_json::to_string(&doc).map_err(json_err)
    })
    .map_err(|e: seal_flutter::UserError| PyValueError::new_err(e.to_string()))
}
