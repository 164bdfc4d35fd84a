//! The steady cavity swirl of a labyrinth from the inlet pre-swirl and the
//! rotor speed (docs/theory.md §9, after Childs and Scharrer 1986, as in
//! ROSS's `LabyrinthSeal`).
//!
//! Per cavity k, in the stationary frame, per unit circumference:
//!
//! ```text
//! ṁ (U_k − U_{k−1}) = L (τ_r a_r − τ_s a_s),      U_0 = pre-swirl ratio × Ω_rot R
//! τ = ½ ρ_k n (|u| D_h/ν_k)^m |u| u,   u_r = Ω_rot R − U_k,   u_s = U_k,   n = 0.079, m = −0.25
//! D_h = 2(c + B)L/(c + B + L)
//! ```
//!
//! c is the gap of the cavity's inlet fin, B the fin height (the cavity
//! height), a_r and a_s the wetted lengths per pitch of the rotor and stator
//! ([`FinsOn`]). The left side rises and the right side falls with U_k, so
//! each U_k is the one root of a monotone scalar equation, bracketed between
//! the smallest and largest of U_{k−1}, 0 and Ω_rot R and refined by Brent's
//! method.
//!
//! A stepped seal (docs/theory.md §14) balances torques of the totals,
//! ṁ_tot (R̄_k U_k − R̄_{k−1} U_{k−1}) = 2π R̄_k² L (τ_r a_r − τ_s a_s), which is
//! the balance above at R̄_k (wall speed Ω_rot R̄_k, ṁ per unit circumference
//! at R̄_k) with U_{k−1} replaced by R̄_{k−1} U_{k−1}/R̄_k.

use crate::error::FlowError;
use crate::param::{ParamError, check};
use crate::roots::brent;
use serde::{Deserialize, Serialize};

/// Blasius coefficient n of the wall shear.
pub const BLASIUS_N: f64 = 0.079;
/// Blasius exponent m of the wall shear.
pub const BLASIUS_M: f64 = -0.25;
/// Relative tolerance of each refined cavity swirl.
pub const SWIRL_RTOL: f64 = 1e-14;

/// Which part carries the fins: it sets the wetted lengths a_r, a_s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FinsOn {
    /// Fins on the rotor: a_r = (2B + L)/L, a_s = 1.
    Rotor,
    /// Fins on the stator: a_r = 1, a_s = (2B + L)/L.
    Stator,
    /// Interlocking fins: a_r = a_s = (B + L)/L.
    Interlocking,
}

impl FinsOn {
    /// (a_r, a_s) for fin height `b` and pitch `l`.
    pub fn wetted(self, b: f64, l: f64) -> (f64, f64) {
        match self {
            FinsOn::Rotor => ((2.0 * b + l) / l, 1.0),
            FinsOn::Stator => (1.0, (2.0 * b + l) / l),
            FinsOn::Interlocking => ((b + l) / l, (b + l) / l),
        }
    }
}

/// Sutherland's law for air: μ = 1.458e-6 T^1.5/(T + 110.4) Pa·s (T in K).
pub fn sutherland_air(t: f64) -> f64 {
    1.458e-6 * t.powf(1.5) / (t + 110.4)
}

/// The inputs of the swirl estimate of one labyrinth.
#[derive(Debug, Clone, Copy)]
pub struct SwirlInputs<'a> {
    /// Leakage per unit circumference ṁ, kg/(s·m).
    pub m_dot_per_length: f64,
    /// Seal radius R, m.
    pub radius: f64,
    /// Fin pitch L, m.
    pub pitch: f64,
    /// Effective fin gaps, fin 1 (high-pressure side) first, m (N values).
    pub gaps: &'a [f64],
    /// Cavity heights = fin heights B, m (N − 1 values).
    pub heights: &'a [f64],
    /// Cavity pressures p_k, Pa (N − 1 values).
    pub cavity_pressures: &'a [f64],
    /// Cavity temperature (T0 in the adiabatic model), K.
    pub temperature: f64,
    /// Gas constant R_g, J/(kg·K).
    pub r_gas: f64,
    /// Rotor speed Ω_rot, rad/s, + toward +z.
    pub rotor_speed: f64,
    /// Inlet pre-swirl ratio U_0/(Ω_rot R).
    pub inlet_ratio: f64,
    /// Which part carries the fins.
    pub fins_on: FinsOn,
    /// Dynamic viscosity, Pa·s; `None` for Sutherland's law for air.
    pub viscosity: Option<f64>,
    /// Each cavity's mean radius R̄_k, m, for a stepped seal (docs/theory.md
    /// §14): cavity k's wall speed is Ω_rot R̄_k and its flow per unit
    /// circumference ṁ R/R̄_k (the total flow is one), the swirl entering
    /// cavity 1 is ratio × Ω_rot R̄_1, and the swirl entering cavity k > 1 is
    /// R̄_{k−1} U_{k−1}/R̄_k (the angular momentum carried through the fin).
    /// `None`: every cavity at `radius`.
    pub cavity_radii: Option<&'a [f64]>,
}

