//! End-to-end tests: spawn the seal-flutter program and check its output,
//! exit codes and one-line errors.
//! (Longer than 400 lines on purpose: one short test per command and flag,
//! the README's examples among them, in the order of the README.)

use approx::assert_relative_eq;

mod common;

use common::*;

#[test]
fn flow_json_reproduces_the_reference_h_prime() {
    let v = json(&["flow", "--pi-t", "2", "--json"]);
    assert_relative_eq!(v["h_prime"].as_f64().unwrap(), 2.87191, max_relative = 5e-6);
    assert_relative_eq!(v["pi_s"].as_f64().unwrap(), 1.230366, max_relative = 5e-6);
    assert_eq!(v["inlet_choked"], false);
    assert_eq!(v["exit_choked"], false);
    let choked = json(&["flow", "--pi-t", "3", "--json"]);
    assert_eq!(choked["exit_choked"], true);
    assert_relative_eq!(choked["h_prime"].as_f64().unwrap(), 2.55295, max_relative = 5e-6);
}

#[test]
fn flow_rejects_bad_input_cleanly() {
    rejected(&["flow", "--pi-t", "1"], &["--pi-t", "> 1"]);
    rejected(&["flow", "--pi-t", "nan"], &["--pi-t", "> 1"]);
    rejected(&["flow", "--pi-t", "inf"], &["--pi-t"]);
    rejected(&["flow", "--pi-t", "2", "--gamma", "1"], &["--gamma", "from 1 + 1e-6 to 10"]);
    // One policy for γ in every command: values that once gave silently wrong
    // h′ (γ = 1 + 1e-15, 1 + 4e-16) or were accepted far outside any gas.
    for g in ["1.000000000000001", "1.0000000000000004", "1.0000001", "1e7", "1e300"] {
        rejected(&["flow", "--pi-t", "2", "--gamma", g], &["--gamma", "from 1 + 1e-6 to 10"]);
        rejected(
            &["point", "--omega", "1", "--st", "2", "--eh", "0.1", "--h-prime", "2.5", "--gamma", g],
            &["--gamma", "from 1 + 1e-6 to 10"],
        );
    }
    rejected(&["flow", "--pi-t", "2", "--area-ratio", "0"], &["--area-ratio", "from 1e-4 to 1e4"]);
    // Area ratios whose steady state once failed with "the function is not finite".
    for ar in ["1e-300", "1e10", "1e-5"] {
        rejected(&["flow", "--pi-t", "2", "--area-ratio", ar], &["--area-ratio", "from 1e-4 to 1e4"]);
    }
    rejected(&["flow", "--pi-t", "abc"], &["--pi-t"]);
    rejected(&["flow"], &["--pi-t"]);
}

#[test]
fn point_json_keys_and_solvers_agree() {
    let base = ["point", "--omega", "0.1", "--st", "1", "--eh", "-0.2", "--h-prime", "2.5", "--json"];
    let ho = json(&base);
    assert_relative_eq!(ho["p_hat_c"].as_f64().unwrap(), -0.00764, max_relative = 1e-3);
    assert_eq!(ho["stable"], false);
    assert_relative_eq!(ho["w_tilde"].as_f64().unwrap(), 0.00764, max_relative = 1e-3);
    let mut pubs = base.to_vec();
    pubs.extend(["--model", "published"]);
    let printed = json(&pubs);
    assert!(printed["p_hat_s"].is_null());
    assert_relative_eq!(printed["p_hat_c"].as_f64().unwrap(), 0.00798, max_relative = 1e-3);
    let mut lin = base.to_vec();
    lin.extend(["--solver", "linear"]);
    let linear = json(&lin);
    assert_relative_eq!(linear["p_hat_c"].as_f64().unwrap(), ho["p_hat_c"].as_f64().unwrap(), max_relative = 1e-12);
    assert_relative_eq!(linear["p_hat_s"].as_f64().unwrap(), ho["p_hat_s"].as_f64().unwrap(), max_relative = 1e-12);
    // The linear solve reports how far it can be trusted; the analytic does not.
    let kappa = linear["condition_number"].as_f64().unwrap();
    assert!((1.0..1e3).contains(&kappa), "κ {kappa}");
    let bound = linear["p_hat_error_bound"].as_f64().unwrap();
    assert!(bound > 0.0 && bound < 1e-12, "bound {bound}");
    assert!(ho["condition_number"].is_null() && ho["p_hat_error_bound"].is_null());
    // ND = 0 with St = inf.
    let zero = json(&["point", "--omega", "1", "--st", "inf", "--eh", "0.3", "--h-prime", "2.5", "--json"]);
    assert!(zero["st"].is_null());
    assert_eq!(zero["stable"], true);
    // The options with the linear solver change the answer.
    let mut opt = lin.clone();
    opt.push("--exit-temperature");
    let with_t = json(&opt);
    assert!((with_t["p_hat_c"].as_f64().unwrap() - linear["p_hat_c"].as_f64().unwrap()).abs() > 1e-6);
}

