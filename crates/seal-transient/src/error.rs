//! Why a transient run stops without a result.

use seal_flow::ParamError;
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
        "fin {fin} rubs: its gap {} m closes within the modal amplitude {} (the gap change there reaches the gap): reduce the amplitude", seal_flow::param::show_digits(*.gap, 5), seal_flow::param::show(*.amplitude)
    )]
    Rubbing {
        /// The fin (1 inlet, 2 exit).
        fin: usize,
        /// Its effective gap, m.
        gap: f64,
        /// The modal amplitude (rad for a rotation, the mode's own unit for a
        /// shape).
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
    /// per period than [`TransientSettings::max_steps_per_period`](crate::TransientSettings::max_steps_per_period).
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
    /// [`TransientSettings::max_cycles`](crate::TransientSettings::max_cycles).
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
    /// Newton's method on the period map did not bring the periodicity
    /// residual to the tolerance: no periodic state was found, and no
    /// ratio is given.
    #[error(
        "the periodic state was not found: after {iterations} Newton iterations the periodicity residual is {residual:e}, above {tolerance:e} (the nonlinear response is far from the linear one: lower the amplitude)"
    )]
    NoConvergence {
        /// Newton iterations run.
        iterations: usize,
        /// The periodicity residual asked for.
        tolerance: f64,
        /// The residual reached, relative to the oscillation.
        residual: f64,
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
