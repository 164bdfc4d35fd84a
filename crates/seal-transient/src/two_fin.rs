//! The two-fin cavity (docs/theory.md §7, §9): the nonlinear equations per
//! unit circumferential length, at ND = 0 as two ODEs and at ND ≥ 1 on one
//! wavelength with Fourier collocation.

use crate::{
    GapLaw, Schedule, TransientError, TransientResult, TransientSettings, cavity_sources, check_settles, run_cycles,
    torsion_centre,
};
use seal_flow::ParamError;
use seal_linear::{Labyrinth, Mode};
use std::f64::consts::PI;

/// The fixed data of one run.
struct Problem<'a> {
    /// The fins' gaps as functions of their swing (the drawing's H(c)).
    gap_law: Option<&'a GapLaw<'a>>,
    gamma: f64,
    r_gas: f64,
    p0: f64,
    t0: f64,
    pe: f64,
    p_c: f64,
    h1: f64,
    h2: f64,
    half_pitch: f64,
    pitch: f64,
    height: f64,
    r: f64,
    dtheta: f64,
    w: f64,
    k: f64,
    /// Mean cavity swirl U relative to the vibrating part, m/s.
    swirl: f64,
    m: usize,
    z: Vec<f64>,
    /// Fourier differentiation matrix, row-major m × m (empty for ND = 0).
    d: Vec<f64>,
    settings: TransientSettings,
    orifice: seal_flow::Orifice,
}

/// Fourier spectral differentiation on m equispaced points of a period Λ:
/// D_ij = (−1)^(i−j) (2π/Λ) cot((i − j)π/m)/2 for even m, and
/// (−1)^(i−j) (2π/Λ) csc((i − j)π/m)/2 for odd m, whose grid has no Nyquist
/// mode (an even grid's D annihilates the sawtooth (−1)^i; the travelling
/// wave's collocation takes odd m so that nothing is left free).
pub(crate) fn fourier_matrix(m: usize, period: f64) -> Vec<f64> {
    let h = 2.0 * PI / m as f64;
    let scale = 2.0 * PI / period;
    let mut d = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..m {
            if i != j {
                let x = 0.5 * (i as f64 - j as f64) * h;
                let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
                let inverse = if m.is_multiple_of(2) { x.tan() } else { x.sin() };
                d[i * m + j] = scale * 0.5 * sign / inverse;
            }
        }
    }
    d
}

pub(crate) fn derivative(d: &[f64], m: usize, u: &[f64], out: &mut [f64]) {
    for i in 0..m {
        let row = &d[i * m..(i + 1) * m];
        out[i] = row.iter().zip(u).map(|(a, b)| a * b).sum();
    }
}

