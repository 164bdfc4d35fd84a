//! The dimensional seal: geometry, operating point and mode in SI units
//! turned into the non-dimensional groups (MODEL.md §2), the harmonic
//! response (§3) and the work per cycle in joules (§5, Eq. 32–33).

use crate::error::LinearError;
use crate::system::{Barotropy, Options, Response, SystemParams, solve_fixed};
use seal_flow::param::check;
use seal_flow::{Gas, OperatingPoint, ParamError, SteadySeal, steady_seal};
use serde::Serialize;
use std::f64::consts::PI;

/// Validated two-fin seal geometry, metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SealGeometry {
    /// Seal radius R, m.
    pub radius: f64,
    /// Fin pitch (cavity length) L, m.
    pub pitch: f64,
    /// Cavity height s, m.
    pub height: f64,
    /// Effective inlet gap H1 = C_d·H (fin 1, high-pressure side), m.
    pub gap_inlet: f64,
    /// Effective exit gap H2 = C_d·H (fin 2, low-pressure side), m.
    pub gap_exit: f64,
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

/// A validated vibration mode: a rigid rotation θ = Δθ sin(ωt + ND z/R)
/// about a torsion centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mode {
    /// Frequency f, Hz (ω = 2πf).
    pub frequency: f64,
    /// Nodal diameter ND ≥ 0.
    pub nodal_diameter: u32,
    /// Torsion-centre offset r from the cavity midpoint, m, positive toward
    /// the low-pressure side (fin 2).
    pub torsion_centre: f64,
    /// Rotation amplitude Δθ, rad.
    pub amplitude: f64,
    /// Modal inertia I about the torsion centre, kg·m², for the damping
    /// ratio: the whole ring's rotational inertia ∫ i dz, so that the
    /// vibration energy is E = ½ I ω² Δθ² for every ND (for a travelling
    /// wave the kinetic and potential energies are each ¼ I ω² Δθ² at every
    /// instant) and ζ = −W/(4πE). `None` when not known.
    pub modal_inertia: Option<f64>,
}

impl Mode {
    /// Validates the mode.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `frequency` (finite, > 0),
    /// `torsion_centre` (finite), `amplitude` (finite, > 0) or
    /// `modal_inertia` (finite, > 0).
    pub fn new(
        frequency: f64,
        nodal_diameter: u32,
        torsion_centre: f64,
        amplitude: f64,
        modal_inertia: Option<f64>,
    ) -> Result<Self, LinearError> {
        Ok(Self {
            frequency: check::positive("frequency", frequency)?,
            nodal_diameter,
            torsion_centre: check::finite("torsion_centre", torsion_centre)?,
            amplitude: check::positive("amplitude", amplitude)?,
            modal_inertia: modal_inertia.map(|i| check::positive("modal_inertia", i)).transpose()?,
        })
    }

    /// Angular frequency ω = 2πf, rad/s.
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.frequency
    }
}

/// A seal: gas, operating point and geometry, with its steady state solved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seal {
    /// The gas.
    pub gas: Gas,
    /// The operating point.
    pub operating: OperatingPoint,
    /// The geometry.
    pub geometry: SealGeometry,
    /// The steady state (MODEL.md §1).
    pub steady: SteadySeal,
}

/// The non-dimensional groups of one mode of a seal (MODEL.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Groups {
    /// Ω = ω ρ_c V_s/(γ ṁ_s) (Eq. 14).
    pub omega: f64,
    /// St = ωR/(ND a_c) (Eq. 20); `None` (St = ∞) for ND = 0.
    pub st: Option<f64>,
    /// σ = 1/St, 0 for ND = 0.
    pub sigma: f64,
    /// k = Ω/St = ND p_c V_s/(R ṁ_s a_c) (Eq. 37).
    pub k: f64,
    /// F_a, per radian.
    pub f_a: f64,
    /// F_v, per radian.
    pub f_v: f64,
    /// ẽh′ = γh′F_v/F_a; `None` when F_a = 0.
    pub eh: Option<f64>,
    /// ε = F_a Δθ/h′ (Eq. 25); `None` when F_a = 0.
    pub epsilon: Option<f64>,
}

