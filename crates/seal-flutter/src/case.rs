//! Case files: a real seal in SI units (TOML, or JSON with the same fields).
//!
//! ```toml
//! [gas]        # optional; air by default
//! gamma = 1.4          # heat-capacity ratio, > 1
//! r_gas = 287.05       # J/(kg K)
//! [operating]
//! p0 = 2.0e5           # supply total pressure, Pa
//! t0 = 300.0           # supply total temperature, K
//! pe = 1.0e5           # exit static pressure, Pa (< p0)
//! [geometry]
//! radius = 0.12        # m
//! pitch = 7.9e-3       # fin pitch L, m
//! height = 5.0e-3      # cavity height s, m
//! gap_inlet = 1.0e-4   # effective gap C_d·H of fin 1 (high-pressure side), m
//! gap_exit = 1.0e-4    # effective gap of fin 2 (low-pressure side), m
//! # or, for N fins: gaps = [H1, ..., HN] (m) instead of gap_inlet/gap_exit,
//! # and optionally heights = [s1, ..., s(N-1)] (m) instead of height;
//! # a stepped seal: tip_radii = [R1, ..., RN] (m) instead of radius, land =
//! # "outside" | "inside", land_normals = [[nz, nr], ...] (docs/theory.md §14)
//! [mode]
//! frequency = 2450.0   # Hz
//! torsion_centre = 3.95e-3   # m from the cavity midpoint, + toward the low-pressure side
//! nodal_diameters = [0, 1, 2]
//! amplitude = 1e-3     # rad, optional
//! modal_inertia = 0.05 # kg m², optional
//! # torsion_centre_radius = 0.10  # m, absolute (stepped seals)
//! [honeycomb]  # optional: cells in the land (docs/theory.md §15; crate::honeycomb)
//! cell_depth = 3.0e-3  # m, or one per cavity
//! open_fraction = 0.88
//! [model]      # optional
//! barotropy = "ho"     # "ho" | "cv" | "isothermal"
//! exit_temperature = false
//! throughflow_momentum = false
//! ```

use crate::error::UserError;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, Labyrinth, LinearError, Motion, MultiGeometry, Options};
use std::path::Path;
use std::sync::Arc;

/// The embedded default case, modelled on the paper's validation seal
/// (Fig. 10): π_T = 2, L/s = 1.58, H/s = 0.02, γ = 1.4, Ω ≈ 22, ND 0–20.
pub const DEFAULT_CASE: &str = include_str!("default_case.toml");
/// The name the default case is reported under.
pub const DEFAULT_CASE_NAME: &str = "embedded default (examples/paper-fig10.toml)";

mod drawing;
mod edit;
mod messages;
mod modes;
pub(crate) mod schema;
mod sections;
mod warnings;
pub use drawing::drawn_mode;
use drawing::{DrawingInputs, from_drawing_modes};
use messages::{field_at, field_error, field_path, json_message, no_nan, offset_to_line, toml_message};
pub use modes::CaseMode;
pub use schema::*;
pub use sections::Input;
pub(crate) use sections::{centre_radius_acts, check_sweep, check_uncertainty, checked_entries};

/// The files besides the case file that a case was read from, each as named
/// and with its text as read.
pub type InputFiles = Vec<(String, Arc<str>)>;

/// What [`CaseFile::modes_of`] reads: the modes (each with the rigid
/// motion it was made from), and the files it read.
type ModesRead = (Vec<CaseMode>, InputFiles);

