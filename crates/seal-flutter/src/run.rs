//! `seal-flutter run`: a case's steady state, groups and verdict per nodal
//! diameter, as a human report, JSON or CSV.

use crate::case::Case;
use crate::error::UserError;
use seal_linear::{Barotropy, ModeResult};
use serde_json::{Value, json};
use std::fmt::Write as _;

/// Every mode of a case evaluated with one barotropy.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The barotropy.
    pub barotropy: Barotropy,
    /// One result per mode, in the case's order.
    pub modes: Vec<ModeResult>,
}

/// Evaluates every mode of `case` with `barotropy` and the case's options.
///
/// # Errors
/// A one-line [`UserError`] naming the nodal diameter whose solve failed.
pub fn evaluate(case: &Case, barotropy: Barotropy) -> Result<RunResult, UserError> {
    let modes = case
        .modes
        .iter()
        .map(|m| {
            case.seal
                .evaluate(m, barotropy, case.options)
                .map_err(|e| UserError::new(format!("{}: ND {}: {e}", case.source, m.nodal_diameter)))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RunResult { barotropy, modes })
}

fn opt(v: Option<f64>) -> Value {
    v.map_or(Value::Null, Value::from)
}

/// The `--json` document: `{"steady": {...}, "modes": [...]}` plus the
/// model used.
pub fn to_json(case: &Case, run: &RunResult) -> Value {
    let s = &case.seal.steady;
    let modes: Vec<Value> = run
        .modes
        .iter()
        .map(|r| {
            json!({
                "nd": r.mode.nodal_diameter,
                "st": opt(r.groups.st),
                "omega": r.groups.omega,
                "k": r.groups.k,
                "eh": opt(r.groups.eh),
                "p_hat_c": opt(r.p_hat_c),
                "w_tilde": opt(r.w_tilde),
                "work_per_cycle": r.work_per_cycle,
                "stable": r.stable,
                "damping_ratio": opt(r.damping_ratio),
            })
        })
        .collect();
    json!({
        "case": case.source,
        "model": {
            "barotropy": run.barotropy.name(),
            "exit_temperature": case.options.exit_temperature,
            "throughflow_momentum": case.options.throughflow_momentum,
        },
        "steady": {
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
        },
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
            r.mode.nodal_diameter,
            cell(r.groups.st),
            r.groups.omega,
            r.groups.k,
            cell(r.groups.eh),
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

/// The human report: steady state, groups, the per-ND table with the
/// case's model and the Corral–Vega model side by side, and the least
/// stable nodal diameter.
pub fn to_text(case: &Case, run: &RunResult, cv: &RunResult) -> String {
    let s = &case.seal.steady;
    let g = &case.seal.geometry;
    let op = &case.seal.operating;
    let mut o = String::new();
    let _ = writeln!(o, "seal-flutter run: {}", case.source);
    let _ = writeln!(
        o,
        "model: {} (exit temperature {}, through-flow momentum {}); compared with cv (isentropic Corral-Vega)",
        run.barotropy.name(),
        if case.options.exit_temperature { "on" } else { "off" },
        if case.options.throughflow_momentum { "on" } else { "off" },
    );
    let _ = writeln!(o, "\nsteady state (MODEL.md section 1)");
    let rows: [(&str, String, &str); 12] = [
        ("supply total pressure p0", format!("{:.6e}", op.p0), "Pa"),
        ("exit static pressure pe", format!("{:.6e}", op.pe), "Pa"),
        ("supply total temperature T0", format!("{:.3}", op.t0), "K"),
        ("pressure ratio pi_T = p0/pe", format!("{:.6}", s.state.pi_t), "-"),
        ("inlet fin ratio pi_s = p0/pc", format!("{:.6}", s.state.pi_s), "-"),
        ("exit fin ratio pi_c = pc/pe", format!("{:.6}", s.state.pi_c), "-"),
        ("cavity pressure pc", format!("{:.6e}", s.p_c), "Pa"),
        ("cavity density rho_c", format!("{:.6}", s.rho_c), "kg/m^3"),
        ("cavity sound speed a_c", format!("{:.3}", s.a_c), "m/s"),
        ("h' = 1 + g(pi_s) + g(pi_c)", format!("{:.6}", s.state.h_prime), "-"),
        ("leakage per unit length", format!("{:.6e}", s.m_dot_per_length), "kg/(s m)"),
        ("leakage total", format!("{:.6e}", s.m_dot), "kg/s"),
    ];
    for (name, v, unit) in rows {
        let _ = writeln!(o, "  {name:<30} {v:>14} {unit}");
    }
    let choked = match (s.state.inlet_choked, s.state.exit_choked) {
        (false, false) => "none",
        (true, false) => "inlet (fin 1)",
        (false, true) => "exit (fin 2)",
        (true, true) => "both",
    };
    let _ = writeln!(o, "  {:<30} {:>14}", "choked fins", choked);
    if let Some(first) = run.modes.first() {
        let gr = first.groups;
        let m = first.mode;
        let _ = writeln!(o, "\nmode and groups (MODEL.md section 2)");
        let _ = writeln!(o, "  {:<30} {:>14.3} Hz", "frequency", m.frequency);
        let _ = writeln!(
            o,
            "  {:<30} {:>14.6e} m (r/L = {:.4})",
            "torsion centre r",
            m.torsion_centre,
            m.torsion_centre / g.pitch
        );
        let _ = writeln!(o, "  {:<30} {:>14.3e} rad", "amplitude", m.amplitude);
        let _ = writeln!(o, "  {:<30} {:>14.6}", "Omega (Eq. 14)", gr.omega);
        let _ = writeln!(o, "  {:<30} {:>14.6}", "Omega~ = Omega/h'", gr.omega / s.state.h_prime);
        let _ = writeln!(o, "  {:<30} {:>14.6} per rad", "F_a (gap forcing)", gr.f_a);
        let _ = writeln!(o, "  {:<30} {:>14.6} per rad", "F_v = r/s (volume forcing)", gr.f_v);
        let _ = writeln!(o, "  {:<30} {:>14}", "e h' = gamma h' F_v/F_a", fmt_opt(gr.eh, 0, 6));
        let _ = writeln!(o, "  {:<30} {:>14}", "epsilon = F_a dtheta/h'", fmt_opt(gr.epsilon, 0, 6));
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
    for (r, c) in run.modes.iter().zip(&cv.modes) {
        let st = r.groups.st.map_or_else(|| format!("{:>9}", "inf"), |x| format!("{x:>9.4}"));
        let _ = writeln!(
            o,
            "  {:>4} {} {:>9.4} {} | {} {:>+13.5e} {:>8} | {} {:>+13.5e} {:>8}",
            r.mode.nodal_diameter,
            st,
            r.groups.omega,
            fmt_opt(r.groups.eh, 9, 4),
            r.w_tilde.map_or_else(|| format!("{:>12}", "-"), |w| format!("{w:>+12.5e}")),
            r.work_per_cycle,
            verdict(r.stable),
            c.w_tilde.map_or_else(|| format!("{:>12}", "-"), |w| format!("{w:>+12.5e}")),
            c.work_per_cycle,
            verdict(c.stable),
        );
    }
    if let Some(worst) = run.modes.iter().max_by(|a, b| a.work_per_cycle.total_cmp(&b.work_per_cycle)) {
        let _ = writeln!(
            o,
            "\nleast stable: ND {} ({}), W = {:+.5e} J; margin to flutter -W = {:+.5e} J{}",
            worst.mode.nodal_diameter,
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
