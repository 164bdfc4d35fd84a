//! The chained cavities of an N-fin labyrinth at any nodal diameter, their
//! periodic state solved directly as a travelling wave (docs/theory.md §7,
//! §8, §9, §14).
//!
//! Under θ = Δθ sin(ωt − ND φ) the equations and the forcing are unchanged
//! by a time shift τ with a turn of ωτ/ND, so the periodic state (unique
//! near the steady one) is a travelling wave: every quantity is a function
//! of the phase ξ = ωt − ND φ alone, ∂/∂t = ω d/dξ and, in cavity k at its
//! mean radius R̄_k, ∂/∂z = −(ND/R̄_k) d/dξ. The periodic state is then a
//! periodic problem in ξ, solved on m equispaced collocation points with
//! Fourier differentiation (spectral: exact for the band-limited response)
//! by Newton's method: no time integration, no start-up transient and no
//! stopping rule. At ND = 0 the same equations are the chain of ODEs in
//! time (ξ = ωt), which the shooting run ([`simulate_multi`](crate::simulate_multi))
//! solves independently: the two are each other's check.

use crate::chain::phasors;
use crate::two_fin::fourier_matrix;
use crate::{GapLaw, Phasor, TransientError, TransientResult, TransientSettings};
use faer::linalg::solvers::Solve;
use seal_flow::ParamError;
use seal_linear::{Labyrinth, Mode};
use std::f64::consts::PI;

mod residual;

/// The most Newton iterations (a chord step reuses the Jacobian; a step
/// that does not halve the residual recomputes it).
const NEWTON_MAX: usize = 30;
/// Rounding's floor on the scaled collocation residual: the residual is
/// formed from the oscillation itself (the steady values taken out before
/// any difference), so it reaches a few ulps of the steady magnitudes.
const ROUNDING_FLOOR: f64 = 16.0 * f64::EPSILON;
/// Where Newton stalls, a residual within this factor of
/// [`ROUNDING_FLOOR`] is accepted; a larger one is a failure.
const STALL_FACTOR: f64 = 100.0;
/// The finite-difference step of the Jacobian in the scaled unknowns.
const JACOBIAN_STEP: f64 = 1e-7;