/// A validated case: the seal with its steady state, the modes and the model.
#[derive(Debug, Clone)]
pub struct Case {
    /// Where it came from (a path, or the embedded default).
    source: String,
    /// The seal.
    seal: Labyrinth,
    /// One mode per (nodal diameter, frequency), in the file's order, with
    /// what the case says of each besides the solver's mode.
    modes: Vec<CaseMode>,
    /// Barotropy of the case's model.
    barotropy: Barotropy,
    /// Options of the case's model.
    options: Options,
    /// The cavity swirl, m/s per cavity, relative to the vibrating part
    /// (zeros without a `[swirl]` section).
    swirl: Vec<f64>,
    /// The estimated swirl in the stationary frame, m/s per cavity, when
    /// the case estimates it from the machine.
    swirl_stationary: Option<Vec<f64>>,
    /// Every fin's C_d, μ, κ and effective gap when the geometry gives
    /// clearances from the drawing (docs/theory.md §13); the modes' gap
    /// changes are then δH_j = κ_j (H_j/c_j) δc_j.
    drawing: Option<seal_flow::discharge::Drawing>,
    /// What the drawing's fins are resolved from besides their clearances.
    drawing_inputs: Option<DrawingInputs>,
    /// Every mode of the file is a rigid rotation about a torsion centre
    /// (from the drawing they are solved as κ-scaled general shapes, but
    /// they are still rotations: `map --r-range` may move their centre).
    rotations: bool,
    /// Inputs outside the model's assumptions (docs/theory.md §12).
    warnings: Vec<String>,
    /// The files besides the case file that the result depends on, each
    /// as it was named (resolved against the case's folder) and its text as
    /// read: `[fe] modes_csv`.
    input_files: InputFiles,
    /// The case file this case was validated from, before `edits`.
    origin: Arc<CaseFile>,
    /// The typed edits applied since ([`Case::edited`]).
    edits: Vec<Edit>,
}

/// One change to a validated case.
#[derive(Debug, Clone, PartialEq)]
pub enum Edit {
    /// Multiplies every gap (or the clearance of every fin from the drawing).
    GapFactor(f64),
    /// Multiplies the gap (or clearance) of fin `j` (0-based).
    GapFactorOf(usize, f64),
    /// The supply total pressure p0, Pa.
    P0(f64),
    /// The exit static pressure pe, Pa.
    Pe(f64),
    /// The supply total temperature T0, K.
    T0(f64),
    /// Every cavity swirls at this speed relative to the vibrating part,
    /// m/s (replaces the case's `[swirl]`).
    UniformSwirl(f64),
    /// Every mode of `[mode]` or `[[modes]]` at this frequency, Hz (modes
    /// from `[fe]` keep theirs).
    Frequency(f64),
    /// Every rigid rotation about this torsion centre, m.
    TorsionCentre(f64),
    /// Every rotation's centre at this radius r_c, m (a stepped seal,
    /// docs/theory.md §14).
    TorsionCentreRadius(f64),
    /// A Campbell table's point: the `[mode]` rotation at each (ND, Hz),
    /// one mode per pair in this order.
    Campbell(Vec<(i64, f64)>),
    /// Multiplies every honeycomb cell depth (docs/theory.md §15).
    CellDepthFactor(f64),
    /// The honeycomb's open-area fraction (replaces cell_size and
    /// foil_thickness where the file gave those).
    OpenFraction(f64),
}

/// The largest nodal diameter accepted.
pub const MAX_ND: i64 = 100_000;

/// A nodal diameter as read (`label` names it: `[mode] nodal_diameters`,
/// `--nd`), within ±[`MAX_ND`].
///
/// # Errors
/// The message naming `label` and the range.
pub fn nodal_diameter(label: &str, nd: i64) -> Result<i32, String> {
    match i32::try_from(nd) {
        Ok(v) if (-MAX_ND..=MAX_ND).contains(&nd) => Ok(v),
        _ => Err(format!("{label} = {nd} is out of range: must be an integer with |nd| <= {MAX_ND}")),
    }
}

impl CaseFile {
    /// Reads and parses the case file at `path` (the embedded default when
    /// `None`); returns it with the name it is reported under.
    ///
    /// # Errors
    /// A one-line [`UserError`] for a missing or malformed file.
    pub fn load(path: Option<&Path>) -> Result<(Self, String), UserError> {
        Self::read(path).map(|(file, source, _)| (file, source))
    }

