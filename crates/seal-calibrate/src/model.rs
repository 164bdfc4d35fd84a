//! The forward model: parameters → effective gaps → the steady state's
//! leakage and cavity pressures.

use crate::{CalibrationError, Point};
use seal_flow::discharge::{laby3, vermes};
use seal_flow::{FlowError, Gas, OperatingPoint, ParamError, SteadyLabyrinth};

/// The seal the data were taken on: the gas and the fins' tip radii
/// (straight: all R; stepped: the flow through fin j is 2πR_j H_j,
/// docs/theory.md §14).
#[derive(Debug, Clone, PartialEq)]
pub struct Forward {
    gas: Gas,
    tip_radii: Vec<f64>,
    radius: f64,
}

impl Forward {
    /// `fins` fins at one radius `radius` (m).
    pub fn straight(gas: Gas, radius: f64, fins: usize) -> Self {
        Forward { gas, tip_radii: vec![radius; fins], radius }
    }

    /// Fins at their own tip radii (m); the reference radius is their mean,
    /// as `seal_linear::MultiGeometry::stepped` takes it.
    pub fn stepped(gas: Gas, tip_radii: Vec<f64>) -> Self {
        let radius = tip_radii.iter().sum::<f64>() / tip_radii.len() as f64;
        Forward { gas, tip_radii, radius }
    }

    /// The number of fins.
    pub fn fins(&self) -> usize {
        self.tip_radii.len()
    }

    /// The gas.
    pub fn gas(&self) -> &Gas {
        &self.gas
    }

    /// Fin j's tip radius R_j, m (0-based).
    pub fn tip_radius(&self, j: usize) -> f64 {
        self.tip_radii[j]
    }

    /// (ṁ in kg/s, p_1 … p_{N−1} in Pa) of effective gaps `gaps` (m) at
    /// (p0, t0, pe).
    ///
    /// # Errors
    /// The steady state's [`FlowError`].
    pub fn solve(&self, p0: f64, t0: f64, pe: f64, gaps: &[f64]) -> Result<(f64, Vec<f64>), FlowError> {
        let op = OperatingPoint::new(p0, t0, pe)?;
        let weighted: Vec<f64> = gaps.iter().zip(&self.tip_radii).map(|(h, r)| h * r / self.radius).collect();
        let s = SteadyLabyrinth::solve(&self.gas, &op, &weighted, self.radius)?;
        Ok((s.m_dot, s.cavity_pressures))
    }
}

/// The drawing's fins: clearances, tip widths, the pitch and which fins
/// have Vermes' carry-over (docs/theory.md §13).
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    /// Clearances c_j, m (a point's own set replaces them).
    pub clearances: Vec<f64>,
    /// Tip widths w_j, m.
    pub tip_widths: Vec<f64>,
    /// Pitch L, m.
    pub pitch: f64,
    /// Fin j has carry-over (never fin 1).
    pub carry_over: Vec<bool>,
}

impl Drawn {
    /// μ_j at clearance `c` (1 without carry-over).
    fn mu(&self, j: usize, c: f64) -> Result<f64, FlowError> {
        if j == 0 || !self.carry_over[j] {
            return Ok(1.0);
        }
        let x = (self.pitch - self.tip_widths[j]) / c;
        vermes(x).map(|(mu, _)| mu).ok_or_else(|| {
            ParamError { name: "carry_over", value: x, range: "X = (L - w)/c above 1.29 (Vermes)" }.into()
        })
    }
}

/// C_d of fin j at clearance c.
type CdOf<'a> = Box<dyn Fn(usize, f64) -> f64 + 'a>;

/// What the data are fitted with (every parameter positive, fitted as its
/// logarithm).
#[derive(Debug, Clone, PartialEq)]
pub enum Unknowns {
    /// The effective gap H_j of every fin, m (one clearance set).
    Gaps,
    /// A constant C_d per fin, H_j = C_d,j μ_j(c) c (μ by Vermes where the
    /// fin has carry-over).
    ConstantCd(Drawn),
    /// One scale s on the Laby3 C_d: H_j = s C_d,Laby3(w_j/c) μ_j(c) c.
    Laby3Scale(Drawn),
    /// C_d per fin and a factor m_j on μ per fin apart: never identifiable
    /// (H = C_d μ c), kept so that asking for it is told so.
    CdAndMu(Drawn),
}

impl Unknowns {
    /// The number of parameters for `fins` fins.
    pub fn count(&self, fins: usize) -> usize {
        match self {
            Unknowns::Gaps | Unknowns::ConstantCd(_) => fins,
            Unknowns::Laby3Scale(_) => 1,
            Unknowns::CdAndMu(_) => 2 * fins,
        }
    }

    /// The parameters' names: `H1` …, `Cd1` …, `cd_scale`, `Cd1` … `mu1` ….
    pub fn names(&self, fins: usize) -> Vec<String> {
        let each = |p: &'static str| (1..=fins).map(move |j| format!("{p}{j}"));
        match self {
            Unknowns::Gaps => each("H").collect(),
            Unknowns::ConstantCd(_) => each("Cd").collect(),
            Unknowns::Laby3Scale(_) => vec!["cd_scale".into()],
            Unknowns::CdAndMu(_) => each("Cd").chain(each("mu")).collect(),
        }
    }

    /// The effective gaps at `point` of parameters `x` (values, not logs).
    ///
    /// # Errors
    /// A clearance outside the correlations (Vermes' X below 1.29).
    pub fn gaps(&self, x: &[f64], point: &Point) -> Result<Vec<f64>, CalibrationError> {
        // C_d of fin j at clearance c, and the drawing.
        let (drawn, cd): (&Drawn, CdOf<'_>) = match self {
            Unknowns::Gaps => return Ok(x.to_vec()),
            Unknowns::ConstantCd(d) => (d, Box::new(|j, _| x[j])),
            Unknowns::Laby3Scale(d) => (d, Box::new(|j, c| x[0] * laby3(d.tip_widths[j] / c).0)),
            Unknowns::CdAndMu(d) => (d, Box::new(|j, _| x[j] * x[d.clearances.len() + j])),
        };
        let c = point.clearances.as_deref().unwrap_or(&drawn.clearances);
        (0..c.len()).map(|j| Ok(cd(j, c[j]) * drawn.mu(j, c[j])? * c[j])).collect()
    }
}
