//! The modes of a case file (`[mode]`, `[[modes]]`, `[fe]`): read, checked
//! and turned into the linear layer's modes, with the rigid motion each was
//! made from and the structure's damping of each.

use super::{CaseFile, ModesEntry, ModesRead, nodal_diameter};
use crate::error::{UserError, param_message};
use seal_linear::{GeneralShape, LinearError, Mode, Motion, MultiGeometry, Shape, c64};
use std::path::Path;
use std::sync::Arc;

impl CaseFile {
    /// Each mode's structural damping ratio ζ_s, in the order
    /// [`CaseFile::modes_of`] makes the modes; checked ≥ 0 with a modal
    /// inertia or mass to turn it into a net damping.
    pub(super) fn structural_dampings(&self, source: &str, modes: &mut [CaseMode]) -> Result<(), UserError> {
        // Each mode's ζ_s from the section it came from (its `[[modes]]`
        // entry, 1-based); the section's name is formed only for a message.
        let zeta_of = |m: &CaseMode| match (&self.mode, &self.modes, &self.fe) {
            (Some(s), _, _) => s.structural_damping,
            (None, Some(list), _) => {
                m.entry.checked_sub(1).and_then(|i| list.get(i as usize)).and_then(|e| e.structural_damping)
            }
            (None, None, Some(fe)) => fe.structural_damping,
            _ => None,
        };
        let section = |m: &CaseMode| match (&self.mode, &self.modes, &self.fe) {
            (Some(_), _, _) => "[mode]".to_owned(),
            (None, Some(_), _) => format!("[[modes]] entry {}", m.entry),
            (None, None, Some(_)) => "[fe]".to_owned(),
            _ => String::new(),
        };
        for m in modes.iter_mut() {
            m.structural_damping = match zeta_of(m) {
                None => None,
                Some(z) if !(z.is_finite() && z >= 0.0) => {
                    return Err(UserError::new(format!(
                        "{source}: {} structural_damping = {} is out of range: must be a finite damping ratio >= 0 (e.g. 0.002)",
                        section(m),
                        seal_flow::param::show(z)
                    )));
                }
                Some(_) if m.mode.modal_inertia().is_none() => {
                    return Err(UserError::new(format!(
                        "{source}: {} structural_damping needs the modal inertia or mass (modal_inertia in [mode], modal_mass in [[modes]] and [fe]) to compare with the aerodynamic damping",
                        section(m)
                    )));
                }
                Some(z) => Some(z),
            };
        }
        Ok(())
    }

    /// The modes of `[mode]`, `[[modes]]` or `[fe]` (exactly one of them),
    /// with the rigid motion each was made from (docs/theory.md §14): a
    /// rotation of a stepped seal, or a `[[modes]] motion`, becomes the
    /// general shape `geometry`'s chord rule gives.
    pub(super) fn modes_of(
        &self,
        source: &str,
        base_dir: &Path,
        geometry: &MultiGeometry,
    ) -> Result<ModesRead, UserError> {
        let read = Reader { source, geometry };
        let mut files = Vec::new();
        let mut modes = Vec::new();
        match (&self.mode, &self.modes, &self.fe) {
            (Some(m), None, None) => {
                if m.nodal_diameters.is_empty() {
                    return Err(read.err("[mode] nodal_diameters is empty: give at least one integer".into()));
                }
                let motion = read.rotation("[mode]", m.torsion_centre, m.torsion_centre_radius)?;
                // The section's mode is made (and checked) at its first ND,
                // every ND checked in the file's order, and the others are
                // that mode at their own ND: made in parallel chunks (a list
                // of 10⁵ NDs is 14 MB of modes), into a vector with no spare
                // capacity.
                let field = "[mode] nodal_diameters";
                let first_nd = read.nd(field, m.nodal_diameters[0])?;
                let first = match &motion {
                    None => Mode::new(m.frequency, first_nd, m.torsion_centre, m.amplitude, m.modal_inertia),
                    Some(mo) => geometry
                        .rigid_shape(mo)
                        .and_then(|s| Mode::general(m.frequency, first_nd, s, m.amplitude, m.modal_inertia)),
                }
                .map_err(|e| read.lin("[mode]", e))?;
                for &nd in &m.nodal_diameters[1..] {
                    read.nd(field, nd)?;
                }
                use rayon::prelude::*;
                m.nodal_diameters
                    .par_iter()
                    .with_min_len(4096)
                    // Each ND is within ±MAX_ND, checked above.
                    .map(|&nd| CaseMode::read(first.with_nodal_diameter(nd as i32), motion, Given::Centre, 0))
                    .collect_into_vec(&mut modes);
            }
            (None, Some(list), None) => {
                if list.is_empty() {
                    return Err(read.err("[[modes]] is empty: give at least one entry".into()));
                }
                modes.reserve_exact(list.iter().map(|e| e.nd.len()).sum());
                for (i, e) in list.iter().enumerate() {
                    read.entry(i + 1, e, &mut modes)?;
                }
            }
            (None, None, Some(fe)) => {
                let path = base_dir.join(&fe.modes_csv);
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| read.err(format!("[fe] modes_csv: cannot read '{}': {e}", path.display())))?;
                let csv_name = path.display().to_string();
                for (nd, f, shape) in crate::fe::parse_modes_csv(&text, &csv_name, geometry.fins())? {
                    let nd = read.nd(&format!("{csv_name}: nd"), nd)?;
                    let mode =
                        Mode::general(f, nd, shape, fe.amplitude, fe.modal_mass).map_err(|e| read.lin("[fe]", e))?;
                    modes.push(CaseMode::read(mode, None, Given::Shape, 0));
                }
                files.push((csv_name, Arc::from(text)));
            }
            (None, None, None) => {
                return Err(read.err("missing modes: give [mode], [[modes]] or [fe] (see docs/theory.md §10)".into()));
            }
            _ => return Err(read.err("give only one of [mode], [[modes]] and [fe]".into())),
        }
        read.no_duplicates(&modes)?;
        Ok((modes, files))
    }
}

