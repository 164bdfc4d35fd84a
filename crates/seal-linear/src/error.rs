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
    /// The work per cycle (or its scale) overflows double precision although
    /// the solve succeeded: the inputs' combination is too extreme.
    #[error("the {quantity} overflows double precision for these inputs")]
    Overflow {
        /// The quantity that overflowed ("work per cycle").
        quantity: &'static str,
    },
    /// A land normal is the zero vector (or has no finite length): it
    /// points nowhere.
    #[error(
        "land_normals: fin {fin}'s normal is the zero vector: give [n_z, n_r] from the tip toward its land (e.g. [0, 1] for a cylindrical land outside)"
    )]
    ZeroNormal {
        /// The fin, 1-based.
        fin: usize,
    },
    /// A tip radius does not leave room for its gap or its step: on a land
    /// inside the tips the land's radius R_j − H_j is not positive, or two
    /// neighbouring tips step by half the mean radius or more.
    #[error("tip_radii: {why}")]
    TipRadii {
        /// What is wrong, in words naming the fin.
        why: String,
    },
    /// The LU solve broke down: a zero pivot, an overflow or a non-finite
    /// input gave a non-finite solution, or the normwise backward error
    /// exceeds [`crate::RESIDUAL_TOL`]. faer reports no singularity itself,
    /// so this is checked after every solve. The test certifies backward
    /// stability, not conditioning: a system that is singular only in exact
    /// arithmetic can still pass it with a very large solution (the seal
    /// system with the default options is never singular: Re of its Schur
    /// complement exceeds h′ ≥ 1).
    #[error("the LU solve of the harmonic system broke down (a zero pivot or an overflow: normwise backward error {residual:e}, limit {limit:e})", limit = crate::RESIDUAL_TOL)]
    Singular {
        /// The normwise relative residual ‖A x − b‖ / (‖A‖ ‖x‖ + ‖b‖), or ∞.
        residual: f64,
    },
}

impl LinearError {
    /// The offending input when the error is an input out of range, here
    /// or in the steady state.
    pub fn param(&self) -> Option<&ParamError> {
        match self {
            LinearError::Param(p) => Some(p),
            LinearError::Flow(f) => f.param(),
            _ => None,
        }
    }
}
