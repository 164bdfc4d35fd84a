//! The labyrinth seal: one type for every fin count N ≥ 2 (docs/theory.md
//! §1–§5 for two fins, §8 for N, §9 swirl, §10 mode shapes, §14 stepped).
//!
//! A [`Labyrinth`] holds the gas, the operating point, the geometry (per
//! fin: gaps and tip radii; per cavity: heights) and the dimensional steady
//! state ([`SteadyLabyrinth`], solved in seal-flow), with a swirl per
//! cavity. One solve serves every N: the O(N) block-tridiagonal elimination
//! of the cavity rows (see the `rows` module's documentation for the
//! rows), with the dense faer LU of the same rows
//! ([`Labyrinth::evaluate_dense`]) as its cross-check. Two fins at one
//! radius take the paper's closed-form fast path inside the solve (the 3×3
//! system of docs/theory.md §3, visible only as the non-dimensional groups
//! ẽh′, p̂_c, W̃ on the result); [`Labyrinth::new_general`] takes the N-fin march and the
//! block solve whatever N, the fast path's equivalence check (to 1e-13
//! with every option).

use crate::error::LinearError;
pub use crate::geometry::MultiGeometry;
use crate::mode::Mode;
use crate::two_fin::{ClosedForm, Groups, Seal, SealGeometry};
use seal_flow::param::check;
use seal_flow::{Gas, MultiFinState, OperatingPoint, SteadyLabyrinth};
use serde::Serialize;
use std::f64::consts::PI;

/// A labyrinth seal of N ≥ 2 fins with its steady state solved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Labyrinth {
    /// The gas.
    gas: Gas,
    /// The operating point.
    operating: OperatingPoint,
    /// The geometry: per-fin and per-cavity values.
    geometry: MultiGeometry,
    /// The dimensional steady state.
    steady: SteadyLabyrinth,
    /// The swirl of every cavity relative to the vibrating part, m/s.
    swirl: Vec<f64>,
    /// 2π² R̄_k p_k s_k L of every cavity, J per unit F_v,k: the weight of
    /// Im(P_k conj F_v,k) in W (δA_k = s_k L F_v,k), for the summary solve.
    #[serde(skip)]
    work_weights: Vec<f64>,
    /// R̄_{k−1}/R̄_k of every cavity (1 for the first) of a stepped seal, the
    /// through-flow's angular-momentum factor (docs/theory.md §14); empty at
    /// one radius. Geometry only: computed once, not per mode.
    #[serde(skip)]
    inflow: Vec<f64>,
    /// What the paper's two-fin model of the same seal (two fins at one
    /// radius) has of its own: the closed-form fast path of every solve
    /// ([`Labyrinth::closed_form`] joins it to the rest).
    #[serde(skip)]
    two: Option<ClosedForm>,
}

/// The N-fin seal under its former name.
#[deprecated(since = "0.3.0", note = "one seal type for every fin count: use `Labyrinth`")]
pub type MultiSeal = Labyrinth;

/// One mode's result under its former name.
#[deprecated(since = "0.3.0", note = "one result type for every fin count: use `LabyrinthResult`")]
pub type MultiModeResult = LabyrinthResult;

/// The paper's two-fin seal as a labyrinth, its steady state as it was
/// solved (nothing is solved again).
impl From<Seal> for Labyrinth {
    fn from(seal: Seal) -> Self {
        Self::of_two_fin(MultiGeometry::of_two_fin(seal.geometry()), seal)
    }
}

/// R̄_{k−1}/R̄_k of every cavity (1 for the first): the jet brings the
/// upstream cavity's angular momentum (docs/theory.md §14); empty for a
/// straight seal, where every factor is 1.
fn inflow_ratios(geometry: &MultiGeometry) -> Vec<f64> {
    if geometry.is_straight() {
        return Vec::new();
    }
    (0..geometry.cavities())
        .map(|c| if c == 0 { 1.0 } else { geometry.cavity_radius(c - 1) / geometry.cavity_radius(c) })
        .collect()
}

/// 2π² R̄_k p_k s_k L of every cavity (J per unit F_v,k): the weights of W
/// in the summary solve.
fn work_weights(geometry: &MultiGeometry, steady: &SteadyLabyrinth) -> Vec<f64> {
    (0..geometry.cavities())
        .map(|c| {
            2.0 * PI
                * PI
                * geometry.mean_radius(c)
                * steady.cavity_pressures[c]
                * geometry.heights()[c]
                * geometry.pitch()
        })
        .collect()
}

