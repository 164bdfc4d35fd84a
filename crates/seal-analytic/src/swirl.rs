//! Cavity swirl in closed form (docs/theory.md §9): the Doppler shift, every
//! closed form at a signed (Ω_f, σ_f), and the critical swirl.
//!
//! A cavity whose gas swirls at U relative to the vibrating part sees the
//! mode at ω_f = ω − ND U/R. With the swirl Mach number M_s = U/a_c and σ
//! signed like ND (σ = ND a_c/(ωR)), the Doppler ratio is
//! d = ω_f/ω = 1 − σ M_s, and the U = 0 problem holds at Ω_f = Ω d,
//! σ_f = σ/d (so that Ω_f σ_f = Ωσ). The closed forms of [`crate`] are odd in
//! Ω (p̂_c) or even (p̂_s) and depend on σ², so they extend to a negative Ω_f
//! as they stand; at d = 0 (ND ≠ 0) the wave is frozen in the gas and
//! p̂ = 0, the limit of the regular form of docs/theory.md §4.

use crate::Point;
use crate::auxiliary::Auxiliaries;
use crate::error::AnalyticError;
use crate::forms::{
    p_hat_c_cv, p_hat_c_eq29_at, p_hat_c_exact_at, p_hat_c_isothermal, p_hat_s_cv, p_hat_s_exact_at,
    p_hat_s_isothermal, w_tilde,
};
use crate::params::{Model, Params};
use seal_flow::param::check;
use seal_flow::roots::sign_changes;

/// The largest |M_s| the critical-swirl scan covers (|U| ≤ 2 a_c).
pub const SWIRL_MACH_SCAN_MAX: f64 = 2.0;
/// Scan points of the critical-swirl scan over [−2, 2].
pub const SWIRL_MACH_SCAN_POINTS: usize = 8000;
/// Relative tolerance of each refined critical swirl.
pub const SWIRL_ROOT_RTOL: f64 = 1e-13;

/// The Doppler ratio ω_f/ω = 1 − σ M_s (docs/theory.md §9).
#[inline]
pub fn doppler(sigma: f64, swirl_mach: f64) -> f64 {
    1.0 - sigma * swirl_mach
}

/// (p̂_c, p̂_s) of `model` for the lab-frame groups (Ω > 0, σ signed) and a
/// cavity swirl Mach number M_s: the closed form at Ω_f = Ω(1 − σM_s),
/// σ_f = σ/(1 − σM_s); (0, 0) where the wave is frozen in the gas. p̂_s is
/// `None` for Eq. 29 as printed. Inputs are assumed validated ([`Params`]
/// and a finite M_s).
#[inline]
pub fn p_hat_swirl(
    model: Model,
    omega: f64,
    sigma: f64,
    eh: f64,
    h_prime: f64,
    gamma: f64,
    swirl_mach: f64,
) -> (f64, Option<f64>) {
    p_hat_swirl_with(model, omega, sigma, eh, h_prime, gamma, swirl_mach, |o| Auxiliaries::new(o, h_prime, gamma))
}

/// [`p_hat_swirl`] with the auxiliaries of Eqs. 30–31 at the gas frame's
/// Ω_f given by `aux` (the HO form and Eq. 29 read them), so that a caller
/// may keep them from point to point ([`Evaluator`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn p_hat_swirl_with(
    model: Model,
    omega: f64,
    sigma: f64,
    eh: f64,
    h_prime: f64,
    gamma: f64,
    swirl_mach: f64,
    aux: impl FnOnce(f64) -> Auxiliaries,
) -> (f64, Option<f64>) {
    // Without swirl the Doppler ratio is exactly 1: skip its division.
    let (o, s) = if swirl_mach == 0.0 {
        (omega, sigma)
    } else {
        let d = doppler(sigma, swirl_mach);
        if d == 0.0 {
            return (0.0, (model != Model::Published).then_some(0.0));
        }
        (omega * d, sigma / d)
    };
    match model {
        Model::HigherOrder => {
            let x = aux(o);
            (p_hat_c_exact_at(&x, s, eh), Some(p_hat_s_exact_at(&x, s, eh)))
        }
        Model::Published => (p_hat_c_eq29_at(&aux(o), s, eh), None),
        Model::Isentropic => (p_hat_c_cv(o, s, eh, h_prime), Some(p_hat_s_cv(o, s, eh, h_prime))),
        Model::Isothermal => {
            (p_hat_c_isothermal(o, s, eh, h_prime, gamma), Some(p_hat_s_isothermal(o, s, eh, h_prime, gamma)))
        }
    }
}