/// What reads the modes of a case file (`source`) on its `geometry`: the
/// file's load, and a typed edit of its modes, which makes them as the
/// file's edit would be read.
pub(super) struct Reader<'a> {
    pub(super) source: &'a str,
    pub(super) geometry: &'a MultiGeometry,
}

impl Reader<'_> {
    /// No two of `modes` share their ND and frequency: duplicates found by
    /// sorting (no hashing per case), the first one in the file's order
    /// then named by the ordered scan.
    pub(super) fn no_duplicates(&self, modes: &[CaseMode]) -> Result<(), UserError> {
        let any_duplicate = has_duplicates(modes.iter().map(CaseMode::mode));
        let mut seen = std::collections::HashSet::new();
        for m in modes.iter().map(CaseMode::mode).filter(|_| any_duplicate) {
            if !seen.insert((m.nodal_diameter(), m.frequency().to_bits())) {
                return Err(self
                    .err(format!(
                        "duplicate mode: ND {} at {} Hz appears twice",
                        m.nodal_diameter(),
                        seal_flow::param::show(m.frequency())
                    ))
                    .about("duplicate mode"));
            }
        }
        Ok(())
    }

    /// An error of the file, `msg` naming the field.
    pub(super) fn err(&self, msg: String) -> UserError {
        UserError::new(format!("{}: {msg}", self.source))
    }

    /// A library error met reading `section`: an input out of range named
    /// as `section` and the parameter.
    pub(super) fn lin(&self, section: &str, e: LinearError) -> UserError {
        match e.param() {
            Some(_) => {
                UserError::from_library(&e, |name| format!("{section} {name}")).prefixed(&format!("{}: ", self.source))
            }
            None => self.err(format!("{section}: {e}")).about(section),
        }
    }

    /// The ND `nd` checked, `field` naming the value as the user wrote it
    /// ("[[modes]] entry 2 nd").
    pub(super) fn nd(&self, field: &str, nd: i64) -> Result<i32, UserError> {
        nodal_diameter(field, nd).map_err(|m| self.err(m).about(field))
    }

    /// A rotation about (z_c, r_c): kept as the torsion of §10 on a
    /// straight seal with radial lands (r_c does not matter there), turned
    /// into the chord rule's shape otherwise.
    pub(super) fn rotation(&self, section: &str, zc: f64, rc: Option<f64>) -> Result<Option<Motion>, UserError> {
        let why = if self.geometry.is_straight() {
            "a land normal is not the radial one toward the land ([0, 1] for a land outside, [0, -1] inside, absolute (z, r)), so a rotation's gap changes depend"
        } else {
            "the tip radii differ, so a rotation's gap and area changes depend"
        };
        match (self.geometry.rotation_needs_centre_radius(), rc) {
            (false, _) => Ok(None),
            (true, Some(rc)) => {
                let field = format!("{section} torsion_centre_radius");
                centre_radius(rc).map_err(|e| self.err(param_message(&field, &e)).about(field.clone()))?;
                Ok(Some(Motion::rotation_about(zc, rc)))
            }
            (true, None) => Err(self
                .err(format!(
                    "{section} torsion_centre_radius is missing: {why} on the centre's radius (m, absolute; docs/theory.md section 14)"
                ))
                .about(format!("{section} torsion_centre_radius"))),
        }
    }

    /// The modes of one `[[modes]]` entry (named `section`), appended to
    /// `modes`.
    fn entry(&self, entry: usize, e: &ModesEntry, modes: &mut Vec<CaseMode>) -> Result<(), UserError> {
        let section = &format!("[[modes]] entry {entry}");
        let nds = e.nd.to_vec();
        if nds.is_empty() {
            return Err(self.err(format!("{section} nd is empty: give an integer or a list")));
        }
        if e.torsion_centre_radius.is_some() && e.torsion_centre.is_none() {
            return Err(self.err(format!(
                "{section} torsion_centre_radius goes with torsion_centre (or give the centre in motion)"
            )));
        }
        let given = match (&e.torsion_centre, &e.motion) {
            (Some(_), _) => Given::Centre,
            (None, Some(mo)) => Given::Motion { centre: mo.centre.is_some() },
            (None, None) => Given::Shape,
        };
        let (shape, motion) = self.entry_shape(section, e)?;
        for nd in nds {
            let nd = self.nd(&format!("{section} nd"), nd)?;
            let mode = match &shape {
                Shape::Torsion { centre } => Mode::new(e.frequency, nd, *centre, e.amplitude, e.modal_mass),
                Shape::General(g) => Mode::general(e.frequency, nd, g.clone(), e.amplitude, e.modal_mass),
            }
            .map_err(|x| self.lin(section, x))?;
            modes.push(CaseMode::read(mode, motion, given, entry as u32));
        }
        Ok(())
    }

    /// The shape one `[[modes]]` entry gives (named `section`), with the
    /// rigid motion it is made from.
    fn entry_shape(&self, section: &str, e: &ModesEntry) -> Result<(Shape, Option<Motion>), UserError> {
        let fins = self.geometry.fins();
        match (e.torsion_centre, &e.gap_change, &e.area_change, &e.motion) {
            (Some(r), None, None, None) => {
                let motion = self.rotation(section, r, e.torsion_centre_radius)?;
                let shape = match &motion {
                    None => Shape::Torsion { centre: r },
                    Some(mo) => Shape::General(self.geometry.rigid_shape(mo).map_err(|x| self.lin(section, x))?),
                };
                Ok((shape, motion))
            }
            (None, None, None, Some(mo)) => {
                let m = self.motion(section, mo)?;
                Ok((Shape::General(self.motion_shape(section, &m)?), Some(m)))
            }
            (None, _, _, Some(_)) | (Some(_), _, _, Some(_)) => Err(self.err(format!(
                "{section}: give one of torsion_centre, motion, or gap_change and area_change"
            ))),
            (None, Some(g), Some(a), None) => {
                let c = |v: &[[f64; 2]]| v.iter().map(|z| c64::new(z[0], z[1])).collect::<Vec<_>>();
                if g.len() != fins {
                    return Err(self.err(format!(
                        "{section} gap_change has {} values: the seal has {fins} fins (one [re, im] per fin)",
                        g.len()
                    )));
                }
                if a.len() + 1 != fins {
                    return Err(self.err(format!(
                        "{section} area_change has {} values: the seal has {} cavities (one [re, im] per cavity)",
                        a.len(),
                        fins - 1
                    )));
                }
                let shape = GeneralShape::new(c(g), c(a)).map_err(|e| self.lin(section, e))?;
                Ok((Shape::General(shape), None))
            }
            (Some(_), _, _, None) => Err(self.err(format!(
                "{section}: give either torsion_centre or gap_change and area_change, not both"
            ))),
            _ => Err(self.err(format!(
                "{section}: give torsion_centre (m), motion = {{ axial, radial, rotation, centre }}, or gap_change and area_change together"
            ))),
        }
    }

    /// A `[[modes]] motion` (named `section`) checked: its centre's radius,
    /// and a centre for a rotation.
    pub(super) fn motion(&self, section: &str, mo: &super::MotionEntry) -> Result<Motion, UserError> {
        let centre = match (mo.centre, mo.rotation) {
            (Some(c), _) => {
                centre_radius(c[1]).map_err(|e| {
                    self.err(format!(
                        "{section} motion centre = [{}, {}]: r_c = {} is out of range: must be {}",
                        seal_flow::param::show(c[0]),
                        seal_flow::param::show(c[1]),
                        seal_flow::param::show(c[1]),
                        e.range
                    ))
                    .about(format!("{section} motion centre"))
                })?;
                c
            }
            (None, 0.0) => [0.0, 0.0],
            (None, _) => {
                return Err(self.err(format!(
                    "{section} motion: a rotation needs centre = [z_c, r_c] (m: z from the seal midpoint, r absolute)"
                )));
            }
        };
        Ok(Motion { axial: mo.axial, radial: mo.radial, rotation: mo.rotation, centre })
    }

    /// The chord rule's shape of the motion `m` of `section`.
    pub(super) fn motion_shape(&self, section: &str, m: &Motion) -> Result<GeneralShape, UserError> {
        self.geometry.rigid_shape(m).map_err(|x| {
            let (what, why) = match x.param() {
                Some(p) if p.value == 0.0 => {
                    ("moves no gap and no cavity wall", ": give axial (on a stepped seal), radial or rotation")
                }
                _ => ("must hold finite numbers", " (axial m, radial m, rotation rad, centre [m, m])"),
            };
            self.err(format!("{section} motion {what}{why}")).about(format!("{section} motion {what}"))
        })
    }
}

