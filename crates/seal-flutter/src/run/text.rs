//! `run`'s text: the decision first, then the steady state, the modes and
//! their groups, the swirl, and the per-ND tables, every line within 100
//! columns (docs/theory.md for every section it cites).

use super::{CRITICAL_SWIRL_BUDGET, CRITICAL_SWIRL_MAX_CAVITIES, RunResult, digits};
use crate::case::Case;
use crate::output::TEXT_COLUMNS;
use seal_linear::Verdict;
use std::fmt::Write as _;

fn fmt_opt(v: Option<f64>, width: usize, prec: usize) -> String {
    match v {
        Some(x) => format!("{x:>width$.prec$}"),
        None => format!("{:>width$}", if width > 0 { "-" } else { "" }),
    }
}

fn verdict(v: Verdict) -> &'static str {
    match v {
        Verdict::Stable => "stable",
        Verdict::Neutral => "neutral",
        Verdict::Unstable => "UNSTABLE",
    }
}

fn row(o: &mut String, name: &str, v: String, unit: &str) {
    let line = format!("  {name:<30} {v:>14} {unit}");
    let _ = writeln!(o, "{}", line.trim_end());
}

/// Land normals as `run` and the report print them: `[0.000, 1.000], …`.
pub fn normals_text(normals: &[[f64; 2]]) -> String {
    let text: Vec<String> = normals.iter().map(|n| format!("[{}, {}]", digits(n[0], 3), digits(n[1], 3))).collect();
    text.join(", ")
}

/// Which fins of a drawing have Vermes' carry-over, as `run` and the
/// report say it (docs/theory.md §13, §14): "carry-over (Vermes): fins 2,
/// 3, 4", with the fins the stepped default left without it.
pub fn carry_over_text(d: &seal_flow::discharge::Drawing) -> String {
    let list = |v: &[usize]| v.iter().map(usize::to_string).collect::<Vec<_>>().join(", ");
    if matches!(d.model, seal_flow::discharge::DischargeModel::Calibrated { .. }) {
        return "calibrated gaps (docs/theory.md section 16): H = gaps (c/at_clearances)^kappa as measured, carry-over included, so C_d here is the product C_d mu".to_owned();
    }
    let with = d.carry_over_fins();
    let without: Vec<usize> = (2..=d.fins.len()).filter(|j| !with.contains(j)).collect();
    match (with.is_empty(), without.is_empty()) {
        (true, _) => "carry-over: none (mu = 1 at every fin)".to_owned(),
        (false, true) => format!("carry-over (Vermes): fins {}", list(&with)),
        (false, false) => format!(
            "carry-over (Vermes): fins {}; none at fins {} (a step larger than the clearance or a riser breaks the jet; carry_over = \"vermes\" forces it)",
            list(&with),
            list(&without)
        ),
    }
}

/// The honeycomb block of `run`'s text (docs/theory.md §15), when the land
/// has cells.
fn honeycomb_text(o: &mut String, case: &Case) {
    let g = case.seal().geometry();
    let Some(h) = g.honeycomb() else { return };
    let list = |v: &[f64], d: usize| v.iter().map(|x| digits(*x, d)).collect::<Vec<_>>().join(", ");
    let ratios: Vec<f64> = (0..g.cavities()).map(|c| g.cell_ratio(c)).collect();
    let _ = writeln!(o, "\nhoneycomb lands (docs/theory.md section 15): cells at the cavity pressure, a capacitance");
    let _ = writeln!(o, "  {:<30} {} m", "cell depth d_k", list(h.depths(), 4));
    let _ = writeln!(o, "  {:<30} {}", "open fraction", digits(h.open_fraction(), 5));
    let _ = writeln!(o, "  {:<30} {}", "cell volume ratio phi_k", list(&ratios, 5));
    let process = match h.process() {
        seal_linear::CellProcess::Isentropic => "isentropic (n = gamma)",
        seal_linear::CellProcess::Isothermal => "isothermal (n = 1)",
    };
    let _ = writeln!(o, "  {:<30} {process}", "cell gas");
    match h.land_speed() {
        Some(u) => {
            let _ = writeln!(o, "  {:<30} {} m/s relative to the vibrating part", "land speed U_land_k", list(u, 4));
        }
        None => {
            let _ = writeln!(o, "  {:<30} not known (ND 0 only)", "land speed U_land_k");
        }
    }
    let _ = writeln!(o, "  {:<30} that of a smooth land (the cells' effect is not modelled)", "leakage");
}