/// Read access to the validated fields.
impl Labyrinth {
    /// The gas.
    #[inline]
    pub fn gas(&self) -> &Gas {
        &self.gas
    }

    /// The operating point.
    #[inline]
    pub fn operating(&self) -> &OperatingPoint {
        &self.operating
    }

    /// The geometry.
    #[inline]
    pub fn geometry(&self) -> &MultiGeometry {
        &self.geometry
    }

    /// The dimensional steady state.
    #[inline]
    pub fn steady(&self) -> &SteadyLabyrinth {
        &self.steady
    }

    /// The non-dimensional steady state.
    #[inline]
    pub fn state(&self) -> &MultiFinState {
        &self.steady.state
    }

    /// The paper's two-fin model of this seal, when it is one (two fins at
    /// one radius): the closed form its solve takes.
    #[inline]
    pub(crate) fn closed_form(&self) -> Option<Seal> {
        self.two.map(|own| {
            let g = SealGeometry::of_labyrinth(&self.geometry);
            Seal::of_parts(self.gas, self.operating, g, own, self.swirl[0])
        })
    }

    /// The paper's two-fin model of this seal, when it is one (by value
    /// since 0.4.0: the labyrinth keeps its parts once).
    #[deprecated(
        since = "0.4.0",
        note = "the closed form is the solve's own choice: read `LabyrinthResult::groups`, or `Labyrinth::groups`"
    )]
    #[inline]
    pub fn two_fin(&self) -> Option<Seal> {
        self.closed_form()
    }

    /// The paper's non-dimensional groups of `mode` (Ω, St, k, F_a, F_v,
    /// ẽh′, ε; docs/theory.md §2, §9) where this seal takes the two-fin
    /// closed form (two fins at one radius), as its solve's result carries
    /// them; `None` for any other seal.
    ///
    /// # Examples
    /// ```
    /// use seal_flow::{Gas, OperatingPoint};
    /// use seal_linear::{Labyrinth, Mode, MultiGeometry};
    /// let (gas, op) = (Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap());
    /// let two = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4; 2]).unwrap();
    /// let three = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; 2], vec![1e-4; 3]).unwrap();
    /// let mode = Mode::new(2450.0, 4, 3.95e-3, 1e-3, None).unwrap();
    /// let g = Labyrinth::new(gas, op, two).unwrap().groups(&mode).unwrap();
    /// assert!(g.omega > 0.0 && g.st.is_some() && g.eh.is_some());
    /// assert!(Labyrinth::new(gas, op, three).unwrap().groups(&mode).is_none());
    /// ```
    pub fn groups(&self, mode: &Mode) -> Option<Groups> {
        self.closed_form().map(|s| s.groups(mode))
    }

    /// The number of fins N.
    #[inline]
    pub fn fins(&self) -> usize {
        self.geometry.fins()
    }

    /// The number of cavities N − 1.
    #[inline]
    pub fn cavities(&self) -> usize {
        self.geometry.cavities()
    }

    /// Seal radius R (the reference radius of a stepped seal), m.
    #[inline]
    pub fn radius(&self) -> f64 {
        self.geometry.radius()
    }

    /// Tip radius R_j of every fin, m (all R for a straight seal;
    /// docs/theory.md §14).
    #[inline]
    pub fn tip_radii(&self) -> &[f64] {
        self.geometry.tip_radii()
    }

    /// Mean radius R̄_k = (R_k + R_{k+1})/2 of every cavity, m (all R for a
    /// straight seal; docs/theory.md §14).
    pub fn cavity_radii(&self) -> Vec<f64> {
        (0..self.cavities()).map(|c| self.geometry.mean_radius(c)).collect()
    }

    /// Whether the fins sit at different radii (a stepped seal, §14).
    #[inline]
    pub fn is_stepped(&self) -> bool {
        !self.geometry.is_straight()
    }

    /// Fin pitch L, m.
    #[inline]
    pub fn pitch(&self) -> f64 {
        self.geometry.pitch()
    }

    /// Effective gaps H_j, j = 1..N (fin 1 on the high-pressure side), m.
    #[inline]
    pub fn gaps(&self) -> &[f64] {
        self.geometry.gaps()
    }

    /// Cavity heights s_k, k = 1..N−1, m.
    #[inline]
    pub fn heights(&self) -> &[f64] {
        self.geometry.heights()
    }

    /// Fin positions ξ_j from the seal midpoint along the flow, m.
    pub fn fin_positions(&self) -> Vec<f64> {
        (1..=self.fins()).map(|j| self.geometry.fin_position(j)).collect()
    }

    /// Cavity pressures p_k, Pa.
    #[inline]
    pub fn cavity_pressures(&self) -> &[f64] {
        &self.steady.cavity_pressures
    }

    /// Cavity densities ρ_k = p_k/(R_g T0), kg/m³.
    #[inline]
    pub fn cavity_densities(&self) -> &[f64] {
        &self.steady.cavity_densities
    }

    /// h′ of every cavity (Eq. 17; the diagonal of the N-fin mass equation).
    #[inline]
    pub fn h_primes(&self) -> &[f64] {
        &self.steady.h_primes
    }

    /// Each fin's pressure ratio p_{j−1}/p_j, j = 1..N (π_s and π_c for two fins).
    #[inline]
    pub fn fin_ratios(&self) -> &[f64] {
        &self.steady.state.fin_ratios
    }

    /// Whether each fin is choked, j = 1..N.
    #[inline]
    pub fn choked(&self) -> &[bool] {
        &self.steady.state.choked
    }

    /// Speed of sound, the same in every cavity (T0), m/s.
    #[inline]
    pub fn a_c(&self) -> f64 {
        self.steady.a_c
    }

    /// Leakage per unit circumferential length, kg/(s·m).
    #[inline]
    pub fn m_dot_per_length(&self) -> f64 {
        self.steady.m_dot_per_length
    }

    /// Total leakage 2πR ṁ, kg/s.
    #[inline]
    pub fn m_dot(&self) -> f64 {
        self.steady.m_dot
    }
}

