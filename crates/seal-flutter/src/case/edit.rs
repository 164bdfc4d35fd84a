//! Typed edits of a validated case: what a sweep point or a Monte Carlo
//! sample changes (an operating value, a gap factor, the swirl, the modes'
//! frequency or torsion centre), applied to the [`Case`] itself.
//!
//! [`Case::edited`] rebuilds only what an edit reaches: the operating point
//! and the geometry go to a new [`Labyrinth`] (its steady state; clearances
//! from the drawing are drawn again into effective gaps, docs/theory.md
//! §13), the swirl is resolved again on it, the modes are edited in place
//! (a stepped seal's rotation is the chord rule's shape about its edited
//! centre, a Campbell table's modes are the `[mode]` rotation at each line's
//! point, and from the drawing every mode is scaled by the new fins' κ
//! again), and the checks and warnings of docs/theory.md §12 run again.
//! Only an edit that fails goes through the case file: the edits applied to
//! the file the case was read from, which is then validated as a whole, so
//! that the error names the field as the file would. So an edited case, and
//! the error of an edit that leaves the model, are always those the edited
//! file gives (tested on every example, and on a stepped seal with every
//! kind of mode).

use super::modes::Given;
use super::{Case, CaseFile, CaseMode, Edit, ModeSection, ModesEntry, OneOrMany, OneOrManyF64, SwirlSection};
use crate::error::UserError;
use seal_flow::OperatingPoint;
use seal_flow::discharge::Drawing;
use seal_linear::{Labyrinth, Motion, MultiGeometry};
use std::sync::Arc;

impl Edit {
    /// Applies the edit to a case file, as if the user had written it.
    fn apply_to(&self, file: &mut CaseFile) {
        match self {
            Edit::GapFactorOf(j, x) => file.geometry.scale_gap(j + 1, *x),
            Edit::GapFactor(x) => file.geometry.scale_gaps(*x),
            Edit::P0(x) => file.operating.p0 = *x,
            Edit::Pe(x) => file.operating.pe = *x,
            Edit::T0(x) => file.operating.t0 = *x,
            Edit::UniformSwirl(x) => file.swirl = Some(SwirlSection { cavity: Some(*x), ..SwirlSection::default() }),
            Edit::Frequency(x) => {
                if let Some(m) = file.mode.as_mut() {
                    m.frequency = *x;
                }
                if let Some(list) = file.modes.as_mut() {
                    list.iter_mut().for_each(|e| e.frequency = *x);
                }
            }
            Edit::TorsionCentre(x) => {
                if let Some(m) = file.mode.as_mut() {
                    m.torsion_centre = *x;
                }
                if let Some(list) = file.modes.as_mut() {
                    list.iter_mut().filter(|e| e.torsion_centre.is_some()).for_each(|e| e.torsion_centre = Some(*x));
                }
            }
            Edit::TorsionCentreRadius(x) => {
                if let Some(m) = file.mode.as_mut() {
                    m.torsion_centre_radius = Some(*x);
                }
                for e in file.modes.iter_mut().flatten() {
                    if e.torsion_centre.is_some() {
                        e.torsion_centre_radius = Some(*x);
                    }
                    if let Some(c) = e.motion.as_mut().and_then(|m| m.centre.as_mut()) {
                        c[1] = *x;
                    }
                }
            }
            Edit::Campbell(lines) => {
                if let Some(m) = file.mode.take() {
                    file.modes = Some(lines.iter().map(|&(nd, f)| campbell_entry(&m, nd, f)).collect());
                }
            }
            Edit::CellDepthFactor(x) => {
                if let Some(h) = file.honeycomb.as_mut() {
                    h.cell_depth.0 = match &h.cell_depth.0 {
                        OneOrManyF64::One(d) => OneOrManyF64::One(d * x),
                        OneOrManyF64::Many(v) => OneOrManyF64::Many(v.iter().map(|d| d * x).collect()),
                    };
                }
            }
            Edit::OpenFraction(x) => {
                if let Some(h) = file.honeycomb.as_mut() {
                    (h.open_fraction, h.cell_size, h.foil_thickness) = (Some(*x), None, None);
                }
            }
        }
    }
}

impl CaseFile {
    /// This file with `edits` applied in order (as [`Edit`] says each
    /// changes it), validated: [`Case::edited`] without a valid case to
    /// start from.
    ///
    /// # Errors
    /// As [`CaseFile::validate`] of the edited file.
    pub fn validate_edited(&self, source: &str, edits: &[Edit]) -> Result<Case, UserError> {
        edited_file(&Arc::new(self.clone()), source, edits.to_vec())
    }
}

