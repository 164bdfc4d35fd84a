//! The closed form at every point of NumPy inputs (`seal_flutter.point`):
//! the general path over broadcast views read in place through their
//! strides, batches that share (Ω, h′, γ), and the outer-grid fast path
//! into the caller's `out=` arrays; and W̃ on an (ẽh′, St) grid
//! (`seal_flutter.map`).

use numpy::{
    IntoPyArray, Ix1, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use seal_analytic::swirl::Evaluator;
use seal_analytic::{AnalyticError, Model, Params};

use crate::{PARALLEL_MIN, analytic_err, check_swirl_mach, empty, model_of, param_err, py_message, slice};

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
pub(crate) fn point<'py>(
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
pub(crate) fn point_outer_into(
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

/// W̃ of `model` on the grid ẽh′ (rows, linear) × St (columns, log):
/// an (n_eh, n_st) array.
#[pyfunction]
#[pyo3(signature = (eh_range, st_range, n_eh, n_st, h_prime, gamma, model, omega, k))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn map<'py>(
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