/// The chained cavities of `seal` under `mode` at any nodal diameter, the
/// periodic state found as a travelling wave (see the module doc). Per
/// cavity k and collocation point, with V_k, A_j scaled to the reference
/// radius as in [`simulate_multi`](crate::simulate_multi), U_k the cavity's
/// swirl relative to the vibrating part and v = U_k + v′:
///
/// ```text
/// ∂(ρV)/∂t + ∂(ρvV)/∂z                       = ṁ_k − ṁ_{k+1}
/// ∂(pV)/∂t/(γ−1) + ∂(ρ v c_p T V)/∂z          = ṁ_k c_p T_{k−1} − ṁ_{k+1} c_p T_k − p ∂V/∂t     (U_k = 0)
/// ∂(pV)/∂t/(γ−1) + ∂(pvV)/∂z/(γ−1) + p ∂(vV)/∂z = the same                                   (U_k ≠ 0, §9)
/// ∂v/∂t + v ∂v/∂z + (1/ρ) ∂p/∂z              = −(ṁ_k/(ρV)) [(v − U_k) − (R̄_{k−1}/R̄_k)(v_{k−1} − U_{k−1})]
/// ```
///
/// the last right side with the through-flow momentum exchange only (the
/// jet brings the upstream cavity's swirl perturbation with its angular
/// momentum; the held mean swirls U_k are the linear model's). Without the
/// exchange nothing fixes the mean of v at ND ≠ 0, and its second-order
/// drive has no periodic state: as the two-fin run holds the wavelength
/// mean of v at U, each cavity's momentum row here gains a constant λ_k
/// with the condition mean(v) = U_k. W = 4π² R Σ_k mean_ξ[(p_k − p̄_k)
/// dV_k/dξ] (J, the whole circumference).
///
/// The result's `newton_iterations` and `periodicity_residual` are those of
/// the collocation equations (each scaled by its steady magnitude, over
/// the oscillation's size), `steps_per_period` the collocation points
/// (m = [`TransientSettings::points_per_wavelength`] + 1, odd), and
/// `error_estimate` |W_m − W_m′| from the same solve on m′ = m/2 + 1
/// points (a bound: the spectral error of W_m is far below it).
///
/// # Errors
/// [`TransientError::Param`] for bad settings, an amplitude below
/// [`MIN_AMPLITUDE`](crate::MIN_AMPLITUDE), or honeycomb cells at ND ≠ 0
/// without their land's speed;
/// [`TransientError::Rubbing`] where a gap closes;
/// [`TransientError::ReverseFlow`] / [`TransientError::Diverged`] at an
/// iterate; [`TransientError::NoConvergence`] when Newton does not reach
/// [`TransientSettings::tolerance`].
///
/// # Examples
/// ```
/// use seal_flow::{Gas, OperatingPoint};
/// use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, Options};
/// use seal_transient::{TransientSettings, simulate_wave};
/// let geo = MultiGeometry::new(0.12, 3.175e-3, vec![3.175e-3; 3], vec![1e-4; 4]).unwrap();
/// let gas = Gas::new(1.4, 287.05).unwrap();
/// let seal = Labyrinth::new(gas, OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), geo).unwrap();
/// let mode = Mode::new(2450.0, 3, -9.525e-3, 1e-5, None).unwrap();
/// let nonlinear = simulate_wave(&seal, &mode, &TransientSettings::default(), None).unwrap();
/// let linear = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
/// assert!((nonlinear.work_per_cycle / linear.work_per_cycle - 1.0).abs() < 1e-4);
/// ```
pub fn simulate_wave(
    seal: &Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
    gap_law: Option<&GapLaw<'_>>,
) -> Result<TransientResult, TransientError> {
    settings.validate()?;
    crate::check_amplitude(mode)?;
    if let Some(h) = seal.geometry().honeycomb()
        && mode.nodal_diameter() != 0
        && h.land_speed().is_none()
    {
        return Err(ParamError {
            name: "land_speed",
            value: f64::from(mode.nodal_diameter()),
            range: "known for honeycomb cells at ND != 0 (the cells see their land's frequency)",
        }
        .into());
    }
    // An odd grid (no Nyquist mode for the equations to leave free): one point more than the
    // time-domain run's wavelength, and about half as many for the error.
    let m = settings.points_per_wavelength + 1;
    let fine = Wave::new(seal, mode, settings, gap_law, m)?.solve(settings.tolerance)?;
    let half = settings.points_per_wavelength / 2 + 1;
    let error_estimate = Wave::new(seal, mode, settings, gap_law, half)?
        .solve(settings.tolerance)
        .map_or(f64::NAN, |coarse| (fine.work - coarse.work).abs());
    Ok(TransientResult {
        work_per_cycle: fine.work,
        cycles: 0,
        history: vec![fine.work],
        steps_per_period: m,
        last_cycle: fine.cycle,
        periodicity_residual: fine.residual,
        newton_iterations: fine.iterations,
        error_estimate,
        method: crate::Method::Collocation,
    })
}

/// The points of the cycle the result reports.
const CYCLE_POINTS: usize = 256;

/// The trigonometric interpolant of `f` (odd m values at ξ_i = 2πi/m) at
/// `xi`: Σ_i f_i sin(m(ξ − ξ_i)/2)/(m sin((ξ − ξ_i)/2)).
fn interpolate(f: &[f64], xi: f64) -> f64 {
    let m = f.len() as f64;
    f.iter()
        .enumerate()
        .map(|(i, fi)| {
            let d = xi - 2.0 * PI * i as f64 / m;
            let s = (0.5 * d).sin();
            if s.abs() < 1e-14 { *fi } else { fi * (0.5 * m * d).sin() / (m * s) }
        })
        .sum()
}