/// A rigid motion per unit modal amplitude as `run` and the report print
/// it (docs/theory.md §14).
pub fn motion_text(mo: &seal_linear::Motion) -> String {
    format!(
        "axial {} m, radial {} m, rotation {} rad about (z_c, r_c) = ({}, {}) m",
        digits(mo.axial, 6),
        digits(mo.radial, 6),
        digits(mo.rotation, 6),
        digits(mo.centre[0], 6),
        digits(mo.centre[1], 6)
    )
}

/// The rigid motions the modes were made from and the gap and area changes
/// the chord rule gives (docs/theory.md §14), one block per distinct motion.
fn motion_shapes(o: &mut String, case: &Case) {
    let mut seen: Vec<seal_linear::Motion> = Vec::new();
    for cm in case.modes() {
        let (Some(mo), seal_linear::Shape::General(shape)) = (cm.motion(), cm.mode().shape()) else { continue };
        if seen.contains(mo) {
            continue;
        }
        seen.push(*mo);
        let nds: Vec<String> = case
            .modes()
            .iter()
            .filter(|m| m.motion() == Some(mo))
            .map(|m| m.mode().nodal_diameter().to_string())
            .collect();
        *o += &wrap(&format!(
            "\nrigid motion of the fin carrier (docs/theory.md section 14), ND {}: per unit modal amplitude",
            nds.join(", ")
        ));
        // The motion in pieces a line breaks between (motion_text's words).
        let pieces = [
            format!("axial {} m,", digits(mo.axial, 6)),
            format!("radial {} m,", digits(mo.radial, 6)),
            format!("rotation {} rad", digits(mo.rotation, 6)),
            format!("about (z_c, r_c) = ({}, {}) m", digits(mo.centre[0], 6), digits(mo.centre[1], 6)),
        ];
        *o += &list_lines("  ", &pieces, " ");
        let gap: Vec<String> = shape.gap_change().iter().map(|z| format!("{:.6e}", z.re)).collect();
        let area: Vec<String> = shape.area_change().iter().map(|z| format!("{:.6e}", z.re)).collect();
        *o += &list_lines(&format!("  {:<30} ", "gap change dH_j (m, + opening)"), &commas(gap), " ");
        *o += &list_lines(&format!("  {:<30} ", "area change dA_k (m^2/m)"), &commas(area), " ");
    }
}

/// The human report: the decision, the steady state, groups, the per-ND
/// table with the case's model and the Corral–Vega model side by side, the
/// damping where the case gives it, within 100 columns.
pub fn to_text(case: &Case, run: &RunResult, cv: &RunResult) -> String {
    to_text_beside(case, run, cv, &crate::decision::Beside::default())
}

/// [`to_text`] with what the run has `beside` the nominal point in its
/// decision.
pub fn to_text_beside(case: &Case, run: &RunResult, cv: &RunResult, beside: &crate::decision::Beside) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "seal-flutter run: {}", case.source());
    o += &wrap(&format!(
        "model: {} (exit temperature {}, through-flow momentum {}); compared with cv (isentropic Corral-Vega)",
        run.barotropy.name(),
        on(case.options().exit_temperature),
        on(case.options().throughflow_momentum),
    ));
    let decision = crate::decision::Decision::of(case, run, Some(cv)).beside(beside);
    o.push('\n');
    o += &wrap(&format!("decision: {}", decision.headline()));
    for note in decision.notes() {
        o += &crate::output::wrap(&note, TEXT_COLUMNS, 2);
    }
    if !decision.levers.is_empty() {
        o += "levers (computed from this run; docs/theory.md section 5):\n";
        for lever in &decision.levers {
            o += &crate::output::wrap(&format!("- {}", lever.text), TEXT_COLUMNS, 2);
        }
    }
    steady_text(&mut o, case);
    drawing_text(&mut o, case);
    stepped_text(&mut o, case);
    honeycomb_text(&mut o, case);
    if let Some(normals) = case.seal().geometry().land_normals() {
        let side = case.seal().geometry().land().name();
        o += &wrap(&format!(
            "\nland normals [n_z, n_r] per fin, absolute (docs/theory.md section 14; the land {side} the tips)"
        ));
        let items: Vec<String> =
            normals.iter().map(|n| format!("[{}, {}]", digits(n[0], 3), digits(n[1], 3))).collect();
        o += &list_lines("  ", &commas(items), " ");
    }
    motion_shapes(&mut o, case);
    groups_text(&mut o, case, run);
    swirl_text(&mut o, case, run);
    modes_text(&mut o, run, cv);
    damping_text(&mut o, run);
    if case.seal().fins() > 2 || run.modes.iter().any(|r| r.general_shape) {
        let _ = writeln!(o, "\nwork per cavity ({}), J", run.barotropy.name());
        for r in &run.modes {
            let cells: Vec<String> = r.cavity_work.iter().map(|w| format!("{w:+.4e}")).collect();
            o += &list_lines(&format!("  ND {:>4} {:>10} Hz: ", r.nd, digits(r.frequency, 2)), &cells, "  ");
        }
    }
    if decision.modes > 0 {
        o += &wrap(&format!(
            "\nunstable modes ({}): {} of {} aerodynamically (W > 0){}",
            run.barotropy.name(),
            decision.aerodynamically_unstable_modes,
            decision.modes,
            if decision.criterion == crate::decision::Criterion::Net {
                format!(", {} with the structure's damping (the decision above)", decision.unstable_modes)
            } else {
                String::new()
            }
        ));
    }
    for w in case.warnings() {
        o += &wrap(&format!("warning: {w}"));
    }
    o
}

