//! Honeycomb lands through the program (docs/theory.md §15): the theory
//! manual's reference values through `run --json`, the `[honeycomb]`
//! section's refusals, the land's speed from `[swirl]`, the warnings, and
//! cells of depth 0 giving today's outputs byte for byte.

mod common;
use common::{case_with, json, rejected, run, warnings_with, works};

/// The issue asks for the reference values to 1e-8 relative through `run --json`.
const REF_RTOL: f64 = 1e-8;

const EXAMPLE: &str = include_str!("../../../examples/honeycomb.toml");
const STEPPED: &str = include_str!("cases/stepped_head.toml");

fn close(got: f64, want: f64) {
    assert!((got / want - 1.0).abs() < REF_RTOL, "{got} vs {want}");
}

/// The example with its `[honeycomb]` section replaced by `cells` and its
/// nodal diameters by `nds`.
fn example(cells: &str, nds: &str) -> String {
    let head = &EXAMPLE[..EXAMPLE.find("\n[honeycomb]").unwrap() + 1];
    head.replace("nodal_diameters = [0, 1, 2, 3, 4, 5, 6, 7, 8]", &format!("nodal_diameters = {nds}")) + cells
}

/// W per unit amplitude squared (J/rad²) of every mode of `text`.
fn unit_works(name: &str, text: &str) -> Vec<f64> {
    let v = json(&["run", &case_with(name, text), "--json"]);
    works(&v).iter().map(|w| w / 1e-8).collect()
}

#[test]
fn the_reference_values_come_through_run_json() {
    let v = json(&["run", "examples/honeycomb.toml", "--json"]);
    let w: Vec<f64> = works(&v).iter().map(|w| w / 1e-8).collect();
    for (nd, want) in [(0, 88.1639923), (4, 110.217424), (8, -528.087792)] {
        close(w[nd], want);
    }
    let h = &v["steady"]["honeycomb"];
    assert!((h["cell_volume_ratio"][2].as_f64().unwrap() - 0.8314961).abs() < 1e-7, "{h}");
    assert_eq!(h["cell_process"], "isentropic");
    assert_eq!(h["land_speed"][0].as_f64(), Some(0.0));
    let cases = [
        (
            "cell_depth = 3.0e-3\nopen_fraction = 0.88\ncell_process = \"isothermal\"\n",
            [77.8877721, 96.6573405, -621.238733],
        ),
        ("cell_depth = 3.0e-3\nopen_fraction = 0.88\nland_speed = -150.0\n", [88.1639923, 99.1148800, -332.900612]),
        ("cell_depth = [3.0e-3, 0.0, 3.0e-3]\nopen_fraction = 0.88\n", [f64::NAN, 104.566092, f64::NAN]),
        ("cell_depth = 0.0\nopen_fraction = 0.88\n", [119.644421, 44.8485829, -201.531984]),
    ];
    for (i, (cells, want)) in cases.iter().enumerate() {
        let text = example(&format!("[honeycomb]\n{cells}"), "[0, 4, 8]");
        for (got, want) in unit_works(&format!("ref{i}.toml"), &text).iter().zip(want).filter(|(_, w)| !w.is_nan()) {
            close(*got, *want);
        }
    }
}

#[test]
fn the_stepped_reference_with_cells_comes_through_run_json() {
    let text = format!(
        "{STEPPED}[mode]\nfrequency = 2450.0\ntorsion_centre = -15.8e-3\ntorsion_centre_radius = 0.10\nnodal_diameters = [0, 4]\namplitude = 1e-4\n[honeycomb]\ncell_depth = 2.5e-3\nopen_fraction = 0.9\n"
    );
    let w = unit_works("stepped-cells.toml", &text);
    close(w[0], 552.933980);
    close(w[1], 839.791142);
}

#[test]
fn cells_of_depth_zero_give_todays_outputs_byte_for_byte() {
    let path = case_with("zero.toml", &example("", "[0, 3, 8]"));
    let before: Vec<Vec<u8>> = [vec!["run"], vec!["run", "--json"], vec!["run", "--csv"]]
        .iter()
        .map(|a| run(&[a, &[path.as_str()][..]].concat()).stdout)
        .collect();
    std::fs::write(
        &path,
        example("[honeycomb]\ncell_depth = 0.0\ncell_size = 1.6e-3\nfoil_thickness = 1e-4\n", "[0, 3, 8]"),
    )
    .unwrap();
    let after: Vec<Vec<u8>> = [vec!["run"], vec!["run", "--json"], vec!["run", "--csv"]]
        .iter()
        .map(|a| run(&[a, &[path.as_str()][..]].concat()).stdout)
        .collect();
    assert!(!before[0].is_empty());
    assert_eq!(before, after);
}