impl Problem<'_> {
    /// State layout: [ρV; m], [pV/(γ−1); m], [v; m], W (one scalar).
    ///
    /// With a mean swirl (U ≠ 0) the energy equation is the internal-energy
    /// form of docs/theory.md §9, ∂E/∂t + ∂(Ev)/∂z + p ∂(vV)/∂z = ṁ1 c_p T0 −
    /// ṁ2 c_p T − p ∂V/∂t; the §7 total-enthalpy flux ∂(ρ v c_p T V)/∂z is
    /// kept at U = 0, where the two differ by v V ∂p/∂z = O(Δθ²).
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64], scratch: &mut [Vec<f64>; 6]) -> Result<(), TransientError> {
        let m = self.m;
        let (g, rg) = (self.gamma, self.r_gas);
        let sqrt_rt0 = (rg * self.t0).sqrt();
        let [flux_m, flux_e, dv, dp, tmp, dvz] = scratch;
        let mut dw = 0.0;
        for i in 0..m {
            let phase = self.w * t + self.k * self.z[i];
            let theta = self.dtheta * phase.sin();
            let dtheta_dt = self.dtheta * self.w * phase.cos();
            let vol = self.height * self.pitch + self.pitch * self.r * theta;
            let dvol = self.pitch * self.r * dtheta_dt;
            let (s1, s2) = ((self.r + self.half_pitch) * theta, (self.r - self.half_pitch) * theta);
            let (a1, a2) = match self.gap_law {
                None => (self.h1 + s1, self.h2 + s2),
                Some(law) => {
                    let rub = |fin: usize, gap: f64| TransientError::Rubbing { fin, gap, amplitude: self.dtheta };
                    (law(0, s1).ok_or_else(|| rub(1, self.h1))?, law(1, s2).ok_or_else(|| rub(2, self.h2))?)
                }
            };
            let rho = y[i] / vol;
            let p = (g - 1.0) * y[m + i] / vol;
            if !(rho.is_finite() && p.is_finite()) {
                return Err(TransientError::Diverged { time: t });
            }
            if !(p < self.p0 && p > self.pe) {
                return Err(TransientError::ReverseFlow { time: t, pressure: p });
            }
            let temp = p / (rho * rg);
            let m1 = a1 * self.p0 * self.orifice_f(self.p0 / p) / sqrt_rt0;
            let exit_rt = if self.settings.exit_temperature { (rg * temp).sqrt() } else { sqrt_rt0 };
            let m2 = a2 * p * self.orifice_f(p / self.pe) / exit_rt;
            let cp = g * rg / (g - 1.0);
            let v = y[2 * m + i];
            (dy[i], dy[m + i]) = cavity_sources(m1, self.t0, m2, temp, cp, p, dvol);
            // The exchange drives v toward the inflow's swirl U (§9).
            dy[2 * m + i] = if self.settings.throughflow_momentum { -m1 * (v - self.swirl) / (rho * vol) } else { 0.0 };
            flux_m[i] = rho * v * vol;
            flux_e[i] = if self.swirl == 0.0 { g / (g - 1.0) * p * v * vol } else { p * v * vol / (g - 1.0) };
            dw += (p - self.p_c) * dvol;
            // Keep ρ and p for the momentum terms.
            dv[i] = v;
            dp[i] = p;
        }
        if m > 1 {
            // Spatial terms: −∂(ρvV)/∂z, −∂(ρ v c_p T V)/∂z, −v ∂v/∂z − (1/ρ) ∂p/∂z.
            derivative(&self.d, m, flux_m, tmp);
            for i in 0..m {
                dy[i] -= tmp[i];
            }
            derivative(&self.d, m, flux_e, tmp);
            for i in 0..m {
                dy[m + i] -= tmp[i];
            }
            if self.swirl != 0.0 {
                // p ∂(vV)/∂z, with vV = flux_m/ρ.
                for i in 0..m {
                    flux_e[i] = dv[i] * self.volume(t, i);
                }
                derivative(&self.d, m, flux_e, tmp);
                for i in 0..m {
                    dy[m + i] -= dp[i] * tmp[i];
                }
            }
            derivative(&self.d, m, dv, dvz);
            derivative(&self.d, m, dp, tmp);
            for i in 0..m {
                // flux_m / (v V) would lose ρ where v = 0: recompute it.
                let rho = y[i] / self.volume(t, i);
                dy[2 * m + i] += -dv[i] * dvz[i] - tmp[i] / rho;
            }
            // The cycle work over one wavelength: trapezoid (spectral) quadrature.
            dw *= self.z.get(1).copied().unwrap_or(1.0);
        }
        dy[3 * m] = dw;
        Ok(())
    }

    /// V = sL + L r θ at collocation point `i`, time `t`.
    fn volume(&self, t: f64, i: usize) -> f64 {
        let phase = self.w * t + self.k * self.z[i];
        self.height * self.pitch + self.pitch * self.r * self.dtheta * phase.sin()
    }

    fn orifice_f(&self, pi: f64) -> f64 {
        // π ≥ 1 is guaranteed by the reverse-flow check.
        self.orifice.f(pi).unwrap_or(0.0)
    }
}

/// Integrates the nonlinear cavity equations of `seal` under `mode` until W
/// per cycle settles (see the crate docs).
///
/// # Errors
/// [`TransientError::Rubbing`] when a gap closes within the amplitude,
/// [`TransientError::ReverseFlow`] / [`TransientError::Diverged`] during the
/// run, [`TransientError::NoConvergence`] after `max_cycles`,
/// [`TransientError::TooManySteps`] when a high ND needs more than
/// `max_steps_per_period`, [`TransientError::Param`] for bad settings or a
/// seal that is not the paper's two-fin seal (two fins at one radius with
/// their lands facing the tips, smooth lands: [`crate::simulate_wave`] and
/// [`crate::simulate_multi`] take any other).
///
/// # Examples
/// ```
/// use seal_flow::{Gas, OperatingPoint};
/// use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, Options};
/// use seal_transient::{TransientSettings, simulate};
/// let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
/// let seal = Labyrinth::new(Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap(), geo).unwrap();
/// let mode = Mode::new(2450.0, 0, 3.95e-3, 1e-5, None).unwrap();
/// let nonlinear = simulate(&seal, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
/// let linear = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
/// assert!((nonlinear / linear - 1.0).abs() < 2e-5);
/// ```
pub fn simulate(
    seal: &Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
) -> Result<TransientResult, TransientError> {
    simulate_with_progress(seal, mode, settings, |_| {})
}

/// [`simulate`], calling `progress(cycle)` after every cycle.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_with_progress(
    seal: &Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
    progress: impl FnMut(usize),
) -> Result<TransientResult, TransientError> {
    simulate_with_gaps(seal, mode, settings, None, progress)
}