impl Labyrinth {
    /// Builds the seal and solves its steady state; no cavity swirl. Two
    /// fins at one radius (their lands facing the tips) are solved by the
    /// two-fin closed form
    /// ([`seal_flow::steady_seal`]) and keep the paper's fast path; any
    /// other seal by the N-fin march ([`SteadyLabyrinth::solve`]).
    ///
    /// # Errors
    /// [`LinearError::Flow`] from the steady state.
    ///
    /// # Examples
    /// ```
    /// use seal_flow::{Gas, OperatingPoint};
    /// use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, MultiWorkspace, Options};
    /// let (gas, op) = (Gas::new(1.4, 287.0).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap());
    /// let mode = Mode::new(2450.0, 6, 3.95e-3, 1.0, None).unwrap();
    /// let two = Labyrinth::new(gas, op, MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4; 2]).unwrap()).unwrap();
    /// // docs/theory.md §9 (R_g = 287.0): W per unit Δθ² = +104.0554 J at U = 0.
    /// let r = two.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    /// assert!((r.work_per_cycle - 104.0554).abs() < 1e-3 && r.groups.is_some());
    /// // The N-fin march and block solve of the same seal: the fast path's cross-check.
    /// let geo = two.geometry().clone();
    /// let general = Labyrinth::new_general(gas, op, geo).unwrap();
    /// let b = general.evaluate_in(&mut MultiWorkspace::new(), &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    /// assert!((b.work_per_cycle / r.work_per_cycle - 1.0).abs() < 1e-12 && b.groups.is_none());
    /// ```
    pub fn new(gas: Gas, operating: OperatingPoint, geometry: MultiGeometry) -> Result<Self, LinearError> {
        // The paper's closed form holds for two fins at one radius whose
        // lands face their tips (a riser makes a rotation depend on r_c, §14).
        if geometry.fins() != 2 || geometry.rotation_needs_centre_radius() {
            return Self::new_general(gas, operating, geometry);
        }
        let (h, s) = (geometry.gaps(), geometry.heights()[0]);
        let mut seal =
            Seal::new(gas, operating, SealGeometry::new(geometry.radius(), geometry.pitch(), s, h[0], h[1])?)?;
        if let Some(cells) = geometry.honeycomb() {
            let storage = cells.process().storage_factor(gas.gamma()) * geometry.cell_ratio(0);
            // An unknown land speed only serves ND = 0 (the solve refuses
            // ND ≠ 0 in `prepare`): 0 there changes nothing.
            seal = seal.with_cells(storage, cells.land_speed().map_or(0.0, |u| u[0]));
        }
        Ok(Self::of_two_fin(geometry, seal))
    }

