//! The effective gaps from the drawing (docs/theory.md §13): `[geometry]
//! clearances` and tip widths through `[discharge]`, the stepped
//! carry-over default and the modes' gap changes δH = κ (H/c) δc.

use super::{CaseFile, CaseMode, DischargeKind, FinsOn};
use crate::error::{UserError, param_message};
use seal_flow::FlowError;
use seal_linear::{GeneralShape, LinearError, Mode, Shape, c64};

impl CaseFile {
    /// The fins from the drawing: `[geometry] clearances` with `tip_width`
    /// or `tip_widths`, and `[discharge]`; `None` without clearances.
    pub(super) fn drawing(
        &self,
        source: &str,
    ) -> Result<Option<(seal_flow::discharge::Drawing, DrawingInputs)>, UserError> {
        use seal_flow::discharge::{CarryOver, DischargeModel};
        let err = |msg: String| UserError::new(format!("{source}: {msg}"));
        let g = &self.geometry;
        let Some(c) = &g.clearances else {
            if g.tip_width.is_some() || g.tip_widths.is_some() || self.discharge.is_some() {
                return Err(err(
                    "[geometry] tip_width and [discharge] go with clearances = [c1, ..., cN] (the geometric clearances from the drawing, m)".into(),
                ));
            }
            return Ok(None);
        };
        let n = c.len();
        if n < 2 {
            return Err(err("[geometry] clearances must list at least 2 fins".into()));
        }
        let widths = match (g.tip_width, &g.tip_widths) {
            (Some(w), None) => vec![w; n],
            (None, Some(v)) if v.len() == n => v.clone(),
            (None, Some(v)) => {
                return Err(err(format!(
                    "[geometry] tip_widths has {} values but clearances has {n}: one per fin",
                    v.len()
                )));
            }
            (Some(_), Some(_)) => return Err(err("[geometry] give tip_width or tip_widths, not both".into())),
            (None, None) => {
                return Err(err(
                    "[geometry] clearances need the fin tip width: tip_width = w (m) or tip_widths = [...]".into(),
                ));
            }
        };
        let section = self.discharge.clone().unwrap_or_default();
        let model = discharge_model(&section, n).map_err(err)?;
        let calibrated = matches!(model, DischargeModel::Calibrated { .. });
        let interlocking = self.swirl.as_ref().and_then(|s| s.fins_on) == Some(FinsOn::Interlocking);
        let carry = match section.carry_over {
            Some(CarryOver::Vermes) if calibrated => {
                return Err(err(
                    "[discharge] carry_over = \"vermes\" with model = \"calibrated\": the measured gaps already hold the carry-over (leave carry_over out)".into(),
                ));
            }
            None if calibrated => CarryOver::None,
            Some(CarryOver::Vermes) if interlocking => {
                return Err(err(
                    "[discharge] carry_over = \"vermes\" with [swirl] fins_on = \"interlocking\": interlocking fins have no carry-over".into(),
                ));
            }
            Some(carry) => carry,
            None if interlocking => CarryOver::None,
            None => CarryOver::Vermes,
        };
        // Per fin: Vermes' carry-over where asked for; by default not where
        // the tip radius steps by more than the fin's clearance or the fin
        // faces a riser, since the jet then meets the step, not the next
        // clearance (docs/theory.md §14). `carry_over = "vermes"` forces it.
        // The drawing is read before the geometry is built: the radii and
        // normals as written.
        let inputs = DrawingInputs {
            widths,
            pitch: g.pitch,
            model,
            carry,
            asked: section.carry_over,
            radii: g.tip_radii.clone().unwrap_or_else(|| vec![g.radius.unwrap_or(0.0); n]),
            normals: g.land_normals.clone(),
            land: g.land.unwrap_or_default(),
        };
        let drawing = inputs.draw(c).map_err(|e| inputs.error(e, c, g.tip_width.is_some(), source))?;
        Ok(Some((drawing, inputs)))
    }
}

