//! The numerical settings of a transient run and its result.

use crate::TransientError;
use seal_flow::ParamError;
use serde::Serialize;

/// Numerical settings of a transient run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientSettings {
    /// Exit flow with √(R_g T) (docs/theory.md §3 option).
    pub exit_temperature: bool,
    /// Through-flow momentum exchange −ṁ1 v/(ρV) (docs/theory.md §7 option).
    pub throughflow_momentum: bool,
    /// Collocation points per wavelength for ND ≥ 1 (even, ≥ 4).
    pub points_per_wavelength: usize,
    /// Minimum time steps per period (the CFL limit may ask for more).
    pub steps_per_period: usize,
    /// The periodicity residual the periodic state is solved to, relative
    /// to the oscillation: the largest difference between the state after
    /// one period and before it, max_i |Φ(x)_i − x_i|/s_i (each entry over
    /// its own scale s_i), over the largest swing of the state from the
    /// steady one, max_i |x_i(t) − x_i,steady|/s_i (docs/theory.md §7).
    /// Where the oscillation is so small that this is below rounding
    /// (about 2e-13 of the state), rounding's floor is taken.
    pub tolerance: f64,
    /// The most start-up cycles before Newton takes over (the guess; with
    /// a slow transient Newton starts from where they end).
    pub max_cycles: usize,
    /// The most time steps per period that a run may need (≥
    /// `steps_per_period`). For ND ≥ 1 the acoustic CFL limit asks for
    /// steps in proportion to ND/ω; past this limit the run is refused with
    /// [`TransientError::TooManySteps`] rather than left running for
    /// minutes. The default, 20 000, is ~15 s for a run converging in ~25
    /// cycles on a 2 GHz core (ND ≈ 2200 for the paper seal at 2450 Hz).
    pub max_steps_per_period: usize,
}

impl TransientSettings {
    /// Checks the numerical settings.
    ///
    /// # Errors
    /// [`TransientError::Param`] naming `points_per_wavelength` (even,
    /// ≥ 4), `steps_per_period` (≥ 16), `tolerance` (finite, > 0),
    /// `max_cycles` (≥ 2) or `max_steps_per_period` (≥ `steps_per_period`).
    pub fn validate(&self) -> Result<(), TransientError> {
        let bad = |name, value: usize, range| Err(ParamError { name, value: value as f64, range }.into());
        if self.points_per_wavelength < 4 || self.points_per_wavelength % 2 == 1 {
            return bad("points_per_wavelength", self.points_per_wavelength, "an even integer >= 4");
        }
        if self.steps_per_period < 16 {
            return bad("steps_per_period", self.steps_per_period, ">= 16");
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(ParamError { name: "tolerance", value: self.tolerance, range: "finite and > 0" }.into());
        }
        if self.max_cycles < 2 {
            return bad("max_cycles", self.max_cycles, ">= 2");
        }
        if self.max_steps_per_period < self.steps_per_period {
            return bad("max_steps_per_period", self.max_steps_per_period, ">= steps_per_period");
        }
        Ok(())
    }
}

impl Default for TransientSettings {
    fn default() -> Self {
        Self {
            exit_temperature: false,
            throughflow_momentum: false,
            points_per_wavelength: 32,
            steps_per_period: 400,
            tolerance: 1e-10,
            max_cycles: 2000,
            max_steps_per_period: 20_000,
        }
    }
}

/// The result of a transient run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientResult {
    /// Work done by the gas on the seal over the last cycle, J (whole circumference).
    pub work_per_cycle: f64,
    /// Periods integrated in all (start-up cycles, Newton's periods and the
    /// error estimate's, in periods of `steps_per_period` steps).
    pub cycles: usize,
    /// W of every start-up cycle, then of the periodic cycle, J.
    pub history: Vec<f64>,
    /// Time steps per period used.
    pub steps_per_period: usize,
    /// Over the periodic cycle at z = 0: (t s, cavity pressure Pa, volume per unit length m²).
    pub last_cycle: Vec<(f64, f64, f64)>,
    /// The periodicity residual reached, relative to the oscillation (see
    /// [`TransientSettings::tolerance`]).
    pub periodicity_residual: f64,
    /// Newton iterations on the period map.
    pub newton_iterations: usize,
    /// The time-integration error of W estimated from one period of the
    /// periodic orbit at twice the steps, J (RK4: about |W_n − W_2n| · 16/15);
    /// for [`Method::Collocation`], |W_m − W_{m/2}| from half the points.
    pub error_estimate: f64,
    /// How the periodic state was found.
    pub method: Method,
}

/// How a run found its periodic state (docs/theory.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// RK4 in time with Newton–Krylov on the period map: `steps_per_period`
    /// are time steps, `cycles` the periods integrated.
    Shooting,
    /// The travelling wave solved on collocation points in its phase:
    /// `steps_per_period` are the points, no period is integrated.
    Collocation,
}

impl Method {
    /// The name the outputs use.
    pub fn name(self) -> &'static str {
        match self {
            Method::Shooting => "shooting",
            Method::Collocation => "collocation",
        }
    }
}
