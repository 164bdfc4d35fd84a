//! Effective gaps from the drawing (docs/theory.md §13): a fin's effective
//! gap is H = C_d μ c, with c its geometric radial clearance, C_d its
//! discharge coefficient and μ the kinetic-energy carry-over factor of the
//! jet arriving from the fin upstream. The mode moves the geometric
//! clearance; the effective gap follows with the sensitivity
//! κ = d ln H/d ln c = 1 + d ln C_d/d ln c + d ln μ/d ln c, so that
//! δH = κ (H/c) δc (giving effective gaps directly means δH = δc).
//!
//! - Discharge coefficient `Laby3`: the polynomial of the Laby3 code (as
//!   ROSS's `LabyrinthSeal` uses it) in s = w/c, the tip width over the
//!   clearance, C_d = 0.67675 − 0.08519 s + 0.0878 s² − 0.01819 s³ +
//!   0.00111 s⁴, fitted for s of order [`LABY3_S_RANGE`]; or `Constant`
//!   (from steady CFD, as the paper recommends), d ln C_d/d ln c = 0.
//! - Carry-over `Vermes` for fins 2…N (fin 1 sees the plenum, μ_1 = 1):
//!   X = (L − w)/c, α = 8.52/(X + 7.23), μ = 1/√(1 − α); α ≥ 1 is not
//!   physical and is refused. `None` for interlocking fins (as ROSS) or when
//!   switched off.

use crate::error::FlowError;
use crate::param::{ParamError, check};

/// The s = w/c range over which the Laby3 polynomial was fitted; outside it
/// the caller warns.
pub const LABY3_S_RANGE: (f64, f64) = (0.1, 5.0);

/// The Laby3 polynomial's coefficients, lowest power first.
const LABY3: [f64; 5] = [0.67675, -0.08519, 0.0878, -0.01819, 0.00111];

/// How the discharge coefficient is found.
#[derive(Debug, Clone, PartialEq)]
pub enum DischargeModel {
    /// The Laby3 polynomial in w/c.
    Laby3,
    /// Given values, one per fin (C_d does not depend on the clearance).
    Constant(Vec<f64>),
    /// The Laby3 polynomial times a factor s > 0, as a calibration to
    /// measured data gives it (docs/theory.md §16): C_d = s C_d,Laby3(w/c),
    /// whose κ is Laby3's.
    ScaledLaby3(f64),
    /// Effective gaps measured at reference clearances, with their
    /// sensitivity κ per fin (docs/theory.md §16): the power law
    /// H_j(c) = H_j,0 (c/c_j,0)^κ_j, whose d ln H/d ln c is κ_j at every c.
    /// The measured gap holds C_d μ together: no carry-over is applied on
    /// top (μ = 1, C_d = H/c is the product).
    Calibrated {
        /// H_j,0 per fin, m.
        gaps: Vec<f64>,
        /// c_j,0 per fin, the clearances H_j,0 was measured at, m.
        at_clearances: Vec<f64>,
        /// κ_j per fin.
        kappa: Vec<f64>,
    },
}

/// The name of a discharge model as case files write it (`[discharge]
/// model`): what serde reads, and what [`DischargeModel::kind`] gives back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DischargeKind {
    /// The Laby3 polynomial in w/c (the default), or its scaled form.
    #[default]
    Laby3,
    /// Given values, `cd`.
    Constant,
    /// Measured gaps with their κ (docs/theory.md §16), as a calibration
    /// writes them.
    Calibrated,
}

impl DischargeKind {
    /// The name as written in case files.
    pub fn name(self) -> &'static str {
        match self {
            DischargeKind::Laby3 => "laby3",
            DischargeKind::Constant => "constant",
            DischargeKind::Calibrated => "calibrated",
        }
    }
}

impl DischargeModel {
    /// The kind of this model, by its name in case files.
    pub fn kind(&self) -> DischargeKind {
        match self {
            Self::Laby3 | Self::ScaledLaby3(_) => DischargeKind::Laby3,
            Self::Constant(_) => DischargeKind::Constant,
            Self::Calibrated { .. } => DischargeKind::Calibrated,
        }
    }

