//! The cycle-by-cycle RK4 integration shared by the two-fin and the chained
//! N-fin runs, with the work per cycle as an extra state.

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

/// Integrates `y` cycle by cycle with classical RK4 until the work per cycle
/// (state `work_index`, reset each cycle, times `scale`) changes by less
/// than the tolerance; `after_step` may project the state, `record` gives
/// (t, p, V) for the last-cycle history.
pub(crate) fn run_cycles(
    y: &mut [f64],
    sched: Schedule,
    settings: &TransientSettings,
    mut rhs: impl FnMut(f64, &[f64], &mut [f64]) -> Result<(), TransientError>,
    mut after_step: impl FnMut(&mut [f64]),
    record: impl Fn(f64, &[f64]) -> (f64, f64, f64),
    progress: &mut dyn FnMut(usize),
) -> Result<TransientResult, TransientError> {
    let n = y.len();
    let Schedule { steps, dt, work_index, scale } = sched;
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut history = Vec::new();
    let mut last_cycle = Vec::with_capacity(steps);
    for cycle in 0..settings.max_cycles {
        y[work_index] = 0.0;
        last_cycle.clear();
        for step in 0..steps {
            let t = (cycle * steps + step) as f64 * dt;
            last_cycle.push(record(t, y));
            rhs(t, y, &mut k1)?;
            for j in 0..n {
                tmp[j] = y[j] + 0.5 * dt * k1[j];
            }
            rhs(t + 0.5 * dt, &tmp, &mut k2)?;
            for j in 0..n {
                tmp[j] = y[j] + 0.5 * dt * k2[j];
            }
            rhs(t + 0.5 * dt, &tmp, &mut k3)?;
            for j in 0..n {
                tmp[j] = y[j] + dt * k3[j];
            }
            rhs(t + dt, &tmp, &mut k4)?;
            for j in 0..n {
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            if !y.iter().all(|v| v.is_finite()) {
                return Err(TransientError::Diverged { time: t + dt });
            }
            after_step(y);
        }
        history.push(y[work_index] * scale);
        progress(cycle + 1);
        if let [.., a, b] = history.as_slice() {
            let change = (b - a).abs() / b.abs().max(f64::MIN_POSITIVE);
            if change <= settings.tolerance && history.len() >= 3 {
                let work_per_cycle = *b;
                return Ok(TransientResult {
                    work_per_cycle,
                    cycles: history.len(),
                    history,
                    steps_per_period: steps,
                    last_cycle,
                });
            }
        }
    }
    let change = match history.as_slice() {
        [.., a, b] => (b - a).abs() / b.abs().max(f64::MIN_POSITIVE),
        _ => f64::INFINITY,
    };
    Err(TransientError::NoConvergence { cycles: settings.max_cycles, tolerance: settings.tolerance, change })
}