/// How the geometry breaks the jet arriving at a fin (docs/theory.md §14),
/// so that Vermes' straight-through carry-over does not hold there.
/// The discharge model `[discharge]` (`section`) asks for, for `n` fins.
///
/// # Errors
/// The message (without the file's name) of fields that do not go
/// together or lists of the wrong length.
fn discharge_model(
    section: &super::DischargeSection,
    n: usize,
) -> Result<seal_flow::discharge::DischargeModel, String> {
    use seal_flow::discharge::DischargeModel;
    Ok(if section.model == DischargeKind::Calibrated {
        if section.cd.is_some() || section.cd_scale.is_some() {
            return Err(
                "[discharge] cd and cd_scale are for model = \"constant\" and \"laby3\": model = \"calibrated\" gives gaps, at_clearances and kappa".into(),
            );
        }
        let list = |name: &str, v: &Option<Vec<f64>>| match v {
            Some(v) if v.len() == n => Ok(v.clone()),
            Some(v) => Err(format!("[discharge] {name} has {} values but the seal has {n} fins: one per fin", v.len())),
            None => Err(format!("[discharge] model = \"calibrated\" needs {name} (one per fin)")),
        };
        DischargeModel::Calibrated {
            gaps: list("gaps", &section.gaps)?,
            at_clearances: list("at_clearances", &section.at_clearances)?,
            kappa: list("kappa", &section.kappa)?,
        }
    } else {
        if section.gaps.is_some() || section.at_clearances.is_some() || section.kappa.is_some() {
            return Err(
                "[discharge] gaps, at_clearances and kappa are for model = \"calibrated\" (measured gaps with their sensitivity)".into(),
            );
        }
        let cd = match &section.cd {
            None => None,
            Some(v) => Some(v.to_vec(n).ok_or_else(|| {
                format!(
                    "[discharge] cd has {} values but the seal has {n} fins: give one value for every fin or one per fin",
                    v.len()
                )
            })?),
        };
        let model = DischargeModel::of(section.model, cd).map_err(|m| format!("[discharge] {m}"))?;
        match (model, section.cd_scale) {
            (m, None) => m,
            (DischargeModel::Laby3, Some(k)) => DischargeModel::ScaledLaby3(k),
            (_, Some(_)) => {
                return Err(
                    "[discharge] cd_scale is a factor on the Laby3 C_d (model = \"laby3\"): with model = \"constant\" give the calibrated cd itself".into(),
                );
            }
        }
    })
}

/// What the drawing's fins are resolved from besides their clearances:
/// kept with the case, so that a typed edit of the clearances draws the
/// fins again (docs/theory.md §13, §14) without the case file.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct DrawingInputs {
    widths: Vec<f64>,
    pitch: f64,
    model: seal_flow::discharge::DischargeModel,
    carry: seal_flow::discharge::CarryOver,
    /// `[discharge] carry_over` as written (`None`: by the jet's breaks).
    asked: Option<seal_flow::discharge::CarryOver>,
    /// The tip radii, normals and land as written.
    radii: Vec<f64>,
    normals: Option<Vec<[f64; 2]>>,
    land: seal_linear::Land,
}

impl DrawingInputs {
    /// Per fin, whether it has Vermes' carry-over at `clearances`: where
    /// asked for; by default not where the tip radius steps by more than
    /// the fin's clearance or the fin faces a riser, since the jet then
    /// meets the step, not the next clearance (docs/theory.md §14).
    fn per_fin(&self, clearances: &[f64]) -> Vec<bool> {
        use seal_flow::discharge::CarryOver;
        (0..clearances.len())
            .map(|j| match (self.carry, self.asked) {
                (CarryOver::None, _) => false,
                (CarryOver::Vermes, Some(_)) => true,
                (CarryOver::Vermes, None) => {
                    !jet_break(j, &self.radii, clearances[j], self.normals.as_deref(), self.land).any()
                }
            })
            .collect()
    }

    /// The one-line error of the fins drawn at `c` (m, one per fin) that
    /// failed with `e`, naming the field (`tip_width_given`: the file gives
    /// one `tip_width`, not `tip_widths`). The one place the file's load
    /// and a typed edit of its clearances make it.
    pub(super) fn error(&self, e: FlowError, c: &[f64], tip_width_given: bool, source: &str) -> UserError {
        let err = |msg: String| UserError::new(format!("{source}: {msg}"));
        let (n, widths, per_fin) = (c.len(), &self.widths, self.per_fin(c));
        if let FlowError::Correlation { fin, w_over_c, correlation, quantity, value, limit } = e {
            let (lo, hi) = seal_flow::discharge::LABY3_S_RANGE;
            let show = seal_flow::param::show_digits;
            return err(format!(
                    "[geometry] clearances: fin {fin} has w/c = {} (tip width {} m over clearance {} m), where the {correlation} correlation (fitted for w/c of order {lo}..{hi}) gives {quantity} = {}, which must be {limit}: it means nothing there; check the clearance and tip width, or give [discharge] model = \"constant\" with a C_d from CFD",
                    show(w_over_c, 5),
                    show(widths[fin - 1], 5),
                    show(c[fin - 1], 5),
                    show(value, 5)
                ))
                .about("[geometry] clearances");
        }
        let Some(p) = e.param() else { return err(e.to_string()) };
        match p.name {
            "carry_over" => {
                // The first fin whose carry-over has no physical μ; p.value is its X.
                let fin = (1..n)
                    .find(|&j| per_fin[j] && seal_flow::discharge::vermes((self.pitch - widths[j]) / c[j]).is_none())
                    .map_or(2, |j| j + 1);
                err(format!(
                        "[discharge] carry_over = vermes: at fin {fin} X = (L - w)/c = {} gives alpha = 8.52/(X + 7.23) >= 1, which is not physical (X must exceed 1.29: a clearance well below the pitch); use carry_over = \"none\" or check clearances",
                        seal_flow::param::show_digits(p.value, 5)
                    ))
                    .about("[discharge] carry_over")
            }
            name => {
                let field = match name {
                    "cd" | "gaps" | "at_clearances" | "kappa" => format!("[discharge] {name}"),
                    "tip_widths" if tip_width_given => "[geometry] tip_width".to_owned(),
                    name => format!("[geometry] {name}"),
                };
                err(param_message(&field, p)).about(field)
            }
        }
    }

