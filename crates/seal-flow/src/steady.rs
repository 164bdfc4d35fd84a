//! The two-fin steady state (docs/theory.md §1): cavity pressure, choking and h′.

use crate::error::FlowError;
use crate::orifice::Orifice;
use crate::param::check;
use crate::roots::brent;
use serde::Serialize;

/// Relative abscissa tolerance of the steady-state root solve.
pub const STEADY_RTOL: f64 = 1e-15;

/// γ of air at ordinary temperatures: the default of case files and of
/// the command line's non-dimensional commands.
pub const AIR_GAMMA: f64 = 1.4;

/// R_g of air, J/(kg·K): the default of case files.
pub const AIR_R_GAS: f64 = 287.05;

/// A validated ideal gas: heat-capacity ratio γ and specific gas constant R_g.
///
/// # Examples
/// ```
/// let air = seal_flow::Gas::new(1.4, 287.05).unwrap();
/// assert!((air.sound_speed(300.0) - 347.2).abs() < 0.1);
/// assert!(seal_flow::Gas::new(1.0, 287.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gas {
    orifice: Orifice,
    r_gas: f64,
}

impl Gas {
    /// Builds the gas from γ (dimensionless) and R_g (J/(kg·K)).
    ///
    /// # Errors
    /// [`FlowError::Param`] naming `gamma` (must be finite and > 1) or
    /// `r_gas` (finite and > 0).
    pub fn new(gamma: f64, r_gas: f64) -> Result<Self, FlowError> {
        let orifice = Orifice::new(gamma)?;
        let r_gas = check::positive("r_gas", r_gas)?;
        Ok(Self { orifice, r_gas })
    }

    /// The heat-capacity ratio γ.
    pub fn gamma(&self) -> f64 {
        self.orifice.gamma()
    }

    /// The specific gas constant R_g, J/(kg·K).
    pub fn r_gas(&self) -> f64 {
        self.r_gas
    }

    /// The orifice function of this gas.
    pub fn orifice(&self) -> &Orifice {
        &self.orifice
    }

    /// The speed of sound √(γ R_g T), m/s, at static temperature `t` (K).
    pub fn sound_speed(&self, t: f64) -> f64 {
        (self.gamma() * self.r_gas * t).sqrt()
    }
}

/// The non-dimensional two-fin steady state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TwoFinState {
    /// Seal total pressure ratio π_T = P0/p_e.
    pub pi_t: f64,
    /// Effective exit-to-inlet gap ratio A2/A1.
    pub area_ratio: f64,
    /// Inlet-fin pressure ratio π_s = P0/p_c.
    pub pi_s: f64,
    /// Exit-fin pressure ratio π_c = p_c/p_e = π_T/π_s.
    pub pi_c: f64,
    /// Log-slope g(π_s) of the inlet fin (0 when choked).
    pub g_inlet: f64,
    /// Log-slope g(π_c) of the exit fin (0 when choked).
    pub g_exit: f64,
    /// h′ = 1 + g(π_s) + g(π_c) (Eq. 17), ≥ 1.
    pub h_prime: f64,
    /// Whether the inlet fin is choked (π_s ≥ π*).
    pub inlet_choked: bool,
    /// Whether the exit fin is choked (π_c ≥ π*).
    pub exit_choked: bool,
}

impl TwoFinState {
    /// The relative mass-balance residual |π_s f(π_s) − (A2/A1) f(π_c)| / (π_s f(π_s)).
    pub fn mass_balance_residual(&self, orifice: &Orifice) -> f64 {
        let lhs = self.pi_s * orifice.f_raw(self.pi_s);
        let rhs = self.area_ratio * orifice.f_raw(self.pi_c);
        (lhs - rhs).abs() / lhs
    }
}