    /// The model of kind `kind` (laby3 or constant) with the constant's
    /// per-fin values `cd`.
    ///
    /// # Errors
    /// A reason for the user, naming `model` or `cd`: a `cd` given to
    /// laby3, constant without one, or calibrated (its gaps, clearances and
    /// κ make [`DischargeModel::Calibrated`] itself).
    pub fn of(kind: DischargeKind, cd: Option<Vec<f64>>) -> Result<Self, String> {
        match (kind, cd) {
            (DischargeKind::Laby3, None) => Ok(Self::Laby3),
            (DischargeKind::Laby3, Some(_)) => {
                Err("cd is for model = \"constant\": the laby3 model computes C_d from w/c".into())
            }
            (DischargeKind::Constant, Some(v)) => Ok(Self::Constant(v)),
            (DischargeKind::Constant, None) => Err("model = \"constant\" needs cd (one value or one per fin)".into()),
            (DischargeKind::Calibrated, _) => {
                Err("model = \"calibrated\" is made of gaps, at_clearances and kappa (DischargeModel::Calibrated)"
                    .into())
            }
        }
    }

    /// The model named `name` (`"laby3"` or `"constant"`) with the
    /// constant's per-fin values `cd`: [`DischargeModel::of`] by name.
    ///
    /// # Errors
    /// As [`DischargeModel::of`], and an unknown name.
    pub fn from_name(name: &str, cd: Option<Vec<f64>>) -> Result<Self, String> {
        match name {
            "laby3" => Self::of(DischargeKind::Laby3, cd),
            "constant" => Self::of(DischargeKind::Constant, cd),
            other => Err(format!("model = '{other}' is unknown: expected laby3 or constant")),
        }
    }
}

/// Whether a fin's jet carries kinetic energy into the next fin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CarryOver {
    /// Vermes' carry-over factor for fins 2…N.
    Vermes,
    /// None (interlocking fins, or switched off): μ = 1.
    None,
}

impl CarryOver {
    /// The model named `"vermes"` or `"none"`.
    ///
    /// # Errors
    /// A reason for the user naming `carry_over`.
    pub fn from_name(name: &str) -> Result<Self, String> {
        match name {
            "vermes" => Ok(Self::Vermes),
            "none" => Ok(Self::None),
            other => Err(format!("carry_over = '{other}' is unknown: expected vermes or none")),
        }
    }
}

/// One fin from the drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinDischarge {
    /// Geometric radial clearance c, m.
    pub clearance: f64,
    /// Tip width w, m.
    pub tip_width: f64,
    /// Discharge coefficient C_d.
    pub cd: f64,
    /// Carry-over factor μ (1 for fin 1 and without carry-over).
    pub mu: f64,
    /// κ = d ln H/d ln c.
    pub kappa: f64,
    /// Effective gap H = C_d μ c, m.
    pub effective_gap: f64,
    /// Whether Vermes' carry-over applies to this fin (μ from the jet of
    /// the fin upstream; never fin 1).
    pub carry_over: bool,
}

impl FinDischarge {
    /// dH/dc = κ C_d μ: how the effective gap follows the geometric
    /// clearance (1 when effective gaps are given directly).
    pub fn gap_sensitivity(&self) -> f64 {
        self.kappa * self.effective_gap / self.clearance
    }
}

/// C_d(s) of the Laby3 polynomial and d ln C_d/d ln c = −s C_d′(s)/C_d.
pub fn laby3(s: f64) -> (f64, f64) {
    let cd = LABY3.iter().rev().fold(0.0, |acc, &a| acc * s + a);
    let slope = LABY3.iter().enumerate().skip(1).rev().fold(0.0, |acc, (k, &a)| acc * s + k as f64 * a);
    (cd, -s * slope / cd)
}

