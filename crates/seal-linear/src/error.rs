//! The error type of the linear layer.

use seal_flow::{FlowError, ParamError};
use thiserror::Error;

/// Why the harmonic system could not be solved or a seal not evaluated.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum LinearError {
    /// A parameter is NaN, infinite or out of range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The steady state could not be computed.
    #[error(transparent)]
    Flow(#[from] FlowError),
    /// The LU solve produced a non-finite solution or a residual above the
    /// tolerance: the system is singular or too ill-conditioned for these
    /// parameters. faer reports no singularity itself, so this is checked.
    #[error("the harmonic system is singular or ill-conditioned (relative residual {residual:e})")]
    Singular {
        /// The normwise relative residual ‖A x − b‖ / (‖A‖ ‖x‖ + ‖b‖), or ∞.
        residual: f64,
    },
}
