//! The labyrinth seal: one type for every fin count N ≥ 2 (docs/theory.md
//! §1–§5 for two fins, §8 for N, §9 swirl, §10 mode shapes, §14 stepped).
//!
//! A [`Labyrinth`] holds the gas, the operating point, the geometry (per
//! fin: gaps and tip radii; per cavity: heights) and the dimensional steady
//! state ([`SteadyLabyrinth`], solved in seal-flow), with a swirl per
//! cavity. One solve serves every N: the O(N) block-tridiagonal elimination
//! of the cavity rows (see the `labyrinth` module's documentation for the
//! rows), with the dense faer LU of the same rows
//! ([`Labyrinth::evaluate_dense`]) as its cross-check. Two fins at one
//! radius take the paper's closed-form fast path inside the solve ([`Seal`]:
//! the 3×3 system of docs/theory.md §3, and the non-dimensional groups ẽh′,
//! p̂_c, W̃); [`Labyrinth::new_general`] takes the N-fin march and the
//! block solve whatever N, the fast path's equivalence check (to 1e-13
//! with every option).

use crate::cavity::{Barotropy, Options};
use crate::error::LinearError;
use crate::labyrinth::{BlockStore, Rows, summarize};
pub use crate::multi_geometry::MultiGeometry;
use crate::seal::{Groups, Mode, ModeResult, Seal, SealGeometry, Shape, Verdict};
use crate::verdict::Totals;
use faer::c64;
use seal_flow::param::check;
use seal_flow::{Gas, MultiFinState, OperatingPoint, ParamError, SteadyLabyrinth};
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
    /// The paper's two-fin model of the same seal (two fins at one
    /// radius): the closed-form fast path of every solve.
    #[serde(skip)]
    two: Option<Seal>,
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
        Self::of_two_fin(MultiGeometry::from_two_fin(seal.geometry()), seal)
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
    /// one radius): its closed-form solve and non-dimensional groups.
    #[inline]
    pub fn two_fin(&self) -> Option<&Seal> {
        self.two.as_ref()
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

/// One mode of a [`Labyrinth`]: the same fields for every fin count; what
/// exists for two fins at one radius alone (the groups ẽh′, p̂_c, W̃) is an
/// `Option`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabyrinthResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy it was solved with.
    pub barotropy: Barotropy,
    /// St = ωR/(ND a_c), signed like ND; `None` for ND = 0.
    pub st: Option<f64>,
    /// Ω_k of every cavity (Eq. 14), in the frame of the vibrating part.
    pub omega: Vec<f64>,
    /// ω_f/ω of every cavity (docs/theory.md §9).
    pub doppler: Vec<f64>,
    /// The two-fin groups (`None` unless two fins at one radius).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, rigid torsion with F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, rigid torsion with F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// P_k, Rh_k, V_k of every cavity, per unit modal amplitude.
    pub response: Vec<[c64; 3]>,
    /// Normwise relative residual of the solve.
    pub residual: f64,
    /// Each cavity's share of the work, J (docs/theory.md §10).
    pub cavity_work: Vec<f64>,
    /// Work per cycle, J (Eq. 32–33, per cavity §10).
    pub work_per_cycle: f64,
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

    /// The two-fin closed form's result in the labyrinth's terms, every
    /// number as that solve gave it.
    fn from_two_fin(r: ModeResult) -> Self {
        LabyrinthResult {
            mode: r.mode,
            barotropy: r.barotropy,
            st: r.groups.st,
            omega: vec![r.groups.omega],
            doppler: vec![r.groups.doppler],
            groups: Some(r.groups),
            p_hat_c: r.p_hat_c,
            w_tilde: r.w_tilde,
            response: vec![[r.response.p, r.response.rh, r.response.v]],
            residual: r.response.residual,
            cavity_work: vec![r.work_per_cycle],
            work_per_cycle: r.work_per_cycle,
            work_scale: r.work_scale,
            verdict: r.verdict,
            stable: r.stable,
            damping_ratio: r.damping_ratio,
        }
    }
}

