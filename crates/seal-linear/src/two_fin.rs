//! The dimensional seal: geometry, operating point and mode in SI units
//! turned into the non-dimensional groups (docs/theory.md §2), the harmonic
//! response (§3) and the work per cycle in joules (§5, Eq. 32–33).

use crate::cavity::{Barotropy, Options};
use crate::error::LinearError;
use crate::mode::{GeneralShape, Mode, Shape};
use crate::solve::{Response, solve_fixed};
use crate::system::SystemParams;
use crate::verdict::Totals;
use crate::verdict::Verdict;
use faer::c64;
use seal_flow::param::check;
use seal_flow::{Gas, OperatingPoint, SteadySeal, steady_seal};
use serde::Serialize;
use std::f64::consts::PI;

/// Validated two-fin seal geometry, metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SealGeometry {
    /// Seal radius R, m.
    radius: f64,
    /// Fin pitch (cavity length) L, m.
    pitch: f64,
    /// Cavity height s, m.
    height: f64,
    /// Effective inlet gap H1 = C_d·H (fin 1, high-pressure side), m.
    gap_inlet: f64,
    /// Effective exit gap H2 = C_d·H (fin 2, low-pressure side), m.
    gap_exit: f64,
}

/// Read access to the validated fields.
impl SealGeometry {
    /// Seal radius R, m.
    #[inline]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Fin pitch (cavity length) L, m.
    #[inline]
    pub fn pitch(&self) -> f64 {
        self.pitch
    }

    /// Cavity height s, m.
    #[inline]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Effective inlet gap H1 = C_d·H (fin 1, high-pressure side), m.
    #[inline]
    pub fn gap_inlet(&self) -> f64 {
        self.gap_inlet
    }

    /// Effective exit gap H2 = C_d·H (fin 2, low-pressure side), m.
    #[inline]
    pub fn gap_exit(&self) -> f64 {
        self.gap_exit
    }
}

impl SealGeometry {
    /// Validates the geometry.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `radius`, `pitch`, `height`,
    /// `gap_inlet` or `gap_exit` when not finite and > 0.
    pub fn new(radius: f64, pitch: f64, height: f64, gap_inlet: f64, gap_exit: f64) -> Result<Self, LinearError> {
        Ok(Self {
            radius: check::positive("radius", radius)?,
            pitch: check::positive("pitch", pitch)?,
            height: check::positive("height", height)?,
            gap_inlet: check::positive("gap_inlet", gap_inlet)?,
            gap_exit: check::positive("gap_exit", gap_exit)?,
        })
    }

    /// Cavity volume per unit circumferential length V_s = s L, m².
    pub fn cavity_area(&self) -> f64 {
        self.height * self.pitch
    }

    /// Seal surface S = 2πRL, m² (Eq. 33).
    pub fn surface(&self) -> f64 {
        2.0 * PI * self.radius * self.pitch
    }

    /// Gap forcing per radian F_a = (r + L/2)/H1 − (r − L/2)/H2 (Eq. 22 with
    /// unequal effective gaps), for torsion-centre offset `r` (m, + toward the
    /// low-pressure side).
    pub fn gap_forcing(&self, r: f64) -> f64 {
        let half = 0.5 * self.pitch;
        (r + half) / self.gap_inlet - (r - half) / self.gap_exit
    }

    /// Volume forcing per radian F_v = r/s (Eq. 22).
    pub fn volume_forcing(&self, r: f64) -> f64 {
        r / self.height
    }
}

/// A seal: gas, operating point and geometry, with its steady state solved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seal {
    /// The gas.
    gas: Gas,
    /// The operating point.
    operating: OperatingPoint,
    /// The geometry.
    geometry: SealGeometry,
    /// The steady state (docs/theory.md §1).
    steady: SteadySeal,
    swirl: f64,
    /// Honeycomb cells over the cavity (docs/theory.md §15): (γ/n) φ and
    /// the land's speed relative to the vibrating part (m/s); (0, 0) for a
    /// smooth land.
    #[serde(skip)]
    cells: (f64, f64),
}

/// Read access to the validated fields.
impl Seal {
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
    pub fn geometry(&self) -> &SealGeometry {
        &self.geometry
    }

    /// The steady state (docs/theory.md §1).
    #[inline]
    pub fn steady(&self) -> &SteadySeal {
        &self.steady
    }
}

