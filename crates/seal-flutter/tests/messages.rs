//! Malformed input is refused, and every refusal names the user's field or
//! argument, the value as given, the limit and what to do (issue "Hardening,
//! round three", classes 5 to 7). Each case here once ran silently, dropped
//! a value, or spoke of a name the user never wrote.

mod common;

use common::*;

fn example(name: &str) -> String {
    std::fs::read_to_string(format!("../../examples/{name}")).unwrap()
}

/// `examples/<base>` with `from` replaced by `to` (which must be there).
fn variant(name: &str, base: &str, from: &str, to: &str) -> String {
    let text = example(base);
    assert!(text.contains(from), "{base}: {from}");
    case_with(name, &text.replacen(from, to, 1))
}

/// The six-fin seal with the land inside of the nonlinear issue.
const SIX: &str = "[gas]\ngamma = 1.4\nr_gas = 287.05\n[operating]\np0 = 290000.0\nt0 = 350.0\npe = 110000.0\n[geometry]\ntip_radii = [0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162]\nland = \"inside\"\npitch = 0.006\nheight = 0.0044\ngaps = [0.00012, 0.00011, 0.0001, 0.0001, 0.00011, 9e-05]\n[[modes]]\nnd = [0, -3, 5]\nfrequency = 2210.0\nmotion = { axial = 0.37, radial = 0.0, rotation = 1.0, centre = [-0.0031, 0.1133] }\namplitude = 1e-06\n";

fn six(name: &str, from: &str, to: &str) -> String {
    assert!(SIX.contains(from), "{from}");
    case_with(name, &SIX.replacen(from, to, 1))
}

#[test]
fn a_three_number_centre_is_refused_not_cut_to_two() {
    let p = six("c3.toml", "centre = [-0.0031, 0.1133]", "centre = [-0.0031, 0.1133, 99.0]");
    rejected(&["run", &p], &["[[modes]] entry 1 motion centre", "has 3 numbers", "[z_c, r_c]"]);
    let p = six("c1.toml", "centre = [-0.0031, 0.1133]", "centre = [-0.0031]");
    rejected(&["run", &p], &["[[modes]] entry 1 motion centre", "has 1 numbers"]);
}