/// Vermes' carry-over of a fin with X = (L − w)/c: (μ, d ln μ/d ln c), or
/// `None` when α = 8.52/(X + 7.23) ≥ 1 (no physical μ).
pub fn vermes(x: f64) -> Option<(f64, f64)> {
    let alpha = 8.52 / (x + 7.23);
    if !(0.0..1.0).contains(&alpha) {
        return None;
    }
    let d_alpha = alpha * x / (x + 7.23);
    Some(((1.0 - alpha).sqrt().recip(), 0.5 * d_alpha / (1.0 - alpha)))
}

/// A labyrinth from the drawing: its fins and the models that made them,
/// so that the effective gap can be evaluated at any clearance (the
/// nonlinear run's H_j(c_j(t))).
#[derive(Debug, Clone, PartialEq)]
pub struct Drawing {
    /// Every fin at its drawn clearance.
    pub fins: Vec<FinDischarge>,
    /// The discharge model.
    pub model: DischargeModel,
    /// The carry-over model as asked for (per fin: [`FinDischarge::carry_over`]).
    pub carry_over: CarryOver,
    /// The pitch L, m.
    pub pitch: f64,
}

impl Drawing {
    /// The labyrinth of [`from_drawing`] with its models.
    ///
    /// # Errors
    /// As [`from_drawing`].
    pub fn new(
        clearances: &[f64],
        tip_widths: &[f64],
        pitch: f64,
        model: DischargeModel,
        carry_over: CarryOver,
    ) -> Result<Self, FlowError> {
        let carry = vec![carry_over == CarryOver::Vermes; clearances.len()];
        Self::with_carry(clearances, tip_widths, pitch, model, carry_over, &carry)
    }

    /// As [`Drawing::new`], with Vermes' carry-over only at the fins where
    /// `carry` is true (one flag per fin; fin 1 never has any): a stepped
    /// seal's default, where a step larger than the clearance or a riser
    /// breaks the jet (docs/theory.md §14).
    ///
    /// # Errors
    /// As [`from_drawing`]; `carry` of another length than the clearances
    /// names `carry_over`.
    pub fn with_carry(
        clearances: &[f64],
        tip_widths: &[f64],
        pitch: f64,
        model: DischargeModel,
        carry_over: CarryOver,
        carry: &[bool],
    ) -> Result<Self, FlowError> {
        check::count("carry_over", carry.len(), clearances.len(), "one flag per fin")?;
        let fins = fins_of(clearances, tip_widths, pitch, &model, carry)?;
        Ok(Self { fins, model, carry_over, pitch })
    }

    /// Every fin's drawn clearance c, m.
    pub fn clearances(&self) -> Vec<f64> {
        self.fins.iter().map(|f| f.clearance).collect()
    }

    /// Every fin's effective gap H = C_d μ c, m.
    pub fn effective_gaps(&self) -> Vec<f64> {
        self.fins.iter().map(|f| f.effective_gap).collect()
    }

    /// The fins (1-based) that have Vermes' carry-over.
    pub fn carry_over_fins(&self) -> Vec<usize> {
        self.fins.iter().enumerate().filter(|(_, f)| f.carry_over).map(|(j, _)| j + 1).collect()
    }

    /// Fin `j`'s (0-based) effective gap C_d(c) μ(c) c at clearance `c`
    /// (its tip width and models as drawn), or `None` where that clearance
    /// has no physical gap (c ≤ 0, or α ≥ 1).
    pub fn effective_gap_at(&self, j: usize, c: f64) -> Option<f64> {
        let f = self.fins.get(j)?;
        fin(j, c, f.tip_width, self.pitch, &self.model, f.carry_over).ok().map(|f| f.effective_gap)
    }
}

/// Every fin's C_d, μ, κ and effective gap from its clearance and tip width
/// and the pitch L (docs/theory.md §13).
///
/// # Errors
/// [`FlowError::Param`] naming `clearances`, `tip_widths` (finite, > 0, as
/// many as the fins, a tip narrower than the pitch), `cd` (finite, in
/// (0, 2]; one per fin) or `carry_over` (α ≥ 1 at a fin: its X = (L − w)/c
/// is below 1.29); [`FlowError::Correlation`] where a fin's w/c takes the
/// Laby3 C_d out of (0, 1] or κ to 0 or below ([`LABY3_CD_LIMIT`]).
pub fn from_drawing(
    clearances: &[f64],
    tip_widths: &[f64],
    pitch: f64,
    model: &DischargeModel,
    carry_over: CarryOver,
) -> Result<Vec<FinDischarge>, FlowError> {
    fins_of(clearances, tip_widths, pitch, model, &vec![carry_over == CarryOver::Vermes; clearances.len()])
}

