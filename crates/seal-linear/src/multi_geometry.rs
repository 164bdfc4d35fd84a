//! The validated geometry of an N-fin labyrinth (docs/theory.md §8): radius,
//! pitch, a height per cavity and an effective gap per fin, and the fin and
//! cavity positions along the flow.

use crate::error::LinearError;
use seal_flow::ParamError;
use seal_flow::param::check;
use serde::Serialize;
use std::f64::consts::PI;

/// Validated N-fin geometry, metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiGeometry {
    /// Seal radius R, m.
    radius: f64,
    /// Fin pitch L (every cavity's length), m.
    pitch: f64,
    /// Cavity heights s_k, k = 1..N−1, m.
    heights: Vec<f64>,
    /// Effective gaps H_j = C_d·H, j = 1..N (fin 1 on the high-pressure side), m.
    gaps: Vec<f64>,
}

/// Read access to the validated fields.
impl MultiGeometry {
    /// Seal radius R, m.
    #[inline]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Fin pitch L (every cavity's length), m.
    #[inline]
    pub fn pitch(&self) -> f64 {
        self.pitch
    }

    /// Cavity heights s_k, k = 1..N−1, m.
    #[inline]
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }

    /// Effective gaps H_j = C_d·H, j = 1..N (fin 1 on the high-pressure side), m.
    #[inline]
    pub fn gaps(&self) -> &[f64] {
        &self.gaps
    }
}

impl MultiGeometry {
    /// Validates the geometry: at least 2 fins, one height per cavity.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `radius`, `pitch`, `heights` or `gaps`.
    pub fn new(radius: f64, pitch: f64, heights: Vec<f64>, gaps: Vec<f64>) -> Result<Self, LinearError> {
        let radius = check::positive("radius", radius)?;
        let pitch = check::positive("pitch", pitch)?;
        if gaps.len() < 2 {
            return Err(
                ParamError { name: "gaps", value: gaps.len() as f64, range: "a list of at least 2 fins" }.into()
            );
        }
        for &h in &gaps {
            check::positive("gaps", h)?;
        }
        if heights.len() != gaps.len() - 1 {
            return Err(ParamError {
                name: "heights",
                value: heights.len() as f64,
                range: "one height per cavity (one fewer than gaps)",
            }
            .into());
        }
        for &s in &heights {
            check::positive("heights", s)?;
        }
        Ok(Self { radius, pitch, heights, gaps })
    }

    /// Number of fins N.
    pub fn fins(&self) -> usize {
        self.gaps.len()
    }

    /// Number of cavities N − 1.
    pub fn cavities(&self) -> usize {
        self.gaps.len() - 1
    }

    /// Position ξ_j of fin j (1-based) from the seal midpoint along the flow, m.
    pub fn fin_position(&self, j: usize) -> f64 {
        (j as f64 - 1.0 - 0.5 * (self.fins() as f64 - 1.0)) * self.pitch
    }

    /// Midpoint ξ̄_k of cavity k (1-based), m.
    pub fn cavity_midpoint(&self, k: usize) -> f64 {
        0.5 * (self.fin_position(k) + self.fin_position(k + 1))
    }

    /// Seal surface of one cavity S = 2πRL, m².
    pub fn surface(&self) -> f64 {
        2.0 * PI * self.radius * self.pitch
    }
}
