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

use crate::error::{UserError, param_message};
use seal_flow::{FlowError, Gas, OperatingPoint};
use seal_linear::{
    Barotropy, GeneralShape, Labyrinth, LinearError, Mode, Motion, MultiGeometry, Options, SealGeometry, Shape, c64,
};
use std::path::Path;
use std::sync::Arc;

/// The embedded default case, modelled on the paper's validation seal
/// (Fig. 10): π_T = 2, L/s = 1.58, H/s = 0.02, γ = 1.4, Ω ≈ 22, ND 0–20.
pub const DEFAULT_CASE: &str = include_str!("default_case.toml");
/// The name the default case is reported under.
pub const DEFAULT_CASE_NAME: &str = "embedded default (examples/paper-fig10.toml)";

mod edit;
pub(crate) mod schema;
pub use schema::*;

/// The files besides the case file that a case was read from, each as named
/// and with its text as read.
pub type InputFiles = Vec<(String, Arc<str>)>;

/// What [`CaseFile::modes_of`] reads: the modes, the rigid motion each was
/// made from, and the files it read.
type ModesRead = (Vec<Mode>, Vec<Option<Motion>>, InputFiles);

/// A validated case: the seal with its steady state, the modes and the model.
#[derive(Debug, Clone)]
pub struct Case {
    /// Where it came from (a path, or the embedded default).
    pub source: String,
    /// The seal.
    pub seal: Labyrinth,
    /// One mode per (nodal diameter, frequency), in the file's order.
    pub modes: Vec<Mode>,
    /// Barotropy of the case's model.
    pub barotropy: Barotropy,
    /// Options of the case's model.
    pub options: Options,
    /// The cavity swirl, m/s per cavity, relative to the vibrating part
    /// (zeros without a `[swirl]` section).
    pub swirl: Vec<f64>,
    /// The estimated swirl in the stationary frame, m/s per cavity, when
    /// the case estimates it from the machine.
    pub swirl_stationary: Option<Vec<f64>>,
    /// Every fin's C_d, μ, κ and effective gap when the geometry gives
    /// clearances from the drawing (docs/theory.md §13); the modes' gap
    /// changes are then δH_j = κ_j (H_j/c_j) δc_j.
    pub drawing: Option<seal_flow::discharge::Drawing>,
    /// The structure's own damping ratio ζ_s of every mode (aligned with
    /// `modes`), when the case gives `structural_damping`.
    pub structural_damping: Vec<Option<f64>>,
    /// Every mode of the file is a rigid rotation about a torsion centre
    /// (from the drawing they are solved as κ-scaled general shapes, but
    /// they are still rotations: `map --r-range` may move their centre).
    pub rotations: bool,
    /// The torsion centre r each mode was given with, m (aligned with
    /// `modes`): a §10 torsion's own, kept for a rotation from the drawing,
    /// which is solved as its κ-scaled shape; `None` for a shape or a
    /// rigid motion (`motions`).
    pub torsion_centres: Vec<Option<f64>>,
    /// The rigid motion of the fin carrier each mode was made from
    /// (aligned with `modes`; docs/theory.md §14): a `[[modes]] motion`, or
    /// a rotation of a stepped seal about (torsion_centre,
    /// torsion_centre_radius). Such a mode is solved as the general shape
    /// the chord rule gives.
    pub motions: Vec<Option<seal_linear::Motion>>,
    /// Inputs outside the model's assumptions (docs/theory.md §12).
    pub warnings: Vec<String>,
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

/// A parser's message with a NaN it quotes spelled out, as every other
/// message spells it (the program never prints "NaN").
fn no_nan(msg: &str) -> String {
    msg.replace("NaN", "not-a-number")
}

/// The `[section] key` of the `key = value` line holding byte `offset`,
/// so that a value TOML cannot read (an overflowing number, a wrong type)
/// is reported with the field it belongs to.
fn field_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[start..].lines().next()?;
    // A table header names itself (a duplicate table, say).
    let trimmed = line.trim();
    if trimmed.starts_with('[') {
        return trimmed.find(']').map(|i| trimmed[..=i].to_owned() + if trimmed.starts_with("[[") { "]" } else { "" });
    }
    let key = line.split_once('=')?.0.trim();
    if key.is_empty() || key.starts_with('#') {
        return None;
    }
    // The nearest header above: `[name]` or `[[name]]`, kept as written.
    let section = text[..start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(|l| l.find(']').map(|i| format!("{}{} ", &l[..=i], if l.starts_with("[[") { "]" } else { "" })))
        .unwrap_or_default();
    Some(format!("{section}{key}"))
}

/// The field a deserialisation error is at, in the case file's words:
/// `[geometry] gaps`, `[[modes]] entry 2 motion centre`, `[swirl] cavity`;
/// `None` at the top level.
fn field_path(path: &serde_path_to_error::Path) -> Option<String> {
    use serde_path_to_error::Segment;
    let segs: Vec<&Segment> = path.iter().collect();
    let (first, rest) = segs.split_first()?;
    let Segment::Map { key } = first else { return None };
    let (mut out, rest) = match rest.split_first() {
        Some((Segment::Seq { index }, more)) => (format!("[[{key}]] entry {}", index + 1), more),
        _ => (format!("[{key}]"), rest),
    };
    for seg in rest {
        match seg {
            Segment::Map { key } => {
                out.push(' ');
                out.push_str(key);
            }
            Segment::Seq { index } => out.push_str(&format!(" entry {}", index + 1)),
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    Some(out)
}

/// A TOML reader's message in the case file's words: an enum given a
/// number or a table is "wanted string or table" there.
fn toml_message(msg: &str) -> String {
    types_in_words(msg.trim_end()).replace("wanted string or table", "expected a name in quotes (a string)")
}

/// Rust's type names in a reader's message as the user knows them.
fn types_in_words(msg: &str) -> String {
    msg.replace("expected f64", "expected a number").replace("expected i64", "expected an integer")
}

/// A JSON reader's message without its own " at line L column C" (the
/// line is given before the field).
fn json_message(msg: &str) -> String {
    let msg = match msg.rfind(" at line ") {
        Some(i) => &msg[..i],
        None => msg,
    };
    let msg = if msg == "trailing characters" {
        "trailing characters after the case's closing brace: a JSON case is one object"
    } else {
        msg
    };
    types_in_words(msg)
}

fn offset_to_line(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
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
            serde_path_to_error::deserialize(de).map_err(|e| toml_error(e.inner(), field_path(e.path())))
        }
    }

    /// Validates every field and solves the steady state.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the file, the field and its range.
    pub fn validate(&self, source: &str) -> Result<Case, UserError> {
        self.validate_from(source, None, Vec::new())
    }

    /// [`CaseFile::validate`] of this file, which is `origin` with `edits`
    /// applied (`None`: the file itself, copied once the case is valid).
    fn validate_from(&self, source: &str, origin: Option<Arc<CaseFile>>, edits: Vec<Edit>) -> Result<Case, UserError> {
        let field = |section: &str, e: LinearError| -> UserError {
            match e {
                LinearError::Param(p) | LinearError::Flow(FlowError::Param(p)) => {
                    // The section a parameter is written in, whichever
                    // constructor checked it (a gap ratio is geometry).
                    let section = match p.name.split([' ', '/']).next().unwrap_or_default() {
                        "p0" | "pe" | "t0" => "operating",
                        "gamma" | "r_gas" => "gas",
                        n if n.starts_with("gap")
                            || ["radius", "pitch", "height", "heights", "tip_radii", "land_normals"].contains(&n) =>
                        {
                            "geometry"
                        }
                        _ => section,
                    };
                    if p.name == "gap_exit/gap_inlet" && self.geometry.gaps.is_some() {
                        // The two-fin check of a `gaps = [H1, H2]` list: a
                        // ratio the user did not write, in five digits.
                        return UserError::new(format!(
                            "{source}: [geometry] gaps: fin 2's gap is {} times fin 1's, out of range: must be {}",
                            seal_flow::param::show_digits(p.value, 5),
                            p.range
                        ));
                    }
                    UserError::new(format!("{source}: {}", param_message(&format!("[{section}] {}", p.name), &p)))
                }
                LinearError::Flow(FlowError::NoForwardFlow { p0, pe }) => UserError::new(format!(
                    "{source}: [operating] pe = {} Pa is out of range: must be below p0 = {} Pa (forward flow)",
                    seal_flow::param::show(pe),
                    seal_flow::param::show(p0)
                )),
                LinearError::Flow(FlowError::Solve(e)) => UserError::new(format!(
                    "{source}: [operating] and [geometry]: the steady state could not be solved for pi_T = p0/pe = {} with these gaps (double precision runs out: {e}); bring the gaps or the pressure ratio closer to a real seal",
                    seal_flow::param::show(self.operating.p0 / self.operating.pe)
                )),
                e @ (LinearError::TipRadii { .. } | LinearError::ZeroNormal { .. }) => {
                    UserError::new(format!("{source}: [geometry] {e}"))
                }
                other => UserError::new(format!("{source}: {other}")),
            }
        };
        let gas = Gas::new(self.gas.gamma, self.gas.r_gas).map_err(|e| field("gas", e.into()))?;
        let o = &self.operating;
        let operating = OperatingPoint::new(o.p0, o.t0, o.pe).map_err(|e| field("operating", e.into()))?;
        let g = &self.geometry;
        let missing = |what: &str| UserError::new(format!("{source}: [geometry] {what}"));
        // Effective gaps as given, or from the drawing (docs/theory.md §13).
        let drawing = self.drawing(source)?;
        let gaps: Vec<f64> = match (&g.gaps, g.gap_inlet, g.gap_exit, &drawing) {
            (None, None, None, Some(d)) => d.fins.iter().map(|f| f.effective_gap).collect(),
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
        // Two fins at one radius are the paper's seal: validated as such
        // first, so its errors name gap_inlet and gap_exit.
        let straight = radii.iter().all(|&r| r == radii[0]);
        if gaps.len() == 2 && straight {
            SealGeometry::new(radii[0], g.pitch, heights[0], gaps[0], gaps[1]).map_err(|e| field("geometry", e))?;
        }
        // The geometry the kinematics of a rigid motion are read on.
        let kinematics = MultiGeometry::stepped(
            radii.clone(),
            g.pitch,
            heights.clone(),
            gaps.clone(),
            g.land.unwrap_or_default(),
            g.land_normals.clone(),
        )
        .map_err(|e| field("geometry", e))?;
        // Honeycomb cells in the land (docs/theory.md §15), the land's speed
        // from the machine's `[swirl]` as the file gave it (an edit's swirl
        // moves the gas, not the rotor).
        let machine_swirl = origin.as_ref().map_or(self.swirl.as_ref(), |o| o.swirl.as_ref());
        let kinematics = crate::honeycomb::with_cells(self.honeycomb.as_ref(), machine_swirl, kinematics, source)?;
        let base_dir = Path::new(source).parent().map(Path::to_path_buf).unwrap_or_default();
        let (mut modes, motions, input_files) = self.modes_of(source, &base_dir, &kinematics)?;
        let seal = Labyrinth::new(gas, operating, kinematics).map_err(|e| field("operating", e))?;
        let options = Options {
            exit_temperature: self.model.exit_temperature,
            throughflow_momentum: self.model.throughflow_momentum,
        };
        let structural_damping = self.structural_dampings(source, &modes)?;
        let torsion_centres: Vec<Option<f64>> = modes.iter().map(Mode::torsion_centre).collect();
        let rotations = torsion_centres.iter().all(Option::is_some);
        if let Some(d) = &drawing {
            modes = from_drawing_modes(&modes, &d.fins, &seal.fin_positions(), g.pitch, source)?;
        }
        let clearances: Option<Vec<f64>> = drawing.as_ref().map(|d| d.fins.iter().map(|f| f.clearance).collect());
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
            rotations,
            torsion_centres,
            motions,
            structural_damping,
            warnings: Vec::new(),
            input_files,
            origin: origin.unwrap_or_else(|| Arc::new(self.clone())),
            edits,
        };
        case.warnings = crate::validity::check(&case.seal, &case.modes, &case.source)?;
        case.warnings.extend(crate::honeycomb::warnings(
            case.seal.geometry(),
            case.swirl_stationary.is_some(),
            case.drawing.is_some(),
        ));
        // The Laby3 polynomial outside the w/c range it was fitted on (but
        // inside the limits where it still means something).
        if let (Some(d), true) =
            (&case.drawing, self.discharge.as_ref().is_none_or(|d| d.model == DischargeKind::Laby3))
            && let Some(w) = seal_flow::discharge::laby3_fit_warning(&d.fins)
        {
            case.warnings.push(w);
        }
        // A land normal whose radial part points away from the land's side
        // (absolute coordinates: n_r ≥ 0 toward a land outside, ≤ 0 inside)
        // turns the sign of that fin's gap change: most likely a normal
        // written toward +r for a land inside (docs/theory.md §14).
        if let Some(normals) = case.seal.geometry().land_normals() {
            let s = case.seal.geometry().land().sign();
            let away: Vec<String> = normals
                .iter()
                .enumerate()
                .filter(|(_, n)| s * n[1] < 0.0)
                .map(|(j, _)| format!("fin {}", j + 1))
                .collect();
            if !away.is_empty() {
                case.warnings.push(format!(
                    "[geometry] land_normals of {} point away from the land (land = \"{}\"): the normal goes from the tip toward its land in absolute (z, r), n_r {} 0, or a gap opens where it closes",
                    away.join(", "),
                    case.seal.geometry().land().name(),
                    if s > 0.0 { ">=" } else { "<=" }
                ));
            }
        }
        // Vermes' carry-over is a straight-through correlation: where the tip
        // radius steps by more than the next fin's clearance, the jet meets
        // the step instead of the next clearance (docs/theory.md §14). The
        // default leaves those fins without it; this warns where
        // `carry_over = "vermes"` forced it.
        if let Some(d) = &case.drawing {
            let geometry = case.seal.geometry();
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
                case.warnings.push(format!(
                    "[discharge] carry_over = vermes on a stepped seal: the tip radius steps by more than the clearance before {}, so the jet meets the step, not the next clearance, and Vermes' straight-through carry-over overstates the leakage (leave carry_over out: the default has none there)",
                    stepped.join(", ")
                ));
            }
            // Likewise where a fin faces a riser: the jet from upstream meets
            // the riser's face, not a clearance over a cylindrical land.
            let risers = broken(|b| b.riser);
            if !risers.is_empty() {
                case.warnings.push(format!(
                    "[discharge] carry_over = vermes where a fin faces a riser ({}): the jet from upstream meets the riser, not the next clearance over a cylindrical land, and Vermes' straight-through carry-over overstates the leakage (leave carry_over out: the default has none there)",
                    risers.join(", ")
                ));
            }
        }
        Ok(case)
    }

