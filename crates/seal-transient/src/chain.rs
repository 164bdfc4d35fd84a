//! The chained nonlinear cavities of an N-fin labyrinth at ND = 0
//! (docs/theory.md §8, §10).

use crate::{
    GapLaw, Phasor, Schedule, TransientError, TransientResult, TransientSettings, cavity_sources, check_settles,
    run_cycles,
};
use seal_flow::ParamError;
use seal_flow::param::check;
use seal_linear::Mode;
use std::f64::consts::PI;

/// The chained nonlinear cavities of an N-fin labyrinth at ND = 0 (docs/theory.md
/// §8 with the §7 equations cavity by cavity): per cavity k the two ODEs
///
/// ```text
/// d(ρ_k V_k)/dt        = ṁ_k − ṁ_{k+1}
/// d(p_k V_k)/dt /(γ−1) = ṁ_k c_p T_{k−1} − ṁ_{k+1} c_p T_k − p_k dV_k/dt
/// ṁ_j = A_j p_{j−1} f(p_{j−1}/p_j)/√(R_g T0)     (√(R_g T_{j−1}) with the exit-temperature option)
/// ```
///
/// with p_0 = P0, T_0 = T0, p_N = p_e, V_k = s_k L + Im(δA_k Δq e^{iωt}) and
/// A_j = H_j + Im(δH_j Δq e^{iωt}) (docs/theory.md §10; a rigid rotation is
/// δH_j = r − ξ_j, δA_k = L (r − ξ̄_k) with Δq = Δθ). A stepped seal
/// (docs/theory.md §14) passes 2πR_j A_j through fin j and holds 2πR̄_k V_k in
/// cavity k: per unit circumference at the reference radius R, fin j's gap
/// is scaled by R_j/R and cavity k's cross-section by R̄_k/R. Honeycomb
/// cells over cavity k (docs/theory.md §15) hold gas at p_k with the
/// density ρ_k (p_k/p̄_k)^(1/n) in their constant volume V_h,k, which the
/// cavity fills with its enthalpy and the cells empty with theirs: the
/// cavity's equations lose that exchange. Integrated like
/// [`simulate`](crate::simulate); returns W summed over the cavities (J). Only ND = 0 is
/// supported here.
///
/// # Errors
/// As [`simulate`](crate::simulate); [`TransientError::Param`] for ND ≠ 0.
pub fn simulate_multi(
    seal: &seal_linear::Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
) -> Result<TransientResult, TransientError> {
    simulate_multi_with_gaps(seal, mode, settings, None)
}

