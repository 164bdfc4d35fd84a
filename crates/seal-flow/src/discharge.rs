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

impl DischargeModel {
    /// The model named `name` (`"laby3"` or `"constant"`) with the
    /// constant's per-fin values `cd`.
    ///
    /// # Errors
    /// A reason for the user, naming `model` or `cd`: an unknown name, a
    /// `cd` given to laby3, or constant without one.
    pub fn from_name(name: &str, cd: Option<Vec<f64>>) -> Result<Self, String> {
        match (name, cd) {
            ("laby3", None) => Ok(Self::Laby3),
            ("laby3", Some(_)) => Err("cd is for model = \"constant\": the laby3 model computes C_d from w/c".into()),
            ("constant", Some(v)) => Ok(Self::Constant(v)),
            ("constant", None) => Err("model = \"constant\" needs cd (one value or one per fin)".into()),
            (other, _) => Err(format!("model = '{other}' is unknown: expected laby3 or constant")),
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
mod tests {
    use super::*;

    fn reference() -> Vec<FinDischarge> {
        let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
        from_drawing(&c, &[0.15e-3; 4], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap()
    }

    #[test]
    fn the_theory_manual_reference_fins() {
        // docs/theory.md §13: four fins, c = 0.30, 0.30, 0.25, 0.30 mm, w = 0.15 mm, L = 3.175 mm.
        let f = reference();
        let want_cd = [0.65390063, 0.65390063, 0.65345882, 0.65390063];
        let want_mu = [1.0, 1.40318062, 1.33722067, 1.40318062];
        let want_kappa = [1.00801154, 1.29016118, 1.24531953, 1.29016118];
        for (j, fin) in f.iter().enumerate() {
            assert!((fin.cd - want_cd[j]).abs() < 5e-9, "fin {}: C_d {}", j + 1, fin.cd);
            assert!((fin.mu - want_mu[j]).abs() < 5e-9, "fin {}: mu {}", j + 1, fin.mu);
            assert!((fin.kappa - want_kappa[j]).abs() < 5e-9, "fin {}: kappa {}", j + 1, fin.kappa);
            assert_eq!(fin.effective_gap, fin.cd * fin.mu * fin.clearance);
        }
        // dH/dc = κ C_d μ: 0.659 at the first fin, 1.09 to 1.18 behind it
        // (from the reference values above).
        let dh: Vec<f64> = f.iter().map(FinDischarge::gap_sensitivity).collect();
        for (got, want) in dh.iter().zip([0.659_139_4, 1.183_775_4, 1.088_183_4, 1.183_775_4]) {
            assert!((got - want).abs() < 2e-6, "{dh:?}");
        }
    }

    #[test]
    fn kappa_is_the_log_slope_of_the_effective_gap() {
        // Central differences of ln H(c) against the analytic κ, every model.
        let (w, pitch) = (0.15e-3, 3.175e-3);
        let calibrated = DischargeModel::Calibrated {
            gaps: vec![0.2e-3; 3],
            at_clearances: vec![0.3e-3; 3],
            kappa: vec![0.9, 1.2, 1.4],
        };
        for model in [DischargeModel::Laby3, DischargeModel::Constant(vec![0.7; 3]), calibrated] {
            for carry in [CarryOver::Vermes, CarryOver::None] {
                if carry == CarryOver::Vermes && matches!(model, DischargeModel::Calibrated { .. }) {
                    continue;
                }
                for c0 in [0.05e-3, 0.2e-3, 0.6e-3, 1.2e-3] {
                    let h = |c: f64| {
                        from_drawing(&[c; 3], &[w; 3], pitch, &model, carry)
                            .unwrap()
                            .iter()
                            .map(|f| f.effective_gap.ln())
                            .collect::<Vec<_>>()
                    };
                    let eps = 1e-6;
                    let (up, dn) = (h(c0 * (1.0 + eps)), h(c0 * (1.0 - eps)));
                    let fins = from_drawing(&[c0; 3], &[w; 3], pitch, &model, carry).unwrap();
                    for j in 0..3 {
                        let fd = (up[j] - dn[j]) / ((1.0 + eps).ln() - (1.0 - eps).ln());
                        assert!(
                            (fd - fins[j].kappa).abs() < 1e-7,
                            "{model:?} {carry:?} c {c0} fin {j}: fd {fd} vs {}",
                            fins[j].kappa
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn calibrated_gaps_follow_their_power_law() {
        // H_0 = 0.21 mm measured at c_0 = 0.30 mm with κ = 1.3: at
        // c = 0.33 mm the gap is 0.21 (1.1)^1.3 = 0.2377 mm (1.1^1.3 =
        // exp(1.3 x 0.0953102) = 1.1319063), and κ is 1.3 there too.
        let model = DischargeModel::Calibrated {
            gaps: vec![0.21e-3, 0.25e-3],
            at_clearances: vec![0.30e-3, 0.30e-3],
            kappa: vec![1.3, 0.8],
        };
        let f = from_drawing(&[0.33e-3, 0.30e-3], &[0.15e-3; 2], 3.175e-3, &model, CarryOver::None).unwrap();
        assert!((f[0].effective_gap - 0.21e-3 * 1.131_906_34).abs() < 1e-12, "{:?}", f[0]);
        assert_eq!(f[1].effective_gap, 0.25e-3, "at its own clearance the measured gap");
        assert!((f[0].kappa - 1.3).abs() < 1e-14 && (f[1].kappa - 0.8).abs() < 1e-14);
        assert!(f.iter().all(|f| f.mu == 1.0 && !f.carry_over));
        // dH/dc = κ H/c.
        assert!((f[1].gap_sensitivity() - 0.8 * 0.25 / 0.30).abs() < 1e-14);
        // The carry-over is in the measured gap: asking for it again is refused.
        let e = from_drawing(&[0.3e-3; 2], &[0.15e-3; 2], 3.175e-3, &model, CarryOver::Vermes).unwrap_err();
        assert_eq!(e.param().map(|p| p.name), Some("carry_over"));
        for (bad, name) in [
            (
                DischargeModel::Calibrated { gaps: vec![0.2e-3], at_clearances: vec![0.3e-3; 2], kappa: vec![1.0; 2] },
                "gaps",
            ),
            (
                DischargeModel::Calibrated {
                    gaps: vec![0.2e-3; 2],
                    at_clearances: vec![0.3e-3; 2],
                    kappa: vec![1.0, 0.0],
                },
                "kappa",
            ),
            (
                DischargeModel::Calibrated {
                    gaps: vec![0.2e-3; 2],
                    at_clearances: vec![-0.3e-3; 2],
                    kappa: vec![1.0; 2],
                },
                "at_clearances",
            ),
        ] {
            let e = from_drawing(&[0.3e-3; 2], &[0.15e-3; 2], 3.175e-3, &bad, CarryOver::None).unwrap_err();
            assert_eq!(e.param().map(|p| p.name), Some(name));
        }
    }

    #[test]
    fn the_effective_gap_at_the_drawn_clearance_is_the_fins_own() {
        let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
        let d = Drawing::new(&c, &[0.15e-3; 4], 3.175e-3, DischargeModel::Laby3, CarryOver::Vermes).unwrap();
        for (j, f) in d.fins.iter().enumerate() {
            assert_eq!(d.effective_gap_at(j, f.clearance), Some(f.effective_gap));
            // Its log slope is κ.
            let e = 1e-6;
            let (up, dn) =
                (d.effective_gap_at(j, c[j] * (1.0 + e)).unwrap(), d.effective_gap_at(j, c[j] * (1.0 - e)).unwrap());
            assert!(((up.ln() - dn.ln()) / ((1.0 + e).ln() - (1.0 - e).ln()) - f.kappa).abs() < 1e-7);
        }
        assert_eq!(d.effective_gap_at(1, -1e-4), None);
        assert_eq!(d.effective_gap_at(1, 3e-3), None, "alpha >= 1");
    }

    #[test]
    fn unphysical_inputs_are_refused_by_name() {
        let name = |e: FlowError| e.param().map(|p| p.name).unwrap_or_default();
        let run = |c: &[f64], w: &[f64], m: &DischargeModel, co| from_drawing(c, w, 3e-3, m, co);
        // X = (L − w)/c below 1.29: α ≥ 1 at fin 2.
        assert_eq!(
            name(run(&[1e-3, 2.5e-3], &[0.1e-3; 2], &DischargeModel::Laby3, CarryOver::Vermes).unwrap_err()),
            "carry_over"
        );
        // The first fin has no carry-over, so the same clearance there is fine.
        assert!(run(&[2.5e-3, 1e-3], &[0.1e-3; 2], &DischargeModel::Laby3, CarryOver::Vermes).is_ok());
        assert_eq!(
            name(run(&[0.0, 1e-4], &[1e-4; 2], &DischargeModel::Laby3, CarryOver::None).unwrap_err()),
            "clearances"
        );
        assert_eq!(name(run(&[1e-4; 2], &[1e-4], &DischargeModel::Laby3, CarryOver::None).unwrap_err()), "tip_widths");
        assert_eq!(
            name(run(&[1e-4; 2], &[4e-3; 2], &DischargeModel::Laby3, CarryOver::None).unwrap_err()),
            "tip_widths"
        );
        let m = DischargeModel::Constant(vec![0.7, f64::NAN]);
        assert_eq!(name(run(&[1e-4; 2], &[1e-4; 2], &m, CarryOver::None).unwrap_err()), "cd");
        let m = DischargeModel::Constant(vec![0.7]);
        assert_eq!(name(run(&[1e-4; 2], &[1e-4; 2], &m, CarryOver::None).unwrap_err()), "cd");
    }

    /// The fin and quantity of a correlation refusal.
    fn refused(e: FlowError) -> (usize, &'static str, f64) {
        match e {
            FlowError::Correlation { fin, quantity, w_over_c, .. } => (fin, quantity, w_over_c),
            other => panic!("not a correlation refusal: {other}"),
        }
    }

    #[test]
    fn the_laby3_polynomial_is_refused_where_it_means_nothing() {
        // w/c = 10 (c = 15 µm, w = 150 µm): the polynomial gives
        // C_d = 0.67675 − 0.8519 + 8.78 − 18.19 + 11.1 = 1.51485 > 1.
        let (cd, _) = laby3(10.0);
        assert!((cd - 1.51485).abs() < 1e-12, "{cd}");
        let e =
            from_drawing(&[1.5e-5; 4], &[1.5e-4; 4], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap_err();
        assert_eq!(refused(e.clone()), (1, "C_d", 1.5e-4 / 1.5e-5));
        assert!(e.to_string().starts_with("fin 1: w/c = 10 gives C_d = 1.514"), "{e}");
        // Only the second fin out of range: it is the one named.
        let e =
            from_drawing(&[3e-4, 1.5e-5], &[1.5e-4; 2], 3.175e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
        assert_eq!(refused(e).0, 2);
        // w/c = 8.5: C_d = 0.935 is below 1, but κ = 1 + d ln C_d/d ln c is
        // negative (opening the clearance would shrink the gap): refused.
        let (cd, dln) = laby3(8.5);
        assert!(cd < 1.0 && 1.0 + dln < 0.0, "{cd} {dln}");
        let e = from_drawing(&[1e-5; 2], &[8.5e-5; 2], 3e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
        assert_eq!(refused(e).1, "kappa = d ln H/d ln c");
        // A clearance of 1e-12 m: refused, not an effective gap of 1e17 m.
        let e = from_drawing(&[1e-12, 1e-4], &[1.5e-4; 2], 3e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
        assert_eq!(refused(e).0, 1);
        // The constant model is no correlation: C_d as given, κ = 1.
        let m = DischargeModel::Constant(vec![0.7; 4]);
        let f = from_drawing(&[1.5e-5; 4], &[1.5e-4; 4], 3.175e-3, &m, CarryOver::None).unwrap();
        assert!(f.iter().all(|f| f.kappa == 1.0 && f.cd == 0.7));
    }

    #[test]
    fn between_the_fitted_range_and_the_limits_the_fins_are_warned_about() {
        // w/c = 8 (c = 15 µm, w = 120 µm): C_d = 0.84771, κ of fin 1 =
        // 1 − 8 C_d′(8)/C_d = 0.0524 (> 0, so evaluated), beyond the fit.
        let f =
            from_drawing(&[1.5e-5, 3e-4], &[1.2e-4; 2], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap();
        assert!((f[0].cd - 0.84771).abs() < 1e-9 && (f[0].kappa - 0.0524118).abs() < 1e-6, "{:?}", f[0]);
        assert_eq!(laby3_outside_fit(&f), vec![(1, 1.2e-4 / 1.5e-5)]);
        let w = laby3_fit_warning(&f).unwrap();
        assert!(w.contains("fin 1 (w/c = 8)") && !w.contains("fin 2"), "{w}");
        // w/c = 0.4 and 0.5: inside the fit, no warning.
        let f =
            from_drawing(&[3e-4, 3e-4], &[1.5e-4, 1.2e-4], 3.175e-3, &DischargeModel::Laby3, CarryOver::None).unwrap();
        assert_eq!(laby3_fit_warning(&f), None);
    }

    #[test]
    fn carry_over_per_fin() {
        // The reference fins with Vermes only at fin 3: fins 2 and 4 keep μ = 1.
        let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
        let d = Drawing::with_carry(
            &c,
            &[0.15e-3; 4],
            3.175e-3,
            DischargeModel::Laby3,
            CarryOver::Vermes,
            &[true, false, true, false],
        )
        .unwrap();
        let mu: Vec<f64> = d.fins.iter().map(|f| f.mu).collect();
        assert_eq!(mu[0], 1.0, "fin 1 never has carry-over");
        assert_eq!((mu[1], mu[3]), (1.0, 1.0));
        assert!((mu[2] - 1.33722067).abs() < 5e-9, "{mu:?}");
        assert_eq!(d.carry_over_fins(), vec![3]);
        // The law H(c) follows each fin's own flag.
        assert_eq!(d.effective_gap_at(1, 0.3e-3), Some(d.fins[1].effective_gap));
        assert!(
            Drawing::with_carry(&c, &[0.15e-3; 4], 3.175e-3, DischargeModel::Laby3, CarryOver::Vermes, &[true])
                .is_err()
        );
    }
}