#[test]
fn point_rejects_bad_input_cleanly() {
    fn p<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        let mut v = vec!["point"];
        v.extend_from_slice(extra);
        v
    }
    rejected(&p(&["--omega", "0", "--st", "1", "--eh", "0.1", "--h-prime", "2.5"]), &["--omega", "> 0"]);
    rejected(&p(&["--omega", "1", "--st", "0", "--eh", "0.1", "--h-prime", "2.5"]), &["--st"]);
    // At the acoustic resonance with a huge Ω the 3×3 system keeps too few
    // digits: the linear solver refuses instead of printing a wrong verdict.
    rejected(
        &p(&["--omega", "1e200", "--st", "1", "--eh", "0.1", "--h-prime", "2.5", "--solver", "linear"]),
        &["--omega = 1e200", "ill-conditioned", "analytic"],
    );
    // A tiny value is echoed in exponent form, not as hundreds of digits.
    rejected(&p(&["--omega", "1", "--st", "1e-300", "--eh", "0.1", "--h-prime", "2.5"]), &["--st = 1e-300 is"]);
    rejected(&p(&["--omega", "1", "--st", "1", "--eh", "nan", "--h-prime", "2.5"]), &["--eh", "finite"]);
    rejected(&p(&["--omega", "1", "--st", "1", "--eh", "0.1", "--h-prime", "0.5"]), &["--h-prime", ">= 1"]);
    rejected(
        &p(&["--omega", "1", "--st", "1", "--eh", "0.1", "--h-prime", "2.5", "--model", "nonsense"]),
        &["--model"],
    );
    rejected(
        &p(&["--omega", "1", "--st", "1", "--eh", "0.1", "--h-prime", "2.5", "--exit-temperature"]),
        &["--exit-temperature", "linear"],
    );
    rejected(
        &p(&[
            "--omega",
            "1",
            "--st",
            "1",
            "--eh",
            "0.1",
            "--h-prime",
            "2.5",
            "--solver",
            "linear",
            "--model",
            "published",
        ]),
        &["published"],
    );
}