#[test]
fn bad_cells_are_refused_naming_the_field() {
    let bad = [
        ("cell_depth = -1e-3\nopen_fraction = 0.9\n", "[honeycomb] cell_depth = -0.001 is out of range"),
        ("cell_depth = nan\nopen_fraction = 0.9\n", "[honeycomb] cell_depth"),
        (
            "cell_depth = 3e-3\nopen_fraction = 1.2\n",
            "[honeycomb] open_fraction = 1.2 is out of range: must be in (0, 1]",
        ),
        ("cell_depth = 3e-3\nopen_fraction = 0.0\n", "[honeycomb] open_fraction"),
        ("cell_depth = 3e-3\n", "open_fraction is missing"),
        ("cell_depth = 3e-3\nopen_fraction = 0.9\ncell_size = 1.6e-3\nfoil_thickness = 1e-4\n", "not both"),
        ("cell_depth = 3e-3\ncell_size = 1.6e-3\n", "cell_size and foil_thickness go together"),
        ("cell_depth = 3e-3\ncell_size = 1.6e-3\nfoil_thickness = 2e-3\n", "[honeycomb] foil_thickness"),
        ("cell_depth = [3e-3, 3e-3]\nopen_fraction = 0.9\n", "cell_depth has 2 values: the seal has 3 cavities"),
        ("cell_depth = 0.4\nopen_fraction = 1.0\n", "at most 100 times the cavity"),
        ("cell_depth = \"deep\"\nopen_fraction = 0.9\n", "a list of numbers with one per cavity"),
        ("cell_depth = 3e-3\nopen_fraction = 0.9\ncell_process = \"adiabatic\"\n", "cell_process"),
        ("cell_depth = 3e-3\nopen_fraction = 0.9\ncells = 4\n", "cells"),
        ("cell_depth = 3e-3\nopen_fraction = 0.9\nland_speed = [1.0, 2.0]\n", "land_speed has 2 values"),
    ];
    for (i, (cells, needle)) in bad.iter().enumerate() {
        let p = case_with(&format!("bad{i}.toml"), &example(&format!("[honeycomb]\n{cells}"), "[0, 4]"));
        rejected(&["run", &p], &[needle]);
    }
}

#[test]
fn the_land_speed_follows_from_the_swirl_section_or_is_refused() {
    let cells = "[honeycomb]\ncell_depth = 3.0e-3\nopen_fraction = 0.88\n";
    // Fins on a vibrating rotor, a stationary honeycomb: U_land = -Omega R.
    let swirl = "[swirl]\nrotor_speed = 1000.0\ninlet_ratio = 0.0\nfins_on = \"rotor\"\nvibrating = \"rotor\"\n";
    let v = json(&["run", &case_with("rotor.toml", &format!("{}{swirl}", example(cells, "[4]"))), "--json"]);
    let u = v["steady"]["honeycomb"]["land_speed"].as_array().unwrap();
    assert!(u.iter().all(|x| (x.as_f64().unwrap() + 120.0).abs() < 1e-12), "{u:?}");
    assert_eq!(warnings_with(&v, "[swirl] estimated over honeycomb cells").len(), 1);
    // The land on the vibrating part: at rest relative to it.
    let swirl = swirl.replace("vibrating = \"rotor\"", "vibrating = \"stator\"");
    let v = json(&["run", &case_with("stator.toml", &format!("{}{swirl}", example(cells, "[4]"))), "--json"]);
    assert_eq!(v["steady"]["honeycomb"]["land_speed"][1].as_f64(), Some(0.0));
    // A given swirl says nothing of the land: ND 0 runs, ND 4 is refused.
    let given = format!("{}[swirl]\ncavity = 50.0\n", example(cells, "[0]"));
    assert!(run(&["run", &case_with("given0.toml", &given)]).status.success());
    let given = format!("{}[swirl]\ncavity = 50.0\n", example(cells, "[0, 4]"));
    rejected(&["run", &case_with("given4.toml", &given)], &["mode ND 4", "[honeycomb] land_speed"]);
    let inter = format!("{}{}", example(cells, "[2]"), swirl.replace("\"rotor\"", "\"interlocking\""));
    rejected(&["run", &case_with("inter.toml", &inter)], &["land_speed", "interlocking"]);
    // Given explicitly, it is used as given.
    let given = format!("{}land_speed = -150.0\n[swirl]\ncavity = 0.0\n", example(cells, "[4]"));
    close(unit_works("explicit.toml", &given)[0], 99.1148800);
}

