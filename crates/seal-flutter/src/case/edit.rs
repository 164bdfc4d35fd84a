//! Typed edits of a validated case: what a sweep point or a Monte Carlo
//! sample changes (an operating value, a gap factor, the swirl, the modes'
//! frequency or torsion centre), applied to the [`Case`] itself.
//!
//! [`Case::edited`] gathers what the edits ask (values only) and builds
//! the case from them in the order the file's load takes it: the operating
//! point, the fins drawn again from edited clearances (docs/theory.md §13),
//! the gaps, the cells, the modes (made by the file's own reader: a §10
//! torsion, the chord rule's shape of a stepped seal's rotation or of a
//! motion about an edited centre, a Campbell line as its `[[modes]]`
//! entry), the steady state ([`Labyrinth`]), the drawing's κ on the modes,
//! the swirl and the checks and warnings of docs/theory.md §12. Every error
//! is made by the constructor the load uses for it. So an edited case, and
//! the error of an edit that leaves the model, are always those the edited
//! file gives, without the file being edited or validated again (tested on
//! every example against `CaseFile::validate_edited`, which does exactly
//! that, and on a stepped seal with every kind of mode).

use super::modes::{Given, Reader};
use super::{
    Case, CaseFile, CaseMode, Edit, ModeSection, ModesEntry, MotionEntry, OneOrMany, OneOrManyF64, SwirlSection,
};
use crate::error::UserError;
use seal_flow::OperatingPoint;
use seal_flow::discharge::Drawing;
use seal_linear::{Labyrinth, Mode, MultiGeometry, Shape};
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
        self.rebuilt(edits, &all)
    }

    /// The case with its mode `index` alone (`None` past its modes), all
    /// else as it is, without copying the others: what a lever, which
    /// measures one mode of an edited case, edits ([`Case::edited`] of a
    /// case of 10⁵ modes would copy and check every one).
    pub(crate) fn only_mode(&self, index: usize) -> Option<Case> {
        Some(Case {
            source: self.source.clone(),
            seal: self.seal.clone(),
            modes: vec![self.modes.get(index)?.clone()],
            barotropy: self.barotropy,
            options: self.options,
            swirl: self.swirl.clone(),
            swirl_stationary: self.swirl_stationary.clone(),
            drawing: self.drawing.clone(),
            drawing_inputs: self.drawing_inputs.clone(),
            rotations: self.rotations,
            warnings: self.warnings.clone(),
            input_files: self.input_files.clone(),
            origin: Arc::clone(&self.origin),
            edits: self.edits.clone(),
        })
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

    /// The edits applied to the validated parts in the order the file's
    /// load takes them (`CaseFile::validate`): the operating point, the
    /// fins drawn again, the gaps, the cells, the modes (through the
    /// file's reader), the steady state ([`Labyrinth::new`]), the drawing's
    /// κ on the modes, the swirl (`swirl::of_case`) and the checks
    /// (`Case::collect_warnings`); an error is made by the constructor the
    /// load uses for it, so it is the edited file's.
    fn rebuilt(&self, edits: &[Edit], all: &[Edit]) -> Result<Case, UserError> {
        let file = &*self.origin;
        let source = self.source.as_str();
        let mut p = self.pending();
        for e in edits {
            self.take(&mut p, e);
        }
        let field =
            |section: &str, e| super::field_error(source, section, e, file.geometry.gaps.is_some(), (p.p0, p.pe));
        let operating = OperatingPoint::new(p.p0, p.t0, p.pe).map_err(|e| field("operating", e.into()))?;
        let (geometry, drawing) = self.geometry_for(&p, &field)?;
        let edited_modes = self.modes_for(&p, &geometry)?;
        let seal = Labyrinth::new(*self.seal.gas(), operating, geometry).map_err(|e| field("operating", e))?;
        // The modes drawn again where the modes or the fins changed (the
        // fins are drawn again where the clearances are edited).
        let redrawn = self.drawing_inputs.is_some() && p.gaps.is_some();
        let modes = match (edited_modes, &drawing) {
            (None, _) if !redrawn => self.modes.clone(),
            (modes, Some(d)) => {
                let mut list = modes.unwrap_or_else(|| self.given_modes());
                super::drawing::from_drawing_modes(&mut list, &d.fins, &seal.fin_positions(), d.pitch, source)?;
                list
            }
            (modes, None) => modes.unwrap_or_else(|| self.modes.clone()),
        };
        let section = p.swirl.as_ref().or(file.swirl.as_ref());
        let clearances = drawing.as_ref().map(Drawing::clearances);
        let (swirl, swirl_stationary) = crate::swirl::of_case(section, &seal, clearances.as_deref(), source)?;
        let seal = seal.with_swirl(swirl.clone()).map_err(|e| field("swirl", e))?;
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
        case.collect_warnings(laby3)?;
        Ok(case)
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
            depth_factor: 1.0,
            open: self.seal.geometry().honeycomb().map(|h| h.open_fraction()),
            swirl: self.edits.iter().rev().find_map(|e| match e {
                Edit::UniformSwirl(u) => Some(SwirlSection { cavity: Some(*u), ..SwirlSection::default() }),
                _ => None,
            }),
            campbell: self.edits.iter().any(|e| matches!(e, Edit::Campbell(_))),
            frequency: None,
            centre: None,
            radius: None,
            lines: None,
        }
    }

    /// The gaps as the file gives them (m): the effective gaps, or the
    /// drawing's clearances (which an edit draws again, docs/theory.md
    /// §13): what [`Edit::GapFactor`] multiplies.
    pub fn given_gaps(&self) -> Vec<f64> {
        match &self.drawing {
            Some(d) => d.clearances(),
            None => self.seal.gaps().to_vec(),
        }
    }

    /// The modes as the file gives them (before the drawing's κ).
    fn given_modes(&self) -> Vec<CaseMode> {
        self.modes.iter().map(CaseMode::undrawn).collect()
    }

    /// Takes edit `e` into `p`, as the file's edit ([`Edit::apply_to`])
    /// changes the file: values only, checked when the case is built.
    fn take(&self, p: &mut Pending, e: &Edit) {
        match e {
            Edit::GapFactor(x) => p.gaps.get_or_insert_with(|| self.given_gaps()).iter_mut().for_each(|h| *h *= x),
            Edit::GapFactorOf(j, x) => {
                if let Some(h) = p.gaps.get_or_insert_with(|| self.given_gaps()).get_mut(*j) {
                    *h *= x;
                }
            }
            Edit::P0(x) => p.p0 = *x,
            Edit::Pe(x) => p.pe = *x,
            Edit::T0(x) => p.t0 = *x,
            Edit::UniformSwirl(u) => p.swirl = Some(SwirlSection { cavity: Some(*u), ..SwirlSection::default() }),
            Edit::CellDepthFactor(x) => p.depth_factor *= x,
            Edit::OpenFraction(x) => p.open = Some(*x),
            // [fe] modes keep their frequency (the file's edit does not reach them).
            Edit::Frequency(_) if self.origin.fe.is_some() => {}
            Edit::Frequency(f) => match &mut p.lines {
                Some(lines) => lines.iter_mut().for_each(|l| l.1 = *f),
                None => p.frequency = Some(*f),
            },
            Edit::TorsionCentre(z) => p.centre = Some(*z),
            Edit::TorsionCentreRadius(r) => p.radius = Some(*r),
            // A Campbell table replaces `[mode]`'s modes by one `[[modes]]`
            // entry per line; once replaced, the file has no `[mode]` and
            // another table no effect.
            Edit::Campbell(_) if self.origin.mode.is_none() || p.campbell => {}
            Edit::Campbell(lines) => {
                p.campbell = true;
                p.lines = Some(lines.clone());
            }
        }
    }

    /// The modes as the edited file's reader makes them on `geometry`, in
    /// the file's order, or `None` where no edit reaches them.
    ///
    /// # Errors
    /// The reader's error of the first mode that leaves the model.
    fn modes_for(&self, p: &Pending, geometry: &MultiGeometry) -> Result<Option<Vec<CaseMode>>, UserError> {
        if p.frequency.is_none() && p.centre.is_none() && p.radius.is_none() && p.lines.is_none() {
            return Ok(None);
        }
        let read = Reader { source: &self.source, geometry };
        // Each mode as the file gives it (before the drawing's κ), taken
        // one at a time: a case may hold 10⁵ modes.
        let modes = match &p.lines {
            // Every `[mode]` mode is the one rotation at its ND: each line
            // is that rotation at its point, as `[[modes]]` entry i.
            Some(lines) => {
                let base = self
                    .modes
                    .first()
                    .ok_or_else(|| read.err("[mode] nodal_diameters is empty: give at least one integer".into()))?;
                let mut out = Vec::with_capacity(lines.len());
                for (i, &(nd, f)) in lines.iter().enumerate() {
                    let edited = Values { frequency: Some(f), ..p.values() };
                    out.push(self.remade(&read, base, Some(nd), &edited, i as u32 + 1)?);
                }
                out
            }
            None => {
                let mut out = Vec::with_capacity(self.modes.len());
                for m in &self.modes {
                    out.push(self.remade(&read, m, None, &p.values(), m.entry())?);
                }
                out
            }
        };
        read.no_duplicates(&modes)?;
        Ok(Some(modes))
    }

    /// Mode `m` with the edited `values`, at ND `nd` where a Campbell line
    /// gives one, as `[[modes]]` entry `entry` (0: `[mode]`), made as the
    /// reader makes the file's: a §10 torsion, the chord rule's shape of a
    /// rotation or a motion, or a shape with its frequency. (The section's
    /// name is formed only where a message needs it.)
    ///
    /// # Errors
    /// The reader's error: the ND, the centre's radius, the motion, or the
    /// mode the linear layer refuses.
    fn remade(
        &self,
        read: &Reader<'_>,
        m: &CaseMode,
        nd: Option<i64>,
        values: &Values,
        entry: u32,
    ) -> Result<CaseMode, UserError> {
        let section = || if entry == 0 { "[mode]".to_owned() } else { format!("[[modes]] entry {entry}") };
        // The mode as the file gives it (before the drawing's κ).
        let mode = m.given_mode();
        let (amplitude, inertia) = (mode.amplitude(), mode.modal_inertia());
        let frequency = values.frequency.unwrap_or(mode.frequency());
        let lin = |e| read.lin(&section(), e);
        let (motion, shape) = match (m.given(), m.motion()) {
            (Given::Centre, motion) => {
                let z = values
                    .centre
                    .unwrap_or_else(|| motion.map_or(m.given_torsion_centre().unwrap_or(0.0), |mo| mo.centre[0]));
                let r = values.radius.or(motion.map(|mo| mo.centre[1]));
                // A rotation is the chord rule's shape where the centre's
                // radius matters (a stepped seal, a riser), else a torsion.
                let rotation =
                    if read.geometry.rotation_needs_centre_radius() { read.rotation(&section(), z, r)? } else { None };
                match rotation {
                    None => (None, Shape::Torsion { centre: z }),
                    Some(mo) => (Some(mo), Shape::General(read.geometry.rigid_shape(&mo).map_err(lin)?)),
                }
            }
            (Given::Motion { centre }, Some(mo)) => {
                let given = MotionEntry {
                    axial: mo.axial,
                    radial: mo.radial,
                    rotation: mo.rotation,
                    centre: centre.then(|| [mo.centre[0], values.radius.unwrap_or(mo.centre[1])]),
                };
                let mo = read.motion(&section(), &given)?;
                (Some(mo), Shape::General(read.motion_shape(&section(), &mo)?))
            }
            _ => (None, mode.shape().clone()),
        };
        let nd = match nd {
            Some(nd) => read.nd(&format!("{} nd", section()), nd)?,
            None => mode.nodal_diameter(),
        };
        let mode = match shape {
            Shape::Torsion { centre } => Mode::new(frequency, nd, centre, amplitude, inertia),
            Shape::General(g) => Mode::general(frequency, nd, g, amplitude, inertia),
        }
        .map_err(lin)?;
        Ok(m.remade(mode, motion, entry))
    }

    /// The geometry at the edited gaps (as the file gives them; from the
    /// drawing, its fins drawn again), cell depth factor and open fraction
    /// of `p`, every other input kept (its normals, its cells), with the
    /// drawing; `field` makes a library error the user's.
    ///
    /// # Errors
    /// The drawing's, the gaps' or the cells' error, as the file's load
    /// names it.
    fn geometry_for(
        &self,
        p: &Pending,
        field: &impl Fn(&str, seal_linear::LinearError) -> UserError,
    ) -> Result<(MultiGeometry, Option<Drawing>), UserError> {
        let source = self.source.as_str();
        let drawing = match (&self.drawing_inputs, &p.gaps) {
            (Some(inputs), Some(c)) => {
                let tip_width = self.origin.geometry.tip_width.is_some();
                Some(inputs.draw(c).map_err(|e| inputs.error(e, c, tip_width, source))?)
            }
            _ => self.drawing.clone(),
        };
        let geometry = match (&p.gaps, &drawing) {
            (None, _) => self.seal.geometry().clone(),
            (Some(gaps), d) => {
                let gaps: Vec<f64> = match d {
                    Some(d) => d.effective_gaps(),
                    None => gaps.clone(),
                };
                let g = self.seal.geometry();
                super::paper_seal_checks(g.tip_radii(), g.pitch(), g.heights(), &gaps)
                    .map_err(|e| field("geometry", e.into()))?;
                g.with_gaps(gaps).map_err(|e| field("geometry", e))?
            }
        };
        let geometry = match self.seal.geometry().honeycomb() {
            Some(h) if p.depth_factor != 1.0 || p.open != Some(h.open_fraction()) => {
                let depths = h.depths().iter().map(|d| d * p.depth_factor).collect();
                let land = h.land_speed().map(<[f64]>::to_vec);
                let cells_error = |e| crate::honeycomb::cells_error(e, source);
                let open = p.open.unwrap_or(h.open_fraction());
                let cells = seal_linear::Honeycomb::new(depths, open, h.process(), land).map_err(cells_error)?;
                geometry.with_honeycomb(cells).map_err(cells_error)?
            }
            // A cell edit of a case without cells changes nothing (as in
            // the file: there is no `[honeycomb]` to edit).
            _ => geometry,
        };
        Ok((geometry, drawing))
    }
}

/// What a list of edits asks of a case, gathered in order (values only:
/// the case is built from them as the edited file would be): the operating
/// point, the gaps as the file gives them, the cells, the swirl, the modes'
/// frequency, centre and its radius, and the Campbell table that replaced
/// `[mode]` (with its frequencies as edited since).
struct Pending {
    p0: f64,
    t0: f64,
    pe: f64,
    gaps: Option<Vec<f64>>,
    depth_factor: f64,
    open: Option<f64>,
    swirl: Option<SwirlSection>,
    /// Whether a Campbell table has replaced `[mode]` (by these edits or
    /// earlier ones).
    campbell: bool,
    frequency: Option<f64>,
    centre: Option<f64>,
    radius: Option<f64>,
    lines: Option<Vec<(i64, f64)>>,
}

impl Pending {
    /// The modes' edited values.
    fn values(&self) -> Values {
        Values { frequency: self.frequency, centre: self.centre, radius: self.radius }
    }
}

/// A mode's edited values: its frequency (Hz), its torsion centre and the
/// centre's radius (m), each where an edit gives it.
#[derive(Debug, Clone, Copy)]
struct Values {
    frequency: Option<f64>,
    centre: Option<f64>,
    radius: Option<f64>,
}
