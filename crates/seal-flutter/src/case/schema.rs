//! The case file's sections as TOML gives them, before validation: one
//! serde type per section, unknown keys refused.

pub use seal_flow::swirl::FinsOn;
use seal_linear::Barotropy;
use serde::{Deserialize, Serialize};

mod values;
pub use values::{OneOrMany, OneOrManyF64, PerCavity};

/// `[gas]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GasSection {
    /// Heat-capacity ratio γ.
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Specific gas constant, J/(kg·K).
    #[serde(default = "default_r_gas")]
    pub r_gas: f64,
}

fn default_gamma() -> f64 {
    seal_flow::AIR_GAMMA
}
fn default_r_gas() -> f64 {
    seal_flow::AIR_R_GAS
}
fn default_amplitude() -> f64 {
    1e-3
}

impl Default for GasSection {
    fn default() -> Self {
        Self { gamma: default_gamma(), r_gas: default_r_gas() }
    }
}

/// `[operating]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OperatingSection {
    /// Supply total pressure, Pa.
    pub p0: f64,
    /// Supply total temperature, K.
    pub t0: f64,
    /// Exit static pressure, Pa.
    pub pe: f64,
}

/// `[geometry]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySection {
    /// Seal radius, m (a straight seal; or give `tip_radii`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Tip radius of every fin, m (a stepped seal, docs/theory.md §14;
    /// instead of `radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_radii: Option<Vec<f64>>,
    /// The side of the land: "outside" (default; the land radially outside
    /// the tips) or "inside".
    #[serde(default, deserialize_with = "values::land", skip_serializing_if = "Option::is_none")]
    pub land: Option<seal_linear::Land>,
    /// Per fin [n_z, n_r]: the normal from the tip toward its land, in
    /// absolute (z, r) (default: the cylinder facing the tip, [0, 1] for a
    /// land outside, [0, −1] inside; [±1, 0] for a fin facing a riser).
    #[serde(default, deserialize_with = "values::normals", skip_serializing_if = "Option::is_none")]
    pub land_normals: Option<Vec<[f64; 2]>>,
    /// Fin pitch L, m.
    pub pitch: f64,
    /// Cavity height s (every cavity), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Per-cavity heights s_k (N − 1 values), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heights: Option<Vec<f64>>,
    /// Effective inlet gap (two fins), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap_inlet: Option<f64>,
    /// Effective exit gap (two fins), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap_exit: Option<f64>,
    /// Effective gaps of N fins, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gaps: Option<Vec<f64>>,
    /// Geometric radial clearances of N fins from the drawing, m (instead of
    /// the effective gaps; docs/theory.md §13).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clearances: Option<Vec<f64>>,
    /// Fin tip width (every fin), m, with `clearances`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_width: Option<f64>,
    /// Per-fin tip widths, m, with `clearances`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_widths: Option<Vec<f64>>,
}

impl GeometrySection {
    /// Multiplies every fin's gap by `factor`: the effective gaps, or the
    /// clearances from the drawing (whose C_d, μ and κ then follow).
    pub fn scale_gaps(&mut self, factor: f64) {
        for j in 1..=self.fins() {
            self.scale_gap(j, factor);
        }
    }

    /// Multiplies fin `j`'s (1-based) gap or clearance by `factor`.
    pub fn scale_gap(&mut self, j: usize, factor: f64) {
        let one = |v: &mut Option<Vec<f64>>| {
            if let Some(h) = v.as_mut().and_then(|v| v.get_mut(j - 1)) {
                *h *= factor;
            }
        };
        one(&mut self.gaps);
        one(&mut self.clearances);
        match j {
            1 => self.gap_inlet = self.gap_inlet.map(|h| h * factor),
            2 => self.gap_exit = self.gap_exit.map(|h| h * factor),
            _ => {}
        }
    }

    /// The number of fins the section lists (2 for gap_inlet/gap_exit).
    pub fn fins(&self) -> usize {
        self.gaps.as_ref().or(self.clearances.as_ref()).map_or(2, Vec::len)
    }
}

