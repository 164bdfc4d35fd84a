//! # seal_flutter._core: the compiled half of the Python package
//!
//! The kernels behind `seal_flutter` (see `python/seal_flutter/__init__.py`,
//! which broadcasts, checks dtypes and documents every argument with its
//! units). Each function here takes contiguous 1-D `float64` arrays or
//! scalars, releases the GIL for the numerical work, runs large inputs in
//! parallel (rayon), and raises `ValueError` with the same one-line message
//! as the `seal-flutter` command line.
//!
//! (Longer than 400 lines on purpose: one `#[pyfunction]` per Python
//! function, each a thin wrapper of one library call, kept together so that
//! the compiled API reads in one place next to its module registration.)

use numpy::ndarray::Dimension;
use numpy::{
    IntoPyArray, Ix1, PyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use seal_analytic::swirl::Evaluator;
use seal_analytic::{AnalyticError, Model, Params};
use seal_flow::ParamError;
use seal_flutter::error::param_message;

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

/// One point: (p_hat_c, p_hat_s or NaN for the printed Eq. 29, w_tilde), or
/// the message of its first invalid input.
#[inline]
fn point_one(ev: &mut Evaluator, o: f64, st: f64, eh: f64, h: f64, g: f64, m: f64) -> Result<(f64, f64, f64), String> {
    let p = Params::new(o, st, eh, h, g).map_err(|e| py_message(&e))?;
    let m = check_swirl_mach(m)?;
    // The closed form without the auxiliaries of a Point, which Python does
    // not return; those of Eqs. 30–31 are kept while (Ω_f, h′, γ) repeats.
    let (p_hat_c, p_hat_s, w) = ev.pressures(&p, m).map_err(|e| py_message(&e))?;
    Ok((p_hat_c, p_hat_s.unwrap_or(f64::NAN), w))
}

/// Points of a row the general path reads and evaluates together.
const BATCH: usize = 64;

/// Evaluates the first `b` points of a batch (`x`: Ω, St, ẽh′, h′, γ, M_s;
/// `along[q]`: input q varies along the row, else `x[q]` holds one value)
/// at once into `out` when they share (Ω, h′, γ), have no swirl and are all
/// valid (`Evaluator::pressures_shared`, bit for bit [`point_one`]); false,
/// with `out` unspecified, when they do not or an output overflows.
#[inline]
fn shared_batch(ev: &mut Evaluator, x: &[[f64; BATCH]; 6], along: &[bool; 6], b: usize, out: [&mut [f64]; 3]) -> bool {
    let same = |q: usize| !along[q] || x[q][..b].iter().all(|v| v.to_bits() == x[q][0].to_bits());
    let (o, h, g, m) = (x[0][0], x[3][0], x[4][0], x[5][0]);
    if !(m == 0.0 && same(0) && same(3) && same(4) && same(5)) || Params::new(o, 1.0, 0.0, h, g).is_err() {
        return false;
    }
    // σ = 1/St (which checks St), once when St is the row's.
    let mut sigma = [0.0f64; BATCH];
    let nst = if along[1] { b } else { 1 };
    if seal_analytic::sigmas_of_st(&x[1][..nst], &mut sigma).is_err() {
        return false;
    }
    if !along[1] {
        let s0 = sigma[0];
        sigma[..b].fill(s0);
    }
    let eh = &x[2][..b];
    (if along[2] { eh.iter().all(|e| e.is_finite()) } else { eh[0].is_finite() })
        && ev.pressures_shared(o, h, g, &sigma[..b], eh, out).is_ok()
}

/// One broadcast input read in place: its first element and its strides in
/// elements (zero along the axes it is broadcast over), as NumPy's
/// `broadcast_arrays` gives it, so the general path copies nothing.
#[derive(Clone, Copy)]
struct Strided {
    ptr: *const f64,
    strides: [isize; MAX_DIMS],
}

// The arrays are borrowed read-only (PyReadonlyArray) for the whole call,
// and only read: the raw pointers may be shared across the rayon workers.
unsafe impl Send for Strided {}
unsafe impl Sync for Strided {}

/// The most axes the general path takes (NumPy's own limit is 64).
const MAX_DIMS: usize = 32;

impl Strided {
    fn new(a: &PyReadonlyArrayDyn<'_, f64>, name: &str, shape: &[usize]) -> PyResult<Self> {
        let v = a.as_array();
        if v.shape() != shape {
            return Err(PyValueError::new_err(format!("{name}: expected the broadcast shape {shape:?}")));
        }
        let mut strides = [0isize; MAX_DIMS];
        strides[..shape.len()].copy_from_slice(v.strides());
        Ok(Self { ptr: v.as_ptr(), strides })
    }

    /// The element at `offset` elements from the first.
    ///
    /// # Safety
    /// `offset` must be that of an element of the array: Σ index · stride
    /// over a valid multi-index.
    #[inline(always)]
    unsafe fn at(&self, offset: isize) -> f64 {
        unsafe { *self.ptr.offset(offset) }
    }
}

/// The closed form of `model` at every element of the broadcast inputs
/// (NumPy views of one shape, read in place through their strides, in C
/// order): (p_hat_c, p_hat_s, w_tilde), flat.
#[pyfunction]
#[pyo3(signature = (omega, st, eh, h_prime, gamma, swirl_mach, model))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn point<'py>(
    py: Python<'py>,
    omega: PyReadonlyArrayDyn<'py, f64>,
    st: PyReadonlyArrayDyn<'py, f64>,
    eh: PyReadonlyArrayDyn<'py, f64>,
    h_prime: PyReadonlyArrayDyn<'py, f64>,
    gamma: PyReadonlyArrayDyn<'py, f64>,
    swirl_mach: PyReadonlyArrayDyn<'py, f64>,
    model: &str,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let model = model_of(model)?;
    let shape: Vec<usize> = omega.shape().to_vec();
    if shape.len() > MAX_DIMS {
        return Err(PyValueError::new_err(format!("point: at most {MAX_DIMS} dimensions")));
    }
    let names = ["omega", "st", "eh", "h_prime", "gamma", "swirl_mach"];
    let arrays = [&omega, &st, &eh, &h_prime, &gamma, &swirl_mach];
    let mut views = Vec::with_capacity(6);
    for (a, name) in arrays.iter().zip(names) {
        views.push(Strided::new(a, name, &shape)?);
    }
    let views: [Strided; 6] = views.try_into().map_err(|_| PyValueError::new_err("point: six inputs"))?;
    let n: usize = shape.iter().product();
    // Rows of the last axis: each is read with fixed strides.
    let d = shape.len();
    let inner = if d == 0 { 1 } else { shape[d - 1] };
    // The outputs are numpy arrays written in place: no zeroing, no copy.
    let new = || empty::<Ix1>(py, n);
    let (pc_a, ps_a, w_a) = (new()?, new()?, new()?);
    if n == 0 {
        return Ok((pc_a, ps_a, w_a));
    }
    // SAFETY: the three arrays were just created above, C-contiguous,
    // distinct and not shared; `run` writes every element of each before
    // they are returned, and on an error they are dropped unread.
    let (pc, ps, w) = unsafe { (pc_a.as_slice_mut()?, ps_a.as_slice_mut()?, w_a.as_slice_mut()?) };
    let result: Result<(), String> = py.detach(|| {
        // Rows `rows` (of `inner` elements each) into the output chunks.
        let run = |rows: std::ops::Range<usize>, pc: &mut [f64], ps: &mut [f64], w: &mut [f64]| {
            let mut ev = Evaluator::new(model);
            let mut x = [[0.0f64; BATCH]; 6];
            for (r_local, r) in rows.enumerate() {
                // The offset of the row's first element in every input.
                let mut base = [0isize; 6];
                let mut rest = r;
                for ax in (0..d.saturating_sub(1)).rev() {
                    let i = (rest % shape[ax]) as isize;
                    rest /= shape[ax];
                    for (b, v) in base.iter_mut().zip(&views) {
                        *b += i * v.strides[ax];
                    }
                }
                let last = if d == 0 { [0isize; 6] } else { views.map(|v| v.strides[d - 1]) };
                // The row in batches: each read into `x`, then evaluated at
                // once when it shares (Ω, h′, γ) without swirl and every input
                // is valid, else point by point (which names a bad element).
                // An input broadcast along the row (stride 0) is read once.
                let along: [bool; 6] = std::array::from_fn(|q| last[q] != 0);
                for (q, xq) in x.iter_mut().enumerate() {
                    if !along[q] {
                        // SAFETY: the row's first element is an element.
                        xq.fill(unsafe { views[q].at(base[q]) });
                    }
                }
                for j0 in (0..inner).step_by(BATCH) {
                    let b = BATCH.min(inner - j0);
                    for (q, xq) in x.iter_mut().enumerate().filter(|(q, _)| along[*q]) {
                        for (i, v) in xq[..b].iter_mut().enumerate() {
                            // SAFETY: row r and column j0 + i < inner index an
                            // element of the broadcast shape, which every view has.
                            *v = unsafe { views[q].at(base[q] + (j0 + i) as isize * last[q]) };
                        }
                    }
                    let k = r_local * inner + j0;
                    let (pc, ps, w) = (&mut pc[k..k + b], &mut ps[k..k + b], &mut w[k..k + b]);
                    if !shared_batch(&mut ev, &x, &along, b, [&mut *pc, &mut *ps, &mut *w]) {
                        for i in 0..b {
                            let (a, s, c) = point_one(&mut ev, x[0][i], x[1][i], x[2][i], x[3][i], x[4][i], x[5][i])
                                .map_err(|e| format!("element {}: {e}", r * inner + j0 + i))?;
                            pc[i] = a;
                            ps[i] = s;
                            w[i] = c;
                        }
                    }
                }
            }
            Ok::<(), String>(())
        };
        let rows = n / inner;
        if n < PARALLEL_MIN {
            run(0..rows, pc, ps, w)?;
        } else {
            let rows_per = rows.div_ceil(rayon::current_num_threads() * 8).max(1024usize.div_ceil(inner));
            let chunk = rows_per * inner;
            pc.par_chunks_mut(chunk)
                .zip(ps.par_chunks_mut(chunk))
                .zip(w.par_chunks_mut(chunk))
                .enumerate()
                .try_for_each(|(c, ((a, b), e))| run(c * rows_per..c * rows_per + a.len() / inner, a, b, e))?;
        }
        Ok(())
    });
    result.map_err(PyValueError::new_err)?;
    Ok((pc_a, ps_a, w_a))
}

