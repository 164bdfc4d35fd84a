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
    // The calibrated case carries the gaps and κ as [discharge] model =
    // "calibrated", referred to the set nearer the nominal clearances (ln
    // 1.005 is nearer 0 than ln 0.995): at the nominal clearances its gaps
    // are the drawing's to O(Δc²) (Δ ln c = 0.005 from the reference, so
    // within (Δ ln c)² = 2.5e-5 for ln H's curvature of order 1; seen: 3e-6),
    // its κ the fitted one exactly, and its W the drawing's as closely.
    let out = tmp("sets-calibrated.toml");
    let data = case_with("sets.csv", &csv);
    let w = json(&[
        "calibrate",
        "examples/from-drawing.toml",
        "--data",
        &data,
        "--fit",
        "gaps",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(w["reference"], 1, "the high set is nearer nominal");
    let parsed: toml::Value = toml::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let d = &parsed["discharge"];
    assert_eq!(d["model"].as_str(), Some("calibrated"));
    let at: Vec<f64> = d["at_clearances"].as_array().unwrap().iter().map(|x| x.as_float().unwrap()).collect();
    for (a, c) in at.iter().zip(clearances) {
        assert!((a / (c * 1.005) - 1.0).abs() < 1e-15, "{at:?}");
    }
    assert!(parsed["geometry"]["clearances"].is_array(), "the drawing's clearances stay");
    let cal = json(&["run", out.to_str().unwrap(), "--json"]);
    for j in 0..4 {
        let (a, b) = (&cal["steady"]["fin_gaps"][j], &nominal["steady"]["fin_gaps"][j]);
        let (ha, hb) = (a["effective_gap"].as_f64().unwrap(), b["effective_gap"].as_f64().unwrap());
        assert!((ha / hb - 1.0).abs() < 2.5e-5, "fin {}: {ha} vs {hb}", j + 1);
        assert!((a["kappa"].as_f64().unwrap() / v["kappa"][j].as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
    let (wa, wb) = (&w["after"], &w["before"]);
    assert_eq!(wa["nd"], wb["nd"]);
    let (a, b) = (wa["work_per_cycle"].as_f64().unwrap(), wb["work_per_cycle"].as_f64().unwrap());
    assert!((a / b - 1.0).abs() < 2.5e-5, "W {a} vs the drawing's {b}");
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

#[test]
fn p_flutter_from_the_fitted_covariance_is_the_normal_probability_beyond_the_flip() {
    // The rig's one parameter, the Laby3 scale s, is fitted with ln s ~
    // N(ln ŝ, σ²). Move the torsion centre so that ND 4 flips exactly at
    // s* = ŝ e^σ: then P(ND 4 unstable) = Φ(1) or 1 − Φ(1) (= 0.1587),
    // by the side of s* that ŝ is on. The Monte Carlo over 4000 draws must
    // give it within 3 binomial standard deviations (0.017).
    use seal_flutter::calibrate::{Request, calibrate, sample};
    use seal_flutter::case::CaseFile;
    let text = include_str!("../../../examples/calibration/rig.toml");
    let data = include_str!("../../../examples/calibration/rig.csv");
    let file = CaseFile::parse(text, "rig.toml").unwrap();
    let c = calibrate(&file, "rig.toml", data, "rig.csv", &Request::default()).unwrap();
    let (s_hat, se) = (c.sets[0].fit.values[0], c.sets[0].fit.std_errors.as_ref().unwrap()[0]);
    let sigma = se / s_hat;
    let case_at = |r: f64, scale: f64| -> String {
        text.replace("torsion_centre = -9.525e-3", &format!("torsion_centre = {r:e}"))
            .replace("nodal_diameters = [0, 2, 4, 6]", "nodal_diameters = [4]")
            .replace("carry_over = \"vermes\"", &format!("carry_over = \"vermes\"\ncd_scale = {scale:e}"))
    };
    let w = |r: f64, scale: f64| -> f64 {
        let f = CaseFile::parse(&case_at(r, scale), "x.toml").unwrap();
        let case = f.validate("x.toml").unwrap();
        seal_flutter::run::evaluate(&case, case.barotropy()).unwrap().modes[0].work_per_cycle
    };
    // The torsion centre where ND 4 flips at s* = ŝ e^σ: bisection on r.
    let target = s_hat * sigma.exp();
    let (mut lo, mut hi) = (-2e-2, -1e-2);
    assert!(w(lo, target).signum() != w(hi, target).signum(), "no flip of ND 4 between the bounds");
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if w(mid, target).signum() == w(lo, target).signum() { lo = mid } else { hi = mid }
    }
    let r = 0.5 * (lo + hi);
    let file_r = CaseFile::parse(&case_at(r, 1.0).replace("\ncd_scale = 1e0", ""), "x.toml").unwrap();
    let f = sample(&c, &file_r, "x.toml", 4000, 7).unwrap();
    let unstable_at_hat = w(r, s_hat) > 0.0;
    let want = if unstable_at_hat { 1.0 - 0.158655 } else { 0.158655 };
    let got = f.modes[0].2;
    assert!((got - want).abs() < 3.0 * (want * (1.0 - want) / 4000.0).sqrt(), "P {got} vs {want}");
    assert!(f.interval95.0 <= f.p_flutter && f.p_flutter <= f.interval95.1);
    // The same seed gives the same numbers; the CLI says it.
    assert_eq!(sample(&c, &file_r, "x.toml", 4000, 7).unwrap(), f);
    let o = run(&[
        "calibrate",
        "examples/calibration/rig.toml",
        "--data",
        "examples/calibration/rig.csv",
        "--samples",
        "200",
        "--json",
    ]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["flutter"]["samples"].as_u64(), Some(200));
    assert!(v["flutter"]["p_flutter"].as_f64().unwrap() > 0.99, "the rig's ND 0 and 2 are far from their flip");
}

#[test]
fn the_calibration_page_shows_the_fit_every_measurement_and_both_verdicts() {
    let page = tmp("calibration.html");
    let out = tmp("calibration.toml");
    let o = run(&[
        "calibrate",
        "examples/calibration/rig.toml",
        "--data",
        "examples/calibration/rig.csv",
        "--report",
        page.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--samples",
        "100",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&page).unwrap();
    // 24 measurements (6 points x leakage and 3 pressures), one row each.
    assert_eq!(html.matches("</td><td class=\"l\">p").count() + html.matches("</td><td class=\"l\">m_dot").count(), 24);
    for needle in ["cd_scale", "fig-pressures-all", "as given", "calibrated", "P(flutter)", "SHA-256"] {
        assert!(html.contains(needle), "{needle}");
    }
    assert!(!html.contains("<script"), "self-contained, no script");
    // A report that cannot be written leaves no calibrated case either.
    let fresh = tmp("never.toml");
    let o = run(&[
        "calibrate",
        "examples/calibration/rig.toml",
        "--data",
        "examples/calibration/rig.csv",
        "--report",
        "no/such/dir/page.html",
        "--out",
        fresh.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!fresh.exists());
}

#[test]
fn draws_over_clearance_sets_spread_kappa_by_its_standard_error() {
    // κ is linear in the sets' ln H and each set's ln H is drawn normal from
    // its fit, so κ's draws are normal with the fitted κ as mean and
    // kappa_std_errors as standard deviation: over 4000 draws the mean
    // within 3 se/√n, the standard deviation within 3/√(2n) = 3.4 % of it.
    // The reference set's gaps spread by their own standard errors.
    use seal_flutter::calibrate::{FitKind, Request, calibrate, parameter_draws};
    use seal_flutter::case::CaseFile;
    let file = CaseFile::parse(include_str!("../../../examples/calibration/rig.toml"), "rig.toml").unwrap();
    let data = include_str!("../../../examples/calibration/sets.csv");
    let c = calibrate(&file, "rig.toml", data, "sets.csv", &Request { fit: Some(FitKind::Gaps), carry_over: None })
        .unwrap();
    assert_eq!((c.sets.len(), c.reference), (3, 1));
    let n = 4000;
    let draws = parameter_draws(&c, n, 11).unwrap();
    let stats = |x: Vec<f64>| {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        (m, (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt())
    };
    let bound = 3.0 / (2.0 * n as f64).sqrt();
    for j in 0..4 {
        let (k, se) = (c.kappa[j].unwrap(), c.kappa_std_errors[j].unwrap());
        let (m, sd) = stats(draws.iter().map(|d| d.kappa.as_ref().unwrap()[j]).collect());
        assert!((m - k).abs() < 3.0 * se / (n as f64).sqrt(), "fin {}: mean {m} vs {k}", j + 1);
        assert!((sd / se - 1.0).abs() < bound, "fin {}: sd {sd} vs se {se}", j + 1);
        let f = &c.sets[1].fit;
        let (_, sd_ln) = stats(draws.iter().map(|d| d.values[j].ln()).collect());
        let se_ln = f.covariance_ln.as_ref().unwrap()[j][j].sqrt();
        assert!((sd_ln / se_ln - 1.0).abs() < bound, "fin {}: ln H sd {sd_ln} vs {se_ln}", j + 1);
    }
    // A fit of the Laby3 scale carries no κ of its own.
    let rig = calibrate(
        &file,
        "rig.toml",
        include_str!("../../../examples/calibration/rig.csv"),
        "rig.csv",
        &Request::default(),
    )
    .unwrap();
    assert!(parameter_draws(&rig, 3, 1).unwrap().iter().all(|d| d.kappa.is_none()));
}

#[test]
fn the_sets_example_gives_kappa_within_a_standard_error_of_the_drawings() {
    // examples/calibration/sets.csv: rig.toml's seal (cd_scale 0.93, whose
    // κ is Laby3's) at clearances x 0.95, 1, 1.05 plus noise. The theory
    // manual quotes κ ± se per fin; each lies within one standard error of
    // the Laby3/Vermes κ (docs/theory.md §13's reference values).
    let v = json(&[
        "calibrate",
        "examples/calibration/rig.toml",
        "--data",
        "examples/calibration/sets.csv",
        "--fit",
        "gaps",
        "--json",
    ]);
    let drawn = [1.008_011_54, 1.290_161_18, 1.245_319_53, 1.290_161_18];
    let quoted = [(1.056, 0.083), (1.200, 0.143), (1.250, 0.082), (1.305, 0.075)];
    for j in 0..4 {
        let (k, se) = (v["kappa"][j].as_f64().unwrap(), v["kappa_std_errors"][j].as_f64().unwrap());
        assert!((k - quoted[j].0).abs() < 5e-4 && (se - quoted[j].1).abs() < 5e-4, "fin {}: {k} ± {se}", j + 1);
        assert!((k - drawn[j]).abs() < se, "fin {}: {k} ± {se} vs {}", j + 1, drawn[j]);
    }
    assert_eq!(v["reference"], 1);
    assert_eq!(v["sets"][1]["label"], "nominal");
}
