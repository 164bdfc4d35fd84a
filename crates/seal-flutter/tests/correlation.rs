//! A fitted correlation is evaluated only where it means something
//! (docs/theory.md §13): the Laby3 C_d polynomial beyond w/c ≈ 8 gives
//! C_d > 1 and κ < 0, which once flipped every verdict with only a range
//! warning. And Vermes' carry-over on a stepped seal follows §14's default.

mod common;

use common::*;

/// The four-fin seal of the report: L = s = 3.175 mm, R = 0.12 m, c and w as given.
fn drawn(name: &str, clearances: &str, tip_width: &str, discharge: &str) -> String {
    case_with(
        name,
        &format!(
            "[operating]\np0 = 3e5\nt0 = 300.0\npe = 1e5\n[geometry]\nradius = 0.12\npitch = 3.175e-3\nheight = 3.175e-3\nclearances = {clearances}\ntip_width = {tip_width}\n{discharge}\n[mode]\nfrequency = 2450.0\ntorsion_centre = -9.525e-3\nnodal_diameters = [0, 2, 4, 6]\namplitude = 1e-5\n"
        ),
    )
}

#[test]
fn a_laby3_c_d_above_one_is_refused_naming_the_fin_and_its_w_over_c() {
    // w/c = 10: C_d = 1.515 and κ = −3.3 once gave ND 0–4 stable and ND 6
    // unstable, the opposite of a constant C_d = 0.7.
    let bad = drawn("wc10.toml", "[1.5e-5, 1.5e-5, 1.5e-5, 1.5e-5]", "1.5e-4", "");
    for extra in [&[][..], &["--json"], &["--csv"]] {
        let mut args = vec!["run", bad.as_str()];
        args.extend_from_slice(extra);
        rejected(
            &args,
            &["[geometry] clearances", "fin 1 has w/c = 10", "C_d = 1.51", "(0, 1]", "model = \"constant\""],
        );
    }
    // `screen` keeps going: the seal's row says why, and the run exits 2.
    let o = run(&["screen", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("fin 1 has w/c = 10") && out.contains("1 seal: 0 unstable, 1 failed"), "{out}");
    // The constant model is no correlation: it runs, and its verdicts are
    // the opposite of the extrapolated ones (ND 0–4 unstable, ND 6 stable).
    let constant = drawn(
        "wc10-constant.toml",
        "[1.5e-5, 1.5e-5, 1.5e-5, 1.5e-5]",
        "1.5e-4",
        "[discharge]\nmodel = \"constant\"\ncd = 0.7",
    );
    let v = json(&["run", &constant, "--json"]);
    let w = works(&v);
    assert!(w[..3].iter().all(|&w| w > 0.0) && w[3] < 0.0, "{w:?}");
    // A clearance of 1e-12 m is refused, not an effective gap of 5.6e17 m.
    let tiny = drawn("tiny.toml", "[1e-12, 3e-4, 3e-4, 3e-4]", "1.5e-4", "");
    rejected(&["run", &tiny], &["fin 1 has w/c = 150000000", "clearance 1e-12 m"]);
    // w/c = 8.5 (c = 17.647 µm): C_d = 0.935 < 1 but κ < 0 at every fin.
    let kappa = drawn("kappa.toml", "[1.7647e-5, 3e-4, 3e-4, 3e-4]", "1.5e-4", "[discharge]\ncarry_over = \"none\"");
    rejected(&["run", &kappa], &["fin 1 has w/c = 8.5", "kappa = d ln H/d ln c = -"]);
}

#[test]
fn between_the_fitted_range_and_the_limits_the_fin_is_warned_about_in_five_digits() {
    // w/c = 8 at fin 1 only: computed (κ = 0.0524 there) and warned.
    let v = json(&["run", &drawn("wc8.toml", "[1.5e-5, 3e-4, 3e-4, 3e-4]", "1.2e-4", ""), "--json"]);
    let w = warnings_with(&v, "laby3");
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("fin 1 (w/c = 8)") && !w[0].contains("fin 2"), "{w:?}");
    let kappa = v["steady"]["fin_gaps"][0]["kappa"].as_f64().unwrap();
    assert!((kappa - 0.0524118).abs() < 1e-6, "{kappa}");
    // w/c = 5.000000000000001 once printed all 16 digits.
    let v = json(&["run", &drawn("wc5.toml", "[3e-5, 3e-4, 3e-4, 3e-4]", "1.5000000000000003e-4", ""), "--json"]);
    let w = warnings_with(&v, "laby3");
    assert!(w[0].contains("fin 1 (w/c = 5)"), "{w:?}");
}