#[test]
fn critical_returns_every_root() {
    let v = json(&["critical", "--eh", "-1.2", "--h-prime", "2.5", "--k", "0.01", "--json"]);
    let roots = v["st_critical"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    let fig9 = json(&["critical", "--eh", "-0.75", "--h-prime", "2.5", "--omega", "10", "--json"]);
    assert_relative_eq!(fig9["st_critical"][0].as_f64().unwrap(), 2.449, max_relative = 2e-4);
    let none = json(&["critical", "--eh", "-0.9", "--h-prime", "2.5", "--omega", "10", "--json"]);
    assert_eq!(none["st_critical"].as_array().unwrap().len(), 0);
    let zero = json(&["critical", "--zero-nd", "--omega", "1e8", "--h-prime", "2.5", "--json"]);
    assert_relative_eq!(zero["eh_critical"].as_f64().unwrap(), -0.897, max_relative = 5e-4);
    rejected(&["critical", "--eh", "0.1", "--h-prime", "2.5"], &["--omega", "--k"]);
    rejected(&["critical", "--eh", "0.1", "--h-prime", "2.5", "--k", "-1"], &["--k", "> 0"]);
}

#[test]
fn default_run_reports_every_nodal_diameter() {
    let o = run(&[]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    // The decision first: the verdict, the unstable modes and the least
    // stable mode by W per rad² (the paper seal's ND 6: +104.03 J/rad²).
    // (Lines wrap at 100 columns, continued with an indent.)
    let joined = text.replace("\n    ", " ").replace("\n  ", " ");
    let first = joined.lines().find(|l| l.starts_with("decision: ")).unwrap();
    assert!(first.starts_with("decision: UNSTABLE: 15 of 21 modes unstable; least stable ND 6"), "{first}");
    assert!(first.contains("W/a^2 = +1.04029e2 J/rad^2"), "{first}");
    assert!(text.lines().all(|l| l.chars().count() <= 100), "{text}");
    assert!(text.find("decision: ").unwrap() < text.find("steady state").unwrap(), "{text}");
    let h = text.lines().find(|l| l.contains("h' = 1 + g(pi_s) + g(pi_c)")).unwrap();
    assert!(h.ends_with(" 2.87191 -"), "h' in the report: {h}");
    assert!(!text.contains("NaN"));
    let v = json(&["run", "--json"]);
    let s = &v["steady"];
    for key in ["pi_s", "pi_c", "h_prime", "p_c", "m_dot", "m_dot_per_length", "inlet_choked", "exit_choked"] {
        assert!(!s[key].is_null(), "steady.{key}");
    }
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 21);
    for key in ["nd", "omega", "k", "eh", "p_hat_c", "w_tilde", "work_per_cycle", "stable"] {
        assert!(!modes[3][key].is_null(), "modes[3].{key}");
    }
    assert!(modes[0]["st"].is_null(), "ND 0 has St = inf");
    assert!(modes[0]["damping_ratio"].is_null(), "no modal inertia in the default case");
    assert_relative_eq!(modes[0]["omega"].as_f64().unwrap(), 22.0, max_relative = 0.01);
    assert_relative_eq!(modes[3]["eh"].as_f64().unwrap(), 0.040, max_relative = 0.01);
    // The example file is the embedded default.
    let file = json(&["run", "examples/paper-fig10.toml", "--json"]);
    assert_eq!(file["modes"], v["modes"]);
    let csv = String::from_utf8(run(&["run", "--csv"]).stdout).unwrap();
    assert!(
        csv.starts_with(
            "nd,st,omega,k,eh,p_hat_c,w_tilde,work_per_cycle_j,stable,damping_ratio,frequency_hz,verdict,log_decrement,net_damping_ratio,net_verdict\n"
        )
    );
    assert_eq!(csv.lines().count(), 22);
}

const GOOD: &str = include_str!("cases/good.toml");

#[test]
fn a_toml_case_and_its_json_twin_agree() {
    let t = case_with("good.toml", GOOD);
    let v = json(&["run", &t, "--json"]);
    assert_eq!(v["model"]["barotropy"], "cv");
    assert_eq!(v["modes"].as_array().unwrap().len(), 3);
    assert!(v["modes"][1]["damping_ratio"].is_f64());
    let as_value: toml::Value = toml::from_str(GOOD).unwrap();
    let j = case_with("good.json", &serde_json::to_string(&as_value).unwrap());
    let w = json(&["run", &j, "--json"]);
    assert_eq!(v["modes"], w["modes"]);
}

#[test]
fn bad_case_files_name_the_file_and_field() {
    let cases = [
        ("malformed.toml", GOOD.replace("p0 = 3.0e5", "p0 = = 3"), vec!["malformed.toml"]),
        ("unknown.toml", GOOD.replace("pitch = 8e-3", "pitch = 8e-3\nwidth = 1"), vec!["unknown.toml", "width"]),
        ("missing.toml", GOOD.replace("pe = 1.2e5", ""), vec!["missing.toml", "pe"]),
        ("nan.toml", GOOD.replace("p0 = 3.0e5", "p0 = nan"), vec!["nan.toml", "[operating] p0"]),
        (
            "gap.toml",
            GOOD.replace("gap_exit = 1.0e-4", "gap_exit = 0.0"),
            vec!["gap.toml", "[geometry] gap_exit", "> 0"],
        ),
        ("pe.toml", GOOD.replace("pe = 1.2e5", "pe = 3.0e5"), vec!["pe.toml", "[operating] pe", "below p0"]),
        (
            "freq.toml",
            GOOD.replace("frequency = 1500.0", "frequency = -1.0"),
            vec!["freq.toml", "[mode] frequency", "> 0"],
        ),
        (
            "gamma.toml",
            GOOD.replace("gamma = 1.4", "gamma = 1.0"),
            vec!["gamma.toml", "[gas] gamma", "from 1 + 1e-6 to 10"],
        ),
        ("nd.toml", GOOD.replace("[0, 3, 8]", "[0, 100001]"), vec!["nd.toml", "nodal_diameters", "|nd| <= 100000"]),
        ("model.toml", GOOD.replace("\"cv\"", "\"magic\""), vec!["model.toml", "magic"]),
    ];
    for (name, text, needles) in &cases {
        let path = case_with(name, text);
        rejected(&["run", &path], needles);
    }
    rejected(&["run", "/nonexistent/case.toml"], &["/nonexistent/case.toml"]);
}

/// `map` over the NumPy baseline's axes at Ω = 10, h′ = 2.5, with `extra`.
fn nd_map<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["map", "--omega", "10", "--h-prime", "2.5", "--eh-range", "-2:1", "--st-range", "0.1:10"];
    v.extend_from_slice(extra);
    v
}

