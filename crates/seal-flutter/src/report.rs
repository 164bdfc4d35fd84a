//! The design-review report (`run CASE --report FILE.html`, `screen PATH…
//! --report FILE.html`): one self-contained HTML file per case or per
//! screening, for a room that reads pictures and one page per seal.
//!
//! What it promises:
//! - **one file**: inline CSS and inline SVG figures, nothing fetched (no
//!   link, no image source, no font outside the file), readable without
//!   running any script, and a Content-Security-Policy that forbids
//!   scripts and fetches, so a report that travels by mail runs nothing;
//! - **safe to open**: everything echoed from a case (its name, its text,
//!   its comments, warnings) is HTML-escaped ([`escape`]);
//! - **deterministic**: the same input gives the same bytes (no timestamp;
//!   provenance is the program's version, the model and the SHA-256 of the
//!   case text).
//!
//! Layout: the verdict first (least stable mode, margin, unstable modes,
//! warnings), then the inputs with units, the steady state per fin and per
//! cavity (from the drawing: c, w, w/c, C_d, μ, κ and dH/dc), the mode
//! shapes when any mode is a general shape (δH_j, δA_k and the rigid motion
//! or torsion each was made from), the per-mode table (W, ζ, δ, verdict
//! coloured), the figures the case supports (the mode chart; the mode
//! shapes against the axial position; W against a uniform swirl with its
//! critical swirls; with a `[sweep]` the sweep and Campbell charts; with
//! `--samples` P(unstable) per mode and the tornado), and the provenance.

mod calibration;
mod section;
use crate::case::Case;
use crate::error::UserError;
use crate::run::{RunResult, digits};
use crate::screen::ScreenRow;
use crate::sweep::Sweep;
use crate::uncertainty::Uncertainty;
pub use calibration::calibration_report;
use seal_linear::Verdict;
use sha2::{Digest, Sha256};
use std::fmt::Write as _;

/// Everything one case's report shows.
#[derive(Debug, Clone, Copy)]
pub struct ReportInput<'a> {
    /// The validated case.
    pub case: &'a Case,
    /// The case file's text as read (echoed and hashed).
    pub case_text: &'a str,
    /// The run of the case's own model, with the critical swirls.
    pub run: &'a RunResult,
    /// The `[sweep]` operating line, when the case has one.
    pub sweep: Option<&'a Sweep>,
    /// The Monte Carlo of `--samples`, when run.
    pub uncertainty: Option<&'a Uncertainty>,
}

/// HTML-escapes `s` for text and attribute values: & < > " '.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

