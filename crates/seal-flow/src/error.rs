//! The error type of the steady-flow layer.

use crate::param::ParamError;
use crate::roots::RootError;
use thiserror::Error;

/// Why a steady-flow quantity could not be computed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FlowError {
    /// An input is NaN, infinite or outside its physical range (the
    /// heat-capacity ratio not greater than 1, a non-positive gap, area,
    /// pressure or temperature, a pressure ratio not greater than 1).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The exit pressure is not below the supply total pressure, so the seal
    /// has no forward flow.
    #[error("pe = {} Pa must be below p0 = {} Pa (forward flow needs p0/pe > 1)", crate::param::show(*.pe), crate::param::show(*.p0))]
    NoForwardFlow {
        /// Supply total pressure, Pa.
        p0: f64,
        /// Exit static pressure, Pa.
        pe: f64,
    },
    /// A derived steady-state quantity (cavity density, pressure, speed of
    /// sound, leakage) is not a finite positive number although every input
    /// is in range: their combination (say p0 = 1e300 Pa with r_gas =
    /// 1e-300 J/(kg K)) overflows or underflows double precision.
    #[error("the steady state has {quantity} = {shown} {unit}: the inputs overflow or underflow double precision (check p0, t0, r_gas, the gaps and the radius or tip radii)", shown = crate::param::show(*value))]
    Overflow {
        /// The derived quantity's name (`"rho_c"`).
        quantity: &'static str,
        /// Its value (infinite, zero or not a number).
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A fitted correlation evaluated where it means nothing: at fin `fin`
    /// (1-based) the tip width over the clearance `w_over_c` gives a
    /// `quantity` (`"C_d"`, `"mu"`, `"kappa"`) of `value`, outside `limit`
    /// (docs/theory.md §13). Outside its fitted range the Laby3 polynomial
    /// turns C_d above 1 and κ negative, so that opening a clearance would
    /// shrink the gap and every verdict flip.
    #[error("fin {fin}: w/c = {} gives {quantity} = {}, which must be {limit}: the {correlation} correlation means nothing there", crate::param::show_digits(*.w_over_c, 5), crate::param::show_digits(*.value, 5))]
    Correlation {
        /// The fin, 1-based (fin 1 on the high-pressure side).
        fin: usize,
        /// Its tip width over its clearance, w/c.
        w_over_c: f64,
        /// The correlation: `"Laby3"` or `"Vermes"`.
        correlation: &'static str,
        /// What it gave: `"C_d"`, `"mu"` or `"kappa"`.
        quantity: &'static str,
        /// The value it gave.
        value: f64,
        /// The range the value must lie in, in words.
        limit: &'static str,
    },
    /// The steady-state root solve failed; this indicates extreme inputs
    /// (for example γ within 1e-12 of 1) where double precision runs out.
    #[error("steady-state solve failed: {0}")]
    Solve(#[from] RootError),
}

impl FlowError {
    /// The offending input when the error is an input out of range.
    pub fn param(&self) -> Option<&ParamError> {
        match self {
            FlowError::Param(p) => Some(p),
            _ => None,
        }
    }
}