/// The stepped seal of docs/theory.md §14 drawn with c = 0.3 mm, w = 0.15 mm,
/// rotating about (−2L, 0.14 m).
fn stepped(name: &str, carry: &str) -> String {
    case_with(
        name,
        &format!(
            "[operating]\np0 = 3.0e5\nt0 = 300.0\npe = 1.0e5\n[geometry]\ntip_radii = [0.120, 0.122, 0.124, 0.126]\npitch = 7.9e-3\nheight = 5.0e-3\nclearances = [3e-4, 3e-4, 3e-4, 3e-4]\ntip_width = 1.5e-4\n{carry}\n[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.14\nnodal_diameters = [0, 4]\namplitude = 1.0e-5\n"
        ),
    )
}

#[test]
fn a_stepped_seal_has_no_carry_over_where_the_step_beats_the_clearance() {
    // docs/theory.md §14: steps of 2 mm > c = 0.3 mm break the jet, so the
    // default is mu = 1; keeping Vermes raises the leakage 11.7 % and W at
    // ND 4 from +394.6 to +556.6 J per unit amplitude squared.
    let default = json(&["run", &stepped("st-default.toml", ""), "--json"]);
    let forced = json(&["run", &stepped("st-vermes.toml", "[discharge]\ncarry_over = \"vermes\""), "--json"]);
    let w4 = |v: &serde_json::Value| works(v)[1] / 1e-10;
    assert!((w4(&default) - 394.6).abs() < 0.05, "{}", w4(&default));
    assert!((w4(&forced) - 556.6).abs() < 0.05, "{}", w4(&forced));
    let m = |v: &serde_json::Value| v["steady"]["m_dot"].as_f64().unwrap();
    assert!((m(&forced) / m(&default) - 1.117).abs() < 5e-4, "{}", m(&forced) / m(&default));
    // The output names the fins that had it.
    let flags = |v: &serde_json::Value| -> Vec<bool> {
        v["steady"]["fin_gaps"].as_array().unwrap().iter().map(|f| f["carry_over"].as_bool().unwrap()).collect()
    };
    assert_eq!(flags(&default), [false; 4]);
    assert_eq!(flags(&forced), [false, true, true, true]);
    assert!(warnings_with(&default, "carry_over").is_empty(), "{:?}", default["warnings"]);
    assert_eq!(warnings_with(&forced, "carry_over = vermes on a stepped seal").len(), 1);
    let o = run(&["run", &stepped("st-text.toml", "")]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("carry-over: none (mu = 1 at every fin)"));
    let o = run(&["run", &stepped("st-forced-text.toml", "[discharge]\ncarry_over = \"vermes\"")]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("carry-over (Vermes): fins 2, 3, 4"));
}

#[test]
fn a_small_step_keeps_its_carry_over_and_the_text_names_both_kinds() {
    // Fins 1–2 level, a 2 mm step before fin 3, fin 4 level with fin 3.
    let text = std::fs::read_to_string(stepped("st-mixed-src.toml", ""))
        .unwrap()
        .replace("tip_radii = [0.120, 0.122, 0.124, 0.126]", "tip_radii = [0.120, 0.120, 0.122, 0.122]");
    let path = case_with("st-mixed.toml", &text);
    let v = json(&["run", &path, "--json"]);
    let flags: Vec<bool> =
        v["steady"]["fin_gaps"].as_array().unwrap().iter().map(|f| f["carry_over"].as_bool().unwrap()).collect();
    assert_eq!(flags, [false, true, false, true]);
    let mu = v["steady"]["fin_gaps"][1]["carry_over_factor"].as_f64().unwrap();
    assert!(mu > 1.1, "{mu}");
    let o = run(&["run", &path]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("carry-over (Vermes): fins 2, 4; none at fins 3"), "{out}");
}