/// `[discharge]`: how `[geometry] clearances` become effective gaps
/// (docs/theory.md §13).
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DischargeSection {
    /// `"laby3"` (default), `"constant"` or `"calibrated"`.
    #[serde(default)]
    pub model: DischargeKind,
    /// C_d for `"constant"`: one value or one per fin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<OneOrManyF64>,
    /// `"vermes"` (default; none for interlocking fins) or `"none"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub carry_over: Option<seal_flow::discharge::CarryOver>,
    /// A factor on the Laby3 C_d (`model = "laby3"`), as `calibrate` fits
    /// it (docs/theory.md §16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cd_scale: Option<f64>,
    /// Measured effective gaps per fin for `"calibrated"`, m, at
    /// `at_clearances`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gaps: Option<Vec<f64>>,
    /// The clearances per fin the `gaps` were measured at, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_clearances: Option<Vec<f64>>,
    /// κ = d ln H/d ln c per fin for `"calibrated"`: H = gaps (c/at_clearances)^κ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kappa: Option<Vec<f64>>,
}

/// `[discharge] model`: how C_d is found (docs/theory.md §13), read by
/// serde straight into seal-flow's enum.
pub use seal_flow::discharge::DischargeKind;

/// `[honeycomb]`: open cells in the land over the cavities
/// (docs/theory.md §15).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct HoneycombSection {
    /// Cell depth d, m: one value for every cavity or one per cavity (0 for
    /// a smooth land over a cavity).
    pub cell_depth: PerCavity,
    /// The open-area fraction φ_open in (0, 1]; or give `cell_size` and
    /// `foil_thickness`.
    pub open_fraction: Option<f64>,
    /// Cell size across flats D, m (with `foil_thickness`: φ_open = (1 − t/D)²).
    pub cell_size: Option<f64>,
    /// Foil thickness t, m.
    pub foil_thickness: Option<f64>,
    /// "isentropic" (default) | "isothermal".
    pub cell_process: Option<seal_linear::CellProcess>,
    /// The land's circumferential speed relative to the vibrating part, m/s
    /// (+ toward +z; one value or one per cavity); by default from
    /// `[swirl]`'s rotor_speed, fins_on and vibrating, 0 without `[swirl]`.
    pub land_speed: Option<PerCavity>,
}

/// `[mode]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModeSection {
    /// Frequency, Hz.
    pub frequency: f64,
    /// Torsion-centre offset from the cavity midpoint, m (+ toward the LPS).
    pub torsion_centre: f64,
    /// Nodal diameters, signed integers (ND > 0 travels toward +z).
    pub nodal_diameters: Vec<i64>,
    /// Rotation amplitude, rad.
    #[serde(default = "default_amplitude")]
    pub amplitude: f64,
    /// The torsion centre's radius r_c, m (absolute): needed when the tip
    /// radii differ (docs/theory.md §14).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torsion_centre_radius: Option<f64>,
    /// Modal inertia about the torsion centre, kg·m².
    #[serde(default)]
    pub modal_inertia: Option<f64>,
    /// The structure's own damping ratio ζ_s ≥ 0 (needs `modal_inertia`):
    /// adds to the aerodynamic ζ in `net_damping_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_damping: Option<f64>,
}

/// `[model]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSection {
    /// Barotropy: "ho", "cv" or "isothermal".
    #[serde(default = "default_barotropy")]
    pub barotropy: Barotropy,
    /// Exit-temperature coupling (docs/theory.md §3).
    #[serde(default)]
    pub exit_temperature: bool,
    /// Through-flow momentum exchange (docs/theory.md §7).
    #[serde(default)]
    pub throughflow_momentum: bool,
}

fn default_barotropy() -> Barotropy {
    Barotropy::HigherOrder
}

impl Default for ModelSection {
    fn default() -> Self {
        Self { barotropy: default_barotropy(), exit_temperature: false, throughflow_momentum: false }
    }
}