/// (p̂_c, p̂_s) checked to be finite, and W̃ = sign(ẽh′) p̂_c (Eq. 33).
#[inline]
fn checked(p_hat_c: f64, p_hat_s: Option<f64>, eh: f64) -> Result<(f64, Option<f64>, f64), AnalyticError> {
    if !p_hat_c.is_finite() {
        return Err(AnalyticError::Overflow { what: "p_hat_c" });
    }
    if p_hat_s.is_some_and(|v| !v.is_finite()) {
        return Err(AnalyticError::Overflow { what: "p_hat_s" });
    }
    Ok((p_hat_c, p_hat_s, w_tilde(eh, p_hat_c)))
}

/// `model` evaluated with the cavity swirling at the swirl Mach number M_s
/// (docs/theory.md §9): p̂_c, p̂_s and W̃ = sign(ẽh′) p̂_c (Eq. 33) at
/// (Ω_f, σ_f); the auxiliaries are those of the lab-frame Ω. M_s = 0 is
/// [`crate::evaluate`].
///
/// # Errors
/// [`AnalyticError::Param`] naming `swirl_mach` when it is not finite;
/// [`AnalyticError::Overflow`] when the result is not representable.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, Params, swirl::evaluate_swirl};
/// let p = Params::new(10.0, 1.5, -0.75, 2.5, 1.4).unwrap();
/// // Swirl at M_s = St freezes the wave in the gas: no work.
/// assert_eq!(evaluate_swirl(Model::HigherOrder, &p, 1.5).unwrap().w_tilde, 0.0);
/// // The gas overtaking the wave flips the sign.
/// let w0 = evaluate_swirl(Model::HigherOrder, &p, 0.0).unwrap().w_tilde;
/// let w2 = evaluate_swirl(Model::HigherOrder, &p, 3.0).unwrap().w_tilde;
/// assert!(w0 * w2 < 0.0);
/// ```
pub fn evaluate_swirl(model: Model, p: &Params, swirl_mach: f64) -> Result<Point, AnalyticError> {
    let (p_hat_c, p_hat_s, w) = pressures_swirl(model, p, swirl_mach)?;
    Ok(Point {
        p_hat_s,
        p_hat_c,
        w_tilde: w,
        stable: w < 0.0,
        aux: Auxiliaries::new(p.omega(), p.h_prime(), p.gamma()),
    })
}

/// (p̂_c, p̂_s, W̃) of [`evaluate_swirl`] without the auxiliaries of its
/// [`Point`]: for callers that evaluate many points and return only these.
///
/// # Errors
/// As [`evaluate_swirl`].
#[inline]
pub fn pressures_swirl(model: Model, p: &Params, swirl_mach: f64) -> Result<(f64, Option<f64>, f64), AnalyticError> {
    let m = check::finite("swirl_mach", swirl_mach)?;
    let (p_hat_c, p_hat_s) = p_hat_swirl(model, p.omega(), p.sigma(), p.eh(), p.h_prime(), p.gamma(), m);
    checked(p_hat_c, p_hat_s, p.eh())
}