/// [`from_drawing`] with carry-over per fin.
fn fins_of(
    clearances: &[f64],
    tip_widths: &[f64],
    pitch: f64,
    model: &DischargeModel,
    carry: &[bool],
) -> Result<Vec<FinDischarge>, FlowError> {
    let pitch = check::positive("pitch", pitch)?;
    if clearances.len() < 2 {
        return Err(ParamError {
            name: "clearances",
            value: clearances.len() as f64,
            range: "a list of at least 2 fins",
        }
        .into());
    }
    check::count("tip_widths", tip_widths.len(), clearances.len(), "one per fin")?;
    if let DischargeModel::Constant(cd) = model
        && cd.len() != clearances.len()
    {
        return Err(ParamError { name: "cd", value: cd.len() as f64, range: "one value, or one per fin" }.into());
    }
    if let DischargeModel::Calibrated { gaps, at_clearances, kappa } = model {
        check::count("gaps", gaps.len(), clearances.len(), "one per fin")?;
        check::count("at_clearances", at_clearances.len(), clearances.len(), "one per fin")?;
        check::count("kappa", kappa.len(), clearances.len(), "one per fin")?;
        if carry.iter().skip(1).any(|&c| c) {
            return Err(ParamError {
                name: "carry_over",
                value: 1.0,
                range: "none with calibrated gaps (the measured gap holds the carry-over)",
            }
            .into());
        }
    }
    clearances
        .iter()
        .zip(tip_widths)
        .zip(carry)
        .enumerate()
        .map(|(j, ((&c, &w), &k))| fin(j, c, w, pitch, model, k))
        .collect()
}

/// The range of a Laby3 C_d that means anything. Every fin from the drawing
/// is checked against three limits (docs/theory.md §13), and refused with
/// [`FlowError::Correlation`] outside them: a discharge coefficient in
/// (0, 1] (a sharp fin's jet contracts; above 1 the fitted polynomial has
/// left its data, which happens from w/c ≈ 8.85), a carry-over factor μ
/// that is finite and ≥ 1, and a gap sensitivity κ = d ln H/d ln c > 0
/// (opening a clearance opens the gap; the Laby3 κ turns negative from
/// w/c ≈ 8.04). Between the fitted range [`LABY3_S_RANGE`] and these limits
/// the caller warns ([`laby3_fit_warning`]).
pub const LABY3_CD_LIMIT: &str = "in (0, 1] (a fin's discharge coefficient)";