/// W, the verdict and ζ of one mode without its per-cavity solution
/// ([`Labyrinth::summary_in`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeSummary {
    /// Total work per cycle, J (W > 0 unstable).
    pub work_per_cycle: f64,
    /// The work scale the verdict is judged against, J (§5).
    pub work_scale: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// ζ = −W/(4πE); `None` without the modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// A bound on the normwise backward error of the solve: the summary
    /// solve's certificate c u ρ, or the measured residual where the full
    /// solve was taken (both at most [`crate::RESIDUAL_TOL`]).
    pub backward_error: f64,
    /// Whether the certificate held; `false` where the full solve (with its
    /// residual) was taken instead: a vanishing pivot, a frozen wave, or
    /// growth beyond the certificate's bound.
    pub certified: bool,
}

impl ModeSummary {
    /// The summary of a full solve (not certified: its residual measured).
    fn of(work_per_cycle: f64, work_scale: f64, verdict: Verdict, damping_ratio: Option<f64>, residual: f64) -> Self {
        ModeSummary { work_per_cycle, work_scale, verdict, damping_ratio, backward_error: residual, certified: false }
    }
}

/// Reusable storage for N-fin solves: O(N), no allocation after the first
/// solve of a given size.
#[derive(Debug, Clone, Default)]
pub struct MultiWorkspace {
    inputs: Inputs,
    store: BlockStore,
    x: Vec<[c64; 3]>,
}

/// The per-fin and per-cavity inputs of one mode's rows.
#[derive(Debug, Clone, Default)]
struct Inputs {
    a: Vec<c64>,
    fv: Vec<c64>,
    omega: Vec<f64>,
    doppler: Vec<f64>,
    sigma: Vec<f64>,
    /// The cells' storage Ω_k (ω_land,k/ω)(γ/n) φ_k (§15); empty for
    /// smooth lands.
    cells: Vec<f64>,
}