    /// The fins from the drawing: `[geometry] clearances` with `tip_width`
    /// or `tip_widths`, and `[discharge]`; `None` without clearances.
    fn drawing(&self, source: &str) -> Result<Option<seal_flow::discharge::Drawing>, UserError> {
        use seal_flow::discharge::{CarryOver, DischargeModel, Drawing};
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
        let model = if section.model == DischargeKind::Calibrated {
            if section.cd.is_some() || section.cd_scale.is_some() {
                return Err(err(
                    "[discharge] cd and cd_scale are for model = \"constant\" and \"laby3\": model = \"calibrated\" gives gaps, at_clearances and kappa".into(),
                ));
            }
            let list = |name: &str, v: &Option<Vec<f64>>| match v {
                Some(v) if v.len() == n => Ok(v.clone()),
                Some(v) => Err(err(format!(
                    "[discharge] {name} has {} values but the seal has {n} fins: one per fin",
                    v.len()
                ))),
                None => Err(err(format!("[discharge] model = \"calibrated\" needs {name} (one per fin)"))),
            };
            DischargeModel::Calibrated {
                gaps: list("gaps", &section.gaps)?,
                at_clearances: list("at_clearances", &section.at_clearances)?,
                kappa: list("kappa", &section.kappa)?,
            }
        } else {
            if section.gaps.is_some() || section.at_clearances.is_some() || section.kappa.is_some() {
                return Err(err(
                    "[discharge] gaps, at_clearances and kappa are for model = \"calibrated\" (measured gaps with their sensitivity)".into(),
                ));
            }
            let cd = match &section.cd {
                None => None,
                Some(v) => Some(v.to_vec(n).ok_or_else(|| {
                    err(format!(
                        "[discharge] cd has {} values but the seal has {n} fins: give one value for every fin or one per fin",
                        v.len()
                    ))
                })?),
            };
            let model =
                DischargeModel::from_name(section.model.name(), cd).map_err(|m| err(format!("[discharge] {m}")))?;
            match (model, section.cd_scale) {
                (m, None) => m,
                (DischargeModel::Laby3, Some(k)) => DischargeModel::ScaledLaby3(k),
                (_, Some(_)) => {
                    return Err(err(
                        "[discharge] cd_scale is a factor on the Laby3 C_d (model = \"laby3\"): with model = \"constant\" give the calibrated cd itself".into(),
                    ));
                }
            }
        };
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
        let radii = g.tip_radii.clone().unwrap_or_else(|| vec![g.radius.unwrap_or(0.0); n]);
        let per_fin: Vec<bool> = (0..n)
            .map(|j| match (carry, section.carry_over) {
                (CarryOver::None, _) => false,
                (CarryOver::Vermes, Some(_)) => true,
                (CarryOver::Vermes, None) => {
                    !jet_break(j, &radii, c[j], g.land_normals.as_deref(), g.land.unwrap_or_default()).any()
                }
            })
            .collect();
        Drawing::with_carry(c, &widths, g.pitch, model, carry, &per_fin).map(Some).map_err(|e| {
            if let FlowError::Correlation { fin, w_over_c, correlation, quantity, value, limit } = e {
                let (lo, hi) = seal_flow::discharge::LABY3_S_RANGE;
                let show = seal_flow::param::show_digits;
                return err(format!(
                    "[geometry] clearances: fin {fin} has w/c = {} (tip width {} m over clearance {} m), where the {correlation} correlation (fitted for w/c of order {lo}..{hi}) gives {quantity} = {}, which must be {limit}: it means nothing there; check the clearance and tip width, or give [discharge] model = \"constant\" with a C_d from CFD",
                    show(w_over_c, 5),
                    show(widths[fin - 1], 5),
                    show(c[fin - 1], 5),
                    show(value, 5)
                ));
            }
            let Some(p) = e.param() else { return err(e.to_string()) };
            match p.name {
                "carry_over" => {
                    // The first fin whose carry-over has no physical μ; p.value is its X.
                    let fin = (1..n)
                        .find(|&j| per_fin[j] && seal_flow::discharge::vermes((g.pitch - widths[j]) / c[j]).is_none())
                        .map_or(2, |j| j + 1);
                    err(format!(
                        "[discharge] carry_over = vermes: at fin {fin} X = (L - w)/c = {} gives alpha = 8.52/(X + 7.23) >= 1, which is not physical (X must exceed 1.29: a clearance well below the pitch); use carry_over = \"none\" or check clearances",
                        seal_flow::param::show_digits(p.value, 5)
                    ))
                }
                "cd" | "gaps" | "at_clearances" | "kappa" => err(param_message(&format!("[discharge] {}", p.name), p)),
                "tip_widths" if g.tip_width.is_some() => err(param_message("[geometry] tip_width", p)),
                name => err(param_message(&format!("[geometry] {name}"), p)),
            }
        })
    }

