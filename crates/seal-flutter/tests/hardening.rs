//! Inputs that once gave a wrong answer, a silent result or an error that
//! named neither the input nor its range (issue "Hardening"): each is now a
//! right answer or a one-line refusal naming the field and the range.

mod common;

use common::*;

fn default_with(name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    assert!(text.contains(from), "{from}");
    case_with(name, &text.replacen(from, to, 1))
}

#[test]
fn extreme_case_values_name_their_field_and_range() {
    let cases = [
        ("gap.toml", "gap_inlet = 1.0e-4", "gap_inlet = 1e-300", vec!["gap_exit/gap_inlet", "from 1e-4 to 1e4"]),
        ("freq.toml", "frequency = 2450.0 ", "frequency = 1e300 ", vec!["ND 0", "frequency out of range", "Hz"]),
        // At 1e16 Hz the CV column once read +1.98e-4 UNSTABLE from rounding.
        ("freq16.toml", "frequency = 2450.0 ", "frequency = 1e16 ", vec!["Omega", "six digits"]),
        (
            "tc.toml",
            "torsion_centre = 3.95e-3 ",
            "torsion_centre = 1e300 ",
            vec!["fin 1", "closes within the amplitude"],
        ),
        ("p0.toml", "p0 = 2.0e5 ", "p0 = 1e400 ", vec!["[operating] p0", "overflowed"]),
        ("type.toml", "radius = 0.12 ", "radius = \"big\" ", vec!["[geometry] radius", "expected a number"]),
    ];
    for (name, from, to, needles) in cases {
        let path = default_with(name, from, to);
        let mut all = vec![name];
        all.extend(needles);
        rejected(&["run", &path], &all);
        rejected(&["run", &path, "--json"], &[name]);
    }
}

