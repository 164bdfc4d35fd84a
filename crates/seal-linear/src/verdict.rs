//! The three-valued stability verdict (docs/theory.md §5).

use serde::Serialize;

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
