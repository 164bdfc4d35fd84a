//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::{Case, CaseSeal};
use crate::error::UserError;
use seal_linear::{Barotropy, Groups};
use serde_json::{Value, json};
use std::fmt::Write as _;

/// One mode's result, for either kind of seal.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeRow {
    /// Nodal diameter.
    pub nd: u32,
    /// St (`None` for ND = 0).
    pub st: Option<f64>,
    /// Ω (of the first cavity for N fins).
    pub omega: f64,
    /// Ω_k of every cavity.
    pub omega_cavities: Vec<f64>,
    /// k = Ω/St (first cavity), 0 for ND = 0.
    pub k: f64,
    /// The two-fin groups (`None` for N ≥ 3 fins).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// Work per cycle, J.
    pub work_per_cycle: f64,
    /// Each cavity's share of the work, J.
    pub cavity_work: Vec<f64>,
    /// W < 0.
    pub stable: bool,
    /// ζ, with the modal inertia.
    pub damping_ratio: Option<f64>,
}

/// Every mode of a case evaluated with one barotropy.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The barotropy.
    pub barotropy: Barotropy,
    /// One row per mode, in the case's order.
    pub modes: Vec<ModeRow>,
}

/// Evaluates every mode of `case` with `barotropy` and the case's options.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
pub fn evaluate(case: &Case, barotropy: Barotropy) -> Result<RunResult, UserError> {
    let fail = |nd: u32, e: seal_linear::LinearError| UserError::new(format!("{}: ND {nd}: {e}", case.source));
    let modes = match &case.seal {
        CaseSeal::Two(seal) => case
            .modes
            .iter()
            .map(|m| {
                let r = seal.evaluate(m, barotropy, case.options).map_err(|e| fail(m.nodal_diameter, e))?;
                Ok(ModeRow {
                    nd: m.nodal_diameter,
                    st: r.groups.st,
                    omega: r.groups.omega,
                    omega_cavities: vec![r.groups.omega],
                    k: r.groups.k,
                    groups: Some(r.groups),
                    p_hat_c: r.p_hat_c,
                    w_tilde: r.w_tilde,
                    work_per_cycle: r.work_per_cycle,
                    cavity_work: vec![r.work_per_cycle],
                    stable: r.stable,
                    damping_ratio: r.damping_ratio,
                })
            })
            .collect::<Result<Vec<_>, UserError>>()?,
        CaseSeal::Multi(seal) => {
            let mut ws = seal_linear::MultiWorkspace::new();
            case.modes
                .iter()
                .map(|m| {
                    let r =
                        seal.evaluate_in(&mut ws, m, barotropy, case.options).map_err(|e| fail(m.nodal_diameter, e))?;
                    Ok(ModeRow {
                        nd: m.nodal_diameter,
                        st: r.st,
                        omega: r.omega[0],
                        k: r.st.map_or(0.0, |s| r.omega[0] / s),
                        omega_cavities: r.omega,
                        groups: None,
                        p_hat_c: None,
                        w_tilde: None,
                        work_per_cycle: r.work_per_cycle,
                        cavity_work: r.cavity_work,
                        stable: r.stable,
                        damping_ratio: r.damping_ratio,
                    })
                })
                .collect::<Result<Vec<_>, UserError>>()?
        }
    };
    Ok(RunResult { barotropy, modes })
}

fn opt(v: Option<f64>) -> Value {
    v.map_or(Value::Null, Value::from)
}