    /// The labyrinth of the two-fin `seal` on `geometry` (its own, with any
    /// land the caller gave): the closed form's steady state and swirl as
    /// they are, the seal kept for the fast path.
    fn of_two_fin(geometry: MultiGeometry, seal: Seal) -> Self {
        let (gas, operating) = (*seal.gas(), *seal.operating());
        let h = geometry.gaps();
        let steady = SteadyLabyrinth::from_two_fin(seal.steady(), &gas, &operating, [h[0], h[1]]);
        let work_weights = work_weights(&geometry, &steady);
        let inflow = inflow_ratios(&geometry);
        let two = Some(seal.own());
        Self { gas, operating, geometry, steady, swirl: vec![seal.swirl()], work_weights, inflow, two }
    }

    /// As [`Labyrinth::new`] without the two-fin fast path: the N-fin march
    /// of the steady state and the block solve of the rows whatever N, and
    /// no two-fin groups. For two fins this is the cross-check of the
    /// closed form (docs/theory.md §8: the two agree to 1e-13 with every
    /// option); for N ≥ 3 or a stepped seal it is [`Labyrinth::new`].
    ///
    /// # Errors
    /// As [`Labyrinth::new`].
    pub fn new_general(gas: Gas, operating: OperatingPoint, geometry: MultiGeometry) -> Result<Self, LinearError> {
        // One total flow through every fin's 2πR_j H_j (docs/theory.md §14):
        // §8's march on the gaps weighted by R_j/R (the gaps when straight).
        let gaps = if geometry.is_straight() { geometry.gaps().to_vec() } else { geometry.weighted_gaps() };
        let steady = SteadyLabyrinth::solve(&gas, &operating, &gaps, geometry.radius())?;
        let swirl = vec![0.0; geometry.cavities()];
        let work_weights = work_weights(&geometry, &steady);
        let inflow = inflow_ratios(&geometry);
        Ok(Self { gas, operating, geometry, steady, swirl, work_weights, inflow, two: None })
    }

    /// The same seal with cavity k swirling at `swirl[k]` (m/s, relative to
    /// the vibrating part, + toward +z; docs/theory.md §9).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` for a wrong length or a value
    /// that is not finite.
    pub fn with_swirl(mut self, swirl: Vec<f64>) -> Result<Self, LinearError> {
        check::count("swirl", swirl.len(), self.geometry.cavities(), "one value per cavity (one fewer than the fins)")?;
        for &u in &swirl {
            check::finite("swirl", u)?;
        }
        self.swirl = swirl;
        Ok(self)
    }

    /// The same seal with every cavity swirling at `u` (m/s).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` when `u` is not finite.
    pub fn with_uniform_swirl(self, u: f64) -> Result<Self, LinearError> {
        let n = self.cavities();
        self.with_swirl(vec![u; n])
    }

    /// The cavity swirl relative to the vibrating part, m/s per cavity.
    pub fn swirl(&self) -> &[f64] {
        &self.swirl
    }

    /// Ω_k of every cavity for angular frequency `w` (rad/s).
    pub fn omegas(&self, w: f64) -> Vec<f64> {
        (0..self.geometry.cavities()).map(|c| self.omega_of(c, w)).collect()
    }

    /// Ω_k = ω ρ_k V_k/(γ ṁ) of cavity `c` (0-based), V_k = 2πR̄_k s_k L and
    /// ṁ = 2πR ṁ′ the total flow (ω ρ_k s_k L/(γ ṁ′) for a straight seal).
    fn omega_of(&self, c: usize, w: f64) -> f64 {
        let g = &self.geometry;
        let v = g.cavity_area(c) * self.radius_ratio(c);
        crate::cavity::omega(w, self.steady.cavity_densities[c], v, self.gas.gamma(), self.steady.m_dot_per_length)
    }

    /// R̄_k/R of cavity `c` (exactly 1 for a straight seal).
    #[inline(always)]
    fn radius_ratio(&self, c: usize) -> f64 {
        let g = &self.geometry;
        if g.is_straight() { 1.0 } else { g.cavity_radius(c) / g.radius() }
    }
}

mod result;
mod solve;

pub use result::{LabyrinthResult, ModeScalars, ModeSummary};
pub use solve::MultiWorkspace;
