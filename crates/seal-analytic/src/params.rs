//! Models and validated non-dimensional parameters.

use crate::error::AnalyticError;
use seal_flow::ParamError;
use seal_flow::param::check;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which barotropic relation (and which printed formula) closes the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The higher-order model: the cavity's integral energy equation (Eq. 13),
    /// solved exactly (docs/theory.md §4).
    #[serde(rename = "ho")]
    HigherOrder,
    /// The higher-order model as printed in the paper, Eq. 29–31. Exact only
    /// for ND = 0 or Ω → ∞; gives no in-phase part.
    Published,
    /// The isentropic Corral–Vega model (p̃ = γρ̃), reference \[1\].
    #[serde(rename = "cv")]
    Isentropic,
    /// The isothermal (Ehrich) limit p̃ = ρ̃.
    Isothermal,
}

impl Model {
    /// Every model, in the order the reports list them.
    pub const ALL: [Model; 4] = [Model::HigherOrder, Model::Published, Model::Isentropic, Model::Isothermal];

    /// The short name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Model::HigherOrder => "ho",
            Model::Published => "published",
            Model::Isentropic => "cv",
            Model::Isothermal => "isothermal",
        }
    }
}

impl fmt::Display for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing a [`Model`] name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownModel(pub String);

impl fmt::Display for UnknownModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown model '{}': expected one of ho, published, cv, isothermal", self.0)
    }
}

impl std::error::Error for UnknownModel {}

impl FromStr for Model {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "ho" | "higher-order" | "higherorder" => Ok(Model::HigherOrder),
            "published" | "eq29" => Ok(Model::Published),
            "cv" | "isentropic" => Ok(Model::Isentropic),
            "isothermal" | "ehrich" => Ok(Model::Isothermal),
            _ => Err(UnknownModel(s.to_owned())),
        }
    }
}

/// Validated non-dimensional parameters of one operating point of the
/// two-fin model (docs/theory.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Params {
    /// Ω, the cavity discharge time times ω (Eq. 14); > 0.
    omega: f64,
    /// σ = 1/St (Eq. 20), signed like ND; 0 means ND = 0 (St = ∞).
    sigma: f64,
    /// ẽh′ = γ h′ F_v/F_a, the non-dimensional torsion centre; finite.
    eh: f64,
    /// h′ (Eq. 17); ≥ 1.
    h_prime: f64,
    /// γ; > 1.
    gamma: f64,
}

/// Read access to the validated fields.
impl Params {
    /// Ω, the cavity discharge time times ω (Eq. 14); > 0.
    #[inline]
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// σ = 1/St (Eq. 20), signed like ND; 0 means ND = 0 (St = ∞).
    #[inline]
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// ẽh′ = γ h′ F_v/F_a, the non-dimensional torsion centre; finite.
    #[inline]
    pub fn eh(&self) -> f64 {
        self.eh
    }

    /// h′ (Eq. 17); ≥ 1.
    #[inline]
    pub fn h_prime(&self) -> f64 {
        self.h_prime
    }

    /// γ; > 1.
    #[inline]
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
}

impl Params {
    /// Validates Ω, St (∞ for ND = 0), ẽh′, h′ and γ.
    ///
    /// # Errors
    /// [`AnalyticError::Param`] naming `omega` (finite, > 0), `st` (> 0, or
    /// +∞), `eh` (finite), `h_prime` (finite, ≥ 1) or `gamma` (the one policy of `seal_flow::param::check::gamma`: 1 + 1e-6 to 10).
    ///
    /// # Examples
    /// ```
    /// let p = seal_analytic::Params::new(10.0, f64::INFINITY, -0.5, 2.5, 1.4).unwrap();
    /// assert_eq!(p.sigma(), 0.0);
    /// assert!(seal_analytic::Params::new(10.0, 0.0, -0.5, 2.5, 1.4).is_err());
    /// ```
    #[inline]
    pub fn new(omega: f64, st: f64, eh: f64, h_prime: f64, gamma: f64) -> Result<Self, AnalyticError> {
        let omega = check_omega(omega)?;
        let sigma = sigma_of_st(st)?;
        let eh = check::finite("eh", eh)?;
        let h_prime = check_h_prime(h_prime)?;
        let gamma = check_gamma(gamma)?;
        Ok(Self { omega, sigma, eh, h_prime, gamma })
    }