/// [`simulate_with_progress`] with each fin's gap a nonlinear function of
/// its swing: `gap_law(j, s)` gives fin j's (0-based) gap for the rotation's
/// geometric swing s = (r ± L/2) θ(t) instead of H_j + s (the drawing's
/// C_d(c) μ(c) c at c = c_j + s, docs/theory.md §13); `None` where the fin
/// closes.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_with_gaps(
    seal: &Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
    gap_law: Option<&GapLaw<'_>>,
    mut progress: impl FnMut(usize),
) -> Result<TransientResult, TransientError> {
    let geo = seal.geometry();
    // The paper's seal: the closed form's groups exist exactly for it.
    let Some(groups) = seal.groups(mode).filter(|_| geo.honeycomb().is_none()) else {
        return Err(ParamError {
            name: "seal",
            value: seal.fins() as f64,
            range: "two fins at one radius with their lands facing the tips and smooth lands (simulate_wave or simulate_multi take any other seal)",
        }
        .into());
    };
    let (gaps, height) = (geo.gaps(), geo.heights()[0]);
    let (p_c, rho_c, a_c) = (seal.cavity_pressures()[0], seal.cavity_densities()[0], seal.a_c());
    settings.validate()?;
    check_settles(mode, groups.omega, settings)?;
    let half = 0.5 * geo.pitch();
    let r = torsion_centre(mode)?;
    let swirl = seal.swirl()[0];
    for (fin, gap, arm) in [(1, gaps[0], r + half), (2, gaps[1], r - half)] {
        if mode.amplitude() * arm.abs() >= gap {
            return Err(TransientError::Rubbing { fin, gap, amplitude: mode.amplitude() });
        }
    }
    // θ = Δθ sin(ωt − ND z/R): ND > 0 travels toward +z (docs/theory.md §9).
    let nd = mode.nodal_diameter().unsigned_abs();
    let (m, period_z) =
        if nd == 0 { (1, 1.0) } else { (settings.points_per_wavelength, 2.0 * PI * geo.radius() / f64::from(nd)) };
    let z: Vec<f64> = (0..m).map(|i| period_z * i as f64 / m as f64).collect();
    let k = -f64::from(mode.nodal_diameter()) / geo.radius();
    let w = mode.omega();
    let period = 2.0 * PI / w;
    // RK4 on the Fourier operator is stable for a k_max Δt ≤ 2.8: keep 2.5.
    let k_max = PI * m as f64 / period_z;
    // The fastest wave runs at a + |U|.
    let cfl_steps = if nd == 0 { 0 } else { (period * (a_c * 1.2 + swirl.abs()) * k_max / 2.5).ceil() as usize };
    let steps = settings.steps_per_period.max(cfl_steps);
    if steps > settings.max_steps_per_period {
        return Err(TransientError::TooManySteps { nd, steps, limit: settings.max_steps_per_period });
    }
    let p = Problem {
        gap_law,
        gamma: seal.gas().gamma(),
        r_gas: seal.gas().r_gas(),
        p0: seal.operating().p0,
        t0: seal.operating().t0,
        pe: seal.operating().pe,
        p_c,
        h1: gaps[0],
        h2: gaps[1],
        half_pitch: half,
        pitch: geo.pitch(),
        height,
        r,
        dtheta: mode.amplitude(),
        w,
        k,
        swirl,
        m,
        d: if nd == 0 { Vec::new() } else { fourier_matrix(m, period_z) },
        z,
        settings: *settings,
        orifice: *seal.gas().orifice(),
    };
    let n = 3 * m + 1;
    let vol0 = geo.cavity_area(0);
    let mut y = vec![0.0; n];
    for i in 0..m {
        y[i] = rho_c * vol0;
        y[m + i] = p_c * vol0 / (p.gamma - 1.0);
        y[2 * m + i] = swirl;
    }
    let dt = period / steps as f64;
    let mut scratch = [vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]];
    let circumference_factor = if nd == 0 { 2.0 * PI * geo.radius() } else { f64::from(nd) };
    let remove_mean_swirl = m > 1 && !settings.throughflow_momentum;
    // Each entry's own scale for the periodicity residual: the steady mass
    // and energy, and the sound speed for the velocity.
    let a_c = (p.gamma * p_c / rho_c).sqrt();
    let scales: Vec<f64> = (0..n)
        .map(|i| match i / m {
            0 => rho_c * vol0,
            1 => p_c * vol0 / (p.gamma - 1.0),
            _ => a_c,
        })
        .collect();
    run_cycles(
        &mut y,
        Schedule { steps, dt, work_index: 3 * m, scale: circumference_factor },
        settings,
        &scales,
        |t, y, dy| p.rhs(t, y, dy, &mut scratch),
        |y| {
            if remove_mean_swirl {
                // Hold the wavelength-mean of v at the mean swirl U.
                let mean = y[2 * m..3 * m].iter().sum::<f64>() / m as f64 - swirl;
                y[2 * m..3 * m].iter_mut().for_each(|v| *v -= mean);
            }
        },
        |t, y| {
            let vol = vol0 + geo.pitch() * r * mode.amplitude() * (w * t).sin();
            (t, (p.gamma - 1.0) * y[m] / vol, vol)
        },
        &mut progress,
    )
}
