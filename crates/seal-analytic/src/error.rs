//! The error type of the closed-form layer.

use seal_flow::ParamError;
use seal_flow::roots::RootError;
use thiserror::Error;

/// Why a closed form or stability limit could not be evaluated.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AnalyticError {
    /// A parameter is NaN, infinite or out of range (Ω ≤ 0, St ≤ 0,
    /// h′ < 1, γ ≤ 1, ẽh′ not finite, k ≤ 0).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// Refining a bracketed critical Strouhal number failed.
    #[error("critical-St root solve failed: {0}")]
    Root(#[from] RootError),
    /// The result is too large to represent in double precision (for
    /// example |ẽh′| near 1e308); no NaN is ever returned instead.
    #[error("the result of {what} overflows double precision for these parameters")]
    Overflow {
        /// The quantity that overflowed.
        what: &'static str,
    },
}

impl AnalyticError {
    /// The offending input when the error is an input out of range.
    pub fn param(&self) -> Option<&ParamError> {
        match self {
            AnalyticError::Param(p) => Some(p),
            _ => None,
        }
    }
}