    /// The Strouhal number St = 1/σ (∞ for ND = 0).
    pub fn st(&self) -> f64 {
        if self.sigma == 0.0 { f64::INFINITY } else { 1.0 / self.sigma }
    }
}

/// σ = 1/St with St = ±∞ meaning ND = 0 (σ = 0). St is signed like the
/// nodal diameter (docs/theory.md §9): a negative St is a wave travelling
/// toward −z; without swirl only |St| matters.
///
/// # Errors
/// [`AnalyticError::Param`] naming `st` when St is NaN, 0, or so small that
/// σ² overflows (|St| < 1e-150).
#[inline]
pub fn sigma_of_st(st: f64) -> Result<f64, AnalyticError> {
    if st_is_valid(st) {
        Ok(sigma_of_valid_st(st))
    } else {
        Err(ParamError { name: "st", value: st, range: "nonzero with |St| >= 1e-150, or inf for ND = 0" }.into())
    }
}

/// Whether [`sigma_of_st`] takes St.
#[inline]
fn st_is_valid(st: f64) -> bool {
    st.is_infinite() || (st.is_finite() && st.abs() >= 1e-150)
}

/// σ of an St that [`sigma_of_st`] takes.
#[inline]
fn sigma_of_valid_st(st: f64) -> f64 {
    if st.is_infinite() { 0.0 } else { 1.0 / st }
}

/// [`sigma_of_st`] of every St into `sigma`, with every St checked before
/// the first division (so that the divisions of a batch overlap).
///
/// # Errors
/// [`sigma_of_st`]'s error for the first St it does not take, or
/// [`AnalyticError::Param`] naming `sigma` when it is not as long as `st`;
/// `sigma` is then left as it was.
///
/// # Examples
/// ```
/// let mut sigma = [0.0; 3];
/// seal_analytic::sigmas_of_st(&[2.0, f64::INFINITY, -0.5], &mut sigma).unwrap();
/// assert_eq!(sigma, [0.5, 0.0, -2.0]);
/// assert!(seal_analytic::sigmas_of_st(&[2.0, 0.0, 1.0], &mut sigma).is_err());
/// assert!(seal_analytic::sigmas_of_st(&[2.0], &mut sigma).is_err());
/// ```
pub fn sigmas_of_st(st: &[f64], sigma: &mut [f64]) -> Result<(), AnalyticError> {
    check::count("sigma", sigma.len(), st.len(), "as many values as st")?;
    if let Some(&bad) = st.iter().find(|&&s| !st_is_valid(s)) {
        return sigma_of_st(bad).map(|_| ()); // its error
    }
    for (s, &t) in sigma.iter_mut().zip(st) {
        *s = sigma_of_valid_st(t);
    }
    Ok(())
}

/// Validates Ω (finite, > 0).
///
/// # Errors
/// [`AnalyticError::Param`] naming `omega`.
#[inline]
pub fn check_omega(omega: f64) -> Result<f64, AnalyticError> {
    Ok(check::positive("omega", omega)?)
}

/// Validates h′ (finite, ≥ 1).
///
/// # Errors
/// [`AnalyticError::Param`] naming `h_prime`.
#[inline]
pub fn check_h_prime(h_prime: f64) -> Result<f64, AnalyticError> {
    Ok(check::at_least("h_prime", h_prime, 1.0, "finite and >= 1")?)
}

/// Validates γ with the one policy of every layer, `seal_flow::param::check::gamma` (1 + 1e-6 to 10).
///
/// # Errors
/// [`AnalyticError::Param`] naming `gamma`.
#[inline]
pub fn check_gamma(gamma: f64) -> Result<f64, AnalyticError> {
    Ok(check::gamma(gamma)?)
}
