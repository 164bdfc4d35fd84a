//! The checks of `[uncertainty]`: every entry valid, and each with
//! somewhere to go in the case; run when the case is loaded and again
//! before sampling.

use super::{Dist, Input, UncertaintySection};
use crate::case::{Case, CaseFile};
use crate::error::UserError;

/// Checks the `[uncertainty]` of `file` (named `source`), whose validated
/// case is `case`, without sampling it: what [`super::monte_carlo`] refuses, found
/// when the case is loaded.
///
/// # Errors
/// One line naming `[uncertainty]` and the entry.
pub fn check(file: &CaseFile, section: &UncertaintySection, source: &str, case: &Case) -> Result<(), UserError> {
    let entries = checked_entries(file, section, source)?;
    let inputs: Vec<Input> = entries.iter().map(|(n, _)| *n).collect();
    centre_radius_acts(file, case, &inputs, source)
}

/// A sampled centre's radius needs a stepped seal with rotating modes
/// (elsewhere it does not change W), checked on the validated `case`.
pub(super) fn centre_radius_acts(
    file: &CaseFile,
    case: &Case,
    inputs: &[Input],
    source: &str,
) -> Result<(), UserError> {
    let err = |m: String| UserError::new(format!("{source}: [uncertainty] {m}"));
    let nominal_case = case;
    if inputs.contains(&Input::TorsionCentreRadius) {
        let stepped = nominal_case.seal().geometry().rotation_needs_centre_radius();
        let rotations = file.mode.is_some()
            || file.modes.as_ref().is_some_and(|list| {
                list.iter().any(|e| e.torsion_centre.is_some() || e.motion.is_some_and(|m| m.rotation != 0.0))
            });
        if !(stepped && rotations) {
            return Err(err(
                "torsion_centre_radius needs a stepped seal ([geometry] tip_radii that differ, or a land normal that is not radial) with rotating modes ([mode], or [[modes]] with torsion_centre or a motion's rotation): elsewhere the centre's radius does not change W".into(),
            ));
        }
    }
    Ok(())
}

/// The entries of `section` in their fixed order, each checked, and each
/// with somewhere to go in `file`'s case (the torsion centre's radius is
/// checked on the validated case).
///
/// # Errors
/// No entry, an invalid distribution, or an input the case cannot take.
pub(super) fn checked_entries(
    file: &CaseFile,
    section: &UncertaintySection,
    source: &str,
) -> Result<Vec<(Input, Dist)>, UserError> {
    let err = |m: String| UserError::new(format!("{source}: [uncertainty] {m}"));
    let entries = section.entries();
    if entries.is_empty() {
        return Err(err(
            "has no entry: give at least one of gap_factor, p0, pe, t0, swirl, frequency, torsion_centre, torsion_centre_radius, cell_depth_factor, open_fraction".into()
        ));
    }
    for (input, d) in &entries {
        d.check(&input.name()).map_err(err)?;
    }
    if let Some(v) = &section.gap_factors {
        let fins = file.geometry.fins();
        if v.len() != fins {
            return Err(err(format!(
                "gap_factors has {} entries but the seal has {fins} fins: give one per fin",
                v.len()
            )));
        }
    }
    // An input must have somewhere to go: a sampled frequency replaces the
    // one frequency of [mode] (or of [[modes]] entries that share one); a
    // torsion centre needs rigid-rotation modes. Otherwise refuse, rather
    // than give every mode one frequency or ignore the input.
    let inputs: Vec<Input> = entries.iter().map(|(n, _)| *n).collect();
    // The honeycomb's inputs need cells to act on.
    if let Some(i) = inputs.iter().find(|i| matches!(i, Input::CellDepthFactor | Input::OpenFraction))
        && file.honeycomb.is_none()
    {
        return Err(err(format!("{} needs a [honeycomb] section: the case has a smooth land", i.name())));
    }
    if inputs.contains(&Input::Frequency) {
        let distinct = |v: &[f64]| v.iter().any(|&f| f != v[0]);
        let ok = match (&file.mode, &file.modes) {
            (Some(_), _) => true,
            (None, Some(list)) => !distinct(&list.iter().map(|e| e.frequency).collect::<Vec<_>>()),
            _ => false,
        };
        if !ok {
            return Err(err(
                "frequency needs one frequency to sample: a [mode] section, or [[modes]] entries that share one (this case's modes have several, or come from [fe])".into(),
            ));
        }
    }
    if inputs.contains(&Input::TorsionCentre) {
        let ok = file.mode.is_some()
            || file.modes.as_ref().is_some_and(|list| list.iter().any(|e| e.torsion_centre.is_some()));
        if !ok {
            return Err(err(
                "torsion_centre needs rigid-rotation modes ([mode], or [[modes]] with torsion_centre): this case's modes are general shapes".into(),
            ));
        }
    }
    Ok(entries)
}