#[test]
fn deep_cells_and_cells_under_the_drawings_gaps_warn() {
    let deep = example("[honeycomb]\ncell_depth = 3.0e-2\nopen_fraction = 0.88\n", "[0, 8]");
    let v = json(&["run", &case_with("deep.toml", &deep), "--json"]);
    let w = warnings_with(&v, "not short against the wavelength");
    assert_eq!(w.len(), 3, "{w:?}");
    assert!(w[0].contains("cavity 1") && w[0].contains("k d = 1.3"), "{w:?}");
    // 3 mm at 2450 Hz is k d = 0.13: no warning.
    let v = json(&["run", "examples/honeycomb.toml", "--json"]);
    assert!(warnings_with(&v, "wavelength").is_empty());
    let drawn = include_str!("../../../examples/from-drawing.toml").to_owned()
        + "[honeycomb]\ncell_depth = 3.0e-3\nopen_fraction = 0.88\n";
    let v = json(&["run", &case_with("drawn.toml", &drawn), "--json"]);
    assert_eq!(warnings_with(&v, "the effective gaps from the drawing are those of a smooth land").len(), 1);
}

#[test]
fn the_cells_are_uncertain_inputs_of_the_monte_carlo() {
    let text = example(
        "[honeycomb]\ncell_depth = 3.0e-3\nopen_fraction = 0.88\n[uncertainty]\ncell_depth_factor = { dist = \"normal\", mean = 1.0, sd = 0.2 }\nopen_fraction = { dist = \"uniform\", low = 0.7, high = 1.1 }\n",
        "[4]",
    );
    let v = json(&["run", &case_with("mc.toml", &text), "--samples", "400", "--json"]);
    let u = &v["uncertainty"];
    // A quarter of the open fractions exceed 1: counted under their field.
    let left = u["samples_rejected_by"]["[honeycomb] open_fraction"].as_u64().unwrap();
    assert!((70..130).contains(&left), "{u}");
    assert_eq!(u["samples_rejected"].as_u64(), Some(left));
    let names: Vec<&str> = u["sensitivity"].as_array().unwrap().iter().map(|s| s["input"].as_str().unwrap()).collect();
    assert_eq!(names, ["cell_depth_factor", "open_fraction"]);
    // The tornado's ends are the case run at those depths (W at ND 4 is not
    // monotone in the depth: +44.8 smooth, +119.9 at 2 mm, +110.2 at 3 mm).
    let depth = &u["sensitivity"][0];
    for (x, w) in [("low", "w_low"), ("high", "w_high")] {
        let d = 3.0e-3 * depth[x].as_f64().unwrap();
        let direct = unit_works(
            &format!("mc-{x}.toml"),
            &example(&format!("[honeycomb]\ncell_depth = {d:e}\nopen_fraction = 0.88\n"), "[4]"),
        );
        assert!((depth[w].as_f64().unwrap() / 1e-8 / direct[0] - 1.0).abs() < 1e-12, "{depth} vs {direct:?}");
    }
    // Without cells the inputs have nothing to act on.
    let smooth = example("[uncertainty]\nopen_fraction = { dist = \"uniform\", low = 0.7, high = 0.9 }\n", "[4]");
    rejected(
        &["run", &case_with("mc-smooth.toml", &smooth), "--samples", "10"],
        &["open_fraction needs a [honeycomb] section"],
    );
}