/// The solved travelling wave on one grid.
struct Solved {
    work: f64,
    residual: f64,
    iterations: usize,
    cycle: Vec<(f64, f64, f64)>,
}

/// The fixed data of one collocation problem. Unknowns, scaled: per cavity
/// k a block of ρ/ρ̄_k − 1, p/p̄_k − 1 and (ND ≠ 0) (v − U_k)/a_c at the m
/// points, then (ND ≠ 0 without the exchange) λ_k/(ω a_c). A cavity's
/// equations reach only its own and its neighbours' unknowns (the fins
/// between them), so the Jacobian is block tridiagonal.
struct Wave {
    m: usize,
    nc: usize,
    nf: usize,
    /// ND ≠ 0: v is an unknown and the z-terms are there.
    with_v: bool,
    /// ND ≠ 0 without the exchange: λ_k and mean(v) = U_k.
    hold_mean: bool,
    gamma: f64,
    r_gas: f64,
    cp: f64,
    p0: f64,
    t0: f64,
    pe: f64,
    orifice: seal_flow::Orifice,
    exit_temperature: bool,
    throughflow: bool,
    w: f64,
    radius: f64,
    /// ∂/∂z = kappa_k d/dξ in cavity k.
    kappa: Vec<f64>,
    /// V_k(ξ_i) and dV_k/dξ, scaled; row k, column i.
    vol: Vec<f64>,
    dvol: Vec<f64>,
    /// The steady scaled volume per cavity.
    vol0: Vec<f64>,
    /// Cavity 1's scaled volume as a function of the phase (for the cycle
    /// drawn on a finer grid).
    vol_first: (f64, Phasor, f64, f64),
    /// A_j(ξ_i), scaled; row j, column i.
    gap: Vec<f64>,
    rho_bar: Vec<f64>,
    p_bar: Vec<f64>,
    swirl: Vec<f64>,
    /// R̄_{k−1}/R̄_k (1 for the first cavity).
    inflow: Vec<f64>,
    a_c: f64,
    /// Honeycomb cells per cavity: their scaled volume V_h,k (0 without),
    /// the polytropic index n of their gas and ω_land,k/ω = 1 + U_land,k
    /// κ_k/ω, the rate at which the land sweeps the wave.
    cells: Vec<f64>,
    cell_index: f64,
    land_rate: Vec<f64>,
    /// Fourier differentiation on the period 2π, m × m row-major.
    d: Vec<f64>,
}