fn on(b: bool) -> &'static str {
    if b { "on" } else { "off" }
}

/// A prose line (or a blank line and one) within [`TEXT_COLUMNS`].
fn wrap(text: &str) -> String {
    let blank = text.strip_prefix('\n');
    let w = crate::output::wrap(blank.unwrap_or(text), TEXT_COLUMNS, 0);
    if blank.is_some() { format!("\n{w}") } else { w }
}

/// `pieces` after `prefix`, `gap` between them, continued on lines
/// indented to the prefix's width, each within [`TEXT_COLUMNS`] (a line
/// breaks only between pieces).
fn list_lines(prefix: &str, pieces: &[String], gap: &str) -> String {
    let indent = prefix.chars().count();
    let mut out = String::new();
    let mut line = prefix.to_owned();
    let mut fresh = true;
    for piece in pieces {
        if !fresh && line.chars().count() + gap.len() + piece.chars().count() > TEXT_COLUMNS {
            out += &line;
            out.push('\n');
            line = " ".repeat(indent);
            fresh = true;
        }
        if !fresh {
            line += gap;
        }
        line += piece;
        fresh = false;
    }
    out += line.trim_end();
    out.push('\n');
    out
}

/// `items` with a comma after each but the last (the pieces of a list).
fn commas(items: Vec<String>) -> Vec<String> {
    let n = items.len();
    items.into_iter().enumerate().map(|(i, t)| if i + 1 < n { t + "," } else { t }).collect()
}

/// A value of the steady-state block: six significant digits.
fn six(x: f64) -> String {
    crate::output::sig(x, 6)
}