    /// Each mode's structural damping ratio ζ_s, in the order
    /// [`CaseFile::modes_of`] makes the modes; checked ≥ 0 with a modal
    /// inertia or mass to turn it into a net damping.
    fn structural_dampings(&self, source: &str, modes: &[Mode]) -> Result<Vec<Option<f64>>, UserError> {
        // Per mode its ζ_s and the [[modes]] entry it came from (0 for [mode]
        // and [fe]); the section's name is formed only for a message.
        let per_mode: Vec<(usize, Option<f64>)> = match (&self.mode, &self.modes, &self.fe) {
            (Some(m), _, _) => vec![(0, m.structural_damping); modes.len()],
            (None, Some(list), _) => list
                .iter()
                .enumerate()
                .flat_map(|(i, e)| std::iter::repeat_n((i, e.structural_damping), e.nd.to_vec().len()))
                .collect(),
            (None, None, Some(fe)) => vec![(0, fe.structural_damping); modes.len()],
            _ => vec![(0, None); modes.len()],
        };
        let section = |entry: usize| match (&self.mode, &self.modes, &self.fe) {
            (Some(_), _, _) => "[mode]".to_owned(),
            (None, Some(_), _) => format!("[[modes]] entry {}", entry + 1),
            (None, None, Some(_)) => "[fe]".to_owned(),
            _ => String::new(),
        };
        modes
            .iter()
            .zip(per_mode)
            .map(|(m, (entry, zeta))| match zeta {
                None => Ok(None),
                Some(z) if !(z.is_finite() && z >= 0.0) => Err(UserError::new(format!(
                    "{source}: {} structural_damping = {} is out of range: must be a finite damping ratio >= 0 (e.g. 0.002)",
                    section(entry),
                    seal_flow::param::show(z)
                ))),
                Some(_) if m.modal_inertia().is_none() => Err(UserError::new(format!(
                    "{source}: {} structural_damping needs the modal inertia or mass (modal_inertia in [mode], modal_mass in [[modes]] and [fe]) to compare with the aerodynamic damping",
                    section(entry)
                ))),
                Some(z) => Ok(Some(z)),
            })
            .collect()
    }