mod fuzz {
    //! The correlation-range class over random drawings, through the
    //! library: every drawing is either refused naming a fin whose w/c
    //! takes the polynomial out of its limits, or evaluated with every
    //! fin's C_d in (0, 1] and κ > 0 and warned about exactly the fins
    //! outside the fitted w/c range.

    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;
    use seal_flutter::case::Case;

    fn drawing(c: &[f64], w: f64, carry: bool) -> String {
        let list: Vec<String> = c.iter().map(|x| format!("{x:e}")).collect();
        format!(
            "[operating]\np0 = 3e5\nt0 = 300.0\npe = 1e5\n[geometry]\nradius = 0.12\npitch = 3.175e-3\nheight = 3.175e-3\nclearances = [{}]\ntip_width = {w:e}\n[discharge]\ncarry_over = \"{}\"\n[mode]\nfrequency = 2450.0\ntorsion_centre = -9.525e-3\nnodal_diameters = [0, 4]\namplitude = 1e-9\n",
            list.join(", "),
            if carry { "vermes" } else { "none" }
        )
    }

    proptest! {
        // A fixed seed: CI runs the same 400 drawings every time.
        #![proptest_config(ProptestConfig {
            cases: 400,
            failure_persistence: None,
            rng_seed: RngSeed::Fixed(0x05ea_1c0d),
            ..ProptestConfig::default()
        })]

        #[test]
        fn a_drawing_is_refused_by_its_fin_or_evaluated_inside_the_limits(
            log_c in prop::collection::vec(-6.5f64..-3.0, 2..6),
            log_w in -5.0f64..-3.0,
            carry in any::<bool>(),
        ) {
            let c: Vec<f64> = log_c.iter().map(|x| 10f64.powf(*x)).collect();
            let w = 10f64.powf(log_w);
            match Case::from_text(&drawing(&c, w, carry), "fuzz.toml") {
                Ok(case) => {
                    let d = case.drawing().unwrap();
                    for f in &d.fins {
                        prop_assert!(f.cd > 0.0 && f.cd <= 1.0 && f.kappa > 0.0 && f.mu >= 1.0, "{f:?}");
                    }
                    // The warning names exactly the fins outside 0.1..5.
                    let outside: Vec<usize> =
                        (0..c.len()).filter(|&j| !(0.1..=5.0).contains(&(w / c[j]))).map(|j| j + 1).collect();
                    let warning = case.warnings().iter().find(|m| m.contains("[discharge] laby3"));
                    prop_assert_eq!(warning.is_some(), !outside.is_empty(), "{:?}", case.warnings());
                    if let Some(m) = warning {
                        for j in 1..=c.len() {
                            prop_assert_eq!(m.contains(&format!("fin {j} (")), outside.contains(&j), "{}", m);
                        }
                    }
                }
                Err(e) => {
                    let m = e.to_string();
                    if let Some(at) = m.find("[geometry] clearances: fin ") {
                        // The fin named is one whose w/c is beyond C_d = 1 or κ = 0
                        // (w/c ≈ 8.04), and the first such fin.
                        let fin: usize = m[at + 27..].split(' ').next().unwrap().parse().unwrap();
                        prop_assert!(w / c[fin - 1] > 8.0, "{m}");
                        prop_assert!((0..fin - 1).all(|j| w / c[j] < 8.1), "{m}");
                    } else {
                        // Anything else is some other input's one-line refusal.
                        prop_assert!(!m.contains('\n') && !m.is_empty(), "{m}");
                        prop_assert!(!m.contains("NaN"), "{m}");
                    }
                }
            }
        }
    }
}