/// The steady state: the operating point, the fins' ratios, the cavities'
/// pressures and h′, the leakage (docs/theory.md section 1 or 8).
fn steady_text(o: &mut String, case: &Case) {
    let op = case.seal().operating();
    let section = if case.seal().fins() == 2 { "1" } else { "8" };
    let _ = writeln!(o, "\nsteady state (docs/theory.md section {section})");
    row(o, "supply total pressure p0", six(op.p0 * 1e-3), "kPa");
    row(o, "exit static pressure pe", six(op.pe * 1e-3), "kPa");
    row(o, "supply total temperature T0", six(op.t0), "K");
    row(o, "pressure ratio pi_T = p0/pe", six(op.pi_t()), "-");
    // One cavity (two fins, whether or not the closed form solves them):
    // the paper's steady state by name; more: a row per cavity.
    match case.seal().cavities() {
        1 => {
            let seal = case.seal();
            let (ratios, choked) = (seal.fin_ratios(), seal.choked());
            row(o, "inlet fin ratio pi_s = p0/pc", six(ratios[0]), "-");
            row(o, "exit fin ratio pi_c = pc/pe", six(ratios[1]), "-");
            row(o, "cavity pressure pc", six(seal.cavity_pressures()[0] * 1e-3), "kPa");
            row(o, "cavity density rho_c", six(seal.cavity_densities()[0]), "kg/m^3");
            row(o, "cavity sound speed a_c", six(seal.a_c()), "m/s");
            row(o, "h' = 1 + g(pi_s) + g(pi_c)", six(seal.h_primes()[0]), "-");
            row(o, "leakage per unit length", six(seal.m_dot_per_length()), "kg/(s m)");
            row(o, "leakage total", six(seal.m_dot()), "kg/s");
            let choked = match (choked[0], choked[1]) {
                (false, false) => "none",
                (true, false) => "inlet (fin 1)",
                (false, true) => "exit (fin 2)",
                (true, true) => "both",
            };
            row(o, "choked fins", choked.to_owned(), "");
        }
        _ => {
            let (seal, st) = (case.seal(), case.seal().state());
            let n = st.fins();
            row(o, "fins", n.to_string(), "");
            row(o, "cavity sound speed a_c", six(seal.a_c()), "m/s");
            row(o, "leakage per unit length", six(seal.m_dot_per_length()), "kg/(s m)");
            row(o, "leakage total", six(seal.m_dot()), "kg/s");
            let choked: Vec<String> = (1..=n).filter(|&j| st.choked[j - 1]).map(|j| j.to_string()).collect();
            let choked = if choked.is_empty() { vec!["none".to_owned()] } else { choked };
            *o += &list_lines(&format!("  {:<30} ", "choked fins"), &commas(choked), " ");
            let _ = writeln!(o, "  {:>6} {:>14} {:>12} {:>12}", "cavity", "p_k (kPa)", "fin ratio", "h'_k");
            for (k, h) in (1..n).zip(st.h_primes()) {
                let _ = writeln!(
                    o,
                    "  {:>6} {:>14} {:>12} {:>12}",
                    k,
                    six(seal.cavity_pressures()[k - 1] * 1e-3),
                    six(st.fin_ratios[k - 1]),
                    six(h)
                );
            }
            let _ = writeln!(o, "  {:>6} {:>14} {:>12}   (exit fin)", "", "", six(st.fin_ratios[n - 1]));
        }
    }
}

/// The effective gaps from the drawing (docs/theory.md section 13), lengths
/// in mm.
fn drawing_text(o: &mut String, case: &Case) {
    let Some(d) = &case.drawing() else { return };
    let _ =
        writeln!(o, "\neffective gaps from the drawing (docs/theory.md section 13): H = C_d mu c, dH = kappa (H/c) dc");
    let _ = writeln!(
        o,
        "  {:>4} {:>10} {:>10} {:>8} {:>9} {:>9} {:>9} {:>10} {:>9}",
        "fin", "c (mm)", "w (mm)", "w/c", "C_d", "mu", "kappa", "H (mm)", "dH/dc"
    );
    let five = |x: f64| crate::output::sig(x, 5);
    for (j, f) in d.fins.iter().enumerate() {
        let _ = writeln!(
            o,
            "  {:>4} {:>10} {:>10} {:>8} {:>9} {:>9} {:>9} {:>10} {:>9}",
            j + 1,
            five(f.clearance * 1e3),
            five(f.tip_width * 1e3),
            crate::output::sig(f.tip_width / f.clearance, 4),
            five(f.cd),
            five(f.mu),
            five(f.kappa),
            five(f.effective_gap * 1e3),
            five(f.gap_sensitivity())
        );
    }
    *o += &crate::output::wrap(&carry_over_text(d), TEXT_COLUMNS, 2);
    *o += &crate::output::wrap(
        "(the modes move the clearances; every mode's gap changes are dH, so it reads as a general shape)",
        TEXT_COLUMNS,
        2,
    );
}

/// The radii of a stepped seal (docs/theory.md section 14), in mm.
fn stepped_text(o: &mut String, case: &Case) {
    if !case.seal().is_stepped() {
        return;
    }
    let _ = writeln!(o, "\nstepped seal (docs/theory.md section 14): flows 2 pi R_j H_j, volumes 2 pi Rbar_k A_k");
    let mm = |v: &[f64]| v.iter().map(|x| crate::output::sig(x * 1e3, 6)).collect::<Vec<_>>();
    *o += &list_lines(&format!("  {:<30} ", "tip radii R_j (mm)"), &commas(mm(case.seal().tip_radii())), " ");
    *o += &list_lines(
        &format!("  {:<30} ", "cavity mean radii Rbar_k (mm)"),
        &commas(mm(&case.seal().cavity_radii())),
        " ",
    );
    let _ = writeln!(
        o,
        "  {:<30} {} mm (the mean tip radius)",
        "St and k quoted at R",
        crate::output::sig(case.seal().radius() * 1e3, 6)
    );
}

