//! The report's input, steady-state and per-mode tables: one format per column (five
//! significant digits, no sign on a positive input), lengths in mm and
//! pressures in kPa.

use super::{escape, opt, sci, verdict_class};
use crate::case::Case;
use crate::run::{RunResult, digits};
use seal_linear::Verdict;
use std::fmt::Write as _;

pub(super) fn row(o: &mut String, name: &str, value: String, unit: &str) {
    let _ = writeln!(o, "<tr><th class=\"l\">{name}</th><td>{value}</td><td class=\"l\">{unit}</td></tr>");
}

/// Every value of the report's tables in one format: five significant
/// digits, no sign on a positive input (crate::output::sig).
pub(super) fn num(x: f64) -> String {
    crate::output::sig(x, 5)
}

/// Metres as millimetres, the report's one length unit.
pub(super) fn mm(x: f64) -> String {
    num(x * 1e3)
}

pub(super) fn list(v: &[f64], f: fn(f64) -> String) -> String {
    v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(", ")
}

/// The inputs with units and the case file echoed: one format (five
/// significant digits), lengths in mm and pressures in kPa.
pub(super) fn inputs_section(o: &mut String, case: &Case, case_text: &str, id: &str) {
    let s = case.seal();
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Inputs</h2>\n<table>\n<tr><th class=\"l\">quantity</th><th>value</th><th class=\"l\">unit</th></tr>\n"
    );
    row(o, "heat-capacity ratio γ", num(s.gas().gamma()), "–");
    row(o, "gas constant R_g", num(s.gas().r_gas()), "J/(kg K)");
    let op = s.operating();
    row(o, "supply total pressure p0", num(op.p0 * 1e-3), "kPa");
    row(o, "supply total temperature T0", num(op.t0), "K");
    row(o, "exit static pressure pe", num(op.pe * 1e-3), "kPa");
    row(o, "pressure ratio π_T = p0/pe", num(op.pi_t()), "–");
    row(o, "fins N", s.fins().to_string(), "");
    if s.is_stepped() {
        row(o, "tip radii R_j", list(s.tip_radii(), mm), "mm");
    } else {
        row(o, "seal radius R", mm(s.radius()), "mm");
    }
    let geometry = s.geometry();
    if geometry.land() == seal_linear::Land::Inside || geometry.land_normals().is_some() {
        row(o, "land", format!("{} the tips", geometry.land().name()), "");
    }
    if let Some(normals) = geometry.land_normals() {
        row(o, "land normals [n_z, n_r] per fin", crate::run::normals_text(normals), "– (absolute (z, r), normalised)");
    }
    row(o, "fin pitch L", mm(s.pitch()), "mm");
    row(o, "cavity heights s_k", list(s.heights(), mm), "mm");
    row(o, "effective gaps H_j", list(s.gaps(), mm), "mm");
    if let Some(d) = &case.drawing() {
        row(o, "clearances c_j (from the drawing)", list(&d.clearances(), mm), "mm");
    }
    if let Some(h) = geometry.honeycomb() {
        row(o, "honeycomb cell depth d_k (docs/theory.md §15)", list(h.depths(), mm), "mm");
        row(o, "honeycomb open fraction", num(h.open_fraction()), "–");
        row(o, "cell gas", h.process().name().to_owned(), "");
        match h.land_speed() {
            Some(u) => row(o, "land speed U_land,k (relative to the vibrating part)", list(u, num), "m/s"),
            None => row(o, "land speed U_land,k", "not known (ND 0 only)".into(), ""),
        }
    }
    let freqs: std::collections::BTreeSet<u64> = case.modes().iter().map(|m| m.mode().frequency().to_bits()).collect();
    row(
        o,
        "modes",
        format!("{} ({} frequenc{})", case.modes().len(), freqs.len(), if freqs.len() == 1 { "y" } else { "ies" }),
        "",
    );
    if let Some(m) = case.modes().first() {
        // A rotation from the drawing is solved as its κ-scaled shape (§13).
        let centre = case.modes().first().and_then(|m| m.given_torsion_centre());
        match centre {
            Some(r) => row(o, "torsion centre r", mm(r), "mm (+ toward the low-pressure side)"),
            None => row(o, "mode shape", "general (gap and area changes)".into(), "per unit modal amplitude"),
        }
        row(o, "amplitude", num(m.mode().amplitude()), if centre.is_some() { "rad" } else { "(modal)" });
    }
    if case.swirl().iter().any(|&u| u != 0.0) {
        row(o, "cavity swirl U_k (relative to the vibrating part)", list(case.swirl(), num), "m/s");
    }
    if let Some(u) = &case.swirl_stationary() {
        row(o, "cavity swirl, stationary frame (estimated, docs/theory.md §9)", list(u, num), "m/s");
    }
    o.push_str("</table>\n");
    let _ = write!(
        o,
        "<details>\n<summary>The case file as read ({} bytes)</summary>\n<pre>{}</pre>\n</details>\n",
        case_text.len(),
        escape(case_text)
    );
    for (name, text) in case.input_files() {
        let _ = write!(
            o,
            "<details>\n<summary>Input <code>{}</code> as read ({} bytes)</summary>\n<pre>{}</pre>\n</details>\n",
            escape(name),
            text.len(),
            escape(text)
        );
    }
    o.push_str("</section>\n");
}