impl Wave {
    fn new(
        seal: &Labyrinth,
        mode: &Mode,
        settings: &TransientSettings,
        gap_law: Option<&GapLaw<'_>>,
        m: usize,
    ) -> Result<Self, TransientError> {
        let geo = seal.geometry();
        let (nf, nc) = (geo.fins(), geo.cavities());
        let (gap_change, area_change) = phasors(geo, mode)?;
        let nd = mode.nodal_diameter();
        let dq = mode.amplitude();
        let xi: Vec<f64> = (0..m).map(|i| 2.0 * PI * i as f64 / m as f64).collect();
        let swing = |(re, im): Phasor, x: f64| dq * (re * x.sin() + im * x.cos());
        let slope = |(re, im): Phasor, x: f64| dq * (re * x.cos() - im * x.sin());
        let straight = geo.is_straight();
        let scale = |x: f64, f: f64| if straight { x } else { x * f };
        let cav_scale: Vec<f64> = (0..nc).map(|k| geo.cavity_radius(k) / geo.radius()).collect();
        let fin_scale: Vec<f64> = geo.tip_radii().iter().map(|r| r / geo.radius()).collect();
        let vol0: Vec<f64> = (0..nc).map(|k| scale(geo.cavity_area(k), cav_scale[k])).collect();
        let mut vol = Vec::with_capacity(nc * m);
        let mut dvol = Vec::with_capacity(nc * m);
        for k in 0..nc {
            for &x in &xi {
                vol.push(vol0[k] + scale(swing(area_change[k], x), cav_scale[k]));
                dvol.push(scale(slope(area_change[k], x), cav_scale[k]));
            }
        }
        let mut gap = Vec::with_capacity(nf * m);
        for j in 0..nf {
            for &x in &xi {
                let s = swing(gap_change[j], x);
                let a = match gap_law {
                    None => geo.gaps()[j] + s,
                    Some(law) => {
                        law(j, s).ok_or(TransientError::Rubbing { fin: j + 1, gap: geo.gaps()[j], amplitude: dq })?
                    }
                };
                gap.push(scale(a, fin_scale[j]));
            }
        }
        let with_v = nd != 0;
        let vol_first = (vol0[0], area_change[0], dq, if straight { 1.0 } else { cav_scale[0] });
        let cells: Vec<f64> = (0..nc).map(|k| geo.cell_ratio(k) * vol0[k]).collect();
        let g = seal.gas().gamma();
        let rg = seal.gas().r_gas();
        let op = seal.operating();
        Ok(Self {
            m,
            nc,
            nf,
            with_v,
            hold_mean: with_v && !settings.throughflow_momentum,
            gamma: g,
            r_gas: rg,
            cp: g * rg / (g - 1.0),
            p0: op.p0,
            t0: op.t0,
            pe: op.pe,
            orifice: *seal.gas().orifice(),
            exit_temperature: settings.exit_temperature,
            throughflow: settings.throughflow_momentum,
            w: mode.omega(),
            radius: geo.radius(),
            kappa: (0..nc).map(|k| -f64::from(nd) / geo.mean_radius(k)).collect(),
            vol,
            dvol,
            vol0,
            vol_first,
            gap,
            rho_bar: seal.cavity_densities().to_vec(),
            p_bar: seal.cavity_pressures().to_vec(),
            swirl: seal.swirl().to_vec(),
            inflow: (0..nc).map(|k| if k == 0 { 1.0 } else { geo.mean_radius(k - 1) / geo.mean_radius(k) }).collect(),
            a_c: seal.a_c(),
            cells,
            cell_index: geo.honeycomb().map_or(g, |h| match h.process() {
                seal_linear::CellProcess::Isentropic => g,
                seal_linear::CellProcess::Isothermal => 1.0,
            }),
            land_rate: (0..nc)
                .map(|k| {
                    let u = geo.honeycomb().and_then(|h| h.land_speed()).map_or(0.0, |u| u[k]);
                    1.0 - f64::from(nd) * u / geo.mean_radius(k) / mode.omega()
                })
                .collect(),
            d: fourier_matrix(m, 2.0 * PI),
        })
    }

    /// Unknowns per cavity block: ρ, p (and v) at the points, then λ_k.
    fn block(&self) -> usize {
        (if self.with_v { 3 * self.m } else { 2 * self.m }) + usize::from(self.hold_mean)
    }

    fn unknowns(&self) -> usize {
        self.nc * self.block()
    }

    /// Cavity k's (ρ, p, v) at point i of the scaled unknowns `x`.
    fn state(&self, x: &[f64], k: usize, i: usize) -> (f64, f64, f64) {
        let (b, m) = (k * self.block(), self.m);
        let rho = self.rho_bar[k] * (1.0 + x[b + i]);
        let p = self.p_bar[k] * (1.0 + x[b + m + i]);
        let v = if self.with_v { self.swirl[k] + self.a_c * x[b + 2 * m + i] } else { self.swirl[k] };
        (rho, p, v)
    }

