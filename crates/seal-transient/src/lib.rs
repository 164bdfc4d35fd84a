//! # seal-transient: the cavity's nonlinear equations integrated in time
//!
//! The paper checks its model against linearised CFD; this crate checks the
//! linear chain (h′, Eq. 13, the signs, Eq. 32–33) against the model's own
//! nonlinear equations (docs/theory.md §7), per unit circumferential length, with
//! V(z, t) = sL + L r θ, A1 = H1 + (r + L/2)θ, A2 = H2 + (r − L/2)θ and
//! θ = Δθ sin(ωt + ND z/R):
//!
//! ```text
//! ∂(ρV)/∂t         + ∂(ρ v V)/∂z       = ṁ1 − ṁ2
//! ∂(pV)/∂t /(γ−1)  + ∂(ρ v c_pT V)/∂z  = ṁ1 c_p T0 − ṁ2 c_p T − p ∂V/∂t
//! ∂v/∂t + v ∂v/∂z + (1/ρ) ∂p/∂z        = 0      (or −ṁ1 v/(ρV) with the through-flow momentum exchange)
//! ṁ1 = A1 P0 f(P0/p)/√(R_g T0),   ṁ2 = A2 p f(p/p_e)/√(R_g T0)   (√(R_g T) with the exit-temperature option)
//! ```
//!
//! - ND = 0: the z-terms vanish and the state is two ODEs (ρV, pV).
//! - ND ≥ 1: one circumferential wavelength Λ = 2πR/ND, periodic, with
//!   [`TransientSettings::points_per_wavelength`] Fourier collocation points
//!   (spectral differentiation: exact for the first harmonic that the linear
//!   response holds; 32 points resolve harmonics up to 15, far beyond the
//!   O(Δθ²) second harmonic).
//! - Time: the classical fourth-order Runge–Kutta scheme with a fixed step,
//!   the larger of [`TransientSettings::steps_per_period`] per period and the
//!   acoustic CFL limit Δt ≤ 2.5/(a k_max) of the spectral operator
//!   (k_max = π M/Λ). The work W = ∮∫ (p − p_c) ∂V/∂t dz dt is integrated as
//!   an extra state, so it has the same fourth-order accuracy.
//! - Started from the steady state; run cycle by cycle until the relative
//!   change of W from one cycle to the next is below
//!   [`TransientSettings::tolerance`] (transients decay on the discharge
//!   time Ω/ω).
//!
//! W/Δθ² converges to the linear layer's W as Δθ → 0 with an O(Δθ²) error
//! (W is even in Δθ: a sign change of Δθ is a half-period shift).
//!
//! Cavity swirl (docs/theory.md §9): the run is in the frame of the vibrating
//! part with θ = Δθ sin(ωt − ND z/R) and v = U + v′, started from v = U. With
//! U ≠ 0 the energy equation is the internal-energy form
//! ∂E/∂t + ∂(Ev)/∂z + p [∂V/∂t + ∂(vV)/∂z] = ṁ1 c_p T0 − ṁ2 c_p T (the §7
//! form drops v V ∂p/∂z, which is first order once U ≠ 0) and the exchange
//! drives v toward U. At U = 0 the §7 form is kept (the two differ at
//! O(Δθ²)), so results without swirl are unchanged.
//!
//! For ND ≥ 1 without the through-flow momentum exchange nothing damps the
//! mean swirl: the second-order mean of −(1/ρ) ∂p/∂z drives it secularly,
//! and no periodic state exists. After every step the run therefore holds
//! the wavelength-mean of v at U; with the exchange the mean swirl relaxes
//! to U by itself and is left alone. This touches W only at O(Δθ²)
//! relative, the order of the nonlinear error itself.
//!
//! A gap that closes (A_j ≤ 0, rubbing), reverse flow through a fin, or a
//! non-finite state stops the run with an error, never NaN.