/// A rotation centre's absolute radius r_c, m: finite and ≥ 0 (the axis is
/// the smallest radius there is).
pub(super) fn centre_radius(rc: f64) -> Result<f64, seal_flow::ParamError> {
    if rc.is_finite() && rc >= 0.0 {
        Ok(rc)
    } else {
        Err(seal_flow::ParamError {
            name: "torsion_centre_radius",
            value: rc,
            range: "a finite absolute radius >= 0 m (r is measured from the axis, not from the seal)",
        })
    }
}

/// Whether two modes share their ND and frequency: none where the modes
/// come in increasing (ND, frequency) order, as an ND list usually does
/// (one pass, nothing allocated); found by sorting otherwise.
pub(super) fn has_duplicates<'a>(modes: impl IntoIterator<Item = &'a Mode> + Clone) -> bool {
    let key = |m: &Mode| (m.nodal_diameter(), m.frequency().to_bits());
    let mut keys = modes.clone().into_iter().map(key);
    let increasing =
        keys.next().is_none_or(|first| keys.try_fold(first, |before, k| (before < k).then_some(k)).is_some());
    if increasing {
        return false;
    }
    let mut keys: Vec<(i32, u64)> = modes.into_iter().map(key).collect();
    keys.sort_unstable();
    keys.windows(2).any(|w| w[0] == w[1])
}

