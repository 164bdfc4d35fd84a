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
//! # and optionally heights = [s1, ..., s(N-1)] (m) instead of height
//! [mode]
//! frequency = 2450.0   # Hz
//! torsion_centre = 3.95e-3   # m from the cavity midpoint, + toward the low-pressure side
//! nodal_diameters = [0, 1, 2]
//! amplitude = 1e-3     # rad, optional
//! modal_inertia = 0.05 # kg m², optional
//! [model]      # optional
//! barotropy = "ho"     # "ho" | "cv" | "isothermal"
//! exit_temperature = false
//! throughflow_momentum = false
//! ```

use crate::error::{UserError, param_message};
use seal_flow::{FlowError, Gas, OperatingPoint};
use seal_linear::{Barotropy, LinearError, Mode, MultiGeometry, MultiSeal, Options, Seal, SealGeometry};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The embedded default case, modelled on the paper's validation seal
/// (Fig. 10): π_T = 2, L/s = 1.58, H/s = 0.02, γ = 1.4, Ω ≈ 22, ND 0–20.
pub const DEFAULT_CASE: &str = include_str!("../../../examples/paper-fig10.toml");
/// The name the default case is reported under.
pub const DEFAULT_CASE_NAME: &str = "embedded default (examples/paper-fig10.toml)";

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
    1.4
}
fn default_r_gas() -> f64 {
    287.05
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
    /// Seal radius, m.
    pub radius: f64,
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
}

/// `[mode]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModeSection {
    /// Frequency, Hz.
    pub frequency: f64,
    /// Torsion-centre offset from the cavity midpoint, m (+ toward the LPS).
    pub torsion_centre: f64,
    /// Nodal diameters, integers ≥ 0.
    pub nodal_diameters: Vec<i64>,
    /// Rotation amplitude, rad.
    #[serde(default = "default_amplitude")]
    pub amplitude: f64,
    /// Modal inertia about the torsion centre, kg·m².
    #[serde(default)]
    pub modal_inertia: Option<f64>,
}

/// `[model]`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSection {
    /// Barotropy: "ho", "cv" or "isothermal".
    #[serde(default = "default_barotropy")]
    pub barotropy: Barotropy,
    /// Exit-temperature coupling (MODEL.md §3).
    #[serde(default)]
    pub exit_temperature: bool,
    /// Through-flow momentum exchange (MODEL.md §7).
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
    /// `[mode]`.
    pub mode: ModeSection,
    /// `[model]`.
    #[serde(default)]
    pub model: ModelSection,
}

/// The seal of a case: the paper's two-fin seal, or N ≥ 3 fins.
#[derive(Debug, Clone)]
pub enum CaseSeal {
    /// Two fins (MODEL.md §1–§5).
    Two(Seal),
    /// N ≥ 3 fins (MODEL.md §8).
    Multi(MultiSeal),
}

/// A validated case: the seal with its steady state, the modes and the model.
#[derive(Debug, Clone)]
pub struct Case {
    /// Where it came from (a path, or the embedded default).
    pub source: String,
    /// The seal.
    pub seal: CaseSeal,
    /// One mode per nodal diameter, in the file's order.
    pub modes: Vec<Mode>,
    /// Barotropy of the case's model.
    pub barotropy: Barotropy,
    /// Options of the case's model.
    pub options: Options,
}

/// The largest nodal diameter accepted.
pub const MAX_ND: i64 = 100_000;