/// `origin` with `edits` applied, validated; the case remembers both.
fn edited_file(origin: &Arc<CaseFile>, source: &str, edits: Vec<Edit>) -> Result<Case, UserError> {
    let mut file = (**origin).clone();
    for e in &edits {
        e.apply_to(&mut file);
    }
    file.validate_from(source, Some(Arc::clone(origin)), edits)
}

/// The `[[modes]]` entry of one Campbell line's point: the `[mode]`
/// rotation at ND `nd` and `frequency` (Hz).
fn campbell_entry(m: &ModeSection, nd: i64, frequency: f64) -> ModesEntry {
    ModesEntry {
        nd: OneOrMany::One(nd),
        frequency,
        torsion_centre: Some(m.torsion_centre),
        torsion_centre_radius: m.torsion_centre_radius,
        motion: None,
        gap_change: None,
        area_change: None,
        amplitude: m.amplitude,
        modal_mass: m.modal_inertia,
        structural_damping: m.structural_damping,
    }
}

impl Case {
    /// The case with `edits` applied in order (a sweep point, a Monte Carlo
    /// sample): every value checked and the steady state solved again, as
    /// if the file had said so.
    ///
    /// # Errors
    /// The one-line [`UserError`] the edited case file gives: the field
    /// (`[operating] pe`, `[geometry] gaps`, `[mode] frequency`, …) and its
    /// range, or the steady state that cannot be solved.
    ///
    /// # Examples
    /// ```
    /// use seal_flutter::case::{Case, Edit};
    /// let case = Case::load(None).unwrap();
    /// // The default case at p0 = 2.2e5 Pa with every gap 10 % wider.
    /// let hot = case.edited(&[Edit::P0(2.2e5), Edit::GapFactor(1.1)]).unwrap();
    /// assert_eq!(hot.seal().operating().p0, 2.2e5);
    /// assert!((hot.seal().gaps()[0] / case.seal().gaps()[0] - 1.1).abs() < 1e-15);
    /// // An exit pressure above the supply leaves the model, naming the field.
    /// let e = case.edited(&[Edit::Pe(3e5)]).unwrap_err();
    /// assert!(e.to_string().contains("[operating] pe"), "{e}");
    /// ```
    pub fn edited(&self, edits: &[Edit]) -> Result<Case, UserError> {
        let all = [self.edits.as_slice(), edits].concat();
        match self.rebuilt(edits, &all) {
            Some(case) => Ok(case),
            None => edited_file(&self.origin, &self.source, all),
        }
    }

    /// The case at another operating point (Pa, K, Pa).
    ///
    /// # Errors
    /// As [`Case::edited`].
    pub fn with_operating(&self, p0: f64, t0: f64, pe: f64) -> Result<Case, UserError> {
        self.edited(&[Edit::P0(p0), Edit::T0(t0), Edit::Pe(pe)])
    }

    /// The case with every gap (or clearance) multiplied by `factor`.
    ///
    /// # Errors
    /// As [`Case::edited`].
    pub fn with_gap_factor(&self, factor: f64) -> Result<Case, UserError> {
        self.edited(&[Edit::GapFactor(factor)])
    }

    /// The case with every cavity swirling at `u` (m/s).
    ///
    /// # Errors
    /// As [`Case::edited`].
    pub fn with_uniform_swirl(&self, u: f64) -> Result<Case, UserError> {
        self.edited(&[Edit::UniformSwirl(u)])
    }

    /// The case with every mode of `[mode]` or `[[modes]]` at `frequency` (Hz).
    ///
    /// # Errors
    /// As [`Case::edited`].
    pub fn with_frequency(&self, frequency: f64) -> Result<Case, UserError> {
        self.edited(&[Edit::Frequency(frequency)])
    }

