//! The critical Strouhal numbers of the closed forms (docs/theory.md §6):
//! the roots of W̃(St) at fixed Ω (explicit) or fixed k = Ω/St (implicit,
//! Eq. 37), the St intervals between them where the seal is unstable, and
//! the ND = 0 critical ẽh′. `seal-flutter critical` parses its arguments,
//! calls [`st_critical`] or [`zero_nd`] and renders the result
//! ([`Critical::to_text`], [`Critical::document`]).

use crate::documents::{CriticalJson, ZeroNdCriticalJson};
use crate::error::{UserError, flag_err};
use crate::output::digits;
use seal_analytic::{Model, Params};
use seal_flow::param::show;

/// The largest |ẽh′| the product takes (`critical --eh`, an `--eh-range`
/// end): beyond it W̃ leaves double precision's comfortable range and ẽh′
/// means a torsion centre that zeroes the gap forcing.
pub const EH_RANGE_MAX: f64 = 1e12;

/// What is held fixed while St varies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fixed {
    /// Ω (> 0): the explicit critical St.
    Omega(f64),
    /// k = Ω/St (> 0): the implicit form (Eq. 37), every root, exact wherever it lies (the positive roots of a quadratic in St²).
    K(f64),
}

/// The critical St of one (ẽh′, h′, γ) and model.
#[derive(Debug, Clone, PartialEq)]
pub struct Critical {
    /// The model.
    pub model: Model,
    /// ẽh′ (|ẽh′| ≤ [`EH_RANGE_MAX`]).
    pub eh: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// What was held fixed.
    pub fixed: Fixed,
    /// The roots of W̃ in St, increasing; none for ẽh′ = 0 (W̃ = 0 at every St).
    pub roots: Vec<f64>,
    /// The unstable St intervals (lo, hi) between 0, the roots and ∞ (hi
    /// infinite for the last), each found from the sign of W̃ at a point
    /// inside it.
    pub unstable: Vec<(f64, f64)>,
}

/// ẽh′ checked: finite, |ẽh′| ≤ [`EH_RANGE_MAX`] (beyond it the torsion
/// centre zeroes the gap forcing).
///
/// # Errors
/// A [`UserError`] naming `--eh` and the range.
pub fn check_eh(eh: f64) -> Result<f64, UserError> {
    if eh.is_finite() && eh.abs() <= EH_RANGE_MAX {
        Ok(eh)
    } else {
        Err(UserError::new(format!(
            "--eh = {} is out of range: must be finite with |e h'| <= {EH_RANGE_MAX:e} (as for map --eh-range; beyond it the torsion centre zeroes the gap forcing)",
            show(eh)
        )))
    }
}

/// The critical St of `model` at ẽh′ `eh`, h′, γ and `fixed`.
///
/// # Errors
/// A [`UserError`] naming `--eh` (finite, |ẽh′| ≤ [`EH_RANGE_MAX`]: beyond
/// it the torsion centre zeroes the gap forcing), `--omega`, `--k`,
/// `--h-prime` or `--gamma` when out of range.
///
/// # Examples
/// ```
/// use seal_flutter::critical::{Fixed, st_critical};
/// use seal_analytic::Model;
/// // The CV form's p̂_c ∝ −(ẽh′ + 1 − σ²), σ = 1/St, changes sign at
/// // St = 1/√(1 + ẽh′) = 2 for ẽh′ = −0.75, whatever Ω; W̃ > 0 above it.
/// let c = st_critical(Model::Isentropic, -0.75, 2.5, 1.4, Fixed::Omega(10.0)).unwrap();
/// assert_eq!(c.roots.len(), 1);
/// assert!((c.roots[0] - 2.0).abs() < 1e-9);
/// assert_eq!(c.unstable, vec![(c.roots[0], f64::INFINITY)]);
/// ```
pub fn st_critical(model: Model, eh: f64, h_prime: f64, gamma: f64, fixed: Fixed) -> Result<Critical, UserError> {
    let eh = check_eh(eh)?;
    let roots = match fixed {
        Fixed::Omega(o) => seal_analytic::st_critical_fixed_omega(model, o, eh, h_prime, gamma),
        Fixed::K(k) => seal_analytic::st_critical_fixed_k(model, k, eh, h_prime, gamma),
    };
    let roots = if eh == 0.0 { Vec::new() } else { roots.map_err(flag_err)? };
    // The unstable St intervals, from the sign of W̃ at a point inside each
    // interval between the roots (always right, whatever the model and form).
    let mut unstable: Vec<(f64, f64)> = Vec::new();
    if eh != 0.0 {
        let mut edges = vec![0.0];
        edges.extend(&roots);
        edges.push(f64::INFINITY);
        for w in edges.windows(2) {
            let st = match (w[0] == 0.0, w[1].is_infinite()) {
                (true, true) => 1.0,
                (true, false) => 0.5 * w[1],
                (false, true) => 2.0 * w[0],
                (false, false) => (w[0] * w[1]).sqrt(),
            };
            let omega = match fixed {
                Fixed::Omega(o) => o,
                Fixed::K(k) => k * st,
            };
            let pt = Params::new(omega, st, eh, h_prime, gamma)
                .and_then(|p| seal_analytic::evaluate(model, &p))
                .map_err(flag_err)?;
            if pt.w_tilde > 0.0 {
                unstable.push((w[0], w[1]));
            }
        }
    }
    Ok(Critical { model, eh, h_prime, gamma, fixed, roots, unstable })
}

