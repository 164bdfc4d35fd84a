//! # seal_flutter._core: the compiled half of the Python package
//!
//! The kernels behind `seal_flutter` (see `python/seal_flutter/__init__.py`,
//! which broadcasts, checks dtypes and documents every argument with its
//! units). Each function here takes contiguous 1-D `float64` arrays or
//! scalars, releases the GIL for the numerical work, runs large inputs in
//! parallel (rayon), and raises `ValueError` with the same one-line message
//! as the `seal-flutter` command line.
//!
//! The closed form's kernels at NumPy points are in `point.rs`, a case
//! file's studies in `case.rs`; the steady state, the critical St and the
//! map, the shared error conversions and the module registration are here.

use numpy::ndarray::Dimension;
use numpy::{IntoPyArray, PyArray, PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use seal_analytic::{AnalyticError, Model};
use seal_flow::ParamError;
use seal_flutter::error::param_message;

mod case;
mod point;

/// Inputs above this many elements are evaluated in parallel.
const PARALLEL_MIN: usize = 1 << 14;

/// An input out of range, named by its Python argument (`pi_t`, not the
/// command line's `--pi-t`).
fn param_err(p: &ParamError) -> PyErr {
    PyValueError::new_err(param_message(p.name, p))
}

/// The message of a library error, its input named as Python names it.
fn py_message(e: &impl seal_flutter::error::LibraryError) -> String {
    seal_flutter::UserError::from_library(e, str::to_owned).to_string()
}

/// A fresh, uninitialised float64 array from `numpy.empty`, so that a size
/// numpy cannot allocate raises numpy's own `MemoryError` instead of a
/// null-pointer panic.
fn empty<'py, D: Dimension>(py: Python<'py>, shape: impl IntoPyObject<'py>) -> PyResult<Bound<'py, PyArray<f64, D>>> {
    let a = py.import("numpy")?.call_method1("empty", (shape,))?;
    Ok(a.cast_into::<PyArray<f64, D>>()?)
}

/// |M_s| below this is accepted (the command line's policy: |U| < 10 a_c).
const SWIRL_MAX_MACH: f64 = seal_flutter::swirl::SWIRL_MAX_MACH;

#[inline]
fn check_swirl_mach(m: f64) -> Result<f64, String> {
    if m.is_finite() && m.abs() < SWIRL_MAX_MACH {
        Ok(m)
    } else {
        Err(format!(
            "swirl_mach = {} is out of range: |M_s| must stay below {SWIRL_MAX_MACH} (the low-Mach cavity model; above 0.3 it is outside its assumptions)",
            seal_flow::param::show(m)
        ))
    }
}

fn analytic_err(e: AnalyticError) -> PyErr {
    match e {
        AnalyticError::Param(p) => param_err(&p),
        other => PyValueError::new_err(other.to_string()),
    }
}

/// The model of one of the command line's exact names (ho, published, cv,
/// isothermal): `"HO"` is refused there, so it is here.
fn model_of(name: &str) -> PyResult<Model> {
    match name {
        "ho" | "published" | "cv" | "isothermal" => {
            name.parse::<Model>().map_err(|e| PyValueError::new_err(format!("model = '{name}': {e}")))
        }
        _ => Err(PyValueError::new_err(format!(
            "model = '{name}' is unknown: expected one of ho, published, cv, isothermal (lower case)"
        ))),
    }
}

fn slice<'a>(a: &'a PyReadonlyArray1<'_, f64>, name: &str) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| PyValueError::new_err(format!("{name}: expected a contiguous float64 array")))
}

/// The steady state of a two-fin seal for every `pi_t`: (pi_s, pi_c,
/// h_prime, g_inlet, g_exit, inlet_choked, exit_choked).
#[pyfunction]
#[pyo3(signature = (pi_t, gamma, area_ratio))]
#[allow(clippy::type_complexity)]
fn flow<'py>(
    py: Python<'py>,
    pi_t: PyReadonlyArray1<'py, f64>,
    gamma: f64,
    area_ratio: f64,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
)> {
    let pi = slice(&pi_t, "pi_t")?;
    let orifice = seal_flow::Orifice::new(gamma).map_err(|e| PyValueError::new_err(py_message(&e)))?;
    let out: Result<Vec<seal_flow::TwoFinState>, String> = py.detach(|| {
        pi.iter().map(|&x| seal_flow::two_fin(&orifice, x, area_ratio).map_err(|e| py_message(&e))).collect()
    });
    let s = out.map_err(PyValueError::new_err)?;
    let col = |f: fn(&seal_flow::TwoFinState) -> f64| s.iter().map(f).collect::<Vec<f64>>().into_pyarray(py);
    Ok((
        col(|x| x.pi_s),
        col(|x| x.pi_c),
        col(|x| x.h_prime),
        col(|x| x.g_inlet),
        col(|x| x.g_exit),
        s.iter().map(|x| x.inlet_choked).collect::<Vec<bool>>().into_pyarray(py),
        s.iter().map(|x| x.exit_choked).collect::<Vec<bool>>().into_pyarray(py),
    ))
}

/// Every critical St: Ω fixed (`omega`) or Ω = k·St (`k`).
#[pyfunction]
#[pyo3(signature = (eh, h_prime, omega, k, gamma, model))]
fn critical(eh: f64, h_prime: f64, omega: Option<f64>, k: Option<f64>, gamma: f64, model: &str) -> PyResult<Vec<f64>> {
    let model = model_of(model)?;
    let eh_max = seal_flutter::map::EH_RANGE_MAX;
    if !(eh.is_finite() && eh.abs() <= eh_max) {
        return Err(PyValueError::new_err(format!(
            "eh = {} is out of range: must be finite with |e h'| <= {eh_max:e}",
            seal_flow::param::show(eh)
        )));
    }
    match (omega, k) {
        (Some(o), None) => seal_analytic::st_critical_fixed_omega(model, o, eh, h_prime, gamma).map_err(analytic_err),
        (None, Some(k)) => seal_analytic::st_critical_fixed_k(model, k, eh, h_prime, gamma).map_err(analytic_err),
        _ => Err(PyValueError::new_err("critical: give exactly one of omega or k")),
    }
}

/// The ND 0 critical ẽh′ at Ω.
#[pyfunction]
#[pyo3(signature = (omega, h_prime, gamma, model))]
fn critical_zero_nd(omega: f64, h_prime: f64, gamma: f64, model: &str) -> PyResult<f64> {
    seal_analytic::eh_critical_zero_nd(model_of(model)?, omega, h_prime, gamma).map_err(analytic_err)
}

/// The compiled kernels of `seal_flutter`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(flow, m)?)?;
    m.add_function(wrap_pyfunction!(point::point, m)?)?;
    m.add_function(wrap_pyfunction!(case::report, m)?)?;
    m.add_function(wrap_pyfunction!(point::point_outer_into, m)?)?;
    m.add_function(wrap_pyfunction!(critical, m)?)?;
    m.add_function(wrap_pyfunction!(critical_zero_nd, m)?)?;
    m.add_function(wrap_pyfunction!(case::run, m)?)?;
    m.add_function(wrap_pyfunction!(point::map, m)?)?;
    m.add_function(wrap_pyfunction!(case::effective_gaps, m)?)?;
    m.add_function(wrap_pyfunction!(case::calibrate, m)?)?;
    Ok(())
}