    /// As [`CaseFile::load`], with the text as read (for the report's echo
    /// and its SHA-256); `-` reads standard input.
    ///
    /// # Errors
    /// As [`CaseFile::load`].
    pub fn read(path: Option<&Path>) -> Result<(Self, String, String), UserError> {
        match path {
            None => Ok((
                CaseFile::parse(DEFAULT_CASE, DEFAULT_CASE_NAME)?,
                DEFAULT_CASE_NAME.to_owned(),
                DEFAULT_CASE.to_owned(),
            )),
            Some(p) if p.as_os_str() == "-" => {
                use std::io::Read;
                let mut text = String::new();
                std::io::stdin()
                    .read_to_string(&mut text)
                    .map_err(|e| UserError::new(format!("cannot read the case from standard input: {e}")))?;
                Ok((CaseFile::parse(&text, "-")?, "-".to_owned(), text))
            }
            Some(p) => {
                let source = p.display().to_string();
                let text = std::fs::read_to_string(p)
                    .map_err(|e| UserError::new(format!("cannot read case file '{source}': {e}")))?;
                Ok((CaseFile::parse(&text, &source)?, source, text))
            }
        }
    }

    /// Parses TOML, or JSON when `source` ends in `.json` (any case); a
    /// leading byte-order mark is skipped.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the file, the line and the field.
    pub fn parse(text: &str, source: &str) -> Result<Self, UserError> {
        // A byte-order mark (as some Windows editors write) is not content.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if source.to_ascii_lowercase().ends_with(".json") {
            let shown = |e: &serde_json::Error, field: Option<String>| {
                let field = field.map(|f| format!(" {f}:")).unwrap_or_default();
                UserError::new(format!("{source}:{}:{field} {}", e.line(), no_nan(&json_message(&e.to_string()))))
            };
            let de = &mut serde_json::Deserializer::from_str(text);
            let file =
                serde_path_to_error::deserialize(&mut *de).map_err(|e| shown(e.inner(), field_path(e.path())))?;
            // Nothing but white space may follow the document.
            de.end().map_err(|e| shown(&e, None))?;
            Ok(file)
        } else {
            let toml_error = |e: &toml::de::Error, path: Option<String>| {
                let line = e.span().map(|s| format!(":{}", offset_to_line(text, s.start))).unwrap_or_default();
                let field = path
                    .or_else(|| e.span().and_then(|s| field_at(text, s.start)))
                    .map(|f| format!(" {f}:"))
                    .unwrap_or_default();
                UserError::new(format!("{source}{line}:{field} {}", no_nan(&toml_message(e.message()))))
            };
            let de = toml::Deserializer::parse(text).map_err(|e| toml_error(&e, None))?;
            // Read without tracking the path (a tenth of a long list's
            // parse); a file that fails is read again to name the field.
            <Self as serde::Deserialize>::deserialize(de).or_else(|_| {
                let de = toml::Deserializer::parse(text).map_err(|e| toml_error(&e, None))?;
                serde_path_to_error::deserialize(de).map_err(|e| toml_error(e.inner(), field_path(e.path())))
            })
        }
    }

    /// Validates every field (the `[sweep]` and `[uncertainty]` sections
    /// too) and solves the steady state.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the file, the field and its range.
    pub fn validate(&self, source: &str) -> Result<Case, UserError> {
        let case = self.validate_from(source, None, Vec::new())?;
        // The study sections are checked at load: a bad entry is a load
        // error naming it, whether or not this command evaluates them
        // (`screen`, a `run` without `--samples`).
        if let Some(sweep) = &self.sweep {
            check_sweep(self, sweep, source)?;
        }
        if let Some(section) = &self.uncertainty {
            check_uncertainty(self, section, source, &case)?;
        }
        Ok(case)
    }

    /// The one-line error of a library error `e` met while validating
    /// `section` of this case file, naming the section the parameter is
    /// written in ([`field_error`] with this file's gaps and pressures).
    fn field_error(&self, source: &str, section: &str, e: LinearError) -> UserError {
        let o = &self.operating;
        field_error(source, section, e, self.geometry.gaps.is_some(), (o.p0, o.pe))
    }

    /// The `[geometry]` section resolved: the gaps (effective, or from the
    /// `drawing`), heights, tip radii and lands, before the cells.
    fn geometry_of(
        &self,
        source: &str,
        drawing: Option<&seal_flow::discharge::Drawing>,
    ) -> Result<MultiGeometry, UserError> {
        let g = &self.geometry;
        let missing = |what: &str| UserError::new(format!("{source}: [geometry] {what}"));
        // Effective gaps as given, or from the drawing (docs/theory.md §13).
        let gaps: Vec<f64> = match (&g.gaps, g.gap_inlet, g.gap_exit, &drawing) {
            (None, None, None, Some(d)) => d.effective_gaps(),
            (_, _, _, Some(_)) => {
                return Err(missing(
                    "clearances = [...] (geometric, from the drawing) replaces gaps, gap_inlet and gap_exit (effective): give one form",
                ));
            }
            (Some(v), None, None, None) => v.clone(),
            (None, Some(a), Some(b), None) => vec![a, b],
            (Some(_), _, _, None) => {
                return Err(missing("gaps = [...] replaces gap_inlet and gap_exit: give one form, not both"));
            }
            _ => {
                return Err(missing(
                    "missing field: give gap_inlet and gap_exit (m), gaps = [H1, ..., HN] (effective, m) or clearances = [c1, ..., cN] (geometric, m, with tip_width)",
                ));
            }
        };
        if gaps.len() < 2 {
            return Err(missing("gaps must list at least 2 fins"));
        }
        let heights: Vec<f64> = match (g.height, &g.heights) {
            (Some(h), None) => vec![h; gaps.len() - 1],
            (None, Some(v)) => v.clone(),
            (Some(_), Some(_)) => return Err(missing("give height or heights = [...], not both")),
            (None, None) => return Err(missing("missing field: give height (m) or heights = [s1, ...] (m)")),
        };
        if heights.len() != gaps.len() - 1 {
            return Err(missing(&format!(
                "heights has {} values but {} fins make {} cavities",
                heights.len(),
                gaps.len(),
                gaps.len() - 1
            )));
        }
        // The radius, or a tip radius per fin (a stepped seal, docs/theory.md §14).
        let radii: Vec<f64> = match (g.radius, &g.tip_radii) {
            (Some(r), None) => vec![r; gaps.len()],
            (None, Some(v)) if v.len() == gaps.len() => v.clone(),
            (None, Some(v)) => {
                return Err(missing(&format!(
                    "tip_radii has {} values but the seal has {} fins (one tip radius per fin, m)",
                    v.len(),
                    gaps.len()
                )));
            }
            (Some(_), Some(_)) => {
                return Err(missing("give radius (a straight seal) or tip_radii = [R1, ..., RN] (m), not both"));
            }
            (None, None) => {
                return Err(missing("missing field: give radius (m) or tip_radii = [R1, ..., RN] (m, one per fin)"));
            }
        };
        if let Some(n) = &g.land_normals
            && n.len() != gaps.len()
        {
            return Err(missing(&format!(
                "land_normals has {} entries but the seal has {} fins (one [n_z, n_r] per fin)",
                n.len(),
                gaps.len()
            )));
        }
        paper_seal_checks(&radii, g.pitch, &heights, &gaps)
            .map_err(|e| self.field_error(source, "geometry", LinearError::from(e)))?;
        // The geometry the kinematics of a rigid motion are read on.
        MultiGeometry::stepped(
            radii.clone(),
            g.pitch,
            heights.clone(),
            gaps.clone(),
            g.land.unwrap_or_default(),
            g.land_normals.clone(),
        )
        .map_err(|e| self.field_error(source, "geometry", e))
    }

    /// [`CaseFile::validate`] of this file, which is `origin` with `edits`
    /// applied (`None`: the file itself, copied once the case is valid).
    fn validate_from(&self, source: &str, origin: Option<Arc<CaseFile>>, edits: Vec<Edit>) -> Result<Case, UserError> {
        let field = |section: &str, e: LinearError| self.field_error(source, section, e);
        let gas = Gas::new(self.gas.gamma, self.gas.r_gas).map_err(|e| field("gas", e.into()))?;
        let o = &self.operating;
        let operating = OperatingPoint::new(o.p0, o.t0, o.pe).map_err(|e| field("operating", e.into()))?;
        let g = &self.geometry;
        // Effective gaps as given, or from the drawing (docs/theory.md §13).
        let (drawing, drawing_inputs) = self.drawing(source)?.unzip();
        let kinematics = self.geometry_of(source, drawing.as_ref())?;
        // Honeycomb cells in the land (docs/theory.md §15), the land's speed
        // from the machine's `[swirl]` as the file gave it (an edit's swirl
        // moves the gas, not the rotor).
        let machine_swirl = origin.as_ref().map_or(self.swirl.as_ref(), |o| o.swirl.as_ref());
        let kinematics = crate::honeycomb::with_cells(self.honeycomb.as_ref(), machine_swirl, kinematics, source)?;
        let base_dir = Path::new(source).parent().map(Path::to_path_buf).unwrap_or_default();
        let (mut modes, input_files) = self.modes_of(source, &base_dir, &kinematics)?;
        let seal = Labyrinth::new(gas, operating, kinematics).map_err(|e| field("operating", e))?;
        let options = Options {
            exit_temperature: self.model.exit_temperature,
            throughflow_momentum: self.model.throughflow_momentum,
        };
        self.structural_dampings(source, &mut modes)?;
        let rotations = modes.iter().all(|m| m.given_torsion_centre().is_some());
        if let Some(d) = &drawing {
            from_drawing_modes(&mut modes, &d.fins, &seal.fin_positions(), g.pitch, source)?;
        }
        let clearances = drawing.as_ref().map(seal_flow::discharge::Drawing::clearances);
        let (swirl, swirl_stationary) =
            crate::swirl::of_case(self.swirl.as_ref(), &seal, clearances.as_deref(), source)?;
        let seal = seal.with_swirl(swirl.clone()).map_err(|e| field("swirl", e))?;
        let mut case = Case {
            source: source.to_owned(),
            seal,
            modes,
            barotropy: self.model.barotropy,
            options,
            swirl,
            swirl_stationary,
            drawing,
            drawing_inputs,
            rotations,
            warnings: Vec::new(),
            input_files,
            origin: origin.unwrap_or_else(|| Arc::new(self.clone())),
            edits,
        };
        // Every warning, as an edited case gets them (Case::collect_warnings).
        let laby3 = self.discharge.as_ref().is_none_or(|d| d.model == DischargeKind::Laby3);
        case.collect_warnings(laby3)?;
        Ok(case)
    }
}