/// As [`simulate_multi`], with each fin's gap a nonlinear function of its
/// motion: `gap_law(j, s)` gives fin j's (0-based) gap A_j(t) for the
/// linear swing s = Im(δH_j Δq e^{iωt}) of the mode (instead of H_j + s),
/// e.g. the effective gap C_d(c) μ(c) c of a clearance c = c_j + s/(dH/dc)
/// from the drawing (docs/theory.md §13); `None` where the fin closes.
///
/// # Errors
/// As [`simulate_multi`]; [`TransientError::Rubbing`] where the law has no
/// gap.
pub fn simulate_multi_with_gaps(
    seal: &seal_linear::Labyrinth,
    mode: &Mode,
    settings: &TransientSettings,
    gap_law: Option<&GapLaw<'_>>,
) -> Result<TransientResult, TransientError> {
    nd_zero(mode)?;
    settings.validate()?;
    check_settles(mode, seal.omegas(mode.omega()).into_iter().fold(0.0, f64::max), settings)?;
    let geo = seal.geometry();
    let (nf, nc) = (geo.fins(), geo.cavities());
    let (gap_change, area_change) = phasors(geo, mode)?;
    let dq = mode.amplitude();
    let g = seal.gas().gamma();
    let rg = seal.gas().r_gas();
    let (p0, t0, pe) = (seal.operating().p0, seal.operating().t0, seal.operating().pe);
    let orifice = *seal.gas().orifice();
    let cp = g * rg / (g - 1.0);
    let w = mode.omega();
    let period = 2.0 * PI / w;
    let steps = settings.steps_per_period;
    let dt = period / steps as f64;
    // Per unit circumference at R: fin j passes R_j/R of its gap's flow and
    // cavity k holds R̄_k/R of its cross-section (both 1 for a straight seal).
    let fin_scale: Vec<f64> = geo.tip_radii().iter().map(|r| r / geo.radius()).collect();
    let cav_scale: Vec<f64> = (0..nc).map(|k| geo.cavity_radius(k) / geo.radius()).collect();
    let straight = geo.is_straight();
    let scaled = |x: f64, f: f64| if straight { x } else { x * f };
    let vol0: Vec<f64> = geo.heights().iter().enumerate().map(|(k, s)| scaled(s * geo.pitch(), cav_scale[k])).collect();
    let (cell_volume, index) = cell_volumes(geo, &vol0, g);
    let cells_at = |k: usize| Cells {
        volume: cell_volume[k],
        density: seal.cavity_densities()[k],
        pressure: seal.cavity_pressures()[k],
        index,
        gamma: g,
        r_gas: rg,
    };
    // Im((re + i im) Δq e^{iωt}) and its time derivative.
    let swing = |(re, im): (f64, f64), t: f64| dq * (re * (w * t).sin() + im * (w * t).cos());
    let rate = |(re, im): (f64, f64), t: f64| dq * w * (re * (w * t).cos() - im * (w * t).sin());
    let rhs = |t: f64, y: &[f64], dy: &mut [f64]| -> Result<(), TransientError> {
        let mut dw = 0.0;
        // Upstream state of fin j: (p, T) of cavity j − 1, the plenum for
        // j = 1; t_prev is the temperature of the region upstream of that.
        let (mut p_up, mut t_up, mut t_prev) = (p0, t0, t0);
        let mut m_in = 0.0;
        for j in 0..nf {
            let (p_dn, t_dn) = if j < nc {
                let vol = vol0[j] + scaled(swing(area_change[j], t), cav_scale[j]);
                let rho = y[2 * j] / vol;
                let p = (g - 1.0) * y[2 * j + 1] / vol;
                if !(rho.is_finite() && p.is_finite()) {
                    return Err(TransientError::Diverged { time: t });
                }
                (p, p / (rho * rg))
            } else {
                (pe, t_up)
            };
            if p_up.is_nan() || p_dn.is_nan() || p_up <= p_dn {
                return Err(TransientError::ReverseFlow { time: t, pressure: p_dn });
            }
            let s = swing(gap_change[j], t);
            let a = match gap_law {
                None => geo.gaps()[j] + s,
                Some(law) => {
                    law(j, s).ok_or(TransientError::Rubbing { fin: j + 1, gap: geo.gaps()[j], amplitude: dq })?
                }
            };
            let a = scaled(a, fin_scale[j]);
            let rt = if settings.exit_temperature { rg * t_up } else { rg * t0 };
            let m = a * p_up * orifice.f(p_up / p_dn).unwrap_or(0.0) / rt.sqrt();
            if j > 0 {
                // Cavity k = j − 1 (0-based), upstream of fin j, receives m_in at
                // its upstream temperature and loses m at its own.
                let k = j - 1;
                let dvol = scaled(rate(area_change[k], t), cav_scale[k]);
                (dy[2 * k], dy[2 * k + 1]) = cavity_sources(m_in, t_prev, m, t_up, cp, p_up, dvol);
                if cell_volume[k] > 0.0 {
                    let vol = vol0[k] + scaled(swing(area_change[k], t), cav_scale[k]);
                    let (dm, de) = cells_exchange(&cells_at(k), p_up, t_up, vol, dvol, dy[2 * k + 1]);
                    dy[2 * k] -= dm;
                    dy[2 * k + 1] -= de;
                }
                dw += (p_up - seal.cavity_pressures()[k]) * dvol;
            }
            m_in = m;
            p_up = p_dn;
            t_prev = t_up;
            t_up = t_dn;
        }
        dy[2 * nc] = dw;
        Ok(())
    };
    let n = 2 * nc + 1;
    let mut y = vec![0.0; n];
    for k in 0..nc {
        y[2 * k] = seal.cavity_densities()[k] * vol0[k];
        y[2 * k + 1] = seal.cavity_pressures()[k] * vol0[k] / (g - 1.0);
    }
    // Each entry's own scale for the periodicity residual: its steady value.
    let scales = y.clone();
    run_cycles(
        &mut y,
        Schedule { steps, dt, work_index: 2 * nc, scale: 2.0 * PI * geo.radius() },
        settings,
        &scales,
        rhs,
        |_| {},
        |t, y| {
            let vol = vol0[0] + scaled(swing(area_change[0], t), cav_scale[0]);
            (t, (g - 1.0) * y[1] / vol, vol)
        },
        &mut |_| {},
    )
}

