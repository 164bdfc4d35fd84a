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
mod shapes;
mod study;
mod tables;
use crate::case::Case;
use crate::error::UserError;
use crate::run::{RunResult, digits};
use crate::screen::ScreenRow;
use crate::sweep::Sweep;
use crate::uncertainty::Uncertainty;
pub use calibration::calibration_report;
use seal_linear::Verdict;
use shapes::{SHAPES_DRAWN, shape_rows, shapes_figure, shapes_section};
use std::fmt::Write as _;
use study::{crossings_table, uncertainty_figures, uncertainty_section};
pub use study::{sweep_figures, tornado_figure};
use tables::{inputs_section, modes_section, steady_section};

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

pub use crate::output::sha256_hex;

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
        if case.options().exit_temperature { "on" } else { "off" },
        if case.options().throughflow_momentum { "on" } else { "off" }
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
    if case.warnings().is_empty() {
        o.push_str("<p>No warnings: every input is inside the model's assumptions (docs/theory.md §12).</p>\n");
    } else {
        let _ = writeln!(o, "<h3>Warnings ({})</h3>\n<ul class=\"warn\">", case.warnings().len());
        for w in case.warnings() {
            let _ = writeln!(o, "<li>{}</li>", escape(w));
        }
        o.push_str("</ul>\n");
    }
    o.push_str("</section>\n");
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
    if case.seal().cavities() > crate::run::CRITICAL_SWIRL_MAX_CAVITIES {
        return Ok(None);
    }
    let crit = m.critical_swirl.clone().unwrap_or_default();
    let a_c = case.seal().a_c();
    let reach = crit.iter().fold(0.5 * a_c, |a, u| a.max(1.2 * u.abs())).min(1.9 * a_c);
    let mode = case.modes()[i].mode();
    let n = 161;
    let mut pts = Vec::with_capacity(n);
    let mut ws = seal_linear::MultiWorkspace::new();
    for k in 0..n {
        let u = -reach + 2.0 * reach * k as f64 / (n - 1) as f64;
        let seal = case.seal().clone().with_uniform_swirl(u).map_err(|e| UserError::new(e.to_string()))?;
        match seal.evaluate_in(&mut ws, mode, run.barotropy, case.options()) {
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
    let mean = if case.swirl().is_empty() { 0.0 } else { case.swirl().iter().sum::<f64>() / case.swirl().len() as f64 };
    let mut chart = seal_plot::Chart {
        legend_low: true,
        ..seal_plot::Chart::new(
            format!("{}: W against a uniform cavity swirl, ND {} ({})", case.file_name(), m.nd, run.barotropy.name()),
            "uniform cavity swirl U relative to the vibrating part (m/s, + toward +z)",
            "W (J per cycle, > 0 unstable)",
            (-reach, reach),
            (lo, hi),
        )
    };
    let limit = crate::swirl::SWIRL_WARN_MACH * a_c;
    chart.bands.push((
        (-limit.min(reach), limit.min(reach)),
        format!("|U| ≤ {} a_c = {} m/s: the model's swirl range", crate::swirl::SWIRL_WARN_MACH, digits(limit, 1)),
    ));
    chart.points.push((mean, m.work_per_cycle, format!("the case: U = {} m/s (mean)", digits(mean, 1))));
    Ok(Some(seal_plot::line_chart(&chart, &series)?))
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
        && !crate::run::critical_swirl_scanned(case.seal().cavities(), case.modes().len())
    {
        // Said, not silently dropped: the scan that the figure is drawn
        // from was skipped for the size of the case.
        let _ = writeln!(
            o,
            "<p id=\"{prefix}no-swirl\">No swirl figure: the critical-swirl scan was skipped ({} × {}; it runs up to {} cavities and {} cavities × modes). <code>seal-flutter map --case FILE --swirl-range A:B</code> maps W over the swirl of any mode.</p>",
            crate::output::count(case.seal().cavities(), "cavity", "cavities"),
            crate::output::count(case.modes().len(), "mode", "modes"),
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
        uncertainty_figures(o, case, run, u, prefix)?;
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
        r.case.seal().fins(),
        if r.case.seal().is_stepped() { ", stepped" } else { "" },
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