    /// The edits applied directly to the validated parts, or `None` where
    /// one fails (the file then gives the error). Mirrors `CaseFile::validate` for
    /// what the edits reach: the operating point and the gaps through
    /// [`Labyrinth::new`], the swirl through `swirl::of_case`, the modes
    /// through the same constructors, the checks through
    /// `validity::check`.
    fn rebuilt(&self, edits: &[Edit], all: &[Edit]) -> Option<Case> {
        let file = &*self.origin;
        let mut p = self.pending();
        for e in edits {
            self.take(&mut p, e)?;
        }
        if let Some(list) = &p.modes
            && super::modes::has_duplicates(list.iter().map(CaseMode::mode))
        {
            return None;
        }
        let operating = OperatingPoint::new(p.p0, p.t0, p.pe).ok()?;
        let (geometry, drawing) = self.geometry_for(p.gaps, p.depth_factor, p.open)?;
        let seal = Labyrinth::new(*self.seal.gas(), operating, geometry).ok()?;
        let section = p.swirl.as_ref().or(file.swirl.as_ref());
        let clearances: Option<Vec<f64>> = drawing.as_ref().map(|d| d.fins.iter().map(|f| f.clearance).collect());
        let (swirl, swirl_stationary) =
            crate::swirl::of_case(section, &seal, clearances.as_deref(), &self.source).ok()?;
        let seal = seal.with_swirl(swirl.clone()).ok()?;
        // The modes drawn again where the modes or the fins changed.
        let modes = match (p.modes, &drawing) {
            (None, _) if drawing == self.drawing => self.modes.clone(),
            (modes, Some(d)) => {
                let mut list = modes.unwrap_or_else(|| self.given_modes());
                super::drawing::from_drawing_modes(&mut list, &d.fins, &seal.fin_positions(), d.pitch, &self.source)
                    .ok()?;
                list
            }
            (modes, None) => modes.unwrap_or_else(|| self.modes.clone()),
        };
        let mut case = Case {
            source: self.source.clone(),
            seal,
            modes,
            barotropy: self.barotropy,
            options: self.options,
            swirl,
            swirl_stationary,
            drawing,
            drawing_inputs: self.drawing_inputs.clone(),
            rotations: self.rotations,
            warnings: Vec::new(),
            input_files: self.input_files.clone(),
            origin: Arc::clone(&self.origin),
            edits: all.to_vec(),
        };
        // The same warnings as a loaded case.
        let laby3 = file.discharge.as_ref().is_none_or(|d| d.model == super::DischargeKind::Laby3);
        case.collect_warnings(laby3).ok()?;
        Some(case)
    }

    /// Nothing edited yet: the case's own values, and the `[swirl]` and
    /// Campbell table its earlier edits left in force.
    fn pending(&self) -> Pending {
        let op = self.seal.operating();
        Pending {
            p0: op.p0,
            t0: op.t0,
            pe: op.pe,
            gaps: None,
            modes: None,
            depth_factor: 1.0,
            open: self.seal.geometry().honeycomb().map(|h| h.open_fraction()),
            swirl: self.edits.iter().rev().find_map(|e| match e {
                Edit::UniformSwirl(u) => Some(SwirlSection { cavity: Some(*u), ..SwirlSection::default() }),
                _ => None,
            }),
            campbell: self.edits.iter().any(|e| matches!(e, Edit::Campbell(_))),
        }
    }

    /// The gaps as the file gives them: effective, or the drawing's
    /// clearances (which are drawn again, docs/theory.md §13).
    fn given_gaps(&self) -> Vec<f64> {
        match &self.drawing {
            Some(d) => d.fins.iter().map(|f| f.clearance).collect(),
            None => self.seal.gaps().to_vec(),
        }
    }

    /// The modes as the file gives them (before the drawing's κ).
    fn given_modes(&self) -> Vec<CaseMode> {
        self.modes.iter().map(CaseMode::undrawn).collect()
    }

    /// Takes edit `e` into `p`, as the file's edit ([`Edit::apply_to`])
    /// changes the file; `None` where a mode it edits leaves the model.
    fn take(&self, p: &mut Pending, e: &Edit) -> Option<()> {
        match *e {
            Edit::GapFactor(x) => {
                p.gaps.get_or_insert_with(|| self.given_gaps()).iter_mut().for_each(|h| *h *= x);
            }
            Edit::GapFactorOf(j, x) => {
                if let Some(h) = p.gaps.get_or_insert_with(|| self.given_gaps()).get_mut(j) {
                    *h *= x;
                }
            }
            Edit::P0(x) => p.p0 = x,
            Edit::Pe(x) => p.pe = x,
            Edit::T0(x) => p.t0 = x,
            Edit::UniformSwirl(u) => p.swirl = Some(SwirlSection { cavity: Some(u), ..SwirlSection::default() }),
            Edit::CellDepthFactor(x) => p.depth_factor *= x,
            Edit::OpenFraction(x) => p.open = Some(x),
            // [fe] modes keep their frequency (the file's edit does not reach them).
            Edit::Frequency(_) if self.origin.fe.is_some() => {}
            // Once a Campbell table has replaced `[mode]`, the file has no
            // `[mode]` and another table no effect.
            Edit::Campbell(_) if self.origin.mode.is_none() || p.campbell => {}
            Edit::Frequency(_) | Edit::TorsionCentre(_) | Edit::TorsionCentreRadius(_) | Edit::Campbell(_) => {
                p.campbell |= matches!(e, Edit::Campbell(_));
                let list = p.modes.get_or_insert_with(|| self.given_modes());
                self.edit_modes(list, e)?;
            }
        }
        Some(())
    }