/// The steady state per fin and per cavity.
pub(super) fn steady_section(o: &mut String, case: &Case, id: &str) {
    let s = case.seal();
    let n = s.fins();
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Steady state</h2>\n<p>Leakage {} kg/s in total ({} kg/(s m) per unit circumference), sound speed a_c = {} m/s (docs/theory.md §1, §8).</p>\n",
        num(s.m_dot()),
        num(s.m_dot_per_length()),
        num(s.a_c())
    );
    let (ratios, choked, gaps) = (s.fin_ratios(), s.choked(), s.gaps());
    let radii = s.tip_radii();
    o.push_str("<h3>Per fin</h3>\n<table>\n<tr><th>fin</th><th>pressure ratio p<sub>j−1</sub>/p<sub>j</sub></th><th>choked</th><th>effective gap H (mm)</th>");
    if s.is_stepped() {
        o.push_str("<th>tip radius (mm)</th>");
    }
    if case.drawing().is_some() {
        o.push_str("<th>clearance c (mm)</th><th>tip width w (mm)</th><th>w/c</th><th>C_d</th><th>μ</th><th>κ</th><th>dH/dc</th>");
    }
    o.push_str("</tr>\n");
    for j in 0..n {
        let _ = write!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            j + 1,
            num(ratios[j]),
            if choked[j] { "yes" } else { "no" },
            mm(gaps[j])
        );
        if s.is_stepped() {
            let _ = write!(o, "<td>{}</td>", mm(radii[j]));
        }
        if let Some(f) = case.drawing().and_then(|d| d.fins.get(j)) {
            let _ = write!(
                o,
                "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
                mm(f.clearance),
                mm(f.tip_width),
                num(f.tip_width / f.clearance),
                num(f.cd),
                num(f.mu),
                num(f.kappa),
                num(f.gap_sensitivity())
            );
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n");
    if case.drawing().is_some() {
        o.push_str("<p>From the drawing (docs/theory.md §13): H = C<sub>d</sub> μ c; a mode's clearance change δc moves the effective gap by δH = κ (H/c) δc, so dH/dc = κ C<sub>d</sub> μ (1 for effective gaps given directly).</p>\n");
        if let Some(d) = &case.drawing() {
            let _ = writeln!(o, "<p>{}.</p>", escape(&crate::run::carry_over_text(d)));
        }
    }
    o.push_str("<h3>Per cavity</h3>\n<table>\n<tr><th>cavity</th><th>p<sub>k</sub> (kPa)</th><th>ρ<sub>k</sub> (kg/m³)</th><th>h′<sub>k</sub></th><th>swirl U<sub>k</sub> (m/s)</th>");
    if case.swirl_stationary().is_some() {
        o.push_str("<th>estimated U<sub>k</sub>, stationary (m/s)</th>");
    }
    let cells = s.geometry().honeycomb().is_some();
    if cells {
        o.push_str("<th>cell volume ratio φ<sub>k</sub></th>");
    }
    o.push_str("</tr>\n");
    let (p, rho, h) = (s.cavity_pressures(), s.cavity_densities(), s.h_primes());
    for k in 0..s.cavities() {
        let _ = write!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            k + 1,
            num(p[k] * 1e-3),
            num(rho[k]),
            num(h[k]),
            num(case.swirl().get(k).copied().unwrap_or(0.0))
        );
        if let Some(u) = case.swirl_stationary().as_ref().and_then(|u| u.get(k)) {
            let _ = write!(o, "<td>{}</td>", num(*u));
        }
        if cells {
            let _ = write!(o, "<td>{}</td>", num(s.geometry().cell_ratio(k)));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n");
    if cells {
        o.push_str("<p>Honeycomb cells (docs/theory.md §15): gas at the cavity's pressure in a volume φ<sub>k</sub> times the cavity's, a capacitance on the cavity; the leakage is that of a smooth land (the cells' effect on it is not modelled).</p>\n");
    }
    o.push_str("</section>\n");
}

/// The per-mode table, the least stable mode's row (`least`) highlighted.
pub(super) fn modes_section(o: &mut String, run: &RunResult, least: Option<usize>, id: &str) {
    let net = run.modes.iter().any(|m| m.structural_damping.is_some());
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Modes ({})</h2>\n<table>\n<tr><th>ND</th><th>f (Hz)</th><th>St</th><th>W (J per cycle)</th><th>ζ</th><th>δ (log decrement)</th>",
        run.barotropy.name()
    );
    if net {
        o.push_str("<th>ζ_s</th><th>net ζ</th><th>net verdict</th>");
    }
    o.push_str("<th>verdict</th></tr>\n");
    for (i, m) in run.modes.iter().enumerate() {
        let _ = write!(
            o,
            "<tr{}><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            if least == Some(i) { " class=\"least\"" } else { "" },
            m.nd,
            digits(m.frequency, 3),
            m.st.map_or_else(|| "∞".to_owned(), |s| digits(s, 4)),
            sci(m.work_per_cycle),
            opt(m.damping_ratio),
            opt(m.log_decrement())
        );
        if net {
            let nv = m.net_verdict();
            let _ = write!(
                o,
                "<td>{}</td><td>{}</td><td class=\"v-{}\">{}</td>",
                opt(m.structural_damping),
                opt(m.net_damping_ratio()),
                nv.map_or("neutral", verdict_class),
                nv.map_or("–", Verdict::name)
            );
        }
        let _ = writeln!(o, "<td class=\"v-{}\">{}</td></tr>", verdict_class(m.verdict), m.verdict.name());
    }
    o.push_str("</table>\n<p>W &gt; 0: the gas feeds the vibration (unstable); ζ = −W/(4πE) and δ = 2πζ/√(1 − ζ²) need a modal inertia or mass (docs/theory.md §5).");
    if run.modes.iter().any(|m| m.damping_ratio.is_none()) {
        o.push_str(" Where ζ is “–”, give <code>modal_inertia</code> (kg m², a rotation) or <code>modal_mass</code> (kg, a translation or shape) for ζ.");
    }
    if least.is_some() {
        o.push_str(" The highlighted row is the least stable mode.");
    }
    o.push_str("</p>\n</section>\n");
}