/// The non-dimensional groups of one mode of a seal (docs/theory.md §2, §9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Groups {
    /// Ω = ω ρ_c V_s/(γ ṁ_s) (Eq. 14), in the frame of the vibrating part.
    pub omega: f64,
    /// St = ωR/(ND a_c) (Eq. 20), signed like ND; `None` (St = ∞) for ND = 0.
    pub st: Option<f64>,
    /// σ = 1/St, signed, 0 for ND = 0.
    pub sigma: f64,
    /// k = Ω/St = ND p_c V_s/(R ṁ_s a_c) (Eq. 37), signed.
    pub k: f64,
    /// The Doppler ratio ω_f/ω = 1 − ND U/(ωR) of the cavity swirl U (§9); 1 without swirl.
    pub doppler: f64,
    /// F_a, per radian (0 for a general shape: the forcing is in the shape).
    pub f_a: f64,
    /// F_v, per radian (0 for a general shape).
    pub f_v: f64,
    /// ẽh′ = γh′F_v/F_a; `None` when F_a = 0.
    pub eh: Option<f64>,
    /// ε = F_a Δθ/h′ (Eq. 25); `None` when F_a = 0.
    pub epsilon: Option<f64>,
}

/// The result for one mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy used.
    pub barotropy: Barotropy,
    /// The non-dimensional groups.
    pub groups: Groups,
    /// The harmonic response per unit modal amplitude.
    pub response: Response,
    /// p̂_c = Im(P)/ε₁ with ε₁ = F_a/h′; `None` when F_a = 0 or for a general shape.
    pub p_hat_c: Option<f64>,
    /// W̃ = sign(ẽh′) p̂_c (Eq. 33); `None` when F_a = 0 or for a general shape.
    pub w_tilde: Option<f64>,
    /// Work done by the gas on the seal per cycle, J: W = π S r p_c Δθ² Im(P)
    /// (Eq. 32; S = 2πRL) for torsion, 2π² R Δq² p_c Im(P conj δA) for a
    /// general shape (§10).
    pub work_per_cycle: f64,
    /// The work scale the verdict is judged against, J (§5).
    pub work_scale: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// Not unstable (W < 0 or neutral).
    pub stable: bool,
    /// Aerodynamic damping ratio ζ = −W/(4πE), E = ½ I ω² Δq²; `None` without I.
    pub damping_ratio: Option<f64>,
}

/// What the closed form has of its own inside a [`crate::Labyrinth`]: the
/// two-fin steady state as it was solved, and the cells' storage and land
/// speed. The gas, operating point, geometry and swirl are the labyrinth's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ClosedForm {
    steady: SteadySeal,
    cells: (f64, f64),
}

impl SealGeometry {
    /// The two-fin geometry of `g`, two fins at one radius (which
    /// [`SealGeometry::new`] accepted when the labyrinth was built).
    pub(crate) fn of_labyrinth(g: &crate::MultiGeometry) -> Self {
        let (h, s) = (g.gaps(), g.heights()[0]);
        Self { radius: g.radius(), pitch: g.pitch(), height: s, gap_inlet: h[0], gap_exit: h[1] }
    }
}

impl Seal {
    /// What the closed form keeps of this seal inside a labyrinth.
    pub(crate) fn own(&self) -> ClosedForm {
        ClosedForm { steady: self.steady, cells: self.cells }
    }

    /// The closed form of a labyrinth: its gas, operating point, two-fin
    /// geometry and swirl, with the closed form's own state.
    pub(crate) fn of_parts(
        gas: Gas,
        operating: OperatingPoint,
        geometry: SealGeometry,
        own: ClosedForm,
        swirl: f64,
    ) -> Self {
        Self { gas, operating, geometry, steady: own.steady, swirl, cells: own.cells }
    }

    /// Builds the seal and solves its steady state; no cavity swirl.
    ///
    /// # Errors
    /// [`LinearError::Flow`] from the steady state (for example p_e ≥ P0).
    ///
    /// # Examples
    /// ```
    /// use seal_flow::{Gas, OperatingPoint};
    /// use seal_linear::{Barotropy, Mode, Options, Seal, SealGeometry};
    /// let geo = SealGeometry::new(0.12, 7.9e-3, 5e-3, 1e-4, 1e-4).unwrap();
    /// let seal = Seal::new(Gas::new(1.4, 287.0).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap(), geo).unwrap();
    /// let mode = Mode::new(2450.0, 6, 3.95e-3, 1.0, None).unwrap();
    /// // docs/theory.md §9 (R_g = 287.0): W per unit Δθ² = +104.0554 J at U = 0, +34.37979 J at U = +100 m/s.
    /// let w0 = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
    /// let swirled = seal.with_swirl(100.0).unwrap();
    /// let w1 = swirled.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
    /// assert!((w0 - 104.0554).abs() < 1e-3 && (w1 - 34.37979).abs() < 1e-4);
    /// ```
    pub fn new(gas: Gas, operating: OperatingPoint, geometry: SealGeometry) -> Result<Self, LinearError> {
        let steady = steady_seal(&gas, &operating, geometry.gap_inlet, geometry.gap_exit, geometry.radius)?;
        Ok(Self { gas, operating, geometry, steady, swirl: 0.0, cells: (0.0, 0.0) })
    }