    /// The block-tridiagonal Jacobian of the residual at `x` (forward
    /// differences), factorised. Cavities three apart share no equation, so
    /// one residual evaluation perturbs the same unknown of every third
    /// cavity at once: 3 b evaluations for blocks of b unknowns.
    fn jacobian(&self, x: &[f64], r0: &[f64]) -> Result<BlockLu, TransientError> {
        let (nc, b) = (self.nc, self.block());
        let zero = || faer::Mat::<f64>::zeros(b, b);
        // Row block k against column blocks k − 1, k, k + 1.
        let (mut lower, mut diag, mut upper): (Vec<_>, Vec<_>, Vec<_>) =
            (0..nc).map(|_| (zero(), zero(), zero())).fold((vec![], vec![], vec![]), |mut a, (l, d, u)| {
                a.0.push(l);
                a.1.push(d);
                a.2.push(u);
                a
            });
        let mut xp = x.to_vec();
        let mut rp = vec![0.0; x.len()];
        for colour in 0..3.min(nc) {
            for c in 0..b {
                let cavities: Vec<usize> = (colour..nc).step_by(3).collect();
                for &k in &cavities {
                    xp[k * b + c] = x[k * b + c] + JACOBIAN_STEP;
                }
                self.residual(&xp, &mut rp)?;
                for &k in &cavities {
                    xp[k * b + c] = x[k * b + c];
                    for row_block in k.saturating_sub(1)..(k + 2).min(nc) {
                        let target = match row_block {
                            rb if rb == k => &mut diag[rb],
                            rb if rb + 1 == k => &mut upper[rb],
                            rb => &mut lower[rb],
                        };
                        for row in 0..b {
                            let i = row_block * b + row;
                            target[(row, c)] = (rp[i] - r0[i]) / JACOBIAN_STEP;
                        }
                    }
                }
            }
        }
        Ok(BlockLu::new(lower, diag, upper))
    }

    /// Newton's method (chord steps on one Jacobian while they at least
    /// halve the residual) from the steady state to a residual of `tol`
    /// times the oscillation, or rounding's floor.
    fn solve(&self, tol: f64) -> Result<Solved, TransientError> {
        let n = self.unknowns();
        let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let mut x = vec![0.0; n];
        let mut r = vec![0.0; n];
        let mut work = self.residual(&x, &mut r)?;
        let mut res = max_abs(&r);
        let mut lu = self.jacobian(&x, &r)?;
        let mut fresh = true;
        let mut iterations = 0;
        let done = |res: f64, x: &[f64]| res <= (tol * max_abs(x)).max(ROUNDING_FLOOR) && max_abs(x) > 0.0;
        while !done(res, &x) && iterations < NEWTON_MAX {
            iterations += 1;
            let step = lu.solve(&r);
            let trial: Vec<f64> = (0..n).map(|i| x[i] - step[i]).collect();
            let mut r_t = vec![0.0; n];
            let accepted = match self.residual(&trial, &mut r_t) {
                Ok(w_t) if max_abs(&r_t) <= 0.5 * res || (fresh && max_abs(&r_t) < res) => {
                    res = max_abs(&r_t);
                    (x, r, work) = (trial, r_t, w_t);
                    fresh = false;
                    true
                }
                Ok(_) | Err(_) if !fresh => false,
                Ok(_) => break,
                Err(e) => return Err(e),
            };
            if !accepted {
                // The chord has stalled: a fresh Jacobian at x.
                lu = self.jacobian(&x, &r)?;
                fresh = true;
            }
        }
        let osc = max_abs(&x);
        let relative = res / osc.max(f64::MIN_POSITIVE);
        if res.is_nan() || res > (tol * osc).max(STALL_FACTOR * ROUNDING_FLOOR) {
            return Err(TransientError::NoConvergence { iterations, tolerance: tol, residual: relative });
        }
        // Cavity 1's p–V cycle at z = 0 on CYCLE_POINTS phases, p by the
        // trigonometric interpolant of its collocation values (exact for
        // the band-limited solution), V as the mode gives it.
        let p: Vec<f64> = (0..self.m).map(|i| self.state(&x, 0, i).1).collect();
        let (v0, (re, im), dq, scale) = self.vol_first;
        let cycle = (0..CYCLE_POINTS)
            .map(|q| {
                let xi = 2.0 * PI * q as f64 / CYCLE_POINTS as f64;
                let vol = v0 + scale * dq * (re * xi.sin() + im * xi.cos());
                (xi / self.w, interpolate(&p, xi), vol)
            })
            .collect();
        Ok(Solved { work, residual: relative, iterations, cycle })
    }
}