/// One `[[modes]]` entry: NDs with their own frequency and shape (docs/theory.md §10).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModesEntry {
    /// Signed nodal diameters of this entry.
    pub nd: OneOrMany,
    /// Frequency, Hz.
    pub frequency: f64,
    /// Torsion centre, m (+ toward the low-pressure side); or give a shape.
    #[serde(default)]
    pub torsion_centre: Option<f64>,
    /// The torsion centre's radius r_c, m (absolute; stepped seals, docs/theory.md §14).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torsion_centre_radius: Option<f64>,
    /// A rigid motion of the fin carrier per unit modal amplitude (docs/theory.md §14).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionEntry>,
    /// Per fin [re, im] gap change, m per unit modal amplitude (+ opening).
    #[serde(default, deserialize_with = "values::pairs")]
    pub gap_change: Option<Vec<[f64; 2]>>,
    /// Per cavity [re, im] area change, m²/m per unit modal amplitude (+ growing).
    #[serde(default, deserialize_with = "values::pairs")]
    pub area_change: Option<Vec<[f64; 2]>>,
    /// Modal amplitude (rad for a torsion centre).
    #[serde(default = "default_amplitude")]
    pub amplitude: f64,
    /// Generalised modal mass (kg m² for torsion), for the damping ratio.
    #[serde(default)]
    pub modal_mass: Option<f64>,
    /// The structure's own damping ratio ζ_s ≥ 0 (needs `modal_mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_damping: Option<f64>,
}

/// `motion = { axial, radial, rotation, centre = [z_c, r_c] }` of a
/// `[[modes]]` entry: per unit modal amplitude, m, m and rad; omitted
/// entries are 0; `centre` (m: z from the seal midpoint, r absolute) is
/// needed with a rotation.
#[derive(Debug, Clone, Copy, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MotionEntry {
    /// Axial translation u_z, m (+ toward the low-pressure side).
    #[serde(default)]
    pub axial: f64,
    /// Radial translation u_r, m (+ outward).
    #[serde(default)]
    pub radial: f64,
    /// Rotation θ, rad (+ as the torsion of docs/theory.md §10).
    #[serde(default)]
    pub rotation: f64,
    /// Centre of the rotation (z_c, r_c), m.
    #[serde(default, deserialize_with = "values::pair", skip_serializing_if = "Option::is_none")]
    pub centre: Option<[f64; 2]>,
}

/// `[fe]`: modes imported from a finite-element post-processor's CSV.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FeSection {
    /// CSV with columns `nd,frequency_hz,kind,index,re,im`, relative to the case file.
    pub modes_csv: String,
    /// Modal amplitude of every mode.
    #[serde(default = "default_amplitude")]
    pub amplitude: f64,
    /// Generalised modal mass of every mode, for the damping ratio.
    #[serde(default)]
    pub modal_mass: Option<f64>,
    /// The structure's own damping ratio ζ_s ≥ 0 of every mode (needs `modal_mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_damping: Option<f64>,
}

/// The part whose mode is given: it sets the frame the swirl is relative to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Vibrating {
    /// The rotor (a rotating seal's FE model).
    Rotor,
    /// The stator (a static seal's FE model).
    Stator,
}

/// `[swirl]`: the cavities' mean swirl (docs/theory.md §9).
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct SwirlSection {
    /// m/s, every cavity, relative to the vibrating part, + toward +z.
    pub cavity: Option<f64>,
    /// m/s, one value per cavity, relative to the vibrating part.
    pub cavities: Option<Vec<f64>>,
    /// rad/s, + toward +z: estimate the swirl from the machine.
    pub rotor_speed: Option<f64>,
    /// Pre-swirl / (rotor_speed · radius): the swirl entering cavity 1, at
    /// cavity 1's mean radius R̄_1 for a stepped seal (docs/theory.md §14).
    pub inlet_ratio: Option<f64>,
    /// "rotor" | "stator" | "interlocking".
    pub fins_on: Option<FinsOn>,
    /// "rotor" | "stator": the part whose mode is given (sets the frame).
    pub vibrating: Option<Vibrating>,
    /// Pa s; Sutherland's law for air when absent.
    pub viscosity: Option<f64>,
}