/// The lowercase hex SHA-256 of `text`.
pub fn sha256_hex(text: &str) -> String {
    Sha256::digest(text.as_bytes()).iter().fold(String::with_capacity(64), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// The page's style. On screen the tables scroll inside their own box
/// with the first column kept in view and the figures scale to the page;
/// below 600 px the verdict's two-column table stacks; on paper (A4) the
/// colours print as shown, nothing breaks inside a figure or a table,
/// headings stay with what follows, the case file is open and the verdict
/// cells differ by their words and borders, not by colour alone.
const STYLE: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:0;background:#f4f5f7;color:#1d2433}\
main{max-width:1000px;margin:0 auto;padding:24px;background:#fff}\
h1{font-size:1.6em;margin:0 0 4px;overflow-wrap:anywhere}h2{font-size:1.25em;border-bottom:2px solid #d6dae2;padding-bottom:4px;margin-top:32px;overflow-wrap:anywhere}\
h3{font-size:1.05em;margin:20px 0 6px}.sub{color:#5a6478;margin:0}\
table{border-collapse:collapse;margin:8px 0;font-size:.92em;display:block;max-width:100%;overflow-x:auto}\
th,td{border:1px solid #d6dae2;padding:3px 8px;text-align:right}\
td{white-space:nowrap}th{background:#eef0f4}td.l,th.l{text-align:left;white-space:normal}\
tr>:first-child{position:sticky;left:0;background:#eef0f4}td.l a{overflow-wrap:anywhere}td.l:first-child{min-width:10em}\
tr.least>td{background:#fff3c4}tr.least>td:first-child{background:#f6d365}\
.verdict{border-radius:6px;padding:12px 16px;margin-top:16px}.verdict h2{border:0;margin:0 0 6px}\
.verdict.unstable{background:#fde8e8;border:2px solid #c81e1e}.verdict.stable{background:#e6f4ea;border:2px solid #15803d}\
.verdict.neutral{background:#fff7e0;border:2px solid #b7791f}.big{font-size:1.3em;font-weight:600;margin:4px 0;overflow-wrap:anywhere}\
.v-unstable{color:#fff;background:#c81e1e;font-weight:700;outline:2px solid #1d2433;outline-offset:-3px}\
.v-stable{color:#fff;background:#15803d}.v-neutral{color:#1d2433;background:#f6d365;font-style:italic}.warn{color:#8a4b00}\
figure{margin:16px 0;max-width:100%}figure svg{max-width:100%;height:auto;display:block}figcaption{color:#5a6478;font-size:.9em}\
pre{background:#f6f8fa;border:1px solid #d6dae2;padding:8px;overflow-x:auto;font-size:.85em;max-width:100%;box-sizing:border-box}\
footer{margin-top:32px;color:#5a6478;font-size:.85em;border-top:1px solid #d6dae2;padding-top:8px;overflow-wrap:anywhere}\
code{font-size:.95em;overflow-wrap:anywhere}\
@media (max-width:600px){main{padding:10px}.verdict{padding:8px 10px}\
table.kv,table.kv tbody,table.kv tr,table.kv th,table.kv td{display:block;text-align:left;white-space:normal;position:static}\
table.kv tr{border-bottom:1px solid #d6dae2}table.kv th,table.kv td{border:0}}\
@page{size:A4;margin:12mm}\
@media print{*{-webkit-print-color-adjust:exact;print-color-adjust:exact}\
body{background:#fff;font-size:10pt}main{max-width:none;padding:0}\
table{display:table;font-size:.75em;overflow:visible;max-width:100%}td,th{white-space:normal;overflow-wrap:anywhere;padding:2px 4px}tr>:first-child{position:static}\
figure,table,tr,.verdict,pre{break-inside:avoid}h1,h2,h3{break-after:avoid}\
details::details-content{content-visibility:visible;display:block}details>summary{list-style:none}\
pre{white-space:pre-wrap;overflow:visible}.v-stable{outline:1px dashed #1d2433;outline-offset:-3px}}";

/// The head of a report page: no script, nothing fetched (the policy
/// forbids both; inline style and inline SVG only).
fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">\n\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
<meta name=\"generator\" content=\"seal-flutter {}\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<main>\n",
        env!("CARGO_PKG_VERSION"),
        escape(title)
    )
}

const TAIL: &str = "</main>\n</body>\n</html>\n";

fn verdict_class(v: Verdict) -> &'static str {
    match v {
        Verdict::Stable => "stable",
        Verdict::Neutral => "neutral",
        Verdict::Unstable => "unstable",
    }
}

fn sci(x: f64) -> String {
    crate::run::unsigned_zero(format!("{x:+.5e}"))
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_owned(), sci)
}

/// The model line: barotropy and options.
fn model_line(case: &Case, run: &RunResult) -> String {
    format!(
        "{} (exit temperature {}, through-flow momentum {})",
        run.barotropy.name(),
        if case.options.exit_temperature { "on" } else { "off" },
        if case.options.throughflow_momentum { "on" } else { "off" }
    )
}

/// The verdict box of one case: the one decision (crate::decision).
fn verdict_section(o: &mut String, r: &ReportInput<'_>, d: &crate::decision::Decision, id: &str) {
    let (case, run) = (r.case, r.run);
    let _ = write!(o, "<section id=\"{id}\" class=\"verdict {}\">\n<h2>Verdict</h2>\n", verdict_class(d.verdict));
    if let Some(w) = &d.least_stable {
        let _ = writeln!(o, "<p class=\"big\">{}</p>", escape(&d.headline()));
        for note in d.notes() {
            let _ = writeln!(o, "<p>{}</p>", escape(&note));
        }
        if !d.levers.is_empty() {
            o.push_str("<h3>Levers (computed from this run, docs/theory.md §5)</h3>\n<ul class=\"levers\">\n");
            for lever in &d.levers {
                let _ = writeln!(o, "<li>{}</li>", escape(&lever.text));
            }
            o.push_str("</ul>\n");
        }
        let _ = writeln!(
            o,
            "<table class=\"kv\">\n<tr><th class=\"l\">least stable mode (by {})</th><td>ND {} at {} Hz</td></tr>",
            d.measure.name(),
            w.nd,
            digits(w.frequency, 3)
        );
        let _ = writeln!(
            o,
            "<tr><th class=\"l\">its W per unit amplitude squared</th><td>{} {}</td></tr>",
            sci(w.work_per_amplitude_squared),
            escape(w.work_unit)
        );
        let _ = writeln!(
            o,
            "<tr><th class=\"l\">its stability margin at the case's amplitude (energy the gas removes per cycle)</th><td>{} J</td></tr>",
            sci(0.0 - w.work_per_cycle)
        );
        let _ = writeln!(
            o,
            "<tr><th class=\"l\">unstable modes ({}, W &gt; 0)</th><td>{} of {}</td></tr>",
            run.barotropy.name(),
            d.aerodynamically_unstable_modes,
            d.modes
        );
        if d.criterion == crate::decision::Criterion::Net {
            let _ = writeln!(
                o,
                "<tr><th class=\"l\">unstable modes with the structure's damping (the decision)</th><td>{} of {}</td></tr>",
                d.unstable_modes, d.modes
            );
        }
        if let Some(z) = w.damping_ratio {
            let _ = writeln!(o, "<tr><th class=\"l\">aerodynamic damping ratio ζ</th><td>{}</td></tr>", sci(z));
        }
        if let (Some(zs), Some(net)) = (w.structural_damping, w.net_damping_ratio) {
            let _ = writeln!(
                o,
                "<tr><th class=\"l\">with the structure's ζ_s = {}: net ζ</th><td>{}</td></tr>",
                sci(zs),
                sci(net)
            );
        }
        let _ = writeln!(o, "<tr><th class=\"l\">model</th><td>{}</td></tr>\n</table>", escape(&model_line(case, run)));
    } else {
        o.push_str("<p class=\"big\">the case has no mode</p>\n");
    }
    if case.warnings.is_empty() {
        o.push_str("<p>No warnings: every input is inside the model's assumptions (docs/theory.md §12).</p>\n");
    } else {
        let _ = writeln!(o, "<h3>Warnings ({})</h3>\n<ul class=\"warn\">", case.warnings.len());
        for w in &case.warnings {
            let _ = writeln!(o, "<li>{}</li>", escape(w));
        }
        o.push_str("</ul>\n");
    }
    o.push_str("</section>\n");
}

fn row(o: &mut String, name: &str, value: String, unit: &str) {
    let _ = writeln!(o, "<tr><th class=\"l\">{name}</th><td>{value}</td><td class=\"l\">{unit}</td></tr>");
}

/// Every value of the report's tables in one format: five significant
/// digits, no sign on a positive input (crate::output::sig).
fn num(x: f64) -> String {
    crate::output::sig(x, 5)
}

/// Metres as millimetres, the report's one length unit.
fn mm(x: f64) -> String {
    num(x * 1e3)
}

fn list(v: &[f64], f: fn(f64) -> String) -> String {
    v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(", ")
}

/// The inputs with units and the case file echoed: one format (five
/// significant digits), lengths in mm and pressures in kPa.
fn inputs_section(o: &mut String, case: &Case, case_text: &str, id: &str) {
    let s = &case.seal;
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
    if let Some(d) = &case.drawing {
        let c: Vec<f64> = d.fins.iter().map(|f| f.clearance).collect();
        row(o, "clearances c_j (from the drawing)", list(&c, mm), "mm");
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
    let freqs: std::collections::BTreeSet<u64> = case.modes.iter().map(|m| m.frequency().to_bits()).collect();
    row(
        o,
        "modes",
        format!("{} ({} frequenc{})", case.modes.len(), freqs.len(), if freqs.len() == 1 { "y" } else { "ies" }),
        "",
    );
    if let Some(m) = case.modes.first() {
        // A rotation from the drawing is solved as its κ-scaled shape (§13).
        let centre = case.torsion_centres.first().copied().flatten();
        match centre {
            Some(r) => row(o, "torsion centre r", mm(r), "mm (+ toward the low-pressure side)"),
            None => row(o, "mode shape", "general (gap and area changes)".into(), "per unit modal amplitude"),
        }
        row(o, "amplitude", num(m.amplitude()), if centre.is_some() { "rad" } else { "(modal)" });
    }
    if case.swirl.iter().any(|&u| u != 0.0) {
        row(o, "cavity swirl U_k (relative to the vibrating part)", list(&case.swirl, num), "m/s");
    }
    if let Some(u) = &case.swirl_stationary {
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
fn steady_section(o: &mut String, case: &Case, id: &str) {
    let s = &case.seal;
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
    if case.drawing.is_some() {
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
        if let Some(f) = case.drawing.as_ref().and_then(|d| d.fins.get(j)) {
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
    if case.drawing.is_some() {
        o.push_str("<p>From the drawing (docs/theory.md §13): H = C<sub>d</sub> μ c; a mode's clearance change δc moves the effective gap by δH = κ (H/c) δc, so dH/dc = κ C<sub>d</sub> μ (1 for effective gaps given directly).</p>\n");
        if let Some(d) = &case.drawing {
            let _ = writeln!(o, "<p>{}.</p>", escape(&crate::run::carry_over_text(d)));
        }
    }
    o.push_str("<h3>Per cavity</h3>\n<table>\n<tr><th>cavity</th><th>p<sub>k</sub> (kPa)</th><th>ρ<sub>k</sub> (kg/m³)</th><th>h′<sub>k</sub></th><th>swirl U<sub>k</sub> (m/s)</th>");
    if case.swirl_stationary.is_some() {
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
            num(case.swirl.get(k).copied().unwrap_or(0.0))
        );
        if let Some(u) = case.swirl_stationary.as_ref().and_then(|u| u.get(k)) {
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

/// A complex shape entry: its real part, and its imaginary part where the
/// FE model gives a phase.
fn complex(re: f64, im: f64) -> String {
    if im == 0.0 { sci(re) } else { format!("{} {} {:.5e}i", sci(re), if im < 0.0 { "−" } else { "+" }, im.abs()) }
}

/// What a row of the mode-shape table was made from.
#[derive(Clone, Copy, PartialEq)]
enum Made {
    /// The shape as given (`[[modes]]`, `[fe]`; κ-scaled from the drawing).
    Given,
    /// A rigid motion of the fin carrier, by the chord rule (§14).
    Motion(seal_linear::Motion),
    /// A rigid torsion about r (§10), shown as the shape it implies.
    Torsion(f64),
}

/// One row of the mode-shape table: a distinct shape, what it was made
/// from, and its modes as (frequency, the NDs), in the case's order.
type ShapeRow = (seal_linear::GeneralShape, Made, Vec<(f64, Vec<i32>)>);

/// The distinct mode shapes when any mode is a general shape
/// (docs/theory.md §10, §14), with the modes that share each and what
/// each was made from (a torsion mode of the same case as the shape it
/// implies, δH_j = r − ξ_j, δA_k = L(r − ξ̄_k)); empty when every mode is a
/// rigid torsion, which the inputs give. Found by the bits of shape,
/// origin and frequency, so that thousands of FE modes cost no more than
/// their count.
fn shape_rows(case: &Case) -> Vec<ShapeRow> {
    if !case.modes.iter().any(|m| matches!(m.shape(), seal_linear::Shape::General(_))) {
        return Vec::new();
    }
    let mut rows: Vec<ShapeRow> = Vec::new();
    let mut row_of: std::collections::HashMap<Vec<u64>, usize> = std::collections::HashMap::new();
    let mut group_of: std::collections::HashMap<(usize, u64), usize> = std::collections::HashMap::new();
    for (i, m) in case.modes.iter().enumerate() {
        let (shape, made) = match m.shape() {
            seal_linear::Shape::General(shape) => {
                let made =
                    match (case.motions.get(i).copied().flatten(), case.torsion_centres.get(i).copied().flatten()) {
                        (Some(mo), _) => Made::Motion(mo),
                        // A rotation from the drawing, as its κ-scaled shape.
                        (None, Some(r)) => Made::Torsion(r),
                        (None, None) => Made::Given,
                    };
                (shape.clone(), made)
            }
            seal_linear::Shape::Torsion { centre } => {
                // A torsion is kept as such only where r_c does not matter (§14).
                let rotation = seal_linear::Motion::rotation_about(*centre, case.seal.radius());
                let Ok(shape) = case.seal.geometry().rigid_shape(&rotation) else { continue };
                (shape, Made::Torsion(*centre))
            }
        };
        let (f, nd) = (m.frequency(), m.nodal_diameter());
        let mut key: Vec<u64> = match made {
            Made::Given => vec![0],
            Made::Motion(mo) => {
                [1.0, mo.axial, mo.radial, mo.rotation, mo.centre[0], mo.centre[1]].map(f64::to_bits).to_vec()
            }
            Made::Torsion(r) => vec![2, r.to_bits()],
        };
        key.extend(shape.gap_change().iter().chain(shape.area_change()).flat_map(|z| [z.re.to_bits(), z.im.to_bits()]));
        let at = *row_of.entry(key).or_insert_with(|| {
            rows.push((shape, made, Vec::new()));
            rows.len() - 1
        });
        let modes = &mut rows[at].2;
        let group = *group_of.entry((at, f.to_bits())).or_insert_with(|| {
            modes.push((f, Vec::new()));
            modes.len() - 1
        });
        modes[group].1.push(nd);
    }
    rows
}

/// "ND 4, -4 at 1450.000 Hz; ND 8 at 2600.000 Hz": the modes of a shape
/// row, each frequency with `d` decimals.
fn modes_label(modes: &[(f64, Vec<i32>)], d: usize) -> String {
    let label: Vec<String> = modes
        .iter()
        .map(|(f, nds)| {
            let nds: Vec<String> = nds.iter().map(i32::to_string).collect();
            format!("ND {} at {} Hz", nds.join(", "), digits(*f, d))
        })
        .collect();
    label.join("; ")
}

/// The figure of the first [`SHAPES_DRAWN`] shape rows: δH_j at each fin's
/// axial position and δA_k/L at each cavity's midpoint (both m per unit
/// modal amplitude, their in-phase parts), one colour per shape; `None`
/// without general shapes.
///
/// # Errors
/// A chart that cannot be drawn.
fn shapes_figure(case: &Case, rows: &[ShapeRow]) -> Result<Option<String>, UserError> {
    if rows.is_empty() {
        return Ok(None);
    }
    let (xi, pitch) = (case.seal.fin_positions(), case.seal.pitch());
    let mid: Vec<f64> = xi.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let mut series = Vec::new();
    for (k, (shape, _, modes)) in rows.iter().take(SHAPES_DRAWN).enumerate() {
        let gap = xi.iter().zip(shape.gap_change()).map(|(&x, z)| (x, z.re)).collect();
        let area = mid.iter().zip(shape.area_change()).map(|(&x, z)| (x, z.re / pitch)).collect();
        // The row's first mode names it ("…" where it has more).
        let (f, nds) = &modes[0];
        let more = if modes.len() > 1 || nds.len() > 1 { " …" } else { "" };
        let name = format!("ND {} at {} Hz{more}", nds[0], digits(*f, 1));
        series.push(seal_plot::Series::solid(format!("{name}: δH_j"), gap).colored(k + 1));
        series.push(seal_plot::Series::dashed(format!("{name}: δA_k/L"), area).colored(k + 1));
    }
    let ys = series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (lo, hi) = ys.fold((0.0f64, 0.0f64), |a, y| (a.0.min(y), a.1.max(y)));
    let pad = 0.08 * (hi - lo).max(f64::MIN_POSITIVE);
    // The case bounds a shape by its gaps over the amplitude (≥ 1e-100),
    // but an axis that overflowed would be left to the table, not drawn.
    if !(lo - pad).is_finite() || !(hi + pad).is_finite() {
        return Ok(None);
    }
    let half = 0.5 * pitch;
    let chart = seal_plot::Chart {
        title: format!("{}: mode shapes per unit modal amplitude", case.file_name()),
        x_label: "axial position z from the seal midpoint (m, + toward the low-pressure side)".into(),
        y_label: "δH_j (solid) and δA_k/L (dashed), m".into(),
        log_x: false,
        log_y: false,
        x: (xi[0] - half, xi[xi.len() - 1] + half),
        y: (lo - pad, hi + pad),
        legend_low: false,
        bands: Vec::new(),
        points: Vec::new(),
    };
    Ok(Some(seal_plot::line_chart(&chart, &series)?))
}

/// Shape rows drawn in the figure (the table lists every one).
const SHAPES_DRAWN: usize = 4;

/// The mode-shape table (see [`shape_rows`]).
fn shapes_section(o: &mut String, case: &Case, rows: &[ShapeRow], id: &str) {
    if rows.is_empty() {
        return;
    }
    let (n, c) = (case.seal.fins(), case.seal.cavities());
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Mode shapes</h2>\n<p>Per unit modal amplitude: δH<sub>j</sub> the change of fin j's effective gap (m, + opening{}), δA<sub>k</sub> the change of cavity k's cross-section (m²/m, + growing); docs/theory.md §10{}.</p>\n",
        if case.drawing.is_some() { "; the clearance change times dH/dc, docs/theory.md §13" } else { "" },
        if case.motions.iter().any(Option::is_some) { ", §14 (a rigid motion by the chord rule)" } else { "" }
    );
    o.push_str("<table>\n<tr><th class=\"l\">modes</th>");
    let with_made = rows.iter().any(|r| r.1 != Made::Given);
    if with_made {
        o.push_str("<th class=\"l\">made from (a rigid motion, or a torsion)</th>");
    }
    for j in 1..=n {
        let _ = write!(o, "<th>δH<sub>{j}</sub> (m)</th>");
    }
    for k in 1..=c {
        let _ = write!(o, "<th>δA<sub>{k}</sub> (m²/m)</th>");
    }
    o.push_str("</tr>\n");
    for (shape, made, modes) in rows {
        let _ = write!(o, "<tr><td class=\"l\">{}</td>", modes_label(modes, 3));
        if with_made {
            let text = match made {
                Made::Given => "–".to_owned(),
                Made::Motion(mo) => crate::run::motion_text(mo),
                Made::Torsion(r) => format!("torsion about r = {} m", sci(*r)),
            };
            let _ = write!(o, "<td class=\"l\">{text}</td>");
        }
        for z in shape.gap_change().iter().chain(shape.area_change()) {
            let _ = write!(o, "<td>{}</td>", complex(z.re, z.im));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n</section>\n");
}

/// The per-mode table.
/// The per-mode table, the least stable mode's row (`least`) highlighted.
fn modes_section(o: &mut String, run: &RunResult, least: Option<usize>, id: &str) {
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

fn figure(o: &mut String, id: &str, svg: &str, caption: &str) {
    let _ = write!(o, "<figure id=\"{id}\">\n{svg}\n<figcaption>{}</figcaption>\n</figure>\n", escape(caption));
}

/// W of `mode` against a uniform swirl, its critical swirls dashed.
fn swirl_figure(case: &Case, run: &RunResult) -> Result<Option<String>, UserError> {
    // The least stable mode that has a travelling wave and a scanned swirl.
    let Some((i, m)) = run
        .modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.nd != 0 && m.critical_swirl.is_some())
        .max_by(|a, b| a.1.work_per_cycle.total_cmp(&b.1.work_per_cycle))
    else {
        return Ok(None);
    };
    if case.seal.cavities() > crate::run::CRITICAL_SWIRL_MAX_CAVITIES {
        return Ok(None);
    }
    let crit = m.critical_swirl.clone().unwrap_or_default();
    let a_c = case.seal.a_c();
    let reach = crit.iter().fold(0.5 * a_c, |a, u| a.max(1.2 * u.abs())).min(1.9 * a_c);
    let mode = &case.modes[i];
    let n = 161;
    let mut pts = Vec::with_capacity(n);
    let mut ws = seal_linear::MultiWorkspace::new();
    for k in 0..n {
        let u = -reach + 2.0 * reach * k as f64 / (n - 1) as f64;
        let seal = case.seal.clone().with_uniform_swirl(u).map_err(|e| UserError::new(e.to_string()))?;
        match seal.evaluate_in(&mut ws, mode, run.barotropy, case.options) {
            Ok(r) => pts.push((u, r.work_per_cycle)),
            Err(_) => pts.push((u, f64::NAN)),
        }
    }
    let (lo, hi) = pts.iter().filter(|p| p.1.is_finite()).fold((0.0f64, 0.0f64), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    let pad = 0.05 * (hi - lo).max(f64::MIN_POSITIVE);
    let (lo, hi) = (lo - pad, hi + pad);
    let mut series =
        vec![seal_plot::Series::solid(format!("ND {} at {} Hz", m.nd, digits(m.frequency, 1)), pts).colored(2)];
    for (k, &u) in crit.iter().filter(|u| u.abs() <= reach).enumerate() {
        let name = if k == 0 { "critical swirl (W = 0)" } else { "" };
        series.push(seal_plot::Series::dashed(name, vec![(u, lo), (u, hi)]).colored(1));
    }
    // The case itself: its W at its swirl's mean (the curve's uniform
    // swirl equals it where the case's swirl is uniform).
    let mean = if case.swirl.is_empty() { 0.0 } else { case.swirl.iter().sum::<f64>() / case.swirl.len() as f64 };
    let mut chart = seal_plot::Chart {
        title: format!(
            "{}: W against a uniform cavity swirl, ND {} ({})",
            case.file_name(),
            m.nd,
            run.barotropy.name()
        ),
        x_label: "uniform cavity swirl U relative to the vibrating part (m/s, + toward +z)".into(),
        y_label: "W (J per cycle, > 0 unstable)".into(),
        log_x: false,
        log_y: false,
        x: (-reach, reach),
        y: (lo, hi),
        legend_low: true,
        bands: Vec::new(),
        points: Vec::new(),
    };
    let limit = crate::swirl::SWIRL_WARN_MACH * a_c;
    chart.bands.push((
        (-limit.min(reach), limit.min(reach)),
        format!("|U| ≤ {} a_c = {} m/s: the model's swirl range", crate::swirl::SWIRL_WARN_MACH, digits(limit, 1)),
    ));
    chart.points.push((mean, m.work_per_cycle, format!("the case: U = {} m/s (mean)", digits(mean, 1))));
    Ok(Some(seal_plot::line_chart(&chart, &series)?))
}

/// The sweep chart (W against speed per ND) and the Campbell chart of a
/// `[sweep]` operating line (`run --sweep-svg`, `--campbell-svg`).
///
/// # Errors
/// A chart that cannot be drawn.
pub fn sweep_figures(case: &Case, sw: &Sweep) -> Result<(String, String), UserError> {
    let mut by_nd: Vec<(i32, Vec<seal_plot::CampbellPoint>)> = Vec::new();
    for p in &sw.points {
        for m in &p.modes {
            match by_nd.iter_mut().find(|(nd, _)| *nd == m.nd) {
                Some((_, v)) => v.push((p.speed, m.frequency, m.work_per_cycle)),
                None => by_nd.push((m.nd, vec![(p.speed, m.frequency, m.work_per_cycle)])),
            }
        }
    }
    let label = format!("rotor speed ({})", sw.speed_unit);
    let series: Vec<seal_plot::Series> = by_nd
        .iter()
        .map(|(nd, v)| seal_plot::Series::solid(format!("ND {nd}"), v.iter().map(|p| (p.0, p.2)).collect()))
        .collect();
    let all: Vec<(f64, f64, f64)> = by_nd.iter().flat_map(|(_, v)| v.iter().copied()).collect();
    let (lo, hi) = all.iter().fold((0.0f64, 0.0f64), |acc, p| (acc.0.min(p.2), acc.1.max(p.2)));
    let (s0, s1) = match (sw.points.first(), sw.points.last()) {
        (Some(a), Some(b)) => (a.speed, b.speed),
        _ => (0.0, 1.0),
    };
    let pad = 0.05 * (hi - lo).max(1e-30);
    let chart = seal_plot::Chart {
        title: format!("{}: work per cycle along the operating line (> 0 unstable)", case.file_name()),
        x_label: label.clone(),
        y_label: "W (J per cycle)".into(),
        log_x: false,
        log_y: false,
        x: (s0, s1),
        y: (lo - pad, hi + pad),
        legend_low: false,
        bands: Vec::new(),
        points: Vec::new(),
    };
    let sweep_svg = seal_plot::line_chart(&chart, &series)?;
    // Per ND the cavity acoustic frequency in the vibrating part's frame:
    // St_f = 1 in the gas frame, ω_f = ND a_c/R, shifted by the mean swirl,
    // f = ND (a_c + U)/(2πR) (docs/theory.md §9), at every point's a_c and U.
    let acoustic = by_nd
        .iter()
        .map(|(nd, _)| {
            if *nd == 0 {
                return Vec::new();
            }
            sw.points
                .iter()
                .filter_map(|p| {
                    let (a_c, u, r) = p.acoustic?;
                    Some((p.speed, (f64::from(*nd) * (a_c + u) / (2.0 * std::f64::consts::PI * r)).abs()))
                })
                .collect()
        })
        .collect();
    let campbell = seal_plot::Campbell {
        title: format!("{}: Campbell chart with the work per cycle", case.file_name()),
        speed_label: label,
        lines: by_nd.iter().map(|(nd, v)| (format!("ND {nd}"), v.clone())).collect(),
        eo_hz_per_speed: Some(sw.speed_unit.hz_per_unit()),
        acoustic,
        crossings: crate::sweep::crossings(sw).iter().map(|x| (x.speed, x.frequency, x.unstable)).collect(),
    };
    Ok((sweep_svg, seal_plot::campbell_chart(&campbell)?))
}

/// The engine-order crossings of the Campbell chart as a table: speed
/// (± the spacing of the points that bracket it), EO, ND, frequency and W
/// there, unstable ones flagged.
fn crossings_table(o: &mut String, sw: &Sweep, id: &str) {
    let all = crate::sweep::crossings(sw);
    if all.is_empty() {
        let _ = writeln!(o, "<p id=\"{id}\">No engine order crosses a mode's frequency along the operating line.</p>");
        return;
    }
    let _ = write!(
        o,
        "<table id=\"{id}\">\n<tr><th>speed ({u})</th><th>± ({u})</th><th>EO</th><th>ND</th><th>f (Hz)</th><th>W (J per cycle)</th><th>there</th></tr>\n",
        u = sw.speed_unit
    );
    for x in &all {
        let v = if x.unstable { Verdict::Unstable } else { Verdict::Stable };
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"v-{}\">{}</td></tr>",
            crate::output::to_spacing(x.speed, x.spacing),
            crate::output::half_spacing(x.spacing),
            x.engine_order,
            x.nd,
            digits(x.frequency, 1),
            sci(x.work_per_cycle),
            verdict_class(v),
            v.name()
        );
    }
    let _ = writeln!(
        o,
        "</table>\n<p>{} engine-order crossings, interpolated linearly between the points of the line (± half their spacing); W there is interpolated too.</p>",
        all.len()
    );
}

/// The tornado of `--samples` (`run --tornado-svg`): the least stable
/// nominal mode's W with one input at a time at its 5 % and 95 % quantiles.
///
/// # Errors
/// A chart that cannot be drawn.
pub fn tornado_figure(case: &Case, run: &RunResult, u: &Uncertainty) -> Result<String, UserError> {
    let worst = run.modes.iter().find(|m| (m.nd, m.frequency) == u.sensitivity_mode);
    let nominal = worst.map_or(0.0, |m| m.work_per_cycle);
    // A bar with one end that left the model is drawn from the nominal W to
    // the end that is left, and its label says which end left.
    let drawn: Vec<&crate::uncertainty::Sensitivity> =
        u.sensitivity.iter().filter(|b| b.w_low.is_some() || b.w_high.is_some()).collect();
    if drawn.is_empty() {
        return Err(UserError::new(format!(
            "--tornado-svg: no bar to draw: at every input's 5 % and 95 % quantiles the case left the model ({})",
            u.sensitivity.iter().map(|b| b.input.as_str()).collect::<Vec<_>>().join(", ")
        )));
    }
    let label = |b: &crate::uncertainty::Sensitivity| match (b.w_low, b.w_high) {
        (None, _) => format!("{} (5 %: left the model)", b.input),
        (_, None) => format!("{} (95 %: left the model)", b.input),
        _ => b.input.clone(),
    };
    let chart = seal_plot::Tornado {
        title: format!(
            "{}: sensitivity of W, ND {} at {} Hz (one input at a time)",
            case.file_name(),
            u.sensitivity_mode.0,
            seal_flow::param::show(u.sensitivity_mode.1)
        ),
        value_label: "W (J per cycle, > 0 unstable)".into(),
        nominal,
        bars: drawn.iter().map(|b| (label(b), b.w_low.unwrap_or(nominal), b.w_high.unwrap_or(nominal))).collect(),
        inputs: drawn.iter().map(|b| (b.low, b.high)).collect(),
        units: drawn.iter().map(|b| crate::uncertainty::unit_of(&b.input).to_owned()).collect(),
    };
    seal_plot::tornado_chart(&chart).map_err(|e| UserError::new(format!("--tornado-svg: {e}")))
}

/// What of a Monte Carlo left the model, for a figure's caption: "" when
/// nothing did, else " 14 of 100 samples left the model ([mode]
/// frequency: 14) and are not counted."
fn left_the_model(u: &Uncertainty) -> String {
    if u.samples_rejected == 0 {
        return String::new();
    }
    let why: Vec<String> = u.samples_rejected_by.iter().map(|(r, n)| format!("{r}: {n}")).collect();
    format!(
        " {} of {} left the model ({}) and are not counted.",
        u.samples_rejected,
        crate::output::count(u.samples, "sample", "samples"),
        why.join(", ")
    )
}

/// P(unstable) of every mode against its ND, 0–100 % with its 95 %
/// (Wilson) interval.
fn p_unstable_figure(case: &Case, u: &Uncertainty) -> Result<String, UserError> {
    let counted = u.samples.saturating_sub(u.samples_rejected);
    let chart = seal_plot::Probability {
        title: format!(
            "{}: probability of flutter per mode ({})",
            case.file_name(),
            crate::output::count(u.samples, "sample", "samples")
        ),
        modes: u
            .modes
            .iter()
            .map(|m| {
                let k = (m.p_unstable * counted as f64).round() as usize;
                let (lo, hi) = crate::uncertainty::wilson(k, counted);
                (m.nd, m.p_unstable, lo, hi)
            })
            .collect(),
    };
    Ok(seal_plot::probability_chart(&chart)?)
}

/// The body of one case: verdict, inputs, steady state, modes, figures;
/// `prefix` keeps element ids unique when several cases share a page.
fn case_body(o: &mut String, r: &ReportInput<'_>, prefix: &str) -> Result<(), UserError> {
    let (case, run) = (r.case, r.run);
    let d =
        crate::decision::Decision::of_run(case, run).beside(&crate::decision::Beside::of(case, r.sweep, r.uncertainty));
    verdict_section(o, r, &d, &format!("{prefix}verdict"));
    inputs_section(o, case, r.case_text, &format!("{prefix}inputs"));
    steady_section(o, case, &format!("{prefix}steady"));
    let shapes = shape_rows(case);
    shapes_section(o, case, &shapes, &format!("{prefix}shapes"));
    modes_section(o, run, d.least_stable.as_ref().map(|w| w.index), &format!("{prefix}modes"));
    let _ = write!(o, "<section id=\"{prefix}figures\">\n<h2>Figures</h2>\n");
    // The aero-damping chart: ζ where every mode has it, else W per
    // amplitude squared.
    let damping = run.modes.iter().all(|m| m.damping_ratio.is_some());
    let chart = crate::run::mode_chart(case, run, damping)?;
    figure(
        o,
        &format!("{prefix}fig-modes"),
        &seal_plot::mode_chart(&chart)?,
        if damping {
            "The aerodynamic damping ratio ζ per mode against its nodal diameter (vermillion triangles unstable, open blue circles stable), the structure's −ζ_s dashed where it is given, the unstable side shaded, the least stable mode ringed, the frequency on the right axis."
        } else {
            "W per unit amplitude squared per mode against its nodal diameter (vermillion triangles unstable, open blue circles stable), the unstable side shaded, the least stable mode ringed, the frequency on the right axis."
        },
    );
    if let Some(svg) = section::section_figure(case, d.least_stable.as_ref().map(|w| w.index))? {
        figure(
            o,
            &format!("{prefix}fig-section"),
            &svg,
            "The seal as the case describes it: the fins at their radii and pitch on their carrier, the land facing them (any honeycomb cells hatched to their depth, docs/theory.md §15), the torsion centre's axial position, and the least stable mode's gap change at each fin as an arrow.",
        );
    }
    if let Some(svg) = shapes_figure(case, &shapes)? {
        let more = shapes.len().saturating_sub(SHAPES_DRAWN);
        figure(
            o,
            &format!("{prefix}fig-shapes"),
            &svg,
            &format!(
                "The mode shapes: each fin's gap change δH_j (solid) and each cavity's area change δA_k over the pitch (dashed), in-phase parts, per unit modal amplitude (the table gives the phases){}.",
                if more > 0 { format!("; the first {SHAPES_DRAWN} of {} shapes", shapes.len()) } else { String::new() }
            ),
        );
    }
    if let Some(svg) = swirl_figure(case, run)? {
        figure(
            o,
            &format!("{prefix}fig-swirl"),
            &svg,
            "W of the least stable travelling-wave mode against a uniform cavity swirl: dashed, the critical swirls where W changes sign (docs/theory.md §9); the diamond, the case at its swirl; shaded, the swirl range within 0.3 a_c of zero where the model's assumptions hold.",
        );
    } else if run.modes.iter().any(|m| m.nd != 0)
        && !crate::run::critical_swirl_scanned(case.seal.cavities(), case.modes.len())
    {
        // Said, not silently dropped: the scan that the figure is drawn
        // from was skipped for the size of the case.
        let _ = writeln!(
            o,
            "<p id=\"{prefix}no-swirl\">No swirl figure: the critical-swirl scan was skipped ({} × {}; it runs up to {} cavities and {} cavities × modes). <code>seal-flutter map --case FILE --swirl-range A:B</code> maps W over the swirl of any mode.</p>",
            crate::output::count(case.seal.cavities(), "cavity", "cavities"),
            crate::output::count(case.modes.len(), "mode", "modes"),
            crate::run::CRITICAL_SWIRL_MAX_CAVITIES,
            crate::run::CRITICAL_SWIRL_BUDGET
        );
    }
    if let Some(sw) = r.sweep {
        let (sweep_svg, campbell_svg) = sweep_figures(case, sw)?;
        figure(o, &format!("{prefix}fig-sweep"), &sweep_svg, "W per ND along the [sweep] operating line.");
        figure(
            o,
            &format!("{prefix}fig-campbell"),
            &campbell_svg,
            "Campbell chart: every mode's frequency against speed, points sized by |W| (vermillion triangles unstable, open blue circles stable), each engine-order crossing marked (a cross where the mode is unstable there).",
        );
        crossings_table(o, sw, &format!("{prefix}crossings"));
    }
    if let Some(u) = r.uncertainty {
        figure(
            o,
            &format!("{prefix}fig-p-unstable"),
            &p_unstable_figure(case, u)?,
            &format!(
                "P(unstable): the percentage of Monte Carlo samples in which each mode is unstable, with its 95 % (Wilson) interval.{}",
                left_the_model(u)
            ),
        );
        let left: Vec<&str> = u
            .sensitivity
            .iter()
            .filter(|b| b.w_low.is_none() || b.w_high.is_none())
            .map(|b| b.input.as_str())
            .collect();
        let left_text = if left.is_empty() {
            String::new()
        } else {
            format!(
                " At a quantile of {} the case left the model: that end of its bar is the nominal W.",
                left.join(", ")
            )
        };
        if u.sensitivity.iter().any(|b| b.w_low.is_some() || b.w_high.is_some()) {
            figure(
                o,
                &format!("{prefix}fig-tornado"),
                &tornado_figure(case, run, u)?,
                &format!("One input at a time at its 5 % and 95 % quantiles: the least stable mode's W.{left_text}"),
            );
        } else if !u.sensitivity.is_empty() {
            let _ = writeln!(
                o,
                "<p id=\"{prefix}no-tornado\">No sensitivity figure: at both quantiles of every input ({}) the case left the model.</p>",
                escape(&left.join(", "))
            );
        }
    }
    o.push_str("</section>\n");
    if let Some(sw) = r.sweep {
        let _ = write!(
            o,
            "<section id=\"{prefix}sweep\">\n<h2>Operating line</h2>\n<pre>{}</pre>\n</section>\n",
            escape(&crate::sweep::to_text(sw))
        );
    }
    if let Some(u) = r.uncertainty {
        uncertainty_section(o, u, &format!("{prefix}uncertainty"));
    }
    Ok(())
}

/// A fraction as a percentage in one format.
fn percent(p: f64) -> String {
    format!("{:.1}", 100.0 * p)
}

/// The Monte Carlo as tables: per mode P(unstable) with its 95 % (Wilson)
/// interval and the W (and ζ) percentiles; the sensitivity per input with
/// its change per +1σ, the largest first.
fn uncertainty_section(o: &mut String, u: &crate::uncertainty::Uncertainty, id: &str) {
    let counted = u.samples - u.samples_rejected;
    let why = if u.samples_rejected_by.is_empty() {
        String::new()
    } else {
        let parts: Vec<String> = u.samples_rejected_by.iter().map(|(r, n)| format!("{r}: {n}")).collect();
        format!(" ({})", parts.join(", "))
    };
    let (lo, hi) = u.p_any_unstable_interval95;
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Uncertainty</h2>\n<p>{} drawn (seed {}), {} left the model{}. P(any mode unstable) = {} % (95 % Wilson interval {} to {} %) over the {} counted.</p>\n",
        crate::output::count(u.samples, "sample", "samples"),
        u.seed,
        u.samples_rejected,
        escape(&why),
        percent(u.p_any_unstable),
        percent(lo),
        percent(hi),
        counted
    );
    let zeta = u.modes.iter().any(|m| m.zeta_p50.is_some());
    o.push_str("<table>\n<tr><th>ND</th><th>f (Hz)</th><th>P(unstable) (%)</th><th>95 % interval (%)</th><th>W p5 (J)</th><th>W p50 (J)</th><th>W p95 (J)</th>");
    if zeta {
        o.push_str("<th>ζ p5</th><th>ζ p50</th><th>ζ p95</th>");
    }
    o.push_str("</tr>\n");
    for m in &u.modes {
        let k = (m.p_unstable * counted as f64).round() as usize;
        let (a, b) = crate::uncertainty::wilson(k, counted);
        let _ = write!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{} – {}</td><td>{}</td><td>{}</td><td>{}</td>",
            m.nd,
            digits(m.frequency, 3),
            percent(m.p_unstable),
            percent(a),
            percent(b),
            sci(m.w_p5),
            sci(m.w_p50),
            sci(m.w_p95)
        );
        if zeta {
            let _ = write!(o, "<td>{}</td><td>{}</td><td>{}</td>", opt(m.zeta_p5), opt(m.zeta_p50), opt(m.zeta_p95));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n");
    if u.sensitivity.is_empty() {
        o.push_str("</section>\n");
        return;
    }
    let zeta = u.sensitivity.iter().any(|s| s.zeta_per_sd.is_some());
    let _ = write!(
        o,
        "<h3>Sensitivity of ND {} at {} Hz (the least stable mode)</h3>\n<table>\n<tr><th class=\"l\">input</th><th class=\"l\">unit</th><th>nominal</th><th>σ</th><th>5 %</th><th>95 %</th><th>W at 5 % (J)</th><th>W at 95 % (J)</th><th>ΔW per +1σ (J)</th>{}</tr>\n",
        u.sensitivity_mode.0,
        digits(u.sensitivity_mode.1, 3),
        if zeta { "<th>Δζ per +1σ</th>" } else { "" }
    );
    let key = |s: &crate::uncertainty::Sensitivity| if zeta { s.zeta_per_sd } else { s.w_per_sd }.map_or(0.0, f64::abs);
    let mut rows: Vec<&crate::uncertainty::Sensitivity> = u.sensitivity.iter().collect();
    rows.sort_by(|a, b| key(b).total_cmp(&key(a)));
    for s in rows {
        let (unit, k) = crate::uncertainty::shown_unit_of(&s.input);
        let _ = write!(
            o,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            escape(&s.input),
            unit,
            num(s.nominal * k),
            num(s.sd * k),
            num(s.low * k),
            num(s.high * k),
            opt(s.w_low),
            opt(s.w_high),
            opt(s.w_per_sd)
        );
        if zeta {
            let _ = write!(o, "<td>{}</td>", opt(s.zeta_per_sd));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n<p>One input at a time at its 5 % and 95 % quantiles, the others nominal; the change per +1σ is the secant across the two (to the nominal point where one end left the model, shown “–”) times the input's standard deviation σ. The largest first.</p>\n</section>\n");
}

fn provenance(o: &mut String, case: &Case, run: &RunResult, case_text: &str) {
    let _ = writeln!(
        o,
        "<footer id=\"provenance\">\n<p>seal-flutter {} · model {} · case <code>{}</code> · SHA-256 <code>{}</code></p>",
        env!("CARGO_PKG_VERSION"),
        escape(&model_line(case, run)),
        escape(&case.file_name()),
        sha256_hex(case_text)
    );
    input_files_hashes(o, case);
    o.push_str("<p>The model and every equation: docs/theory.md in the seal-flutter repository.</p>\n</footer>\n");
}

/// Every file besides the case file that the result depends on, named with
/// its SHA-256 (the provenance).
fn input_files_hashes(o: &mut String, case: &Case) {
    for (name, text) in case.input_files() {
        let _ = writeln!(o, "<p>input <code>{}</code> · SHA-256 <code>{}</code></p>", escape(name), sha256_hex(text));
    }
}

/// The report of one case: a self-contained HTML page.
///
/// # Errors
/// A figure that cannot be drawn.
pub fn run_report(r: &ReportInput<'_>) -> Result<String, UserError> {
    let name = r.case.file_name();
    let mut o = head(&format!("seal-flutter report: {name}"));
    let _ = write!(
        o,
        "<header>\n<h1>Labyrinth seal flutter: {}</h1>\n<p class=\"sub\">{} fins{}, {} modes, model {}</p>\n</header>\n",
        escape(&name),
        r.case.seal.fins(),
        if r.case.seal.is_stepped() { ", stepped" } else { "" },
        r.run.modes.len(),
        escape(&model_line(r.case, r.run))
    );
    case_body(&mut o, r, "")?;
    provenance(&mut o, r.case, r.run, r.case_text);
    o.push_str(TAIL);
    Ok(o)
}

/// One seal of a screening report: its row, and its case when it ran.
#[derive(Debug, Clone)]
pub struct ScreenedSeal {
    /// The screening row.
    pub row: ScreenRow,
    /// The case, its text and its run, when the case evaluated.
    pub detail: Option<crate::screen::ScreenDetail>,
}

/// The report of a screening: one table of every seal sorted by margin
/// (least stable first; failed cases last), then a section per seal.
///
/// # Errors
/// A figure that cannot be drawn.
pub fn screen_report(seals: &[ScreenedSeal]) -> Result<String, UserError> {
    // The order of every form of `screen` (crate::screen::ranking).
    let rows: Vec<ScreenRow> = seals.iter().map(|s| s.row.clone()).collect();
    let (order, by) = crate::screen::ranking(&rows);
    let unstable = seals.iter().filter(|s| s.row.verdict == Some("unstable")).count();
    let failed = seals.iter().filter(|s| s.row.error.is_some()).count();
    let mut o = head("seal-flutter screening report");
    let _ = write!(
        o,
        "<header>\n<h1>Labyrinth seal flutter: screening of {}</h1>\n<p class=\"sub\">{unstable} unstable, {failed} failed</p>\n</header>\n",
        crate::output::count(seals.len(), "seal", "seals")
    );
    let class = if unstable > 0 || failed > 0 { "unstable" } else { "stable" };
    let _ = write!(
        o,
        "<section id=\"verdict\" class=\"verdict {class}\">\n<h2>Verdict</h2>\n<p class=\"big\">{unstable} of {} unstable{}</p>\n<p>Unstable seals first, then ranked by {}; ζ is net of the structure's ζ_s where the case gives it.</p>\n<table>\n<tr><th class=\"l\">case</th><th>verdict</th><th>ND</th><th>f (Hz)</th><th>W (J)</th><th>W/a² (J/rad²)</th><th>ζ</th><th>margin −W (J)</th><th>modes unstable</th><th class=\"l\">note</th></tr>\n",
        crate::output::count(seals.len(), "seal", "seals"),
        if failed > 0 { format!(", {failed} failed") } else { String::new() },
        escape(by)
    );
    for (rank, &i) in order.iter().enumerate() {
        let r = &seals[i].row;
        let v = r.verdict;
        let name = escape(&r.case);
        let link = if seals[i].detail.is_some() { format!("<a href=\"#seal{}\">{name}</a>", rank + 1) } else { name };
        let _ = writeln!(
            o,
            "<tr><td class=\"l\">{link}</td><td class=\"v-{}\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"l\">{}</td></tr>",
            match v {
                Some("unstable") => "unstable",
                Some("stable") => "stable",
                _ => "neutral",
            },
            v.unwrap_or("failed"),
            r.nd.map_or_else(|| "–".into(), |n| n.to_string()),
            r.frequency.map_or_else(|| "–".into(), |f| digits(f, 3)),
            opt(r.work_per_cycle),
            opt(r.work_per_amplitude_squared),
            opt(r.net_damping_ratio.or(r.damping_ratio)),
            opt(r.margin),
            r.unstable_modes.map_or_else(|| "–".into(), |n| n.to_string()),
            escape(r.error.as_deref().or(r.note.as_deref()).unwrap_or(""))
        );
    }
    o.push_str("</table>\n</section>\n");
    for (rank, &i) in order.iter().enumerate() {
        if let Some((case, text, run)) = &seals[i].detail {
            let prefix = format!("seal{}-", rank + 1);
            let _ =
                write!(o, "<article id=\"seal{}\">\n<h2>{}. {}</h2>\n", rank + 1, rank + 1, escape(&seals[i].row.case));
            case_body(&mut o, &ReportInput { case, case_text: text, run, sweep: None, uncertainty: None }, &prefix)?;
            let _ = writeln!(o, "<p>case SHA-256 <code>{}</code></p>", sha256_hex(text));
            input_files_hashes(&mut o, case);
            o.push_str("</article>\n");
        }
    }
    let _ = writeln!(
        o,
        "<footer id=\"provenance\">\n<p>seal-flutter {} · each case with its own model · screened at the nominal point ([sweep] and [uncertainty] are run by <code>run</code>)</p>\n</footer>",
        env!("CARGO_PKG_VERSION")
    );
    o.push_str(TAIL);
    Ok(o)
}