/// The chained simulation's refusal of a mode of ND ≠ 0.
fn nd_zero(mode: &Mode) -> Result<(), TransientError> {
    if mode.nodal_diameter() != 0 {
        return Err(ParamError {
            name: "nd",
            value: f64::from(mode.nodal_diameter()),
            range: "0 (the chained N-fin simulation is ND 0 only)",
        }
        .into());
    }
    Ok(())
}

/// Honeycomb cells (docs/theory.md §15): per cavity the cells' volume
/// (rigid with their land, so constant; `vol0` the cavities' mean volumes)
/// and the cells' polytropic index (γ = `gamma` without cells).
fn cell_volumes(geo: &seal_linear::MultiGeometry, vol0: &[f64], gamma: f64) -> (Vec<f64>, f64) {
    let cell_volume: Vec<f64> = (0..geo.cavities()).map(|k| geo.cell_ratio(k) * vol0[k]).collect();
    let index = geo.honeycomb().map_or(gamma, |h| match h.process() {
        seal_linear::CellProcess::Isentropic => gamma,
        seal_linear::CellProcess::Isothermal => 1.0,
    });
    (cell_volume, index)
}

/// Per fin the gap change and per cavity the volume change per unit modal
/// amplitude as (in phase with sin ωt, with cos ωt): the rigid rotation
/// δH_j = r − ξ_j, δA_k = L (r − ξ̄_k), or the general shape (docs/theory.md
/// §10: A_j = H_j + Im(δH_j Δq e^{iωt})); refused where a fin's gap closes
/// within the amplitude.
pub(crate) fn phasors(
    geo: &seal_linear::MultiGeometry,
    mode: &Mode,
) -> Result<(Vec<Phasor>, Vec<Phasor>), TransientError> {
    let (nf, nc) = (geo.fins(), geo.cavities());
    let (gap_change, area_change): (Vec<Phasor>, Vec<Phasor>) = match mode.shape() {
        seal_linear::Shape::Torsion { centre: r } => (
            (1..=nf).map(|j| (r - geo.fin_position(j), 0.0)).collect(),
            (1..=nc).map(|k| (geo.pitch() * (r - geo.cavity_midpoint(k)), 0.0)).collect(),
        ),
        seal_linear::Shape::General(sh) => {
            check::count("gap_change", sh.gap_change().len(), nf, "one value per fin of the seal")?;
            (
                sh.gap_change().iter().map(|z| (z.re, z.im)).collect(),
                sh.area_change().iter().map(|z| (z.re, z.im)).collect(),
            )
        }
    };
    let dq = mode.amplitude();
    for (j, &(re, im)) in gap_change.iter().enumerate() {
        if dq * re.hypot(im) >= geo.gaps()[j] {
            return Err(TransientError::Rubbing { fin: j + 1, gap: geo.gaps()[j], amplitude: dq });
        }
    }
    Ok((gap_change, area_change))
}

/// A cavity's honeycomb cells (docs/theory.md §15): their volume, the
/// steady density and pressure of their gas (the cavity's), the polytropic
/// index n of its compression, γ and R_g.
struct Cells {
    volume: f64,
    density: f64,
    pressure: f64,
    index: f64,
    gamma: f64,
    r_gas: f64,
}

/// The mass and energy a cavity at pressure `p` and temperature `t`
/// (volume `vol`, changing at `dvol`) gives its cells per unit time, given
/// its energy source `source_e` without them (d(pV)/dt/(γ−1) = source_e
/// − the cells' share). The cell gas is at the cavity's pressure with the
/// density ρ_h0 (p/p̄)^(1/n); so the cells take ṁ_h = C dp/dt, C = V_h ρ_h/(n p),
/// carrying the cavity's enthalpy when they fill and their own when they
/// empty. With E = pV/(γ−1), dp/dt solves
/// dp/dt (V + (γ−1) C c_p T_x) = (γ−1) source_e − p dV/dt, and the sign of
/// the right side says which way the gas goes (the factor is positive).
fn cells_exchange(c: &Cells, p: f64, t: f64, vol: f64, dvol: f64, source_e: f64) -> (f64, f64) {
    let g = c.gamma;
    let cp = g * c.r_gas / (g - 1.0);
    let rho = c.density * (p / c.pressure).powf(1.0 / c.index);
    let capacity = c.volume * rho / (c.index * p);
    let push = (g - 1.0) * source_e - p * dvol;
    let t_exchange = if push > 0.0 { t } else { p / (rho * c.r_gas) };
    let dp = push / (vol + (g - 1.0) * capacity * cp * t_exchange);
    let m = capacity * dp;
    (m, m * cp * t_exchange)
}
