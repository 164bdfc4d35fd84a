//! One input outside the model's assumptions, and every output that reports
//! the numbers it qualifies says so: `run` (text, standard error, JSON),
//! a `[sweep]` point, `screen` (JSON, CSV) and `map --case`.

mod common;

use common::*;

/// The paper seal with a uniform cavity swirl of 150 m/s: beyond 0.3 a_c =
/// 104.2 m/s (docs/theory.md §12).
fn swirling() -> String {
    std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap() + "\n[swirl]\ncavity = 150.0\n"
}

const SAID: &str = "exceeds 0.3 a_c";

#[test]
fn a_warning_reaches_every_output_that_reports_the_numbers() {
    let case = case_with("warn.toml", &swirling());
    // run: JSON, text and standard error.
    let doc = json(&["run", &case, "--json"]);
    assert!(doc["warnings"].as_array().unwrap().iter().any(|w| w.as_str().unwrap().contains(SAID)), "{doc}");
    assert_eq!(doc["stability"]["advisory"], true);
    let o = run(&["run", &case]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("warning: cavity 1: swirl 150"));
    assert!(String::from_utf8_lossy(&o.stderr).contains(SAID));
    // screen: the row's warnings, in JSON and CSV.
    let rows = json(&["screen", &case, "--json"]);
    let w = rows[0]["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains(SAID)) && rows[0]["advisory"] == true, "{rows}");
    let csv = String::from_utf8(run(&["screen", &case, "--csv"]).stdout).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",advisory,warnings"), "{csv}");
    assert!(csv.lines().nth(1).unwrap().contains(SAID), "{csv}");
    // map --case: on standard error beside the CSV.
    let o = run(&["map", "--case", &case, "--r-range=0:1", "--nd-range", "3:4", "--n", "2", "--out", "-"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains(SAID), "{}", String::from_utf8_lossy(&o.stderr));
    // A [sweep] point whose swirl leaves the model: that point warns, the
    // one inside it does not, and the text says which.
    let sweep = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap()
        + "\n[sweep]\nspeed = [1000.0, 2000.0]\nswirl = [20.0, 150.0]\n";
    let sw = case_with("warn-sweep.toml", &sweep);
    let doc = json(&["run", &sw, "--json"]);
    let points = doc["sweep"]["points"].as_array().unwrap();
    let said =
        |p: &serde_json::Value| p["warnings"].as_array().unwrap().iter().any(|w| w.as_str().unwrap().contains(SAID));
    assert!(!said(&points[0]) && said(&points[1]), "{points:?}");
    let text = String::from_utf8(run(&["run", &sw]).stdout).unwrap();
    assert!(text.contains("  warning at 2000.0 rpm: cavity 1: swirl 150"), "{text}");
    assert!(!text.contains("warning at 1000.0"), "{text}");
}

#[test]
fn a_bad_sweep_or_uncertainty_entry_is_a_load_error_naming_it() {
    // Found when the case is loaded, whether or not the command evaluates
    // the section: `run` without --samples, `screen`, and the report.
    let paper = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let bad_u = case_with(
        "bad-u.toml",
        &(paper.clone() + "\n[uncertainty]\np0 = { dist = \"normal\", mean = 2e5, sd = 0.0 }\n"),
    );
    rejected(&["run", &bad_u], &["[uncertainty] p0: a normal needs a finite mean and sd > 0"]);
    let bad_s = case_with("bad-s.toml", &(paper.clone() + "\n[sweep]\nspeed = [1000.0, 2000.0]\np0 = [2e5]\n"));
    rejected(&["run", &bad_s, "--json"], &["[sweep] p0 has 1 values but speed has 2"]);
    for (case, said) in [(&bad_u, "sd > 0"), (&bad_s, "speed has 2")] {
        let o = run(&["screen", case, "--json"]);
        assert_eq!(o.status.code(), Some(2), "a failed case fails the screening");
        let rows: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert!(rows[0]["error"].as_str().unwrap().contains(said), "{rows}");
    }
    // A good section loads and runs as before.
    let good =
        case_with("good-u.toml", &(paper + "\n[uncertainty]\np0 = { dist = \"normal\", mean = 2e5, sd = 5e3 }\n"));
    assert!(run(&["run", &good]).status.success());
}