/// The `--json` document: `{"steady": {...}, "modes": [...]}` plus the
/// model used. With N ≥ 3 fins, `steady` gains `cavity_pressures` (Pa) and
/// `choked_fins` (1-based), each mode `cavity_work` (J), and the two-fin
/// quantities without an N-fin meaning (`h_prime`, `p_c`, `eh`, `p_hat_c`,
/// `w_tilde`) are null.
pub fn to_json(case: &Case, run: &RunResult) -> Value {
    let steady = match &case.seal {
        CaseSeal::Two(seal) => {
            let s = &seal.steady;
            json!({
                "fins": 2,
                "pi_t": s.state.pi_t,
                "pi_s": s.state.pi_s,
                "pi_c": s.state.pi_c,
                "h_prime": s.state.h_prime,
                "p_c": s.p_c,
                "rho_c": s.rho_c,
                "a_c": s.a_c,
                "m_dot": s.m_dot,
                "m_dot_per_length": s.m_dot_per_length,
                "inlet_choked": s.state.inlet_choked,
                "exit_choked": s.state.exit_choked,
            })
        }
        CaseSeal::Multi(seal) => {
            let st = &seal.state;
            let n = st.fins();
            let choked: Vec<usize> = (1..=n).filter(|&j| st.choked[j - 1]).collect();
            let h_cav: Vec<f64> = (1..n).map(|k| st.h_prime(k)).collect();
            json!({
                "fins": n,
                "pi_t": st.pi_t,
                "pi_s": st.fin_ratios[0],
                "pi_c": st.fin_ratios[n - 1],
                "h_prime": Value::Null,
                "h_prime_cavities": h_cav,
                "p_c": Value::Null,
                "cavity_pressures": seal.cavity_pressures,
                "a_c": seal.a_c,
                "m_dot": seal.m_dot,
                "m_dot_per_length": seal.m_dot_per_length,
                "inlet_choked": st.choked[0],
                "exit_choked": st.choked[n - 1],
                "choked_fins": choked,
            })
        }
    };
    let multi = matches!(case.seal, CaseSeal::Multi(_));
    let modes: Vec<Value> = run
        .modes
        .iter()
        .map(|r| {
            let mut v = json!({
                "nd": r.nd,
                "st": opt(r.st),
                "omega": r.omega,
                "k": r.k,
                "eh": opt(r.groups.and_then(|g| g.eh)),
                "p_hat_c": opt(r.p_hat_c),
                "w_tilde": opt(r.w_tilde),
                "work_per_cycle": r.work_per_cycle,
                "stable": r.stable,
                "damping_ratio": opt(r.damping_ratio),
            });
            if multi {
                v["cavity_work"] = json!(r.cavity_work);
                v["omega_cavities"] = json!(r.omega_cavities);
            }
            v
        })
        .collect();
    json!({
        "case": case.source,
        "model": {
            "barotropy": run.barotropy.name(),
            "exit_temperature": case.options.exit_temperature,
            "throughflow_momentum": case.options.throughflow_momentum,
        },
        "steady": steady,
        "modes": modes,
    })
}

fn cell(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x:e}"))
}

/// The `--csv` per-ND table (header line first; empty cells for null).
pub fn to_csv(run: &RunResult) -> String {
    let mut out = String::from("nd,st,omega,k,eh,p_hat_c,w_tilde,work_per_cycle_j,stable,damping_ratio\n");
    for r in &run.modes {
        let _ = writeln!(
            out,
            "{},{},{:e},{:e},{},{},{},{:e},{},{}",
            r.nd,
            cell(r.st),
            r.omega,
            r.k,
            cell(r.groups.and_then(|g| g.eh)),
            cell(r.p_hat_c),
            cell(r.w_tilde),
            r.work_per_cycle,
            r.stable,
            cell(r.damping_ratio),
        );
    }
    out
}

fn fmt_opt(v: Option<f64>, width: usize, prec: usize) -> String {
    match v {
        Some(x) => format!("{x:>width$.prec$}"),
        None => format!("{:>width$}", if width > 0 { "-" } else { "" }),
    }
}

fn verdict(stable: bool) -> &'static str {
    if stable { "stable" } else { "UNSTABLE" }
}

fn row(o: &mut String, name: &str, v: String, unit: &str) {
    let _ = writeln!(o, "  {name:<30} {v:>14} {unit}");
}