#[test]
fn a_transient_below_rounding_is_refused_and_a_fast_one_runs() {
    rejected(&["transient", "--nd", "0", "--amplitude", "1e-16"], &["amplitude", ">= 1e-8"]);
    // Ω ≈ 9000: the collocation solve has no start-up transient to wait
    // for (the shooting run refused this, its cycles being ~Ω), and meets
    // the linear W; it warns that Ω is beyond where that was shown.
    let fast = default_with("fast.toml", "frequency = 2450.0 ", "frequency = 1e6 ");
    let v = json(&["transient", &fast, "--nd", "0", "--amplitude", "1e-5", "--json"]);
    assert!((v["runs"][0]["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-8, "{v}");
    assert!(v["warnings"].as_array().unwrap().iter().any(|w| w.as_str().unwrap().contains("Omega")), "{v}");
    // With honeycomb cells likewise (their gas in the same collocation).
    let text = std::fs::read_to_string("../../examples/honeycomb.toml").unwrap();
    let cells = case_with("fast-cells.toml", &text.replacen("frequency = 2450.0 ", "frequency = 1e6 ", 1));
    let v = json(&["transient", &cells, "--nd", "0", "--amplitude", "1e-5", "--json"]);
    assert!((v["runs"][0]["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-6, "{v}");
}

#[test]
fn reports_print_readable_numbers_at_extreme_inputs() {
    // Pressures of 1e250 Pa once printed a 250-digit density (fixed-point
    // formats); the same seal at T0 = 1e-300 K is now refused by its Omega.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let dense = case_with(
        "dense.toml",
        &text.replacen("p0 = 2.0e5 ", "p0 = 2e250 ", 1).replacen("pe = 1.0e5 ", "pe = 1e250 ", 1),
    );
    let o = run(&["run", &dense]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.lines().all(|l| l.len() < 200), "{out}");
    assert!(out.contains("cavity density rho_c") && !out.contains("NaN"), "{out}");
    let cold = default_with("cold.toml", "t0 = 300.0 ", "t0 = 1e-300 ");
    rejected(&["run", &cold], &["cold.toml", "frequency out of range", "Omega"]);
}

#[test]
fn a_neutral_transient_has_no_ratio_instead_of_nan() {
    let neutral = default_with("neutral.toml", "torsion_centre = 3.95e-3 ", "torsion_centre = 0.0 ");
    let v = json(&["transient", &neutral, "--nd", "0", "--json"]);
    assert!(v["runs"][0]["ratio"].is_null(), "{v}");
    assert_eq!(v["runs"][0]["verdict_linear"], "neutral");
    let o = run(&["transient", &neutral, "--nd", "0"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("(neutral)") && !text.contains("NaN"), "{text}");
}

#[test]
fn a_transient_outside_the_shown_omega_range_is_warned_about() {
    // Omega ~ 200 (22 kHz on the default seal): it runs, with a warning.
    let fast = default_with("omega200.toml", "frequency = 2450.0 ", "frequency = 22000.0 ");
    let o = run(&["transient", &fast, "--nd", "0", "--amplitude", "1e-5"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("warning: Omega") && err.contains("0.05..100"), "{err}");
    assert!(run(&["transient", "--nd", "0", "--amplitude", "1e-5"]).stderr.is_empty());
}

#[test]
fn the_p_v_loop_ticks_are_distinct_at_small_amplitude() {
    // Every x tick once read 0.00004: the loop spans 1e-6 of the volume.
    let svg = tmp("pv.svg");
    let o = run(&["transient", "--nd", "0", "--amplitude", "1e-5", "--svg", &svg.display().to_string()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    // plotters writes each tick label on a line of its own.
    let mut ticks: Vec<&str> = text.lines().map(str::trim).filter(|l| l.ends_with("e-5") && !l.contains('<')).collect();
    let n = ticks.len();
    ticks.sort_unstable();
    ticks.dedup();
    assert!(n >= 4 && ticks.len() == n, "x ticks {ticks:?} of {n}");
}

#[test]
fn critical_says_where_the_seal_is_unstable() {
    // Two roots with k fixed: unstable between them (the hint once did not say so).
    let v = json(&["critical", "--eh", "-1.2", "--h-prime", "2.5", "--k", "0.01", "--json"]);
    let roots: Vec<f64> = v["st_critical"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(roots.len(), 2);
    assert_eq!(v["unstable_st"], serde_json::json!([[roots[0], roots[1]]]));
    // Check the interval against `point` inside and outside it (Omega = k St).
    let w = |st: f64| {
        let p = json(&[
            "point",
            "--omega",
            &(0.01 * st).to_string(),
            "--st",
            &st.to_string(),
            "--eh",
            "-1.2",
            "--h-prime",
            "2.5",
            "--json",
        ]);
        p["w_tilde"].as_f64().unwrap()
    };
    let mid = (roots[0] * roots[1]).sqrt();
    assert!(w(mid) > 0.0 && w(0.5 * roots[0]) < 0.0 && w(2.0 * roots[1]) < 0.0);
    let text = String::from_utf8(run(&["critical", "--eh", "-1.2", "--h-prime", "2.5", "--k", "0.01"]).stdout).unwrap();
    assert!(text.contains("between the two roots"), "{text}");
    // e h' = 0 is neutral everywhere, not an "e h' < 0" hint.
    let z = json(&["critical", "--eh", "0", "--h-prime", "2.5", "--omega", "10", "--json"]);
    assert_eq!(z["st_critical"], serde_json::json!([]));
    let text = String::from_utf8(run(&["critical", "--eh", "0", "--h-prime", "2.5", "--omega", "10"]).stdout).unwrap();
    assert!(text.contains("neutral") && !text.contains("< 0"), "{text}");
}

#[test]
fn inputs_outside_the_model_assumptions_are_warned_about() {
    // Each once passed without a word: a 1 m gap in a 5 mm cavity, an
    // amplitude with epsilon ~ 0.3, a cavity far longer than high, and a
    // torsion centre that nearly zeroes the gap forcing.
    let cases = [
        ("wide-gap.toml", "gap_exit = 1.0e-4", "gap_exit = 6.0e-3", "larger than the cavity height"),
        ("big-amp.toml", "amplitude = 1.0e-3 ", "amplitude = 1.0e-2 ", "epsilon"),
        ("long.toml", "pitch = 7.9e-3 ", "pitch = 5.0e-2 ", "aspect ratio"),
    ];
    for (name, from, to, needle) in cases {
        let path = default_with(name, from, to);
        let v = json(&["run", &path, "--json"]);
        let w: Vec<&str> = v["warnings"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
        assert!(w.iter().any(|x| x.contains(needle)), "{name}: {w:?}");
    }
    // F_a = (r + L/2)/H1 − (r − L/2)/H2 = 0 at r = −(L/2)(H1 + H2)/(H2 − H1):
    // with H1 = 1.0e-4 and H2 = 1.2e-4, r = −5.5 L = −4.345e-2 m; 1 nm off it
    // |e h'| ~ 2e7.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let zero_fa = text
        .replacen("gap_exit = 1.0e-4", "gap_exit = 1.2e-4", 1)
        .replacen("torsion_centre = 3.95e-3 ", "torsion_centre = -4.3449999e-2 ", 1)
        .replacen("amplitude = 1.0e-3 ", "amplitude = 1.0e-6 ", 1);
    let v = json(&["run", &case_with("zero-fa.toml", &zero_fa), "--json"]);
    let w: Vec<&str> = v["warnings"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert!(w.iter().any(|x| x.contains("e h'")), "{w:?}");
}

#[test]
fn a_pressure_ratio_next_to_one_warns_that_the_steady_state_loses_digits() {
    // Four fins at pi_T = 1 + 1e-9/3: 8 N eps/ln(pi_min) with ln(pi_min) =
    // ln(pi_T)/4 = 8.3e-11 is 8.5e-5, far above the 1e-8 that warns; at
    // pi_T = 1 + 1e-5 (1.4e-9) and for every example nothing is said.
    let text = std::fs::read_to_string("../../examples/four-fin.toml").unwrap();
    let low_f = set_value(&text, "frequency", "100.0");
    let warned = |pe: &str| -> Vec<String> {
        let path = case_with(&format!("near-one-{pe}.toml"), &set_value(&low_f, "pe", pe));
        let v = json(&["run", &path, "--json"]);
        v["warnings"].as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_owned()).collect()
    };
    let w = warned("299999.9999");
    let hit: Vec<&String> = w.iter().filter(|x| x.contains("steady state is held only to about")).collect();
    assert_eq!(hit.len(), 1, "{w:?}");
    assert!(hit[0].contains("over 4 fins") && hit[0].contains("8.52"), "{}", hit[0]);
    assert!(!warned("299997.0").iter().any(|x| x.contains("steady state")));
    for example in ["paper-fig10", "four-fin", "stepped", "from-drawing", "engine/fan-shaft"] {
        let v = json(&["run", &format!("examples/{example}.toml"), "--json"]);
        let w = v["warnings"].as_array().unwrap();
        assert!(!w.iter().any(|x| x.as_str().unwrap().contains("steady state")), "{example}: {w:?}");
    }
}

#[test]
fn a_steady_state_that_overflows_names_the_quantity_not_nan() {
    // p0 = 1e300 Pa with r_gas = 1e-300 J/(kg K): each in range, but the
    // cavity density p_c/(R_g T0) overflows. Found by the fuzz test, which
    // once printed "Omega = NaN ... frequencies up to NaN Hz".
    for example in ["paper-fig10", "four-fin"] {
        let text = std::fs::read_to_string(format!("../../examples/{example}.toml")).unwrap();
        let text = set_value(&set_value(&text, "p0", "1e300"), "r_gas", "1e-300");
        let name = format!("overflow-{example}.toml");
        let path = case_with(&name, &text);
        rejected(&["run", &path], &[&name, "rho_c = inf kg/m^3", "overflow or underflow double precision", "r_gas"]);
    }
}

/// `text` with the first `key = …` line's value replaced by `value`.
fn set_value(text: &str, key: &str, value: &str) -> String {
    let mut done = false;
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            let t = l.trim_start();
            if !done && t.starts_with(key) && t[key.len()..].trim_start().starts_with('=') {
                done = true;
                format!("{key} = {value}")
            } else {
                l.to_owned()
            }
        })
        .collect();
    assert!(done, "no {key} line");
    lines.join("\n") + "\n"
}

fn example(name: &str) -> String {
    std::fs::read_to_string(format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn csv_refuses_what_it_cannot_carry_before_any_work() {
    rejected(&["run", "examples/sweep.toml", "--csv"], &["--csv", "[sweep]", "--json"]);
    let t = std::time::Instant::now();
    rejected(&["run", "examples/uncertainty.toml", "--samples", "100000", "--csv"], &["--csv", "--samples", "--json"]);
    assert!(t.elapsed().as_secs() < 5, "refused before the Monte Carlo");
}

#[test]
fn a_failed_sweep_point_prints_every_row_then_exits_2_naming_the_sweep_entry() {
    let text = example("sweep.toml").replacen(
        "p0 = [1.3e5, 1.6e5, 2.0e5, 2.5e5]",
        "p0 = [1.3e5, 1.6e5, 2.0e5, 2.5e5]\npe = [1.0e5, 1.0e5, 3.0e5, 1.0e5]",
        1,
    );
    let case = case_with("bad-sweep.toml", &text);
    let o = run(&["run", &case]);
    assert_eq!(o.status.code(), Some(2));
    let out = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    // Every point has its row: three with W, the third with its error.
    let rows: Vec<&str> = out.lines().skip_while(|l| !l.starts_with("operating line")).skip(2).take(4).collect();
    assert_eq!(rows.len(), 4, "{out}");
    assert!(rows[2].contains("error: point 3") && rows[2].contains("[sweep] pe[3] = 300000"), "{}", rows[2]);
    assert!(rows[3].trim_start().starts_with("13000.0") && rows[3].contains('e'), "{}", rows[3]);
    assert!(!out.contains("[operating] pe"), "the sweep's value is not blamed on [operating]");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("1 of 4 [sweep] points failed") && err.contains("[sweep] pe[3]"), "{err}");
    // JSON: the point carries its error, the exit code is the same.
    let o = run(&["run", &case, "--json"]);
    assert_eq!(o.status.code(), Some(2));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let e = doc["sweep"]["points"][2]["error"].as_str().unwrap();
    assert!(e.contains("[sweep] pe[3]"), "{e}");
    // A clearance factor that closes a gap names both fields.
    let text = example("sweep.toml").replacen(
        "clearance_factor = [1.2, 1.1, 1.0, 0.9]",
        "clearance_factor = [1.2, 1.1, -1.0, 0.9]",
        1,
    );
    rejected(&["run", &case_with("bad-cf.toml", &text)], &["[sweep] clearance_factor[3] = -1", "> 0"]);
    // A p0 that closes the pressure ratio at one point names [sweep] p0[2].
    let text =
        example("sweep.toml").replacen("p0 = [1.3e5, 1.6e5, 2.0e5, 2.5e5]", "p0 = [1.3e5, 0.5e5, 2.0e5, 2.5e5]", 1);
    let o = run(&["run", &case_with("bad-p0.toml", &text)]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("point 2") && err.contains("below [sweep] p0[2] = 50000 Pa"), "{err}");
}

#[test]
fn the_dimensional_map_keeps_runs_frequency_limit_and_writes_no_empty_cell() {
    for case in ["examples/paper-fig10.toml", "examples/four-fin.toml"] {
        let out = tmp("freq-limit.csv");
        let _ = std::fs::remove_file(&out);
        let args =
            ["map", "--case", case, "--r-range=-1:1", "--frequency-range", "1:1e300", "--out", out.to_str().unwrap()];
        rejected(&args, &["--frequency-range", "at most", "Hz", "Omega"]);
        assert!(!out.exists(), "refused before any work");
    }
    // The limit is the frequency at which run refuses: a map up to just
    // below it is written with a value in every cell but w_tilde (N fins).
    let msg = String::from_utf8_lossy(
        &run(&[
            "map",
            "--case",
            "examples/four-fin.toml",
            "--r-range=-1:1",
            "--frequency-range",
            "1:1e300",
            "--out",
            "x.csv",
        ])
        .stderr,
    )
    .into_owned();
    let limit: f64 = msg.split("at most ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    let out = tmp("freq-below.csv");
    let range = format!("100:{}", limit * 0.999);
    let text = map_csv(
        &out,
        &["--case", "examples/four-fin.toml", "--r-range=-1:1", "--frequency-range", &range, "--nd", "2", "--n", "4"],
    );
    for line in text.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 7, "{line}");
        for (i, c) in cells.iter().enumerate() {
            assert!(i == 4 || !c.is_empty(), "empty cell {i}: {line}");
        }
    }
    let toml = std::fs::read_to_string("../../examples/four-fin.toml").unwrap();
    let above = toml.replacen("frequency = ", &format!("frequency = {} #", limit * 1.001), 1);
    let above = case_with("above-limit.toml", &above);
    rejected(&["run", &above], &["frequency out of range"]);
}

#[test]
fn pairs_have_two_numbers_and_cavities_cannot_collapse() {
    let text = example("fe-modes.toml");
    let three = text.replacen("[[1.0e-3, 0.0], [8.0e-4", "[[1.0e-3, 0.0, 5.0], [8.0e-4", 1);
    rejected(&["run", &case_with("three.toml", &three)], &["gap_change", "entry 1 has 3 numbers", "[re, im]"]);
    let one = text.replacen("[[4.0e-6, 0.0], [3.0e-6", "[[4.0e-6], [3.0e-6", 1);
    rejected(&["run", &case_with("one.toml", &one)], &["area_change", "entry 1 has 1 numbers"]);
    // Cavity 1 is L s = 7.9e-3 x 5e-3 = 3.95e-5 m^2/m; a change of 4e-2 per
    // unit amplitude at amplitude 1e-3 removes 4e-5 of it.
    let collapse = text.replacen("[[4.0e-6, 0.0], [3.0e-6", "[[4.0e-2, 0.0], [3.0e-6", 1);
    rejected(&["run", &case_with("collapse.toml", &collapse)], &["ND 0", "cavity 1 collapses", "3.9500e-5"]);
    let fine = text.replacen("[[4.0e-6, 0.0], [3.0e-6", "[[3.9e-2, 0.0], [3.0e-6", 1);
    let o = run(&["run", &case_with("nearly.toml", &fine)]);
    assert!(o.status.success(), "a cavity that keeps 1 % of its area runs: {}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn critical_k_reports_every_root_however_far() {
    let o = run(&["critical", "--eh=-1.2", "--h-prime", "2.5", "--k", "0.0003"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("2.236070626, 1833.826361908"), "{text}");
    assert!(text.contains("unstable for 2.236071 < St < 1833.826362"), "{text}");
    let doc = json(&["critical", "--eh=-1.2", "--h-prime", "2.5", "--k", "0.0003", "--json"]);
    let roots: Vec<f64> = doc["st_critical"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(roots.len(), 2, "{doc}");
    assert!((roots[1] / 1_833.826_361_908 - 1.0).abs() < 1e-9);
}

#[test]
fn errors_name_the_users_own_field() {
    let four = example("four-fin.toml");
    let gaps = four.replacen("gaps = [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]", "gaps = [1.0e-4, 0.99e-8, 1.0e-4, 1.0e-4]", 1);
    assert_ne!(gaps, four);
    rejected(&["run", &case_with("ratio.toml", &gaps)], &["[geometry] gaps (largest/smallest)", "1e-4 to 1e4"]);
    // A bound printed in short form, never as 300 digits.
    let p0 = default_with("tiny-p0.toml", "p0 = 2.0e5 ", "p0 = 1e-300 ");
    let o = run(&["run", &p0]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("must be below p0 = 1e-300 Pa") && err.len() < 300, "{err}");
    // A Campbell frequency names its [sweep] line and point.
    let c0 = example("sweep.toml").replacen("{ nd = 2, frequency = [2200.0", "{ nd = 2, frequency = [0.0", 1);
    let o = run(&["run", &case_with("campbell0.toml", &c0)]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("[sweep] campbell ND 2 frequency[1] = 0") && !err.contains("[[modes]]"), "{err}");
    rejected(&["critical", "--eh", "1e300", "--h-prime", "2.5", "--omega", "10"], &["--eh = 1e300", "1e12"]);
    let r = default_with("tiny-radius.toml", "radius = 0.12 ", "radius = 1e-300 ");
    rejected(&["run", &r], &["ND 1", "St", "[geometry] radius = 1e-300"]);
    let csv = std::fs::read_to_string("../../examples/fe-modes.csv").unwrap();
    let big_nd: String = csv.lines().map(|l| l.replacen("8,2600", "100001,2600", 1) + "\n").collect();
    assert_ne!(big_nd, csv);
    let dir = tmp("nd-big");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("fe-modes.csv"), big_nd).unwrap();
    std::fs::write(dir.join("case.toml"), example("fe-modes-csv.toml")).unwrap();
    let case = dir.join("case.toml").display().to_string();
    let o = run(&["run", &case]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("fe-modes.csv: nd = 100001 is out of range") && !err.contains("nd nd"), "{err}");
}

#[test]
fn flow_solves_one_ulp_above_a_unit_pressure_ratio() {
    let doc = json(&["flow", "--pi-t", "1.000000000000001", "--area-ratio", "1e-4", "--json"]);
    let h = doc["h_prime"].as_f64().unwrap();
    // Incompressible limit: h′ = (1 + A²)²/(2 L A²), L = ln π_T.
    let (l, a2) = (1.000_000_000_000_001f64.ln(), 1e-8);
    let expect = (1.0 + a2) * (1.0 + a2) / (2.0 * l * a2);
    assert!((h / expect - 1.0).abs() < 1e-9, "h' {h} vs {expect}");
}

#[test]
fn transient_honours_the_model_reads_standard_input_and_reports_warnings() {
    let cv = default_with("cv-transient.toml", "barotropy = \"ho\"", "barotropy = \"cv\"");
    rejected(&["transient", &cv, "--nd", "2"], &["[model] barotropy = cv", "higher-order", "ho"]);
    let text = example("paper-fig10.toml");
    let mut child = bin()
        .args(["transient", "-", "--nd", "2", "--json"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::io::Write::write_all(child.stdin.as_mut().unwrap(), text.as_bytes()).unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["case"], "-");
    assert_eq!(doc["warnings"], serde_json::json!([]));
    // A case with a warning carries it in JSON too.
    let wide = default_with("wide-transient.toml", "height = 5.0e-3 ", "height = 5.0e-4 ");
    let doc = json(&["transient", &wide, "--nd", "2", "--json"]);
    let w = doc["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains("aspect ratio")), "{doc}");
}

#[test]
fn a_mode_with_no_forcing_has_no_critical_swirl_and_a_long_case_says_it_was_not_scanned() {
    // The torsion centre at the cavity midpoint: e h' = 0, W = 0 at every swirl.
    let mid = default_with("midpoint.toml", "torsion_centre = 3.95e-3 ", "torsion_centre = 0.0 ");
    let o = run(&["run", &mid]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lines: Vec<&str> = text.lines().filter(|l| l.contains("W = 0 at every swirl")).collect();
    assert_eq!(lines.len(), 20, "every ND but 0:\n{text}");
    let doc = json(&["run", &mid, "--json"]);
    for m in doc["modes"].as_array().unwrap() {
        assert_eq!(m["critical_swirl"], serde_json::json!([]), "{m}");
    }
    // 2001 modes of a two-fin seal: over the scan budget, said, not silent.
    let nds: Vec<String> = (1..=2001).map(|n| n.to_string()).collect();
    let long =
        default_with("many-modes.toml", "nodal_diameters = [", &format!("nodal_diameters = [{}] # ", nds.join(", ")));
    let o = run(&["run", &long]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let said: Vec<&str> = text.lines().filter(|l| l.contains("not scanned")).collect();
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(said[0].contains("1 cavities x 2001 modes"), "{}", said[0]);
}

#[test]
fn byte_order_marks_and_upper_case_extensions_are_read() {
    let text = example("paper-fig10.toml");
    let reference = json(&["run", "examples/paper-fig10.toml", "--json"]);
    let bom = case_with("bom.toml", &format!("\u{feff}{text}"));
    assert_eq!(json(&["run", &bom, "--json"])["modes"], reference["modes"]);
    // A JSON case with a BOM and an upper-case extension is JSON.
    let as_json = serde_json::to_string(&serde_json::json!({
        "operating": {"p0": 2.0e5, "t0": 300.0, "pe": 1.0e5},
        "geometry": {"radius": 0.12, "pitch": 7.9e-3, "height": 5.0e-3, "gap_inlet": 1.0e-4, "gap_exit": 1.0e-4},
        "mode": {"frequency": 2450.0, "torsion_centre": 3.95e-3, "nodal_diameters": [2], "amplitude": 1.0e-3},
    }))
    .unwrap();
    let upper = case_with("CASE.JSON", &format!("\u{feff}{as_json}"));
    let doc = json(&["run", &upper, "--json"]);
    let nd2 = reference["modes"].as_array().unwrap().iter().find(|m| m["nd"] == 2).unwrap();
    assert_eq!(doc["modes"][0]["work_per_cycle"], nd2["work_per_cycle"]);
    // A modes CSV with a BOM.
    let dir = tmp("bom-fe");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = std::fs::read_to_string("../../examples/fe-modes.csv").unwrap();
    std::fs::write(dir.join("fe-modes.csv"), format!("\u{feff}{csv}")).unwrap();
    std::fs::write(dir.join("case.toml"), example("fe-modes-csv.toml")).unwrap();
    let with_bom = json(&["run", &dir.join("case.toml").display().to_string(), "--json"]);
    assert_eq!(with_bom["modes"], json(&["run", "examples/fe-modes-csv.toml", "--json"])["modes"]);
}

#[test]
fn a_campbell_line_for_an_nd_the_case_lacks_is_refused() {
    let text = example("sweep.toml").replacen(
        "  { nd = 6, frequency",
        "  { nd = 9, frequency = [1.0, 2.0, 3.0, 4.0] },\n  { nd = 6, frequency",
        1,
    );
    rejected(&["run", &case_with("campbell-extra.toml", &text)], &["campbell entry 4 is ND 9", "nodal_diameters"]);
}

#[test]
fn an_underflowing_amplitude_is_refused_and_no_negative_zero_is_printed() {
    let tiny = default_with("tiny-amp.toml", "amplitude = 1.0e-3", "amplitude = 1e-300");
    rejected(&["run", &tiny], &["amplitude = 1e-300", ">= 1e-100"]);
    // The torsion centre at the midpoint: W = 0, and its margin reads 0, not -0.
    let mid = default_with("mid-zero.toml", "torsion_centre = 3.95e-3 ", "torsion_centre = 0.0 ");
    let o = run(&["run", &mid]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(!text.contains("-0.00000e0") && !text.contains(" -0.000 "), "{text}");
    let o = run(&["run", &mid, "--json"]);
    assert!(!String::from_utf8_lossy(&o.stdout).contains("-0.0"));
}

#[test]
fn each_mode_of_a_list_is_checked_as_if_alone() {
    // The checks of a mode that shares the frequency, the shape and the
    // amplitude of the one before are that mode's own: ten modes at
    // epsilon ~ 0.3 all warn, the two after them at a tenth of the
    // amplitude do not, and a mode after them that closes a fin or leaves
    // the frequency range is refused by name.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let (head, rest) = text.split_once("[mode]").unwrap();
    let (_, model) = rest.split_once("[model]").unwrap();
    let entry = |nd: &str, f: &str, amp: &str| {
        format!("[[modes]]\nnd = {nd}\nfrequency = {f}\ntorsion_centre = 3.95e-3\namplitude = {amp}\n\n")
    };
    let listed = |extra: &str| {
        format!(
            "{head}{}{}{extra}[model]{model}",
            entry("[0, 1, 2, 3, 4, 5, 6, 7, 8, 9]", "2450.0", "1.0e-2"),
            entry("[10, 11]", "2450.0", "1.0e-3")
        )
    };
    let v = json(&["run", &case_with("list-eps.toml", &listed("")), "--json"]);
    let w: Vec<&str> = v["warnings"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    let eps: Vec<&&str> = w.iter().filter(|x| x.contains("epsilon")).collect();
    assert_eq!(eps.len(), 1, "{w:?}");
    assert!(eps[0].contains("ND 0 at 2450 Hz") && eps[0].contains("and 4 more"), "{}", eps[0]);
    let closes = case_with("list-closes.toml", &listed(&entry("12", "2450.0", "2.0e-2")));
    rejected(&["run", &closes, "--csv"], &["ND 12 at 2450 Hz", "fin 1 closes within the amplitude"]);
    let fast = case_with("list-fast.toml", &listed(&entry("12", "1.0e16", "1.0e-3")));
    rejected(&["run", &fast, "--csv"], &["ND 12 at 1e16 Hz", "frequency out of range"]);
}
