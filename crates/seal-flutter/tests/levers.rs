//! The levers of a decision (crate::decision::levers): each number is
//! checked against the case files an engineer would write to get it.

mod common;

use common::*;
use serde_json::Value;

fn paper() -> String {
    std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap()
}

/// The lever of `kind` in a run's JSON.
fn lever<'a>(doc: &'a Value, kind: &str) -> Option<&'a Value> {
    doc["stability"]["levers"].as_array()?.iter().find(|l| l["kind"] == kind)
}

/// W per rad² of ND `nd` (amplitude 1e-3 rad) of a case text.
fn w_per_rad2(text: &str, tag: &str, nd: i64) -> f64 {
    let doc = json(&["run", &case_with(tag, text), "--json"]);
    let m = doc["modes"].as_array().unwrap().iter().find(|m| m["nd"] == nd).unwrap().clone();
    m["work_per_cycle"].as_f64().unwrap() / 1e-6
}

#[test]
fn the_torsion_centre_and_clearance_levers_are_the_slopes_the_case_files_give() {
    let doc = json(&["run", "examples/paper-fig10.toml", "--json"]);
    assert_eq!(doc["stability"]["least_stable"]["nd"], 6);
    let t = lever(&doc, "torsion_centre").expect("a torsion-centre lever");
    assert_eq!(t["unit"], "J/rad^2 per mm");
    let slope = t["value"].as_f64().unwrap();
    // One-sided: the centre moved by 0.1 % of the pitch (7.9 µm), as a
    // file with torsion_centre = 3.95e-3 + 7.9e-6 gives it.
    let base = w_per_rad2(&paper(), "tc0.toml", 6);
    assert!((base - 104.029).abs() < 1e-3, "{base}");
    let moved = paper().replacen("torsion_centre = 3.95e-3", "torsion_centre = 3.9579e-3", 1);
    let one_sided = (w_per_rad2(&moved, "tc1.toml", 6) - base) / 0.0079;
    assert!((slope - one_sided).abs() < 1e-6 * one_sided.abs(), "{slope} vs {one_sided}");
    // And it is the derivative: a central difference over ±0.5 mm agrees
    // within 1 % (W is smooth in r).
    let at = |r: f64, tag: &str| {
        w_per_rad2(&paper().replacen("torsion_centre = 3.95e-3", &format!("torsion_centre = {r:e}"), 1), tag, 6)
    };
    let central = (at(4.45e-3, "tc+.toml") - at(3.45e-3, "tc-.toml")) / 1.0;
    assert!((slope - central).abs() < 0.01 * central.abs(), "{slope} vs {central}");
    // dW/dr > 0: moving the centre toward -r adds margin, as the text says.
    assert!(slope > 0.0 && t["text"].as_str().unwrap().contains("toward -r (the high-pressure side) adds margin"));

    let c = lever(&doc, "clearance").expect("a clearance lever");
    let slope = c["value"].as_f64().unwrap();
    let opened = paper().replacen("gap_inlet = 1.0e-4", "gap_inlet = 1.001e-4", 1).replacen(
        "gap_exit = 1.0e-4",
        "gap_exit = 1.001e-4",
        1,
    );
    let one_sided = (w_per_rad2(&opened, "c1.toml", 6) - base) / 1e-4;
    assert!((slope - one_sided).abs() < 1e-6 * one_sided.abs(), "{slope} vs {one_sided}");
    let word = if slope < 0.0 { "opening" } else { "closing" };
    assert!(c["text"].as_str().unwrap().contains(&format!("{word} the clearances adds margin")), "{c}");
}

#[test]
fn the_swirl_lever_names_a_swirl_where_every_mode_is_stable() {
    let doc = json(&["run", "examples/paper-fig10.toml", "--json"]);
    let s = lever(&doc, "swirl").expect("a swirl lever on the unstable paper seal");
    let change = s["value"].as_f64().unwrap();
    assert_eq!(s["unit"], "m/s");
    let text = s["text"].as_str().unwrap();
    // "… from A to B m/s (solved at M m/s); its nearer end, E m/s …"
    let solved: f64 = text.split("solved at ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    let verdicts = |u: f64, tag: &str| -> Vec<String> {
        let d = json(&["run", &case_with(tag, &format!("{}\n[swirl]\ncavity = {u}\n", paper())), "--json"]);
        d["modes"].as_array().unwrap().iter().map(|m| m["verdict"].as_str().unwrap().to_owned()).collect()
    };
    assert!(verdicts(solved, "sw-mid.toml").iter().all(|v| v != "unstable"), "at {solved} m/s");
    // Just short of the nearer end (1 m/s toward the case's 0 m/s), a mode
    // is still unstable: the end is where the last one turns.
    let short = change - change.signum();
    assert!(verdicts(short, "sw-short.toml").iter().any(|v| v == "unstable"), "at {short} m/s");
    // Far beyond 0.3 a_c here, and said so.
    assert!(text.contains("outside the model's assumptions"), "{text}");
}

#[test]
fn the_sensitivity_lever_is_the_input_that_moves_zeta_most() {
    let doc = json(&["run", "examples/uncertainty.toml", "--json", "--samples", "64"]);
    let bars = doc["uncertainty"]["sensitivity"].as_array().unwrap();
    let most = bars
        .iter()
        .max_by(|a, b| {
            let z = |v: &Value| v["zeta_per_sd"].as_f64().unwrap().abs();
            z(a).total_cmp(&z(b))
        })
        .unwrap();
    let l = lever(&doc, "sensitivity").expect("a sensitivity lever with --samples");
    assert_eq!(l["value"], most["zeta_per_sd"]);
    assert!(
        l["text"]
            .as_str()
            .unwrap()
            .starts_with(&format!("sensitivity: {} matters most", most["input"].as_str().unwrap()))
    );
    // The torsion centre's change per +1σ (σ = 1 mm, a secant over ±1.64σ)
    // and its one-sided derivative (per mm) agree to 2 %: ζ is nearly
    // linear in the centre.
    let tc = bars.iter().find(|b| b["input"] == "torsion_centre").unwrap();
    let per_sd = tc["zeta_per_sd"].as_f64().unwrap();
    let slope = lever(&doc, "torsion_centre").unwrap()["value"].as_f64().unwrap();
    assert!((per_sd - slope * 1.0).abs() < 0.02 * slope.abs(), "{per_sd} vs {slope}");
    // σ of each bar is its distribution's: the file's uniform swirl 0 … 60
    // m/s has σ = 60/√12 = 17.3205 m/s.
    let sw = bars.iter().find(|b| b["input"] == "swirl").unwrap();
    assert!((sw["sd"].as_f64().unwrap() - 17.320508).abs() < 1e-5, "{sw}");
}

#[test]
fn no_lever_is_given_that_the_run_did_not_compute() {
    // General FE shapes: no torsion centre to move; a stable seal: no swirl
    // lever (its nearest flip is a note already); no samples: no sensitivity.
    let doc = json(&["run", "examples/fe-modes.toml", "--json"]);
    for kind in ["torsion_centre", "sensitivity"] {
        assert!(lever(&doc, kind).is_none(), "{kind}: {}", doc["stability"]);
    }
    if doc["stability"]["verdict"] == "stable" {
        assert!(lever(&doc, "swirl").is_none());
    }
}