/// The human report: steady state, groups, the per-ND table with the
/// case's model and the Corral–Vega model side by side, and the least
/// stable nodal diameter.
pub fn to_text(case: &Case, run: &RunResult, cv: &RunResult) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "seal-flutter run: {}", case.source);
    let _ = writeln!(
        o,
        "model: {} (exit temperature {}, through-flow momentum {}); compared with cv (isentropic Corral-Vega)",
        run.barotropy.name(),
        if case.options.exit_temperature { "on" } else { "off" },
        if case.options.throughflow_momentum { "on" } else { "off" },
    );
    let (op, pitch) = match &case.seal {
        CaseSeal::Two(s) => (s.operating, s.geometry.pitch),
        CaseSeal::Multi(s) => (s.operating, s.geometry.pitch),
    };
    let section = if matches!(case.seal, CaseSeal::Two(_)) { "1" } else { "8" };
    let _ = writeln!(o, "\nsteady state (MODEL.md section {section})");
    row(&mut o, "supply total pressure p0", format!("{:.6e}", op.p0), "Pa");
    row(&mut o, "exit static pressure pe", format!("{:.6e}", op.pe), "Pa");
    row(&mut o, "supply total temperature T0", format!("{:.3}", op.t0), "K");
    row(&mut o, "pressure ratio pi_T = p0/pe", format!("{:.6}", op.pi_t()), "-");
    match &case.seal {
        CaseSeal::Two(seal) => {
            let s = &seal.steady;
            row(&mut o, "inlet fin ratio pi_s = p0/pc", format!("{:.6}", s.state.pi_s), "-");
            row(&mut o, "exit fin ratio pi_c = pc/pe", format!("{:.6}", s.state.pi_c), "-");
            row(&mut o, "cavity pressure pc", format!("{:.6e}", s.p_c), "Pa");
            row(&mut o, "cavity density rho_c", format!("{:.6}", s.rho_c), "kg/m^3");
            row(&mut o, "cavity sound speed a_c", format!("{:.3}", s.a_c), "m/s");
            row(&mut o, "h' = 1 + g(pi_s) + g(pi_c)", format!("{:.6}", s.state.h_prime), "-");
            row(&mut o, "leakage per unit length", format!("{:.6e}", s.m_dot_per_length), "kg/(s m)");
            row(&mut o, "leakage total", format!("{:.6e}", s.m_dot), "kg/s");
            let choked = match (s.state.inlet_choked, s.state.exit_choked) {
                (false, false) => "none",
                (true, false) => "inlet (fin 1)",
                (false, true) => "exit (fin 2)",
                (true, true) => "both",
            };
            row(&mut o, "choked fins", choked.to_owned(), "");
        }
        CaseSeal::Multi(seal) => {
            let st = &seal.state;
            let n = st.fins();
            row(&mut o, "fins", n.to_string(), "");
            row(&mut o, "cavity sound speed a_c", format!("{:.3}", seal.a_c), "m/s");
            row(&mut o, "leakage per unit length", format!("{:.6e}", seal.m_dot_per_length), "kg/(s m)");
            row(&mut o, "leakage total", format!("{:.6e}", seal.m_dot), "kg/s");
            let choked: Vec<String> = (1..=n).filter(|&j| st.choked[j - 1]).map(|j| j.to_string()).collect();
            row(&mut o, "choked fins", if choked.is_empty() { "none".into() } else { choked.join(", ") }, "");
            let _ = writeln!(o, "  {:>6} {:>14} {:>12} {:>12}", "cavity", "p_k (Pa)", "fin ratio", "h'_k");
            for k in 1..n {
                let _ = writeln!(
                    o,
                    "  {:>6} {:>14.6e} {:>12.6} {:>12.6}",
                    k,
                    seal.cavity_pressures[k - 1],
                    st.fin_ratios[k - 1],
                    st.h_prime(k)
                );
            }
            let _ = writeln!(o, "  {:>6} {:>14} {:>12.6}   (exit fin)", "", "", st.fin_ratios[n - 1]);
        }
    }
    if let (Some(first), Some(m)) = (run.modes.first(), case.modes.first()) {
        let _ = writeln!(o, "\nmode and groups (MODEL.md section 2)");
        let _ = writeln!(o, "  {:<30} {:>14.3} Hz", "frequency", m.frequency);
        let _ = writeln!(
            o,
            "  {:<30} {:>14.6e} m (r/L = {:.4})",
            "torsion centre r",
            m.torsion_centre,
            m.torsion_centre / pitch
        );
        let _ = writeln!(o, "  {:<30} {:>14.3e} rad", "amplitude", m.amplitude);
        match (first.groups, &case.seal) {
            (Some(gr), CaseSeal::Two(seal)) => {
                let h = seal.steady.state.h_prime;
                let _ = writeln!(o, "  {:<30} {:>14.6}", "Omega (Eq. 14)", gr.omega);
                let _ = writeln!(o, "  {:<30} {:>14.6}", "Omega~ = Omega/h'", gr.omega / h);
                let _ = writeln!(o, "  {:<30} {:>14.6} per rad", "F_a (gap forcing)", gr.f_a);
                let _ = writeln!(o, "  {:<30} {:>14.6} per rad", "F_v = r/s (volume forcing)", gr.f_v);
                let _ = writeln!(o, "  {:<30} {:>14}", "e h' = gamma h' F_v/F_a", fmt_opt(gr.eh, 0, 6));
                let _ = writeln!(o, "  {:<30} {:>14}", "epsilon = F_a dtheta/h'", fmt_opt(gr.epsilon, 0, 6));
            }
            _ => {
                let list: Vec<String> = first.omega_cavities.iter().map(|x| format!("{x:.4}")).collect();
                let _ = writeln!(o, "  {:<30} {}", "Omega_k per cavity", list.join(", "));
            }
        }
    }
    let _ = writeln!(o, "\nper nodal diameter (W > 0: the gas feeds the vibration)");
    let _ = writeln!(
        o,
        "  {:>4} {:>9} {:>9} {:>9} | {:>12} {:>13} {:>8} | {:>12} {:>13} {:>8}",
        "ND",
        "St",
        "Omega",
        "e h'",
        format!("W~ {}", run.barotropy.name()),
        "W (J)",
        "verdict",
        "W~ cv",
        "W (J)",
        "verdict"
    );
    let wt = |w: Option<f64>| w.map_or_else(|| format!("{:>12}", "-"), |w| format!("{w:>+12.5e}"));
    for (r, c) in run.modes.iter().zip(&cv.modes) {
        let st = r.st.map_or_else(|| format!("{:>9}", "inf"), |x| format!("{x:>9.4}"));
        let _ = writeln!(
            o,
            "  {:>4} {} {:>9.4} {} | {} {:>+13.5e} {:>8} | {} {:>+13.5e} {:>8}",
            r.nd,
            st,
            r.omega,
            fmt_opt(r.groups.and_then(|g| g.eh), 9, 4),
            wt(r.w_tilde),
            r.work_per_cycle,
            verdict(r.stable),
            wt(c.w_tilde),
            c.work_per_cycle,
            verdict(c.stable),
        );
    }
    if matches!(case.seal, CaseSeal::Multi(_)) {
        let _ = writeln!(o, "\nwork per cavity ({}), J", run.barotropy.name());
        for r in &run.modes {
            let cells: Vec<String> = r.cavity_work.iter().map(|w| format!("{w:+.4e}")).collect();
            let _ = writeln!(o, "  ND {:>4}: {}", r.nd, cells.join("  "));
        }
    }
    if let Some(worst) = run.modes.iter().max_by(|a, b| a.work_per_cycle.total_cmp(&b.work_per_cycle)) {
        let _ = writeln!(
            o,
            "\nleast stable: ND {} ({}), W = {:+.5e} J; margin to flutter -W = {:+.5e} J{}",
            worst.nd,
            verdict(worst.stable),
            worst.work_per_cycle,
            -worst.work_per_cycle,
            worst.damping_ratio.map_or_else(String::new, |z| format!(", damping ratio {z:+.5e}")),
        );
        let n_unstable = run.modes.iter().filter(|r| !r.stable).count();
        let _ = writeln!(o, "unstable nodal diameters ({}): {n_unstable} of {}", run.barotropy.name(), run.modes.len());
    }
    o
}