use seal_flow::ParamError;
use seal_linear::{Mode, Seal};
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Why a transient run stopped without a result.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum TransientError {
    /// A setting is out of range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A fin gap closes during the cycle: the seal rubs.
    #[error(
        "fin {fin} rubs: its gap {gap:e} m closes at amplitude {amplitude:e} rad (needs |theta (r - xi)| < gap; reduce the amplitude)"
    )]
    Rubbing {
        /// The fin (1 inlet, 2 exit).
        fin: usize,
        /// Its effective gap, m.
        gap: f64,
        /// The amplitude, rad.
        amplitude: f64,
    },
    /// The cavity pressure left (p_e, P0): the flow through a fin reversed.
    #[error(
        "the flow through a fin reversed at t = {time:e} s (cavity pressure {pressure:e} Pa outside (pe, p0)); reduce the amplitude"
    )]
    ReverseFlow {
        /// When, s.
        time: f64,
        /// The cavity pressure, Pa.
        pressure: f64,
    },
    /// The state became non-finite.
    #[error("the integration diverged at t = {time:e} s")]
    Diverged {
        /// When, s.
        time: f64,
    },
    /// The acoustic CFL limit of a travelling wave asks for more time steps
    /// per period than [`TransientSettings::max_steps_per_period`].
    #[error(
        "ND {nd} needs {steps} time steps per period (acoustic CFL limit), above the limit of {limit}: the nonlinear run would take minutes; use a lower ND or the linear model"
    )]
    TooManySteps {
        /// The nodal diameter.
        nd: u32,
        /// The steps per period the CFL limit asks for.
        steps: usize,
        /// The limit.
        limit: usize,
    },
    /// The start-up transient decays on the discharge time Ω/ω, so a large Ω
    /// needs about Ω ln(1/tolerance)/(2π) cycles to settle, more than
    /// [`TransientSettings::max_cycles`].
    #[error(
        "Omega = {omega:.4e} needs about {cycles:.0} cycles to settle, above the limit of {limit}: the nonlinear run would not finish; lower the frequency or use the linear model"
    )]
    TooManyCycles {
        /// The largest cavity Ω.
        omega: f64,
        /// The estimated cycles.
        cycles: f64,
        /// The limit.
        limit: usize,
    },
    /// W did not settle within the cycle limit.
    #[error(
        "W per cycle did not settle to {tolerance:e} within {cycles} cycles (last change {change:e}); an amplitude near the 1e-8 rad floor or an Omega near the cycle limit settles slowest"
    )]
    NoConvergence {
        /// Cycles run.
        cycles: usize,
        /// The tolerance.
        tolerance: f64,
        /// The last relative change.
        change: f64,
    },
}

impl TransientError {
    /// The offending setting when the error is an input out of range.
    pub fn param(&self) -> Option<&ParamError> {
        match self {
            TransientError::Param(p) => Some(p),
            _ => None,
        }
    }
}

/// Numerical settings of a transient run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientSettings {
    /// Exit flow with √(R_g T) (docs/theory.md §3 option).
    pub exit_temperature: bool,
    /// Through-flow momentum exchange −ṁ1 v/(ρV) (docs/theory.md §7 option).
    pub throughflow_momentum: bool,
    /// Collocation points per wavelength for ND ≥ 1 (even, ≥ 4).
    pub points_per_wavelength: usize,
    /// Minimum time steps per period (the CFL limit may ask for more).
    pub steps_per_period: usize,
    /// Relative cycle-to-cycle change of W at which the run stops.
    pub tolerance: f64,
    /// The most cycles run.
    pub max_cycles: usize,
    /// The most time steps per period that a run may need (≥
    /// `steps_per_period`). For ND ≥ 1 the acoustic CFL limit asks for
    /// steps in proportion to ND/ω; past this limit the run is refused with
    /// [`TransientError::TooManySteps`] rather than left running for
    /// minutes. The default, 20 000, is ~15 s for a run converging in ~25
    /// cycles on a 2 GHz core (ND ≈ 2200 for the paper seal at 2450 Hz).
    pub max_steps_per_period: usize,
}