/// The mode and its groups (docs/theory.md sections 2, 10).
fn groups_text(o: &mut String, case: &Case, run: &RunResult) {
    let (Some(first), Some(m)) = (run.modes.first(), case.modes().first()) else { return };
    let _ = writeln!(o, "\nmode and groups (docs/theory.md sections 2, 10)");
    let freqs: std::collections::BTreeSet<u64> = case.modes().iter().map(|m| m.mode().frequency().to_bits()).collect();
    if freqs.len() == 1 {
        row(o, "frequency", six(m.mode().frequency()), "Hz");
    } else {
        row(o, "frequencies", freqs.len().to_string(), "(one per mode, in the table)");
    }
    // A rotation from the drawing is solved as its κ-scaled shape (§13).
    let centre = case.modes().first().and_then(|m| m.given_torsion_centre());
    match centre {
        Some(r) => {
            row(o, "torsion centre r", six(r * 1e3), &format!("mm (r/L = {})", digits(r / case.seal().pitch(), 4)));
            if m.mode().torsion_centre().is_none() {
                *o += &crate::output::wrap(
                    &format!(
                        "{:<30} the rotation's clearance changes times dH/dc (docs/theory.md section 13)",
                        "mode shape"
                    ),
                    TEXT_COLUMNS,
                    2,
                );
            }
        }
        None => {
            let _ = writeln!(o, "  {:<30} general (gap and area changes per unit amplitude)", "mode shape");
        }
    }
    row(o, "amplitude", crate::output::sig(m.mode().amplitude(), 4), if centre.is_some() { "rad" } else { "(modal)" });
    match first.groups {
        Some(gr) if m.mode().torsion_centre().is_some() => {
            let h = case.seal().h_primes()[0];
            row(o, "Omega (Eq. 14)", six(gr.omega), "");
            row(o, "Omega~ = Omega/h'", six(gr.omega / h), "");
            row(o, "F_a (gap forcing)", six(gr.f_a), "per rad");
            row(o, "F_v = r/s (volume forcing)", six(gr.f_v), "per rad");
            row(o, "e h' = gamma h' F_v/F_a", gr.eh.map_or("-".into(), six), "");
            row(o, "epsilon = F_a dtheta/h'", gr.epsilon.map_or("-".into(), six), "");
        }
        _ => {
            let list: Vec<String> = first.omega_cavities.iter().map(|x| digits(*x, 4)).collect();
            *o += &list_lines(&format!("  {:<30} ", "Omega_k per cavity"), &commas(list), " ");
        }
    }
}

/// The cavity swirl and the critical uniform swirl per mode (docs/theory.md
/// section 9).
fn swirl_text(o: &mut String, case: &Case, run: &RunResult) {
    let scanned = run.modes.iter().any(|r| r.critical_swirl.is_some());
    let swirls = case.swirl().iter().any(|&u| u != 0.0);
    if !scanned && !swirls && run.modes.iter().any(|r| r.nd != 0) {
        *o += &wrap(&format!(
            "\ncritical uniform swirl: not scanned ({} cavities x {} modes; the scan runs up to {CRITICAL_SWIRL_MAX_CAVITIES} cavities and {CRITICAL_SWIRL_BUDGET} cavities x modes): map --case FILE --swirl-range A:B maps W over the swirl",
            case.seal().cavities(),
            run.modes.len()
        ));
    }
    if !(scanned || swirls) {
        return;
    }
    let _ = writeln!(o, "\ncavity swirl (docs/theory.md section 9), m/s per cavity, + toward +z");
    let four = |v: &[f64]| v.iter().map(|u| digits(*u, 4)).collect::<Vec<_>>();
    *o += &list_lines(&format!("  {:<30} ", "relative to the vibrating part"), &commas(four(case.swirl())), " ");
    if let Some(st) = &case.swirl_stationary() {
        *o += &list_lines(&format!("  {:<30} ", "stationary frame (estimated)"), &commas(four(st)), " ");
    }
    let _ = writeln!(o, "  {:>4} {:>10}  omega_f/omega per cavity; critical uniform swirl (m/s)", "ND", "f (Hz)");
    for r in &run.modes {
        let mut items = commas(four(&r.doppler));
        let c = match r.critical_swirl.as_ref() {
            None => vec![format!(
                "not scanned (over {CRITICAL_SWIRL_MAX_CAVITIES} cavities, or over {CRITICAL_SWIRL_BUDGET} cavities x modes: use map --swirl-range)"
            )],
            Some(c) if c.is_empty() && r.verdict == Verdict::Neutral && r.nd != 0 => {
                vec!["none: W = 0 at every swirl (no net forcing)".into()]
            }
            Some(c) if c.is_empty() => vec!["none".into()],
            Some(c) => c.iter().map(|u| digits(*u, 3)).collect(),
        };
        // The Doppler ratios, then "; " and the critical swirls.
        if let Some(last) = items.last_mut() {
            last.push(';');
        }
        items.extend(commas(c));
        *o += &list_lines(&format!("  {:>4} {:>10}  ", r.nd, digits(r.frequency, 2)), &items, " ");
    }
}

