//! `run --samples N --seed S` over an `[uncertainty]` section.

mod common;

use common::*;

#[test]
fn monte_carlo_is_reproducible_and_consistent_with_the_nominal_case() {
    let a = run(&["run", "examples/uncertainty.toml", "--samples", "3000", "--seed", "7", "--json"]);
    let b = run(&["run", "examples/uncertainty.toml", "--samples", "3000", "--seed", "7", "--json"]);
    let c = run(&["run", "examples/uncertainty.toml", "--samples", "3000", "--seed", "8", "--json"]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    assert_eq!(a.stdout, b.stdout, "the same seed gives the same bytes");
    assert_ne!(a.stdout, c.stdout);
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    let u = &v["uncertainty"];
    assert_eq!(u["samples"], 3000);
    assert_eq!(u["seed"], 7);
    let modes = u["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 21);
    for (m, nominal) in modes.iter().zip(v["modes"].as_array().unwrap()) {
        for key in [
            "nd",
            "frequency",
            "p_unstable",
            "p_unstable_stderr",
            "w_p5",
            "w_p50",
            "w_p95",
            "zeta_p5",
            "zeta_p50",
            "zeta_p95",
        ] {
            assert!(m.get(key).is_some(), "{key}");
        }
        let (p5, p50, p95) = (m["w_p5"].as_f64().unwrap(), m["w_p50"].as_f64().unwrap(), m["w_p95"].as_f64().unwrap());
        assert!(p5 <= p50 && p50 <= p95, "{m}");
        // The nominal W lies inside the 90 % band of a distribution centred on it.
        let w = nominal["work_per_cycle"].as_f64().unwrap();
        assert!(p5 <= w && w <= p95, "ND {}: {w} not in [{p5}, {p95}]", m["nd"]);
        let p = m["p_unstable"].as_f64().unwrap();
        let se = m["p_unstable_stderr"].as_f64().unwrap();
        assert!((se - (p * (1.0 - p) / 3000.0).sqrt()).abs() < 1e-12);
        // The percentiles and P(unstable) tell one story: W's 5 % quantile
        // above zero means at least ~95 % of the samples are unstable.
        if p5 > 0.0 {
            assert!(p > 0.9, "{m}");
        }
        if p95 < 0.0 {
            assert!(p < 0.1, "{m}");
        }
        if p50 > 0.0 {
            assert!(p > 0.45, "{m}");
        } else {
            assert!(p < 0.55, "{m}");
        }
    }
    let s = u["sensitivity"].as_array().unwrap();
    assert_eq!(s.len(), 6, "one bar per uncertain input");
    // The tornado SVG: two half-bars per input around the nominal W.
    let svg = tmp("tornado.svg");
    let o = run(&["run", "examples/uncertainty.toml", "--samples", "100", "--tornado-svg", &svg.display().to_string()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("torsion_centre") && text.contains("sensitivity of W"));
    assert!(text.matches("<rect").count() >= 12, "{}", text.matches("<rect").count());
}

#[test]
fn a_vanishing_spread_gives_the_nominal_case() {
    let text = std::fs::read_to_string("../../examples/uncertainty.toml").unwrap();
    let head = text.split("\n[uncertainty]").next().unwrap();
    let tight = format!("{head}[uncertainty]\np0 = {{ dist = \"normal\", mean = 3.0e5, sd = 1e-6 }}\n");
    let v = json(&["run", &case_with("tight.toml", &tight), "--samples", "200", "--json"]);
    for (m, nominal) in v["uncertainty"]["modes"].as_array().unwrap().iter().zip(v["modes"].as_array().unwrap()) {
        let w = nominal["work_per_cycle"].as_f64().unwrap();
        for key in ["w_p5", "w_p50", "w_p95"] {
            assert!((m[key].as_f64().unwrap() - w).abs() <= 1e-9 * w.abs(), "{key}: {m} vs {w}");
        }
        let unstable = nominal["verdict"] == "unstable";
        assert_eq!(m["p_unstable"].as_f64().unwrap(), if unstable { 1.0 } else { 0.0 });
    }
}

#[test]
fn bad_uncertainty_input_names_the_field() {
    let text = std::fs::read_to_string("../../examples/uncertainty.toml").unwrap();
    let head = text.split("\n[uncertainty]").next().unwrap().to_owned();
    let with = |name: &str, body: &str| case_with(name, &format!("{head}[uncertainty]\n{body}\n"));
    rejected(
        &["run", &with("dist.toml", "p0 = { dist = \"cauchy\", mean = 1.0 }"), "--samples", "10"],
        &["p0", "unknown variant"],
    );
    rejected(
        &["run", &with("sd.toml", "p0 = { dist = \"normal\", mean = 3e5, sd = 0.0 }"), "--samples", "10"],
        &["p0", "sd > 0"],
    );
    rejected(
        &["run", &with("uni.toml", "pe = { dist = \"uniform\", low = 2.0, high = 1.0 }"), "--samples", "10"],
        &["pe", "low < high"],
    );
    rejected(&["run", "examples/uncertainty.toml", "--samples", "0"], &["--samples", ">= 1"]);
    rejected(&["run", "examples/uncertainty.toml", "--samples", "10", "--seed", "x"], &["--seed"]);
    rejected(&["run", "examples/four-fin.toml", "--samples", "10"], &["[uncertainty]"]);
}

#[test]
fn per_fin_gap_factors_move_one_fin_at_a_time() {
    let text = std::fs::read_to_string("../../examples/uncertainty.toml").unwrap();
    let head = text.split("\n[uncertainty]").next().unwrap().to_owned();
    let d = "{ dist = \"normal\", mean = 1.0, sd = 0.05 }";
    let body = format!("{head}\n[uncertainty]\ngap_factors = [{d}, {d}, {d}, {d}]\n");
    let v = json(&["run", &case_with("perfin.toml", &body), "--samples", "300", "--json"]);
    let s = v["uncertainty"]["sensitivity"].as_array().unwrap();
    let names: Vec<&str> = s.iter().map(|b| b["input"].as_str().unwrap()).collect();
    assert_eq!(names, ["gap_factors[1]", "gap_factors[2]", "gap_factors[3]", "gap_factors[4]"]);
    // Each fin's gap matters, and differently.
    let spans: Vec<f64> =
        s.iter().map(|b| (b["w_high"].as_f64().unwrap() - b["w_low"].as_f64().unwrap()).abs()).collect();
    assert!(spans.iter().all(|&x| x > 0.0) && spans[0] != spans[3], "{spans:?}");
    let three = format!("{head}\n[uncertainty]\ngap_factors = [{d}, {d}, {d}]\n");
    rejected(&["run", &case_with("three.toml", &three), "--samples", "10"], &["gap_factors", "4 fins"]);
}
