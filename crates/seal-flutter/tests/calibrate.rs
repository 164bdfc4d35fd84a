//! `calibrate` through the program (docs/theory.md §16): the model's own
//! pressures and leakage give back the case's gaps to 1e-12; κ from two
//! clearance sets 1 % apart matches the drawing's analytic κ; the example's
//! rig data give back the scale they were made with; bad data are refused
//! naming the line and column; C_d and μ apart are unidentifiable.

mod common;
use common::{case_with, json, rejected, run, tmp};
use serde_json::Value;

/// The case `text` at supply pressure `p0` (Pa): its steady state's
/// leakage (kg/s) and cavity pressures (Pa), from `run --json`.
fn steady(name: &str, text: &str, p0: f64) -> (f64, Vec<f64>, Value) {
    let edited = text.replacen("p0 = 3.0e5", &format!("p0 = {p0:e}"), 1);
    let v = json(&["run", &case_with(name, &edited), "--json"]);
    let s = &v["steady"];
    let p = s["cavity_pressures"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    (s["m_dot"].as_f64().unwrap(), p, v)
}

fn values(v: &Value, set: usize) -> Vec<f64> {
    v["sets"][set]["fit"]["values"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn the_models_own_data_give_back_its_gaps() {
    // Unequal gaps, four fins; three operating points, one pressure left
    // out of the second.
    let text = include_str!("../../../examples/four-fin.toml")
        .replace("gaps = [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]", "gaps = [1.0e-4, 0.8e-4, 1.2e-4, 0.9e-4]");
    assert!(text.contains("0.8e-4"), "the example's gaps line moved");
    let mut csv = String::from("p0,t0,pe,m_dot,p1,p2,p3\n");
    for (i, p0) in [2.0e5, 3.0e5, 6.0e5].iter().enumerate() {
        let (m, p, _) = steady(&format!("own{i}.toml"), &text, *p0);
        let p2 = if i == 1 { String::new() } else { format!("{:e}", p[1]) };
        csv += &format!("{p0:e},300,1e5,{m:e},{:e},{p2},{:e}\n", p[0], p[2]);
    }
    let case = case_with("own.toml", &text);
    let data = case_with("own.csv", &csv);
    let out = tmp("own-calibrated.toml");
    let v = json(&["calibrate", &case, "--data", &data, "--out", out.to_str().unwrap(), "--json"]);
    assert_eq!(v["fit"], "gaps");
    for (got, want) in values(&v, 0).iter().zip([1.0e-4, 0.8e-4, 1.2e-4, 0.9e-4]) {
        assert!((got / want - 1.0).abs() < 1e-12, "{got} vs {want}");
    }
    // The calibrated case: the data's SHA-256 in its head, the gaps in it,
    // and the same verdict as the case it came from.
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(
        written.contains(v["data_sha256"].as_str().unwrap()) && written.starts_with("# Calibrated by seal-flutter")
    );
    let again = json(&["run", out.to_str().unwrap(), "--json"]);
    assert_eq!(v["after"]["work_per_cycle"].as_f64(), common::works(&again).into_iter().reduce(f64::max));
    assert!(
        (v["after"]["work_per_cycle"].as_f64().unwrap() / v["before"]["work_per_cycle"].as_f64().unwrap() - 1.0).abs()
            < 1e-9
    );
    assert!(v["kappa_source"].as_str().unwrap().starts_with("not known"), "{}", v["kappa_source"]);
}

#[test]
fn kappa_from_two_clearance_sets_matches_the_drawing() {
    // The drawing's effective gaps at clearances 0.5 % below and above
    // nominal, measured as a rig would: their gaps, fitted per set, give
    // κ = Δ ln H/Δ ln c to O(Δc²) of the drawing's analytic κ.
    let text = include_str!("../../../examples/from-drawing.toml");
    let clearances = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
    let mut csv = String::from("set,c1,c2,c3,c4,p0,t0,pe,m_dot,p1,p2,p3\n");
    for (label, f) in [("low", 0.995), ("high", 1.005)] {
        let c: Vec<f64> = clearances.iter().map(|c| c * f).collect();
        let edited = text.replace(
            "clearances = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]",
            &format!("clearances = [{:e}, {:e}, {:e}, {:e}]", c[0], c[1], c[2], c[3]),
        );
        let (m, p, _) = steady(&format!("set-{label}.toml"), &edited, 3.0e5);
        csv += &format!(
            "{label},{:e},{:e},{:e},{:e},3e5,300,1e5,{m:e},{:e},{:e},{:e}\n",
            c[0], c[1], c[2], c[3], p[0], p[1], p[2]
        );
    }
    let v = json(&[
        "calibrate",
        "examples/from-drawing.toml",
        "--data",
        &case_with("sets.csv", &csv),
        "--fit",
        "gaps",
        "--json",
    ]);
    assert_eq!(v["sets"].as_array().unwrap().len(), 2);
    let nominal = json(&["run", "examples/from-drawing.toml", "--json"]);
    for (j, k) in v["kappa"].as_array().unwrap().iter().enumerate() {
        let want = nominal["steady"]["fin_gaps"][j]["kappa"].as_f64().unwrap();
        assert!((k.as_f64().unwrap() / want - 1.0).abs() < 1e-4, "fin {}: {k} vs {want}", j + 1);
    }
    assert!(v["kappa_source"].as_str().unwrap().contains("2 clearance sets"));
}

#[test]
fn the_rig_example_gives_back_the_scale_it_was_made_with() {
    let out = tmp("rig-calibrated.toml");
    let v = json(&[
        "calibrate",
        "examples/calibration/rig.toml",
        "--data",
        "examples/calibration/rig.csv",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["fit"], "laby3-scale");
    let (s, se) = (values(&v, 0)[0], v["sets"][0]["fit"]["std_errors"][0].as_f64().unwrap());
    // make_data.py used 0.93: within the reported 95 % interval.
    assert!((s - 0.93).abs() < 1.96 * se && se < 0.01, "{s} ± {se}");
    let written = std::fs::read_to_string(&out).unwrap();
    let parsed: toml::Value = toml::from_str(&written).unwrap();
    // (serde_json's default parser may read the JSON's digits one ulp off.)
    let written_scale = parsed["discharge"]["cd_scale"].as_float().unwrap();
    assert!((written_scale / s - 1.0).abs() < 1e-15, "{written}");
    // The calibrated case computes its gaps with the scale.
    let cal = json(&["run", out.to_str().unwrap(), "--json"]);
    let raw = json(&["run", "examples/calibration/rig.toml", "--json"]);
    let (a, b) = (&cal["steady"]["fin_gaps"][1], &raw["steady"]["fin_gaps"][1]);
    assert!((a["effective_gap"].as_f64().unwrap() / b["effective_gap"].as_f64().unwrap() / s - 1.0).abs() < 1e-12);
    assert_eq!(a["kappa"], b["kappa"], "the scale leaves kappa as Laby3's");
    // The text says what was fitted and the verdict before and after.
    let o = run(&["calibrate", "examples/calibration/rig.toml", "--data", "examples/calibration/rig.csv"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("cd_scale") && text.contains("verdict before:") && text.contains("verdict after:"), "{text}");
}

#[test]
fn bad_data_and_impossible_fits_are_refused_naming_line_and_column() {
    let case = "examples/four-fin.toml";
    let head = "p0,t0,pe,m_dot,p1,p2,p3\n";
    let good = "3e5,300,1e5,0.033,2.69e5,2.33e5,1.88e5\n";
    let bad = [
        (format!("p0,t0,pe,m_dot,p1,p2,p3,q\n{good}"), "line 1: column 'q' is unknown"),
        ("t0,pe,m_dot,p1\n300,1e5,0.03,2e5\n".to_owned(), "column 'p0' is missing"),
        (format!("{head}{good}3e5,300,1e5,abc,,,\n"), "line 3: column m_dot: 'abc' is not a number"),
        (format!("{head}{good}3e5,300,1e5,0.033,2.69e5,2.70e5,1.88e5\n"), "line 3, column p2"),
        (format!("{head}{good}3e5,300,1e5,0.033,2.69e5,2.33e5,0.9e5\n"), "not above pe"),
        (format!("{head}{good}3e5,300,1e5,-0.03,,,\n"), "line 3, column m_dot"),
        (format!("{head}3e5,300,1e5,0.033,,,\n"), "1 measurements cannot fix 4 parameters"),
        ("p0,t0,pe,m_dot,p1,p2,p3,p4\n".to_owned(), "column 'p4' is unknown"),
        (head.to_owned(), "no data row"),
    ];
    for (i, (csv, needle)) in bad.iter().enumerate() {
        rejected(&["calibrate", case, "--data", &case_with(&format!("bad{i}.csv"), csv)], &[needle]);
    }
    let data = case_with("ok.csv", &format!("{head}{good}"));
    rejected(
        &["calibrate", case, "--data", &data, "--fit", "cd"],
        &["--fit cd fits the discharge model", "--fit gaps"],
    );
    rejected(
        &["calibrate", "examples/calibration/rig.toml", "--data", "examples/calibration/rig.csv", "--fit", "cd-mu"],
        &["cannot identify", "the product C_d mu, never C_d and mu apart"],
    );
    rejected(&["calibrate", case, "--data", "no/such.csv"], &["--data 'no/such.csv' cannot be read"]);
    rejected(&["calibrate", case, "--data", &data, "--out", "no/such/dir/x.toml"], &["--out"]);
}
