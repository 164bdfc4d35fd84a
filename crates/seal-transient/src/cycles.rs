//! The periodic state of the two-fin and the chained N-fin runs, found by
//! shooting (docs/theory.md §7): the state x after one period of classical
//! RK4 with the work per cycle as an extra state is the period map Φ(x),
//! and the periodic orbit solves Φ(x) = x. A few cycles from the steady
//! state give the first guess; Newton's method on Φ(x) − x then takes the
//! Jacobian–vector products (∂Φ/∂x − I)u from one extra period each
//! (a directional difference) and solves each Newton step with GMRES, so
//! that only the few slowly decaying directions of the transient cost
//! anything (inexact Newton–Krylov). The answer is then a property of the
//! equations and the stated step, not of a stopping rule: the run reports
//! the periodicity residual max_i |Φ(x)_i − x_i|/s_i (s_i the state's own
//! scale), the Newton iterations, the periods integrated and the
//! time-integration error of W estimated from one period of the orbit at
//! twice the steps (RK4: W_n − W is about (W_n − W_2n)·16/15).

use crate::{TransientError, TransientResult, TransientSettings};

/// The time grid of a run: steps per period, the step, and where W lives in
/// the state with the factor that turns it into joules per cycle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Schedule {
    pub(crate) steps: usize,
    pub(crate) dt: f64,
    pub(crate) work_index: usize,
    pub(crate) scale: f64,
}

/// The relative W change from one cycle to the next at which the start-up
/// cycles hand over to Newton (the guess needs only to be in the linear
/// regime of the period map).
pub(crate) const WARM_UP_CHANGE: f64 = 1e-3;
/// The fewest start-up cycles.
const WARM_UP_MIN: usize = 3;
/// The most Newton iterations.
const NEWTON_MAX: usize = 12;
/// The most Krylov vectors per Newton step.
const KRYLOV_MAX: usize = 200;
/// A Newton step's GMRES stops once its residual is this far below the
/// Newton residual (inexact Newton: the outer iteration does the rest).
const KRYLOV_RTOL: f64 = 1e-6;

/// A recorder of each step's (t, state).
type Record<'r> = Option<&'r mut dyn FnMut(f64, &[f64])>;

/// One RK4 integrator over a fixed grid, with its scratch vectors.
struct Stepper<R, A> {
    rhs: R,
    after_step: A,
    k: [Vec<f64>; 5],
}

impl<R, A> Stepper<R, A>
where
    R: FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    A: FnMut(&mut [f64]),
{
    /// Integrates `y` over one period of `steps` steps of `dt` from t = 0
    /// (the forcing is periodic: every period starts at phase 0), `record`ing
    /// each step's start when asked.
    fn period(&mut self, y: &mut [f64], steps: usize, dt: f64, mut record: Record<'_>) -> Result<(), TransientError> {
        let n = y.len();
        let [k1, k2, k3, k4, tmp] = &mut self.k;
        for step in 0..steps {
            let t = step as f64 * dt;
            if let Some(r) = record.as_mut() {
                r(t, y);
            }
            (self.rhs)(t, y, k1)?;
            for j in 0..n {
                tmp[j] = y[j] + 0.5 * dt * k1[j];
            }
            (self.rhs)(t + 0.5 * dt, tmp, k2)?;
            for j in 0..n {
                tmp[j] = y[j] + 0.5 * dt * k2[j];
            }
            (self.rhs)(t + 0.5 * dt, tmp, k3)?;
            for j in 0..n {
                tmp[j] = y[j] + dt * k3[j];
            }
            (self.rhs)(t + dt, tmp, k4)?;
            for j in 0..n {
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            if !y.iter().all(|v| v.is_finite()) {
                return Err(TransientError::Diverged { time: t + dt });
            }
            (self.after_step)(y);
        }
        Ok(())
    }
}

/// The period map in scaled variables: u = x/s for the state without W;
/// returns Φ's u and the work of that period (J).
struct PeriodMap<'a, R, A> {
    stepper: &'a mut Stepper<R, A>,
    sched: Schedule,
    steps: usize,
    dt: f64,
    scales: &'a [f64],
    /// Indices of the state without W.
    index: Vec<usize>,
    periods: usize,
}

