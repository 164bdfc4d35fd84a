//! One decision, told the same everywhere (crate::decision): every example
//! and held-back variants through `run` (text, JSON, report), `screen`
//! (text, JSON, CSV, report) and `screen --fail-on-unstable`, one answer.

mod common;

use common::*;
use std::path::PathBuf;

/// The paper seal with its modes' structural damping ζ_s and inertia: the
/// case that once read STABLE in the report above "15 of 21 unstable",
/// UNSTABLE in `run`, unstable in `screen`'s text and stable in its HTML.
fn damped(zeta_s: f64) -> String {
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    assert!(text.contains("amplitude = 1.0e-3"));
    text.replacen(
        "amplitude = 1.0e-3",
        &format!("amplitude = 1.0e-3\nmodal_inertia = 0.05\nstructural_damping = {zeta_s}"),
        1,
    )
}

/// Every output's verdict of one case file.
fn verdicts(case: &str, tag: &str) -> Vec<(&'static str, String)> {
    let mut v = Vec::new();
    let doc = json(&["run", case, "--json"]);
    v.push(("run --json", doc["stability"]["verdict"].as_str().unwrap().to_owned()));
    let text = String::from_utf8(run(&["run", case]).stdout).unwrap();
    let line = text.lines().find(|l| l.starts_with("decision: ")).unwrap();
    let word = line["decision: ".len()..].split([' ', ':']).next().unwrap().to_lowercase();
    v.push(("run text", word));
    let page = tmp(&format!("decision-{tag}.html"));
    assert!(run(&["run", case, "--report", page.to_str().unwrap()]).status.success());
    let html = std::fs::read_to_string(&page).unwrap();
    let class = html.split("class=\"verdict ").nth(1).unwrap().split('"').next().unwrap().to_owned();
    v.push(("run --report", class));
    let screen = json(&["screen", case, "--json"]);
    v.push(("screen --json", screen[0]["verdict"].as_str().unwrap().to_owned()));
    let csv = String::from_utf8(run(&["screen", case, "--csv"]).stdout).unwrap();
    let row = csv.lines().nth(1).unwrap();
    // The verdict is the sixth column; the case (quoted) has no comma here.
    v.push(("screen --csv", row.split(',').nth(5).unwrap().to_owned()));
    let text = String::from_utf8(run(&["screen", case]).stdout).unwrap();
    let row = text.lines().nth(1).unwrap();
    let word = ["unstable", "stable", "neutral"].into_iter().find(|w| row.split_whitespace().any(|x| x == *w)).unwrap();
    v.push(("screen text", word.to_owned()));
    let page = tmp(&format!("decision-screen-{tag}.html"));
    assert!(run(&["screen", case, "--report", page.to_str().unwrap()]).status.success());
    let html = std::fs::read_to_string(&page).unwrap();
    let cell = html.split("<td class=\"v-").nth(1).unwrap().split('"').next().unwrap().to_owned();
    v.push(("screen --report", cell));
    let code = run(&["screen", case, "--fail-on-unstable"]).status.code();
    v.push(("screen --fail-on-unstable", if code == Some(1) { "unstable" } else { "not unstable" }.to_owned()));
    v
}

fn one_answer(case: &str, tag: &str) -> String {
    let v = verdicts(case, tag);
    let first = v[0].1.clone();
    for (output, verdict) in &v {
        let want = if *output == "screen --fail-on-unstable" && first != "unstable" { "not unstable" } else { &first };
        assert_eq!(verdict, want, "{case}: {output} says {verdict}, run --json {first}: {v:?}");
    }
    first
}

#[test]
fn every_example_gets_one_answer_from_every_output() {
    let files = seal_flutter::screen::collect(&[PathBuf::from("../../examples")]).unwrap();
    assert!(files.len() >= 15);
    for (i, f) in files.iter().enumerate() {
        let rel = f.strip_prefix("../../").unwrap().display().to_string();
        one_answer(&rel, &i.to_string());
    }
}