    /// The modes of `[mode]`, `[[modes]]` or `[fe]` (exactly one of them),
    /// with the rigid motion each was made from (docs/theory.md §14): a
    /// rotation of a stepped seal, or a `[[modes]] motion`, becomes the
    /// general shape `geometry`'s chord rule gives.
    fn modes_of(&self, source: &str, base_dir: &Path, geometry: &MultiGeometry) -> Result<ModesRead, UserError> {
        let fins = geometry.fins();
        let mut files = Vec::new();
        let err = |msg: String| UserError::new(format!("{source}: {msg}"));
        let by_chord = geometry.rotation_needs_centre_radius();
        let why = if geometry.is_straight() {
            "a land normal is not the radial one toward the land ([0, 1] for a land outside, [0, -1] inside, absolute (z, r)), so a rotation's gap changes depend"
        } else {
            "the tip radii differ, so a rotation's gap and area changes depend"
        };
        // A rotation about (z_c, r_c): kept as the torsion of §10 on a
        // straight seal with radial lands (r_c does not matter there),
        // turned into the chord rule's shape otherwise.
        let rotation = |section: &str, zc: f64, rc: Option<f64>| -> Result<Option<Motion>, UserError> {
            match (by_chord, rc) {
                (false, _) => Ok(None),
                (true, Some(rc)) => {
                    centre_radius(rc)
                        .map_err(|e| err(param_message(&format!("{section} torsion_centre_radius"), &e)))?;
                    Ok(Some(Motion::rotation_about(zc, rc)))
                }
                (true, None) => Err(err(format!(
                    "{section} torsion_centre_radius is missing: {why} on the centre's radius (m, absolute; docs/theory.md section 14)"
                ))),
            }
        };
        let mut motions = Vec::new();
        let lin = |section: &str, e: LinearError| match e.param() {
            Some(_) => err(UserError::from_library(&e, |name| format!("{section} {name}")).0),
            None => err(format!("{section}: {e}")),
        };
        // `field` names the value as the user wrote it ("[[modes]] entry 2 nd").
        let nd_of = |field: &str, nd: i64| nodal_diameter(field, nd).map_err(err);
        let mut modes = Vec::new();
        match (&self.mode, &self.modes, &self.fe) {
            (Some(m), None, None) => {
                if m.nodal_diameters.is_empty() {
                    return Err(err("[mode] nodal_diameters is empty: give at least one integer".into()));
                }
                let motion = rotation("[mode]", m.torsion_centre, m.torsion_centre_radius)?;
                for &nd in &m.nodal_diameters {
                    let nd = nd_of("[mode] nodal_diameters", nd)?;
                    let mode = match &motion {
                        None => Mode::new(m.frequency, nd, m.torsion_centre, m.amplitude, m.modal_inertia),
                        Some(mo) => geometry
                            .rigid_shape(mo)
                            .and_then(|s| Mode::general(m.frequency, nd, s, m.amplitude, m.modal_inertia)),
                    };
                    modes.push(mode.map_err(|e| lin("[mode]", e))?);
                    motions.push(motion);
                }
            }
            (None, Some(list), None) => {
                if list.is_empty() {
                    return Err(err("[[modes]] is empty: give at least one entry".into()));
                }
                for (i, e) in list.iter().enumerate() {
                    let section = format!("[[modes]] entry {}", i + 1);
                    let nds = e.nd.to_vec();
                    if nds.is_empty() {
                        return Err(err(format!("{section} nd is empty: give an integer or a list")));
                    }
                    let mut motion = None;
                    if e.torsion_centre_radius.is_some() && e.torsion_centre.is_none() {
                        return Err(err(format!(
                            "{section} torsion_centre_radius goes with torsion_centre (or give the centre in motion)"
                        )));
                    }
                    let shape = match (e.torsion_centre, &e.gap_change, &e.area_change, &e.motion) {
                        (Some(r), None, None, None) => {
                            motion = rotation(&section, r, e.torsion_centre_radius)?;
                            match &motion {
                                None => Shape::Torsion { centre: r },
                                Some(mo) => Shape::General(geometry.rigid_shape(mo).map_err(|x| lin(&section, x))?),
                            }
                        }
                        (None, None, None, Some(mo)) => {
                            let centre = match (mo.centre, mo.rotation) {
                                (Some(c), _) => {
                                    centre_radius(c[1]).map_err(|e| {
                                        err(format!(
                                            "{section} motion centre = [{}, {}]: r_c = {} is out of range: must be {}",
                                            seal_flow::param::show(c[0]),
                                            seal_flow::param::show(c[1]),
                                            seal_flow::param::show(c[1]),
                                            e.range
                                        ))
                                    })?;
                                    c
                                }
                                (None, 0.0) => [0.0, 0.0],
                                (None, _) => {
                                    return Err(err(format!(
                                        "{section} motion: a rotation needs centre = [z_c, r_c] (m: z from the seal midpoint, r absolute)"
                                    )));
                                }
                            };
                            let m = Motion { axial: mo.axial, radial: mo.radial, rotation: mo.rotation, centre };
                            let shape = geometry.rigid_shape(&m).map_err(|x| {
                                err(format!(
                                    "{section} motion {}",
                                    match x.param() {
                                        Some(p) if p.value == 0.0 => "moves no gap and no cavity wall: give axial (on a stepped seal), radial or rotation".to_owned(),
                                        _ => "must hold finite numbers (axial m, radial m, rotation rad, centre [m, m])".to_owned(),
                                    }
                                ))
                            })?;
                            motion = Some(m);
                            Shape::General(shape)
                        }
                        (None, _, _, Some(_)) | (Some(_), _, _, Some(_)) => {
                            return Err(err(format!(
                                "{section}: give one of torsion_centre, motion, or gap_change and area_change"
                            )));
                        }
                        (None, Some(g), Some(a), None) => {
                            let c = |v: &[[f64; 2]]| v.iter().map(|z| c64::new(z[0], z[1])).collect::<Vec<_>>();
                            if g.len() != fins {
                                return Err(err(format!(
                                    "{section} gap_change has {} values: the seal has {fins} fins (one [re, im] per fin)",
                                    g.len()
                                )));
                            }
                            if a.len() + 1 != fins {
                                return Err(err(format!(
                                    "{section} area_change has {} values: the seal has {} cavities (one [re, im] per cavity)",
                                    a.len(),
                                    fins - 1
                                )));
                            }
                            Shape::General(GeneralShape::new(c(g), c(a)).map_err(|e| lin(&section, e))?)
                        }
                        (Some(_), _, _, None) => {
                            return Err(err(format!(
                                "{section}: give either torsion_centre or gap_change and area_change, not both"
                            )));
                        }
                        _ => {
                            return Err(err(format!(
                                "{section}: give torsion_centre (m), motion = {{ axial, radial, rotation, centre }}, or gap_change and area_change together"
                            )));
                        }
                    };
                    for nd in nds {
                        let nd = nd_of(&format!("{section} nd"), nd)?;
                        let mode = match &shape {
                            Shape::Torsion { centre } => Mode::new(e.frequency, nd, *centre, e.amplitude, e.modal_mass),
                            Shape::General(g) => Mode::general(e.frequency, nd, g.clone(), e.amplitude, e.modal_mass),
                        }
                        .map_err(|x| lin(&section, x))?;
                        modes.push(mode);
                        motions.push(motion);
                    }
                }
            }
            (None, None, Some(fe)) => {
                let path = base_dir.join(&fe.modes_csv);
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| err(format!("[fe] modes_csv: cannot read '{}': {e}", path.display())))?;
                let csv_name = path.display().to_string();
                for (nd, f, shape) in crate::fe::parse_modes_csv(&text, &csv_name, fins)? {
                    let nd = nd_of(&format!("{csv_name}: nd"), nd)?;
                    modes.push(Mode::general(f, nd, shape, fe.amplitude, fe.modal_mass).map_err(|e| lin("[fe]", e))?);
                    motions.push(None);
                }
                files.push((csv_name, Arc::from(text)));
            }
            (None, None, None) => {
                return Err(err("missing modes: give [mode], [[modes]] or [fe] (see docs/theory.md §10)".into()));
            }
            _ => return Err(err("give only one of [mode], [[modes]] and [fe]".into())),
        }
        // Duplicates by sorting (no hashing per case); the first one in the
        // file's order is then named by the ordered scan.
        let any_duplicate = has_duplicates(&modes);
        let mut seen = std::collections::HashSet::new();
        for m in modes.iter().filter(|_| any_duplicate) {
            if !seen.insert((m.nodal_diameter(), m.frequency().to_bits())) {
                return Err(err(format!(
                    "duplicate mode: ND {} at {} Hz appears twice",
                    m.nodal_diameter(),
                    seal_flow::param::show(m.frequency())
                )));
            }
        }
        Ok((modes, motions, files))
    }
}