/// The fixed scalars of an outer grid: (Ω, h′, γ, M_s).
type Scalars = (f64, f64, f64, f64);

/// The inputs of the outer-grid fast path, validated.
struct Outer<'a> {
    st: &'a [f64],
    eh: &'a [f64],
    sigma: Vec<f64>,
    st_rows: bool,
    omega: f64,
    h_prime: f64,
    gamma: f64,
    swirl_mach: f64,
    model: Model,
}

impl<'a> Outer<'a> {
    /// The grid's two axes and its fixed scalars (Ω, h′, γ, M_s).
    fn new(rows: &'a [f64], cols: &'a [f64], st_rows: bool, scalars: Scalars, model: &str) -> PyResult<Self> {
        let (omega, h_prime, gamma, swirl_mach) = scalars;
        let model = model_of(model)?;
        let (st, eh) = if st_rows { (rows, cols) } else { (cols, rows) };
        // The scalars and every St and ẽh′, validated as the per-point path does.
        Params::new(omega, 1.0, 0.0, h_prime, gamma).map_err(analytic_err)?;
        check_swirl_mach(swirl_mach).map_err(PyValueError::new_err)?;
        let sigma: Vec<f64> =
            st.iter().map(|&x| seal_analytic::sigma_of_st(x)).collect::<Result<_, _>>().map_err(analytic_err)?;
        for &e in eh {
            seal_flow::param::check::finite("eh", e).map_err(|p| param_err(&p))?;
        }
        Ok(Self { st, eh, sigma, st_rows, omega, h_prime, gamma, swirl_mach, model })
    }