#[test]
fn the_structures_damping_decides_and_the_headline_says_so() {
    // ζ_s = 0.002 outweighs the aerodynamic ζ of every mode (the least, ND 6:
    // ζ = −1.3974e-6): STABLE with the structure's damping, 15 of 21 modes
    // aerodynamically unstable, said in the same line.
    let case = case_with("damped.toml", &damped(0.002));
    assert_eq!(one_answer(&case, "damped"), "stable");
    let doc = json(&["run", &case, "--json"]);
    let s = &doc["stability"];
    assert_eq!((s["criterion"].as_str(), s["measure"].as_str()), (Some("net"), Some("net_damping_ratio")));
    assert_eq!((s["unstable_modes"].as_u64(), s["aerodynamically_unstable_modes"].as_u64()), (Some(0), Some(15)));
    let l = &s["least_stable"];
    assert_eq!(l["nd"], 6);
    assert!((l["damping_ratio"].as_f64().unwrap() + 1.3974e-6).abs() < 5e-11, "{l}");
    assert!((l["net_damping_ratio"].as_f64().unwrap() - (0.002 - 1.3974e-6)).abs() < 5e-11, "{l}");
    let text = String::from_utf8(run(&["run", &case]).stdout).unwrap();
    // (Lines wrap at 100 columns, continued with an indent.)
    let joined = text.replace("\n    ", " ").replace("\n  ", " ");
    let line = joined.lines().find(|l| l.starts_with("decision: ")).unwrap();
    assert!(line.starts_with("decision: STABLE with the structure's damping zeta_s = 0.0020"), "{line}");
    assert!(line.contains("0 of 21 modes unstable (15 aerodynamically, W > 0)"), "{line}");
    // A structure too weakly damped: ζ_s = 1e-7 leaves ND 6 unstable net.
    let weak = case_with("weak.toml", &damped(1e-7));
    assert_eq!(one_answer(&weak, "weak"), "unstable");
    // The least stable mode is ranked by W per rad², not W at an amplitude:
    // give ND 6 a tenth of the others' amplitude (a hundredth of their W)
    // and it stays the least stable.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let nd = text.lines().find(|l| l.trim_start().starts_with("nodal_diameters")).unwrap().to_owned();
    let split = text.replacen(&nd, "nodal_diameters = [4, 5, 7, 8]", 1)
        + "\n[[modes]]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\nnd = [6]\namplitude = 1.0e-4\n";
    let split =
        split.replacen("[mode]", "[[modes]]", 1).replacen("nodal_diameters = [4, 5, 7, 8]", "nd = [4, 5, 7, 8]", 1);
    let doc = json(&["run", &case_with("split.toml", &split), "--json"]);
    assert_eq!(doc["stability"]["least_stable"]["nd"], 6, "{}", doc["stability"]);
    assert!((doc["stability"]["least_stable"]["work_per_amplitude_squared"].as_f64().unwrap() - 104.029).abs() < 1e-3);
}

#[test]
fn the_nearest_flip_is_a_sign_change_of_its_mode() {
    // The decision names the critical swirl nearest the case's, and whether
    // it is within 0.3 a_c of it; running the case at a uniform swirl 1 m/s
    // either side of it, that mode's W has opposite signs.
    let doc = json(&["run", "examples/paper-fig10.toml", "--json"]);
    let f = &doc["stability"]["nearest_swirl_flip"];
    let (nd, u) = (f["nd"].as_i64().unwrap(), f["critical_swirl"].as_f64().unwrap());
    let a_c = doc["steady"]["a_c"].as_f64().unwrap();
    assert_eq!(f["within_0_3_a_c"].as_bool(), Some(u.abs() <= 0.3 * a_c), "{f}");
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let w = |swirl: f64| {
        let case = case_with(&format!("flip-{swirl}.toml"), &format!("{text}\n[swirl]\ncavity = {swirl}\n"));
        let doc = json(&["run", &case, "--json"]);
        let modes = doc["modes"].as_array().unwrap().clone();
        modes.iter().find(|m| m["nd"].as_i64() == Some(nd)).unwrap()["work_per_cycle"].as_f64().unwrap()
    };
    assert!(w(u - 1.0) * w(u + 1.0) < 0.0, "ND {nd} at {u} m/s");
}

#[test]
fn the_operating_line_and_the_samples_enter_the_decision() {
    // [sweep]: the decision's operating line counts the points with any
    // mode W > 0 and names the worst (largest W per amplitude²), both read
    // back from the sweep section of the same document.
    let doc = json(&["run", "examples/sweep.toml", "--json"]);
    let line = &doc["stability"]["operating_line"];
    let points = doc["sweep"]["points"].as_array().unwrap();
    let unstable =
        points.iter().filter(|p| p["modes"].as_array().unwrap().iter().any(|m| m["verdict"] == "unstable")).count();
    assert_eq!(line["unstable_points"].as_u64(), Some(unstable as u64), "{line}");
    assert_eq!(line["points"].as_u64(), Some(points.len() as u64));
    let l = &doc["stability"]["least_stable"];
    let a2 = l["work_per_cycle"].as_f64().unwrap() / l["work_per_amplitude_squared"].as_f64().unwrap();
    let worst = points
        .iter()
        .flat_map(|p| p["modes"].as_array().unwrap().iter().map(|m| m["work_per_cycle"].as_f64().unwrap()))
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((line["worst_work_per_amplitude_squared"].as_f64().unwrap() * a2 / worst - 1.0).abs() < 1e-12, "{line}");
    // --samples: P(any mode unstable) lies between the largest per-mode
    // P(unstable) and their sum, inside its own Wilson interval; the text
    // says it in the decision.
    let doc = json(&["run", "examples/uncertainty.toml", "--samples", "64", "--json"]);
    let s = &doc["stability"]["samples"];
    let p = s["p_any_unstable"].as_f64().unwrap();
    let per: Vec<f64> =
        doc["uncertainty"]["modes"].as_array().unwrap().iter().map(|m| m["p_unstable"].as_f64().unwrap()).collect();
    let max = per.iter().copied().fold(0.0, f64::max);
    assert!(max <= p && p <= per.iter().sum::<f64>().min(1.0), "{p} vs {per:?}");
    let (lo, hi) = (s["interval95"][0].as_f64().unwrap(), s["interval95"][1].as_f64().unwrap());
    assert!(lo <= p && p <= hi && hi - lo < 0.2, "{s}");
    let text = String::from_utf8(run(&["run", "examples/uncertainty.toml", "--samples", "64"]).stdout).unwrap();
    assert!(text.contains("P(any mode unstable) over 64 samples"), "{text}");
}