impl Critical {
    /// The text report: the roots and the unstable intervals.
    pub fn to_text(&self) -> String {
        let (eh, roots) = (self.eh, &self.roots);
        let list = if eh == 0.0 {
            "none (W~ = 0 at every St)".to_owned()
        } else if roots.is_empty() {
            "none (no sign change of W~)".to_owned()
        } else {
            roots.iter().map(|&r| digits(r, 9)).collect::<Vec<_>>().join(", ")
        };
        let side = if eh == 0.0 {
            "e h' = 0 (torsion centre at the cavity midpoint): W~ = 0 at every St, neutral".to_owned()
        } else if self.unstable.is_empty() {
            "stable at every St".to_owned()
        } else {
            let parts: Vec<String> = self
                .unstable
                .iter()
                .map(|&(lo, hi)| match (lo == 0.0, hi.is_infinite()) {
                    (true, true) => "every St".to_owned(),
                    (true, false) => format!("St < {}", digits(hi, 6)),
                    (false, true) => format!("St > {}", digits(lo, 6)),
                    (false, false) => format!("{} < St < {} (between the two roots)", digits(lo, 6), digits(hi, 6)),
                })
                .collect();
            format!("unstable for {}; stable elsewhere", parts.join(" and "))
        };
        let what = match self.fixed {
            Fixed::Omega(o) => format!("Omega = {}", show(o)),
            Fixed::K(k) => format!("k = Omega/St = {}", show(k)),
        };
        format!(
            "critical St ({}, {what}, e h' = {}, h' = {}): {list}\n  {side}\n",
            self.model.name(),
            show(eh),
            show(self.h_prime)
        )
    }

    /// The JSON document (`critical --json`).
    pub fn document(&self) -> CriticalJson {
        let (omega, k) = match self.fixed {
            Fixed::Omega(o) => (Some(o), None),
            Fixed::K(k) => (None, Some(k)),
        };
        CriticalJson {
            model: self.model.name(),
            eh: self.eh,
            h_prime: self.h_prime,
            gamma: self.gamma,
            omega,
            k,
            st_critical: self.roots.clone(),
            unstable_st: self.unstable.iter().map(|&(lo, hi)| [Some(lo), hi.is_finite().then_some(hi)]).collect(),
        }
    }
}

/// The ND = 0 critical ẽh′ at Ω: unstable for ẽh′ between it and 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroNd {
    /// The model.
    pub model: Model,
    /// Ω.
    pub omega: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// The critical ẽh′.
    pub eh_critical: f64,
}

/// The ND = 0 critical ẽh′ of `model` at Ω, h′ and γ.
///
/// # Errors
/// A [`UserError`] naming `--omega`, `--h-prime` or `--gamma` when out of range.
pub fn zero_nd(model: Model, omega: f64, h_prime: f64, gamma: f64) -> Result<ZeroNd, UserError> {
    let eh_critical = seal_analytic::eh_critical_zero_nd(model, omega, h_prime, gamma).map_err(flag_err)?;
    Ok(ZeroNd { model, omega, h_prime, gamma, eh_critical })
}

impl ZeroNd {
    /// The text report.
    pub fn to_text(&self) -> String {
        let e = self.eh_critical;
        format!(
            "ND = 0 critical e h' ({}, Omega = {}, h' = {}): {}\n  unstable for {} < e h' < 0; stable otherwise\n",
            self.model.name(),
            show(self.omega),
            show(self.h_prime),
            digits(e, 9),
            digits(e, 6)
        )
    }

    /// The JSON document (`critical --zero-nd --json`).
    pub fn document(&self) -> ZeroNdCriticalJson {
        ZeroNdCriticalJson {
            model: self.model.name(),
            omega: self.omega,
            h_prime: self.h_prime,
            gamma: self.gamma,
            eh_critical: self.eh_critical,
        }
    }
}