impl TransientSettings {
    /// Checks the numerical settings.
    ///
    /// # Errors
    /// [`TransientError::Param`] naming `points_per_wavelength` (even,
    /// ≥ 4), `steps_per_period` (≥ 16), `tolerance` (finite, > 0),
    /// `max_cycles` (≥ 2) or `max_steps_per_period` (≥ `steps_per_period`).
    pub fn validate(&self) -> Result<(), TransientError> {
        let bad = |name, value: usize, range| Err(ParamError { name, value: value as f64, range }.into());
        if self.points_per_wavelength < 4 || self.points_per_wavelength % 2 == 1 {
            return bad("points_per_wavelength", self.points_per_wavelength, "an even integer >= 4");
        }
        if self.steps_per_period < 16 {
            return bad("steps_per_period", self.steps_per_period, ">= 16");
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(ParamError { name: "tolerance", value: self.tolerance, range: "finite and > 0" }.into());
        }
        if self.max_cycles < 2 {
            return bad("max_cycles", self.max_cycles, ">= 2");
        }
        if self.max_steps_per_period < self.steps_per_period {
            return bad("max_steps_per_period", self.max_steps_per_period, ">= steps_per_period");
        }
        Ok(())
    }
}

impl Default for TransientSettings {
    fn default() -> Self {
        Self {
            exit_temperature: false,
            throughflow_momentum: false,
            points_per_wavelength: 32,
            steps_per_period: 400,
            tolerance: 1e-7,
            max_cycles: 2000,
            max_steps_per_period: 20_000,
        }
    }
}

/// The result of a transient run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientResult {
    /// Work done by the gas on the seal over the last cycle, J (whole circumference).
    pub work_per_cycle: f64,
    /// Cycles run.
    pub cycles: usize,
    /// W of every cycle, J.
    pub history: Vec<f64>,
    /// Time steps per period used.
    pub steps_per_period: usize,
    /// Over the last cycle at z = 0: (t s, cavity pressure Pa, volume per unit length m²).
    pub last_cycle: Vec<(f64, f64, f64)>,
}

/// The fixed data of one run.
struct Problem {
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

/// Fourier spectral differentiation on m equispaced points of a period Λ.
fn fourier_matrix(m: usize, period: f64) -> Vec<f64> {
    let h = 2.0 * PI / m as f64;
    let scale = 2.0 * PI / period;
    let mut d = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..m {
            if i != j {
                let di = i as f64 - j as f64;
                let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
                d[i * m + j] = scale * 0.5 * sign / (0.5 * di * h).tan();
            }
        }
    }
    d
}

fn derivative(d: &[f64], m: usize, u: &[f64], out: &mut [f64]) {
    for i in 0..m {
        let row = &d[i * m..(i + 1) * m];
        out[i] = row.iter().zip(u).map(|(a, b)| a * b).sum();
    }
}