/// [`pressures_swirl`] over many points that share (Ω_f, h′, γ) in runs,
/// as an array broadcast along St and ẽh′ does: the auxiliaries of Eqs.
/// 30–31 (five divisions, more than half of the HO form's) are kept from
/// the previous point while its (Ω_f, h′, γ) is the same to the bit, so
/// every result is bit for bit that of [`pressures_swirl`]. Only the HO
/// form and Eq. 29 read them; the other models are evaluated as they stand.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, Params, swirl::{Evaluator, pressures_swirl}};
/// let mut ev = Evaluator::new(Model::HigherOrder);
/// for st in [0.3, 0.7, 1.9] {
///     let p = Params::new(10.0, st, -0.75, 2.5, 1.4).unwrap();
///     assert_eq!(ev.pressures(&p, 0.2).unwrap(), pressures_swirl(Model::HigherOrder, &p, 0.2).unwrap());
/// }
/// ```
#[derive(Debug, Clone)]
pub struct Evaluator {
    model: Model,
    /// The bits of the (Ω_f, h′, γ) `aux` was computed at (NaN's before the
    /// first point: validated inputs are never NaN).
    key: (u64, u64, u64),
    aux: Auxiliaries,
}

impl Evaluator {
    /// An evaluator of `model` with nothing kept yet.
    pub fn new(model: Model) -> Self {
        let nan = f64::NAN.to_bits();
        Self { model, key: (nan, nan, nan), aux: Auxiliaries::new(0.0, 1.0, 1.4) }
    }

    /// The auxiliaries at (Ω_f, h′, γ), kept or computed.
    #[inline]
    fn aux(&mut self, omega: f64, h_prime: f64, gamma: f64) -> &Auxiliaries {
        // Three scalar compares (an array compare reads the key back from
        // the stack in one wide load, which stalls store forwarding).
        let key = (omega.to_bits(), h_prime.to_bits(), gamma.to_bits());
        if !(self.key.0 == key.0 && self.key.1 == key.1 && self.key.2 == key.2) {
            self.aux = Auxiliaries::new(omega, h_prime, gamma);
            self.key = key;
        }
        &self.aux
    }

    /// As [`pressures_swirl`]: p̂_c, p̂_s (`None` for Eq. 29 as printed) and W̃.
    ///
    /// # Errors
    /// As [`pressures_swirl`].
    #[inline]
    pub fn pressures(&mut self, p: &Params, swirl_mach: f64) -> Result<(f64, Option<f64>, f64), AnalyticError> {
        let m = check::finite("swirl_mach", swirl_mach)?;
        let (eh, h, g) = (p.eh(), p.h_prime(), p.gamma());
        let (p_hat_c, p_hat_s) =
            p_hat_swirl_with(self.model, p.omega(), p.sigma(), eh, h, g, m, |o| *self.aux(o, h, g));
        checked(p_hat_c, p_hat_s, eh)
    }