    /// The fins drawn at `clearances` (m, one per fin).
    ///
    /// # Errors
    /// As [`seal_flow::discharge::Drawing::with_carry`].
    pub(super) fn draw(&self, clearances: &[f64]) -> Result<seal_flow::discharge::Drawing, FlowError> {
        seal_flow::discharge::Drawing::with_carry(
            clearances,
            &self.widths,
            self.pitch,
            self.model.clone(),
            self.carry,
            &self.per_fin(clearances),
        )
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct JetBreak {
    /// The tip radius steps by more than the fin's clearance.
    pub(super) step: bool,
    /// The fin faces a riser (its land normal is not the radial one).
    pub(super) riser: bool,
}

impl JetBreak {
    pub(super) fn any(self) -> bool {
        self.step || self.riser
    }
}

/// How the jet arriving at fin `j` (0-based; fin 0 sees the plenum) is
/// broken, for tip radii `radii`, the fin's clearance, the land normals as
/// given (or kept) and the land's side: the one rule of the stepped
/// carry-over default and of its warnings.
pub(super) fn jet_break(
    j: usize,
    radii: &[f64],
    clearance: f64,
    normals: Option<&[[f64; 2]]>,
    land: seal_linear::Land,
) -> JetBreak {
    if j == 0 {
        return JetBreak::default();
    }
    JetBreak {
        step: radii.get(j).zip(radii.get(j - 1)).is_some_and(|(a, b)| (a - b).abs() > clearance),
        riser: normals.and_then(|v| v.get(j)).is_some_and(|&nv| seal_linear::normal_faces_riser(nv, land)),
    }
}

/// A mode with its gap changes as the drawing makes them (docs/theory.md
/// §13): the mode moves the geometric clearances (a rigid rotation about r
/// by (r − ξ_j) per radian, a general shape by its listed gap changes), and
/// the effective gaps follow by δH_j = κ_j (H_j/c_j) δc_j; the cavity area
/// changes are geometric as they are. A rotation becomes the general shape
/// δH_j = κ_j (H_j/c_j)(r − ξ_j), δA_k = L (r − ξ̄_k).
///
/// # Errors
/// A shape that does not fit the fins, or a mode the linear layer refuses.
pub fn drawn_mode(
    m: &Mode,
    fins: &[seal_flow::discharge::FinDischarge],
    positions: &[f64],
    pitch: f64,
) -> Result<Mode, LinearError> {
    let dh_dc = fins.iter().map(seal_flow::discharge::FinDischarge::gap_sensitivity);
    let (gap, area): (Vec<c64>, Vec<c64>) = match m.shape() {
        Shape::Torsion { centre } => (
            positions.iter().zip(dh_dc).map(|(x, k)| c64::new(k * (centre - x), 0.0)).collect(),
            positions.windows(2).map(|w| c64::new(pitch * (centre - 0.5 * (w[0] + w[1])), 0.0)).collect(),
        ),
        Shape::General(s) => (s.gap_change().iter().zip(dh_dc).map(|(z, k)| z * k).collect(), s.area_change().to_vec()),
    };
    Mode::general(m.frequency(), m.nodal_diameter(), GeneralShape::new(gap, area)?, m.amplitude(), m.modal_inertia())
}

pub(super) fn from_drawing_modes(
    modes: &mut [CaseMode],
    fins: &[seal_flow::discharge::FinDischarge],
    positions: &[f64],
    pitch: f64,
    source: &str,
) -> Result<(), UserError> {
    for m in modes {
        let drawn =
            drawn_mode(m.mode(), fins, positions, pitch).map_err(|e| UserError::new(format!("{source}: {e}")))?;
        m.solved_as(drawn);
    }
    Ok(())
}