#[test]
fn the_cells_reach_sweep_points_maps_and_screens() {
    let cells = "[honeycomb]\ncell_depth = 4.0e-3\nopen_fraction = 0.9\ncell_process = \"isothermal\"\n";
    // A sweep point (speed 10000 rpm: p0 2e5 Pa, clearance factor 1, swirl
    // 50 m/s, the Campbell frequencies) is the case run at that point.
    let sweep = include_str!("../../../examples/sweep.toml").to_owned() + cells;
    let v = json(&["run", &case_with("sweep-cells.toml", &sweep), "--json"]);
    let point = &v["sweep"]["points"][2];
    assert_eq!(point["speed"].as_f64(), Some(10000.0));
    let head = &sweep[..sweep.find("[mode]").unwrap()];
    let mut at = head.to_owned();
    for (nd, f) in [(0, 2420.0), (2, 2330.0), (4, 2550.0), (6, 3070.0)] {
        at += &format!("[[modes]]\nnd = {nd}\nfrequency = {f}\ntorsion_centre = -1.2e-2\namplitude = 1.0e-4\n");
    }
    // The sweep's machine has no [swirl]: its land is at rest in the
    // vibrating part's frame, which a given swirl must then say.
    at += &format!("[swirl]\ncavity = 50.0\n{cells}land_speed = 0.0\n");
    let direct = json(&["run", &case_with("sweep-point.toml", &at), "--json"]);
    for (m, w) in point["modes"].as_array().unwrap().iter().zip(works(&direct)) {
        let got = m["work_per_cycle"].as_f64().unwrap();
        assert!((got / w - 1.0).abs() < 1e-12, "{got} vs {w}");
    }
    // Without the cells the point differs: the cells were not dropped.
    let smooth = json(&["run", "examples/sweep.toml", "--json"]);
    let w0 = smooth["sweep"]["points"][2]["modes"][2]["work_per_cycle"].as_f64().unwrap();
    assert!((point["modes"][2]["work_per_cycle"].as_f64().unwrap() / w0 - 1.0).abs() > 0.05);
    // A map over the case is the case's run at its own modes.
    let out = common::tmp("cells-map.csv");
    let csv = common::map_csv(
        &out,
        &["--case", "examples/honeycomb.toml", "--n", "3", "--r-range", "-3:3", "--nd-range", "0:8"],
    );
    let whole = json(&["run", "examples/honeycomb.toml", "--json"]);
    for (line, w) in csv.lines().skip(1).take(9).zip(works(&whole)) {
        let got: f64 = line.split(',').nth(3).unwrap().parse().unwrap();
        assert!((got / w - 1.0).abs() < 1e-12, "{line} vs {w}");
    }
    // An unknown land speed: the map refuses ND != 0 with the case's words.
    let given =
        format!("{}[swirl]\ncavity = 30.0\n", example("[honeycomb]\ncell_depth = 3e-3\nopen_fraction = 0.9\n", "[0]"));
    let path = case_with("given-map.toml", &given);
    rejected(
        &[
            "map",
            "--case",
            &path,
            "--n",
            "3",
            "--r-range",
            "-3:3",
            "--nd-range",
            "0:4",
            "--out",
            common::tmp("no.csv").to_str().unwrap(),
        ],
        &["[honeycomb] land_speed is not known"],
    );
    // screen reads the example folder, honeycomb included.
    let o = run(&["screen", "examples", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("honeycomb.toml"));
}

#[test]
fn the_report_draws_the_land_with_its_cells_and_tables_their_ratio() {
    let out = common::tmp("cells.html");
    let o = run(&["run", "examples/honeycomb.toml", "--report", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    let section = &html[html.find("id=\"fig-section\"").expect("the section figure")..];
    let section = &section[..section.find("</figure>").unwrap()];
    for needle in ["honeycomb cells", "land", "fin carrier", "torsion centre z_c"] {
        assert!(section.contains(needle), "{needle}");
    }
    assert!(html.contains("cell volume ratio φ<sub>k</sub>") && html.contains("<td>0.83150</td>"));
    assert!(html.contains("honeycomb open fraction"));
    // A smooth seal is drawn too (issue 41: a drawing of every seal), its
    // land smooth, with the least stable mode's gap change at the fins.
    let smooth = common::tmp("smooth.html");
    assert!(run(&["run", "examples/four-fin.toml", "--report", smooth.to_str().unwrap()]).status.success());
    let html = std::fs::read_to_string(&smooth).unwrap();
    let section = &html[html.find("id=\"fig-section\"").expect("the section figure")..];
    let section = &section[..section.find("<figcaption").unwrap()];
    assert!(section.contains("land (smooth)") && !section.contains("honeycomb cells"));
    assert!(section.contains("gap change δH_j of ND"), "the mode's arrows");
}

#[test]
fn transient_takes_the_cells_at_every_nd_the_land_speed_allows() {
    // The example's cells (isentropic, the land at rest relative to the
    // vibrating part) at ND 4, and swept at −150 m/s: the nonlinear W meets
    // the linear one at least as O(Δθ): the cells fill with the cavity's
    // enthalpy and empty with their own, whose temperatures differ at first
    // order, a kink the linear model's single exchange does not have (docs/
    // theory.md §15; seen here 2.2e-7 to 2.4e-8 at rest). A given swirl
    // says nothing of the land: ND 4 is refused before any run, naming
    // land_speed.
    let cells = "[honeycomb]\ncell_depth = 3.0e-3\nopen_fraction = 0.88\n";
    for (name, extra) in [("at-rest", ""), ("swept", "land_speed = -150.0\n")] {
        let text = format!("{}{extra}", example(cells, "[4]"));
        let v = json(&[
            "transient",
            &case_with(&format!("{name}.toml"), &text),
            "--nd",
            "4",
            "--amplitudes",
            "1e-5,1e-6",
            "--json",
        ]);
        let r: Vec<f64> = v["runs"].as_array().unwrap().iter().map(|r| r["ratio"].as_f64().unwrap()).collect();
        let order = ((1.0 - r[0]) / (1.0 - r[1])).log10();
        assert!(order > 0.9 && (r[1] - 1.0).abs() < 1e-7, "{name}: {r:?}: order {order}");
        assert_eq!(v["runs"][0]["method"], "collocation");
    }
    let given = format!("{}[swirl]\ncavity = 50.0\n", example(cells, "[0]"));
    let given = case_with("given-t.toml", &given);
    assert!(run(&["transient", &given, "--nd", "0", "--amplitude", "1e-5"]).status.success());
    rejected(&["transient", &given, "--nd", "4"], &["--nd = 4", "[honeycomb] land_speed is not known"]);
}
