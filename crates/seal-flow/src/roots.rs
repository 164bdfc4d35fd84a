//! A bracketed scalar root finder (Brent's method), shared by the layers.
//!
//! Brent's method keeps a sign-changing bracket at every step, so it always
//! converges for a continuous function, and it takes inverse-quadratic or
//! secant steps where they are safe, so it converges superlinearly on smooth
//! functions. The steady state (h′) and the implicit critical Strouhal number
//! (Eq. 37) both use it.

use thiserror::Error;

/// Why a bracketed root solve could not return a root.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum RootError {
    /// The function has the same sign at both ends of the bracket.
    #[error("the bracket [{a}, {b}] does not change sign (f(a) = {fa}, f(b) = {fb})")]
    NotBracketed {
        /// Left end.
        a: f64,
        /// Right end.
        b: f64,
        /// Function value at the left end.
        fa: f64,
        /// Function value at the right end.
        fb: f64,
    },
    /// The function returned a non-finite value inside the bracket.
    #[error("the function is not finite at x = {x}")]
    NotFinite {
        /// Where it was evaluated.
        x: f64,
    },
    /// The iteration limit was reached before the tolerance.
    #[error("no convergence in {iterations} iterations")]
    NoConvergence {
        /// Iterations used.
        iterations: usize,
    },
}

/// Finds a root of `f` in `[a, b]` to a relative tolerance `rtol` on the
/// abscissa (plus a tiny absolute floor of `4·f64::EPSILON·|x|`).
///
/// `f(a)` and `f(b)` must have opposite signs (or one of them be zero).
///
/// # Errors
/// [`RootError::NotBracketed`] when the signs agree, [`RootError::NotFinite`]
/// when `f` returns NaN or ±∞, [`RootError::NoConvergence`] after 200 steps.
///
/// # Examples
/// ```
/// let r = seal_flow::roots::brent(|x| x * x - 2.0, 0.0, 2.0, 1e-15).unwrap();
/// assert!((r - 2f64.sqrt()).abs() < 1e-14);
/// ```
pub fn brent<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, rtol: f64) -> Result<f64, RootError> {
    const MAX_ITER: usize = 200;
    let (mut a, mut b) = (a, b);
    let mut fa = f(a);
    let mut fb = f(b);
    if !fa.is_finite() {
        return Err(RootError::NotFinite { x: a });
    }
    if !fb.is_finite() {
        return Err(RootError::NotFinite { x: b });
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(RootError::NotBracketed { a, b, fa, fb });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..MAX_ITER {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * rtol * b.abs();
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation, or the secant step when a == c.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        if !fb.is_finite() {
            return Err(RootError::NotFinite { x: b });
        }
    }
    Err(RootError::NoConvergence { iterations: MAX_ITER })
}

/// Every sign change of `f` over the ascending scan `points`, each refined
/// by [`brent`] to `rtol`, sorted. A point where `f` is exactly zero is a
/// root; a sample where `f` is not finite is skipped (no bracket spans it).
/// `exact` is a root known in closed form: it is reported as it is, the scan
/// is split just beside it, and no bracket straddles it (so a simple zero
/// there is not found twice). Roots closer together than one scan step are
/// not resolved.
///
/// # Errors
/// The [`RootError`] of a refinement that fails.
///
/// # Examples
/// ```
/// let pts: Vec<f64> = (0..=100).map(|i| -2.0 + 0.04 * i as f64).collect();
/// let r = seal_flow::roots::sign_changes(|x| (x - 0.5) * (x + 1.2), &pts, Some(0.5), 1e-14).unwrap();
/// assert_eq!(r.len(), 2);
/// assert!((r[0] + 1.2).abs() < 1e-13 && r[1] == 0.5);
/// ```
pub fn sign_changes<F: FnMut(f64) -> f64>(
    mut f: F,
    points: &[f64],
    exact: Option<f64>,
    rtol: f64,
) -> Result<Vec<f64>, RootError> {
    let (Some(&lo), Some(&hi)) = (points.first(), points.last()) else { return Ok(Vec::new()) };
    let mut pts = points.to_vec();
    let mut roots = Vec::new();
    let exact = exact.filter(|u| (lo..=hi).contains(u));
    if let Some(u) = exact {
        roots.push(u);
        let tiny = 1e-9 * (hi - lo).abs().max(f64::MIN_POSITIVE);
        pts.retain(|p| (p - u).abs() > tiny);
        pts.extend([u - tiny, u + tiny].into_iter().filter(|p| (lo..=hi).contains(p)));
        pts.sort_by(f64::total_cmp);
    }
    let mut prev = (pts[0], f(pts[0]));
    if prev.1 == 0.0 && exact != Some(prev.0) {
        roots.push(prev.0);
    }
    for &x in &pts[1..] {
        let fx = f(x);
        let straddles = exact.is_some_and(|u| prev.0 < u && u < x);
        if !straddles && fx.is_finite() && prev.1.is_finite() {
            if fx == 0.0 {
                roots.push(x);
            } else if prev.1 != 0.0 && prev.1.signum() != fx.signum() {
                roots.push(brent(&mut f, prev.0, x, rtol)?);
            }
        }
        prev = (x, fx);
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs().max(b.abs()).max(f64::MIN_POSITIVE));
    Ok(roots)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cubic_root_to_tolerance() {
        let r = brent(|x| (x - 1.5) * (x * x + 1.0), 0.0, 10.0, 1e-14).unwrap();
        assert!((r - 1.5).abs() <= 1e-13);
    }

    #[test]
    fn rejects_unbracketed() {
        assert!(matches!(brent(|x| x * x + 1.0, -1.0, 1.0, 1e-12), Err(RootError::NotBracketed { .. })));
    }

    #[test]
    fn rejects_nan() {
        assert!(matches!(brent(|_| f64::NAN, -1.0, 1.0, 1e-12), Err(RootError::NotFinite { .. })));
    }

    #[test]
    fn handles_a_kink() {
        // Continuous with a slope jump, like f at the choking point.
        let r = brent(|x: f64| if x < 1.0 { x - 1.0 } else { 3.0 * (x - 1.0) } - 0.3, 0.0, 2.0, 1e-14).unwrap();
        assert!((r - 1.1).abs() < 1e-13);
    }
}