    /// The same seal with the cavity gas swirling at `u` (m/s, relative to
    /// the vibrating part, + toward +z; docs/theory.md §9).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl` when it is not finite.
    pub fn with_swirl(mut self, u: f64) -> Result<Self, LinearError> {
        self.swirl = check::finite("swirl", u)?;
        Ok(self)
    }

    /// The cavity swirl relative to the vibrating part, m/s.
    pub fn swirl(&self) -> f64 {
        self.swirl
    }

    /// The same seal with honeycomb cells over its cavity (docs/theory.md
    /// §15): `storage` = (γ/n) φ, the land moving at `land_speed` (m/s)
    /// relative to the vibrating part.
    pub(crate) fn with_cells(mut self, storage: f64, land_speed: f64) -> Self {
        self.cells = (storage, land_speed);
        self
    }

    /// (ω_land/ω)(γ/n) φ of a mode with σ = ND a_c/(ωR): the cells' storage
    /// at the frequency the land sees, ω_land/ω = 1 − σ U_land/a_c (§15).
    fn cell_storage(&self, sigma: f64) -> f64 {
        let (storage, land_speed) = self.cells;
        if storage == 0.0 { 0.0 } else { storage * (1.0 - sigma * land_speed / self.steady.a_c) }
    }

    /// Ω = ω ρ_c V_s/(γ ṁ_s) (Eq. 14) at angular frequency `w` (rad/s).
    pub fn omega_at(&self, w: f64) -> f64 {
        crate::cavity::omega(
            w,
            self.steady.rho_c,
            self.geometry.cavity_area(),
            self.gas.gamma(),
            self.steady.m_dot_per_length,
        )
    }

    /// The non-dimensional groups of `mode` (docs/theory.md §2, §9).
    pub fn groups(&self, mode: &Mode) -> Groups {
        let s = &self.steady;
        let g = &self.geometry;
        let w = mode.omega();
        let omega = self.omega_at(w);
        let nd = f64::from(mode.nodal_diameter());
        let st = (mode.nodal_diameter() != 0).then(|| w * g.radius / (nd * s.a_c));
        let k = nd * s.p_c * g.cavity_area() / (g.radius * s.m_dot_per_length * s.a_c);
        let doppler = 1.0 - nd * self.swirl / (w * g.radius);
        let (f_a, f_v) = match mode.torsion_centre() {
            Some(r) => (g.gap_forcing(r), g.volume_forcing(r)),
            None => (0.0, 0.0),
        };
        let h = s.state.h_prime;
        Groups {
            omega,
            st,
            sigma: st.map_or(0.0, |st| 1.0 / st),
            k,
            doppler,
            f_a,
            f_v,
            eh: (f_a != 0.0).then(|| self.gas.gamma() * h * f_v / f_a),
            epsilon: (f_a != 0.0).then(|| f_a * mode.amplitude() / h),
        }
    }

