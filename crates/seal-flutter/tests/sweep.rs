//! `[sweep]`: an operating line evaluated point by point.

mod common;

use common::*;

#[test]
fn each_sweep_point_is_the_case_at_that_point() {
    let v = json(&["run", "examples/sweep.toml", "--json"]);
    let sw = &v["sweep"];
    assert_eq!(sw["speed_unit"], "rpm");
    let points = sw["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    // Point 3 (10 000 rpm) by hand: p0 = 2.0e5, gaps x 1.0, swirl 50 m/s, ND 4 at 2550 Hz.
    let text = std::fs::read_to_string("../../examples/sweep.toml").unwrap();
    let head = text.split("\n[sweep]").next().unwrap();
    let point = head.replacen("nodal_diameters = [0, 2, 4, 6]", "nodal_diameters = [4]", 1).replacen(
        "frequency = 2450.0",
        "frequency = 2550.0",
        1,
    ) + "\n[swirl]\ncavity = 50.0\n";
    let by_hand = json(&["run", &case_with("point3.toml", &point), "--json"]);
    let m = points[2]["modes"].as_array().unwrap().iter().find(|m| m["nd"] == 4).unwrap();
    assert_eq!(m["frequency"], 2550.0);
    assert_eq!(m["work_per_cycle"], by_hand["modes"][0]["work_per_cycle"]);
    // The flip of ND 4 lies between the speeds where its verdict changes.
    let flips = sw["flips"].as_array().unwrap();
    let f = flips.iter().find(|f| f["nd"] == 4).expect("ND 4 flips");
    let s = f["speed"].as_f64().unwrap();
    assert!(4000.0 < s && s < 7000.0, "{f}");
    assert_eq!(f["change"], "stable -> unstable");
    // Charts.
    let (c, w) = (tmp("campbell.svg"), tmp("w.svg"));
    let o = run(&[
        "run",
        "examples/sweep.toml",
        "--campbell-svg",
        &c.display().to_string(),
        "--sweep-svg",
        &w.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::read_to_string(&c).unwrap().matches("<circle").count() >= 16);
    assert!(std::fs::read_to_string(&w).unwrap().contains("ND 4"));
}

#[test]
fn bad_sweeps_name_the_field() {
    let text = std::fs::read_to_string("../../examples/sweep.toml").unwrap();
    let cases = [
        (
            "len.toml",
            text.replacen("p0 = [1.3e5, 1.6e5, 2.0e5, 2.5e5]", "p0 = [1.3e5, 1.6e5]", 1),
            vec!["[sweep]", "p0 has 2 values"],
        ),
        (
            "unit.toml",
            text.replacen("speed_unit = \"rpm\"", "speed_unit = \"hz\"", 1),
            vec!["speed_unit", "rpm or rad/s"],
        ),
        (
            "nd.toml",
            text.replacen("  { nd = 6, frequency = [2900.0, 2980.0, 3070.0, 3170.0] },\n", "", 1),
            vec!["campbell", "ND 6"],
        ),
        (
            "order.toml",
            text.replacen("speed = [4000.0, 7000.0", "speed = [7000.0, 4000.0", 1),
            vec!["speed", "increasing"],
        ),
    ];
    for (name, body, needles) in cases {
        let p = case_with(name, &body);
        let mut all = vec![name];
        all.extend(needles);
        rejected(&["run", &p], &all);
    }
    rejected(&["run", "examples/four-fin.toml", "--campbell-svg", "x.svg"], &["[sweep]"]);
}