/// The block LU of a block-tridiagonal matrix (the block Thomas algorithm):
/// S_0 = A_0, W_k = S_{k−1}⁻¹ C_{k−1}, S_k = A_k − B_k W_k with B the
/// blocks below the diagonal and C those above; each S_k by faer's
/// partial-pivot LU.
struct BlockLu {
    lower: Vec<faer::Mat<f64>>,
    pivots: Vec<faer::linalg::solvers::PartialPivLu<f64>>,
    /// W_k for k ≥ 1 (W_0 unused, empty).
    w: Vec<faer::Mat<f64>>,
}

impl BlockLu {
    fn new(lower: Vec<faer::Mat<f64>>, diag: Vec<faer::Mat<f64>>, upper: Vec<faer::Mat<f64>>) -> Self {
        let nc = diag.len();
        let mut pivots = Vec::with_capacity(nc);
        let mut w = Vec::with_capacity(nc);
        for (k, a) in diag.into_iter().enumerate() {
            let (s, wk) = if k == 0 {
                (a, faer::Mat::<f64>::zeros(0, 0))
            } else {
                let prev: &faer::linalg::solvers::PartialPivLu<f64> = &pivots[k - 1];
                let wk = prev.solve(&upper[k - 1]);
                (a - &lower[k] * &wk, wk)
            };
            pivots.push(s.partial_piv_lu());
            w.push(wk);
        }
        Self { lower, pivots, w }
    }

    /// J⁻¹ r.
    fn solve(&self, r: &[f64]) -> Vec<f64> {
        let nc = self.pivots.len();
        let b = r.len() / nc.max(1);
        let col = |v: &[f64]| faer::Mat::<f64>::from_fn(v.len(), 1, |i, _| v[i]);
        let mut z: Vec<faer::Mat<f64>> = Vec::with_capacity(nc);
        for k in 0..nc {
            let mut rk = col(&r[k * b..(k + 1) * b]);
            if k > 0 {
                rk -= &self.lower[k] * &z[k - 1];
            }
            z.push(self.pivots[k].solve(&rk));
        }
        for k in (0..nc.saturating_sub(1)).rev() {
            let next = &self.w[k + 1] * &z[k + 1];
            z[k] -= next;
        }
        z.iter().flat_map(|zk| (0..b).map(move |i| zk[(i, 0)])).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::{fourier_matrix, interpolate};
    use crate::two_fin::derivative;
    use std::f64::consts::PI;

    /// f(ξ) = 1 + 2 sin ξ − 0.5 cos 3ξ + 0.25 sin 8ξ on 17 points (harmonics
    /// up to 8 = (17 − 1)/2): the interpolant is f between the points, and
    /// D f is f′ = 2 cos ξ + 1.5 sin 3ξ + 2 cos 8ξ at them.
    #[test]
    fn the_odd_grid_interpolates_and_differentiates_its_harmonics_exactly() {
        let f = |x: f64| 1.0 + 2.0 * x.sin() - 0.5 * (3.0 * x).cos() + 0.25 * (8.0 * x).sin();
        let df = |x: f64| 2.0 * x.cos() + 1.5 * (3.0 * x).sin() + 2.0 * (8.0 * x).cos();
        let m = 17;
        let xi: Vec<f64> = (0..m).map(|i| 2.0 * PI * i as f64 / m as f64).collect();
        let values: Vec<f64> = xi.iter().map(|&x| f(x)).collect();
        for x in [0.0, 0.1, 1.234, 3.0, 2.0 * PI - 1e-3, xi[5]] {
            assert!((interpolate(&values, x) - f(x)).abs() < 1e-13, "{x}");
        }
        let d = fourier_matrix(m, 2.0 * PI);
        let mut out = vec![0.0; m];
        derivative(&d, m, &values, &mut out);
        for (o, &x) in out.iter().zip(&xi) {
            assert!((o - df(x)).abs() < 1e-12, "{x}: {o} vs {}", df(x));
        }
    }
}