#[test]
fn nondimensional_map_streams_the_exact_grid() {
    let out = tmp("map.csv");
    let svg = tmp("map.svg");
    let o = run(&nd_map(&["--n", "7", "--out", out.to_str().unwrap(), "--svg", svg.to_str().unwrap()]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("eh,st,w_tilde,verdict"));
    let (rows, verdicts): (Vec<Vec<f64>>, Vec<&str>) = lines
        .map(|l| {
            let (nums, verdict) = l.rsplit_once(',').unwrap();
            (nums.split(',').map(|x| x.parse().unwrap()).collect(), verdict)
        })
        .unzip();
    assert_eq!(rows.len(), 49);
    // The verdict column is the sign of W̃ (ẽh′ = 0 has W̃ = 0: neutral).
    for (r, v) in rows.iter().zip(&verdicts) {
        let expect = if r[2] > 0.0 {
            "unstable"
        } else if r[2] < 0.0 {
            "stable"
        } else {
            "neutral"
        };
        assert_eq!(*v, expect, "{r:?}");
    }
    assert_eq!(verdicts.iter().filter(|v| **v == "neutral").count(), 7, "the e h' = 0 row");
    assert!(verdicts.contains(&"unstable") && verdicts.contains(&"stable"));
    // ẽh′-major, exact end points.
    assert_eq!((rows[0][0], rows[0][1]), (-2.0, 0.1));
    assert_eq!((rows[6][0], rows[6][1]), (-2.0, 10.0));
    assert_eq!((rows[48][0], rows[48][1]), (1.0, 10.0));
    for r in &rows {
        let expect = seal_analytic::w_tilde(r[0], seal_analytic::p_hat_c_exact(10.0, 1.0 / r[1], r[0], 2.5, 1.4));
        assert!((r[2] - expect).abs() <= 1e-14 * expect.abs().max(1e-300), "{r:?} vs {expect}");
    }
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.starts_with("<svg") && svg_text.contains("critical St"));
    let mut bad = nd_map(&["--out", "x.csv"]);
    bad[6] = "1:-2";
    rejected(&bad, &["--eh-range"]);
    let mut bad = nd_map(&["--out", "x.csv"]);
    bad[8] = "0:10";
    rejected(&bad, &["--st-range", "within 1e-6..1e6"]);
    rejected(&nd_map(&["--n", "1", "--out", "x.csv"]), &["--n"]);
    rejected(
        &["map", "--h-prime", "2.5", "--eh-range", "-2:1", "--st-range", "0.1:10", "--out", "x.csv"],
        &["--omega", "--k"],
    );
}

#[test]
fn dimensional_map_over_a_case() {
    let out = tmp("dim.csv");
    let t = case_with("dim.toml", GOOD);
    let text = map_csv(&out, &["--case", &t, "--r-range", "-5:5", "--nd-range", "0:4", "--n", "5"]);
    assert!(text.starts_with("r_over_l,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n"));
    assert_eq!(text.lines().count(), 1 + 5 * 5);
    let text =
        map_csv(&out, &["--case", &t, "--r-range", "-5:5", "--frequency-range", "100:5000", "--nd", "3", "--n", "4"]);
    assert_eq!(text.lines().count(), 1 + 16);
    assert!(text.lines().skip(1).all(|l| l.split(',').nth(2) == Some("3")), "{text}");
    // Several NDs and no --nd: the frequency axis once quietly took the first.
    rejected(
        &["map", "--case", &t, "--r-range", "-5:5", "--frequency-range", "100:5000", "--out", "x.csv"],
        &["--frequency-range", "--nd"],
    );
    // Non-dimensional flags with a case once left the map unchanged.
    rejected(
        &[
            "map",
            "--case",
            &t,
            "--model",
            "cv",
            "--gamma",
            "1.1",
            "--r-range",
            "0:1",
            "--nd-range",
            "0:3",
            "--out",
            "x.csv",
        ],
        &["--case", "--model"],
    );
    rejected(&["map", "--case", &t, "--nd-range", "0:4", "--out", "x.csv"], &["--r-range"]);
}