/// Two fins at one radius are the paper's seal: validated as such first
/// (radius, pitch, height, gap_inlet, gap_exit > 0), so that its errors name
/// gap_inlet and gap_exit; the one check the file's load and a typed edit
/// of its gaps make.
pub(super) fn paper_seal_checks(
    radii: &[f64],
    pitch: f64,
    heights: &[f64],
    gaps: &[f64],
) -> Result<(), seal_flow::ParamError> {
    if gaps.len() == 2 && radii.iter().all(|&r| r == radii[0]) {
        let named = [("radius", radii[0]), ("pitch", pitch), ("height", heights[0])];
        for (name, v) in named.into_iter().chain([("gap_inlet", gaps[0]), ("gap_exit", gaps[1])]) {
            seal_flow::param::check::positive(name, v)?;
        }
    }
    Ok(())
}

impl Case {
    /// Where the case came from: its path as given, or `<default>` for the
    /// embedded default.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The seal, its steady state solved, with the case's swirl.
    pub fn seal(&self) -> &Labyrinth {
        &self.seal
    }

    /// One mode per (nodal diameter, frequency), in the file's order, each
    /// with its damping, torsion centre and rigid motion ([`CaseMode`]).
    pub fn modes(&self) -> &[CaseMode] {
        &self.modes
    }