impl<R, A> PeriodMap<'_, R, A>
where
    R: FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    A: FnMut(&mut [f64]),
{
    fn full(&self, u: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.index.len() + 1];
        for (k, &i) in self.index.iter().enumerate() {
            y[i] = u[k] * self.scales[i];
        }
        y
    }

    fn apply(&mut self, u: &[f64], record: Record<'_>) -> Result<(Vec<f64>, f64), TransientError> {
        let mut y = self.full(u);
        y[self.sched.work_index] = 0.0;
        self.stepper.period(&mut y, self.steps, self.dt, record)?;
        self.periods += 1;
        let w = y[self.sched.work_index] * self.sched.scale;
        Ok((self.index.iter().map(|&i| y[i] / self.scales[i]).collect(), w))
    }
}

/// A point of the recorded cycle: (t s, cavity pressure Pa, volume).
type Sample = (f64, f64, f64);

impl<R, A> PeriodMap<'_, R, A>
where
    R: FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    A: FnMut(&mut [f64]),
{
    /// [`PeriodMap::apply`], with the period's history through `record`
    /// written into `into` (cleared first).
    fn apply_recorded(
        &mut self,
        u: &[f64],
        record: &dyn Fn(f64, &[f64]) -> Sample,
        into: &mut Vec<Sample>,
    ) -> Result<(Vec<f64>, f64), TransientError> {
        into.clear();
        let mut keep = |t: f64, y: &[f64]| into.push(record(t, y));
        self.apply(u, Some(&mut keep))
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// GMRES for J δ = b with J v from `jv`, at most [`KRYLOV_MAX`] vectors,
/// from δ = 0, until ‖b − Jδ‖ ≤ `rtol` ‖b‖ (modified Gram–Schmidt and
/// Givens rotations).
fn gmres(
    b: &[f64],
    rtol: f64,
    mut jv: impl FnMut(&[f64]) -> Result<Vec<f64>, TransientError>,
) -> Result<Vec<f64>, TransientError> {
    let n = b.len();
    let beta = norm(b);
    if beta == 0.0 {
        return Ok(vec![0.0; n]);
    }
    let mmax = KRYLOV_MAX.min(n);
    let mut v: Vec<Vec<f64>> = vec![b.iter().map(|x| x / beta).collect()];
    let mut h = vec![vec![0.0; mmax]; mmax + 1];
    let (mut cs, mut sn) = (vec![0.0; mmax], vec![0.0; mmax]);
    let mut g = vec![0.0; mmax + 1];
    g[0] = beta;
    let mut used = 0;
    for j in 0..mmax {
        let mut w = jv(&v[j])?;
        for i in 0..=j {
            h[i][j] = w.iter().zip(&v[i]).map(|(a, b)| a * b).sum();
            for (wk, vk) in w.iter_mut().zip(&v[i]) {
                *wk -= h[i][j] * vk;
            }
        }
        h[j + 1][j] = norm(&w);
        for i in 0..j {
            let t = cs[i] * h[i][j] + sn[i] * h[i + 1][j];
            h[i + 1][j] = -sn[i] * h[i][j] + cs[i] * h[i + 1][j];
            h[i][j] = t;
        }
        let r = h[j][j].hypot(h[j + 1][j]);
        (cs[j], sn[j]) = if r == 0.0 { (1.0, 0.0) } else { (h[j][j] / r, h[j + 1][j] / r) };
        h[j][j] = r;
        h[j + 1][j] = 0.0;
        g[j + 1] = -sn[j] * g[j];
        g[j] *= cs[j];
        used = j + 1;
        if g[j + 1].abs() <= rtol * beta || h[j + 1][j] == 0.0 && w.iter().all(|x| *x == 0.0) {
            break;
        }
        let hn = norm(&w);
        if hn == 0.0 {
            break;
        }
        v.push(w.iter().map(|x| x / hn).collect());
    }
    // Back substitution for the coefficients, then δ = V y.
    let mut y = vec![0.0; used];
    for i in (0..used).rev() {
        let s: f64 = (i + 1..used).map(|k| h[i][k] * y[k]).sum();
        y[i] = if h[i][i] == 0.0 { 0.0 } else { (g[i] - s) / h[i][i] };
    }
    let mut x = vec![0.0; n];
    for (yi, vi) in y.iter().zip(&v) {
        for (xk, vk) in x.iter_mut().zip(vi) {
            *xk += yi * vk;
        }
    }
    Ok(x)
}

/// Rounding's floor on the scaled periodicity residual: a period of a few
/// hundred RK4 steps does not repeat a state to better than some 1e-13 of
/// its scale. Newton aims at the tolerance or this floor, whichever is
/// larger.
const ROUNDING_FLOOR: f64 = 1e3 * f64::EPSILON;
/// Where Newton stops making progress (its directional differences and the
/// period's rounding at their limit), a residual within this factor of
/// [`ROUNDING_FLOOR`] is accepted as periodic; a larger one is a failure.
const STALL_FACTOR: f64 = 100.0;

/// Newton–Krylov on Φ(u) = u from `u`, to a residual max |Φ(u) − u|
/// (scaled) of `tol` times `osc`, the size of the oscillation, or to
/// rounding's floor where that is below it. Returns the periodic u, its
/// W, the scaled residual and the Newton iterations, with the history of
/// the periodic u's period through `record` in `cycle`; the caller checks
/// the residual.
fn shoot<R, A>(
    map: &mut PeriodMap<'_, R, A>,
    mut u: Vec<f64>,
    tol: f64,
    osc: f64,
    record: &dyn Fn(f64, &[f64]) -> Sample,
    cycle: &mut Vec<Sample>,
) -> Result<(Vec<f64>, f64, f64, usize), TransientError>
where
    R: FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    A: FnMut(&mut [f64]),
{
    let target = (tol * osc).max(ROUNDING_FLOOR);
    let (mut phi, mut w) = map.apply_recorded(&u, record, cycle)?;
    let mut r: Vec<f64> = phi.iter().zip(&u).map(|(a, b)| a - b).collect();
    let mut res = max_abs(&r);
    let mut iterations = 0;
    let mut trial_cycle = Vec::with_capacity(cycle.len());
    while res > target && iterations < NEWTON_MAX {
        iterations += 1;
        // (∂Φ/∂u − I) v by a directional difference of one period.
        let base = phi.clone();
        let un = norm(&u);
        let minus_r: Vec<f64> = r.iter().map(|x| -x).collect();
        let delta = gmres(&minus_r, KRYLOV_RTOL, |v| {
            let eps = f64::EPSILON.sqrt() * (1.0 + un) / norm(v).max(f64::MIN_POSITIVE);
            let shifted: Vec<f64> = u.iter().zip(v).map(|(a, b)| a + eps * b).collect();
            let (p, _) = map.apply(&shifted, None)?;
            Ok(p.iter().zip(&base).zip(v).map(|((a, b), vk)| (a - b) / eps - vk).collect())
        })?;
        let trial: Vec<f64> = u.iter().zip(&delta).map(|(a, d)| a + d).collect();
        let (phi_t, w_t) = map.apply_recorded(&trial, record, &mut trial_cycle)?;
        let r_t: Vec<f64> = phi_t.iter().zip(&trial).map(|(a, b)| a - b).collect();
        let res_t = max_abs(&r_t);
        if res_t >= res {
            // No progress: the residual is at the floor the directional
            // differences and rounding allow.
            break;
        }
        (u, phi, w, r, res) = (trial, phi_t, w_t, r_t, res_t);
        std::mem::swap(cycle, &mut trial_cycle);
    }
    Ok((u, w, res, iterations))
}

/// The periodic state of `y` (a start near the steady state), as the
/// module doc says: `scales` are the state's own magnitudes (the W entry's
/// is unused), `after_step` may project the state, `record` gives (t, p, V)
/// for the periodic cycle's history.
///
/// # Errors
/// [`TransientError::Diverged`] and the rhs's own errors during any period;
/// [`TransientError::NoConvergence`] when Newton does not bring the
/// periodicity residual to [`TransientSettings::tolerance`].
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_cycles(
    y: &mut [f64],
    sched: Schedule,
    settings: &TransientSettings,
    scales: &[f64],
    rhs: impl FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    after_step: impl FnMut(&mut [f64]),
    record: impl Fn(f64, &[f64]) -> (f64, f64, f64),
    progress: &mut dyn FnMut(usize),
) -> Result<TransientResult, TransientError> {
    let n = y.len();
    let Schedule { steps, dt, work_index, scale } = sched;
    let start = y.to_vec();
    let mut stepper = Stepper { rhs, after_step, k: std::array::from_fn(|_| vec![0.0; n]) };
    let scales: Vec<f64> = (0..n)
        .map(|i| if scales[i] > 0.0 && scales[i].is_finite() { scales[i] } else { y[i].abs().max(1.0) })
        .collect();
    let index: Vec<usize> = (0..n).filter(|&i| i != work_index).collect();
    // Start-up cycles from the steady state: the first guess, and the size
    // of the oscillation (scaled: how far the state swings from the steady
    // state over the last of them).
    let mut history = Vec::new();
    let mut cycles = 0;
    let mut swing = vec![0.0f64; index.len()];
    while cycles < settings.max_cycles {
        y[work_index] = 0.0;
        swing.iter_mut().for_each(|s| *s = 0.0);
        let mut track = |_: f64, s: &[f64]| {
            for (k, &i) in index.iter().enumerate() {
                swing[k] = swing[k].max(((s[i] - start[i]) / scales[i]).abs());
            }
        };
        stepper.period(y, steps, dt, Some(&mut track))?;
        cycles += 1;
        history.push(y[work_index] * scale);
        progress(cycles);
        if let [.., a, b] = history.as_slice()
            && history.len() >= WARM_UP_MIN
            && (b - a).abs() <= WARM_UP_CHANGE * b.abs()
        {
            break;
        }
    }
    let osc = max_abs(&swing);
    let u0: Vec<f64> = index.iter().map(|&i| y[i] / scales[i]).collect();
    let mut map = PeriodMap { stepper: &mut stepper, sched, steps, dt, scales: &scales, index, periods: 0 };
    // The periodic cycle's history is kept from the evaluation that found it.
    let mut last_cycle = Vec::with_capacity(steps);
    let (u, work_per_cycle, residual, iterations) =
        shoot(&mut map, u0, settings.tolerance, osc, &record, &mut last_cycle)?;
    // Relative to the oscillation, as the tolerance is (rounding's floor
    // allowed for where the oscillation is tiny).
    let relative = residual / osc.max(f64::MIN_POSITIVE);
    // A NaN residual is no convergence either.
    let accepted = residual <= (settings.tolerance * osc).max(STALL_FACTOR * ROUNDING_FLOOR);
    if !accepted {
        return Err(TransientError::NoConvergence { iterations, tolerance: settings.tolerance, residual: relative });
    }
    history.push(work_per_cycle);
    y.copy_from_slice(&map.full(&u));
    // One period at twice the steps from the periodic state: W's
    // time-integration error (RK4: W_n − W ≈ (W_n − W_2n)·16/15; the
    // state's own O(Δt⁴) mismatch at the finer step is of the same order,
    // so this is an estimate of the error's size, not a correction).
    let mut fine = y.to_vec();
    fine[work_index] = 0.0;
    map.stepper.period(&mut fine, 2 * steps, 0.5 * dt, None)?;
    let error_estimate = (work_per_cycle - fine[work_index] * scale).abs() * 16.0 / 15.0;
    // In periods of `steps` steps: the fine one costs two.
    let periods = cycles + map.periods + 2;
    Ok(TransientResult {
        work_per_cycle,
        cycles: periods,
        history,
        steps_per_period: steps,
        last_cycle,
        periodicity_residual: relative,
        newton_iterations: iterations,
        error_estimate,
        method: crate::Method::Shooting,
    })
}
