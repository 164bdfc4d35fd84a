//! The three-valued stability verdict (docs/theory.md §5), and the one
//! place a mode's W, its scale, ζ and verdict are formed from W per unit
//! modal amplitude squared.

use crate::mode::Mode;
use serde::Serialize;
use std::f64::consts::PI;

/// The stability verdict of a mode (docs/theory.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// W < 0 beyond rounding: the gas damps the vibration.
    Stable,
    /// |W| at most [`NEUTRAL_RTOL`] of the work scale: no sign can be vouched for.
    Neutral,
    /// W > 0 beyond rounding: the gas feeds the vibration (flutter).
    Unstable,
}

/// The relative tolerance, on the work scale, below which a work per cycle
/// is called neutral (docs/theory.md §5).
pub const NEUTRAL_RTOL: f64 = 1e-12;

impl Verdict {
    /// The verdict of work `w` (J) against its scale (J, ≥ 0): neutral when
    /// |w| ≤ [`NEUTRAL_RTOL`]·scale.
    pub fn of(w: f64, scale: f64) -> Self {
        if w.abs() <= NEUTRAL_RTOL * scale.abs() || w == 0.0 {
            Verdict::Neutral
        } else if w < 0.0 {
            Verdict::Stable
        } else {
            Verdict::Unstable
        }
    }

    /// "stable", "neutral" or "unstable".
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Neutral => "neutral",
            Verdict::Unstable => "unstable",
        }
    }
}

/// W, its scale, the verdict and ζ of one mode (J, J, −, −), for the
/// closed form and the block solve alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Totals {
    /// W = W/Δq² · Δq², J.
    pub(crate) work: f64,
    /// The verdict's scale, J.
    pub(crate) scale: f64,
    /// The verdict of W against its scale, judged per unit amplitude
    /// squared (it stays defined when Δq² underflows).
    pub(crate) verdict: Verdict,
    /// ζ = −W/(4πE) = −(W/Δq²)/(2π I ω²), with the modal inertia or mass.
    pub(crate) damping_ratio: Option<f64>,
}

impl Totals {
    /// The totals of `mode` from its W and work scale per unit modal
    /// amplitude squared (docs/theory.md §5).
    pub(crate) fn of(mode: &Mode, work_unit: f64, scale_unit: f64) -> Self {
        let (dq, w) = (mode.amplitude(), mode.omega());
        Totals {
            work: work_unit * dq * dq,
            scale: scale_unit * dq * dq,
            verdict: Verdict::of(work_unit, scale_unit),
            damping_ratio: mode.modal_inertia().map(|inertia| 0.0 - work_unit / (2.0 * PI * inertia * w * w)),
        }
    }
}