    /// [`Evaluator::pressures`] at many points without swirl that share
    /// (Ω, h′, γ): point i at σ = `sigma[i]`, ẽh′ = `eh[i]` writes p̂_c, p̂_s
    /// (NaN for Eq. 29 as printed) and W̃ into `out[0..3][i]`, bit for bit
    /// the per-point results. With nothing to check or branch on between
    /// points, the processor overlaps their division chains (and the
    /// compiler may pair them in two-lane registers), which a loop of
    /// [`Evaluator::pressures`] with its checks between the chains does not.
    ///
    /// The inputs must be those of valid [`Params`] (σ of
    /// [`crate::sigma_of_st`], a finite ẽh′).
    ///
    /// # Errors
    /// [`AnalyticError::Overflow`] when an output is not finite (the caller
    /// then evaluates point by point to name the first such point; the
    /// outputs written so far are unspecified), or [`AnalyticError::Param`]
    /// naming `eh` or `out` when it is not as long as `sigma` (nothing is
    /// written).
    ///
    /// # Examples
    /// ```
    /// use seal_analytic::{Model, Params, swirl::Evaluator};
    /// let (sigma, eh) = ([0.0, 0.5, -2.0], [-0.75, 0.1, 1.2]);
    /// let (mut pc, mut ps, mut w) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    /// let mut ev = Evaluator::new(Model::HigherOrder);
    /// ev.pressures_shared(10.0, 2.5, 1.4, &sigma, &eh, [&mut pc, &mut ps, &mut w]).unwrap();
    /// for i in 0..3 {
    ///     let st = if sigma[i] == 0.0 { f64::INFINITY } else { 1.0 / sigma[i] };
    ///     let p = Params::new(10.0, st, eh[i], 2.5, 1.4).unwrap();
    ///     let (c, s, x) = Evaluator::new(Model::HigherOrder).pressures(&p, 0.0).unwrap();
    ///     assert_eq!((pc[i], ps[i], w[i]), (c, s.unwrap(), x));
    /// }
    /// // Inputs of other lengths are an error, not a panic.
    /// assert!(ev.pressures_shared(10.0, 2.5, 1.4, &sigma, &eh[..2], [&mut pc, &mut ps, &mut w]).is_err());
    /// ```
    pub fn pressures_shared(
        &mut self,
        omega: f64,
        h_prime: f64,
        gamma: f64,
        sigma: &[f64],
        eh: &[f64],
        out: [&mut [f64]; 3],
    ) -> Result<(), AnalyticError> {
        let n = sigma.len();
        check::count("eh", eh.len(), n, "as many values as sigma")?;
        for o in &out {
            check::count("out", o.len(), n, "three outputs, each as long as sigma")?;
        }
        let [pc, ps, w] = out;
        // Lengths checked above: the slices let the loop drop its bounds checks.
        let (eh, pc, ps, w) = (&eh[..n], &mut pc[..n], &mut ps[..n], &mut w[..n]);
        let (model, x) = (self.model, *self.aux(omega, h_prime, gamma));
        // Non-finite outputs are found after the loop, not between its points.
        let (mut finite_c, mut finite_s) = (true, true);
        for i in 0..n {
            let (c, s) = p_hat_swirl_with(model, omega, sigma[i], eh[i], h_prime, gamma, 0.0, |_| x);
            let s = s.unwrap_or(f64::NAN);
            finite_c &= c.is_finite();
            finite_s &= s.is_finite() || model == Model::Published;
            pc[i] = c;
            ps[i] = s;
            w[i] = w_tilde(eh[i], c);
        }
        if !finite_c {
            return Err(AnalyticError::Overflow { what: "p_hat_c" });
        }
        if !finite_s {
            return Err(AnalyticError::Overflow { what: "p_hat_s" });
        }
        Ok(())
    }
}

/// Every swirl Mach number M_s in [−2, 2] at which W̃ changes sign for a mode
/// with ND ≠ 0 (σ ≠ 0), sorted: the frozen-wave root M_s = 1/σ = St and the
/// roots where St_f crosses the critical St of §5. Empty for ND 0 (the swirl
/// does not shift an axisymmetric mode). Roots closer than 4/8000 in M_s are
/// not resolved.
///
/// # Errors
/// [`AnalyticError::Root`] if a bracketed root cannot be refined.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, Params, swirl::critical_swirl_mach};
/// let p = Params::new(10.0, 1.5, -0.75, 2.5, 1.4).unwrap();
/// let roots = critical_swirl_mach(Model::HigherOrder, &p).unwrap();
/// assert!(roots.iter().any(|m| (m - 1.5).abs() < 1e-12));
/// ```
pub fn critical_swirl_mach(model: Model, p: &Params) -> Result<Vec<f64>, AnalyticError> {
    if p.sigma() == 0.0 {
        return Ok(Vec::new());
    }
    let f = |m: f64| w_tilde(p.eh(), p_hat_swirl(model, p.omega(), p.sigma(), p.eh(), p.h_prime(), p.gamma(), m).0);
    let n = SWIRL_MACH_SCAN_POINTS;
    let grid: Vec<f64> =
        (0..=n).map(|i| -SWIRL_MACH_SCAN_MAX + 2.0 * SWIRL_MACH_SCAN_MAX * i as f64 / n as f64).collect();
    // The frozen-wave root M_s = 1/σ = St is exact.
    Ok(sign_changes(f, &grid, Some(1.0 / p.sigma()), SWIRL_ROOT_RTOL)?)
}
