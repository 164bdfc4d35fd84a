//! Stepped labyrinths and rigid-body modes through the program (docs/theory.md
//! §14): the theory manual's reference values through `run --json`, the case
//! file's new fields, and their refusals.

mod common;
use common::{case_with, json, rejected, run, warnings_with, works};

/// The issue asks for the reference values to 1e-8 relative through `run --json`.
const REF_RTOL: f64 = 1e-8;

const HEAD: &str = include_str!("cases/stepped_head.toml");

fn close(got: f64, want: f64) {
    assert!((got / want - 1.0).abs() < REF_RTOL, "{got} vs {want}");
}

#[test]
fn the_stepped_reference_values_come_through_run_json() {
    // A rotation about (-2L, r_c) via [mode], an axial motion via [[modes]].
    let amp: f64 = 1e-5;
    for (rc, want) in [(0.10, [776.30181, 1466.37281]), (0.14, [424.926469, 841.793544])] {
        let text = format!(
            "{HEAD}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = {rc}\nnodal_diameters = [0, 4]\namplitude = {amp:e}\n"
        );
        let v = json(&["run", &case_with(&format!("rot{rc}.toml"), &text), "--json"]);
        for (w, want) in works(&v).iter().zip(want) {
            close(w / (amp * amp), want);
        }
        let p: Vec<f64> =
            v["steady"]["cavity_pressures"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        for (p, want) in p.iter().zip([266882.44, 229523.56, 184192.05]) {
            assert!((p / want - 1.0).abs() < 3e-8, "{p}");
        }
        assert_eq!(v["steady"]["tip_radii"][3].as_f64(), Some(0.126));
        assert_eq!(v["modes"][0]["motion"]["centre"][1].as_f64(), Some(rc));
    }
    // With a uniform swirl of 60 m/s: ND 4 -> +2219.33794.
    let text = format!(
        "{HEAD}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [4]\namplitude = {amp:e}\n[swirl]\ncavity = 60.0\n"
    );
    close(works(&json(&["run", &case_with("rot-swirl.toml", &text), "--json"]))[0] / (amp * amp), 2219.33794);
    // Pure axial motion, u_z = 1 m per unit amplitude.
    let text =
        format!("{HEAD}[[modes]]\nnd = [0, 4]\nfrequency = 2450.0\nmotion = {{ axial = 1.0 }}\namplitude = {amp:e}\n");
    let v = json(&["run", &case_with("axial.toml", &text), "--json"]);
    for (w, want) in works(&v).iter().zip([-14079.3394, -64529.7537]) {
        close(w / (amp * amp), want);
    }
    assert!(v["modes"].as_array().unwrap().iter().all(|m| m["verdict"] == "stable"));
    let text = format!(
        "{HEAD}[[modes]]\nnd = 8\nfrequency = 300.0\nmotion = {{ axial = 1.0 }}\namplitude = {amp:e}\n[swirl]\ncavity = 150.0\n"
    );
    close(works(&json(&["run", &case_with("axial-swirl.toml", &text), "--json"]))[0] / (amp * amp), 535.160967);
}

#[test]
fn a_straight_seal_ignores_the_centres_radius() {
    // +564.246094 and +1160.80553 (docs/theory.md §14) for any r_c, through
    // `radius` and through equal tip radii.
    let amp: f64 = 1e-5;
    for (geometry, rc) in [("radius = 0.12", "0.10"), ("tip_radii = [0.12, 0.12, 0.12, 0.12]", "0.14")] {
        let text = HEAD.replace("tip_radii = [0.120, 0.122, 0.124, 0.126]", geometry)
            + &format!(
                "[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = {rc}\nnodal_diameters = [0, 4]\namplitude = {amp:e}\n"
            );
        let v = json(&["run", &case_with("straight.toml", &text), "--json"]);
        for (w, want) in works(&v).iter().zip([564.246094, 1160.80553]) {
            close(w / (amp * amp), want);
        }
        assert!(v["steady"].get("tip_radii").is_none());
        assert!(v["modes"][0].get("motion").is_none(), "a straight seal's rotation stays a torsion");
    }
}

#[test]
fn a_fin_facing_a_riser_makes_a_rotation_depend_on_the_centres_radius() {
    // Equal tip radii, but fin 3 faces an axial land (n = e_z): its gap
    // changes by δH_3 = −u_z(tip) = θ(R − r_c), so the rotation is not
    // §10's torsion and needs r_c (docs/theory.md §14). The kinematics by
    // hand, given as a general shape, must give the same W as the rotation
    // the program builds: δH_j = z_c − ξ_j for the radial lands (ξ_j =
    // −1.5L … 1.5L), δH_3 = 0.12 − r_c, and the chord rule on equal radii
    // δA_k = −L u_r(m_k) = L(z_c − ξ̄_k).
    let amp: f64 = 1e-5;
    let l = 7.9e-3;
    let zc = -2.0 * l;
    let straight = HEAD.replace(
        "tip_radii = [0.120, 0.122, 0.124, 0.126]",
        "radius = 0.12\nland_normals = [[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]",
    );
    let rot = |rc: &str| {
        format!(
            "{straight}[mode]\nfrequency = 2450.0\ntorsion_centre = {zc:e}\n{rc}nodal_diameters = [0, 4]\namplitude = {amp:e}\n"
        )
    };
    rejected(
        &["run", &case_with("riser-no-rc.toml", &rot(""))],
        &["[mode] torsion_centre_radius is missing", "land normal is not the radial one toward the land"],
    );
    // A normal toward +r for a land inside points away from it: warned.
    let inside = |normal: &str| {
        rot("torsion_centre_radius = 0.10\n").replace(
            "land_normals = [[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]",
            &format!("land = \"inside\"\nland_normals = [{normal}, [0.0, -1.0], [1.0, 0.0], [0.0, -1.0]]"),
        )
    };
    let warned = |normal: &str| -> Vec<String> {
        warnings_with(&json(&["run", &case_with("riser-inside.toml", &inside(normal)), "--json"]), "land_normals")
    };
    let w = warned("[0.0, 1.0]");
    assert!(
        w.len() == 1
            && w[0].starts_with("[geometry] land_normals of fin 1 point away from the land (land = \"inside\")"),
        "{w:?}"
    );
    assert!(warned("[0.0, -1.0]").is_empty());
    // An edited case (a sweep point, a Monte Carlo sample) keeps it: the
    // edit goes through the same warnings as the file.
    let path = case_with("riser-inside-edit.toml", &inside("[0.0, 1.0]"));
    let loaded = seal_flutter::case::Case::load(Some(std::path::Path::new(&path))).unwrap();
    let edited = loaded.edited(&[seal_flutter::case::Edit::P0(2.9e5)]).unwrap();
    let normal = |c: &seal_flutter::case::Case| c.warnings().iter().filter(|w| w.contains("land_normals")).count();
    assert_eq!((normal(&loaded), normal(&edited)), (1, 1), "{:?}", edited.warnings());
    let mut by_rc = Vec::new();
    for rc in [0.10, 0.14] {
        let v = json(&["run", &case_with("riser.toml", &rot(&format!("torsion_centre_radius = {rc}\n"))), "--json"]);
        let mut gap: Vec<f64> = [-1.5, -0.5, 0.5, 1.5].iter().map(|x| zc - x * l).collect();
        gap[2] = 0.12 - rc;
        let area: Vec<f64> = [-1.0, 0.0, 1.0].iter().map(|x| l * (zc - x * l)).collect();
        let got: Vec<f64> =
            v["modes"][0]["motion"]["gap_change"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        for (g, w) in got.iter().zip(&gap) {
            assert!((g - w).abs() < 1e-15, "gap change {got:?} vs {gap:?}");
        }
        let pairs = |v: &[f64]| v.iter().map(|x| format!("[{x:e}, 0.0]")).collect::<Vec<_>>().join(", ");
        let shape = format!(
            "{straight}[[modes]]\nnd = [0, 4]\nfrequency = 2450.0\ngap_change = [{}]\narea_change = [{}]\namplitude = {amp:e}\n",
            pairs(&gap),
            pairs(&area)
        );
        let by_hand = works(&json(&["run", &case_with("riser-shape.toml", &shape), "--json"]));
        let w = works(&v);
        for (a, b) in w.iter().zip(&by_hand) {
            assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b} by hand");
        }
        by_rc.push(w[1]);
    }
    // The centre's radius moves W, and W differs from the radial-land torsion
    // (+1160.80553 J at ND 4, docs/theory.md §14) it would be without the riser.
    assert!((by_rc[0] / by_rc[1] - 1.0).abs() > 1e-3, "{by_rc:?}");
    assert!(by_rc.iter().all(|w| (w / (amp * amp) / 1160.80553 - 1.0).abs() > 1e-3), "{by_rc:?}");
    // run prints the normals and the motion's gap changes.
    let o = run(&["run", &case_with("riser-text.toml", &rot("torsion_centre_radius = 0.10\n"))]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("land normals [n_z, n_r] per fin, absolute (docs/theory.md section 14; the land outside the tips)\n  [0.000, 1.000], [0.000, 1.000], [1.000, 0.000], [0.000, 1.000]\n"),
        "{text}"
    );
    assert!(
        text.contains("gap change dH_j (m, + opening) -3.950000e-3, -1.185000e-2, 2.000000e-2, -2.765000e-2\n"),
        "{text}"
    );
    // map --r-range rotates about (r/L · L, r_c) there too: its row at the
    // case's centre, r/L = −2, is the run's W.
    let case = case_with("riser-map.toml", &rot("torsion_centre_radius = 0.14\n"));
    let out = run(&["map", "--case", &case, "--r-range=-2:0", "--nd-range", "3:4", "--n", "2", "--out", "-"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let row: Vec<&str> = text.lines().nth(2).unwrap().split(',').collect();
    assert_eq!(&row[..3], ["-2.0", "2450.0", "4"]);
    assert_eq!(row[3].parse::<f64>().unwrap(), by_rc[1]);
    // The nonlinear ND 0 chain with that shape agrees with the linear W.
    let tr = rot("torsion_centre_radius = 0.10\n").replace(&format!("amplitude = {amp:e}"), "amplitude = 1e-6");
    let v = json(&["transient", &case_with("riser-tr.toml", &tr), "--nd", "0", "--json"]);
    let r = v["runs"][0]["ratio"].as_f64().unwrap();
    assert!((r - 1.0).abs() < 2e-6, "{r}");
}

#[test]
fn the_example_prints_the_shape_it_used() {
    let o = run(&["run", "examples/stepped.toml"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("stepped seal (docs/theory.md section 14)"), "{text}");
    assert!(text.contains("tip radii R_j (mm)             120.000, 122.000, 124.000, 126.000\n"), "{text}");
    // δH_j = z_c − ξ_j = −2L − (−1.5L …) and δA_k = Δr u_z(m_k) − L u_r(m_k) at r_c = 0.10 m:
    // cavity 1: 0.002·(−(0.121 − 0.10)) − L·(−L − (−2L)) = −4.2e-5 − 6.241e-5 = −1.0441e-4.
    assert!(text.contains("gap change dH_j (m, + opening) -3.950000e-3, -1.185000e-2, -1.975000e-2, -2.765000e-2\n"));
    assert!(text.contains("area change dA_k (m^2/m)       -1.044100e-4, -1.708200e-4, -2.372300e-4\n"));
}

#[test]
fn a_stepped_seal_estimates_its_swirl_by_torques_and_converts_it_per_cavity_radius() {
    // The swirl estimate of seal-flow's independent generator (generate.py,
    // stepped_swirl: the torque balance of the totals, §14) through the
    // program, and the rotor's surface speed at each cavity's mean radius
    // R̄_k = 0.121, 0.123, 0.125 m taken off it for a vibrating rotor.
    let text = format!(
        "{HEAD}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [4]\namplitude = 1e-5\n[swirl]\nrotor_speed = 1500.0\ninlet_ratio = 0.3\nfins_on = \"rotor\"\nvibrating = \"rotor\"\n"
    );
    let v = json(&["run", &case_with("estimate.toml", &text), "--json"]);
    let list =
        |key: &str| -> Vec<f64> { v["steady"][key].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
    let (stationary, relative) = (list("cavity_swirl_stationary"), list("cavity_swirl"));
    for (k, (u, want)) in stationary.iter().zip([76.573174, 89.162612, 96.816807]).enumerate() {
        assert!((u - want).abs() < 2e-6, "cavity {}: {u} vs {want}", k + 1);
    }
    for ((u, rel), rbar) in stationary.iter().zip(&relative).zip([0.121, 0.123, 0.125]) {
        assert!((rel - (u - 1500.0 * rbar)).abs() < 1e-9, "{rel} vs {u} - 1500 * {rbar}");
    }
    // Cavity 1 swirls at 76.573 − 181.5 = −104.93 m/s relative to the
    // rotor, above 0.3 a_c: the warning gives the derived value as an
    // engineer writes it.
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().map(|w| w.as_str().unwrap()).collect();
    assert!(
        warnings.contains(&"cavity 1: swirl -104.93 m/s exceeds 0.3 a_c = 104.17 m/s: outside the low-Mach model"),
        "{warnings:?}"
    );
}

#[test]
fn the_nonlinear_chain_runs_a_stepped_seal() {
    let text = format!(
        "{HEAD}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [0]\namplitude = 1e-6\n"
    );
    let v = json(&["transient", &case_with("tr.toml", &text), "--nd", "0", "--json"]);
    let r = v["runs"][0]["ratio"].as_f64().unwrap();
    assert!((r - 1.0).abs() < 2e-6, "{r}");
    close(v["runs"][0]["work_per_cycle_linear"].as_f64().unwrap() / 1e-12, 776.30181);
}

#[test]
fn stepped_inputs_are_refused_with_their_names() {
    let case = |name: &str, geometry: &str, modes: &str| {
        case_with(name, &(HEAD.replace("tip_radii = [0.120, 0.122, 0.124, 0.126]", geometry) + modes))
    };
    let rot = "[mode]\nfrequency = 2450.0\ntorsion_centre = 0.0\ntorsion_centre_radius = 0.1\nnodal_diameters = [0]\namplitude = 1e-5\n";
    let stepped = "tip_radii = [0.120, 0.122, 0.124, 0.126]";
    rejected(
        &["run", &case("a.toml", "tip_radii = [0.12, 0.13]", rot)],
        &["[geometry] tip_radii has 2 values", "4 fins"],
    );
    rejected(
        &["run", &case("b.toml", "radius = 0.12\ntip_radii = [0.12, 0.12, 0.12, 0.12]", rot)],
        &["[geometry]", "radius", "tip_radii", "not both"],
    );
    rejected(&["run", &case("c.toml", "tip_radii = [0.12, -0.12, 0.12, 0.12]", rot)], &["[geometry] tip_radii", "> 0"]);
    rejected(&["run", &case("d.toml", "", rot)], &["[geometry]", "radius", "tip_radii"]);
    rejected(&["run", &case("e.toml", &format!("{stepped}\nland = \"above\""), rot)], &["land", "outside", "inside"]);
    rejected(
        &["run", &case("f.toml", &format!("{stepped}\nland_normals = [[0, 1], [0, 1]]"), rot)],
        &["[geometry] land_normals has 2 entries", "4 fins"],
    );
    rejected(
        &["run", &case("g.toml", &format!("{stepped}\nland_normals = [[0, 1], [0, 0], [0, 1], [0, 1]]"), rot)],
        &["[geometry] land_normals", "fin 2's normal is the zero vector"],
    );
    // A stepped seal's rotation needs the centre's radius.
    let no_rc = "[mode]\nfrequency = 2450.0\ntorsion_centre = 0.0\nnodal_diameters = [0]\namplitude = 1e-5\n";
    rejected(
        &["run", &case("h.toml", stepped, no_rc)],
        &["[mode] torsion_centre_radius is missing", "tip radii differ"],
    );
    let modes = |m: &str| format!("[[modes]]\nnd = 0\nfrequency = 2450.0\n{m}\namplitude = 1e-5\n");
    rejected(
        &["run", &case("i.toml", stepped, &modes("torsion_centre = 0.0"))],
        &["[[modes]] entry 1 torsion_centre_radius"],
    );
    rejected(
        &["run", &case("j.toml", stepped, &modes("motion = { rotation = 1.0 }"))],
        &["[[modes]] entry 1 motion", "centre = [z_c, r_c]"],
    );
    rejected(
        &["run", &case("k.toml", "radius = 0.12", &modes("motion = { axial = 1.0 }"))],
        &["[[modes]] entry 1 motion moves no gap"],
    );
    rejected(&["run", &case("l.toml", stepped, &modes("motion = { axial = 1.0, spin = 2.0 }"))], &["spin"]);
    rejected(
        &["run", &case("m.toml", stepped, &modes("motion = { axial = 1.0 }\ntorsion_centre = 0.0"))],
        &["[[modes]] entry 1", "one of torsion_centre, motion"],
    );
    rejected(
        &[
            "run",
            &case(
                "n.toml",
                stepped,
                &modes(
                    "torsion_centre_radius = 0.1\ngap_change = [[1e-3, 0], [0, 0], [0, 0], [0, 0]]\narea_change = [[0, 0], [0, 0], [0, 0]]",
                ),
            ),
        ],
        &["[[modes]] entry 1 torsion_centre_radius goes with torsion_centre"],
    );
}

#[test]
fn two_stepped_fins_take_the_n_fin_solve_and_equal_radii_the_closed_form() {
    let two = |radii: &str| {
        format!(
            "[operating]\np0 = 2e5\nt0 = 300.0\npe = 1e5\n[geometry]\ntip_radii = {radii}\npitch = 7.9e-3\nheight = 5e-3\ngaps = [1e-4, 1e-4]\n[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\ntorsion_centre_radius = 0.1\nnodal_diameters = [0, 6]\namplitude = 1e-3\n"
        )
    };
    let flat = json(&["run", &case_with("two-flat.toml", &two("[0.12, 0.12]")), "--json"]);
    // The closed-form path gives the two-fin groups (p_hat_c) and the
    // default case's W (the same seal: examples/paper-fig10.toml).
    assert!(flat["modes"][0]["p_hat_c"].is_number());
    let paper = json(&["run", "--json"]);
    assert_eq!(flat["modes"][1]["work_per_cycle"], paper["modes"][6]["work_per_cycle"]);
    let stepped = json(&["run", &case_with("two-step.toml", &two("[0.12, 0.125]")), "--json"]);
    assert!(stepped["modes"][0]["p_hat_c"].is_null());
    assert!(stepped["modes"][0]["motion"].is_object());
    assert_eq!(stepped["steady"]["fins"], 2);
    // The same keys either way (issue 40): the one cavity's h′, p_c and ρ_c
    // are given without the closed form too, where they were null. As the
    // step shrinks to 0.1 µm the block solve's h′ and p_c tend to the
    // closed form's (2.871912…, the default case's).
    // (A stepped seal adds its tip radii.)
    let keys = |v: &serde_json::Value| {
        v["steady"].as_object().unwrap().keys().filter(|k| *k != "tip_radii").cloned().collect::<Vec<_>>()
    };
    assert_eq!(keys(&flat), keys(&stepped));
    for key in ["h_prime", "p_c", "rho_c"] {
        assert!(stepped["steady"][key].as_f64().is_some_and(f64::is_finite), "{key}: {}", stepped["steady"]);
    }
    let tiny = json(&["run", &case_with("two-tiny-step.toml", &two("[0.12, 0.1200001]")), "--json"]);
    assert!(tiny["modes"][0]["p_hat_c"].is_null(), "the block solve");
    for key in ["h_prime", "p_c", "rho_c"] {
        let (a, b) = (tiny["steady"][key].as_f64().unwrap(), flat["steady"][key].as_f64().unwrap());
        assert!((a / b - 1.0).abs() < 1e-6, "{key}: {a} vs {b}");
    }
    assert_eq!(flat["steady"]["h_prime"], paper["steady"]["h_prime"]);
    // The text names the one cavity's steady state alike, closed form or
    // not: the fin ratios, p_c and h' (not a per-cavity table).
    let steady_rows = |radii: &str, name: &str| -> Vec<String> {
        let o = run(&["run", &case_with(name, &two(radii))]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = String::from_utf8(o.stdout).unwrap();
        let block = text.split("\nsteady state").nth(1).unwrap().split("\n\n").next().unwrap().to_owned();
        block.lines().skip(1).map(|l| l.split("  ").find(|w| !w.is_empty()).unwrap_or("").trim().to_owned()).collect()
    };
    let (flat_rows, step_rows) =
        (steady_rows("[0.12, 0.12]", "two-flat.toml"), steady_rows("[0.12, 0.125]", "two-step.toml"));
    assert_eq!(flat_rows, step_rows);
    for name in ["inlet fin ratio pi_s = p0/pc", "cavity pressure pc", "h' = 1 + g(pi_s) + g(pi_c)", "choked fins"] {
        assert!(step_rows.iter().any(|r| r == name), "{name}: {step_rows:?}");
    }
}

#[test]
fn the_centres_radius_is_an_uncertain_input_of_a_stepped_seal() {
    let mode = |rc: f64| {
        format!(
            "{HEAD}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = {rc}\nnodal_diameters = [0]\namplitude = 1e-5\n"
        )
    };
    let u = "[uncertainty]\ntorsion_centre_radius = { dist = \"uniform\", low = 0.10, high = 0.14 }\n";
    let v = json(&["run", &case_with("u.toml", &(mode(0.12) + u)), "--samples", "64", "--seed", "3", "--json"]);
    let bar = &v["uncertainty"]["sensitivity"][0];
    assert_eq!(bar["input"], "torsion_centre_radius");
    // The tornado's ends are the 5 % and 95 % quantiles, 0.102 and 0.138 m,
    // each evaluated as the case with that r_c.
    for (end, rc) in [("low", 0.102), ("high", 0.138)] {
        assert!((bar[end].as_f64().unwrap() - rc).abs() < 1e-12);
        let direct = json(&["run", &case_with(&format!("u-{end}.toml"), &mode(rc)), "--json"]);
        let w = bar[format!("w_{end}")].as_f64().unwrap();
        let want = direct["modes"][0]["work_per_cycle"].as_f64().unwrap();
        assert!((w / want - 1.0).abs() < 1e-12, "{end}: {w} vs {want}");
    }
    // W falls as the centre rises from 0.10 to 0.14 m (776 -> 425 per rad^2).
    assert!(bar["w_low"].as_f64() > bar["w_high"].as_f64());
    // The text's name column fits the name.
    let o = run(&["run", &case_with("u.toml", &(mode(0.12) + u)), "--samples", "64", "--seed", "3"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("\n  torsion_centre_radius mm       102.00     138.00 "), "{text}");
    // On a straight seal it would change nothing: refused; a fin facing a
    // riser makes it count again.
    let straight = mode(0.12).replace("tip_radii = [0.120, 0.122, 0.124, 0.126]", "radius = 0.12") + u;
    rejected(
        &["run", &case_with("u-straight.toml", &straight), "--samples", "8", "--json"],
        &["[uncertainty] torsion_centre_radius needs a stepped seal"],
    );
    let riser = straight.replacen(
        "radius = 0.12",
        "radius = 0.12\nland_normals = [[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]",
        1,
    );
    let v = json(&["run", &case_with("u-riser.toml", &riser), "--samples", "8", "--json"]);
    let bar = &v["uncertainty"]["sensitivity"][0];
    assert!(bar["w_low"].as_f64() != bar["w_high"].as_f64(), "{bar}");
}

#[test]
fn a_torsion_centre_map_of_a_stepped_seal_rotates_about_the_cases_radius() {
    // The row r/L = -2 of examples/stepped.toml is the example itself
    // (torsion_centre = -2L, r_c = 0.10 m): 776.30181 and 800.19… per rad^2
    // at ND 0 and 1, times the amplitude 1e-4 squared.
    let out = run(&[
        "map",
        "--case",
        "examples/stepped.toml",
        "--r-range",
        "-2:2",
        "--nd-range",
        "0:1",
        "--n",
        "3",
        "--out",
        "-",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(&row[..3], ["-2.0", "2450.0", "0"]);
    close(row[3].parse::<f64>().unwrap() / 1e-8, 776.30181);
    let v = json(&["run", "examples/stepped.toml", "--json"]);
    let nd1: Vec<&str> = text.lines().nth(2).unwrap().split(',').collect();
    assert_eq!(nd1[3].parse::<f64>().unwrap(), v["modes"][1]["work_per_cycle"].as_f64().unwrap());
}

#[test]
fn vermes_carry_over_forced_on_a_stepped_drawing_is_warned_about() {
    // Steps of 2 mm against clearances of 0.3 mm: the jet meets the step.
    // The default has no carry-over there (docs/theory.md §14, tested in
    // correlation.rs); `carry_over = "vermes"` forces it, with a warning.
    let forced = "[discharge]\ncarry_over = \"vermes\"\n";
    let drawing = |radii: &str, carry: &str| {
        format!(
            "[operating]\np0 = 3.0e5\nt0 = 300.0\npe = 1.0e5\n[geometry]\ntip_radii = {radii}\npitch = 7.9e-3\nheight = 5.0e-3\nclearances = [3e-4, 3e-4, 3e-4, 3e-4]\ntip_width = 1.5e-4\n{carry}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [0]\namplitude = 1e-5\n"
        )
    };
    let warned = |text: &str, name: &str| -> Vec<String> {
        warnings_with(&json(&["run", &case_with(name, text), "--json"]), "carry_over = vermes on a stepped seal")
    };
    let w = warned(&drawing("[0.120, 0.122, 0.124, 0.126]", forced), "steps.toml");
    assert!(warned(&drawing("[0.120, 0.122, 0.124, 0.126]", ""), "steps-default.toml").is_empty());
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("before fin 2, fin 3, fin 4") && w[0].contains("leave carry_over out"), "{w:?}");
    // Only the steps larger than the clearance are named.
    let w = warned(&drawing("[0.120, 0.1201, 0.123, 0.1231]", forced), "one-step.toml");
    assert!(w.len() == 1 && w[0].contains("before fin 3,") && !w[0].contains("fin 2"), "{w:?}");
    // No carry-over, steps within the clearance, or a straight seal: no warning.
    assert!(
        warned(&drawing("[0.120, 0.122, 0.124, 0.126]", "[discharge]\ncarry_over = \"none\"\n"), "none.toml")
            .is_empty()
    );
    assert!(warned(&drawing("[0.1200, 0.1201, 0.1202, 0.1203]", forced), "small.toml").is_empty());
    assert!(warned(&drawing("[0.123, 0.123, 0.123, 0.123]", forced), "straight.toml").is_empty());
    // A fin behind the first facing a riser: the jet meets the riser.
    let risers = |normals: &str, carry: &str| -> Vec<String> {
        let text = drawing("[0.123, 0.123, 0.123, 0.123]", carry)
            .replace("tip_width = 1.5e-4\n", &format!("tip_width = 1.5e-4\nland_normals = {normals}\n"));
        warnings_with(
            &json(&["run", &case_with("riser.toml", &text), "--json"]),
            "carry_over = vermes where a fin faces a riser",
        )
    };
    let w = risers("[[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]", forced);
    assert!(w.len() == 1 && w[0].contains("(fin 3)"), "{w:?}");
    assert!(risers("[[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]", "").is_empty(), "the default has none there");
    // Fin 1 sees the plenum (no carry-over); radial normals and "none" are quiet.
    assert!(risers("[[1.0, 0.0], [0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]", forced).is_empty());
    assert!(risers("[[0.0, 1.0], [0.0, 2.0], [0.0, 1.0], [0.0, 1.0]]", forced).is_empty());
    assert!(
        risers("[[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]", "[discharge]\ncarry_over = \"none\"\n").is_empty()
    );
}

#[test]
fn a_stepped_seal_from_the_drawing_matches_its_nonlinear_chain() {
    // §13 and §14 together: the chained nonlinear ND 0 cavities, fins at
    // their own radii, each effective gap H_j(c_j(t)) from the drawing as
    // the rotation about (−3L, 0.10 m) moves the clearances, against the
    // κ-forced linear W, with Vermes' carry-over and without it.
    let text = |carry: &str| {
        format!(
            "[operating]\np0 = 3.0e5\nt0 = 300.0\npe = 1.0e5\n[geometry]\ntip_radii = [0.120, 0.122, 0.124, 0.126]\npitch = 3.175e-3\nheight = 3.175e-3\nclearances = [3e-4, 3e-4, 2.5e-4, 3e-4]\ntip_width = 1.5e-4\n[discharge]\ncarry_over = \"{carry}\"\n[mode]\nfrequency = 2450.0\ntorsion_centre = -9.525e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [0]\namplitude = 1e-5\n"
        )
    };
    let mut linear = Vec::new();
    for carry in ["vermes", "none"] {
        let v = json(&["transient", &case_with(&format!("drawn-{carry}.toml"), &text(carry)), "--nd", "0", "--json"]);
        let r = v["runs"][0]["ratio"].as_f64().unwrap();
        assert!((r - 1.0).abs() < 1e-6, "{carry}: nonlinear / linear W = {r}");
        linear.push(v["runs"][0]["work_per_cycle_linear"].as_f64().unwrap());
    }
    // The steps (2 mm) exceed the clearances (0.3 mm), where carry-over is
    // warned about: on this seal it decides the verdict.
    assert!(linear[0] > 0.0 && linear[1] < 0.0, "W with and without carry-over: {linear:?}");
}

#[test]
fn the_six_fin_chain_gives_its_periodic_answer_not_an_early_stop() {
    // The nonlinear issue's reproduction: six fins, land inside, axial plus
    // rotation. The old stopping rule (W changing by at most 1e-7 from one
    // cycle to the next) stopped at cycle 23 with a ratio of 1.0000370,
    // where the change per cycle dips on its way down; an independent
    // integration's periodic answer is 0.9999957.
    let text = "[gas]\ngamma = 1.4\nr_gas = 287.05\n[operating]\np0 = 290000.0\nt0 = 350.0\npe = 110000.0\n[geometry]\ntip_radii = [0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162]\nland = \"inside\"\npitch = 0.006\nheight = 0.0044\ngaps = [0.00012, 0.00011, 0.0001, 0.0001, 0.00011, 9e-05]\n[[modes]]\nnd = [0, -3, 5]\nfrequency = 2210.0\nmotion = { axial = 0.37, radial = 0.0, rotation = 1.0, centre = [-0.0031, 0.1133] }\namplitude = 1e-06\n";
    let case = case_with("six-fin.toml", text);
    let v = json(&["transient", &case, "--nd", "0", "--amplitudes", "1e-5,3e-6,1e-6", "--json"]);
    let runs = v["runs"].as_array().unwrap();
    let ratio = |k: usize| runs[k]["ratio"].as_f64().unwrap();
    assert!((ratio(0) - 0.9999957).abs() < 2e-7, "{}", ratio(0));
    // The ratio tends to 1 as O(amplitude²): 1 − ratio falls by (10/3)² per step.
    for k in 0..2 {
        let order = ((1.0 - ratio(k)) / (1.0 - ratio(k + 1))).ln() / (10.0f64 / 3.0).ln();
        assert!((1.8..2.2).contains(&order), "amplitudes {k}, {}: order {order}", k + 1);
    }
    // The same seal at ND -3 and 5 (once refused: N fins ran at ND 0 only).
    for nd in ["-3", "5"] {
        let v = json(&["transient", &case, "--nd", nd, "--amplitudes", "1e-5,1e-6", "--json"]);
        let r: Vec<f64> = v["runs"].as_array().unwrap().iter().map(|r| r["ratio"].as_f64().unwrap()).collect();
        let order = ((1.0 - r[0]) / (1.0 - r[1])).log10();
        assert!((1.9..2.1).contains(&order) && (r[1] - 1.0).abs() < 1e-7, "ND {nd}: {r:?}");
    }
    // The run reports how periodic the state is, how it was found and how
    // large the discretisation error of W is: on 33 collocation points.
    for r in runs {
        assert!(r["newton_iterations"].as_u64().unwrap() >= 1, "{r}");
        assert_eq!((r["steps_per_period"].as_u64(), r["method"].as_str()), (Some(33), Some("collocation")));
        assert!(r["periodicity_residual"].as_f64().unwrap() < 1e-7, "{r}");
        let err = r["work_error_estimate"].as_f64().unwrap();
        assert!(err < 1e-6 * r["work_per_cycle"].as_f64().unwrap().abs(), "{r}");
    }
}
