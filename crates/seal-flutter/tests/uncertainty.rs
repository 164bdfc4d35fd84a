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

/// The paper's Fig. 10 seal at one ND, with `extra` appended (an
/// `[uncertainty]` section or an override).
fn fig10_at(nd: i32, extra: &str) -> String {
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let nds: String = text.lines().find(|l| l.starts_with("nodal_diameters")).unwrap().to_owned();
    text.replacen(&nds, &format!("nodal_diameters = [{nd}]"), 1) + extra
}

fn work(case: &str) -> f64 {
    json(&["run", case, "--json"])["modes"][0]["work_per_cycle"].as_f64().unwrap()
}

#[test]
fn a_uniform_swirl_straddling_a_critical_swirl_gives_p_unstable_exactly() {
    // The critical swirls of ND 2 without swirl, from run (the frozen wave is one).
    let nominal = case_with("crit-nominal.toml", &fig10_at(2, ""));
    let crit: Vec<f64> = json(&["run", &nominal, "--json"])["modes"][0]["critical_swirl"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    // A window around the first positive root that holds no other.
    let uc = *crit.iter().find(|&&u| u > 0.0).unwrap();
    let others = crit.iter().filter(|&&u| u != uc).fold(f64::INFINITY, |a, &u| a.min((u - uc).abs()));
    let half = (0.4 * others).min(50.0);
    let (a, b) = (uc - half, uc + 0.5 * half);
    // Which side is unstable: W at the window's lower end.
    let low = work(&case_with("crit-low.toml", &fig10_at(2, &format!("\n[swirl]\ncavity = {a}\n"))));
    let expect = if low > 0.0 { (uc - a) / (b - a) } else { (b - uc) / (b - a) };
    let n = 20_000;
    let section = format!("\n[uncertainty]\nswirl = {{ dist = \"uniform\", low = {a}, high = {b} }}\n");
    let doc = json(&["run", &case_with("crit-mc.toml", &fig10_at(2, &section)), "--json", "--samples", &n.to_string()]);
    let m = &doc["uncertainty"]["modes"][0];
    let (p, se) = (m["p_unstable"].as_f64().unwrap(), m["p_unstable_stderr"].as_f64().unwrap());
    let sd = (expect * (1.0 - expect) / f64::from(n)).sqrt();
    assert!((p - expect).abs() < 4.0 * sd, "P(unstable) {p} vs exactly {expect} (sd {sd})");
    assert!((se - sd).abs() < 0.05 * sd, "standard error {se} vs {sd}");
}

#[test]
fn percentiles_of_a_monotone_map_of_one_input_are_the_map_of_its_percentiles() {
    // z for the 5th and 95th percentiles of a normal.
    let z = 1.644_853_626_951_472_2;
    let (mu, sd) = (2.0e5, 4.0e3);
    let with =
        |name: &str, p0: f64| case_with(name, &fig10_at(6, "").replacen("p0 = 2.0e5 ", &format!("p0 = {p0} "), 1));
    let (w5, w50, w95) =
        (work(&with("q5.toml", mu - z * sd)), work(&with("q50.toml", mu)), work(&with("q95.toml", mu + z * sd)));
    assert!(w5 < w50 && w50 < w95, "W is monotone in p0 here: {w5} {w50} {w95}");
    let section = format!("\n[uncertainty]\np0 = {{ dist = \"normal\", mean = {mu}, sd = {sd} }}\n");
    let doc =
        json(&["run", &case_with("q-mc.toml", &fig10_at(6, &section)), "--json", "--samples", "20000", "--seed", "7"]);
    let m = &doc["uncertainty"]["modes"][0];
    let span = w95 - w5;
    for (key, expect) in [("w_p5", w5), ("w_p50", w50), ("w_p95", w95)] {
        let got = m[key].as_f64().unwrap();
        assert!((got - expect).abs() < 0.01 * span, "{key}: {got} vs {expect} (span {span})");
    }
    // The tornado bar of p0 is W at the 5 % and 95 % quantiles, exactly.
    let bar = &doc["uncertainty"]["sensitivity"][0];
    assert_eq!(bar["input"], "p0");
    assert!((bar["low"].as_f64().unwrap() - (mu - z * sd)).abs() < 1e-6 * mu);
    assert!((bar["w_low"].as_f64().unwrap() / w5 - 1.0).abs() < 1e-9, "{bar}");
    assert!((bar["w_high"].as_f64().unwrap() / w95 - 1.0).abs() < 1e-9, "{bar}");
}

#[test]
fn a_lognormal_temperature_and_a_normal_frequency_map_their_medians() {
    for (section, name, key, value) in [
        ("t0 = { dist = \"lognormal\", median = 300.0, sigma = 0.03 }", "t0", "t0 = 300.0", 300.0),
        ("frequency = { dist = \"normal\", mean = 2450.0, sd = 20.0 }", "frequency", "frequency = 2450.0", 2450.0),
    ] {
        let text = fig10_at(6, &format!("\n[uncertainty]\n{section}\n"));
        assert!(text.contains(key));
        let doc = json(&["run", &case_with(&format!("{name}-mc.toml"), &text), "--json", "--samples", "20000"]);
        let m = &doc["uncertainty"]["modes"][0];
        let nominal = work(&case_with(&format!("{name}-nominal.toml"), &fig10_at(6, "")));
        let span = m["w_p95"].as_f64().unwrap() - m["w_p5"].as_f64().unwrap();
        assert!(span.abs() > 0.0, "{name} moves W");
        assert!((m["w_p50"].as_f64().unwrap() - nominal).abs() < 0.01 * span.abs(), "{name}: {m}");
        let _ = value;
    }
}

#[test]
fn an_input_with_nowhere_to_go_is_refused_not_ignored() {
    let fe = std::fs::read_to_string("../../examples/fe-modes.toml").unwrap();
    let freq = fe.clone() + "\n[uncertainty]\nfrequency = { dist = \"normal\", mean = 1450.0, sd = 10.0 }\n";
    let dir = tmp("nowhere");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("freq.toml");
    std::fs::write(&path, freq).unwrap();
    rejected(&["run", path.to_str().unwrap(), "--samples", "10"], &["[uncertainty] frequency", "several"]);
    let csv = std::fs::read_to_string("../../examples/fe-modes-csv.toml").unwrap()
        + "\n[uncertainty]\ntorsion_centre = { dist = \"normal\", mean = 0.0, sd = 1e-3 }\n";
    std::fs::write(dir.join("fe-modes.csv"), std::fs::read_to_string("../../examples/fe-modes.csv").unwrap()).unwrap();
    let path = dir.join("tc.toml");
    std::fs::write(&path, csv).unwrap();
    rejected(&["run", path.to_str().unwrap(), "--samples", "10"], &["[uncertainty] torsion_centre", "general shapes"]);
}

#[test]
fn rejected_samples_are_counted_per_reason() {
    // The Fig. 10 seal has p0 = 2e5 Pa; pe uniform on 0.5e5..2.5e5 Pa puts
    // exactly a quarter of the samples at pe >= p0 (no forward flow).
    let section = "\n[uncertainty]\npe = { dist = \"uniform\", low = 0.5e5, high = 2.5e5 }\n";
    let case = case_with("reasons.toml", &fig10_at(3, section));
    let n = 8_000;
    let doc = json(&["run", &case, "--json", "--samples", &n.to_string(), "--seed", "3"]);
    let u = &doc["uncertainty"];
    let rejected = u["samples_rejected"].as_u64().unwrap();
    let by = u["samples_rejected_by"].as_object().unwrap();
    assert_eq!(by.keys().collect::<Vec<_>>(), ["[operating] pe"], "{by:?}");
    assert_eq!(by["[operating] pe"].as_u64().unwrap(), rejected);
    let (expect, sd) = (0.25 * f64::from(n), (f64::from(n) * 0.25 * 0.75).sqrt());
    assert!((rejected as f64 - expect).abs() < 4.0 * sd, "{rejected} rejected, expected {expect} ± {sd}");
    let text = run(&["run", &case, "--samples", &n.to_string(), "--seed", "3"]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains(&format!("{rejected} left the model ([operating] pe: {rejected})")), "{text}");
}

/// The default case with one uncertain input whose spread takes samples
/// out of the model.
fn leaving(name: &str, line: &str) -> String {
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    case_with(name, &format!("{text}\n[uncertainty]\n{line}\n"))
}

#[test]
fn a_report_shows_what_is_left_when_samples_leave_the_model() {
    // frequency normal(2450, 2000): 14 of 100 samples (and the 5 % quantile)
    // have a negative frequency. The report was once refused with a
    // message about a heat map and a --svg flag nobody gave.
    for (name, line, field) in [
        ("f-wide.toml", "frequency = { dist = \"normal\", mean = 2450.0, sd = 2000.0 }", "frequency"),
        ("t-wide.toml", "t0 = { dist = \"normal\", mean = 300.0, sd = 200.0 }", "t0"),
    ] {
        let case = leaving(name, line);
        let html = tmp(&format!("{name}.html"));
        let svg = tmp(&format!("{name}.svg"));
        let o = run(&[
            "run",
            &case,
            "--samples",
            "100",
            "--report",
            html.to_str().unwrap(),
            "--tornado-svg",
            svg.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        let page = std::fs::read_to_string(&html).unwrap();
        let v = json(&["run", &case, "--samples", "100", "--json"]);
        let rejected = v["uncertainty"]["samples_rejected"].as_u64().unwrap();
        assert!(rejected > 0, "{name}");
        // The P(unstable) caption counts them, with the field.
        let said = format!("{rejected} of 100 samples left the model (");
        assert!(page.contains(&said) && page.contains(field), "{name}: {said}");
        // The tornado is drawn with the end that is left, and says which left.
        let tornado = std::fs::read_to_string(&svg).unwrap();
        assert!(tornado.contains("(5 %: left the model)"), "{name}");
        assert!(page.contains("that end of its bar is the nominal W"), "{name}");
    }
}