#[test]
fn a_four_fin_case_reports_cavities() {
    let v = json(&["run", "examples/four-fin.toml", "--json"]);
    let s = &v["steady"];
    assert_eq!(s["fins"], 4);
    let p: Vec<f64> = s["cavity_pressures"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_relative_eq!(p[0], 268910.1, max_relative = 4e-7);
    assert_relative_eq!(p[2], 188071.5, max_relative = 4e-7);
    assert_eq!(s["choked_fins"].as_array().unwrap().len(), 0);
    for key in ["pi_s", "pi_c", "m_dot", "m_dot_per_length", "inlet_choked", "exit_choked"] {
        assert!(!s[key].is_null(), "steady.{key}");
    }
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6);
    for m in modes {
        let cw: f64 = m["cavity_work"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).sum();
        assert_relative_eq!(cw, m["work_per_cycle"].as_f64().unwrap(), max_relative = 1e-12);
        assert_eq!(m["cavity_work"].as_array().unwrap().len(), 3);
    }
    let text = String::from_utf8(run(&["run", "examples/four-fin.toml"]).stdout).unwrap();
    assert!(text.contains("work per cavity"), "{text}");
    // A two-fin case written with `gaps` is the paper's two-fin model.
    let two = GOOD.replace("gap_inlet = 1.2e-4\ngap_exit = 1.0e-4", "gaps = [1.2e-4, 1.0e-4]");
    assert_ne!(two, GOOD);
    let a = json(&["run", &case_with("two-gaps.toml", &two), "--json"]);
    let b = json(&["run", &case_with("two-named.toml", GOOD), "--json"]);
    assert_eq!(a["modes"], b["modes"]);
}

#[test]
fn bad_multi_fin_geometry_is_named() {
    let base = GOOD.replace("gap_inlet = 1.2e-4\ngap_exit = 1.0e-4", "gaps = [1.2e-4, 1.0e-4, 1.0e-4]");
    rejected(
        &["run", &case_with("one.toml", &GOOD.replace("gap_inlet = 1.2e-4\ngap_exit = 1.0e-4", "gaps = [1e-4]"))],
        &["gaps", "2 fins"],
    );
    rejected(
        &["run", &case_with("both.toml", &base.replace("gaps =", "gap_inlet = 1e-4\ngaps ="))],
        &["gaps", "not both"],
    );
    rejected(
        &["run", &case_with("neg.toml", &base.replace("[1.2e-4, 1.0e-4, 1.0e-4]", "[1.2e-4, -1.0e-4, 1.0e-4]"))],
        &["[geometry] gaps", "> 0"],
    );
    rejected(
        &["run", &case_with("hts.toml", &base.replace("height = 5e-3", "heights = [5e-3]"))],
        &["heights", "cavities"],
    );
}

#[test]
fn transient_converges_to_the_linear_work() {
    let svg = tmp("pv.svg");
    let v = json(&["transient", "--nd", "0", "--amplitudes", "1e-4,1e-5", "--json", "--svg", svg.to_str().unwrap()]);
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for r in runs {
        for key in ["amplitude", "work_per_cycle", "work_per_cycle_linear", "ratio", "cycles"] {
            assert!(!r[key].is_null(), "{key}");
        }
    }
    assert!((runs[1]["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-4);
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    rejected(&["transient", "--nd", "-100001"], &["--nd", "|nd| <= 100000"]);
    rejected(&["transient", "--nd", "2", "--amplitude", "0"], &["--amplitude", "> 0"]);
    // Every amplitude is checked before the first run, under its own flag.
    rejected(&["transient", "--nd", "2", "--amplitudes", "1e-5,-1"], &["--amplitudes", "> 0"]);
    // A high ND is a travelling wave on 33 points like any other (the
    // two-fin time-domain run refused it: its acoustic CFL limit took
    // minutes); one whose Newton cannot converge is refused, with no ratio.
    let v = json(&["transient", "--nd", "1000", "--amplitude", "1e-6", "--json"]);
    assert_eq!(v["runs"][0]["method"], "collocation");
    assert!((v["runs"][0]["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-7, "{v}");
    rejected(&["transient", "--nd", "100000"], &["ND 100000", "periodic state was not found"]);
    // N fins at ND != 0 (once refused): the travelling wave.
    let v = json(&["transient", "examples/four-fin.toml", "--nd", "2", "--amplitude", "1e-6", "--json"]);
    assert_eq!((v["runs"][0]["method"].as_str(), v["runs"][0]["cycles"].as_u64()), (Some("collocation"), Some(0)));
    assert!((v["runs"][0]["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-7, "{v}");
    // The chained N-fin cavities at ND 0 run through the CLI (once refused).
    let v = json(&["transient", "examples/four-fin.toml", "--nd", "0", "--amplitude", "1e-5", "--json"]);
    let r = v["runs"][0]["ratio"].as_f64().unwrap();
    assert!((r - 1.0).abs() < 2e-6, "{v}");
    // A gap that closes is reported as rubbing, not NaN.
    rejected(&["transient", "--nd", "0", "--amplitude", "0.05"], &["rubs"]);
}
