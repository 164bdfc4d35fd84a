//! Honeycomb lands (docs/theory.md §15): open cells in the land that hold
//! gas at their cavity's pressure but take no part in the through-flow or
//! the circumferential flow, so they act as a capacitance on each cavity.
//!
//! Cavity k's cells have the volume V_h,k = φ_open d_k 2πR̄_k L over the land
//! facing it, so their ratio to the cavity's volume V_k = 2πR̄_k s_k L is
//! φ_k = φ_open d_k/s_k ([`crate::MultiGeometry::cell_ratio`]). Compressed
//! polytropically (n = γ isentropic, the default; n = 1 isothermal), they
//! store ρ′_h/ρ = P/n, and cavity k's mass row gains
//! i Ω_k (ω_land,k/ω)(γ/n) φ_k P_k, with ω_land,k = ω − ND U_land,k/R̄_k the
//! frequency the land sees (U_land its circumferential speed relative to
//! the vibrating part; 0 when the land is part of it). The energy and
//! momentum rows do not change, nor does W (the cells move rigidly with
//! their land).

use crate::error::LinearError;
use seal_flow::ParamError;
use seal_flow::param::check;
use serde::{Deserialize, Serialize};

/// A cell volume at most this multiple of its cavity's is taken (beyond it
/// the cavity is a small appendix of the cells, not the cavity the model
/// describes).
pub const CELL_RATIO_MAX: f64 = 100.0;

/// How the gas in the cells is compressed (docs/theory.md §15).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CellProcess {
    /// n = γ: the thermal penetration depth sqrt(α/(πf)) (≈ 0.05 mm at
    /// 2.5 kHz) is far below a cell's size.
    #[default]
    Isentropic,
    /// n = 1: cells in thermal equilibrium with their walls.
    Isothermal,
}

impl CellProcess {
    /// The name a case file writes.
    pub fn name(self) -> &'static str {
        match self {
            CellProcess::Isentropic => "isentropic",
            CellProcess::Isothermal => "isothermal",
        }
    }

    /// γ/n: 1 for isentropic cells, γ for isothermal ones.
    #[inline]
    pub fn storage_factor(self, gamma: f64) -> f64 {
        match self {
            CellProcess::Isentropic => 1.0,
            CellProcess::Isothermal => gamma,
        }
    }
}

/// The honeycomb over a labyrinth's cavities: cell depth per cavity (0 for
/// a smooth land), the open-area fraction, the cells' process and the
/// land's circumferential speed relative to the vibrating part.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Honeycomb {
    /// d_k per cavity, m (0: a smooth land over that cavity).
    depths: Vec<f64>,
    /// φ_open in (0, 1].
    open_fraction: f64,
    /// Isentropic or isothermal cells.
    process: CellProcess,
    /// U_land,k per cavity, m/s, relative to the vibrating part, + toward
    /// +z; `None` where the case cannot know it (the solve then refuses
    /// ND ≠ 0, where it matters).
    land_speed: Option<Vec<f64>>,
}

impl Honeycomb {
    /// Validates the cells: depths finite and ≥ 0, an open fraction in
    /// (0, 1], land speeds finite and as many as the depths (`None`: not
    /// known, which only ND = 0 can do without).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `cell_depth`, `open_fraction` or
    /// `land_speed`.
    ///
    /// # Examples
    /// ```
    /// use seal_linear::{CellProcess, Honeycomb};
    /// let h = Honeycomb::new(vec![3e-3, 0.0, 3e-3], 0.88, CellProcess::Isentropic, Some(vec![0.0; 3])).unwrap();
    /// assert_eq!(h.depths()[1], 0.0);
    /// assert!(Honeycomb::new(vec![-1e-3], 0.88, CellProcess::Isentropic, None).is_err());
    /// assert!(Honeycomb::new(vec![1e-3], 1.2, CellProcess::Isentropic, None).is_err());
    /// ```
    pub fn new(
        depths: Vec<f64>,
        open_fraction: f64,
        process: CellProcess,
        land_speed: Option<Vec<f64>>,
    ) -> Result<Self, LinearError> {
        for &d in &depths {
            check::at_least("cell_depth", d, 0.0, "finite and >= 0 m (0 for a smooth land over a cavity)")?;
        }
        let phi = check::finite("open_fraction", open_fraction)?;
        if phi <= 0.0 || phi > 1.0 {
            return Err(ParamError { name: "open_fraction", value: phi, range: "in (0, 1]" }.into());
        }
        if let Some(speeds) = &land_speed {
            check::count("land_speed", speeds.len(), depths.len(), "one value per cavity")?;
            for &u in speeds {
                check::finite("land_speed", u)?;
            }
        }
        Ok(Self { depths, open_fraction: phi, process, land_speed })
    }

    /// The open-area fraction (1 − t/D)² of hexagonal cells of size D
    /// (across flats) with foil thickness t, both in m.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `cell_size` (positive, finite) or
    /// `foil_thickness` (≥ 0 and below the cell size).
    ///
    /// # Examples
    /// ```
    /// let phi = seal_linear::Honeycomb::open_fraction_of(1.6e-3, 0.1e-3).unwrap();
    /// assert!((phi - (1.5f64 / 1.6).powi(2)).abs() < 1e-15);
    /// ```
    pub fn open_fraction_of(cell_size: f64, foil_thickness: f64) -> Result<f64, LinearError> {
        let d = check::positive("cell_size", cell_size)?;
        let t = check::at_least("foil_thickness", foil_thickness, 0.0, "finite, >= 0 m and below cell_size")?;
        if t >= d {
            return Err(ParamError {
                name: "foil_thickness",
                value: t,
                range: "below cell_size (the cells must be open)",
            }
            .into());
        }
        let open = 1.0 - t / d;
        Ok(open * open)
    }

    /// The cell depth d_k of every cavity, m.
    #[inline]
    pub fn depths(&self) -> &[f64] {
        &self.depths
    }

    /// φ_open.
    #[inline]
    pub fn open_fraction(&self) -> f64 {
        self.open_fraction
    }

    /// The cells' process.
    #[inline]
    pub fn process(&self) -> CellProcess {
        self.process
    }

    /// U_land,k of every cavity, m/s relative to the vibrating part;
    /// `None` when not known.
    #[inline]
    pub fn land_speed(&self) -> Option<&[f64]> {
        self.land_speed.as_deref()
    }

    /// Whether any cavity has cells (a depth above 0).
    pub fn any(&self) -> bool {
        self.depths.iter().any(|&d| d > 0.0)
    }
}