    /// The solver's mode of every [`CaseMode`], in the file's order (what a
    /// map over the case solves).
    pub fn solver_modes(&self) -> Vec<seal_linear::Mode> {
        self.modes.iter().map(|m| m.mode().clone()).collect()
    }

    /// The barotropy of the case's model.
    pub fn barotropy(&self) -> Barotropy {
        self.barotropy
    }

    /// The options of the case's model (exit temperature, through-flow
    /// momentum).
    pub fn options(&self) -> Options {
        self.options
    }

    /// The cavity swirl, m/s per cavity, relative to the vibrating part
    /// (zeros without a `[swirl]` section).
    pub fn swirl(&self) -> &[f64] {
        &self.swirl
    }

    /// The estimated swirl in the stationary frame, m/s per cavity, when
    /// the case estimates it from the machine.
    pub fn swirl_stationary(&self) -> Option<&[f64]> {
        self.swirl_stationary.as_deref()
    }

    /// Every fin's C_d, μ, κ and effective gap when the geometry gives
    /// clearances from the drawing (docs/theory.md §13).
    pub fn drawing(&self) -> Option<&seal_flow::discharge::Drawing> {
        self.drawing.as_ref()
    }

    /// Whether every mode of the file is a rigid rotation about a torsion
    /// centre (`map --r-range` may move it).
    pub fn rotations(&self) -> bool {
        self.rotations
    }

