//! End-to-end tests of cavity swirl (docs/theory.md §9), modes as the FE
//! model gives them (§10), the three-valued verdict and standard input.

use approx::assert_relative_eq;
use serde_json::Value;
use std::io::Write as _;
use std::process::Stdio;

mod common;

use common::*;

/// The default seal with R_g = 287.0, as in the theory manual's §9 and §10 references.
const SEAL: &str = include_str!("cases/paper_seal_r287.toml");

#[test]
fn a_swirl_section_reproduces_the_doppler_shifted_reference() {
    // docs/theory.md §9: ND 6, r = L/2, 2450 Hz; W per unit Δθ² = +34.37979 J at
    // U = +100 m/s and −118.7932 J at U = −100 m/s (ND −6 at +100 m/s).
    let text = format!(
        "{SEAL}[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\nnodal_diameters = [6, -6]\namplitude = 1e-5\n[swirl]\ncavity = 100.0\n"
    );
    let v = json(&["run", &case_with("swirl.toml", &text), "--json"]);
    let w = works(&v);
    assert_relative_eq!(w[0] / 1e-10, 34.37979, max_relative = 2e-7);
    assert_relative_eq!(w[1] / 1e-10, -118.7932, max_relative = 2e-7);
    assert_eq!(v["steady"]["cavity_swirl"], serde_json::json!([100.0]));
    assert_relative_eq!(v["modes"][0]["doppler"][0].as_f64().unwrap(), 0.6752, max_relative = 1e-4);
    let crit: Vec<f64> =
        v["modes"][0]["critical_swirl"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(crit.iter().any(|u| (u - 307.876).abs() < 1e-3), "{crit:?}");
    assert!(crit.windows(2).all(|p| p[0] < p[1]) && crit.iter().all(|u| u.abs() <= 2.0 * 347.2));
    // The same as per-cavity values.
    let per = text.replace("cavity = 100.0", "cavities = [100.0]");
    assert_eq!(works(&json(&["run", &case_with("swirl2.toml", &per), "--json"])), w);
}

#[test]
fn an_estimated_swirl_reports_both_frames() {
    let v = json(&["run", "examples/swirl-estimate.toml", "--json"]);
    let st: Vec<f64> =
        v["steady"]["cavity_swirl_stationary"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (got, want) in st.iter().zip([59.1769, 62.4385, 64.5010, 65.7925]) {
        assert!((got - want).abs() < 1e-4, "{got} vs {want}");
    }
    assert_eq!(v["steady"]["cavity_swirl"], v["steady"]["cavity_swirl_stationary"], "the stator vibrates");
    // With the rotor vibrating the relative swirl is U − Ω_rot R.
    let text = std::fs::read_to_string("../../examples/swirl-estimate.toml")
        .unwrap()
        .replace("vibrating = \"stator\"", "vibrating = \"rotor\"");
    let r = json(&["run", &case_with("rotor.toml", &text), "--json"]);
    let rel = r["steady"]["cavity_swirl"][0].as_f64().unwrap();
    assert_relative_eq!(rel, 59.1769 - 1200.0 * 0.15, max_relative = 1e-5);
}

#[test]
fn general_shapes_reproduce_the_reference_and_the_csv_equals_the_toml() {
    // docs/theory.md §10 two-fin reference: ND 0 → −0.31322453, ND 3 → −0.46317092 J per Δq².
    let text = format!(
        "{SEAL}[[modes]]\nnd = [0, 3]\nfrequency = 2450.0\ngap_change = [[1.0e-3, 0.0], [5.0e-4, 2.0e-4]]\narea_change = [[3.0e-6, -1.0e-6]]\namplitude = 1e-3\nmodal_mass = 0.05\n"
    );
    let v = json(&["run", &case_with("shape.toml", &text), "--json"]);
    let w = works(&v);
    assert_relative_eq!(w[0] / 1e-6, -0.31322453, max_relative = 2e-7);
    assert_relative_eq!(w[1] / 1e-6, -0.46317092, max_relative = 2e-7);
    assert_eq!(v["modes"][1]["frequency"], 2450.0);
    assert_eq!(v["modes"][1]["cavity_work"].as_array().unwrap().len(), 1);
    // ζ = −W/(2π m ω² Δq²).
    let omega = 2.0 * std::f64::consts::PI * 2450.0;
    assert_relative_eq!(
        v["modes"][0]["damping_ratio"].as_f64().unwrap(),
        -w[0] / (2.0 * std::f64::consts::PI * 0.05 * omega * omega * 1e-6),
        max_relative = 1e-12
    );
    // The CSV twin gives the same modes and the same work (ND 8's rigid
    // rotation written as its shape goes through the general path).
    let toml = json(&["run", "examples/fe-modes.toml", "--json"]);
    let csv = json(&["run", "examples/fe-modes-csv.toml", "--json"]);
    let (a, b) = (works(&toml), works(&csv));
    assert_eq!(a.len(), 4);
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(toml["modes"][i]["nd"], csv["modes"][i]["nd"]);
        assert_relative_eq!(*x, *y, max_relative = 1e-12);
    }
}

#[test]
fn a_torsion_centre_at_the_cavity_midpoint_is_neutral() {
    let text = format!("{SEAL}[mode]\nfrequency = 2450.0\ntorsion_centre = 0.0\nnodal_diameters = [0, 5]\n");
    let v = json(&["run", &case_with("neutral.toml", &text), "--json"]);
    for m in v["modes"].as_array().unwrap() {
        assert_eq!(m["verdict"], "neutral", "{m}");
        assert_eq!(m["stable"], true);
    }
    let o = run(&["run", &case_with("neutral.toml", &text)]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("neutral") && !text.contains("UNSTABLE"), "{text}");
}

#[test]
fn run_reads_a_case_from_standard_input() {
    let mut child = bin().args(["run", "-", "--json"]).stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().unwrap();
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    child.stdin.take().unwrap().write_all(text.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let file = json(&["run", "examples/paper-fig10.toml", "--json"]);
    assert_eq!(v["modes"], file["modes"]);
    assert_eq!(v["case"], "-");
}

#[test]
fn point_takes_a_signed_st_and_a_swirl_mach_number() {
    // Ω = 10, ẽh′ = −0.75, h′ = 2.5 at the given St, with extra flags.
    let point = |st: &str, extra: &[&str]| {
        let mut args = vec!["point", "--omega", "10", "--st", st, "--eh", "-0.75", "--h-prime", "2.5", "--json"];
        args.extend_from_slice(extra);
        json(&args)
    };
    assert_eq!(point("-1.5", &[])["p_hat_c"], point("1.5", &[])["p_hat_c"]);
    // M_s = St freezes the wave: no work; analytic and linear agree with swirl.
    assert_eq!(point("1.5", &["--swirl-mach", "1.5"])["w_tilde"], 0.0);
    let an = point("1.5", &["--swirl-mach", "-0.4"]);
    let li = point("1.5", &["--swirl-mach", "-0.4", "--solver", "linear"]);
    assert_relative_eq!(an["p_hat_c"].as_f64().unwrap(), li["p_hat_c"].as_f64().unwrap(), max_relative = 1e-12);
    assert_relative_eq!(an["doppler"].as_f64().unwrap(), 1.0 + 0.4 / 1.5, max_relative = 1e-15);
}

#[test]
fn bad_swirl_and_mode_sections_name_the_field() {
    let modes = "[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\nnodal_diameters = [3]\n";
    let cases = [
        (
            "both.toml",
            format!("{SEAL}{modes}[swirl]\ncavity = 10.0\nrotor_speed = 100.0\n"),
            vec!["[swirl]", "not several"],
        ),
        ("len.toml", format!("{SEAL}{modes}[swirl]\ncavities = [1.0, 2.0]\n"), vec!["cavities", "1 cavities"]),
        ("fast.toml", format!("{SEAL}{modes}[swirl]\ncavity = 1e5\n"), vec!["cavity", "10 a_c"]),
        (
            "visc-given.toml",
            format!("{SEAL}{modes}[swirl]\ncavity = 1.0\nviscosity = 1.8e-5\n"),
            vec!["[swirl] viscosity is for an estimated swirl", "leave it out"],
        ),
        (
            "fins.toml",
            format!(
                "{SEAL}{modes}[swirl]\nrotor_speed = 100.0\ninlet_ratio = 0.5\nfins_on = \"casing\"\nvibrating = \"rotor\"\n"
            ),
            vec!["[swirl] fins_on", "unknown variant `casing`, expected one of `rotor`, `stator`, `interlocking`"],
        ),
        (
            "vib.toml",
            format!(
                "{SEAL}{modes}[swirl]\nrotor_speed = 100.0\ninlet_ratio = 0.5\nfins_on = \"rotor\"\nvibrating = \"casing\"\n"
            ),
            vec!["[swirl] vibrating", "unknown variant `casing`, expected `rotor` or `stator`"],
        ),
        (
            "visc.toml",
            format!(
                "{SEAL}{modes}[swirl]\nrotor_speed = 100.0\ninlet_ratio = 0.5\nfins_on = \"rotor\"\nvibrating = \"rotor\"\nviscosity = -1.0\n"
            ),
            vec!["viscosity"],
        ),
        (
            "twice.toml",
            format!(
                "{SEAL}[[modes]]\nnd = 1\nfrequency = 100.0\ntorsion_centre = 0.0\ngap_change = [[1e-3, 0.0], [1e-3, 0.0]]\narea_change = [[1e-6, 0.0]]\n"
            ),
            vec!["entry 1", "not both"],
        ),
        (
            "fins3.toml",
            format!(
                "{SEAL}[[modes]]\nnd = 1\nfrequency = 100.0\ngap_change = [[1e-3, 0.0]]\narea_change = [[1e-6, 0.0]]\n"
            ),
            vec!["gap_change", "2 fins"],
        ),
        (
            "zero.toml",
            format!(
                "{SEAL}[[modes]]\nnd = 1\nfrequency = 100.0\ngap_change = [[0.0, 0.0], [0.0, 0.0]]\narea_change = [[0.0, 0.0]]\n"
            ),
            vec!["gap_change", "not all zero"],
        ),
        (
            "dup.toml",
            format!("{SEAL}[[modes]]\nnd = [1, 1]\nfrequency = 100.0\ntorsion_centre = 0.0\n"),
            vec!["duplicate", "ND 1"],
        ),
        (
            "rub.toml",
            format!(
                "{SEAL}[[modes]]\nnd = 2\nfrequency = 100.0\ngap_change = [[1.0, 0.0], [0.0, 0.0]]\narea_change = [[0.0, 0.0]]\namplitude = 1e-3\n"
            ),
            vec!["fin 1", "ND 2", "closes"],
        ),
        ("none.toml", SEAL.to_owned(), vec!["[mode], [[modes]] or [fe]"]),
        ("fe.toml", format!("{SEAL}[fe]\nmodes_csv = \"missing.csv\"\n"), vec!["modes_csv", "missing.csv"]),
    ];
    for (name, text, needles) in cases {
        let path = case_with(name, &text);
        let mut all = vec![name];
        all.extend(needles);
        rejected(&["run", &path], &all);
    }
}

#[test]
fn a_swirl_map_over_nd_matches_run_and_dimensional_flags_need_a_case() {
    let out = tmp("swirl-map.csv");
    let out_s = out.display().to_string();
    let text = map_csv(
        &out,
        &["--case", "examples/paper-fig10.toml", "--swirl-range=-300:300", "--nd-range=-8:8", "--n", "5"],
    );
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(rows[0], "swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict");
    assert_eq!(rows.len(), 1 + 5 * 17);
    // Row U = +150 m/s, ND 6 against `run` with the same uniform swirl.
    let case = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap() + "\n[swirl]\ncavity = 150.0\n";
    let v = json(&["run", &case_with("sw150.toml", &case), "--json"]);
    let w_run = v["modes"][6]["work_per_cycle"].as_f64().unwrap();
    let row = rows.iter().find(|r| r.starts_with("150.0,2450.0,6,")).expect("row U = 150, ND 6");
    let w_map: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
    assert_relative_eq!(w_map, w_run, max_relative = 1e-14);
    let mut args = words("map --omega 10 --h-prime 2.5 --eh-range=-2:1 --st-range 0.1:10 --r-range=0:1 --out");
    args.push(&out_s);
    rejected(&args, &["--r-range", "--case"]);
    rejected(
        &["map", "--case", "examples/paper-fig10.toml", "--swirl-range=-1e5:0", "--nd-range", "0:3", "--out", &out_s],
        &["--swirl-range", "a_c"],
    );
}

fn warnings(v: &Value) -> Vec<String> {
    v["warnings"].as_array().unwrap().iter().map(|w| w.as_str().unwrap().to_owned()).collect()
}

#[test]
fn swirl_outside_the_low_mach_model_is_warned_about() {
    let four = std::fs::read_to_string("../../examples/four-fin.toml").unwrap();
    // 120 m/s > 0.3 a_c (104 m/s); a step of 40 m/s ~ 0.115 a_c between cavities 1 and 2.
    let text = format!("{four}\n[swirl]\ncavities = [60.0, 100.0, 120.0]\n");
    let o = run(&["run", &case_with("fast-swirl.toml", &text), "--json"]);
    assert!(o.status.success());
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let w = warnings(&v);
    assert!(w.iter().any(|w| w.contains("cavity 3") && w.contains("0.3 a_c")), "{w:?}");
    assert!(w.iter().any(|w| w.contains("cavities 1 and 2") && w.contains("swirl step")), "{w:?}");
    assert!(!w.iter().any(|w| w.contains("cavities 2 and 3")), "a 20 m/s step is 0.058 a_c: {w:?}");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(stderr.lines().filter(|l| l.starts_with("warning: ")).count(), w.len());
    // The default case stays inside every assumption.
    assert!(warnings(&json(&["run", "--json"])).is_empty());
}

#[test]
fn negative_nodal_diameters_are_values_not_flags() {
    let out = tmp("nd-neg.csv");
    let text =
        map_csv(&out, &["--case", "examples/paper-fig10.toml", "--r-range", "0:1", "--nd-range", "-3:3", "--n", "2"]);
    assert!(text.lines().nth(1).unwrap().starts_with("0.0,2450.0,-3,"), "{text}");
}

#[test]
fn transient_uses_the_case_swirl() {
    // ND 6 at U = +100 m/s: the nonlinear W matches the Doppler-shifted linear W.
    let text = format!(
        "{SEAL}[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\nnodal_diameters = [6]\namplitude = 1e-5\n[swirl]\ncavity = 100.0\n"
    );
    let v = json(&["transient", &case_with("tr-swirl.toml", &text), "--nd", "6", "--json"]);
    let row = &v["runs"][0];
    let ratio = row["ratio"].as_f64().unwrap();
    assert!((ratio - 1.0).abs() < 1e-4, "{v}");
    assert_relative_eq!(row["work_per_cycle_linear"].as_f64().unwrap() / 1e-10, 34.37979, max_relative = 2e-7);
}

#[test]
fn run_draws_every_mode_against_its_nd_with_the_frequency() {
    let svg = tmp("modes.svg");
    let o = run(&["run", "examples/fe-modes.toml", "--svg", &svg.display().to_string(), "--svg-quantity", "damping"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("frequency (Hz)") && text.contains("damping ratio"));
    // Four modes: a triangle (unstable) or an open circle (stable) each,
    // plus the legend's two samples and the ring round the least stable
    // mode.
    assert_eq!(text.matches("<circle").count() + text.matches("<polygon").count(), 4 + 2 + 1, "{text}");
    assert!(text.contains("least stable: ND"), "{text}");
    // ζ needs a modal mass on every mode: refused, and no file is left behind.
    let none = tmp("none.svg");
    rejected(
        &["run", "--svg", &none.display().to_string(), "--svg-quantity", "damping"],
        &["--svg-quantity", "modal_inertia"],
    );
    assert!(!none.exists());
}

#[test]
fn a_swirl_map_of_fe_modes_takes_each_nd_from_its_own_entry() {
    let out = tmp("fe-map.csv");
    let out_s = out.display().to_string();
    let text =
        map_csv(&out, &["--case", "examples/fe-modes.toml", "--swirl-range=0:60", "--nd-range=-4:8", "--n", "2"]);
    // fe-modes.toml swirls at 60 m/s: its `run` rows are the map's U = 60 rows.
    let v = json(&["run", "examples/fe-modes.toml", "--json"]);
    for m in v["modes"].as_array().unwrap() {
        let (nd, f) = (m["nd"].as_i64().unwrap(), m["frequency"].as_f64().unwrap());
        let prefix = format!("60.0,{f:?},{nd},");
        let row = text.lines().find(|l| l.starts_with(&prefix)).unwrap_or_else(|| panic!("{prefix} in {text}"));
        let w: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
        assert_relative_eq!(w, m["work_per_cycle"].as_f64().unwrap(), max_relative = 1e-14);
    }
    rejected(
        &["map", "--case", "examples/fe-modes.toml", "--r-range=0:1", "--nd-range", "0:3", "--out", &out_s],
        &["--r-range", "general mode shapes", "--swirl-range"],
    );
}

#[test]
fn the_template_runs_every_readme_command_and_its_commented_sections_parse() {
    let doc = json(&["run", "examples/template.toml", "--json"]);
    assert_eq!(doc["modes"].as_array().unwrap().len(), 11);
    // As given it is the paper's Fig. 10 seal: the same W as the default case.
    let default = json(&["run", "--json"]);
    assert_eq!(doc["modes"][6]["work_per_cycle"], default["modes"][6]["work_per_cycle"]);
    let out = tmp("template-dim.csv");
    assert_eq!(
        map_csv(&out, &["--case", "examples/template.toml", "--r-range=-5:5", "--nd-range", "0:20", "--n", "5"])
            .lines()
            .count(),
        1 + 5 * 21
    );
    // Every commented section, uncommented, is a valid case.
    let text = std::fs::read_to_string("../../examples/template.toml").unwrap();
    let on: String = text
        .lines()
        .map(|l| {
            let bare = l.trim_start_matches("# ");
            let section = ["[swirl]", "cavity =", "[sweep]", "speed =", "p0 = [", "[uncertainty]", "p0 = {"];
            if l.starts_with("# ") && section.iter().any(|s| bare.starts_with(s)) { bare } else { l }
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let all = case_with("template-on.toml", &on);
    let doc = json(&["run", &all, "--json", "--samples", "20"]);
    assert!(doc["sweep"]["points"].as_array().unwrap().len() == 3 && doc["uncertainty"].is_object(), "{doc}");
    assert_eq!(doc["steady"]["cavity_swirl"][0], 60.0);
}

#[test]
fn the_dimensional_map_cells_are_the_runs_of_their_points() {
    // --r-range x --nd-range: the cell (r/L, ND) is run with that torsion
    // centre at that ND; --frequency-range: run at that frequency.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let out = tmp("dim-cells.csv");
    let csv =
        map_csv(&out, &["--case", "examples/paper-fig10.toml", "--r-range=-1:2", "--nd-range", "0:4", "--n", "4"]);
    for line in csv.lines().skip(1).step_by(3) {
        let c: Vec<&str> = line.split(',').collect();
        let (r, nd, w): (f64, i32, f64) = (c[0].parse().unwrap(), c[2].parse().unwrap(), c[3].parse().unwrap());
        let case =
            text.replacen("torsion_centre = 3.95e-3 ", &format!("torsion_centre = {:e} ", r * 7.9e-3), 1).replacen(
                text.lines().find(|l| l.starts_with("nodal_diameters")).unwrap(),
                &format!("nodal_diameters = [{nd}]"),
                1,
            );
        let doc = json(&["run", &case_with("dim-cell.toml", &case), "--json"]);
        let want = doc["modes"][0]["work_per_cycle"].as_f64().unwrap();
        assert!((w - want).abs() <= 1e-12 * want.abs(), "r/L {r} ND {nd}: {w} vs {want}");
        assert_eq!(c[6], doc["modes"][0]["verdict"].as_str().unwrap());
    }
    let csv = map_csv(
        &out,
        &[
            "--case",
            "examples/paper-fig10.toml",
            "--r-range=0.5:1",
            "--frequency-range",
            "100:5000",
            "--nd",
            "3",
            "--n",
            "3",
        ],
    );
    for line in csv.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let (r, f, w): (f64, f64, f64) = (c[0].parse().unwrap(), c[1].parse().unwrap(), c[3].parse().unwrap());
        let case = text
            .replacen("torsion_centre = 3.95e-3 ", &format!("torsion_centre = {:e} ", r * 7.9e-3), 1)
            .replacen("frequency = 2450.0 ", &format!("frequency = {f:e} "), 1)
            .replacen(text.lines().find(|l| l.starts_with("nodal_diameters")).unwrap(), "nodal_diameters = [3]", 1);
        let doc = json(&["run", &case_with("freq-cell.toml", &case), "--json"]);
        let want = doc["modes"][0]["work_per_cycle"].as_f64().unwrap();
        assert!((w - want).abs() <= 1e-12 * want.abs(), "r/L {r} f {f}: {w} vs {want}");
    }
}

#[test]
fn run_csv_carries_the_json_numbers() {
    for case in ["examples/paper-fig10.toml", "examples/four-fin.toml", "examples/fe-modes.toml"] {
        let doc = json(&["run", case, "--json"]);
        let o = run(&["run", case, "--csv"]);
        assert!(o.status.success());
        let csv = String::from_utf8(o.stdout).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
        for (line, m) in csv.lines().skip(1).zip(doc["modes"].as_array().unwrap()) {
            let c: Vec<&str> = line.split(',').collect();
            assert_eq!(c[col("nd")], m["nd"].to_string());
            assert_eq!(c[col("verdict")], m["verdict"].as_str().unwrap());
            for (csv_key, json_key) in [
                ("work_per_cycle_j", "work_per_cycle"),
                ("frequency_hz", "frequency"),
                ("damping_ratio", "damping_ratio"),
                ("w_tilde", "w_tilde"),
            ] {
                let cell = c[col(csv_key)];
                match m[json_key].as_f64() {
                    // serde_json's default parser may be 1 ulp off (no
                    // float_roundtrip feature); Rust's parse of the CSV is exact.
                    Some(v) => {
                        let x = cell.parse::<f64>().unwrap();
                        assert!(
                            (x - v).abs() <= 4.0 * f64::EPSILON * v.abs(),
                            "{case} ND {}: {csv_key} {x} vs {v}",
                            m["nd"]
                        );
                    }
                    None => assert!(cell.is_empty(), "{case}: {csv_key} '{cell}' but JSON has none"),
                }
            }
        }
    }
}

#[test]
fn model_options_from_a_case_file_are_the_non_dimensional_point_with_those_options() {
    // The dimensional case (Seal: steady state, groups, its own assembly)
    // against the non-dimensional point at the case's own groups.
    let text = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    for (model, flags, point_flags) in [
        ("ho", "exit_temperature = true\nthroughflow_momentum = false", vec!["--exit-temperature"]),
        ("ho", "exit_temperature = false\nthroughflow_momentum = true", vec!["--throughflow-momentum"]),
        ("cv", "exit_temperature = false\nthroughflow_momentum = false", vec!["--model", "cv"]),
        ("isothermal", "exit_temperature = false\nthroughflow_momentum = false", vec!["--model", "isothermal"]),
    ] {
        let case = text.replacen("barotropy = \"ho\"", &format!("barotropy = \"{model}\""), 1).replacen(
            "exit_temperature = false\nthroughflow_momentum = false",
            flags,
            1,
        );
        let doc = json(&["run", &case_with("model-options.toml", &case), "--json"]);
        assert_eq!(doc["model"]["barotropy"], model);
        for m in doc["modes"].as_array().unwrap().iter().filter(|m| [1, 6, 15].contains(&m["nd"].as_i64().unwrap())) {
            let g = |k: &str| m[k].as_f64().unwrap().to_string();
            let h = doc["steady"]["h_prime"].as_f64().unwrap().to_string();
            let (omega, st, eh) = (g("omega"), g("st"), g("eh"));
            let mut args = vec![
                "point",
                "--omega",
                &omega,
                "--st",
                &st,
                "--eh",
                &eh,
                "--h-prime",
                &h,
                "--solver",
                "linear",
                "--json",
            ];
            args.extend(point_flags.iter().copied());
            let p = json(&args);
            let (a, b) = (m["w_tilde"].as_f64().unwrap(), p["w_tilde"].as_f64().unwrap());
            assert!((a - b).abs() <= 1e-10 * b.abs(), "{model} {flags:?} ND {}: case {a} vs point {b}", m["nd"]);
        }
    }
}

#[test]
fn n_fins_with_unequal_heights_gaps_and_choked_fins_match_an_independent_solve() {
    // crates/seal-flow/tests/reference/generate.py: the theory manual's §8
    // rows assembled and solved densely in plain Python, its own N-fin
    // steady state (a choked exit; a choked middle fin that chokes the
    // next), W at amplitude 1e-3 rad, 2450 Hz, HO; without the options,
    // then with the exit temperature, the through-flow exchange and both
    // (§7, §8: written there from the fin flows, not from the cavity table),
    // and both under the CV and isothermal barotropies.
    let runs = [
        ("ho", false, false),
        ("ho", true, false),
        ("ho", false, true),
        ("ho", true, true),
        ("cv", true, true),
        ("isothermal", true, true),
    ];
    for (heights, gaps, p0, nd, r, want) in [
        (
            "5e-3, 4e-3, 6e-3",
            "1e-4, 0.8e-4, 1.2e-4, 0.9e-4",
            3e5,
            0,
            3.95e-3,
            [
                -0.000177371525653674,
                -0.0001769500012511492,
                -0.000177371525653674,
                -0.0001769500012511492,
                -0.00017606607292023257,
                -0.00011905086511114705,
            ],
        ),
        (
            "5e-3, 4e-3, 6e-3",
            "1e-4, 0.8e-4, 1.2e-4, 0.9e-4",
            3e5,
            3,
            -8e-3,
            [
                0.00043801017356481114,
                0.00043979554456096066,
                0.0004351703798475324,
                0.0004369567042062648,
                0.0004405263641468312,
                0.0002830518930578784,
            ],
        ),
        (
            "5e-3, 3e-3",
            "1e-4, 0.4e-4, 1e-4",
            6e5,
            5,
            2e-3,
            [
                -8.115125772019144e-05,
                -5.339660872545301e-05,
                -0.00017146065893327864,
                -0.00015528867445520106,
                -0.0001154721860409488,
                -5.020849867456875e-05,
            ],
        ),
    ] {
        for ((b, t, x), want) in runs.into_iter().zip(want) {
            let text = format!(
                "[gas]\ngamma = 1.4\nr_gas = 287.05\n[operating]\np0 = {p0}\nt0 = 300.0\npe = 1e5\n[geometry]\nradius = 0.12\n\
                 pitch = 7.9e-3\nheights = [{heights}]\ngaps = [{gaps}]\n[mode]\nfrequency = 2450.0\ntorsion_centre = {r}\n\
                 nodal_diameters = [{nd}]\namplitude = 1e-3\n[model]\nbarotropy = \"{b}\"\nexit_temperature = {t}\nthroughflow_momentum = {x}\n"
            );
            let doc = json(&["run", &case_with("n-fin-ref.toml", &text), "--json"]);
            let w = doc["modes"][0]["work_per_cycle"].as_f64().unwrap();
            assert!(
                (w / want - 1.0).abs() < 1e-12,
                "heights [{heights}], gaps [{gaps}], ND {nd}, {b} with options ({t}, {x}): {w} vs {want}"
            );
        }
    }
}
