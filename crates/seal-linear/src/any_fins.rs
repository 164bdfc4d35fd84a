//! One labyrinth of any fin count: the two-fin [`Seal`] is the N = 2 case,
//! kept for its closed-form fast path (docs/theory.md §2–§5) and its
//! non-dimensional groups, and the [`MultiSeal`] is N ≥ 3 (§8). Commands,
//! reports and JSON ask the [`Labyrinth`] and treat both alike; only what
//! exists for two fins alone (the groups ẽh′, p̂_c, W̃) is an `Option`.

use crate::error::LinearError;
use crate::multi::{ModeSummary, MultiSeal, MultiWorkspace};
use crate::seal::{Groups, Mode, Seal, Verdict};
use crate::system::{Barotropy, Options};
use seal_flow::{Gas, OperatingPoint, ParamError};

/// A labyrinth seal with its steady state solved: two fins or N ≥ 3.
// One labyrinth per case, never held in bulk: boxing the larger variant
// would buy nothing but an indirection on every access.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Labyrinth {
    /// Two fins, one cavity (docs/theory.md §1–§5).
    Two(Seal),
    /// N ≥ 3 fins (docs/theory.md §8).
    Multi(MultiSeal),
}

/// One mode of a [`Labyrinth`]: the same fields for two and N fins.
#[derive(Debug, Clone, PartialEq)]
pub struct LabyrinthResult {
    /// St = ωR/(ND a_c), signed like ND; `None` for ND = 0.
    pub st: Option<f64>,
    /// Ω_k of every cavity (Eq. 14), in the frame of the vibrating part.
    pub omega: Vec<f64>,
    /// ω_f/ω of every cavity (docs/theory.md §9).
    pub doppler: Vec<f64>,
    /// The two-fin groups (`None` for N ≥ 3 fins).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, rigid torsion with F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, rigid torsion with F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// Work per cycle, J (Eq. 32–33).
    pub work_per_cycle: f64,
    /// Each cavity's share of the work, J (docs/theory.md §10).
    pub cavity_work: Vec<f64>,
    /// The scale the verdict compares W with, J.
    pub work_scale: f64,
    /// Stable, neutral or unstable (docs/theory.md §5).
    pub verdict: Verdict,
    /// Not unstable.
    pub stable: bool,
    /// ζ = −W/(4πE), with the mode's modal inertia or mass.
    pub damping_ratio: Option<f64>,
}

impl LabyrinthResult {
    /// k = Ω/St of the first cavity (Eq. 37), 0 for ND = 0.
    pub fn k(&self) -> f64 {
        self.st.map_or(0.0, |s| self.omega.first().copied().unwrap_or(0.0) / s)
    }
}

impl From<Seal> for Labyrinth {
    fn from(s: Seal) -> Self {
        Labyrinth::Two(s)
    }
}

impl From<MultiSeal> for Labyrinth {
    fn from(s: MultiSeal) -> Self {
        Labyrinth::Multi(s)
    }
}

impl Labyrinth {
    /// The number of fins N.
    pub fn fins(&self) -> usize {
        match self {
            Labyrinth::Two(_) => 2,
            Labyrinth::Multi(s) => s.geometry().fins(),
        }
    }

    /// The number of cavities N − 1.
    pub fn cavities(&self) -> usize {
        self.fins() - 1
    }

    /// The two-fin seal, if this is one.
    pub fn as_two(&self) -> Option<&Seal> {
        match self {
            Labyrinth::Two(s) => Some(s),
            Labyrinth::Multi(_) => None,
        }
    }

    /// The gas.
    pub fn gas(&self) -> &Gas {
        match self {
            Labyrinth::Two(s) => s.gas(),
            Labyrinth::Multi(s) => s.gas(),
        }
    }

    /// The operating point.
    pub fn operating(&self) -> &OperatingPoint {
        match self {
            Labyrinth::Two(s) => s.operating(),
            Labyrinth::Multi(s) => s.operating(),
        }
    }

    /// Seal radius R, m.
    pub fn radius(&self) -> f64 {
        match self {
            Labyrinth::Two(s) => s.geometry().radius(),
            Labyrinth::Multi(s) => s.geometry().radius(),
        }
    }