/// The per-ND table: the groups, then W~, W and the verdict of the case's
/// model and W and the verdict of the CV model (99 columns).
fn modes_text(o: &mut String, run: &RunResult, cv: &RunResult) {
    let _ = writeln!(o, "\nper nodal diameter (W > 0: the gas feeds the vibration)");
    let _ = writeln!(
        o,
        "  {:>4} {:>9} {:>7} {:>8} {:>7} | {:>11} {:>11} {:>8} | {:>11} {:>8}",
        "ND",
        "f (Hz)",
        "St",
        "Omega",
        "e h'",
        format!("W~ {}", run.barotropy.name()),
        "W (J)",
        "verdict",
        "W (J) cv",
        "verdict"
    );
    let e = |w: f64| format!("{w:+.4e}");
    for (r, c) in run.modes.iter().zip(&cv.modes) {
        let _ = writeln!(
            o,
            "  {:>4} {:>9} {:>7} {:>8} {} | {:>11} {:>11} {:>8} | {:>11} {:>8}",
            r.nd,
            digits(r.frequency, 2),
            r.st.map_or_else(|| "inf".to_owned(), |x| crate::output::sig(x, 4)),
            crate::output::sig(r.omega, 5),
            fmt_opt(r.groups.and_then(|g| g.eh), 7, 4),
            r.w_tilde.map_or_else(|| "-".to_owned(), e),
            e(r.work_per_cycle),
            verdict(r.verdict),
            e(c.work_per_cycle),
            verdict(c.verdict),
        );
    }
}

/// The damping per mode where the case gives a modal inertia or mass: ζ =
/// −W/(4πE), the log decrement, and with ζ_s the net ζ and its verdict
/// (docs/theory.md section 5).
fn damping_text(o: &mut String, run: &RunResult) {
    if !run.modes.iter().any(|r| r.damping_ratio.is_some()) {
        return;
    }
    let net = run.modes.iter().any(|r| r.structural_damping.is_some());
    let _ = writeln!(o, "\ndamping per mode (zeta = -W/(4 pi E), zeta < 0 unstable; docs/theory.md section 5)");
    let net_head = if net { format!(" {:>10} {:>11} {:>8}", "zeta_s", "net zeta", "net") } else { String::new() };
    let _ = writeln!(o, "  {:>4} {:>9} {:>11} {:>11}{net_head}", "ND", "f (Hz)", "zeta", "log dec");
    let e = |v: Option<f64>| v.map_or_else(|| "-".to_owned(), |z| format!("{z:+.4e}"));
    for r in &run.modes {
        let n = if net {
            format!(
                " {:>10} {:>11} {:>8}",
                r.structural_damping.map_or_else(|| "-".to_owned(), |z| digits(z, 4)),
                e(r.net_damping_ratio()),
                r.net_verdict().map_or("-", verdict)
            )
        } else {
            String::new()
        };
        let _ = writeln!(
            o,
            "  {:>4} {:>9} {:>11} {:>11}{n}",
            r.nd,
            digits(r.frequency, 2),
            e(r.damping_ratio),
            e(r.log_decrement())
        );
    }
}
