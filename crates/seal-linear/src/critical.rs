//! The critical swirl of a mode (docs/theory.md §9): every uniform cavity
//! swirl U, |U| ≤ 2 a_c, at which the work per cycle changes sign.
//!
//! W(U) = 0 where the wave is frozen in the gas (U = ωR/ND: exact) and where
//! the Doppler-shifted St_f crosses the critical St of §5. The roots are
//! found by scanning W over [−2a_c, 2a_c], bracketing each sign change and
//! refining it with Brent's method.

use crate::error::LinearError;
use crate::multi::{MultiSeal, MultiWorkspace};
use crate::seal::{Mode, Seal};
use crate::system::{Barotropy, Options};
use seal_flow::roots::brent;

/// The scan covers |U| ≤ this multiple of a_c.
pub const CRITICAL_SWIRL_MACH_MAX: f64 = 2.0;
/// Scan intervals over [−2a_c, 2a_c]: sign changes closer than 4a_c/1600
/// (about 0.9 m/s for air at 300 K) are not resolved.
pub const CRITICAL_SWIRL_SCAN: usize = 1600;
/// Relative tolerance of each refined root.
pub const CRITICAL_SWIRL_RTOL: f64 = 1e-12;

fn scan<F: FnMut(f64) -> Result<f64, LinearError>>(
    mut w: F,
    a_c: f64,
    frozen: Option<f64>,
) -> Result<Vec<f64>, LinearError> {
    let lim = CRITICAL_SWIRL_MACH_MAX * a_c;
    let n = CRITICAL_SWIRL_SCAN;
    let at = |i: usize| -lim + 2.0 * lim * i as f64 / n as f64;
    let mut roots: Vec<f64> = frozen.filter(|u| u.abs() <= lim).into_iter().collect();
    let mut failed = None;
    let mut f = |u: f64| match w(u) {
        Ok(v) => v,
        Err(e) => {
            failed = Some(e);
            f64::NAN
        }
    };
    let mut pts: Vec<f64> = (0..=n).map(at).collect();
    if let Some(u) = frozen.filter(|u| u.abs() < lim) {
        // Split the scan at the exact root so that no bracket straddles it.
        let tiny = 1e-9 * lim;
        pts.retain(|p| (p - u).abs() > tiny);
        pts.push(u - tiny);
        pts.push(u + tiny);
        pts.sort_by(f64::total_cmp);
    }
    let mut prev = (pts[0], f(pts[0]));
    for &x in &pts[1..] {
        let fx = f(x);
        let straddles = frozen.is_some_and(|u| prev.0 < u && u < x);
        if !straddles && fx.is_finite() && prev.1.is_finite() {
            if fx == 0.0 {
                roots.push(x);
            } else if prev.1 != 0.0
                && prev.1.signum() != fx.signum()
                && let Ok(r) = brent(&mut f, prev.0, x, CRITICAL_SWIRL_RTOL)
            {
                // A failed refinement comes from a failed solve, which
                // `failed` reports below.
                roots.push(r);
            }
        }
        prev = (x, fx);
    }
    if let Some(e) = failed {
        return Err(e);
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * lim);
    Ok(roots)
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
        let frozen = mode.omega() * self.geometry.radius / f64::from(mode.nodal_diameter());
        scan(
            |u| Ok(self.with_swirl(u)?.evaluate(mode, barotropy, options)?.work_per_cycle),
            self.steady.a_c,
            Some(frozen),
        )
    }
}

impl MultiSeal {
    /// As [`Seal::critical_swirl`], with the same swirl in every cavity.
    ///
    /// # Errors
    /// A solve that fails at a scanned swirl.
    pub fn critical_swirl(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<Vec<f64>, LinearError> {
        if mode.nodal_diameter() == 0 {
            return Ok(Vec::new());
        }
        let frozen = mode.omega() * self.geometry.radius / f64::from(mode.nodal_diameter());
        let mut ws = MultiWorkspace::new();
        let nc = self.geometry.cavities();
        scan(
            |u| {
                Ok(self.clone().with_swirl(vec![u; nc])?.evaluate_in(&mut ws, mode, barotropy, options)?.work_per_cycle)
            },
            self.a_c,
            Some(frozen),
        )
    }
}