    /// The system parameters of a torsion `mode` with `barotropy` and
    /// `options` (a general shape gives its torsion-free part: F_a = F_v = 0).
    ///
    /// # Errors
    /// [`LinearError::Param`] if a group is not finite (extreme inputs).
    pub fn system(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<SystemParams, LinearError> {
        self.system_of(&self.groups(mode), barotropy, options)
    }

    /// The system parameters of already computed groups.
    fn system_of(&self, gr: &Groups, barotropy: Barotropy, options: Options) -> Result<SystemParams, LinearError> {
        SystemParams::from_forcing(
            gr.omega,
            gr.sigma,
            gr.f_a,
            gr.f_v,
            self.steady.state.h_prime,
            self.gas.gamma(),
            barotropy,
            options,
        )?
        .with_doppler(gr.doppler)?
        .with_cells(self.cell_storage(gr.sigma))
    }

    /// Evaluates `mode`: groups, response, work per cycle and verdict. A
    /// rigid rotation takes the 3×3 fast path; a general shape the
    /// labyrinth rows of docs/theory.md §10 with N = 2.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system; [`LinearError::Param`]
    /// when a result overflows.
    pub fn evaluate(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<ModeResult, LinearError> {
        let groups = self.groups(mode);
        let params = self.system_of(&groups, barotropy, options)?;
        let response = match mode.shape() {
            Shape::Torsion { .. } => solve_fixed(&params)?,
            Shape::General(shape) => self.general_response(&groups, shape, barotropy, options)?,
        };
        finite_result(self.result(mode, barotropy, groups, response))
    }

    /// P, Rh, V of a general shape through the labyrinth rows (N = 2).
    fn general_response(
        &self,
        groups: &Groups,
        shape: &GeneralShape,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<Response, LinearError> {
        check::count("gap_change", shape.gap_change().len(), 2, "one value per fin: 2 for a two-fin seal")?;
        let geo = &self.geometry;
        let st = &self.steady.state;
        let gaps = [geo.gap_inlet, geo.gap_exit];
        let a: Vec<c64> = shape.gap_change().iter().zip(gaps).map(|(d, h)| d / h).collect();
        let fv = [shape.area_change()[0] / geo.cavity_area()];
        let rows = crate::rows::Rows {
            gamma: self.gas.gamma(),
            g: &[st.g_inlet, st.g_exit],
            omega: &[groups.omega],
            doppler: &[groups.doppler],
            sigma: &[groups.sigma],
            gap_forcing: &a,
            volume_forcing: &fv,
            inflow: None,
            cells: Some(&[groups.omega * self.cell_storage(groups.sigma)]),
            barotropy,
            options,
        };
        let mut x = Vec::with_capacity(1);
        let residual = crate::rows::solve(&rows, &mut Default::default(), &mut x)?;
        Ok(Response { p: x[0][0], rh: x[0][1], v: x[0][2], residual })
    }

    /// Assembles the per-mode result from a solved response.
    fn result(&self, mode: &Mode, barotropy: Barotropy, groups: Groups, response: Response) -> ModeResult {
        let h = self.steady.state.h_prime;
        let p_c = self.steady.p_c;
        // Per unit modal amplitude squared first: the verdict and ζ stay
        // defined when Δq² underflows (W itself is then 0).
        let (work_unit, scale_unit) = match mode.shape() {
            Shape::Torsion { centre: r } => {
                let k = PI * self.geometry.surface() * r * p_c;
                (k * response.p.im, k.abs())
            }
            Shape::General(shape) => {
                let k = 2.0 * PI * PI * self.geometry.radius * p_c;
                let da = shape.area_change()[0];
                (k * (response.p * da.conj()).im, k * da.norm())
            }
        };
        // + 0.0: a work that is zero (no forcing) is +0, never −0.
        let t = Totals::of(mode, work_unit + 0.0, scale_unit);
        let (work, scale, verdict, damping_ratio) = (t.work, t.scale, t.verdict, t.damping_ratio);
        let p_hat_c = (groups.f_a != 0.0).then(|| response.p.im * h / groups.f_a);
        let w_tilde = p_hat_c.zip(groups.eh).map(|(p, e)| seal_w_tilde(e, p));
        ModeResult {
            mode: mode.clone(),
            barotropy,
            groups,
            response,
            p_hat_c,
            w_tilde,
            work_per_cycle: work,
            work_scale: scale,
            verdict,
            stable: verdict != Verdict::Unstable,
            damping_ratio,
        }
    }
}

/// W̃ = sign(ẽh′) p̂_c (Eq. 33), 0 at ẽh′ = 0.
fn seal_w_tilde(eh: f64, p_hat_c: f64) -> f64 {
    if eh == 0.0 { 0.0 } else { eh.signum() * p_hat_c }
}

/// Checks that a dimensional result is finite (extreme inputs can overflow).
fn finite_result(r: ModeResult) -> Result<ModeResult, LinearError> {
    let ok = r.work_per_cycle.is_finite()
        && r.work_scale.is_finite()
        && r.groups.omega.is_finite()
        && r.p_hat_c.is_none_or(f64::is_finite)
        && r.damping_ratio.is_none_or(f64::is_finite);
    if ok { Ok(r) } else { Err(LinearError::Overflow { quantity: "work per cycle" }) }
}
