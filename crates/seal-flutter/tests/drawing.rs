//! Effective gaps from the drawing (docs/theory.md §13) through the case
//! file: the theory manual's reference values, the κ-scaled forcing, and
//! what it does to the verdict.

mod common;

use common::*;

fn drawing() -> String {
    std::fs::read_to_string("../../examples/from-drawing.toml").unwrap()
}

/// W/Δθ² (J) of every mode of a case text.
fn w_per_amp2(name: &str, text: &str) -> Vec<(i64, f64)> {
    let doc = json(&["run", &case_with(name, text), "--json"]);
    doc["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (m["nd"].as_i64().unwrap(), m["work_per_cycle"].as_f64().unwrap() / 1e-6))
        .collect()
}

fn at(w: &[(i64, f64)], nd: i64) -> f64 {
    w.iter().find(|(n, _)| *n == nd).unwrap().1
}

fn close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-8 * want.abs(), "{what}: {got} vs {want}");
}

#[test]
fn the_theory_manual_reference_from_the_drawing() {
    let doc = json(&["run", "examples/from-drawing.toml", "--json"]);
    let fins = doc["steady"]["fin_gaps"].as_array().unwrap();
    let want = [
        (0.65390063, 1.0, 1.00801154),
        (0.65390063, 1.40318062, 1.29016118),
        (0.65345882, 1.33722067, 1.24531953),
        (0.65390063, 1.40318062, 1.29016118),
    ];
    for (f, (cd, mu, kappa)) in fins.iter().zip(want) {
        assert!((f["cd"].as_f64().unwrap() - cd).abs() < 5e-9, "{f}");
        assert!((f["carry_over_factor"].as_f64().unwrap() - mu).abs() < 5e-9, "{f}");
        assert!((f["kappa"].as_f64().unwrap() - kappa).abs() < 5e-9, "{f}");
    }
    let p: Vec<f64> =
        doc["steady"]["cavity_pressures"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (got, want) in p.iter().zip([251705.43, 224319.05, 163667.05]) {
        assert!((got - want).abs() < 0.01, "{got} vs {want}");
    }
    assert!((doc["steady"]["m_dot_per_length"].as_f64().unwrap() - 0.10352034).abs() < 1e-8);
    let w = w_per_amp2("drawing-ref.toml", &drawing());
    close(at(&w, 0), 155.276056, "ND 0");
    close(at(&w, 4), 94.8600005, "ND 4");
}

#[test]
fn the_same_effective_gaps_given_directly_flip_nd_4() {
    // gaps = H_j from the drawing imply dH = dc: ND 4 turns stable.
    let doc = json(&["run", "examples/from-drawing.toml", "--json"]);
    let h: Vec<String> = doc["steady"]["fin_gaps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| format!("{:e}", f["effective_gap"].as_f64().unwrap()))
        .collect();
    let text = drawing()
        .replacen("clearances = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]", &format!("gaps = [{}]", h.join(", ")), 1)
        .replacen("tip_width = 0.15e-3 ", "", 1);
    let text = text.split("[discharge]").next().unwrap().to_owned() + "[mode]" + text.split("[mode]").nth(1).unwrap();
    let w = w_per_amp2("effective.toml", &text);
    close(at(&w, 0), 75.5349783, "ND 0");
    close(at(&w, 4), -14.6689696, "ND 4");
    assert!(at(&w_per_amp2("drawing-flip.toml", &drawing()), 4) > 0.0, "from the drawing ND 4 is unstable");
}

#[test]
fn without_carry_over_and_with_a_constant_discharge_coefficient() {
    let none = drawing().replacen("carry_over = \"vermes\"", "carry_over = \"none\"", 1);
    let w = w_per_amp2("no-carry.toml", &none);
    close(at(&w, 0), 55.8290071, "no carry-over ND 0");
    close(at(&w, 4), -51.1141045, "no carry-over ND 4");
    let constant = none.replacen("model = \"laby3\"", "model = \"constant\"\ncd = 0.7", 1);
    let w = w_per_amp2("constant.toml", &constant);
    close(at(&w, 0), 57.7495064, "constant ND 0");
    close(at(&w, 4), -52.4231990, "constant ND 4");
}

#[test]
fn a_unit_discharge_without_carry_over_is_the_gaps_case_exactly() {
    // C_d = 1, μ = 1: H = c and κ = 1, so dH = dc, the effective-gap model.
    let drawn = drawing().replacen("model = \"laby3\"", "model = \"constant\"\ncd = [1.0, 1.0, 1.0, 1.0]", 1).replacen(
        "carry_over = \"vermes\"",
        "carry_over = \"none\"",
        1,
    );
    let gaps = drawing().replacen("clearances = [", "gaps = [", 1).replacen("tip_width = 0.15e-3 ", "", 1);
    let gaps = gaps.split("[discharge]").next().unwrap().to_owned() + "[mode]" + gaps.split("[mode]").nth(1).unwrap();
    for ((na, a), (nb, b)) in w_per_amp2("unit-cd.toml", &drawn).iter().zip(w_per_amp2("unit-gaps.toml", &gaps)) {
        assert_eq!(*na, nb);
        assert!((a - b).abs() <= 1e-12 * b.abs(), "ND {na}: {a} vs {b}");
    }
}

#[test]
fn sweeps_and_samples_scale_the_clearances_and_re_evaluate_the_discharge() {
    // clearance_factor 0.8 at point 2 is the drawing with every clearance x 0.8.
    let sweep = drawing() + "\n[sweep]\nspeed = [1000.0, 2000.0]\nclearance_factor = [1.0, 0.8]\n";
    let doc = json(&["run", &case_with("drawing-sweep.toml", &sweep), "--json"]);
    let scaled = drawing().replacen(
        "clearances = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]",
        &format!("clearances = [{:e}, {:e}, {:e}, {:e}]", 0.30e-3 * 0.8, 0.30e-3 * 0.8, 0.25e-3 * 0.8, 0.30e-3 * 0.8),
        1,
    );
    let by_hand = w_per_amp2("drawing-scaled.toml", &scaled);
    let point = doc["sweep"]["points"][1]["modes"].as_array().unwrap();
    for m in point {
        let w = m["work_per_cycle"].as_f64().unwrap() / 1e-6;
        let want = at(&by_hand, m["nd"].as_i64().unwrap());
        assert!((w - want).abs() <= 1e-12 * want.abs(), "ND {}: {w} vs {want}", m["nd"]);
    }
    // The C_d of the scaled clearances differs (w/c changed): not a plain scaling.
    let a = json(&["run", &case_with("drawing-scaled2.toml", &scaled), "--json"]);
    assert_ne!(
        a["steady"]["fin_gaps"][0]["cd"],
        json(&["run", "examples/from-drawing.toml", "--json"])["steady"]["fin_gaps"][0]["cd"]
    );
    // A gap_factor with no spread samples the nominal case.
    let mc = drawing() + "\n[uncertainty]\ngap_factor = { dist = \"normal\", mean = 1.0, sd = 1e-12 }\n";
    let doc = json(&["run", &case_with("drawing-mc.toml", &mc), "--json", "--samples", "16"]);
    let nominal = w_per_amp2("drawing-nominal.toml", &drawing());
    for m in doc["uncertainty"]["modes"].as_array().unwrap() {
        let want = at(&nominal, m["nd"].as_i64().unwrap());
        let p50 = m["w_p50"].as_f64().unwrap() / 1e-6;
        assert!((p50 - want).abs() <= 1e-6 * want.abs(), "ND {}: {p50} vs {want}", m["nd"]);
    }
}

#[test]
fn drawing_inputs_are_checked_and_named() {
    let d = drawing();
    let both = d.replacen("tip_width = 0.15e-3 ", "tip_width = 0.15e-3\ngaps = [1e-4, 1e-4, 1e-4, 1e-4]", 1);
    rejected(&["run", &case_with("both.toml", &both)], &["clearances", "replaces gaps"]);
    let no_tip = d.replacen("tip_width = 0.15e-3 ", "", 1);
    rejected(&["run", &case_with("no-tip.toml", &no_tip)], &["[geometry]", "tip_width"]);
    let tips = d.replacen("tip_width = 0.15e-3 ", "tip_widths = [0.15e-3, 0.15e-3]", 1);
    rejected(&["run", &case_with("tips.toml", &tips)], &["tip_widths has 2 values", "one per fin"]);
    // A clearance close to the pitch: Vermes' alpha >= 1 at fin 3.
    let wide = d.replacen("0.25e-3, 0.30e-3]", "2.8e-3, 0.30e-3]", 1);
    rejected(&["run", &case_with("wide.toml", &wide)], &["carry_over", "fin 3", "alpha"]);
    let cd = d.replacen("model = \"laby3\"", "model = \"laby3\"\ncd = 0.7", 1);
    rejected(&["run", &case_with("cd.toml", &cd)], &["[discharge] cd", "constant"]);
    let bad = d.replacen("model = \"laby3\"", "model = \"laby9\"", 1);
    rejected(
        &["run", &case_with("model.toml", &bad)],
        &["[discharge] model", "unknown variant `laby9`, expected one of `laby3`, `constant`, `calibrated`"],
    );
    let carry = d.replacen("carry_over = \"vermes\"", "carry_over = \"full\"", 1);
    rejected(
        &["run", &case_with("carry.toml", &carry)],
        &["[discharge] carry_over", "unknown variant `full`, expected `vermes` or `none`"],
    );
    let neg = d.replacen("0.25e-3, 0.30e-3]", "-0.25e-3, 0.30e-3]", 1);
    rejected(&["run", &case_with("neg.toml", &neg)], &["[geometry] clearances = -0.00025"]);
    let stray =
        std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap() + "\n[discharge]\nmodel = \"laby3\"\n";
    rejected(&["run", &case_with("stray.toml", &stray)], &["[discharge]", "clearances"]);
    // w/c outside the fitted range warns.
    let thin = d.replacen("tip_width = 0.15e-3 ", "tip_width = 2.0e-3 ", 1);
    let doc = json(&["run", &case_with("thin.toml", &thin), "--json"]);
    let warnings = doc["warnings"].as_array().unwrap();
    assert!(
        warnings.iter().any(|w| w.as_str().unwrap().contains("laby3") && w.as_str().unwrap().contains("fin 3")),
        "{doc}"
    );
}

#[test]
fn the_drawings_own_gaps_and_kappa_as_calibrated_gaps_give_its_work() {
    // [discharge] model = "calibrated" with the drawing's H_j and κ_j at its
    // own clearances is the same seal: the same gaps and dH/dc = κ H/c, so
    // the same W at every ND to rounding.
    let nominal = json(&["run", "examples/from-drawing.toml", "--json"]);
    let fins = nominal["steady"]["fin_gaps"].as_array().unwrap();
    let list =
        |key: &str| fins.iter().map(|f| format!("{:e}", f[key].as_f64().unwrap())).collect::<Vec<_>>().join(", ");
    let section = format!(
        "[discharge]\nmodel = \"calibrated\"\ngaps = [{}]\nat_clearances = [{}]\nkappa = [{}]\n",
        list("effective_gap"),
        list("clearance"),
        list("kappa")
    );
    let d = drawing();
    let (head, tail) = d.split_once("[discharge]").unwrap();
    let tail = tail.split_once("\n[").map_or(String::new(), |(_, t)| format!("\n[{t}"));
    let calibrated = format!("{head}{section}{tail}");
    let (a, b) = (w_per_amp2("calibrated-own.toml", &calibrated), w_per_amp2("drawing-own.toml", &d));
    assert_eq!(a.len(), b.len());
    for ((na, wa), (nb, wb)) in a.iter().zip(&b) {
        assert_eq!(na, nb);
        assert!((wa - wb).abs() <= 1e-12 * wb.abs(), "ND {na}: {wa} vs {wb}");
    }
    // Each of its inputs is checked and named.
    for (edit, want) in [
        ("kappa = [", "kappa = [1.0, "),
        ("model = \"calibrated\"", "model = \"calibrated\"\ncarry_over = \"vermes\""),
        ("model = \"calibrated\"", "model = \"calibrated\"\ncd = 0.7"),
    ] {
        let bad = calibrated.replacen(edit, want, 1);
        let words: &[&str] = match want {
            w if w.starts_with("kappa") => &["[discharge] kappa has 5 values", "4 fins"],
            w if w.contains("vermes") => &["carry_over", "already hold the carry-over"],
            _ => &["[discharge] cd", "calibrated"],
        };
        rejected(&["run", &case_with("calibrated-bad.toml", &bad)], words);
    }
    let negative = calibrated.replacen("kappa = [", "kappa = [-", 1);
    rejected(&["run", &case_with("calibrated-neg.toml", &negative)], &["[discharge] kappa = -", "> 0"]);
    let missing = calibrated.replacen("at_clearances", "#at_clearances", 1);
    rejected(&["run", &case_with("calibrated-miss.toml", &missing)], &["needs at_clearances"]);
    let stray = d.replacen("model = \"laby3\"", "model = \"laby3\"\nkappa = [1.0, 1.0, 1.0, 1.0]", 1);
    rejected(&["run", &case_with("stray-kappa.toml", &stray)], &["kappa", "model = \"calibrated\""]);
}

#[test]
fn interlocking_fins_have_no_carry_over_and_the_swirl_estimate_uses_the_clearance() {
    let d = drawing().replacen("carry_over = \"vermes\"", "", 1);
    let est =
        "\n[swirl]\nrotor_speed = 1200.0\ninlet_ratio = 0.3\nfins_on = \"interlocking\"\nvibrating = \"stator\"\n";
    let doc = json(&["run", &case_with("inter.toml", &(d.clone() + est)), "--json"]);
    for f in doc["steady"]["fin_gaps"].as_array().unwrap() {
        assert_eq!(f["carry_over_factor"], 1.0, "{f}");
    }
    rejected(
        &["run", &case_with("inter-vermes.toml", &(drawing() + est))],
        &["carry_over = \"vermes\"", "interlocking"],
    );
    // The report shows the table.
    let o = run(&["run", "examples/from-drawing.toml"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("effective gaps from the drawing") && text.contains("kappa"), "{text}");
    // The rotation keeps its centre and its unit, though it is solved as a shape.
    assert!(text.contains("torsion centre r                     -9.52500 mm (r/L = -3.0000)"), "{text}");
    assert!(text.contains("amplitude                            0.001000 rad"), "{text}");
}

#[test]
fn the_nonlinear_run_with_the_instantaneous_effective_gaps_converges_to_the_kappa_forced_work() {
    // The chained ND 0 cavities forced by H_j(c_j(t)) = C_d(c) mu(c) c: as the
    // amplitude shrinks W_nonlinear/W_linear -> 1 with an O(dtheta^2) error,
    // which holds only if the linear forcing is dH = kappa (H/c) dc.
    // The same at ND 3 and -6, four fins: 1 - ratio falls a hundredfold.
    for nd in ["0", "3", "-6"] {
        let ratio = |amp: &str| {
            let doc = json(&["transient", "examples/from-drawing.toml", "--nd", nd, "--amplitude", amp, "--json"]);
            doc["runs"][0]["ratio"].as_f64().unwrap()
        };
        let (big, small) = (ratio("1e-4"), ratio("1e-5"));
        assert!((small - 1.0).abs() < 1e-6, "ND {nd}, 1e-5: {small}");
        let order = ((1.0 - big) / (1.0 - small)).log10();
        assert!((big - 1.0).abs() < 1e-4 && (1.9..2.1).contains(&order), "ND {nd}: 1e-4: {big}, 1e-5: {small}");
    }
    // The effective-gap forcing (dH = dc) is far from the nonlinear run:
    // its linear W at ND 0 is 75.53 J/rad^2 against 155.28.
    let doc = json(&["transient", "examples/from-drawing.toml", "--nd", "0", "--amplitude", "1e-5", "--json"]);
    let w = doc["runs"][0]["work_per_cycle"].as_f64().unwrap() / 1e-10;
    assert!((w / 155.276056 - 1.0).abs() < 1e-6 && (w / 75.5349783 - 1.0).abs() > 1.0, "{w}");
    // Two fins from the drawing, at ND 0 and ND 2: the rotation's fins see
    // C_d(c) mu(c) c at their instantaneous clearances.
    let two = drawing()
        .replacen("clearances = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]", "clearances = [0.30e-3, 0.25e-3]", 1)
        .replacen("torsion_centre = -9.525e-3", "torsion_centre = -1.5e-3", 1);
    let two = case_with("two-drawn.toml", &two);
    for nd in ["0", "2"] {
        let doc = json(&["transient", &two, "--nd", nd, "--amplitude", "1e-5", "--json"]);
        let r = doc["runs"][0]["ratio"].as_f64().unwrap();
        assert!((r - 1.0).abs() < 1e-8, "two fins, ND {nd}: {r}");
    }
}

#[test]
fn the_worked_example_and_its_effective_gap_twin_disagree_on_nd_4() {
    let drawn = json(&["run", "examples/from-drawing.toml", "--json"]);
    let twin = json(&["run", "examples/from-drawing-effective.toml", "--json"]);
    // The same steady state (the twin's gaps are the drawing's H) ...
    assert_eq!(drawn["steady"]["cavity_pressures"], twin["steady"]["cavity_pressures"]);
    for f in twin["steady"]["fin_gaps"].as_array().unwrap() {
        assert!(f["kappa"].is_null() && f["cd"].is_null() && f["gap_sensitivity"] == 1.0, "{f}");
    }
    // ... and the opposite verdict at ND 4.
    let nd4 = |d: &serde_json::Value| {
        d["modes"].as_array().unwrap().iter().find(|m| m["nd"] == 4).unwrap()["verdict"].clone()
    };
    assert_eq!((nd4(&drawn), nd4(&twin)), (serde_json::json!("unstable"), serde_json::json!("stable")));
}

#[test]
fn leakage_of_ross_golden_labyrinths_this_model_and_the_difference() {
    // ROSS 2.x golden seals (docs/theory.md §13 peer table): p_in 308 kPa,
    // p_out 94.3 kPa, T 283.15 K, shaft diameter 145 mm, pitch = tooth height
    // 3.175 mm, tip width 0.1524 mm, M = 28.96807 kg/kmol, gamma = 1.41;
    // total leakage = m' 2 pi (R + c/2).
    let r_gas = 8314.462618 / 28.96807;
    for (fins_on, c, teeth, p_in, this_model, ross) in [
        ("interlocking", 0.30e-3, 16, 308e3, 0.0225231, 0.0237191),
        ("rotor", 0.25e-3, 16, 308e3, 0.0244957, 0.0249155),
        ("stator", 0.30e-3, 16, 308e3, 0.0307077, 0.0310139),
        ("interlocking", 0.30e-3, 3, 1e6, 0.1506255, 0.1552946),
    ] {
        let carry = if fins_on == "interlocking" { "none" } else { "vermes" };
        let clearances = vec![format!("{c:e}"); teeth].join(", ");
        let text = format!(
            "[gas]\ngamma = 1.41\nr_gas = {r_gas}\n[operating]\np0 = {p_in}\nt0 = 283.15\npe = 94300.0\n\
             [geometry]\nradius = 0.0725\npitch = 3.175e-3\nheight = 3.175e-3\nclearances = [{clearances}]\ntip_width = 0.1524e-3\n\
             [discharge]\ncarry_over = \"{carry}\"\n[mode]\nfrequency = 100.0\ntorsion_centre = 0.0\nnodal_diameters = [0]\namplitude = 1e-4\n"
        );
        let doc = json(&["run", &case_with("ross.toml", &text), "--json"]);
        let m = doc["steady"]["m_dot_per_length"].as_f64().unwrap() * 2.0 * std::f64::consts::PI * (0.0725 + c / 2.0);
        assert!((m - this_model).abs() <= 5e-8, "{fins_on} c {c} {teeth} teeth: {m} vs {this_model}");
        // The stated difference from ROSS (its isentropic temperature drop
        // per tooth and kinetic carry-over, against the adiabatic cavity here).
        let diff = m / ross - 1.0;
        let stated = match (fins_on, teeth) {
            ("interlocking", 16) => -0.050,
            ("rotor", _) => -0.017,
            ("stator", _) => -0.010,
            _ => -0.030,
        };
        assert!((diff - stated).abs() < 0.0006, "{fins_on} {teeth}: {diff} vs {stated}");
    }
}

#[test]
fn an_r_range_map_of_a_drawing_rebuilds_the_rotation_from_the_fins() {
    let out = tmp("drawing-map.csv");
    let csv =
        map_csv(&out, &["--case", "examples/from-drawing.toml", "--r-range=-3:1", "--nd-range", "0:4", "--n", "3"]);
    let cell = |r: f64, nd: i64| -> f64 {
        let line = csv
            .lines()
            .skip(1)
            .find(|l| {
                let c: Vec<&str> = l.split(',').collect();
                c[0].parse::<f64>().unwrap() == r && c[2].parse::<i64>().unwrap() == nd
            })
            .unwrap();
        line.split(',').nth(3).unwrap().parse().unwrap()
    };
    // r/L = -3 is the example's own torsion centre: its ND 0 and ND 4.
    let w = w_per_amp2("drawing-map-ref.toml", &drawing());
    close(cell(-3.0, 0) / 1e-6, at(&w, 0), "map r/L -3, ND 0");
    close(cell(-3.0, 4) / 1e-6, at(&w, 4), "map r/L -3, ND 4");
    // r/L = -1 against the example with that centre.
    let moved = drawing().replacen("torsion_centre = -9.525e-3", "torsion_centre = -3.175e-3", 1);
    let w = w_per_amp2("drawing-map-moved.toml", &moved);
    close(cell(-1.0, 2) / 1e-6, at(&w, 2), "map r/L -1, ND 2");
    // [[modes]] shapes from the drawing are not rotations: refused as for gaps.
    let shapes = drawing().split("[mode]").next().unwrap().to_owned()
        + "[[modes]]\nnd = 0\nfrequency = 2450.0\ngap_change = [[1e-3, 0.0], [1e-3, 0.0], [1e-3, 0.0], [1e-3, 0.0]]\narea_change = [[1e-6, 0.0], [1e-6, 0.0], [1e-6, 0.0]]\n";
    rejected(
        &[
            "map",
            "--case",
            &case_with("drawing-shapes.toml", &shapes),
            "--r-range=-1:1",
            "--nd-range",
            "0:2",
            "--out",
            out.to_str().unwrap(),
        ],
        &["--r-range", "general mode shapes"],
    );
}

#[test]
fn screen_takes_a_case_from_the_drawing() {
    let o = run(&["screen", "examples/from-drawing.toml", "examples/from-drawing-effective.toml", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let drawn = json(&["run", "examples/from-drawing.toml", "--json"]);
    let worst = worst_work(&drawn);
    assert_eq!(rows[0]["work_per_cycle"].as_f64().unwrap(), worst);
    // From the drawing ND 0, 2 and 4 are unstable; with effective gaps ND 4 is not.
    assert!(rows[0]["unstable_modes"].as_u64().unwrap() > rows[1]["unstable_modes"].as_u64().unwrap(), "{rows}");
}