    /// Inputs outside the model's assumptions (docs/theory.md §12).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The files besides the case file that the result depends on
    /// (`[fe] modes_csv`), each as named and with its text as read: the
    /// report names and hashes every one of them.
    pub fn input_files(&self) -> &[(String, Arc<str>)] {
        &self.input_files
    }

    /// The case's name for titles: its file name, not the whole path.
    pub fn file_name(&self) -> String {
        Path::new(&self.source).file_name().map_or_else(|| self.source.clone(), |n| n.to_string_lossy().into_owned())
    }

    /// The radius r_c of the centre when every mode is a unit rotation
    /// about one centre radius of a seal whose rotations depend on it (a
    /// stepped seal or a fin facing a riser, docs/theory.md §14): such modes
    /// are rotations that `map --r-range` may move axially.
    pub fn rotation_radius(&self) -> Option<f64> {
        let first = self.modes.first()?.motion()?;
        let unit = |m: &Motion| m.axial == 0.0 && m.radial == 0.0 && m.rotation == 1.0;
        (self.seal.geometry().rotation_needs_centre_radius()
            && self.modes.iter().all(|m| m.motion().is_some_and(|m| unit(m) && m.centre[1] == first.centre[1])))
        .then_some(first.centre[1])
    }

    /// Loads a case from `path`, or the embedded default when `None`.
    ///
    /// # Errors
    /// A one-line [`UserError`] for a missing or malformed file or an invalid value.
    ///
    /// # Examples
    /// ```
    /// use seal_flutter::{case::Case, run};
    /// // The embedded default: the paper's Fig. 10 seal, ND 0-20 at 2450 Hz.
    /// let case = Case::load(None).unwrap();
    /// let result = run::evaluate(&case, case.barotropy()).unwrap();
    /// let worst = run::least_stable(&result).unwrap();
    /// assert_eq!(worst.nd, 6);
    /// assert!(worst.work_per_cycle > 0.0, "ND 6 flutters");
    /// ```
    pub fn load(path: Option<&Path>) -> Result<Self, UserError> {
        let (file, source) = CaseFile::load(path)?;
        file.validate(&source)
    }
}

impl Case {
    /// Reads a case from standard input (TOML) under the name `-`.
    ///
    /// # Errors
    /// As [`Case::load`].
    pub fn from_stdin() -> Result<Self, UserError> {
        let (file, source, _) = CaseFile::read(Some(Path::new("-")))?;
        file.validate(&source)
    }

    /// Parses and validates a case given as text (TOML, or JSON when `name`
    /// ends in `.json`); relative `[fe]` paths are taken from the current
    /// directory.
    ///
    /// # Errors
    /// As [`Case::load`].
    pub fn from_text(text: &str, name: &str) -> Result<Self, UserError> {
        CaseFile::parse(text, name)?.validate(name)
    }
}