/// Solves the two-fin steady state for total pressure ratio `pi_t` = P0/p_e
/// and effective area ratio `area_ratio` = A2/A1 (docs/theory.md §1):
/// π_s f(π_s) = (A2/A1) f(π_T/π_s), π_s ∈ (1, π_T), by Brent's method to
/// [`STEADY_RTOL`].
///
/// # Errors
/// [`FlowError::Param`] naming `pi_t` (must be finite and > 1) or
/// `area_ratio` (finite, from 1e-4 to 1e4); [`FlowError::Solve`] if double precision
/// runs out (π_T within ~1e-15 of 1).
///
/// # Examples
/// ```
/// let o = seal_flow::Orifice::new(1.4).unwrap();
/// let s = seal_flow::two_fin(&o, 2.0, 1.0).unwrap();
/// assert!((s.h_prime - 2.87191).abs() < 1e-5);
/// assert!(!s.exit_choked && !s.inlet_choked);
/// ```
pub fn two_fin(orifice: &Orifice, pi_t: f64, area_ratio: f64) -> Result<TwoFinState, FlowError> {
    let pi_t = check::greater_than("pi_t", pi_t, 1.0, "finite and > 1 (forward flow)")?;
    let area_ratio = check::area_ratio("area_ratio", area_ratio)?;
    // Solved in u = ln π_s ∈ (0, ln π_T), with ln π_c = ln π_T − u: as
    // π_T → 1 the variables π_s − 1 and π_c − 1 are lost to rounding (for an
    // area ratio of 1e4 at π_T = 1 + 1e-8, π_s − 1 ≈ 1e-16), their
    // logarithms are not. F < 0 at u = 0 (no inflow), F > 0 at u = ln π_T
    // (no outflow) and F is increasing, so the root is unique. The smaller
    // of ln π_s and ln π_c is the unknown (ln π_s for A2/A1 ≤ 1), so that it
    // carries the root's relative accuracy and the other is L minus it.
    let ln_pi_t = (pi_t - 1.0).ln_1p();
    let mass = |u: f64, v: f64| u.exp() * orifice.f_ln(u) - area_ratio * orifice.f_ln(v);
    let (u, v) = if area_ratio <= 1.0 {
        let u = brent(|u| mass(u, ln_pi_t - u), 0.0, ln_pi_t, STEADY_RTOL)?;
        (u, ln_pi_t - u)
    } else {
        let v = brent(|v| mass(ln_pi_t - v, v), 0.0, ln_pi_t, STEADY_RTOL)?;
        (ln_pi_t - v, v)
    };
    let (pi_s, pi_c) = (u.exp(), v.exp());
    if !(u > 0.0 && v > 0.0) {
        return Err(crate::roots::RootError::NotFinite { x: pi_s }.into());
    }
    let g_inlet = orifice.g_ln(u);
    let g_exit = orifice.g_ln(v);
    let h_prime = 1.0 + g_inlet + g_exit;
    if !h_prime.is_finite() {
        return Err(crate::roots::RootError::NotFinite { x: pi_s }.into());
    }
    Ok(TwoFinState {
        pi_t,
        area_ratio,
        pi_s,
        pi_c,
        g_inlet,
        g_exit,
        h_prime,
        inlet_choked: orifice.is_choked(pi_s),
        exit_choked: orifice.is_choked(pi_c),
    })
}

/// A validated operating point: supply total pressure and temperature and
/// exit static pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OperatingPoint {
    /// Supply (upstream) total pressure P0, Pa.
    pub p0: f64,
    /// Supply total temperature T0, K.
    pub t0: f64,
    /// Exit (downstream) static pressure p_e, Pa.
    pub pe: f64,
}

impl OperatingPoint {
    /// Builds the operating point from P0 (Pa), T0 (K) and p_e (Pa).
    ///
    /// # Errors
    /// [`FlowError::Param`] naming `p0`, `t0` or `pe` when not finite and > 0;
    /// [`FlowError::NoForwardFlow`] when p_e ≥ P0.
    pub fn new(p0: f64, t0: f64, pe: f64) -> Result<Self, FlowError> {
        let p0 = check::positive("p0", p0)?;
        let t0 = check::positive("t0", t0)?;
        let pe = check::positive("pe", pe)?;
        if pe >= p0 {
            return Err(FlowError::NoForwardFlow { p0, pe });
        }
        Ok(Self { p0, t0, pe })
    }