/// How the case file gave a mode: what a typed edit of the torsion centre
/// or its radius reaches (as `Edit`'s edit of the file does).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Given {
    /// A torsion centre (`[mode]`, or a `[[modes]]` entry's
    /// `torsion_centre`): a §10 torsion, or on a stepped seal the rotation
    /// about (torsion_centre, torsion_centre_radius).
    Centre,
    /// A `[[modes]] motion`, with or without its `centre`.
    Motion { centre: bool },
    /// Gap and area changes, or an `[fe]` shape: no centre to edit.
    Shape,
}

/// One mode of a case: the solver's [`Mode`] and what the case file says of
/// it besides (docs/theory.md §5, §10, §14).
#[derive(Debug, Clone, PartialEq)]
pub struct CaseMode {
    mode: Mode,
    structural_damping: Option<f64>,
    torsion_centre: Option<f64>,
    /// (Boxed, as `undrawn` is: most modes have none.)
    motion: Option<Box<seal_linear::Motion>>,
    given: Given,
    /// The `[[modes]]` entry (1-based) the mode was read from; 0 for
    /// `[mode]` and `[fe]`.
    entry: u32,
    /// The mode as the file gave it, where the drawing's κ scales it
    /// ([`CaseMode::solved_as`]): what a typed edit starts from.
    /// (Boxed: only a case from the drawing has it, and a case of 10⁵
    /// modes should not carry a second mode each.)
    undrawn: Option<Box<Mode>>,
}

