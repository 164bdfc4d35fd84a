//! The critical swirl of a mode (docs/theory.md §9): every uniform cavity
//! swirl U, |U| ≤ 2 a_c, at which the work per cycle changes sign.
//!
//! W(U) = 0 where the wave is frozen in the gas (U = ωR/ND: exact) and where
//! the Doppler-shifted St_f crosses the critical St of §5. The roots are
//! found by scanning W over [−2a_c, 2a_c], bracketing each sign change and
//! refining it with Brent's method.

use crate::cavity::{Barotropy, Options};
use crate::error::LinearError;
use crate::labyrinth::{Labyrinth, MultiWorkspace};
use crate::mode::Mode;
use crate::two_fin::Seal;
use crate::verdict::Verdict;
use seal_flow::FlowError;
use seal_flow::roots::sign_changes;

/// The scan covers |U| ≤ this multiple of a_c.
pub const CRITICAL_SWIRL_MACH_MAX: f64 = 2.0;
/// Scan intervals over [−2a_c, 2a_c]: sign changes closer than 4a_c/1600
/// (about 0.9 m/s for air at 300 K) are not resolved.
pub const CRITICAL_SWIRL_SCAN: usize = 1600;
/// Relative tolerance of each refined root.
pub const CRITICAL_SWIRL_RTOL: f64 = 1e-12;

/// The scan of W(U); `w` gives the work per cycle (J) and its verdict. A
/// neutral W (zero to rounding, docs/theory.md §5) counts as an exact zero,
/// so rounding noise is not taken for sign changes; a W that is neutral at
/// every scanned swirl (no forcing at all: W ≡ 0) has no critical swirl and
/// gives an empty list.
fn scan<F: FnMut(f64) -> Result<(f64, Verdict), LinearError>>(
    mut w: F,
    a_c: f64,
    frozen: Option<f64>,
) -> Result<Vec<f64>, LinearError> {
    let lim = CRITICAL_SWIRL_MACH_MAX * a_c;
    let n = CRITICAL_SWIRL_SCAN;
    let grid: Vec<f64> = (0..=n).map(|i| -lim + 2.0 * lim * i as f64 / n as f64).collect();
    // A failed solve becomes NaN for the scan and is reported here.
    let mut failed = None;
    let mut signal = false;
    let f = |u: f64| match w(u) {
        Ok((_, Verdict::Neutral)) => 0.0,
        Ok((work, _)) => {
            signal = true;
            work
        }
        Err(e) => {
            failed = Some(e);
            f64::NAN
        }
    };
    let roots = sign_changes(f, &grid, frozen, CRITICAL_SWIRL_RTOL);
    if let Some(e) = failed {
        return Err(e);
    }
    let roots = roots.map_err(FlowError::Solve)?;
    Ok(if signal { roots } else { Vec::new() })
}

impl Seal {
    /// Every uniform cavity swirl U (m/s, relative to the vibrating part,
    /// |U| ≤ 2a_c) at which the work per cycle of `mode` changes sign,
    /// sorted; empty for ND 0.
    ///
    /// # Errors
    /// A solve that fails at a scanned swirl.
    pub fn critical_swirl(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<Vec<f64>, LinearError> {
        if mode.nodal_diameter() == 0 {
            return Ok(Vec::new());
        }
        let frozen = mode.omega() * self.geometry().radius() / f64::from(mode.nodal_diameter());
        scan(
            |u| self.with_swirl(u)?.evaluate(mode, barotropy, options).map(|r| (r.work_per_cycle, r.verdict)),
            self.steady().a_c,
            Some(frozen),
        )
    }
}

impl Labyrinth {
    /// Every uniform cavity swirl U (m/s, relative to the vibrating part,
    /// |U| ≤ 2a_c) at which the work per cycle of `mode` changes sign, the
    /// same swirl in every cavity, sorted; empty for ND 0 (two fins at one
    /// radius: by the closed form's own scan).
    ///
    /// # Errors
    /// A solve that fails at a scanned swirl.
    pub fn critical_swirl(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<Vec<f64>, LinearError> {
        if let Some(seal) = self.closed_form() {
            return seal.critical_swirl(mode, barotropy, options);
        }
        if mode.nodal_diameter() == 0 {
            return Ok(Vec::new());
        }
        // The wave is frozen in every cavity at one swirl only when the
        // cavities share one radius (a stepped seal's freeze at ωR̄_k/ND each).
        let frozen = self
            .geometry()
            .is_straight()
            .then(|| mode.omega() * self.geometry().radius() / f64::from(mode.nodal_diameter()));
        let mut ws = MultiWorkspace::new();
        let mut swirl = vec![0.0; self.cavities()];
        scan(
            |u| {
                swirl.fill(u);
                let r = self.evaluate_swirl_in(&mut ws, mode, barotropy, options, &swirl)?;
                Ok((r.work_per_cycle, r.verdict))
            },
            self.a_c(),
            frozen,
        )
    }
}
