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
        ("type.toml", "radius = 0.12 ", "radius = \"big\" ", vec!["[geometry] radius", "expected f64"]),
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
fn a_transient_that_cannot_settle_is_refused_at_once() {
    rejected(&["transient", "--nd", "0", "--amplitude", "1e-16"], &["amplitude", ">= 1e-8"]);
    let fast = default_with("fast.toml", "frequency = 2450.0 ", "frequency = 1e6 ");
    let t = std::time::Instant::now();
    rejected(&["transient", &fast, "--nd", "0"], &["Omega", "cycles", "linear model"]);
    assert!(t.elapsed().as_secs() < 5, "refused before running");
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

fn nd_map(out: &str, extra: &[&str]) -> std::process::Output {
    let mut args =
        vec!["map", "--omega", "10", "--h-prime", "2.5", "--eh-range=-2:1", "--st-range", "0.1:10", "--out", out];
    args.extend_from_slice(extra);
    run(&args)
}

fn leftovers(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.contains(".partial-"))
        .collect()
}

#[test]
fn outputs_are_checked_before_any_work_and_never_left_partial() {
    let dir = tmp("outputs");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("m.csv");
    let csv_s = csv.display().to_string();
    // A bad --svg folder once failed only after the CSV was written.
    let o = nd_map(&csv_s, &["--svg", "/nonexistent-folder/m.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--svg"));
    assert!(!csv.exists(), "no CSV before the outputs are known to be writable");
    // --out and --svg the same file: refused, not overwritten.
    let o = nd_map(&csv_s, &["--svg", &csv_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("same file"));
    // A map above the size limit is refused unless --force, before writing.
    let o = nd_map(&csv_s, &["--n", "100000"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--force") && err.contains("GB"), "{err}");
    assert!(!csv.exists());
    // Grid ends near the overflow limit are refused instead of written as ±1.8e308.
    let o = run(&[
        "map",
        "--omega",
        "10",
        "--h-prime",
        "2.5",
        "--eh-range=-1e308:1e308",
        "--st-range",
        "0.1:10",
        "--n",
        "5",
        "--out",
        &csv_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--eh-range"));
    assert!(leftovers(csv.parent().unwrap()).is_empty());
}

#[test]
fn ctrl_c_leaves_no_partial_map() {
    let dir = tmp("ctrl-c");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("big.csv");
    let child = bin()
        .args([
            "map",
            "--omega",
            "10",
            "--h-prime",
            "2.5",
            "--eh-range=-2:1",
            "--st-range",
            "0.1:10",
            "--n",
            "30000",
            "--force",
            "--out",
        ])
        .arg(&csv)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(600));
    let killed = std::process::Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(!csv.exists(), "the target was never written");
    assert!(leftovers(csv.parent().unwrap()).is_empty(), "the temporary file was removed");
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
fn a_steady_state_that_overflows_names_the_quantity_not_nan() {
    // p0 = 1e300 Pa with r_gas = 1e-300 J/(kg K): each in range, but the
    // cavity density p_c/(R_g T0) overflows. Found by the fuzz test, which
    // once printed "Omega = NaN ... frequencies up to NaN Hz".
    for example in ["paper-fig10", "four-fin"] {
        let text = std::fs::read_to_string(format!("../../examples/{example}.toml")).unwrap();
        let text = set_value(&set_value(&text, "p0", "1e300"), "r_gas", "1e-300");
        let name = format!("overflow-{example}.toml");
        let path = case_with(&name, &text);
        rejected(&["run", &path], &[&name, "rho_c = inf kg/m^3", "overflow double precision", "r_gas"]);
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