impl CaseMode {
    /// A mode as the case file gives it, made from `motion` where it is
    /// one: its torsion centre its own, no damping yet
    /// ([`CaseFile::structural_dampings`] sets it).
    pub(super) fn read(mode: Mode, motion: Option<seal_linear::Motion>, given: Given, entry: u32) -> Self {
        let motion = motion.map(Box::new);
        let torsion_centre = mode.torsion_centre();
        CaseMode { torsion_centre, mode, structural_damping: None, motion, given, undrawn: None, entry }
    }

    /// The mode as the file gives it: before the drawing's κ scaled it
    /// (the mode itself without a drawing).
    pub(super) fn given_mode(&self) -> &Mode {
        self.undrawn.as_deref().unwrap_or(&self.mode)
    }

    /// The `[[modes]]` entry (1-based) the mode was read from; 0 for
    /// `[mode]` and `[fe]`.
    pub(super) fn entry(&self) -> u32 {
        self.entry
    }

    /// The same mode as `mode` (made from `motion`, from `[[modes]]` entry
    /// `entry` or 0), its structural damping kept: a typed edit's mode.
    pub(super) fn remade(&self, mode: Mode, motion: Option<seal_linear::Motion>, entry: u32) -> Self {
        CaseMode { structural_damping: self.structural_damping, ..CaseMode::read(mode, motion, self.given, entry) }
    }

    /// The same mode solved as `mode` (a rotation from the drawing as its
    /// κ-scaled shape), everything else kept.
    pub(super) fn solved_as(&mut self, mode: Mode) {
        let given = std::mem::replace(&mut self.mode, mode);
        self.undrawn.get_or_insert_with(|| Box::new(given));
    }

    /// The mode as the file gave it, before the drawing's κ scaled it (the
    /// same mode without a drawing): a typed edit edits this one and draws
    /// it again.
    pub(super) fn undrawn(&self) -> Self {
        match &self.undrawn {
            Some(m) => CaseMode { mode: (**m).clone(), undrawn: None, ..self.clone() },
            None => self.clone(),
        }
    }

    /// The mode as the solver takes it.
    pub fn mode(&self) -> &Mode {
        &self.mode
    }

    /// The structure's own damping ratio ζ_s, where the case gives it.
    pub fn structural_damping(&self) -> Option<f64> {
        self.structural_damping
    }

    /// The torsion centre r the mode was given with, m: a §10 torsion's
    /// own, kept for a rotation from the drawing, which is solved as its
    /// κ-scaled shape; `None` for a shape or a rigid motion.
    pub fn given_torsion_centre(&self) -> Option<f64> {
        self.torsion_centre
    }

    /// The rigid motion of the fin carrier the mode was made from
    /// (a `[[modes]] motion`, or a rotation of a stepped seal about
    /// (torsion_centre, torsion_centre_radius)), solved as the general shape
    /// the chord rule gives (docs/theory.md §14).
    pub fn motion(&self) -> Option<&seal_linear::Motion> {
        self.motion.as_deref()
    }

    /// How the case file gave the mode.
    pub(super) fn given(&self) -> Given {
        self.given
    }
}

#[cfg(test)]
mod tests {
    use super::has_duplicates;
    use seal_linear::Mode;

    #[test]
    fn duplicates_are_found_in_any_order() {
        let modes = |keys: &[(i32, f64)]| -> Vec<Mode> {
            keys.iter().map(|&(nd, f)| Mode::new(f, nd, 0.0, 1e-3, None).unwrap()).collect()
        };
        let found = |keys: &[(i32, f64)]| has_duplicates(modes(keys).iter());
        // In increasing order (the one pass), in none, decreasing, and one
        // ND at two frequencies: no duplicate.
        assert!(!found(&[]));
        assert!(!found(&[(0, 100.0), (1, 100.0), (2, 100.0), (2, 200.0)]));
        assert!(!found(&[(3, 100.0), (-1, 100.0), (2, 100.0)]));
        assert!(!found(&[(2, 100.0), (1, 100.0), (0, 100.0)]));
        assert!(!found(&[(1, 200.0), (1, 100.0)]));
        // Duplicates after an increasing run, side by side or apart.
        assert!(found(&[(0, 100.0), (1, 100.0), (2, 100.0), (2, 100.0)]));
        assert!(found(&[(0, 100.0), (1, 100.0), (2, 100.0), (1, 100.0)]));
        assert!(found(&[(3, 100.0), (1, 100.0), (2, 100.0), (1, 100.0)]));
        assert!(found(&[(1, 100.0), (1, 100.0)]));
    }
}