impl Problem {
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
            let a1 = self.h1 + (self.r + self.half_pitch) * theta;
            let a2 = self.h2 + (self.r - self.half_pitch) * theta;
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
            dy[i] = m1 - m2;
            dy[m + i] = m1 * cp * self.t0 - m2 * cp * temp - p * dvol;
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
/// `max_steps_per_period`, [`TransientError::Param`] for bad settings.
///
/// # Examples
/// ```
/// use seal_flow::{Gas, OperatingPoint};
/// use seal_linear::{Barotropy, Mode, Options, Seal, SealGeometry};
/// use seal_transient::{TransientSettings, simulate};
/// let geo = SealGeometry::new(0.12, 7.9e-3, 5e-3, 1e-4, 1e-4).unwrap();
/// let seal = Seal::new(Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap(), geo).unwrap();
/// let mode = Mode::new(2450.0, 0, 3.95e-3, 1e-5, None).unwrap();
/// let nonlinear = simulate(&seal, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
/// let linear = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
/// assert!((nonlinear / linear - 1.0).abs() < 2e-5);
/// ```
pub fn simulate(seal: &Seal, mode: &Mode, settings: &TransientSettings) -> Result<TransientResult, TransientError> {
    simulate_with_progress(seal, mode, settings, |_| {})
}

/// [`simulate`], calling `progress(cycle)` after every cycle.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_with_progress(
    seal: &Seal,
    mode: &Mode,
    settings: &TransientSettings,
    mut progress: impl FnMut(usize),
) -> Result<TransientResult, TransientError> {
    let geo = seal.geometry();
    let s = seal.steady();
    settings.validate()?;
    check_settles(mode, seal.groups(mode).omega, settings)?;
    let half = 0.5 * geo.pitch();
    let r = torsion_centre(mode)?;
    let swirl = seal.swirl();
    for (fin, gap, arm) in [(1, geo.gap_inlet(), r + half), (2, geo.gap_exit(), r - half)] {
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
    let cfl_steps = if nd == 0 { 0 } else { (period * (s.a_c * 1.2 + swirl.abs()) * k_max / 2.5).ceil() as usize };
    let steps = settings.steps_per_period.max(cfl_steps);
    if steps > settings.max_steps_per_period {
        return Err(TransientError::TooManySteps { nd, steps, limit: settings.max_steps_per_period });
    }
    let p = Problem {
        gamma: seal.gas().gamma(),
        r_gas: seal.gas().r_gas(),
        p0: seal.operating().p0,
        t0: seal.operating().t0,
        pe: seal.operating().pe,
        p_c: s.p_c,
        h1: geo.gap_inlet(),
        h2: geo.gap_exit(),
        half_pitch: half,
        pitch: geo.pitch(),
        height: geo.height(),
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
    let vol0 = geo.height() * geo.pitch();
    let mut y = vec![0.0; n];
    for i in 0..m {
        y[i] = s.rho_c * vol0;
        y[m + i] = s.p_c * vol0 / (p.gamma - 1.0);
        y[2 * m + i] = swirl;
    }
    let dt = period / steps as f64;
    let mut scratch = [vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]];
    let circumference_factor = if nd == 0 { 2.0 * PI * geo.radius() } else { f64::from(nd) };
    let remove_mean_swirl = m > 1 && !settings.throughflow_momentum;
    run_cycles(
        &mut y,
        Schedule { steps, dt, work_index: 3 * m, scale: circumference_factor },
        settings,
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

/// The time grid of a run: steps per period, the step, and where W lives in
/// the state with the factor that turns it into joules per cycle.
#[derive(Debug, Clone, Copy)]
struct Schedule {
    steps: usize,
    dt: f64,
    work_index: usize,
    scale: f64,
}

/// Integrates `y` cycle by cycle with classical RK4 until the work per cycle
/// (state `work_index`, reset each cycle, times `scale`) changes by less
/// than the tolerance; `after_step` may project the state, `record` gives
/// (t, p, V) for the last-cycle history.
fn run_cycles(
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

/// The chained nonlinear cavities of an N-fin labyrinth at ND = 0 (docs/theory.md
/// §8 with the §7 equations cavity by cavity): per cavity k the two ODEs
///
/// ```text
/// d(ρ_k V_k)/dt        = ṁ_k − ṁ_{k+1}
/// d(p_k V_k)/dt /(γ−1) = ṁ_k c_p T_{k−1} − ṁ_{k+1} c_p T_k − p_k dV_k/dt
/// ṁ_j = A_j p_{j−1} f(p_{j−1}/p_j)/√(R_g T0)     (√(R_g T_{j−1}) with the exit-temperature option)
/// ```
///
/// with p_0 = P0, T_0 = T0, p_N = p_e, V_k = s_k L + Im(δA_k Δq e^{iωt}) and
/// A_j = H_j + Im(δH_j Δq e^{iωt}) (docs/theory.md §10; a rigid rotation is
/// δH_j = r − ξ_j, δA_k = L (r − ξ̄_k) with Δq = Δθ). Integrated like
/// [`simulate`]; returns W summed over the cavities (J). Only ND = 0 is
/// supported here.
///
/// # Errors
/// As [`simulate`]; [`TransientError::Param`] for ND ≠ 0.
pub fn simulate_multi(
    seal: &seal_linear::MultiSeal,
    mode: &Mode,
    settings: &TransientSettings,
) -> Result<TransientResult, TransientError> {
    if mode.nodal_diameter() != 0 {
        return Err(ParamError {
            name: "nd",
            value: f64::from(mode.nodal_diameter()),
            range: "0 (the chained N-fin simulation is ND 0 only)",
        }
        .into());
    }
    settings.validate()?;
    check_settles(mode, seal.omegas(mode.omega()).into_iter().fold(0.0, f64::max), settings)?;
    let geo = seal.geometry();
    let (nf, nc) = (geo.fins(), geo.cavities());
    // Per fin the gap change and per cavity the volume change per unit
    // modal amplitude as (in phase with sin ωt, with cos ωt): the rigid
    // rotation δH_j = r − ξ_j, δA_k = L (r − ξ̄_k), or the general shape
    // (docs/theory.md §10: A_j = H_j + Im(δH_j Δq e^{iωt})).
    let (gap_change, area_change): (Vec<Phasor>, Vec<Phasor>) = match mode.shape() {
        seal_linear::Shape::Torsion { centre: r } => (
            (1..=nf).map(|j| (r - geo.fin_position(j), 0.0)).collect(),
            (1..=nc).map(|k| (geo.pitch() * (r - geo.cavity_midpoint(k)), 0.0)).collect(),
        ),
        seal_linear::Shape::General(sh) => {
            if sh.gap_change().len() != nf {
                return Err(ParamError {
                    name: "gap_change",
                    value: sh.gap_change().len() as f64,
                    range: "one value per fin of the seal",
                }
                .into());
            }
            (
                sh.gap_change().iter().map(|z| (z.re, z.im)).collect(),
                sh.area_change().iter().map(|z| (z.re, z.im)).collect(),
            )
        }
    };
    let dq = mode.amplitude();
    for (j, &(re, im)) in gap_change.iter().enumerate() {
        if dq * re.hypot(im) >= geo.gaps()[j] {
            return Err(TransientError::Rubbing { fin: j + 1, gap: geo.gaps()[j], amplitude: dq });
        }
    }
    let g = seal.gas().gamma();
    let rg = seal.gas().r_gas();
    let (p0, t0, pe) = (seal.operating().p0, seal.operating().t0, seal.operating().pe);
    let orifice = *seal.gas().orifice();
    let cp = g * rg / (g - 1.0);
    let w = mode.omega();
    let period = 2.0 * PI / w;
    let steps = settings.steps_per_period;
    let dt = period / steps as f64;
    let vol0: Vec<f64> = geo.heights().iter().map(|s| s * geo.pitch()).collect();
    // Im((re + i im) Δq e^{iωt}) and its time derivative.
    let swing = |(re, im): (f64, f64), t: f64| dq * (re * (w * t).sin() + im * (w * t).cos());
    let rate = |(re, im): (f64, f64), t: f64| dq * w * (re * (w * t).cos() - im * (w * t).sin());
    let rhs = |t: f64, y: &[f64], dy: &mut [f64]| -> Result<(), TransientError> {
        let mut dw = 0.0;
        // Upstream state of fin j: (p, T) of cavity j − 1, the plenum for
        // j = 1; t_prev is the temperature of the region upstream of that.
        let (mut p_up, mut t_up, mut t_prev) = (p0, t0, t0);
        let mut m_in = 0.0;
        for j in 0..nf {
            let (p_dn, t_dn) = if j < nc {
                let vol = vol0[j] + swing(area_change[j], t);
                let rho = y[2 * j] / vol;
                let p = (g - 1.0) * y[2 * j + 1] / vol;
                if !(rho.is_finite() && p.is_finite()) {
                    return Err(TransientError::Diverged { time: t });
                }
                (p, p / (rho * rg))
            } else {
                (pe, t_up)
            };
            if p_up.is_nan() || p_dn.is_nan() || p_up <= p_dn {
                return Err(TransientError::ReverseFlow { time: t, pressure: p_dn });
            }
            let a = geo.gaps()[j] + swing(gap_change[j], t);
            let rt = if settings.exit_temperature { rg * t_up } else { rg * t0 };
            let m = a * p_up * orifice.f(p_up / p_dn).unwrap_or(0.0) / rt.sqrt();
            if j > 0 {
                // Cavity k = j − 1 (0-based), upstream of fin j, receives m_in at
                // its upstream temperature and loses m at its own.
                let k = j - 1;
                let dvol = rate(area_change[k], t);
                dy[2 * k] = m_in - m;
                dy[2 * k + 1] = m_in * cp * t_prev - m * cp * t_up - p_up * dvol;
                dw += (p_up - seal.cavity_pressures()[k]) * dvol;
            }
            m_in = m;
            p_up = p_dn;
            t_prev = t_up;
            t_up = t_dn;
        }
        dy[2 * nc] = dw;
        Ok(())
    };
    let n = 2 * nc + 1;
    let mut y = vec![0.0; n];
    for k in 0..nc {
        y[2 * k] = seal.cavity_densities()[k] * vol0[k];
        y[2 * k + 1] = seal.cavity_pressures()[k] * vol0[k] / (g - 1.0);
    }
    run_cycles(
        &mut y,
        Schedule { steps, dt, work_index: 2 * nc, scale: 2.0 * PI * geo.radius() },
        settings,
        rhs,
        |_| {},
        |t, y| {
            let vol = vol0[0] + swing(area_change[0], t);
            (t, (g - 1.0) * y[1] / vol, vol)
        },
        &mut |_| {},
    )
}

/// A real amplitude pair (in phase with sin ωt, with cos ωt) per unit modal
/// amplitude: Im((re + i im) e^{iωt}) = re sin ωt + im cos ωt.
type Phasor = (f64, f64);

/// The smallest modal amplitude the nonlinear run accepts: below it the
/// cycle-to-cycle change of W is rounding of the pressure state (relative
/// 1e-16 against a perturbation ~ F_a Δθ) and never settles to the tolerance.
pub const MIN_AMPLITUDE: f64 = 1e-8;

/// Refuses, before any step, a run that cannot settle: an amplitude below
/// [`MIN_AMPLITUDE`] or an Ω whose start-up transient outlasts `max_cycles`.
fn check_settles(mode: &Mode, omega: f64, settings: &TransientSettings) -> Result<(), TransientError> {
    if mode.amplitude() < MIN_AMPLITUDE {
        return Err(ParamError {
            name: "amplitude",
            value: mode.amplitude(),
            range: ">= 1e-8 for the nonlinear run (rounding swamps smaller cycles; the linear W needs no amplitude)",
        }
        .into());
    }
    let cycles = omega * (1.0 / settings.tolerance).ln() / (2.0 * PI);
    if cycles.is_nan() || cycles > settings.max_cycles as f64 {
        return Err(TransientError::TooManyCycles { omega, cycles, limit: settings.max_cycles });
    }
    Ok(())
}

/// The torsion centre of a rigid-rotation mode; the nonlinear equations here
/// are written for a rigid rotation.
fn torsion_centre(mode: &Mode) -> Result<f64, TransientError> {
    mode.torsion_centre().ok_or_else(|| {
        ParamError { name: "shape", value: 0.0, range: "a rigid rotation about a torsion centre (the nonlinear check)" }
            .into()
    })
}