/// The result for one mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy used.
    pub barotropy: Barotropy,
    /// The non-dimensional groups.
    pub groups: Groups,
    /// The harmonic response per unit Δθ.
    pub response: Response,
    /// p̂_c = Im(P)/ε₁ with ε₁ = F_a/h′; `None` when F_a = 0.
    pub p_hat_c: Option<f64>,
    /// W̃ = sign(ẽh′) p̂_c (Eq. 33); `None` when F_a = 0.
    pub w_tilde: Option<f64>,
    /// Work done by the gas on the seal per cycle
    /// W = π S r p_c Δθ² Im(P), J (Eq. 32; S = 2πRL).
    pub work_per_cycle: f64,
    /// W < 0: the gas absorbs energy from the vibration.
    pub stable: bool,
    /// Aerodynamic damping ratio ζ = −W/(2π I ω² Δθ²); `None` without I.
    pub damping_ratio: Option<f64>,
}

impl Seal {
    /// Builds the seal and solves its steady state.
    ///
    /// # Errors
    /// [`LinearError::Flow`] from the steady state (for example p_e ≥ P0).
    pub fn new(gas: Gas, operating: OperatingPoint, geometry: SealGeometry) -> Result<Self, LinearError> {
        let steady = steady_seal(&gas, &operating, geometry.gap_inlet, geometry.gap_exit, geometry.radius)?;
        Ok(Self { gas, operating, geometry, steady })
    }

    /// The non-dimensional groups of `mode` (MODEL.md §2).
    pub fn groups(&self, mode: &Mode) -> Groups {
        let s = &self.steady;
        let g = &self.geometry;
        let w = mode.omega();
        let omega = w * s.rho_c * g.cavity_area() / (self.gas.gamma() * s.m_dot_per_length);
        let nd = f64::from(mode.nodal_diameter);
        let st = (mode.nodal_diameter > 0).then(|| w * g.radius / (nd * s.a_c));
        let k = nd * s.p_c * g.cavity_area() / (g.radius * s.m_dot_per_length * s.a_c);
        let f_a = g.gap_forcing(mode.torsion_centre);
        let f_v = g.volume_forcing(mode.torsion_centre);
        let h = s.state.h_prime;
        Groups {
            omega,
            st,
            sigma: st.map_or(0.0, |st| 1.0 / st),
            k,
            f_a,
            f_v,
            eh: (f_a != 0.0).then(|| self.gas.gamma() * h * f_v / f_a),
            epsilon: (f_a != 0.0).then(|| f_a * mode.amplitude / h),
        }
    }

    /// The system parameters of `mode` with `barotropy` and `options`.
    ///
    /// # Errors
    /// [`LinearError::Param`] if a group is not finite (extreme inputs).
    pub fn system(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<SystemParams, LinearError> {
        let gr = self.groups(mode);
        SystemParams::new(
            gr.omega,
            gr.sigma,
            self.gas.gamma(),
            self.steady.state.h_prime,
            gr.f_a,
            gr.f_v,
            barotropy,
            options,
        )
    }

    /// Evaluates `mode`: groups, response, work per cycle and verdict.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system; [`LinearError::Param`]
    /// when a result overflows.
    pub fn evaluate(&self, mode: &Mode, barotropy: Barotropy, options: Options) -> Result<ModeResult, LinearError> {
        let groups = self.groups(mode);
        let params = self.system(mode, barotropy, options)?;
        let response = solve_fixed(&params)?;
        finite_result(self.result(mode, barotropy, groups, response))
    }

    /// Assembles the per-mode result from a solved response.
    fn result(&self, mode: &Mode, barotropy: Barotropy, groups: Groups, response: Response) -> ModeResult {
        let h = self.steady.state.h_prime;
        let r = mode.torsion_centre;
        let dtheta = mode.amplitude;
        let work = PI * self.geometry.surface() * r * self.steady.p_c * dtheta * dtheta * response.p.im;
        let p_hat_c = (groups.f_a != 0.0).then(|| response.p.im * h / groups.f_a);
        let w_tilde = p_hat_c.zip(groups.eh).map(|(p, e)| seal_w_tilde(e, p));
        let w = mode.omega();
        let damping_ratio = mode.modal_inertia.map(|i| -work / (2.0 * PI * i * w * w * dtheta * dtheta));
        ModeResult {
            mode: *mode,
            barotropy,
            groups,
            response,
            p_hat_c,
            w_tilde,
            work_per_cycle: work,
            stable: work < 0.0,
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
        && r.groups.omega.is_finite()
        && r.p_hat_c.is_none_or(f64::is_finite)
        && r.damping_ratio.is_none_or(f64::is_finite);
    if ok {
        Ok(r)
    } else {
        Err(ParamError {
            name: "case",
            value: r.work_per_cycle,
            range: "inputs whose work per cycle is representable in double precision",
        }
        .into())
    }
}