/// A case file as written.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// `[gas]`.
    #[serde(default)]
    pub gas: GasSection,
    /// `[operating]`.
    pub operating: OperatingSection,
    /// `[geometry]`.
    pub geometry: GeometrySection,
    /// `[mode]`: one frequency and torsion centre for a list of NDs.
    #[serde(default)]
    pub mode: Option<ModeSection>,
    /// `[[modes]]`: entries with their own frequency and shape.
    #[serde(default)]
    pub modes: Option<Vec<ModesEntry>>,
    /// `[fe]`: modes from a CSV.
    #[serde(default)]
    pub fe: Option<FeSection>,
    /// `[model]`.
    #[serde(default)]
    pub model: ModelSection,
    /// `[swirl]`.
    #[serde(default)]
    pub swirl: Option<SwirlSection>,
    /// `[discharge]`: C_d and carry-over of `[geometry] clearances`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub discharge: Option<DischargeSection>,
    /// Honeycomb cells in the land (docs/theory.md §15).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub honeycomb: Option<HoneycombSection>,
    /// `[sweep]`: an operating line evaluated point by point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepSection>,
    /// `[uncertainty]`: distributions of uncertain inputs, for `run --samples`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<UncertaintySection>,
}

/// One ND's frequencies along the sweep.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CampbellLine {
    /// Nodal diameter (signed).
    pub nd: i64,
    /// Frequency at every point, Hz.
    pub frequency: Vec<f64>,
}

/// `[sweep]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSection {
    /// "rpm" (the default) or "rad/s".
    #[serde(default)]
    pub speed_unit: SpeedUnit,
    /// Rotor speed at every point.
    pub speed: Vec<f64>,
    /// Supply total pressure per point, Pa.
    #[serde(default)]
    pub p0: Option<Vec<f64>>,
    /// Exit static pressure per point, Pa.
    #[serde(default)]
    pub pe: Option<Vec<f64>>,
    /// Supply total temperature per point, K.
    #[serde(default)]
    pub t0: Option<Vec<f64>>,
    /// Factor on every gap per point.
    #[serde(default)]
    pub clearance_factor: Option<Vec<f64>>,
    /// Uniform cavity swirl per point, m/s relative to the vibrating part.
    #[serde(default)]
    pub swirl: Option<Vec<f64>>,
    /// Frequencies per ND and point, Hz.
    #[serde(default)]
    pub campbell: Option<Vec<CampbellLine>>,
}

/// The unit of a sweep's rotor speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Deserialize, Serialize)]
pub enum SpeedUnit {
    /// Revolutions per minute.
    #[default]
    #[serde(rename = "rpm")]
    Rpm,
    /// Radians per second.
    #[serde(rename = "rad/s")]
    RadPerSecond,
}

/// A distribution of one uncertain input.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(tag = "dist", rename_all = "lowercase", deny_unknown_fields)]
pub enum Dist {
    /// Normal with `mean` and standard deviation `sd` (> 0).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation, > 0.
        sd: f64,
    },
    /// Uniform on `low` < `high`.
    Uniform {
        /// Lower end.
        low: f64,
        /// Upper end.
        high: f64,
    },
    /// Log-normal with `median` (> 0) and log standard deviation `sigma` (> 0).
    Lognormal {
        /// Median, > 0.
        median: f64,
        /// Standard deviation of the logarithm, > 0.
        sigma: f64,
    },
}

/// `[uncertainty]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct UncertaintySection {
    /// Multiplies every gap.
    pub gap_factor: Option<Dist>,
    /// One factor per fin, fin 1 (high-pressure side) first: multiplies that
    /// fin's gap (on top of `gap_factor`).
    pub gap_factors: Option<Vec<Dist>>,
    /// Supply total pressure, Pa.
    pub p0: Option<Dist>,
    /// Exit static pressure, Pa.
    pub pe: Option<Dist>,
    /// Supply total temperature, K.
    pub t0: Option<Dist>,
    /// Uniform cavity swirl relative to the vibrating part, m/s.
    pub swirl: Option<Dist>,
    /// Frequency of every mode, Hz.
    pub frequency: Option<Dist>,
    /// Torsion centre of every rigid rotation, m.
    pub torsion_centre: Option<Dist>,
    /// The radius r_c of every rotation's centre, m (a stepped seal,
    /// docs/theory.md §14).
    pub torsion_centre_radius: Option<Dist>,
    /// Multiplies every `[honeycomb] cell_depth` (docs/theory.md §15).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cell_depth_factor: Option<Dist>,
    /// `[honeycomb] open_fraction`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub open_fraction: Option<Dist>,
}