    /// π_T = P0/p_e.
    pub fn pi_t(&self) -> f64 {
        self.p0 / self.pe
    }
}

/// The dimensional two-fin steady state (docs/theory.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SteadySeal {
    /// The non-dimensional state (π_s, π_c, h′, choking).
    pub state: TwoFinState,
    /// Cavity static (= total) pressure p_c = P0/π_s, Pa.
    pub p_c: f64,
    /// Cavity density ρ_c = p_c/(R_g T0), kg/m³.
    pub rho_c: f64,
    /// Cavity temperature, equal to T0 (adiabatic seal, jet dissipated), K.
    pub t_c: f64,
    /// Cavity speed of sound a_c = √(γ R_g T0), m/s.
    pub a_c: f64,
    /// Leakage per unit circumferential length ṁ_s = H1 P0 f(π_s)/√(R_g T0), kg/(s·m).
    pub m_dot_per_length: f64,
    /// Total leakage 2πR ṁ_s, kg/s.
    pub m_dot: f64,
}

/// Solves the dimensional steady state of a two-fin seal of radius `radius`
/// (m) with effective gaps `h1` (inlet) and `h2` (exit) (m, C_d·H).
///
/// # Errors
/// [`FlowError::Param`] naming `gap_inlet`, `gap_exit` or `radius` when not
/// finite and > 0; the errors of [`two_fin`].
///
/// # Examples
/// ```
/// use seal_flow::{Gas, OperatingPoint, steady_seal};
/// let gas = Gas::new(1.4, 287.0).unwrap();
/// let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
/// let s = steady_seal(&gas, &op, 1e-4, 1e-4, 0.2).unwrap();
/// assert!((s.p_c - 2e5 / 1.230366).abs() < 1.0);
/// ```
pub fn steady_seal(gas: &Gas, op: &OperatingPoint, h1: f64, h2: f64, radius: f64) -> Result<SteadySeal, FlowError> {
    let h1 = check::positive("gap_inlet", h1)?;
    let h2 = check::positive("gap_exit", h2)?;
    let radius = check::positive("radius", radius)?;
    check::area_ratio("gap_exit/gap_inlet", h2 / h1)?;
    let state = two_fin(gas.orifice(), op.pi_t(), h2 / h1)?;
    let p_c = op.p0 / state.pi_s;
    let rt0 = gas.r_gas() * op.t0;
    let m_dot_per_length = h1 * op.p0 * gas.orifice().f_raw(state.pi_s) / rt0.sqrt();
    let m_dot = 2.0 * std::f64::consts::PI * radius * m_dot_per_length;
    let a_c = gas.sound_speed(op.t0);
    representable(&[
        ("p_c", p_c, "Pa"),
        ("rho_c", p_c / rt0, "kg/m^3"),
        ("a_c", a_c, "m/s"),
        ("m_dot_per_length", m_dot_per_length, "kg/(s m)"),
        ("m_dot", m_dot, "kg/s"),
    ])?;
    Ok(SteadySeal { state, p_c, rho_c: p_c / rt0, t_c: op.t0, a_c, m_dot_per_length, m_dot })
}

/// Checks that derived steady-state quantities `(name, value, unit)` are
/// finite and positive, as they are whenever their inputs' combination is
/// representable in double precision.
///
/// # Errors
/// [`FlowError::Overflow`] naming the first quantity that is not.
///
/// # Examples
/// ```
/// use seal_flow::{FlowError, representable};
/// assert!(representable(&[("rho_c", 2.3, "kg/m^3")]).is_ok());
/// let e = representable(&[("rho_c", f64::INFINITY, "kg/m^3")]).unwrap_err();
/// assert!(matches!(e, FlowError::Overflow { quantity: "rho_c", .. }));
/// ```
pub fn representable(quantities: &[(&'static str, f64, &'static str)]) -> Result<(), FlowError> {
    match quantities.iter().find(|(_, v, _)| !(v.is_finite() && *v > 0.0)) {
        Some(&(quantity, value, unit)) => Err(FlowError::Overflow { quantity, value, unit }),
        None => Ok(()),
    }
}
