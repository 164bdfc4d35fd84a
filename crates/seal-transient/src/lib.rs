//! # seal-transient: the cavities' nonlinear equations at their periodic state
//!
//! Two ways to the same periodic state, each the other's check:
//! [`simulate_wave`] for N fins at any ND (collocation in the phase of the
//! travelling wave, docs/theory.md §7; any geometry, shape, swirl and
//! option the linear model takes but honeycomb cells), and the time-domain
//! runs below, [`simulate`] for two fins at any ND and [`simulate_multi`]
//! for N fins at ND 0 (cells included), which integrate in time and shoot
//! for the periodic orbit. The time-domain equations of the two-fin cavity:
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
//! - The periodic state found directly (docs/theory.md §7): a few cycles
//!   from the steady state give the guess, then Newton–Krylov on the period
//!   map Φ(x) = x (each Jacobian–vector product one extra period, each
//!   Newton step by GMRES) to a periodicity residual of
//!   [`TransientSettings::tolerance`] relative to the oscillation (or
//!   rounding's floor); the result reports the residual, the Newton
//!   iterations and W's time-integration error from twice the steps.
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

use cycles::{Schedule, run_cycles};
use seal_flow::ParamError;
use seal_linear::Mode;
use std::f64::consts::PI;

mod chain;
mod cycles;
mod error;
mod settings;
mod two_fin;
mod wave;

pub use chain::{simulate_multi, simulate_multi_with_gaps};
pub use wave::simulate_wave;

/// A fin's gap A_j(t) from its linear swing (see [`simulate_multi_with_gaps`]).
pub type GapLaw<'a> = dyn Fn(usize, f64) -> Option<f64> + Sync + 'a;
pub use error::TransientError;
pub use settings::{Method, TransientResult, TransientSettings};
pub use two_fin::{simulate, simulate_with_gaps, simulate_with_progress};

/// A real amplitude pair (in phase with sin ωt, with cos ωt) per unit modal
/// amplitude: Im((re + i im) e^{iωt}) = re sin ωt + im cos ωt.
type Phasor = (f64, f64);

/// The mass and energy sources of one lumped cavity, the paper's Appendix A
/// tank equations (Eq. A.1) with an inlet and an exit at once (docs/theory.md
/// §7): (d(ρV)/dt, d(pV/(γ−1))/dt) for an inflow `m_in` (kg/s) of
/// stagnation temperature `t_in` (its total enthalpy c_p T_in), an outflow
/// `m_out` leaving at the cavity's own temperature `t_cavity` (the cavity's
/// kinetic energy neglected), pressure `p` and volume rate `dvol` (the
/// −p dV/dt work). Discharging alone it keeps p/ρ^γ constant (Eq. A.3);
/// charging alone, p − (γ−1)c_p T_in ρ (Eq. A.6): both are tested.
#[inline]
pub fn cavity_sources(m_in: f64, t_in: f64, m_out: f64, t_cavity: f64, cp: f64, p: f64, dvol: f64) -> (f64, f64) {
    (m_in - m_out, m_in * cp * t_in - m_out * cp * t_cavity - p * dvol)
}

/// The smallest modal amplitude the nonlinear run accepts: below it the
/// cycle-to-cycle change of W is rounding of the pressure state (relative
/// 1e-16 against a perturbation ~ F_a Δθ) and never settles to the tolerance.
pub const MIN_AMPLITUDE: f64 = 1e-8;

/// Refuses, before any step, a run that cannot settle: an amplitude below
/// [`MIN_AMPLITUDE`] or an Ω whose start-up transient outlasts `max_cycles`.
fn check_settles(mode: &Mode, omega: f64, settings: &TransientSettings) -> Result<(), TransientError> {
    check_amplitude(mode)?;
    // The start-up cycles decay on the discharge time Ω/ω to the change at
    // which Newton takes over.
    let cycles = omega * (1.0 / cycles::WARM_UP_CHANGE).ln() / (2.0 * PI);
    if cycles.is_nan() || cycles > settings.max_cycles as f64 {
        return Err(TransientError::TooManyCycles { omega, cycles, limit: settings.max_cycles });
    }
    Ok(())
}

/// Refuses an amplitude below [`MIN_AMPLITUDE`].
fn check_amplitude(mode: &Mode) -> Result<(), TransientError> {
    if mode.amplitude() < MIN_AMPLITUDE {
        return Err(ParamError {
            name: "amplitude",
            value: mode.amplitude(),
            range: ">= 1e-8 for the nonlinear run (rounding swamps smaller cycles; the linear W needs no amplitude)",
        }
        .into());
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

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