fn offset_to_line(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

impl CaseFile {
    /// Parses TOML, or JSON when `source` ends in `.json`.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the file, the line and the field.
    pub fn parse(text: &str, source: &str) -> Result<Self, UserError> {
        if source.ends_with(".json") {
            serde_json::from_str(text).map_err(|e| UserError::new(format!("{source}: {e}")))
        } else {
            toml::from_str(text).map_err(|e| {
                let line = e.span().map(|s| format!(":{}", offset_to_line(text, s.start))).unwrap_or_default();
                UserError::new(format!("{source}{line}: {}", e.message()))
            })
        }
    }

    /// Validates every field and solves the steady state.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the file, the field and its range.
    pub fn validate(&self, source: &str) -> Result<Case, UserError> {
        let field = |section: &str, e: LinearError| -> UserError {
            match e {
                LinearError::Param(p) | LinearError::Flow(FlowError::Param(p)) => {
                    UserError::new(format!("{source}: {}", param_message(&format!("[{section}] {}", p.name), &p)))
                }
                LinearError::Flow(FlowError::NoForwardFlow { p0, pe }) => UserError::new(format!(
                    "{source}: [operating] pe = {pe} Pa is out of range: must be below p0 = {p0} Pa (forward flow)"
                )),
                other => UserError::new(format!("{source}: {other}")),
            }
        };
        let gas = Gas::new(self.gas.gamma, self.gas.r_gas).map_err(|e| field("gas", e.into()))?;
        let o = &self.operating;
        let operating = OperatingPoint::new(o.p0, o.t0, o.pe).map_err(|e| field("operating", e.into()))?;
        let g = &self.geometry;
        let missing = |what: &str| UserError::new(format!("{source}: [geometry] {what}"));
        let gaps: Vec<f64> = match (&g.gaps, g.gap_inlet, g.gap_exit) {
            (Some(v), None, None) => v.clone(),
            (None, Some(a), Some(b)) => vec![a, b],
            (Some(_), _, _) => {
                return Err(missing("gaps = [...] replaces gap_inlet and gap_exit: give one form, not both"));
            }
            _ => return Err(missing("missing field: give gap_inlet and gap_exit (m), or gaps = [H1, ..., HN] (m)")),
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
        let m = &self.mode;
        if m.nodal_diameters.is_empty() {
            return Err(UserError::new(format!(
                "{source}: [mode] nodal_diameters is empty: give at least one integer >= 0"
            )));
        }
        let mut modes = Vec::with_capacity(m.nodal_diameters.len());
        for &nd in &m.nodal_diameters {
            if !(0..=MAX_ND).contains(&nd) {
                return Err(UserError::new(format!(
                    "{source}: [mode] nodal_diameters contains {nd}: each must be an integer >= 0 (and at most {MAX_ND})"
                )));
            }
            let nd = u32::try_from(nd).expect("checked range");
            modes.push(
                Mode::new(m.frequency, nd, m.torsion_centre, m.amplitude, m.modal_inertia)
                    .map_err(|e| field("mode", e))?,
            );
        }
        let seal = if gaps.len() == 2 {
            let geometry =
                SealGeometry::new(g.radius, g.pitch, heights[0], gaps[0], gaps[1]).map_err(|e| field("geometry", e))?;
            CaseSeal::Two(Seal::new(gas, operating, geometry).map_err(|e| field("operating", e))?)
        } else {
            let geometry = MultiGeometry::new(g.radius, g.pitch, heights, gaps).map_err(|e| field("geometry", e))?;
            CaseSeal::Multi(MultiSeal::new(gas, operating, geometry).map_err(|e| field("operating", e))?)
        };
        let options = Options {
            exit_temperature: self.model.exit_temperature,
            throughflow_momentum: self.model.throughflow_momentum,
        };
        Ok(Case { source: source.to_owned(), seal, modes, barotropy: self.model.barotropy, options })
    }
}

impl Case {
    /// Loads a case from `path`, or the embedded default when `None`.
    ///
    /// # Errors
    /// A one-line [`UserError`] for a missing or malformed file or an invalid value.
    pub fn load(path: Option<&Path>) -> Result<Self, UserError> {
        match path {
            None => CaseFile::parse(DEFAULT_CASE, DEFAULT_CASE_NAME)?.validate(DEFAULT_CASE_NAME),
            Some(p) => {
                let source = p.display().to_string();
                let text = std::fs::read_to_string(p)
                    .map_err(|e| UserError::new(format!("cannot read case file '{source}': {e}")))?;
                CaseFile::parse(&text, &source)?.validate(&source)
            }
        }
    }
}