#[test]
fn the_aero_damping_chart_marks_the_decisions_least_stable_mode_and_the_threshold() {
    // --svg: W per rad² (not W), the unstable side shaded, the decision's
    // least stable mode ringed and named; with ζ and a uniform ζ_s, the
    // threshold −ζ_s dashed and named.
    let svg = tmp("aero-w.svg");
    assert!(run(&["run", "examples/paper-fig10.toml", "--svg", svg.to_str().unwrap()]).status.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("least stable: ND 6") && text.contains("W per amplitude"), "{}", &text[..400]);
    let case = case_with("damped-chart.toml", &damped(0.002));
    let svg = tmp("aero-zeta.svg");
    let o = run(&["run", &case, "--svg", svg.to_str().unwrap(), "--svg-quantity", "damping"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("-zeta_s = -0.0020: net unstable below") && text.contains("least stable: ND 6"));
    // The report draws the same chart (ζ where every mode has it).
    let page = tmp("aero-report.html");
    assert!(run(&["run", &case, "--report", page.to_str().unwrap()]).status.success());
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("-zeta_s = -0.0020: net unstable below") && html.contains("The aerodynamic damping ratio"));
}

#[test]
fn damping_as_reviewers_read_it_log_decrement_and_net_damping() {
    // The uncertainty example has modal_inertia: zeta, delta = 2 pi zeta/sqrt(1 - zeta^2).
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap().replacen(
        "# modal_inertia = 0.05",
        "modal_inertia = 0.05\nstructural_damping = 1e-6",
        1,
    );
    assert!(text.contains("structural_damping = 1e-6"));
    let case = case_with("damped.toml", &text);
    let doc = json(&["run", &case, "--json"]);
    let mut flipped = 0;
    for m in doc["modes"].as_array().unwrap() {
        let z = m["damping_ratio"].as_f64().unwrap();
        let delta = m["log_decrement"].as_f64().unwrap();
        assert!(
            (delta - 2.0 * std::f64::consts::PI * z / (1.0 - z * z).sqrt()).abs() <= 1e-15 * delta.abs().max(1e-300)
        );
        assert_eq!(m["structural_damping"].as_f64().unwrap(), 1e-6);
        let net = m["net_damping_ratio"].as_f64().unwrap();
        assert!((net - (z + 1e-6)).abs() <= 1e-18, "{m}");
        let want = if net > 0.0 { "stable" } else { "unstable" };
        assert_eq!(m["net_verdict"], want, "{m}");
        if m["verdict"] == "unstable" && want == "stable" {
            flipped += 1;
        }
    }
    assert!(flipped > 0, "a small structural damping stabilises some aerodynamically unstable modes");
    // screen ranks by the net damping and fails on the net verdict.
    let row = &json(&["screen", &case, "--json"])[0];
    let least = doc["modes"]
        .as_array()
        .unwrap()
        .iter()
        .min_by(|a, b| a["net_damping_ratio"].as_f64().unwrap().total_cmp(&b["net_damping_ratio"].as_f64().unwrap()))
        .unwrap();
    assert_eq!(row["nd"], least["nd"]);
    assert_eq!(row["net_verdict"], least["net_verdict"]);
    let strong =
        case_with("damped-strong.toml", &text.replacen("structural_damping = 1e-6", "structural_damping = 0.01", 1));
    assert_eq!(run(&["screen", &strong, "--fail-on-unstable"]).status.code(), Some(0), "net stable everywhere");
    assert_eq!(run(&["screen", "examples/paper-fig10.toml", "--fail-on-unstable"]).status.code(), Some(1));
    // The report shows the columns; bad values are refused by name.
    let report = String::from_utf8(run(&["run", &case]).stdout).unwrap();
    assert!(report.contains("log dec") && report.contains("net zeta"), "{report}");
    rejected(
        &[
            "run",
            &case_with("neg-sd.toml", &text.replacen("structural_damping = 1e-6", "structural_damping = -0.1", 1)),
        ],
        &["[mode] structural_damping = -0.1", ">= 0"],
    );
    let no_inertia = text.replacen("modal_inertia = 0.05\n", "", 1);
    rejected(&["run", &case_with("no-inertia.toml", &no_inertia)], &["structural_damping needs the modal inertia"]);
}
