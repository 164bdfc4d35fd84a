//! The paper's Appendix A as tests of the cavity sources the nonlinear runs
//! integrate (`seal_transient::cavity_sources`, Eq. A.1): a rigid tank that
//! only discharges stays isentropic (p/ρ^γ constant, Eq. A.3); one that only
//! charges keeps p − (γ−1)H∞ρ constant (Eq. A.6), and charged from nearly
//! empty it ends at T = γT∞, where that line's slope dp/dρ = (γ−1)H∞ is the
//! isothermal one RT (the small-perturbation remark of the paper; about a
//! tank at T = T∞ the same line is the isentropic slope γRT∞ instead).
//!
//! The mass flows are the orifice function of Eq. 3, so the tank empties or
//! fills through the choked and unchoked regimes; the invariants do not
//! depend on ṁ(t), which is the point: the energy source must be c_p T of
//! the stream that crosses the boundary.

use seal_flow::Orifice;
use seal_transient::cavity_sources;

const GAMMA: f64 = 1.4;
const R: f64 = 287.05;
const CP: f64 = GAMMA * R / (GAMMA - 1.0);
const VOLUME: f64 = 1e-3; // m³
const AREA: f64 = 1e-6; // m², orifice area (C_d H per unit length times a length)

/// Integrates (ρV, pV/(γ−1)) with classical RK4 for `steps` steps of `dt`,
/// `flow(ρ, p)` giving (ṁ_in, ṁ_out); returns the (ρ, p) history.
fn integrate(
    rho0: f64,
    p0: f64,
    t_in: f64,
    dt: f64,
    steps: usize,
    flow: impl Fn(f64, f64) -> (f64, f64),
) -> Vec<(f64, f64)> {
    let rates = |y: [f64; 2]| -> [f64; 2] {
        let (rho, p) = (y[0] / VOLUME, (GAMMA - 1.0) * y[1] / VOLUME);
        let (m_in, m_out) = flow(rho, p);
        let (dm, de) = cavity_sources(m_in, t_in, m_out, p / (rho * R), CP, p, 0.0);
        [dm, de]
    };
    let mut y = [rho0 * VOLUME, p0 * VOLUME / (GAMMA - 1.0)];
    let mut out = vec![(rho0, p0)];
    for _ in 0..steps {
        let k1 = rates(y);
        let k2 = rates([y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]]);
        let k3 = rates([y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]]);
        let k4 = rates([y[0] + dt * k3[0], y[1] + dt * k3[1]]);
        for j in 0..2 {
            y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        out.push((y[0] / VOLUME, (GAMMA - 1.0) * y[1] / VOLUME));
    }
    out
}

#[test]
fn a_discharging_tank_stays_isentropic_eq_a3() {
    let o = Orifice::new(GAMMA).unwrap();
    let (p0, t0, pe) = (4e5, 300.0, 1e5);
    let rho0 = p0 / (R * t0);
    // Through the choked regime (p/pe > 1.89) into the unchoked one.
    let hist = integrate(rho0, p0, 0.0, 1e-3, 10_000, |rho, p| {
        let t = p / (rho * R);
        (0.0, AREA * p * o.f(p / pe).unwrap_or(0.0) / (R * t).sqrt())
    });
    let (rho_end, p_end) = *hist.last().unwrap();
    assert!(p_end < 0.6 * p0 && p_end / pe < o.pi_star(), "it discharged through both regimes: {p_end}");
    let s0 = p0 / rho0.powf(GAMMA);
    for &(rho, p) in &hist {
        assert!((p / rho.powf(GAMMA) / s0 - 1.0).abs() < 1e-10, "p/rho^gamma drifted at p = {p}");
    }
    // Not isothermal: the gas cooled as it expanded (T/T0 = (p/p0)^((γ−1)/γ)).
    let t_end = p_end / (rho_end * R);
    assert!((t_end / t0 - (p_end / p0).powf((GAMMA - 1.0) / GAMMA)).abs() < 1e-9, "{t_end}");
}

#[test]
fn a_charging_tank_follows_eq_a6_and_ends_at_gamma_times_the_supply_temperature() {
    let o = Orifice::new(GAMMA).unwrap();
    let (p_supply, t_supply) = (4e5, 300.0);
    let h_inf = CP * t_supply;
    // From nearly empty (1 % of the supply pressure, at the supply temperature).
    let (p_start, rho_start) = (4e3, 4e3 / (R * t_supply));
    let inflow = |_rho: f64, p: f64| (AREA * p_supply * o.f(p_supply / p).unwrap_or(0.0) / (R * t_supply).sqrt(), 0.0);
    let hist = integrate(rho_start, p_start, t_supply, 1e-3, 20_000, inflow);
    let c0 = p_start - (GAMMA - 1.0) * h_inf * rho_start;
    for &(rho, p) in &hist {
        assert!(((p - (GAMMA - 1.0) * h_inf * rho) - c0).abs() < 1e-9 * p, "Eq. A.6 drifted at p = {p}");
    }
    let (rho_end, p_end) = *hist.last().unwrap();
    assert!(p_end > 0.99 * p_supply, "the tank filled: {p_end}");
    // p = (γ−1)H∞ρ + c0 with c0 ≈ (1 − γ) of the start: T → γ T∞ as the
    // initial content becomes negligible (here to 1 %).
    let t_end = p_end / (rho_end * R);
    assert!((t_end / (GAMMA * t_supply) - 1.0).abs() < 0.01, "T/T_supply = {}", t_end / t_supply);
    // There the charge line's slope (γ−1)H∞ = γRT∞ equals RT_c: isothermal
    // small perturbations, neither the isentropic γRT_c nor, about
    // T = T∞, the isothermal RT∞.
    let slope = (GAMMA - 1.0) * h_inf;
    assert!((slope / (R * t_end) - 1.0).abs() < 0.01);
    assert!((slope / (GAMMA * R * t_end) - 1.0).abs() > 0.25);
    // Not isentropic: the tank's p/ρ^γ exceeds the supply gas's by γ^γ
    // (the jet's kinetic energy was dissipated at the same pressure).
    let supply = p_supply / (p_supply / (R * t_supply)).powf(GAMMA);
    let ratio = p_end / rho_end.powf(GAMMA) / supply;
    assert!((ratio / GAMMA.powf(GAMMA) - 1.0).abs() < 0.02, "{ratio}");
}