/// How the geometry breaks the jet arriving at a fin (docs/theory.md §14),
/// so that Vermes' straight-through carry-over does not hold there.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
struct JetBreak {
    /// The tip radius steps by more than the fin's clearance.
    step: bool,
    /// The fin faces a riser (its land normal is not the radial one).
    riser: bool,
}

impl JetBreak {
    fn any(self) -> bool {
        self.step || self.riser
    }
}

/// How the jet arriving at fin `j` (0-based; fin 0 sees the plenum) is
/// broken, for tip radii `radii`, the fin's clearance, the land normals as
/// given (or kept) and the land's side: the one rule of the stepped
/// carry-over default and of its warnings.
fn jet_break(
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

/// A rotation centre's absolute radius r_c, m: finite and ≥ 0 (the axis is
/// the smallest radius there is).
fn centre_radius(rc: f64) -> Result<f64, seal_flow::ParamError> {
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

/// Whether two modes share their ND and frequency (found by sorting).
fn has_duplicates(modes: &[Mode]) -> bool {
    let mut keys: Vec<(i32, u64)> = modes.iter().map(|m| (m.nodal_diameter(), m.frequency().to_bits())).collect();
    keys.sort_unstable();
    keys.windows(2).any(|w| w[0] == w[1])
}

impl Case {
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
        let first = self.motions.first().copied().flatten()?;
        let unit = |m: &Motion| m.axial == 0.0 && m.radial == 0.0 && m.rotation == 1.0;
        (self.seal.geometry().rotation_needs_centre_radius()
            && self.motions.iter().all(|m| m.is_some_and(|m| unit(&m) && m.centre[1] == first.centre[1])))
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
    /// let result = run::evaluate(&case, case.barotropy).unwrap();
    /// let worst = run::least_stable(&result).unwrap();
    /// assert_eq!(worst.nd, 6);
    /// assert!(worst.work_per_cycle > 0.0, "ND 6 flutters");
    /// ```
    pub fn load(path: Option<&Path>) -> Result<Self, UserError> {
        let (file, source) = CaseFile::load(path)?;
        file.validate(&source)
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

fn from_drawing_modes(
    modes: &[Mode],
    fins: &[seal_flow::discharge::FinDischarge],
    positions: &[f64],
    pitch: f64,
    source: &str,
) -> Result<Vec<Mode>, UserError> {
    modes
        .iter()
        .map(|m| drawn_mode(m, fins, positions, pitch).map_err(|e| UserError::new(format!("{source}: {e}"))))
        .collect()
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