    /// The modes `list` with the mode edit `e` applied.
    fn edit_modes(&self, list: &mut Vec<CaseMode>, e: &Edit) -> Option<()> {
        // The geometry the modes' shapes are drawn on (a rigid shape
        // depends on the fins' positions, radii and normals, not the gaps).
        let geometry = self.seal.geometry();
        match *e {
            Edit::Frequency(f) => {
                for m in list.iter_mut() {
                    *m = m.with_mode(m.mode().with_frequency(f).ok()?);
                }
            }
            // Every mode given by a centre: a §10 torsion moves its centre,
            // a stepped seal's rotation is the chord rule's shape about the
            // new one (docs/theory.md §14).
            Edit::TorsionCentre(z) => {
                for m in list.iter_mut().filter(|m| m.given() == Given::Centre) {
                    *m = match m.motion() {
                        None => m.with_mode(m.mode().with_torsion_centre(z).ok()?),
                        Some(mo) => m.with_motion(geometry, Motion::rotation_about(z, mo.centre[1])).ok()?,
                    };
                }
            }
            // The centre's radius of every rotation given by a centre, and
            // of every motion that gives its centre.
            Edit::TorsionCentreRadius(r) => {
                for m in list.iter_mut() {
                    let moved = match (m.given(), m.motion()) {
                        (Given::Centre | Given::Motion { centre: true }, Some(mo)) => {
                            Motion { centre: [mo.centre[0], r], ..*mo }
                        }
                        _ => continue,
                    };
                    super::modes::centre_radius(r).ok()?;
                    *m = m.with_motion(geometry, moved).ok()?;
                }
            }
            // A Campbell table replaces `[mode]`'s modes by one per line
            // (ND, frequency), each the `[mode]` rotation at that point
            // (every `[mode]` mode is the one rotation at its ND).
            Edit::Campbell(ref lines) => {
                let base = list.first()?.clone();
                *list = lines
                    .iter()
                    .map(|&(nd, f)| base.at(super::nodal_diameter("", nd).ok()?, f).ok())
                    .collect::<Option<_>>()?;
            }
            _ => {}
        }
        Some(())
    }

    /// The geometry at edited `gaps` (as the file gives them; from the
    /// drawing, its fins drawn again), cell depth factor and open fraction,
    /// every other input kept (its normals, its cells), with the drawing.
    fn geometry_for(
        &self,
        gaps: Option<Vec<f64>>,
        depth_factor: f64,
        open: Option<f64>,
    ) -> Option<(MultiGeometry, Option<Drawing>)> {
        let drawing = match (&self.drawing_inputs, &gaps) {
            (Some(inputs), Some(c)) => Some(inputs.draw(c).ok()?),
            _ => self.drawing.clone(),
        };
        let geometry = match (gaps, &drawing) {
            (None, _) => self.seal.geometry().clone(),
            (Some(_), Some(d)) => {
                self.seal.geometry().with_gaps(d.fins.iter().map(|f| f.effective_gap).collect()).ok()?
            }
            (Some(gaps), None) => self.seal.geometry().with_gaps(gaps).ok()?,
        };
        let geometry = match self.seal.geometry().honeycomb() {
            Some(h) if depth_factor != 1.0 || open != Some(h.open_fraction()) => {
                let depths = h.depths().iter().map(|d| d * depth_factor).collect();
                let land = h.land_speed().map(<[f64]>::to_vec);
                let cells = seal_linear::Honeycomb::new(depths, open?, h.process(), land).ok()?;
                geometry.with_honeycomb(cells).ok()?
            }
            // A cell edit of a case without cells changes nothing (as in
            // the file: there is no `[honeycomb]` to edit).
            _ => geometry,
        };
        Some((geometry, drawing))
    }
}

/// What a list of edits asks of a case, gathered in order: the operating
/// point, the gaps as the file gives them, the modes (edited as they come),
/// the cells, the swirl, and whether a Campbell table has replaced `[mode]`.
struct Pending {
    p0: f64,
    t0: f64,
    pe: f64,
    gaps: Option<Vec<f64>>,
    modes: Option<Vec<CaseMode>>,
    depth_factor: f64,
    open: Option<f64>,
    swirl: Option<SwirlSection>,
    campbell: bool,
}