    /// (rows, columns) of the grid.
    fn shape(&self) -> (usize, usize) {
        if self.st_rows { (self.st.len(), self.eh.len()) } else { (self.eh.len(), self.st.len()) }
    }

    /// Writes p̂_c, p̂_s and W̃ into the row-major outputs. The closed forms
    /// are affine in ẽh′ at fixed (Ω, St) (`seal_analytic::kernel`): one
    /// coefficient evaluation per St, two multiply-adds per point.
    fn fill(&self, pc: &mut [f64], ps: &mut [f64], w: &mut [f64]) -> Result<(), String> {
        use seal_analytic::kernel::{Column, affine_swirl};
        let (m, n) = self.shape();
        let (mut cd, mut ca, mut sd, mut sa) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for &s in &self.sigma {
            let (c, p) = affine_swirl(self.model, self.omega, s, self.h_prime, self.gamma, self.swirl_mach);
            let p = p.unwrap_or(Column { cd: f64::NAN, ca: f64::NAN });
            cd.push(c.cd);
            ca.push(c.ca);
            sd.push(p.cd);
            sa.push(p.ca);
        }
        // Finite coefficients and a finite largest |ẽh′ ca| bound every output.
        let emax = self.eh.iter().fold(0.0f64, |a, e| a.max(e.abs()));
        let camax = ca.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if !(cd.iter().all(|x| x.is_finite()) && (emax * camax).is_finite()) {
            return Err(AnalyticError::Overflow { what: "p_hat_c" }.to_string());
        }
        let eh = self.eh;
        let sign = |e: f64| f64::from(u8::from(e > 0.0)) - f64::from(u8::from(e < 0.0));
        // One row: straight loops over slices, which the compiler vectorises;
        // an output not asked for is an empty slice and is skipped.
        let fill = |i: usize, pc: Option<&mut [f64]>, ps: Option<&mut [f64]>, w: Option<&mut [f64]>| {
            if self.st_rows {
                let (a, b, x, y) = (cd[i], ca[i], sd[i], sa[i]);
                if let Some(pc) = pc {
                    pc.iter_mut().zip(eh).for_each(|(p, &e)| *p = a + e * b);
                }
                if let Some(ps) = ps {
                    ps.iter_mut().zip(eh).for_each(|(p, &e)| *p = x + e * y);
                }
                if let Some(w) = w {
                    w.iter_mut().zip(eh).for_each(|(p, &e)| *p = sign(e) * (a + e * b));
                }
            } else {
                let (e, se) = (eh[i], sign(eh[i]));
                if let Some(pc) = pc {
                    pc.iter_mut().zip(cd.iter().zip(&ca)).for_each(|(p, (&c, &k))| *p = c + e * k);
                }
                if let Some(ps) = ps {
                    ps.iter_mut().zip(sd.iter().zip(&sa)).for_each(|(p, (&c, &k))| *p = c + e * k);
                }
                if let Some(w) = w {
                    w.iter_mut().zip(cd.iter().zip(&ca)).for_each(|(p, (&c, &k))| *p = se * (c + e * k));
                }
            }
        };
        let rows: Vec<_> =
            rows_of(pc, m, n).into_iter().zip(rows_of(ps, m, n)).zip(rows_of(w, m, n)).enumerate().collect();
        if m * n < PARALLEL_MIN || n == 0 {
            rows.into_iter().for_each(|(i, ((a, b), c))| fill(i, a, b, c));
        } else {
            rows.into_par_iter().for_each(|(i, ((a, b), c))| fill(i, a, b, c));
        }
        Ok(())
    }
}

