//! Labyrinths with N fins and N − 1 cavities (docs/theory.md §8): the
//! steady state, a swirl per cavity (§9), any mode shape (§10), and the
//! O(N) block-tridiagonal solve of the cavity rows (see the `labyrinth`
//! module's documentation for the rows and the elimination).
//!
//! N = 2 is exactly the two-fin model of [`crate::Seal`] (checked to 1e-13
//! with every option). The dense faer LU of the same rows
//! ([`MultiSeal::evaluate_dense`]) is the cross-check of the block solve.

use crate::error::LinearError;
use crate::labyrinth::{BlockStore, Rows, summarize};
pub use crate::multi_geometry::MultiGeometry;
use crate::seal::{Mode, Shape, Verdict};
use crate::system::{Barotropy, Options};
use faer::c64;
use seal_flow::param::check;
use seal_flow::{Gas, MultiFinState, OperatingPoint, ParamError, multi_fin};
use serde::Serialize;
use std::f64::consts::PI;

/// An N-fin seal with its steady state solved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiSeal {
    /// The gas.
    gas: Gas,
    /// The operating point.
    operating: OperatingPoint,
    /// The geometry.
    geometry: MultiGeometry,
    /// The non-dimensional steady state.
    state: MultiFinState,
    /// Cavity pressures p_k, Pa.
    cavity_pressures: Vec<f64>,
    /// Cavity densities ρ_k = p_k/(R_g T0), kg/m³.
    cavity_densities: Vec<f64>,
    /// Speed of sound, the same in every cavity (T0), m/s.
    a_c: f64,
    /// Leakage per unit circumferential length, kg/(s·m).
    m_dot_per_length: f64,
    /// Total leakage 2πR ṁ, kg/s.
    m_dot: f64,
    swirl: Vec<f64>,
    /// 2π² R̄_k p_k s_k L of every cavity, J per unit F_v,k: the weight of
    /// Im(P_k conj F_v,k) in W (δA_k = s_k L F_v,k), for the summary solve.
    #[serde(skip)]
    work_weights: Vec<f64>,
}

/// Read access to the validated fields.
impl MultiSeal {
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

    /// The non-dimensional steady state.
    #[inline]
    pub fn state(&self) -> &MultiFinState {
        &self.state
    }

    /// Cavity pressures p_k, Pa.
    #[inline]
    pub fn cavity_pressures(&self) -> &[f64] {
        &self.cavity_pressures
    }

    /// Cavity densities ρ_k = p_k/(R_g T0), kg/m³.
    #[inline]
    pub fn cavity_densities(&self) -> &[f64] {
        &self.cavity_densities
    }

    /// Speed of sound, the same in every cavity (T0), m/s.
    #[inline]
    pub fn a_c(&self) -> f64 {
        self.a_c
    }

    /// Leakage per unit circumferential length, kg/(s·m).
    #[inline]
    pub fn m_dot_per_length(&self) -> f64 {
        self.m_dot_per_length
    }

    /// Total leakage 2πR ṁ, kg/s.
    #[inline]
    pub fn m_dot(&self) -> f64 {
        self.m_dot
    }
}

/// The result of one mode of an N-fin seal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiModeResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy.
    pub barotropy: Barotropy,
    /// Ω_k of each cavity (frame of the vibrating part).
    pub omega: Vec<f64>,
    /// ω_f,k/ω of each cavity (docs/theory.md §9; 1 without swirl).
    pub doppler: Vec<f64>,
    /// St, signed like ND (`None` for ND = 0).
    pub st: Option<f64>,
    /// (P_k, Rh_k, V_k) per cavity, per unit modal amplitude.
    pub response: Vec<[c64; 3]>,
    /// Each cavity's work per cycle 2π² R Δq² p_k Im(P_k conj δA_k), J
    /// (π S (r − ξ̄_k) p_k Δθ² Im(P_k) for torsion).
    pub cavity_work: Vec<f64>,
    /// Total work per cycle, J (W > 0 unstable).
    pub work_per_cycle: f64,
    /// The work scale the verdict is judged against, J (§5).
    pub work_scale: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// Not unstable (W < 0 or neutral).
    pub stable: bool,
    /// ζ = −W/(4πE), E = ½ I ω² Δq²; `None` without the modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// The normwise relative residual of the solve.
    pub residual: f64,
}

/// W, the verdict and ζ of one mode without the per-cavity solution
/// ([`MultiSeal::summary_in`], [`crate::Labyrinth::summary_in`]): what a
/// screening loop or a Monte Carlo needs.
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
}

impl MultiWorkspace {
    /// An empty workspace; it grows to the first system it solves.
    pub fn new() -> Self {
        Self::default()
    }
}

