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
    // Every point: an open circle (stable) or a filled triangle (unstable).
    let campbell = std::fs::read_to_string(&c).unwrap();
    assert!(campbell.matches("<circle").count() + campbell.matches("<polygon").count() >= 16);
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
            vec!["speed_unit", "unknown variant `hz`, expected `rpm` or `rad/s`"],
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

#[test]
fn every_sweep_override_is_the_case_with_that_value() {
    // pe, t0 and clearance_factor per point, each point against the case
    // with the value written into [operating] / [geometry] by hand.
    let base = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let nds = base.lines().find(|l| l.starts_with("nodal_diameters")).unwrap().to_owned();
    let base = base.replacen(&nds, "nodal_diameters = [0, 3, 6]", 1);
    let sweep = "\n[sweep]\nspeed = [1000.0, 2000.0, 3000.0]\npe = [1.0e5, 0.9e5, 0.8e5]\nt0 = [300.0, 350.0, 400.0]\nclearance_factor = [1.0, 0.8, 1.3]\n";
    let doc = json(&["run", &case_with("overrides.toml", &(base.clone() + sweep)), "--json"]);
    let points = doc["sweep"]["points"].as_array().unwrap();
    for (i, (pe, t0, cf)) in [(1.0e5, 300.0, 1.0), (0.9e5, 350.0, 0.8), (0.8e5, 400.0, 1.3)].into_iter().enumerate() {
        let by_hand = base
            .replacen("pe = 1.0e5 ", &format!("pe = {pe:e} "), 1)
            .replacen("t0 = 300.0 ", &format!("t0 = {t0} "), 1)
            .replacen("gap_inlet = 1.0e-4 ", &format!("gap_inlet = {:e} ", 1.0e-4 * cf), 1)
            .replacen("gap_exit = 1.0e-4 ", &format!("gap_exit = {:e} ", 1.0e-4 * cf), 1);
        assert_eq!(by_hand.matches(" = ").count(), base.matches(" = ").count());
        let hand = json(&["run", &case_with(&format!("hand-{i}.toml"), &by_hand), "--json"]);
        for (m, h) in points[i]["modes"].as_array().unwrap().iter().zip(hand["modes"].as_array().unwrap()) {
            assert_eq!(m["nd"], h["nd"]);
            let (a, b) = (m["work_per_cycle"].as_f64().unwrap(), h["work_per_cycle"].as_f64().unwrap());
            assert!((a - b).abs() <= 1e-12 * b.abs(), "point {i} ND {}: {a} vs {b}", m["nd"]);
        }
    }
    // A flip is where the straight line through the two points' W crosses 0.
    for f in doc["sweep"]["flips"].as_array().unwrap() {
        let nd = &f["nd"];
        let w: Vec<(f64, f64)> = points
            .iter()
            .map(|p| {
                let m = p["modes"].as_array().unwrap().iter().find(|m| &m["nd"] == nd).unwrap();
                (p["speed"].as_f64().unwrap(), m["work_per_cycle"].as_f64().unwrap())
            })
            .collect();
        let s = f["speed"].as_f64().unwrap();
        let pair = w.windows(2).find(|p| p[0].1.signum() != p[1].1.signum() && p[0].0 <= s && s <= p[1].0).unwrap();
        let line = pair[0].0 + pair[0].1 / (pair[0].1 - pair[1].1) * (pair[1].0 - pair[0].0);
        assert!((s - line).abs() < 1e-9 * s, "ND {nd}: {s} vs {line}");
    }
}

#[test]
fn engine_order_crossings_are_where_k_times_the_speed_meets_the_mode() {
    use seal_flutter::sweep::{SpeedUnit, Sweep, SweepMode, SweepPoint, crossings};
    use seal_linear::Verdict;
    // A 1000 Hz mode from 5000 to 7000 rpm: EO k meets it at 60000/k rpm,
    // k = 12, 11, 10, 9 (k = 8 would need 7500 rpm); W runs linearly from
    // −1 to +1.5 J, so it is −1 + (s − 5000)/800 there, zero at 5800 rpm.
    let point = |speed: f64, w: f64| SweepPoint {
        speed,
        modes: vec![SweepMode { nd: 3, frequency: 1000.0, work_per_cycle: w, verdict: Verdict::Stable }],
        error: None,
        warnings: Vec::new(),
        acoustic: None,
    };
    let s = Sweep { speed_unit: SpeedUnit::Rpm, points: vec![point(5000.0, -1.0), point(7000.0, 1.5)], flips: vec![] };
    let x = crossings(&s);
    let got: Vec<(u32, f64)> = x.iter().map(|c| (c.engine_order, c.speed)).collect();
    let want = [(12, 5000.0), (11, 60000.0 / 11.0), (10, 6000.0), (9, 60000.0 / 9.0)];
    assert_eq!(got.len(), want.len(), "{got:?}");
    for ((k, s), (wk, ws)) in got.iter().zip(want) {
        assert_eq!(*k, wk);
        assert!((s - ws).abs() < 1e-9, "EO {k}: {s} rpm, expected {ws}");
    }
    for c in &x {
        assert!((c.work_per_cycle - (-1.0 + (c.speed - 5000.0) / 800.0)).abs() < 1e-12);
        assert_eq!(c.unstable, c.speed > 5800.0, "{c:?}");
        assert_eq!((c.nd, c.frequency, c.spacing), (3, 1000.0, 2000.0));
    }
    // Honest digits: the speed to the resolution of points 2000 rpm apart.
    assert_eq!(seal_flutter::output::to_spacing(60000.0 / 9.0, 2000.0), "7000");
    assert_eq!(seal_flutter::output::to_spacing(4248.9, 20.0), "4250");
    assert_eq!(seal_flutter::output::to_spacing(4248.9, 500.0), "4200");
    assert_eq!(seal_flutter::output::half_spacing(3000.0), "1500");
    assert_eq!(seal_flutter::output::half_spacing(0.5), "0.25");
    assert_eq!(seal_flutter::output::half_spacing(25.0), "13");
}
