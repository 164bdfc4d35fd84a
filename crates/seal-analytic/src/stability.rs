//! Stability limits of every model (docs/theory.md §5).
//!
//! W̃ = 0 ⇔ d0 + ẽh′ a − d1 σ² = 0 with the model's (a, d0, d1) (see
//! [`crate::kernel`]): for the higher-order model (Ω̂ − σ²) + ẽh′(1+α) = 0.

use crate::error::AnalyticError;
use crate::kernel::ModelCoefficients;
use crate::params::{Model, check_gamma, check_h_prime, check_omega};
use seal_flow::param::check;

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
/// St² (d0(Ω) + ẽh′ a(Ω)) − d1(Ω) = 0 looks implicit in St, but every
/// model's coefficients are rational in Ω² (docs/theory.md §5):
/// Ω̂ = 1 + (γ−1)/(1+γ²Ω²) and α = α∞ γ²Ω²/(1+γ²Ω²) with α∞ = (γ−1)/(γh′),
/// so d0 + ẽh′a = D∞ + c/(1+γ²Ω²) with D∞ = 1 + ẽh′(1+α∞) and
/// c = γ − 1 − ẽh′α∞. Multiplied by (1+γ²Ω²) the criterion is a quadratic
/// in y = St²:
///
/// ```text
/// D∞γ²k² y² + (D∞ + c − γ²k²) y − d1(0) = 0,   d1(0) = γ (Eq. 29 as printed), 1 otherwise
/// ```
///
/// (CV and isothermal: linear, (1 + ẽh′) y = 1 and (γ + ẽh′) y = 1). Its
/// constant term is negative, so there are at most two positive roots and
/// they are found exactly, wherever they lie: the low-frequency unstable
/// window of ẽh′ = −1.2, h′ = 2.5 reaches St ≈ 1834 at k = 3·10⁻⁴. A
/// double root (tangency, no sign change) is not a stability limit and is
/// not returned. Ascending.
///
/// # Errors
/// [`AnalyticError::Param`] naming `k` (finite, > 0), `eh`, `h_prime` or
/// `gamma`; [`AnalyticError::Overflow`] if k is so large or small that a
/// coefficient or root leaves double precision.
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
    // A y² + B y + C = 0 in y = St².
    let (a, b, c) = match model {
        Model::HigherOrder | Model::Published => {
            let g2k2 = gamma * gamma * k * k;
            let alpha_inf = (gamma - 1.0) / (gamma * h_prime);
            let d_inf = 1.0 + eh * (1.0 + alpha_inf);
            let c = (gamma - 1.0) - eh * alpha_inf;
            let d1_zero = if model == Model::Published { gamma } else { 1.0 };
            (d_inf * g2k2, d_inf + c - g2k2, -d1_zero)
        }
        Model::Isentropic => (0.0, 1.0 + eh, -1.0),
        Model::Isothermal => (0.0, gamma + eh, -1.0),
    };
    if !(a.is_finite() && b.is_finite()) {
        return Err(AnalyticError::Overflow { what: "st_critical" });
    }
    let mut y = Vec::with_capacity(2);
    if a == 0.0 {
        if b > 0.0 {
            y.push(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc > 0.0 {
            // The stable pair: q = −(B + sign(B)√disc)/2, roots q/A and C/q.
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            y.extend([q / a, c / q]);
        }
    }
    let mut roots: Vec<f64> = y.into_iter().filter(|&y| y > 0.0).map(f64::sqrt).collect();
    if roots.iter().any(|r| !r.is_finite()) {
        return Err(AnalyticError::Overflow { what: "st_critical" });
    }
    roots.sort_by(f64::total_cmp);
    Ok(roots)
}
