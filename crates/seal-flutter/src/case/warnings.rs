//! The validity warnings of a case (docs/theory.md §12), one function for a
//! case loaded and a case edited.

use super::drawing::{JetBreak, jet_break};
use super::{Case, CaseMode};
use crate::error::UserError;

impl Case {
    /// The case's validity warnings (docs/theory.md §12), computed from
    /// what it holds, the same for a case loaded and a case edited
    /// ([`Case::edited`]): the model's limits, the honeycomb's, the Laby3
    /// fit's range (`laby3`: the drawing's C_d is Laby3's), land normals
    /// that point away from the land, and Vermes' carry-over where a step or
    /// a riser breaks the jet.
    ///
    /// # Errors
    /// A mode the validity check cannot read.
    pub(crate) fn collect_warnings(&mut self, laby3: bool) -> Result<(), UserError> {
        self.warnings = crate::validity::check(&self.seal, self.modes.iter().map(CaseMode::mode), &self.source)?;
        self.warnings.extend(crate::honeycomb::warnings(
            self.seal.geometry(),
            self.swirl_stationary.is_some(),
            self.drawing.is_some(),
        ));
        // The Laby3 polynomial outside the w/c range it was fitted on (but
        // inside the limits where it still means something).
        if let (Some(d), true) = (&self.drawing, laby3)
            && let Some(w) = seal_flow::discharge::laby3_fit_warning(&d.fins)
        {
            self.warnings.push(w);
        }
        // A land normal whose radial part points away from the land's side
        // (absolute coordinates: n_r ≥ 0 toward a land outside, ≤ 0 inside)
        // turns the sign of that fin's gap change: most likely a normal
        // written toward +r for a land inside (docs/theory.md §14).
        if let Some(normals) = self.seal.geometry().land_normals() {
            let s = self.seal.geometry().land().sign();
            let away: Vec<String> = normals
                .iter()
                .enumerate()
                .filter(|(_, n)| s * n[1] < 0.0)
                .map(|(j, _)| format!("fin {}", j + 1))
                .collect();
            if !away.is_empty() {
                self.warnings.push(format!(
                    "[geometry] land_normals of {} point away from the land (land = \"{}\"): the normal goes from the tip toward its land in absolute (z, r), n_r {} 0, or a gap opens where it closes",
                    away.join(", "),
                    self.seal.geometry().land().name(),
                    if s > 0.0 { ">=" } else { "<=" }
                ));
            }
        }
        // Vermes' carry-over is a straight-through correlation: where the tip
        // radius steps by more than the next fin's clearance, the jet meets
        // the step instead of the next clearance (docs/theory.md §14). The
        // default leaves those fins without it; this warns where
        // `carry_over = "vermes"` forced it.
        if let Some(d) = &self.drawing {
            let geometry = self.seal.geometry();
            let (radii, normals, land) = (geometry.tip_radii(), geometry.land_normals(), geometry.land());
            // The fins with carry-over whose jet the geometry breaks, by how.
            let broken = |how: fn(JetBreak) -> bool| -> Vec<String> {
                (1..radii.len())
                    .filter(|&j| d.fins.get(j).is_some_and(|f| f.carry_over))
                    .filter(|&j| how(jet_break(j, radii, d.fins[j].clearance, normals, land)))
                    .map(|j| format!("fin {}", j + 1))
                    .collect()
            };
            let stepped = broken(|b| b.step);
            if !stepped.is_empty() {
                self.warnings.push(format!(
                    "[discharge] carry_over = vermes on a stepped seal: the tip radius steps by more than the clearance before {}, so the jet meets the step, not the next clearance, and Vermes' straight-through carry-over overstates the leakage (leave carry_over out: the default has none there)",
                    stepped.join(", ")
                ));
            }
            // Likewise where a fin faces a riser: the jet from upstream meets
            // the riser's face, not a clearance over a cylindrical land.
            let risers = broken(|b| b.riser);
            if !risers.is_empty() {
                self.warnings.push(format!(
                    "[discharge] carry_over = vermes where a fin faces a riser ({}): the jet from upstream meets the riser, not the next clearance over a cylindrical land, and Vermes' straight-through carry-over overstates the leakage (leave carry_over out: the default has none there)",
                    risers.join(", ")
                ));
            }
        }
        Ok(())
    }
}
