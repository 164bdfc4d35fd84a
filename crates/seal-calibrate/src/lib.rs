//! # seal-calibrate: the steady flow matched to measured data
//!
//! One job: the inverse of seal-flow's steady state (docs/theory.md §16).
//! Given measured operating points — supply and exit pressure, supply
//! temperature, the leakage and some or all cavity pressures, optionally
//! with their standard deviations and a clearance set — it finds the
//! effective gaps, or the discharge model's parameters, that reproduce
//! them:
//!
//! - [`direct_gaps`]: at one point with every pressure and the leakage, the
//!   orifice equation solved for each gap,
//!   H_j = ṁ √(R_g T0)/(2π R_j p_{j−1} f(p_{j−1}/p_j));
//! - [`fit`]: over several points (or missing measurements), least squares
//!   on ln p_k and ln ṁ by Levenberg–Marquardt (the `levenberg-marquardt`
//!   crate) for per-fin gaps, a constant C_d per fin, or one scale on the
//!   Laby3 C_d ([`Unknowns`]), with the parameters' standard errors and
//!   correlations (from the Jacobian: known errors when the data give
//!   standard deviations, the residual variance otherwise), every residual,
//!   the condition of the problem, and [`CalibrationError::Unidentifiable`]
//!   where the data cannot tell parameters apart (C_d and μ, always);
//! - [`kappa_from_sets`]: κ_j = d ln H_j/d ln c_j from gaps fitted at two or
//!   more clearance sets, which no data at one clearance contain, and
//!   [`kappa_std_errors`] its standard error from the sets' fits.
//!
//! The forward model is [`seal_flow::SteadyLabyrinth`] (straight or
//! stepped, [`Forward`]); the drawing's correlations are seal-flow's
//! [`seal_flow::discharge`].

mod data;
mod direct;
mod fit;
mod model;

pub use data::{Point, check_points};
pub use direct::{direct_gaps, kappa_from_sets, kappa_std_errors};
pub use fit::{Fit, Residual, fit};
pub use model::{Drawn, Forward, Unknowns};

use seal_flow::FlowError;

/// Why a calibration could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrationError {
    /// A measurement is not usable: row `row` (1-based, the data's own
    /// numbering), column `column`.
    #[error("row {row}, column {column}: {why}")]
    Data {
        /// The row, 1-based.
        row: usize,
        /// The column's name (`p0`, `m_dot`, `p2`, `sd_p1`, `c3`).
        column: String,
        /// What is wrong and what would do.
        why: String,
    },
    /// Fewer measurements than parameters.
    #[error("{data} measurements cannot fix {parameters} parameters: give more points or pressures, or fit fewer")]
    TooFewData {
        /// Measurements given.
        data: usize,
        /// Parameters asked for.
        parameters: usize,
    },
    /// The data cannot tell these parameters apart: the Jacobian of the
    /// residuals has a direction in which they move together without
    /// changing any prediction.
    #[error(
        "the data cannot identify {} apart (condition number {condition:.3e}): steady pressures and leakage fix their combination only{}",
        parameters.join(", "),
        if parameters.iter().any(|p| p.starts_with("mu")) { " (H = C_d mu c: the product C_d mu, never C_d and mu apart)" } else { "" }
    )]
    Unidentifiable {
        /// The parameters that move together.
        parameters: Vec<String>,
        /// σ_max/σ_min of the weighted Jacobian.
        condition: f64,
    },
    /// The steady state could not be solved at some parameters.
    #[error(transparent)]
    Flow(#[from] FlowError),
    /// Levenberg–Marquardt stopped without a minimum.
    #[error("the least-squares fit did not converge ({0})")]
    NoConvergence(String),
}

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