impl MultiSeal {
    /// Builds the seal and solves its N-fin steady state; no cavity swirl.
    ///
    /// # Errors
    /// [`LinearError::Flow`] from the steady state.
    pub fn new(gas: Gas, operating: OperatingPoint, geometry: MultiGeometry) -> Result<Self, LinearError> {
        // One total flow through every fin's 2πR_j H_j (docs/theory.md §14):
        // §8's march on the gaps weighted by R_j/R (the gaps for a straight seal).
        let state = if geometry.is_straight() {
            multi_fin(gas.orifice(), operating.pi_t(), geometry.gaps())?
        } else {
            multi_fin(gas.orifice(), operating.pi_t(), &geometry.weighted_gaps())?
        };
        let rt0 = gas.r_gas() * operating.t0;
        let cavity_pressures: Vec<f64> = state.cavity_pressures.iter().map(|p| p * operating.p0).collect();
        let cavity_densities: Vec<f64> = cavity_pressures.iter().map(|p| p / rt0).collect();
        let m_dot_per_length = state.m_dot_scaled * operating.p0 / rt0.sqrt();
        let m_dot = 2.0 * PI * geometry.radius() * m_dot_per_length;
        let a_c = gas.sound_speed(operating.t0);
        // The first cavity pressure or density that is not finite and positive, if any.
        let worst = |v: &[f64]| v.iter().copied().find(|x| !(x.is_finite() && *x > 0.0)).unwrap_or(1.0);
        seal_flow::representable(&[
            ("p_c", worst(&cavity_pressures), "Pa"),
            ("rho_c", worst(&cavity_densities), "kg/m^3"),
            ("a_c", a_c, "m/s"),
            ("m_dot_per_length", m_dot_per_length, "kg/(s m)"),
            ("m_dot", m_dot, "kg/s"),
        ])?;
        let swirl = vec![0.0; geometry.cavities()];
        let work_weights = (0..geometry.cavities())
            .map(|c| {
                let r = if geometry.is_straight() { geometry.radius() } else { geometry.cavity_radius(c) };
                2.0 * PI * PI * r * cavity_pressures[c] * geometry.heights()[c] * geometry.pitch()
            })
            .collect();
        Ok(Self {
            a_c,
            m_dot,
            gas,
            operating,
            geometry,
            state,
            cavity_pressures,
            cavity_densities,
            m_dot_per_length,
            swirl,
            work_weights,
        })
    }

    /// The same seal with cavity k swirling at `swirl[k]` (m/s, relative to
    /// the vibrating part, + toward +z; docs/theory.md §9).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` for a wrong length or a value
    /// that is not finite.
    pub fn with_swirl(mut self, swirl: Vec<f64>) -> Result<Self, LinearError> {
        if swirl.len() != self.geometry.cavities() {
            return Err(ParamError {
                name: "swirl",
                value: swirl.len() as f64,
                range: "one value per cavity (one fewer than the fins)",
            }
            .into());
        }
        for &u in &swirl {
            check::finite("swirl", u)?;
        }
        self.swirl = swirl;
        Ok(self)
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
        let v = g.heights()[c] * g.pitch() * self.radius_ratio(c);
        w * self.cavity_densities[c] * v / (self.gas.gamma() * self.m_dot_per_length)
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
    ) -> Result<MultiModeResult, LinearError> {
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
        let sigma = if mode.nodal_diameter() == 0 { 0.0 } else { nd * self.a_c / (w * geo.radius()) };
        ws.omega.clear();
        ws.omega.extend((0..nc).map(|c| self.omega_of(c, w)));
        // The Doppler ratio ω_f,k/ω = 1 − ND U_k/(ω R̄_k) and σ_k (§9, §14).
        ws.doppler.clear();
        ws.doppler
            .extend(swirl.iter().enumerate().map(|(c, u)| 1.0 - nd * u / (w * geo.radius() * self.radius_ratio(c))));
        ws.sigma.clear();
        ws.sigma.extend((0..nc).map(|c| sigma / self.radius_ratio(c)));
        ws.a.clear();
        ws.fv.clear();
        match mode.shape() {
            Shape::Torsion { centre } if !geo.is_straight() => {
                return Err(ParamError {
                    name: "torsion_centre",
                    value: *centre,
                    range: "a rigid motion with the centre's radius for a stepped seal (MultiGeometry::rigid_shape): its gap and area changes depend on r_c",
                }
                .into());
            }
            Shape::Torsion { centre: r } => {
                ws.a.extend((1..=geo.fins()).map(|j| c64::new((r - geo.fin_position(j)) / geo.gaps()[j - 1], 0.0)));
                ws.fv.extend((1..=nc).map(|k| c64::new((r - geo.cavity_midpoint(k)) / geo.heights()[k - 1], 0.0)));
            }
            Shape::General(shape) => {
                if shape.gap_change().len() != geo.fins() {
                    return Err(ParamError {
                        name: "gap_change",
                        value: shape.gap_change().len() as f64,
                        range: "one value per fin of the seal",
                    }
                    .into());
                }
                ws.a.extend(shape.gap_change().iter().zip(geo.gaps()).map(|(d, h)| d / h));
                ws.fv.extend(shape.area_change().iter().zip(geo.heights()).map(|(d, s)| d / (s * geo.pitch())));
            }
        }
        Ok(sigma)
    }

