//! Stability limits of every model (docs/theory.md §5).
//!
//! W̃ = 0 ⇔ d0 + ẽh′ a − d1 σ² = 0 with the model's (a, d0, d1) (see
//! [`crate::kernel`]): for the higher-order model (Ω̂ − σ²) + ẽh′(1+α) = 0.

use crate::error::AnalyticError;
use crate::kernel::ModelCoefficients;
use crate::params::{Model, check_gamma, check_h_prime, check_omega};
use seal_flow::param::check;
use seal_flow::roots::brent;

/// Lower end of the Strouhal-number scan of [`st_critical_fixed_k`].
pub const ST_SCAN_MIN: f64 = 1e-3;
/// Upper end of the Strouhal-number scan of [`st_critical_fixed_k`].
pub const ST_SCAN_MAX: f64 = 1e3;
/// Scan points per decade of St: roots closer together than about 0.6 % in
/// St are not resolved (the criterion is smooth; no such pair is known).
pub const ST_SCAN_PER_DECADE: usize = 400;
/// Relative tolerance to which each critical St is refined.
pub const ST_ROOT_RTOL: f64 = 1e-13;

/// The ND = 0 critical torsion-centre parameter ẽh′_c = −d0/a: seals with
/// ẽh′ < 0 are unstable iff ẽh′ > ẽh′_c; seals with ẽh′ > 0 are stable.
///
/// Higher-order: −Ω̂/(1+α), from −γ (Ω → 0) to −(1 + (γ−1)/(γh′))⁻¹
/// (Ω → ∞); CV: −1; isothermal: −γ; Eq. 29 as printed is exact at ND = 0
/// and gives the higher-order value.
///
/// # Errors
/// [`AnalyticError::Param`] naming `omega`, `h_prime` or `gamma`.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, eh_critical_zero_nd};
/// let e = eh_critical_zero_nd(Model::HigherOrder, 1e6, 2.5, 1.4).unwrap();
/// assert!((e + 1.0 / (1.0 + 0.4 / 3.5)).abs() < 1e-9);
/// assert_eq!(eh_critical_zero_nd(Model::Isentropic, 1.0, 2.5, 1.4).unwrap(), -1.0);
/// ```
pub fn eh_critical_zero_nd(model: Model, omega: f64, h_prime: f64, gamma: f64) -> Result<f64, AnalyticError> {
    let omega = check_omega(omega)?;
    let h_prime = check_h_prime(h_prime)?;
    let gamma = check_gamma(gamma)?;
    let m = ModelCoefficients::new(model, omega, h_prime, gamma);
    Ok(-m.d0 / m.a)
}

/// The critical Strouhal numbers with Ω fixed (as in Fig. 9): the explicit
/// St_c = √(d1/(d0 + ẽh′a)); higher-order St_c² = 1/(Ω̂ + ẽh′(1+α)),
/// Eq. 36 as printed St_c² = 1/(1 + ẽh′_eff), CV 1/(1 + ẽh′), isothermal
/// 1/(γ + ẽh′). Empty when the denominator is ≤ 0 (no sign change: stable at
/// every St for ẽh′ < 0). For ẽh′ > 0 the seal is unstable below St_c; for
/// ẽh′ < 0 above it.
///
/// # Errors
/// [`AnalyticError::Param`] naming `omega`, `eh`, `h_prime` or `gamma`.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, st_critical_fixed_omega};
/// let ho = st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.75, 2.5, 1.4).unwrap();
/// assert!((ho[0] - 2.449).abs() < 1e-3);
/// let cv = st_critical_fixed_omega(Model::Isentropic, 10.0, -0.75, 2.5, 1.4).unwrap();
/// assert!((cv[0] - 2.0).abs() < 1e-12);
/// assert!(st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.9, 2.5, 1.4).unwrap().is_empty());
/// ```
pub fn st_critical_fixed_omega(
    model: Model,
    omega: f64,
    eh: f64,
    h_prime: f64,
    gamma: f64,
) -> Result<Vec<f64>, AnalyticError> {
    let omega = check_omega(omega)?;
    let eh = check::finite("eh", eh)?;
    let h_prime = check_h_prime(h_prime)?;
    let gamma = check_gamma(gamma)?;
    let m = ModelCoefficients::new(model, omega, h_prime, gamma);
    let den = m.d0 + eh * m.a;
    if den > 0.0 {
        let st = (m.d1 / den).sqrt();
        if st.is_finite() { Ok(vec![st]) } else { Err(AnalyticError::Overflow { what: "st_critical" }) }
    } else {
        Ok(Vec::new())
    }
}

/// The critical Strouhal numbers of a real seal, where Ω = k·St with
/// k = Ω/St fixed by the base flow, geometry and ND (Eq. 37). The equation
/// St² (d0(Ω) + ẽh′ a(Ω)) − d1(Ω) = 0 is implicit in St and may have
/// several roots (ẽh′ = −1.2, h′ = 2.5, k = 0.01 has two: the low-frequency
/// unstable window on the high-pressure side). Returns every root in
/// [[`ST_SCAN_MIN`], [`ST_SCAN_MAX`]], ascending, found by a log-spaced scan
/// ([`ST_SCAN_PER_DECADE`]) and refined by Brent's method to
/// [`ST_ROOT_RTOL`]; empty when there is no sign change in that range.
///
/// # Errors
/// [`AnalyticError::Param`] naming `k` (finite, > 0), `eh`, `h_prime` or
/// `gamma`; [`AnalyticError::Root`] if a refinement fails.
///
/// # Examples
/// ```
/// use seal_analytic::{Model, st_critical_fixed_k};
/// let roots = st_critical_fixed_k(Model::HigherOrder, 0.01, -1.2, 2.5, 1.4).unwrap();
/// assert_eq!(roots.len(), 2);
/// ```
pub fn st_critical_fixed_k(model: Model, k: f64, eh: f64, h_prime: f64, gamma: f64) -> Result<Vec<f64>, AnalyticError> {
    let k = check::positive("k", k)?;
    let eh = check::finite("eh", eh)?;
    let h_prime = check_h_prime(h_prime)?;
    let gamma = check_gamma(gamma)?;
    let g = |st: f64| {
        let m = ModelCoefficients::new(model, k * st, h_prime, gamma);
        st * st * (m.d0 + eh * m.a) - m.d1
    };
    let decades = (ST_SCAN_MAX / ST_SCAN_MIN).log10();
    let n = (decades * ST_SCAN_PER_DECADE as f64).round() as usize;
    let st_at = |i: usize| ST_SCAN_MIN * 10f64.powf(decades * i as f64 / n as f64);
    let mut roots = Vec::new();
    let (mut x0, mut g0) = (st_at(0), g(st_at(0)));
    if g0 == 0.0 {
        roots.push(x0);
    }
    for i in 1..=n {
        let x1 = st_at(i);
        let g1 = g(x1);
        if g1 == 0.0 {
            roots.push(x1);
        } else if g0 != 0.0 && g0.signum() != g1.signum() {
            roots.push(brent(&g, x0, x1, ST_ROOT_RTOL)?);
        }
        (x0, g0) = (x1, g1);
    }
    Ok(roots)
}