    /// Tip radius R_j of every fin, m (all R for a straight seal;
    /// docs/theory.md §14).
    pub fn tip_radii(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.geometry().radius(); 2],
            Labyrinth::Multi(s) => s.geometry().tip_radii().to_vec(),
        }
    }

    /// Mean radius R̄_k = (R_k + R_{k+1})/2 of every cavity, m (all R for a
    /// straight seal; docs/theory.md §14).
    pub fn cavity_radii(&self) -> Vec<f64> {
        match self {
            Labyrinth::Multi(s) if !s.geometry().is_straight() => {
                (0..s.geometry().cavities()).map(|c| s.geometry().cavity_radius(c)).collect()
            }
            _ => vec![self.radius(); self.cavities()],
        }
    }

    /// Whether the fins sit at different radii (a stepped seal, §14).
    pub fn is_stepped(&self) -> bool {
        match self {
            Labyrinth::Two(_) => false,
            Labyrinth::Multi(s) => !s.geometry().is_straight(),
        }
    }

    /// Fin pitch L, m.
    pub fn pitch(&self) -> f64 {
        match self {
            Labyrinth::Two(s) => s.geometry().pitch(),
            Labyrinth::Multi(s) => s.geometry().pitch(),
        }
    }

    /// Effective gaps H_j, j = 1..N (fin 1 on the high-pressure side), m.
    pub fn gaps(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.geometry().gap_inlet(), s.geometry().gap_exit()],
            Labyrinth::Multi(s) => s.geometry().gaps().to_vec(),
        }
    }

    /// Cavity heights s_k, k = 1..N−1, m.
    pub fn heights(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.geometry().height()],
            Labyrinth::Multi(s) => s.geometry().heights().to_vec(),
        }
    }

    /// Fin positions ξ_j from the seal midpoint along the flow, m
    /// (−L/2 and +L/2 for two fins).
    pub fn fin_positions(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![-0.5 * s.geometry().pitch(), 0.5 * s.geometry().pitch()],
            Labyrinth::Multi(s) => (1..=s.geometry().fins()).map(|j| s.geometry().fin_position(j)).collect(),
        }
    }

    /// Cavity pressures p_k, Pa.
    pub fn cavity_pressures(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.steady().p_c],
            Labyrinth::Multi(s) => s.cavity_pressures().to_vec(),
        }
    }

    /// Cavity densities ρ_k, kg/m³.
    pub fn cavity_densities(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.steady().rho_c],
            Labyrinth::Multi(s) => s.cavity_densities().to_vec(),
        }
    }

    /// h′ of every cavity (Eq. 17; the diagonal of the N-fin mass equation).
    pub fn h_primes(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.steady().state.h_prime],
            Labyrinth::Multi(s) => s.state().h_primes(),
        }
    }

    /// Each fin's pressure ratio p_{j−1}/p_j, j = 1..N (π_s and π_c for two fins).
    pub fn fin_ratios(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.steady().state.pi_s, s.steady().state.pi_c],
            Labyrinth::Multi(s) => s.state().fin_ratios.clone(),
        }
    }

    /// Whether each fin is choked, j = 1..N.
    pub fn choked(&self) -> Vec<bool> {
        match self {
            Labyrinth::Two(s) => vec![s.steady().state.inlet_choked, s.steady().state.exit_choked],
            Labyrinth::Multi(s) => s.state().choked.clone(),
        }
    }

    /// The speed of sound a_c, the same in every cavity (T0), m/s.
    pub fn a_c(&self) -> f64 {
        match self {
            Labyrinth::Two(s) => s.steady().a_c,
            Labyrinth::Multi(s) => s.a_c(),
        }
    }

    /// Leakage per unit circumferential length, kg/(s·m).
    pub fn m_dot_per_length(&self) -> f64 {
        match self {
            Labyrinth::Two(s) => s.steady().m_dot_per_length,
            Labyrinth::Multi(s) => s.m_dot_per_length(),
        }
    }

    /// Total leakage 2πR ṁ, kg/s.
    pub fn m_dot(&self) -> f64 {
        match self {
            Labyrinth::Two(s) => s.steady().m_dot,
            Labyrinth::Multi(s) => s.m_dot(),
        }
    }

    /// The cavity swirl relative to the vibrating part, m/s per cavity.
    pub fn swirl(&self) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.swirl()],
            Labyrinth::Multi(s) => s.swirl().to_vec(),
        }
    }

    /// The same labyrinth with cavity k swirling at `swirl[k]` (m/s,
    /// relative to the vibrating part, + toward +z; docs/theory.md §9).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` for a wrong length (one value
    /// per cavity) or a value that is not finite.
    pub fn with_swirl(self, swirl: Vec<f64>) -> Result<Self, LinearError> {
        match self {
            Labyrinth::Two(s) => match swirl.as_slice() {
                &[u] => Ok(Labyrinth::Two(s.with_swirl(u)?)),
                _ => {
                    Err(ParamError { name: "swirl", value: swirl.len() as f64, range: "one value per cavity (1)" }
                        .into())
                }
            },
            Labyrinth::Multi(s) => Ok(Labyrinth::Multi(s.with_swirl(swirl)?)),
        }
    }

    /// The same labyrinth with every cavity swirling at `u` (m/s).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` when `u` is not finite.
    pub fn with_uniform_swirl(self, u: f64) -> Result<Self, LinearError> {
        let n = self.cavities();
        self.with_swirl(vec![u; n])
    }

    /// Ω_k of every cavity at angular frequency `w` (rad/s).
    pub fn omegas(&self, w: f64) -> Vec<f64> {
        match self {
            Labyrinth::Two(s) => vec![s.omega_at(w)],
            Labyrinth::Multi(s) => s.omegas(w),
        }
    }

    /// Evaluates `mode` with a fresh workspace.
    ///
    /// # Errors
    /// As [`Seal::evaluate`] and [`MultiSeal::evaluate`].
    pub fn evaluate(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        self.evaluate_in(&mut MultiWorkspace::new(), mode, barotropy, options)
    }

    /// Evaluates `mode`, reusing `ws` for N fins (the two-fin fast path
    /// needs none): the two-fin closed-form path or the O(N) block solve.
    ///
    /// # Errors
    /// As [`Seal::evaluate`] and [`MultiSeal::evaluate_in`].
    pub fn evaluate_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        Ok(match self {
            Labyrinth::Two(s) => {
                let r = s.evaluate(mode, barotropy, options)?;
                LabyrinthResult {
                    st: r.groups.st,
                    omega: vec![r.groups.omega],
                    doppler: vec![r.groups.doppler],
                    groups: Some(r.groups),
                    p_hat_c: r.p_hat_c,
                    w_tilde: r.w_tilde,
                    work_per_cycle: r.work_per_cycle,
                    cavity_work: vec![r.work_per_cycle],
                    work_scale: r.work_scale,
                    verdict: r.verdict,
                    stable: r.stable,
                    damping_ratio: r.damping_ratio,
                }
            }
            Labyrinth::Multi(s) => {
                let r = s.evaluate_in(ws, mode, barotropy, options)?;
                LabyrinthResult {
                    st: r.st,
                    omega: r.omega,
                    doppler: r.doppler,
                    groups: None,
                    p_hat_c: None,
                    w_tilde: None,
                    work_per_cycle: r.work_per_cycle,
                    cavity_work: r.cavity_work,
                    work_scale: r.work_scale,
                    verdict: r.verdict,
                    stable: r.stable,
                    damping_ratio: r.damping_ratio,
                }
            }
        })
    }

    /// W, the verdict and ζ of `mode` alone: the two-fin solve (its 3×3
    /// system is already O(1)), or the N-fin summary solve with its
    /// certificate ([`MultiSeal::summary_in`]): for callers that need no
    /// per-cavity solution (seal-flutter's Monte Carlo). Its W equals
    /// [`Labyrinth::evaluate_in`]'s to rounding, not to the last bit.
    ///
    /// # Errors
    /// As [`Labyrinth::evaluate_in`].
    pub fn summary_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<ModeSummary, LinearError> {
        match self {
            Labyrinth::Two(s) => {
                let r = s.evaluate(mode, barotropy, options)?;
                Ok(ModeSummary {
                    work_per_cycle: r.work_per_cycle,
                    work_scale: r.work_scale,
                    verdict: r.verdict,
                    damping_ratio: r.damping_ratio,
                    backward_error: r.response.residual,
                    certified: false,
                })
            }
            Labyrinth::Multi(s) => s.summary_in(ws, mode, barotropy, options),
        }
    }

    /// The uniform swirls (m/s) where W of `mode` changes sign, |U| ≤
    /// [`crate::CRITICAL_SWIRL_MACH_MAX`] a_c, sorted (docs/theory.md §9).
    ///
    /// # Errors
    /// As [`Seal::critical_swirl`] and [`MultiSeal::critical_swirl`].
    pub fn critical_swirl(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<Vec<f64>, LinearError> {
        match self {
            Labyrinth::Two(s) => s.critical_swirl(mode, barotropy, options),
            Labyrinth::Multi(s) => s.critical_swirl(mode, barotropy, options),
        }
    }
}