impl MultiWorkspace {
    /// An empty workspace; it grows to the first system it solves.
    pub fn new() -> Self {
        Self::default()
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
        Self { gas, operating, geometry, steady, swirl: vec![seal.swirl()], work_weights, inflow, two: Some(seal) }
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
        if let Some(two) = self.two {
            self.two = Some(two.with_swirl(swirl[0])?);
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
        w * self.steady.cavity_densities[c] * v / (self.gas.gamma() * self.steady.m_dot_per_length)
    }

    /// R̄_k/R of cavity `c` (exactly 1 for a straight seal).
    #[inline(always)]
    fn radius_ratio(&self, c: usize) -> f64 {
        let g = &self.geometry;
        if g.is_straight() { 1.0 } else { g.cavity_radius(c) / g.radius() }
    }

    /// Evaluates `mode` with a fresh workspace.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system.
    pub fn evaluate(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        self.evaluate_in(&mut MultiWorkspace::new(), mode, barotropy, options)
    }

    /// Fills the per-fin and per-cavity inputs of `mode` with the cavities
    /// swirling at `swirl` (m/s, one per cavity); returns σ at the
    /// reference radius R (σ_k = σ R/R̄_k per cavity, docs/theory.md §14).
    fn prepare(&self, ws: &mut Inputs, mode: &Mode, swirl: &[f64]) -> Result<f64, LinearError> {
        let geo = &self.geometry;
        let nc = geo.cavities();
        let w = mode.omega();
        let nd = f64::from(mode.nodal_diameter());
        let sigma = if mode.nodal_diameter() == 0 { 0.0 } else { nd * self.steady.a_c / (w * geo.radius()) };
        ws.omega.clear();
        ws.omega.extend((0..nc).map(|c| self.omega_of(c, w)));
        // The Doppler ratio ω_f,k/ω = 1 − ND U_k/(ω R̄_k) and σ_k (§9, §14).
        ws.doppler.clear();
        // The same shift for the land's frequency (§15): 1 − ND U_land,k/(ω R̄_k).
        let shifted = |c: usize, u: f64| 1.0 - nd * u / (w * geo.radius() * self.radius_ratio(c));
        ws.doppler.extend(swirl.iter().enumerate().map(|(c, &u)| shifted(c, u)));
        ws.sigma.clear();
        ws.sigma.extend((0..nc).map(|c| sigma / self.radius_ratio(c)));
        // The cells' storage at the frequency the land sees (§15):
        // Ω_k (1 − ND U_land,k/(ω R̄_k)) (γ/n) φ_k.
        ws.cells.clear();
        if let Some(cells) = geo.honeycomb() {
            let factor = cells.process().storage_factor(self.gas.gamma());
            let speeds = land_speed(cells, mode.nodal_diameter())?;
            ws.cells.extend(
                (0..nc).map(|c| ws.omega[c] * shifted(c, speeds.map_or(0.0, |s| s[c])) * factor * geo.cell_ratio(c)),
            );
        }
        ws.a.clear();
        ws.fv.clear();
        match mode.shape() {
            Shape::Torsion { centre } if geo.rotation_needs_centre_radius() => {
                return Err(ParamError {
                    name: "torsion_centre",
                    value: *centre,
                    range: "a rigid motion with the centre's radius for a stepped seal or a fin facing a riser (MultiGeometry::rigid_shape): its gap changes depend on r_c",
                }
                .into());
            }
            Shape::Torsion { centre: r } => {
                ws.a.extend((1..=geo.fins()).map(|j| c64::new((r - geo.fin_position(j)) / geo.gaps()[j - 1], 0.0)));
                ws.fv.extend((1..=nc).map(|k| c64::new((r - geo.cavity_midpoint(k)) / geo.heights()[k - 1], 0.0)));
            }
            Shape::General(shape) => {
                check::count("gap_change", shape.gap_change().len(), geo.fins(), "one value per fin of the seal")?;
                ws.a.extend(shape.gap_change().iter().zip(geo.gaps()).map(|(d, h)| d / h));
                ws.fv.extend(shape.area_change().iter().zip(geo.heights()).map(|(d, s)| d / (s * geo.pitch())));
            }
        }
        Ok(sigma)
    }

    /// The fast path's check of what `prepare` refuses: a land speed that
    /// is not known at ND ≠ 0 over cells.
    fn check_land_speed(&self, mode: &Mode) -> Result<(), LinearError> {
        match self.geometry.honeycomb() {
            Some(cells) => land_speed(cells, mode.nodal_diameter()).map(|_| ()),
            None => Ok(()),
        }
    }

    fn rows<'a>(&'a self, ws: &'a Inputs, barotropy: Barotropy, options: Options) -> Rows<'a> {
        Rows {
            gamma: self.gas.gamma(),
            g: &self.steady.state.g,
            omega: &ws.omega,
            doppler: &ws.doppler,
            sigma: &ws.sigma,
            gap_forcing: &ws.a,
            volume_forcing: &ws.fv,
            inflow: (!self.inflow.is_empty()).then_some(&self.inflow[..]),
            cells: (!ws.cells.is_empty()).then_some(&ws.cells[..]),
            barotropy,
            options,
        }
    }

    /// Evaluates `mode` in a reusable workspace: two fins at one radius by
    /// the closed-form fast path ([`Seal::evaluate`]: the 3×3 system of a
    /// rigid rotation, the N = 2 rows of a general shape), any other seal
    /// by the O(N) block solve of the cavity rows (docs/theory.md §8).
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system; [`LinearError::Param`]
    /// for a shape of the wrong size or a result that overflows.
    pub fn evaluate_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        match &self.two {
            Some(seal) => {
                self.check_land_speed(mode)?;
                seal.evaluate(mode, barotropy, options).map(LabyrinthResult::from_two_fin)
            }
            None => self.evaluate_swirl_in(ws, mode, barotropy, options, &self.swirl),
        }
    }