    fn rows<'a>(&'a self, ws: &'a Inputs, barotropy: Barotropy, options: Options) -> Rows<'a> {
        Rows {
            gamma: self.gas.gamma(),
            g: &self.state.g,
            omega: &ws.omega,
            doppler: &ws.doppler,
            sigma: &ws.sigma,
            gap_forcing: &ws.a,
            volume_forcing: &ws.fv,
            barotropy,
            options,
        }
    }

    /// Evaluates `mode` in a reusable workspace by the O(N) block solve.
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
    ) -> Result<MultiModeResult, LinearError> {
        self.evaluate_swirl_in(ws, mode, barotropy, options, &self.swirl)
    }

    /// W, the verdict and ζ of `mode` by the summary solve (the `labyrinth`
    /// module's `summarize`): the elimination forward only, with W's sum
    /// folded into it and a certificate of backward stability accumulated
    /// on the way (the growth of the elimination, O(1) per cavity). Where
    /// the certificate fails it takes [`MultiSeal::evaluate_in`] with its
    /// measured residual, so the answer is always one [`crate::RESIDUAL_TOL`]
    /// vouches for. Equal to [`MultiSeal::evaluate_in`]'s W to rounding.
    ///
    /// # Errors
    /// As [`MultiSeal::evaluate_in`].
    pub fn summary_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<ModeSummary, LinearError> {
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
        let r = self.evaluate_in(ws, mode, barotropy, options)?;
        Ok(ModeSummary {
            work_per_cycle: r.work_per_cycle,
            work_scale: r.work_scale,
            verdict: r.verdict,
            damping_ratio: r.damping_ratio,
            backward_error: r.residual,
            certified: false,
        })
    }

    /// [`MultiSeal::evaluate_in`] with the cavities swirling at `swirl`
    /// (m/s, one per cavity) instead of the seal's own swirl.
    pub(crate) fn evaluate_swirl_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
        swirl: &[f64],
    ) -> Result<MultiModeResult, LinearError> {
        let sigma = self.prepare(&mut ws.inputs, mode, swirl)?;
        let rows = self.rows(&ws.inputs, barotropy, options);
        let residual = crate::labyrinth::solve(&rows, &mut ws.store, &mut ws.x)?;
        self.result(&ws.inputs, mode, barotropy, sigma, &ws.x, residual)
    }

    /// The same evaluation by a dense faer LU of the whole system (O(N³)):
    /// the cross-check of [`MultiSeal::evaluate_in`].
    ///
    /// # Errors
    /// As [`MultiSeal::evaluate_in`].
    pub fn evaluate_dense(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<MultiModeResult, LinearError> {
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
        let dq = mode.amplitude();
        if !work_unit.is_finite() || !scale_unit.is_finite() {
            return Err(LinearError::Overflow { quantity: "work per cycle" });
        }
        let w = mode.omega();
        let damping_ratio = mode.modal_inertia().map(|inertia| 0.0 - work_unit / (2.0 * PI * inertia * w * w));
        Ok(Totals {
            work: work_unit * dq * dq,
            scale: scale_unit * dq * dq,
            verdict: Verdict::of(work_unit, scale_unit),
            damping_ratio,
        })
    }

    fn result(
        &self,
        ws: &Inputs,
        mode: &Mode,
        barotropy: Barotropy,
        sigma: f64,
        x: &[[c64; 3]],
        residual: f64,
    ) -> Result<MultiModeResult, LinearError> {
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
        for (c, (xc, &p)) in x.iter().zip(&self.cavity_pressures).enumerate() {
            let (a, kp) = (self.area_change(mode, c), k0 * self.radius_ratio(c) * p);
            let w = kp * (xc[0] * a.conj()).im;
            work_unit += w;
            scale_unit += kp * (a.re * a.re + a.im * a.im).sqrt();
            cavity_work.push(w);
        }
        // + 0.0: a work that is zero (no forcing) is +0, never −0.
        cavity_work.iter_mut().for_each(|w| *w = *w * dq * dq + 0.0);
        let t = self.totals(mode, work_unit + 0.0, scale_unit)?;
        Ok(MultiModeResult {
            mode: mode.clone(),
            barotropy,
            omega: ws.omega.clone(),
            doppler: ws.doppler.clone(),
            st: (sigma != 0.0).then(|| 1.0 / sigma),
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

/// W, its scale, the verdict and ζ of one mode (J, J, −, −).
struct Totals {
    work: f64,
    scale: f64,
    verdict: Verdict,
    damping_ratio: Option<f64>,
}