/// The steady swirl U_k of every cavity, m/s, in the stationary frame.
///
/// # Errors
/// [`FlowError::Param`] naming `rotor_speed`, `inlet_ratio`, `viscosity`,
/// `cavity_pressures` or `heights` for non-finite or non-physical inputs or
/// lists of the wrong length; [`FlowError::Solve`] if a root cannot be
/// refined.
///
/// # Examples
/// ```
/// use seal_flow::swirl::{FinsOn, SwirlInputs, estimate_swirl};
/// // One cavity at rest with no pre-swirl and a still rotor: no swirl.
/// let u = estimate_swirl(&SwirlInputs {
///     m_dot_per_length: 0.05, radius: 0.15, pitch: 7.9e-3, gaps: &[1.2e-4, 1.2e-4],
///     heights: &[5e-3], cavity_pressures: &[2e5], temperature: 300.0, r_gas: 287.05,
///     rotor_speed: 0.0, inlet_ratio: 0.0, fins_on: FinsOn::Stator, viscosity: None,
///     cavity_radii: None,
/// }).unwrap();
/// assert_eq!(u, vec![0.0]);
/// ```
pub fn estimate_swirl(inp: &SwirlInputs<'_>) -> Result<Vec<f64>, FlowError> {
    let m_dot = check::positive("m_dot_per_length", inp.m_dot_per_length)?;
    let radius = check::positive("radius", inp.radius)?;
    let l = check::positive("pitch", inp.pitch)?;
    let t = check::positive("temperature", inp.temperature)?;
    let r_gas = check::positive("r_gas", inp.r_gas)?;
    let omega = check::finite("rotor_speed", inp.rotor_speed)?;
    let ratio = check::finite("inlet_ratio", inp.inlet_ratio)?;
    let mu = match inp.viscosity {
        Some(v) => check::positive("viscosity", v)?,
        None => sutherland_air(t),
    };
    let nc = inp.cavity_pressures.len();
    if inp.heights.len() != nc || inp.gaps.len() != nc + 1 {
        return Err(ParamError {
            name: "heights",
            value: inp.heights.len() as f64,
            range: "one height and one pressure per cavity, one gap per fin",
        }
        .into());
    }
    if let Some(r) = inp.cavity_radii {
        check::count("cavity_radii", r.len(), nc, "one radius per cavity")?;
        for &x in r {
            check::positive("cavity_radii", x)?;
        }
    }
    let radius_of = |k: usize| inp.cavity_radii.map_or(radius, |r| r[k]);
    let mut u_prev = ratio * omega * radius_of(0);
    check::finite("inlet_ratio", u_prev)?;
    let mut out = Vec::with_capacity(nc);
    for k in 0..nc {
        // Cavity k's wall speed and flow per unit circumference at its own radius.
        let wall = omega * radius_of(k);
        let m_dot = m_dot * radius / radius_of(k);
        // The jet from cavity k − 1 keeps its angular momentum R̄_{k−1} U_{k−1}
        // through the fin (no torque acts on it there), so it enters cavity k
        // with the swirl R̄_{k−1} U_{k−1}/R̄_k: the torque balance of the totals
        // (docs/theory.md §14). The factor is exactly 1 at one radius.
        let u_in = if k == 0 { u_prev } else { u_prev * (radius_of(k - 1) / radius_of(k)) };
        let p = check::positive("cavity_pressures", inp.cavity_pressures[k])?;
        let b = check::positive("heights", inp.heights[k])?;
        let c = check::positive("gaps", inp.gaps[k])?;
        let rho = p / (r_gas * t);
        let nu = mu / rho;
        let dh = 2.0 * (c + b) * l / (c + b + l);
        let (a_r, a_s) = inp.fins_on.wetted(b, l);
        let tau = |u: f64| {
            let au = u.abs();
            if au == 0.0 { 0.0 } else { 0.5 * rho * BLASIUS_N * (au * dh / nu).powf(BLASIUS_M) * au * u }
        };
        let f = |u: f64| m_dot * (u - u_in) - l * (tau(wall - u) * a_r - tau(u) * a_s);
        let lo = u_in.min(0.0).min(wall);
        let hi = u_in.max(0.0).max(wall);
        let u = if lo == hi {
            lo
        } else {
            let (flo, fhi) = (f(lo), f(hi));
            if flo == 0.0 {
                lo
            } else if fhi == 0.0 {
                hi
            } else {
                brent(f, lo, hi, SWIRL_RTOL)?
            }
        };
        out.push(u);
        u_prev = u;
    }
    Ok(out)
}