#[test]
fn tip_radii_that_leave_no_labyrinth_are_refused() {
    // 0.9 m steps on 4.4 mm cavities.
    let p = six(
        "steps.toml",
        "tip_radii = [0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162]",
        "tip_radii = [0.1, 1.0, 0.1, 1.0, 0.1, 1.0]",
    );
    rejected(
        &["run", &p],
        &["[geometry] tip_radii", "fin 2 steps by 0.9 m", "below half the mean tip radius, 0.275 m"],
    );
    // A land inside the tips at a radius below zero: tips of 50 µm under gaps of 100 µm.
    let p = six(
        "tiny.toml",
        "tip_radii = [0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162]",
        "tip_radii = [5e-5, 5e-5, 5e-5, 5e-5, 5e-5, 5e-5]",
    );
    rejected(
        &["run", &p],
        &["[geometry] tip_radii", "fin 1's tip radius 5e-5 m is not above its gap 0.00012 m", "inside"],
    );
    // 40 mm steps on 5 mm cavities: below half the mean radius, so run,
    // but warned about per cavity.
    let p = variant(
        "tall.toml",
        "stepped.toml",
        "tip_radii = [0.120, 0.122, 0.124, 0.126]",
        "tip_radii = [0.1, 0.14, 0.1, 0.14]",
    );
    let w = warnings_with(&json(&["run", &p, "--json"]), "more than the cavity height");
    assert_eq!(w.len(), 3, "{w:?}");
    assert!(w[0].starts_with("cavity 1: the tip radius steps by 0.04 m, more than the cavity height 0.005 m"), "{w:?}");
    // Radii near the largest double once blamed "radius = inf".
    let p = variant(
        "huge.toml",
        "stepped.toml",
        "tip_radii = [0.120, 0.122, 0.124, 0.126]",
        "tip_radii = [1.7e308, 1.7e308, 1.7e308, 1.7e308]",
    );
    let o = run(&["run", &p]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(!err.contains("radius = inf") && err.contains("tip radii"), "{err}");
}

#[test]
fn a_negative_centre_radius_is_refused_and_a_sampled_one_is_a_rejected_sample() {
    let p = variant("neg-rc.toml", "stepped.toml", "torsion_centre_radius = 0.10 ", "torsion_centre_radius = -0.10 ");
    rejected(&["run", &p], &["[mode] torsion_centre_radius = -0.1 is out of range", "absolute radius >= 0"]);
    let p = six("neg-centre.toml", "centre = [-0.0031, 0.1133]", "centre = [-0.0031, -0.1133]");
    rejected(&["run", &p], &["[[modes]] entry 1 motion centre = [-0.0031, -0.1133]", "r_c = -0.1133 is out of range"]);
    // Sampled from normal(0.1, 0.5): a draw below 0 leaves the model,
    // counted under the field, and the rest are evaluated.
    let text = format!(
        "{}\n[uncertainty]\ntorsion_centre_radius = {{ dist = \"normal\", mean = 0.1, sd = 0.5 }}\n",
        example("stepped.toml")
    );
    let p = case_with("sampled-rc.toml", &text);
    let v = json(&["run", &p, "--samples", "200", "--json"]);
    let u = &v["uncertainty"];
    let by = u["samples_rejected_by"].as_object().unwrap();
    let n = by.get("[mode] torsion_centre_radius").and_then(|n| n.as_u64()).unwrap_or(0);
    // P(r_c < 0) = Φ(−0.2) = 0.42: about 84 of 200.
    assert!((60..=110).contains(&n), "{by:?}");
    assert_eq!(u["samples_rejected"].as_u64().unwrap(), by.values().map(|n| n.as_u64().unwrap()).sum::<u64>());
}

#[test]
fn a_normal_within_the_stated_angle_of_radial_is_radial() {
    // cos 90° as CAD exports it: 6.123e-17. Once taken as a riser, which
    // asked for a torsion centre radius and left the closed form.
    let base = example("four-fin.toml");
    let cad = base.replacen(
        "[geometry]\n",
        "[geometry]\nland_normals = [[6.123e-17, 1.0], [6.123e-17, 1.0], [-6.123e-17, 1.0], [1e-7, 1.0]]\n",
        1,
    );
    let plain = json(&["run", &case_with("radial.toml", &base), "--json"]);
    let snapped = json(&["run", &case_with("cad.toml", &cad), "--json"]);
    assert_eq!(works(&plain), works(&snapped), "bit for bit the cylindrical lands");
    // 1e-5 rad off radial is a real tilt: taken as given (a rotation there
    // asks for its centre's radius).
    let tilted = base.replacen(
        "[geometry]\n",
        "[geometry]\nland_normals = [[0.0, 1.0], [1e-5, 1.0], [0.0, 1.0], [0.0, 1.0]]\n",
        1,
    );
    rejected(&["run", &case_with("tilted.toml", &tilted)], &["torsion_centre_radius is missing"]);
}

#[test]
fn json_and_toml_errors_name_the_field_path() {
    let fig10 = example("paper-fig10.toml");
    let mut v: toml::Table = toml::from_str(&fig10).unwrap();
    v["geometry"].as_table_mut().unwrap().insert("radius".into(), toml::Value::String("x".into()));
    let json_text = serde_json::to_string(&v).unwrap();
    rejected(
        &["run", &case_with("bad.json", &json_text)],
        &["bad.json:1: [geometry] radius: invalid type: string \"x\", expected a number"],
    );
    let good: toml::Table = toml::from_str(&fig10).unwrap();
    let trailing = format!("{} x", serde_json::to_string(&good).unwrap());
    rejected(
        &["run", &case_with("trail.json", &trailing)],
        &["trail.json:1:", "trailing characters after the case's closing brace"],
    );
    let nd = fig10.replacen("nodal_diameters = [0, 1,", "nodal_diameters = [0, \"1\",", 1);
    rejected(&["run", &case_with("nd.toml", &nd)], &["[mode] nodal_diameters entry 2", "expected an integer"]);
    // A [[modes]] entry is named by its number.
    let p = six("modes-type.toml", "frequency = 2210.0", "frequency = \"fast\"");
    rejected(&["run", &p], &["[[modes]] entry 1 frequency", "expected a number"]);
    // cd as a string and land as a number: told in the user's words.
    let p = variant("cd-str.toml", "from-drawing.toml", "model = \"laby3\"", "model = \"constant\"\ncd = \"0.7\"");
    rejected(&["run", &p], &["[discharge] cd", "expected a number, or a list of numbers with one per fin"]);
    let p = variant("land-num.toml", "stepped.toml", "land = \"outside\"", "land = 1");
    rejected(&["run", &p], &["[geometry] land", "expected \"outside\"", "\"inside\""]);
}

#[test]
fn refusals_speak_of_what_the_user_wrote() {
    // Two gaps 2e4 apart once read "[geometry] gap_exit/gap_inlet = 4.9999999999999996e-5".
    let p = variant(
        "ratio.toml",
        "paper-fig10.toml",
        "gap_inlet = 1.0e-4   # effective gap C_d*H of the inlet fin, m (H/s = 0.02)\ngap_exit = 1.0e-4",
        "gaps = [1e-4, 0.5e-8]\n#",
    );
    rejected(&["run", &p], &["[geometry] gaps: fin 2's gap is 5e-5 times fin 1's", "within a factor 10^4"]);
    // Two C_d for four fins once said "cd = 2 is out of range".
    let p = variant("cd2.toml", "from-drawing.toml", "model = \"laby3\"", "model = \"constant\"\ncd = [0.7, 0.7]");
    rejected(&["run", &p], &["[discharge] cd has 2 values but the seal has 4 fins"]);
    // A normal of three numbers is no "[re, im] pair".
    let p = variant(
        "n3.toml",
        "stepped.toml",
        "land = \"outside\"",
        "land = \"outside\"\nland_normals = [[0, 1, 7], [0, 1], [0, 1], [0, 1]]",
    );
    rejected(&["run", &p], &["[geometry] land_normals", "entry 1 has 3 numbers", "[n_z, n_r]"]);
    // A report into a folder where no file can be made.
    rejected(
        &["run", "--report", "/proc/version"],
        &["--report = '/proc/version'", "no file can be written in its folder '/proc'"],
    );
    // A literal that overflows is no infinity.
    rejected(
        &["point", "--omega", "10", "--st", "1e400", "--eh", "0.5", "--h-prime", "2.5"],
        &["--st", "1e400 overflows double precision"],
    );
    assert!(run(&["point", "--omega", "10", "--st", "inf", "--eh", "0.5", "--h-prime", "2.5"]).status.success());
    // A rubbing transient of a radial motion speaks of no radians.
    let p = six(
        "rub.toml",
        "motion = { axial = 0.37, radial = 0.0, rotation = 1.0, centre = [-0.0031, 0.1133] }",
        "motion = { radial = 1.0 }",
    );
    let o = run(&["run", &p, "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn derived_numbers_in_messages_have_five_digits() {
    // The effective gap of a drawing and its swing once printed 17 digits.
    let p = case_with(
        "swing.toml",
        "[operating]\np0 = 3e5\nt0 = 300.0\npe = 1e5\n[geometry]\nradius = 0.12\npitch = 3.175e-3\nheight = 3.175e-3\nclearances = [3e-5, 3e-5, 3e-5, 3e-5]\ntip_width = 1.5e-4\n[mode]\nfrequency = 2450.0\ntorsion_centre = -9.525e-3\nnodal_diameters = [0]\namplitude = 1e-2\n",
    );
    let o = run(&["run", &p]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("closes within the amplitude"), "{err}");
    // The case's path (a temporary folder with random hex digits) is not a
    // derived number.
    let longest = err
        .replace(p.as_str(), "CASE")
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(|t| t.chars().filter(char::is_ascii_digit).count())
        .max()
        .unwrap();
    assert!(longest <= 6, "a number of {longest} digits: {err}");
}

#[test]
fn counts_agree_in_number() {
    let o = run(&["screen", "examples/paper-fig10.toml"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("1 seal: "));
    let v = run(&["run", "examples/uncertainty.toml", "--samples", "1"]);
    let out = String::from_utf8_lossy(&v.stdout);
    assert!(out.contains("uncertainty: 1 sample (seed 0)"), "{out}");
}

#[test]
fn a_closed_pipe_ends_quietly() {
    use std::io::Read;
    // 20 001 modes: megabytes of JSON, far more than a pipe holds.
    let nds: Vec<String> = (0..=20_000).map(|n| n.to_string()).collect();
    let text = example("paper-fig10.toml").replacen(
        "nodal_diameters = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]",
        &format!("nodal_diameters = [{}]", nds.join(", ")),
        1,
    );
    let case = case_with("many.toml", &text);
    for format in ["--json", "--csv"] {
        let mut child = bin()
            .args(["run", &case, format])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Read a little, then close the pipe as `head` does.
        let mut stdout = child.stdout.take().unwrap();
        let mut some = [0u8; 64];
        stdout.read_exact(&mut some).unwrap();
        drop(stdout);
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.is_empty(), "{format}: {err}");
        // As a Unix tool that SIGPIPE ends: 128 + 13, and not a word.
        assert_eq!(out.status.code(), Some(141), "{format}: {err}");
    }
}

mod fuzz {
    //! The JSON-path class: a field of an example given the wrong type, in
    //! JSON and in TOML, is refused naming that field as the case file
    //! writes it (`[section] key`, `[[modes]] entry N key`).

    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;
    use seal_flutter::case::CaseFile;
    use serde_json::Value;

    const EXAMPLES: [&str; 6] = [
        include_str!("../../../examples/paper-fig10.toml"),
        include_str!("../../../examples/four-fin.toml"),
        include_str!("../../../examples/fe-modes.toml"),
        include_str!("../../../examples/stepped.toml"),
        include_str!("../../../examples/sweep.toml"),
        include_str!("../../../examples/uncertainty.toml"),
    ];

    /// Every leaf of `v` with its path (keys and indices).
    fn leaves(v: &Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    path.push(k.clone());
                    leaves(x, path, out);
                    path.pop();
                }
            }
            Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    path.push(format!("#{i}"));
                    leaves(x, path, out);
                    path.pop();
                }
            }
            _ => out.push(path.clone()),
        }
    }

    fn at<'a>(v: &'a mut Value, path: &[String]) -> &'a mut Value {
        path.iter().fold(v, |v, p| match p.strip_prefix('#') {
            Some(i) => &mut v[i.parse::<usize>().unwrap()],
            None => &mut v[p.as_str()],
        })
    }

    /// The field as the case file's messages name it.
    fn named(path: &[String]) -> String {
        let mut out = match path.get(1).and_then(|p| p.strip_prefix('#')) {
            Some(i) => format!("[[{}]] entry {}", path[0], i.parse::<usize>().unwrap() + 1),
            None => format!("[{}]", path[0]),
        };
        let skip = if out.starts_with("[[") { 2 } else { 1 };
        // The first key below the section: deeper parts of an internally
        // tagged distribution are not tracked by serde.
        if let Some(key) = path.get(skip) {
            match key.strip_prefix('#') {
                Some(i) => out += &format!(" entry {}", i.parse::<usize>().unwrap() + 1),
                None => out += &format!(" {key}"),
            }
        }
        out
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 300,
            failure_persistence: None,
            rng_seed: RngSeed::Fixed(0x05ea_19a7),
            ..ProptestConfig::default()
        })]

        #[test]
        fn a_wrong_type_names_its_field_in_json_and_toml(which in 0..EXAMPLES.len(), pick in any::<prop::sample::Index>(), json in any::<bool>()) {
            let table: toml::Table = toml::from_str(EXAMPLES[which]).unwrap();
            let mut doc = serde_json::to_value(&table).unwrap();
            let mut all = Vec::new();
            leaves(&doc, &mut Vec::new(), &mut all);
            let path = pick.get(&all).clone();
            let leaf = at(&mut doc, &path);
            // A string where a number is, and a number where a name is.
            *leaf = if leaf.is_string() { Value::from(7) } else { Value::from("x") };
            let (text, name) = if json {
                (serde_json::to_string(&doc).unwrap(), "fuzz.json")
            } else {
                let t: toml::Table = serde_json::from_value(doc).unwrap();
                (toml::to_string(&t).unwrap(), "fuzz.toml")
            };
            // No field takes both a number and a string: always refused,
            // naming the field.
            let m = match CaseFile::parse(&text, name) {
                Ok(_) => return Err(TestCaseError::fail(format!("{path:?}: a wrong type was accepted"))),
                Err(e) => e.to_string(),
            };
            prop_assert!(m.contains(&named(&path)), "{path:?} -> {m}");
            prop_assert!(!m.contains('\n'), "{m}");
        }
    }
}