/// Fin `j` (0-based; fin 0 sees the plenum and has no carry-over) of
/// clearance `c` and tip width `w` in a labyrinth of pitch `pitch`, with
/// Vermes' carry-over where `carry` (and j > 0).
fn fin(j: usize, c: f64, w: f64, pitch: f64, model: &DischargeModel, carry: bool) -> Result<FinDischarge, FlowError> {
    let c = check::positive("clearances", c)?;
    let w = check::positive("tip_widths", w)?;
    if w >= pitch {
        return Err(ParamError { name: "tip_widths", value: w, range: "below the pitch L" }.into());
    }
    let s = w / c;
    let outside = |correlation, quantity, value, limit| FlowError::Correlation {
        fin: j + 1,
        w_over_c: s,
        correlation,
        quantity,
        value,
        limit,
    };
    let (cd, dln_cd) = match model {
        DischargeModel::Laby3 | DischargeModel::ScaledLaby3(_) => {
            let (cd, dln_cd) = laby3(s);
            if !(cd.is_finite() && cd > 0.0 && cd <= 1.0) {
                return Err(outside("Laby3", "C_d", cd, LABY3_CD_LIMIT));
            }
            match model {
                DischargeModel::ScaledLaby3(k) if !(k.is_finite() && *k > 0.0 && k * cd <= 2.0) => {
                    return Err(ParamError {
                        name: "cd_scale",
                        value: *k,
                        range: "finite, > 0, with cd_scale x C_d <= 2",
                    }
                    .into());
                }
                DischargeModel::ScaledLaby3(k) => (k * cd, dln_cd),
                _ => (cd, dln_cd),
            }
        }
        DischargeModel::Constant(v) => {
            let cd = v[j];
            if !(cd.is_finite() && cd > 0.0 && cd <= 2.0) {
                return Err(ParamError { name: "cd", value: cd, range: "finite, in (0, 2]" }.into());
            }
            (cd, 0.0)
        }
        DischargeModel::Calibrated { gaps, at_clearances, kappa } => {
            let h0 = check::positive("gaps", gaps[j])?;
            let c0 = check::positive("at_clearances", at_clearances[j])?;
            let k = check::positive("kappa", kappa[j])?;
            // H = H_0 (c/c_0)^κ, so C_d μ = H/c and d ln(H/c)/d ln c = κ − 1.
            (h0 * (c / c0).powf(k) / c, k - 1.0)
        }
    };
    let (mu, dln_mu) = match carry {
        true if j > 0 => vermes((pitch - w) / c).ok_or(ParamError {
            name: "carry_over",
            value: (pitch - w) / c,
            range: "X = (L - w)/c above 1.29 at every fin 2..N (Vermes' alpha = 8.52/(X + 7.23) < 1)",
        })?,
        _ => (1.0, 0.0),
    };
    if !(mu.is_finite() && mu >= 1.0) {
        return Err(outside("Vermes", "mu", mu, "finite and >= 1"));
    }
    let kappa = 1.0 + dln_cd + dln_mu;
    if !(kappa.is_finite() && kappa > 0.0) {
        let correlation =
            if matches!(model, DischargeModel::Laby3 | DischargeModel::ScaledLaby3(_)) { "Laby3" } else { "Vermes" };
        return Err(outside(correlation, "kappa = d ln H/d ln c", kappa, "> 0 (opening the clearance opens the gap)"));
    }
    Ok(FinDischarge {
        clearance: c,
        tip_width: w,
        cd,
        mu,
        kappa,
        effective_gap: cd * mu * c,
        carry_over: carry && j > 0,
    })
}

/// The fins (1-based) whose w/c lies outside the range the Laby3
/// polynomial was fitted on, [`LABY3_S_RANGE`], with their w/c: still
/// evaluated (their C_d, μ and κ are within the limits of [`LABY3_CD_LIMIT`]) but to be
/// warned about.
pub fn laby3_outside_fit(fins: &[FinDischarge]) -> Vec<(usize, f64)> {
    let (lo, hi) = LABY3_S_RANGE;
    fins.iter()
        .enumerate()
        .map(|(j, f)| (j + 1, f.tip_width / f.clearance))
        .filter(|(_, s)| !(lo..=hi).contains(s))
        .collect()
}

/// The warning for [`laby3_outside_fit`]'s fins (`None` when every fin is
/// inside the fitted range): one line, every such fin with its w/c to five
/// digits, and what to do.
pub fn laby3_fit_warning(fins: &[FinDischarge]) -> Option<String> {
    let out = laby3_outside_fit(fins);
    if out.is_empty() {
        return None;
    }
    let (lo, hi) = LABY3_S_RANGE;
    let list: Vec<String> =
        out.iter().map(|(j, s)| format!("fin {j} (w/c = {})", crate::param::show_digits(*s, 5))).collect();
    Some(format!(
        "[discharge] laby3: {} outside w/c = {lo}..{hi}, where the Laby3 C_d polynomial was fitted: its C_d and kappa there are extrapolated (give model = \"constant\" with a C_d from CFD)",
        list.join(", ")
    ))
}

#[cfg(test)]
mod tests;