    /// W, the verdict and ζ of `mode` by the summary solve (the `labyrinth`
    /// module's `summarize`): the elimination forward only, with W's sum
    /// folded into it and a certificate of backward stability accumulated
    /// on the way (the growth of the elimination, O(1) per cavity). Where
    /// the certificate fails it takes [`Labyrinth::evaluate_in`] with its
    /// measured residual, so the answer is always one [`crate::RESIDUAL_TOL`]
    /// vouches for. Equal to [`Labyrinth::evaluate_in`]'s W to rounding.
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
        if let Some(seal) = &self.two {
            // Two fins: the 3×3 closed-form solve is O(1) already.
            self.check_land_speed(mode)?;
            let r = seal.evaluate(mode, barotropy, options)?;
            return Ok(ModeSummary::of(
                r.work_per_cycle,
                r.work_scale,
                r.verdict,
                r.damping_ratio,
                r.response.residual,
            ));
        }
        self.prepare(&mut ws.inputs, mode, &self.swirl)?;
        let rows = self.rows(&ws.inputs, barotropy, options);
        // W_k = 2π² R̄_k p_k Im(P_k conj δA_k) with δA_k = s_k L F_v,k (the
        // volume forcing the rows were given): Im(c_k P_k), c_k = w_k conj F_v,k,
        // and the verdict's scale w_k |F_v,k|.
        let (fv, ww) = (&ws.inputs.fv, &self.work_weights);
        let weight = |c: usize| -> (c64, f64) {
            let f = fv[c];
            (f.conj() * ww[c], ww[c] * (f.re * f.re + f.im * f.im).sqrt())
        };
        if let Some(s) = summarize(&rows, weight) {
            let t = self.totals(mode, s.sum.im + 0.0, s.scale)?;
            return Ok(ModeSummary {
                work_per_cycle: t.work,
                work_scale: t.scale,
                verdict: t.verdict,
                damping_ratio: t.damping_ratio,
                backward_error: s.bound,
                certified: true,
            });
        }
        let r = self.evaluate_swirl_in(ws, mode, barotropy, options, &self.swirl)?;
        Ok(ModeSummary::of(r.work_per_cycle, r.work_scale, r.verdict, r.damping_ratio, r.residual))
    }

    /// The block solve of `mode` (whatever N: no two-fin fast path) with the
    /// cavities swirling at `swirl` (m/s, one per cavity) instead of the
    /// seal's own swirl.
    pub(crate) fn evaluate_swirl_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
        swirl: &[f64],
    ) -> Result<LabyrinthResult, LinearError> {
        let sigma = self.prepare(&mut ws.inputs, mode, swirl)?;
        let rows = self.rows(&ws.inputs, barotropy, options);
        let residual = crate::labyrinth::solve(&rows, &mut ws.store, &mut ws.x)?;
        self.result(&ws.inputs, mode, barotropy, sigma, &ws.x, residual)
    }

    /// The same evaluation by a dense faer LU of the whole system (O(N³)):
    /// the cross-check of [`Labyrinth::evaluate_in`].
    ///
    /// # Errors
    /// As [`Labyrinth::evaluate_in`].
    pub fn evaluate_dense(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        let mut inputs = Inputs::default();
        let sigma = self.prepare(&mut inputs, mode, &self.swirl)?;
        let (x, residual) = crate::labyrinth::solve_dense(&self.rows(&inputs, barotropy, options))?;
        self.result(&inputs, mode, barotropy, sigma, &x, residual)
    }

    /// δA_k of cavity `c` (0-based) per unit modal amplitude: L(r − ξ̄_k)
    /// for a torsion, the shape's own otherwise.
    #[inline(always)]
    fn area_change(&self, mode: &Mode, c: usize) -> c64 {
        let geo = &self.geometry;
        match mode.shape() {
            Shape::Torsion { centre: r } => c64::new(geo.pitch() * (r - geo.cavity_midpoint(c + 1)), 0.0),
            Shape::General(shape) => shape.area_change()[c],
        }
    }

    /// W, its scale, the verdict and ζ from the work and the scale per unit
    /// modal amplitude squared (docs/theory.md §5, §10).
    fn totals(&self, mode: &Mode, work_unit: f64, scale_unit: f64) -> Result<Totals, LinearError> {
        if !work_unit.is_finite() || !scale_unit.is_finite() {
            return Err(LinearError::Overflow { quantity: "work per cycle" });
        }
        Ok(Totals::of(mode, work_unit, scale_unit))
    }

    fn result(
        &self,
        ws: &Inputs,
        mode: &Mode,
        barotropy: Barotropy,
        sigma: f64,
        x: &[[c64; 3]],
        residual: f64,
    ) -> Result<LabyrinthResult, LinearError> {
        let geo = &self.geometry;
        let nc = geo.cavities();
        let dq = mode.amplitude();
        // Per unit modal amplitude squared first: the verdict and ζ stay
        // defined when Δq² underflows (W itself is then 0). W_k carries the
        // cavity's own mean radius (§14): 2π² R̄_k.
        let k0 = 2.0 * PI * PI * geo.radius();
        // W_k per unit amplitude² (Eq. 32 per cavity, docs/theory.md §10) and
        // the verdict's scale Σ k p_k |δA_k|, in one pass; cavity_work holds
        // W_k per unit amplitude² until it is scaled below.
        let (mut work_unit, mut scale_unit) = (0.0, 0.0);
        let mut cavity_work = Vec::with_capacity(nc);
        for (c, (xc, &p)) in x.iter().zip(&self.steady.cavity_pressures).enumerate() {
            let (a, kp) = (self.area_change(mode, c), k0 * self.radius_ratio(c) * p);
            let w = kp * (xc[0] * a.conj()).im;
            work_unit += w;
            scale_unit += kp * (a.re * a.re + a.im * a.im).sqrt();
            cavity_work.push(w);
        }
        // + 0.0: a work that is zero (no forcing) is +0, never −0.
        cavity_work.iter_mut().for_each(|w| *w = *w * dq * dq + 0.0);
        let t = self.totals(mode, work_unit + 0.0, scale_unit)?;
        Ok(LabyrinthResult {
            mode: mode.clone(),
            barotropy,
            omega: ws.omega.clone(),
            doppler: ws.doppler.clone(),
            st: (sigma != 0.0).then(|| 1.0 / sigma),
            groups: None,
            p_hat_c: None,
            w_tilde: None,
            response: x.to_vec(),
            cavity_work,
            work_per_cycle: t.work,
            work_scale: t.scale,
            verdict: t.verdict,
            stable: t.verdict != Verdict::Unstable,
            damping_ratio: t.damping_ratio,
            residual,
        })
    }
}

/// The land speeds of `cells` for a mode at nodal diameter `nd`: `None`
/// (zero) at ND 0, where ω_land = ω whatever the land does.
///
/// # Errors
/// [`LinearError::Param`] naming `land_speed` at ND ≠ 0 when it is not
/// known (docs/theory.md §15).
pub(crate) fn land_speed(cells: &crate::Honeycomb, nd: i32) -> Result<Option<&[f64]>, LinearError> {
    match cells.land_speed() {
        Some(u) => Ok(Some(u)),
        None if nd == 0 => Ok(None),
        None => Err(ParamError {
            name: "land_speed",
            value: f64::from(nd),
            range: "known for a mode at ND != 0 over honeycomb cells: the cells see the frequency of their land, which moves relative to the vibrating part (give land_speed, or the rotor speed and which parts carry the fins and vibrate)",
        }
        .into()),
    }
}