/// The `m` rows of `n` values of an output, or `m` Nones for an output not
/// asked for (an empty slice).
fn rows_of(out: &mut [f64], m: usize, n: usize) -> Vec<Option<&mut [f64]>> {
    if out.is_empty() || n == 0 { (0..m).map(|_| None).collect() } else { out.chunks_mut(n).map(Some).collect() }
}

/// The storage of a caller's `out=` array (`None` if it is not contiguous),
/// or an empty slice for an output not asked for.
fn out_slice<'a>(a: &'a mut Option<numpy::PyReadwriteArray2<'_, f64>>) -> Option<&'a mut [f64]> {
    match a {
        Some(a) => a.as_slice_mut().ok(),
        None => Some(&mut []),
    }
}

/// The outer-product fast path of `point`: Ω, h′, γ and M_s fixed, St and
/// ẽh′ on the two axes of a grid (St along the rows when `st_rows`),
/// written into (rows, cols) float64 arrays: the caller's (`out=` of
/// `seal_flutter.point`) or new ones from the Python side. An output given
/// as None is not computed. `scalars` are (Ω, h′, γ, M_s).
#[pyfunction]
#[pyo3(signature = (rows, cols, st_rows, scalars, model, pc, ps, w))]
#[allow(clippy::too_many_arguments)]
fn point_outer_into(
    py: Python<'_>,
    rows: PyReadonlyArray1<'_, f64>,
    cols: PyReadonlyArray1<'_, f64>,
    st_rows: bool,
    scalars: Scalars,
    model: &str,
    mut pc: Option<numpy::PyReadwriteArray2<'_, f64>>,
    mut ps: Option<numpy::PyReadwriteArray2<'_, f64>>,
    mut w: Option<numpy::PyReadwriteArray2<'_, f64>>,
) -> PyResult<()> {
    let o = Outer::new(slice(&rows, "rows")?, slice(&cols, "cols")?, st_rows, scalars, model)?;
    let (m, n) = o.shape();
    let bad = || PyValueError::new_err(format!("out: expected C-contiguous float64 arrays of shape ({m}, {n})"));
    for a in [&pc, &ps, &w].into_iter().flatten() {
        if a.shape() != [m, n] {
            return Err(bad());
        }
    }
    let (pc, ps, w) =
        (out_slice(&mut pc).ok_or_else(bad)?, out_slice(&mut ps).ok_or_else(bad)?, out_slice(&mut w).ok_or_else(bad)?);
    py.detach(|| o.fill(pc, ps, w)).map_err(PyValueError::new_err)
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
fn run(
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
fn report(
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

/// W̃ of `model` on the grid ẽh′ (rows, linear) × St (columns, log):
/// an (n_eh, n_st) array.
#[pyfunction]
#[pyo3(signature = (eh_range, st_range, n_eh, n_st, h_prime, gamma, model, omega, k))]
#[allow(clippy::too_many_arguments)]
fn map<'py>(
    py: Python<'py>,
    eh_range: (f64, f64),
    st_range: (f64, f64),
    n_eh: usize,
    n_st: usize,
    h_prime: f64,
    gamma: f64,
    model: &str,
    omega: Option<f64>,
    k: Option<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let model = model_of(model)?;
    let max_n = seal_flutter::map::MAX_N;
    if !(2..=max_n).contains(&n_eh) || !(2..=max_n).contains(&n_st) || n_eh.saturating_mul(n_st) > 100_000_000 {
        return Err(PyValueError::new_err(format!(
            "n = {n_eh} is out of range: must be an integer from 2 to {max_n}, with n * n at most 1e8 points"
        )));
    }
    let range = |name: &str, r: (f64, f64)| {
        if r.0.is_finite() && r.1.is_finite() && r.0 < r.1 {
            Ok(r)
        } else {
            Err(PyValueError::new_err(format!(
                "{name} = ({}, {}) is not a range: expected (A, B) with finite numbers A < B",
                seal_flow::param::show(r.0),
                seal_flow::param::show(r.1)
            )))
        }
    };
    let eh_range = range("eh_range", eh_range)?;
    let st_range = range("st_range", st_range)?;
    let eh_max = seal_flutter::map::EH_RANGE_MAX;
    if eh_range.0.abs().max(eh_range.1.abs()) > eh_max {
        return Err(PyValueError::new_err(format!(
            "eh_range = ({}, {}) is out of range: both ends must lie within -{eh_max:e}..{eh_max:e}",
            seal_flow::param::show(eh_range.0),
            seal_flow::param::show(eh_range.1)
        )));
    }
    let (st_lo, st_hi) = seal_flutter::map::ST_RANGE;
    if st_range.0 < st_lo || st_range.1 > st_hi {
        return Err(PyValueError::new_err(format!(
            "st_range = ({}, {}) is out of range: St must lie within {st_lo:e}..{st_hi:e} (log-spaced, > 0)",
            seal_flow::param::show(st_range.0),
            seal_flow::param::show(st_range.1)
        )));
    }
    let fixed = match (omega, k) {
        (Some(o), None) => Ok(o),
        (None, Some(k)) => Err(k),
        _ => return Err(PyValueError::new_err("map: give exactly one of omega or k")),
    };
    let out: Result<Vec<f64>, String> = py.detach(|| {
        (0..n_eh * n_st)
            .into_par_iter()
            .map_init(
                || Evaluator::new(model),
                |ev, idx| {
                    let (i, j) = (idx / n_st, idx % n_st);
                    let eh = seal_analytic::grid::linspace(eh_range.0, eh_range.1, n_eh, i);
                    let st = seal_analytic::grid::logspace(st_range.0, st_range.1, n_st, j);
                    let o = fixed.unwrap_or_else(|k| k * st);
                    point_one(ev, o, st, eh, h_prime, gamma, 0.0).map(|r| r.2)
                },
            )
            .collect()
    });
    let v = out.map_err(PyValueError::new_err)?;
    v.into_pyarray(py).reshape([n_eh, n_st])
}

/// Effective gaps from the drawing (docs/theory.md §13): per fin
/// (C_d, μ, κ, H, dH/dc) as five lists, and the warning for fins whose
/// w/c lies outside the range the Laby3 polynomial was fitted on.
#[pyfunction]
#[pyo3(signature = (clearances, tip_widths, pitch, model, cd, carry_over))]
#[allow(clippy::type_complexity)]
fn effective_gaps(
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

/// The compiled kernels of `seal_flutter`.
/// `calibrate --json` of a case (as `run` takes it) against CSV data
/// (`data`, named `data_name`): the JSON document, with the calibrated
/// case file's text as `calibrated_case`.
#[pyfunction]
#[pyo3(signature = (text, name, path, data, data_name, fit, carry_over, samples, seed))]
#[allow(clippy::too_many_arguments)]
fn calibrate(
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

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(flow, m)?)?;
    m.add_function(wrap_pyfunction!(point, m)?)?;
    m.add_function(wrap_pyfunction!(report, m)?)?;
    m.add_function(wrap_pyfunction!(point_outer_into, m)?)?;
    m.add_function(wrap_pyfunction!(critical, m)?)?;
    m.add_function(wrap_pyfunction!(critical_zero_nd, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(map, m)?)?;
    m.add_function(wrap_pyfunction!(effective_gaps, m)?)?;
    m.add_function(wrap_pyfunction!(calibrate, m)?)?;
    Ok(())
}
