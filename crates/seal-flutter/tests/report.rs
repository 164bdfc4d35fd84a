//! The design-review report (`run --report`, `screen --report`): its HTML
//! held by a reviewed snapshot, self-contained and deterministic, safe to
//! open, and rendered in a real browser (headless Chromium: a PNG that is
//! not blank, and a DOM that holds the verdict, every section and every
//! figure).
//!
//! Without Chromium on the machine the browser checks are skipped with a
//! note, unless `SEAL_FLUTTER_REQUIRE_BROWSER=1` (set by `.ci/run`, which
//! installs Debian's `chromium`): then they fail.

mod common;
use common::{case_with, rejected, run, tmp};
use std::path::{Path, PathBuf};
use std::process::Command;

fn report_of(args: &[&str], name: &str) -> (PathBuf, String) {
    let path = tmp(name);
    let mut all: Vec<&str> = args.to_vec();
    let p = path.display().to_string();
    all.extend(["--report", &p]);
    let o = run(&all);
    assert!(o.status.success(), "{all:?}: {}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&path).unwrap();
    (path, html)
}

/// The HTML with every inline SVG's body elided: the page's structure and
/// numbers, reviewable line by line (the figures have their own tests).
fn elide_svg(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<svg") {
        out.push_str(&rest[..i]);
        let end = rest[i..].find("</svg>").map_or(rest.len(), |j| i + j + "</svg>".len());
        out.push_str(&format!("<svg …{} bytes…>", end - i));
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

#[test]
fn the_default_cases_report_is_the_reviewed_page() {
    let (_, html) = report_of(&["run", "examples/paper-fig10.toml"], "fig10.html");
    insta::assert_snapshot!("report_paper_fig10", elide_svg(&html));
    // Deterministic: the same input gives the same bytes.
    let (_, again) = report_of(&["run", "examples/paper-fig10.toml"], "fig10-again.html");
    assert_eq!(html, again);
    // The verdict first: ND 6 is the least stable mode of the default case.
    let verdict = html.find("id=\"verdict\"").unwrap();
    assert!(verdict < html.find("id=\"inputs\"").unwrap());
    assert!(
        html.contains(
            "UNSTABLE: 15 of 21 modes unstable; least stable ND 6 at 2450.000 Hz, W/a^2 = +1.04029e2 J/rad^2"
        )
    );
    assert!(html.contains("<td>15 of 21</td>"));
    // Provenance: the SHA-256 of the case text as read.
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/paper-fig10.toml")).unwrap();
    assert!(html.contains(&seal_flutter::report::sha256_hex(&text)));
    assert!(html.contains(&format!("seal-flutter {}", env!("CARGO_PKG_VERSION"))));
}

#[test]
fn sha256_is_the_standard_digest() {
    // FIPS 180-2 test vectors.
    assert_eq!(
        seal_flutter::report::sha256_hex("abc"),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    );
    assert_eq!(
        seal_flutter::report::sha256_hex(""),
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
    );
}

/// Everything the page would fetch or run: nothing, but in-page anchors and
/// the SVG namespace (a name, not a fetch).
fn assert_self_contained(html: &str) {
    let lower = html.to_lowercase();
    for bad in ["<script", "<link", "<img", "<iframe", "<object", "<embed", "@import", "url(", "src=", "javascript:"] {
        assert!(!lower.contains(bad), "the report holds '{bad}'");
    }
    for (i, _) in lower.match_indices("href=") {
        let rest = &lower[i + 5..];
        assert!(rest.starts_with("\"#"), "a link out of the page: {}", &rest[..rest.len().min(60)]);
    }
    let without_ns = lower.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(!without_ns.contains("http://") && !without_ns.contains("https://"), "an address outside the file");
    assert!(lower.contains("content-security-policy") && lower.contains("default-src 'none'"));
}

#[test]
fn reports_reference_nothing_outside_themselves() {
    let (_, html) = report_of(&["run", "examples/sweep.toml"], "sweep.html");
    assert_self_contained(&html);
    assert!(html.contains("id=\"fig-sweep\"") && html.contains("id=\"fig-campbell\""));
    let (_, html) =
        report_of(&["run", "examples/uncertainty.toml", "--samples", "64", "--seed", "1"], "uncertainty.html");
    assert_self_contained(&html);
    assert!(html.contains("id=\"fig-p-unstable\"") && html.contains("id=\"fig-tornado\""));
    let (_, html) = report_of(&["screen", "examples"], "screen.html");
    assert_self_contained(&html);
}

fn chromium() -> Option<PathBuf> {
    let found = ["chromium", "chromium-browser", "google-chrome"].iter().find_map(|name| {
        std::env::var_os("PATH")?.to_str()?.split(':').map(|d| Path::new(d).join(name)).find(|p| p.is_file())
    });
    if found.is_none() {
        assert!(
            std::env::var("SEAL_FLUTTER_REQUIRE_BROWSER").as_deref() != Ok("1"),
            "SEAL_FLUTTER_REQUIRE_BROWSER=1 but no chromium on PATH (apt-get install -y chromium)"
        );
        skipped_without_browser();
    }
    found
}

/// Says that the browser checks are skipped, past the test harness's
/// capture (written to the process's standard error itself, not through
/// `eprintln!`, which the harness swallows for a passing test), once per
/// test binary: a silent pass would read as a checked report.
fn skipped_without_browser() {
    use std::io::Write as _;
    static SAID: std::sync::Once = std::sync::Once::new();
    SAID.call_once(|| {
        let _ = writeln!(
            std::io::stderr().lock(),
            "SKIPPED: the report's browser checks (no chromium on PATH; apt-get install -y chromium, or set SEAL_FLUTTER_REQUIRE_BROWSER=1 to make them fail)"
        );
    });
}

/// Headless Chromium with the flags this machine needs (no network, no
/// first-run work, a fresh profile); returns its standard output.
fn browser(exe: &Path, page: &Path, extra: &[&str]) -> String {
    let profile = tmp(&format!("chromium-profile-{}", page.file_stem().unwrap().to_string_lossy()));
    let mut c = Command::new(exe);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", profile.display()))
    .args(extra)
    .arg(format!("file://{}", page.display()));
    let o = c.output().expect("start chromium");
    assert!(o.status.success(), "chromium failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The fraction of pixels of a PNG that are not (near) white, and how many
/// distinct colours it has.
fn ink(png_path: &Path) -> (f64, usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(png_path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let px = &buf[..info.buffer_size()];
    let mut colours = std::collections::HashSet::new();
    let mut inked = 0usize;
    let n = px.len() / channels;
    for p in px.chunks(channels) {
        let rgb = (p[0], p[1 % channels], p[2 % channels]);
        colours.insert(rgb);
        if rgb.0 < 235 || rgb.1 < 235 || rgb.2 < 235 {
            inked += 1;
        }
    }
    (inked as f64 / n as f64, colours.len())
}

#[test]
fn the_report_renders_in_a_real_browser() {
    let Some(exe) = chromium() else { return };
    let (page, _) = report_of(&["run", "examples/paper-fig10.toml"], "browser-fig10.html");
    let dom = browser(&exe, &page, &["--dump-dom"]);
    // The verdict, every section and every figure are in the rendered DOM.
    assert!(
        dom.contains("UNSTABLE: 15 of 21 modes unstable; least stable ND 6 at 2450.000 Hz"),
        "{}",
        &dom[..dom.len().min(2000)]
    );
    for id in ["verdict", "inputs", "steady", "modes", "figures", "fig-modes", "fig-section", "fig-swirl", "provenance"]
    {
        assert!(dom.contains(&format!("id=\"{id}\"")), "section {id} missing from the DOM");
    }
    assert_eq!(dom.matches("<svg").count(), 3, "three figures drawn: modes, section, swirl");
    assert!(!dom.to_lowercase().contains("<script"));
    // The page is not blank: a PNG with ink and colour (red and green verdicts, figures).
    let shot = tmp("browser-fig10.png");
    browser(&exe, &page, &[&format!("--screenshot={}", shot.display()), "--window-size=1100,3000"]);
    let (inked, colours) = ink(&shot);
    assert!(inked > 0.05, "the page is nearly blank: {inked} of its pixels have ink");
    assert!(colours > 50, "the page has {colours} colours");
    // A sweep and a Monte Carlo bring their figures.
    let (page, _) =
        report_of(&["run", "examples/uncertainty.toml", "--samples", "64", "--seed", "1"], "browser-unc.html");
    let dom = browser(&exe, &page, &["--dump-dom"]);
    for id in ["fig-p-unstable", "fig-tornado", "uncertainty"] {
        assert!(dom.contains(&format!("id=\"{id}\"")), "{id} missing");
    }
    let (page, _) = report_of(&["run", "examples/sweep.toml"], "browser-sweep.html");
    let dom = browser(&exe, &page, &["--dump-dom"]);
    for id in ["fig-sweep", "fig-campbell", "sweep"] {
        assert!(dom.contains(&format!("id=\"{id}\"")), "{id} missing");
    }
    let (page, _) = report_of(&["run", "examples/stepped.toml"], "browser-stepped.html");
    let dom = browser(&exe, &page, &["--dump-dom"]);
    assert!(dom.contains("id=\"shapes\"") && dom.contains("-1.18500e-2"), "shapes missing");
    assert!(dom.contains("id=\"fig-shapes\""), "the shape figure is missing");
}

/// What the page measures in Chromium at a given width: the document's
/// `scrollWidth` against the viewport, every figure, table, preformatted
/// block, SVG and verdict box that leaves the viewport, the left and right
/// edges of the screen summary's verdict column, and whether the case
/// file's text is rendered. The report (its policy forbids scripts) is
/// shown unchanged in an iframe of that width; the measuring script runs
/// in the page around it. `print` applies the report's print rules (its
/// `@media print` block) at the width of an A4 page inside its margins:
/// headless Chromium cannot switch the media type from its command line.
#[derive(Debug)]
struct Fit {
    viewport: f64,
    scroll_width: f64,
    outside: Vec<String>,
    verdict_column: Option<(f64, f64)>,
    case_text_shown: Option<bool>,
}

/// A4 is 210 mm wide; the report's `@page` margins are 12 mm: 186 mm at
/// 96 px per inch.
const A4_INNER_PX: u32 = 703;

fn measure(exe: &Path, page: &Path, width: u32, print: bool) -> Fit {
    let mut html = std::fs::read_to_string(page).unwrap();
    if print {
        assert!(html.contains("@page{size:A4;margin:12mm}"), "the report sets its page to A4");
        html = html.replace("@media print{", "@media all{");
    }
    let src = html.replace('&', "&amp;").replace('"', "&quot;");
    let outer = format!(
        r#"<!DOCTYPE html><html><body style="margin:0"><iframe id="f" style="border:0;width:{width}px;height:1000px" srcdoc="{src}"></iframe>
<script>
document.getElementById('f').onload = function () {{
  var d = this.contentDocument, w = this.contentWindow, out = [];
  d.querySelectorAll('figure, table, pre, svg, .verdict').forEach(function (e) {{
    var b = e.getBoundingClientRect();
    if (b.right > w.innerWidth + 0.5 || b.left < -0.5)
      out.push(e.tagName + ' ' + (e.id || '') + ' after "' + (e.previousElementSibling ? e.previousElementSibling.textContent.slice(0, 40) : '') + '": ' + b.left.toFixed(0) + '..' + b.right.toFixed(0));
  }});
  var r = {{viewport: w.innerWidth, scroll: d.documentElement.scrollWidth, out: out}};
  var head = d.querySelector('#verdict table tr');
  if (head) {{
    var k = Array.prototype.findIndex.call(head.children, function (c) {{ return c.textContent === 'verdict'; }});
    var cell = k >= 0 ? d.querySelector('#verdict table tr:nth-child(2)').children[k] : null;
    if (cell) {{ var b = cell.getBoundingClientRect(); r.column = [b.left, b.right]; }}
  }}
  var text = d.querySelector('details pre');
  if (text) r.shown = text.checkVisibility();
  document.body.setAttribute('data-fit', JSON.stringify(r));
}};
</script></body></html>"#
    );
    let wrapper = page.with_extension(if print { "print-fit.html" } else { "fit.html" });
    std::fs::write(&wrapper, outer).unwrap();
    let dom = browser(exe, &wrapper, &["--window-size=1200,1000", "--virtual-time-budget=10000", "--dump-dom"]);
    let at = dom.find("data-fit=\"").unwrap_or_else(|| panic!("no measurement: {}", &dom[..dom.len().min(500)]));
    let raw = &dom[at + "data-fit=\"".len()..];
    let raw = raw[..raw.find('"').unwrap()].replace("&quot;", "\"").replace("&lt;", "<").replace("&gt;", ">");
    let j: serde_json::Value = serde_json::from_str(&raw.replace("&amp;", "&")).unwrap();
    Fit {
        viewport: j["viewport"].as_f64().unwrap(),
        scroll_width: j["scroll"].as_f64().unwrap(),
        outside: j["out"].as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_owned()).collect(),
        verdict_column: j["column"].as_array().map(|c| (c[0].as_f64().unwrap(), c[1].as_f64().unwrap())),
        case_text_shown: j["shown"].as_bool(),
    }
}

#[test]
fn the_report_fits_a_phone_and_an_a4_page() {
    let Some(exe) = chromium() else { return };
    let reports = [
        report_of(&["run", "examples/paper-fig10.toml"], "fit-fig10.html").0,
        report_of(&["run", "examples/fe-modes.toml"], "fit-fe.html").0,
        report_of(&["run", "examples/sweep.toml"], "fit-sweep.html").0,
        report_of(&["run", "examples/stepped.toml"], "fit-stepped.html").0,
        report_of(&["run", "examples/honeycomb.toml"], "fit-honeycomb.html").0,
        report_of(&["run", "examples/uncertainty.toml", "--samples", "64", "--seed", "1"], "fit-unc.html").0,
        report_of(&["screen", "examples"], "fit-screen.html").0,
    ];
    for page in &reports {
        let name = page.file_name().unwrap().to_string_lossy().into_owned();
        // A phone: the page itself never scrolls sideways (wide tables
        // scroll inside their own box), and nothing sticks out.
        let phone = measure(&exe, page, 400, false);
        assert_eq!(phone.viewport, 400.0, "{name}: the frame is 400 px wide");
        assert!(phone.scroll_width <= phone.viewport, "{name} at 400 px scrolls sideways: {phone:?}");
        assert!(phone.outside.is_empty(), "{name} at 400 px: {:?}", phone.outside);
        assert_eq!(phone.case_text_shown, Some(false), "{name}: the case file is folded on screen");
        // A4: every figure and table within the page, the case file open.
        let paper = measure(&exe, page, A4_INNER_PX, true);
        assert!(paper.scroll_width <= paper.viewport, "{name} on A4 is wider than the page: {paper:?}");
        assert!(paper.outside.is_empty(), "{name} on A4: {:?}", paper.outside);
        assert_eq!(paper.case_text_shown, Some(true), "{name}: the case file is printed");
        if name == "fit-screen.html" {
            // The screen summary's verdict column is in view on a phone.
            let (left, right) = phone.verdict_column.expect("the screen table has a verdict column");
            assert!(left >= 0.0 && right <= phone.viewport, "verdict column at {left}..{right} of 400 px");
        }
    }
    // And printed for real: A4 pages (595 × 842 pt), more than one.
    let pdf = tmp("fit-fig10.pdf");
    browser(&exe, &reports[0], &["--no-pdf-header-footer", &format!("--print-to-pdf={}", pdf.display())]);
    let bytes = std::fs::read(&pdf).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    let pages = text.matches("/MediaBox").count();
    let a4 = text.matches("/MediaBox [0 0 594.95996 841.91998]").count();
    assert!(a4 >= 2 && a4 == pages, "{a4} A4 pages of {pages}");
}

/// Every inline SVG of `html`.
fn svgs(html: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(i) = rest.find("<svg") {
        let end = rest[i..].find("</svg>").map_or(rest.len(), |j| i + j + "</svg>".len());
        out.push(&rest[i..end]);
        rest = &rest[end..];
    }
    out
}

#[test]
fn every_report_figure_passes_the_layout_check() {
    let reports = [
        report_of(&["run", "examples/paper-fig10.toml"], "layout-fig10.html").1,
        report_of(&["run", "examples/fe-modes.toml"], "layout-fe.html").1,
        report_of(&["run", "examples/sweep.toml"], "layout-sweep.html").1,
        report_of(&["run", "examples/stepped.toml"], "layout-stepped.html").1,
        report_of(&["run", "examples/honeycomb.toml"], "layout-honeycomb.html").1,
        report_of(&["run", "examples/swirl-estimate.toml"], "layout-swirl.html").1,
        report_of(&["run", "examples/from-drawing.toml"], "layout-drawing.html").1,
        report_of(&["run", "examples/uncertainty.toml", "--samples", "64", "--seed", "1"], "layout-unc.html").1,
        report_of(&["screen", "examples/engine"], "layout-screen.html").1,
    ];
    let mut problems = Vec::new();
    let mut checked = 0;
    for (k, html) in reports.iter().enumerate() {
        for (i, svg) in svgs(html).into_iter().enumerate() {
            checked += 1;
            problems.extend(
                seal_plot::layout::layout_problems(svg).into_iter().map(|p| format!("report {k} figure {i}: {p}")),
            );
        }
    }
    assert!(checked >= 20, "{checked} figures");
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
}

#[test]
fn the_drawing_and_the_mode_shapes_are_in_the_report() {
    // From the drawing, per fin: c, w, w/c, C_d, mu, kappa and dH/dc =
    // kappa C_d mu (docs/theory.md §13's reference fins: fin 1 1.00801154 ×
    // 0.65390063 × 1 = 0.6591, fin 2 1.29016118 × 0.65390063 × 1.40318062 =
    // 1.1838).
    let (_, html) = report_of(&["run", "examples/from-drawing.toml"], "drawing.html");
    assert!(html.contains(
        "<th>clearance c (mm)</th><th>tip width w (mm)</th><th>w/c</th><th>C_d</th><th>μ</th><th>κ</th><th>dH/dc</th>"
    ));
    // Five significant digits in every column, lengths in mm.
    assert!(html.contains("<td>0.30000</td><td>0.15000</td><td>0.50000</td><td>0.65390</td><td>1.0000</td><td>1.0080</td><td>0.65914</td></tr>"));
    assert!(html.contains("<td>0.65390</td><td>1.4032</td><td>1.2902</td><td>1.1838</td></tr>"));
    // Its rotation about r = -3L keeps its centre in the inputs and is shown
    // as the shape it is solved as: δH_1 = dH/dc (r − ξ_1) = 0.659139 ×
    // (−3L + 1.5L) = −3.13915e-3 m with L = 3.175 mm, δA_1 = L(r + L) = −2.01612e-5.
    assert!(html.contains("<tr><th class=\"l\">torsion centre r</th><td>-9.5250</td><td class=\"l\">mm (+ toward the low-pressure side)</td>"));
    assert!(html.contains("<td class=\"l\">torsion about r = -9.52500e-3 m</td><td>-3.13915e-3</td>"), "{html}");
    assert!(html.contains("<td>-2.01612e-5</td>"));
    // A stepped seal's rotation about (z_c, r_c) = (−2L, 0.10 m): δH_j = z_c − ξ_j
    // = −0.5L … −3.5L, and the chord rule's δA_1 = 0.002·(−0.021) − L·L = −1.0441e-4.
    let (_, html) = report_of(&["run", "examples/stepped.toml"], "stepped.html");
    assert!(html.contains("<h2>Mode shapes</h2>"));
    assert!(html.contains(
        "<tr><td class=\"l\">ND 0, 1, 2, 3, 4, 5, 6, 7, 8 at 2450.000 Hz</td><td class=\"l\">axial 0.000000 m, radial 0.000000 m, rotation 1.000000 rad about (z_c, r_c) = (-0.015800, 0.100000) m</td><td>-3.95000e-3</td><td>-1.18500e-2</td><td>-1.97500e-2</td><td>-2.76500e-2</td><td>-1.04410e-4</td><td>-1.70820e-4</td><td>-2.37230e-4</td></tr>"
    ), "{html}");
    // FE shapes with a phase, grouped by shape and frequency; the torsion
    // mode of the same case (ND 8 about r = L/2) as the shape it implies:
    // δH_j = r − ξ_j = 2L, L, 0, −L and δA_k = L(r − ξ̄_k) = L·(1.5L, 0.5L, −0.5L).
    let (_, html) = report_of(&["run", "examples/fe-modes.toml"], "fe.html");
    assert!(html.contains(
        "<tr><td class=\"l\">ND 0 at 1200.000 Hz; ND 4, -4 at 1450.000 Hz</td><td class=\"l\">–</td><td>+1.00000e-3</td><td>+8.00000e-4 + 1.00000e-4i</td><td>+6.00000e-4 + 2.00000e-4i</td><td>+4.00000e-4</td><td>+4.00000e-6</td><td>+3.00000e-6 + 1.00000e-6i</td><td>+2.00000e-6 − 1.00000e-6i</td></tr>"
    ), "{html}");
    assert!(html.contains(
        "<tr><td class=\"l\">ND 8 at 2600.000 Hz</td><td class=\"l\">torsion about r = +3.95000e-3 m</td><td>+1.58000e-2</td><td>+7.90000e-3</td><td>+0.00000e0</td><td>-7.90000e-3</td><td>+9.36150e-5</td><td>+3.12050e-5</td><td>-3.12050e-5</td></tr>"
    ), "{html}");
    // The figure draws each shape's δH_j and δA_k/L against z, one colour each.
    assert!(html.contains("id=\"fig-shapes\""));
    for name in ["ND 0 at 1200.0 Hz …: δH_j", "ND 0 at 1200.0 Hz …: δA_k/L", "ND 8 at 2600.0 Hz: δH_j"] {
        assert!(html.contains(name), "legend {name} missing");
    }
    // A fin facing a riser on equal radii: the inputs give the lands, and its
    // rotation about (z_c, r_c) = (L/2, 0.10 m) opens fin 3 by R − r_c = 0.02 m.
    let riser = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/four-fin.toml"))
        .unwrap()
        .replacen("radius = 0.12", "radius = 0.12\nland_normals = [[0, 1], [0, 1], [1, 0], [0, 1]]", 1)
        .replacen("torsion_centre = 3.95e-3", "torsion_centre = 3.95e-3\ntorsion_centre_radius = 0.10", 1);
    let (_, html) = report_of(&["run", &case_with("riser.toml", &riser)], "riser.html");
    assert!(html.contains("<tr><th class=\"l\">land</th><td>outside the tips</td>"));
    assert!(html.contains("<td>[0.000, 1.000], [0.000, 1.000], [1.000, 0.000], [0.000, 1.000]</td>"));
    assert!(html.contains("rotation 1.000000 rad about (z_c, r_c) = (0.003950, 0.100000) m</td><td>+1.58000e-2</td><td>+7.90000e-3</td><td>+2.00000e-2</td>"), "{html}");
    // Rigid torsions alone: the inputs give the centre, no shape table or figure.
    let (_, html) = report_of(&["run", "examples/four-fin.toml"], "torsion.html");
    assert!(!html.contains("Mode shapes") && !html.contains("fig-shapes"));
}

const HOSTILE: &str = include_str!("cases/hostile.toml");

#[test]
fn an_estimated_swirl_is_shown_in_both_frames() {
    // The fins on the rotor give docs/theory.md §9's reference swirl
    // (74.2303 … 98.4435 m/s). A vibrating rotor: the relative swirl is the
    // estimate less its surface speed (1200 rad/s × 0.15 m = 180 m/s), both
    // in the report.
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/swirl-estimate.toml"))
        .unwrap()
        .replace("fins_on = \"stator\"", "fins_on = \"rotor\"")
        .replace("vibrating = \"stator\"", "vibrating = \"rotor\"");
    let case = case_with("estimate-rotor.toml", &text);
    let (_, html) = report_of(&["run", &case], "estimate-rotor.html");
    assert!(html.contains(
        "<tr><th class=\"l\">cavity swirl, stationary frame (estimated, docs/theory.md §9)</th><td>74.230, 86.396, 93.859, 98.443</td><td class=\"l\">m/s</td></tr>"
    ));
    assert!(html.contains("<th>estimated U<sub>k</sub>, stationary (m/s)</th>"));
    assert!(html.contains("<td>-105.77</td><td>74.230</td></tr>"), "cavity 1: 74.230 - 180 m/s relative");
    // Without an estimate neither appears.
    let (_, plain) = report_of(&["run", "examples/four-fin.toml"], "plain-swirl.html");
    assert!(!plain.contains("stationary"));
}

#[test]
fn markup_in_a_case_is_shown_not_run() {
    // A case named and commented <script>…</script>: escaped wherever it is
    // echoed (title, header, the case text, the figures' titles).
    let dir = tmp("hostile");
    std::fs::create_dir_all(&dir).unwrap();
    let case = dir.join("<script>alert('name')<!script>.toml");
    std::fs::write(&case, HOSTILE).unwrap();
    let c = case.display().to_string();
    let (page, html) = report_of(&["run", &c], "hostile.html");
    assert!(!html.to_lowercase().contains("<script"), "unescaped markup in the report");
    assert!(html.contains("&lt;script&gt;alert(&#39;name&#39;)&lt;!script&gt;.toml"));
    assert!(html.contains("# &lt;script&gt;alert(&quot;comment&quot;)&lt;/script&gt; a comment that is markup"));
    assert_self_contained(&html);
    if let Some(exe) = chromium() {
        let dom = browser(&exe, &page, &["--dump-dom"]);
        // In the browser the markup is text: no script element exists, and
        // the text reads as the user wrote it.
        assert!(!dom.to_lowercase().contains("<script"), "a script element in the DOM");
        assert!(dom.contains("&lt;script&gt;alert(\"comment\")&lt;/script&gt;"), "the comment is not shown as text");
    }
    // screen --report escapes the path too.
    let (_, html) = report_of(&["screen", &c], "hostile-screen.html");
    assert!(!html.to_lowercase().contains("<script"));
}

#[test]
fn screen_report_ranks_every_seal_as_the_text_does_with_a_section_each() {
    let (page, html) = report_of(&["screen", "examples"], "screen-all.html");
    let files = seal_flutter::screen::collect(&[PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples"))])
        .unwrap();
    assert_eq!(html.matches("<article id=\"seal").count(), files.len(), "a section per seal");
    // Unstable seals first, then by W per rad² (the examples do not all
    // give ζ), largest first: an amplitude-free measure, never W itself.
    let table = &html[html.find("id=\"verdict\"").unwrap()..html.find("</table>").unwrap()];
    assert!(table.contains("ranked by W per unit amplitude squared"), "{table}");
    let rows: Vec<(bool, f64, String)> = table
        .lines()
        .filter(|l| l.starts_with("<tr><td"))
        .map(|l| {
            let cells: Vec<&str> = l.split("<td").collect();
            let value = |k: usize| cells[k].split('>').nth(1).unwrap().trim_end_matches("</td").to_owned();
            let at = cells[1].find("examples").unwrap();
            let name = cells[1][at..at + cells[1][at..].find('<').unwrap()].to_owned();
            (l.contains("class=\"v-unstable\""), value(6).parse::<f64>().unwrap(), name)
        })
        .collect();
    assert_eq!(rows.len(), files.len());
    for w in rows.windows(2) {
        assert!(w[0].0 >= w[1].0, "unstable first: {rows:?}");
        assert!(w[0].0 != w[1].0 || w[0].1 >= w[1].1, "W/a^2 descending within a verdict: {rows:?}");
    }
    // screen's text lists them in the same order.
    let text = String::from_utf8(run(&["screen", "examples"]).stdout).unwrap();
    let names: Vec<&str> =
        text.lines().skip(1).filter_map(|l| l.split_whitespace().next()).filter(|n| n.ends_with(".toml")).collect();
    let html_names: Vec<&str> = rows.iter().map(|r| r.2.as_str()).collect();
    assert_eq!(names, html_names);
    if let Some(exe) = chromium() {
        let dom = browser(&exe, &page, &["--dump-dom"]);
        assert_eq!(dom.matches("<article id=\"seal").count(), files.len());
    }
}

#[test]
fn report_paths_are_checked_before_any_work() {
    let c = case_with("plain.toml", HOSTILE);
    // The report may not be the case file itself, nor another output.
    rejected(&["run", &c, "--report", &c], &["--report", "case file"]);
    let svg = tmp("same.svg").display().to_string();
    rejected(&["run", &c, "--svg", &svg, "--report", &svg], &["--svg", "--report"]);
}

#[test]
fn the_provenance_names_and_hashes_every_input_file() {
    // An edited [fe] modes_csv once changed ND 8's W under the same hash:
    // the report hashed the TOML only.
    let dir = tmp("provenance");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = std::fs::read_to_string("../../examples/fe-modes.csv").unwrap();
    std::fs::write(dir.join("fe-modes.csv"), &csv).unwrap();
    let case = dir.join("fe.toml");
    std::fs::copy("../../examples/fe-modes-csv.toml", &case).unwrap();
    let case = case.display().to_string();
    let (_, before) = report_of(&["run", &case], "prov-before.html");
    let csv_name = dir.join("fe-modes.csv").display().to_string();
    let hash = |html: &str| -> String {
        let at = html.find(&format!("input <code>{csv_name}</code> · SHA-256 <code>")).expect("the CSV is named");
        html[at..].split("SHA-256 <code>").nth(1).unwrap()[..64].to_owned()
    };
    let h1 = hash(&before);
    assert!(h1.bytes().all(|b| b.is_ascii_hexdigit()), "{h1}");
    // The CSV as read is echoed beside the case file.
    assert!(before.contains(&format!("Input <code>{csv_name}</code> as read ({} bytes)", csv.len())));
    // One number of the CSV edited: another hash, the case's own unchanged.
    assert!(csv.contains("0,1200.0,gap,1,1.0e-3,0.0"));
    std::fs::write(dir.join("fe-modes.csv"), csv.replace("0,1200.0,gap,1,1.0e-3,0.0", "0,1200.0,gap,1,2.0e-3,0.0"))
        .unwrap();
    let (_, after) = report_of(&["run", &case], "prov-after.html");
    assert_ne!(hash(&after), h1);
    let case_hash = |html: &str| html.split("· SHA-256 <code>").nth(1).unwrap()[..64].to_owned();
    assert_eq!(case_hash(&after), case_hash(&before));
    // A case without input files names none.
    let (_, plain) = report_of(&["run", "examples/paper-fig10.toml"], "prov-plain.html");
    assert!(!plain.contains("input <code>"));
}