#[test]
fn output_details_that_once_misled() {
    // A distribution whose quantiles overflow is refused, not a tornado row of inf.
    let text = format!(
        "{}\n[uncertainty]\nt0 = {{ dist = \"normal\", mean = 300.0, sd = 1.2e308 }}\n",
        example("paper-fig10.toml")
    );
    rejected(
        &["run", &case_with("sd.toml", &text), "--samples", "10"],
        &["[uncertainty] t0", "quantiles", "overflow double precision: narrow the distribution"],
    );
    // The roots with k fixed are exact wherever they lie.
    let o = run(&["critical", "--help"]);
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(!help.contains("1e-3..1e3") && help.contains("exact wherever it lies"), "{help}");
    // A report whose critical-swirl scan is skipped says why it has no swirl figure.
    let nds: Vec<String> = (0..=2000).map(|n| n.to_string()).collect();
    let many = example("paper-fig10.toml").replacen(
        "nodal_diameters = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]",
        &format!("nodal_diameters = [{}]", nds.join(", ")),
        1,
    );
    let html = tmp("many.html");
    let o = run(&["run", &case_with("many-nd.toml", &many), "--report", html.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(
        !page.contains("id=\"fig-swirl\"")
            && page.contains("No swirl figure: the critical-swirl scan was skipped (1 cavity × 2001 modes"),
        "no note"
    );
}
