//! The discharge models and the drawing's effective gaps.

use super::{
    CarryOver, DischargeKind, DischargeModel, Drawing, FinDischarge, from_drawing, laby3, laby3_fit_warning,
    laby3_outside_fit,
};
use crate::error::FlowError;

fn reference() -> Vec<FinDischarge> {
    let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
    from_drawing(&c, &[0.15e-3; 4], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap()
}

#[test]
fn the_theory_manual_reference_fins() {
    // docs/theory.md §13: four fins, c = 0.30, 0.30, 0.25, 0.30 mm, w = 0.15 mm, L = 3.175 mm.
    let f = reference();
    let want_cd = [0.65390063, 0.65390063, 0.65345882, 0.65390063];
    let want_mu = [1.0, 1.40318062, 1.33722067, 1.40318062];
    let want_kappa = [1.00801154, 1.29016118, 1.24531953, 1.29016118];
    for (j, fin) in f.iter().enumerate() {
        assert!((fin.cd - want_cd[j]).abs() < 5e-9, "fin {}: C_d {}", j + 1, fin.cd);
        assert!((fin.mu - want_mu[j]).abs() < 5e-9, "fin {}: mu {}", j + 1, fin.mu);
        assert!((fin.kappa - want_kappa[j]).abs() < 5e-9, "fin {}: kappa {}", j + 1, fin.kappa);
        assert_eq!(fin.effective_gap, fin.cd * fin.mu * fin.clearance);
    }
    // dH/dc = κ C_d μ: 0.659 at the first fin, 1.09 to 1.18 behind it
    // (from the reference values above).
    let dh: Vec<f64> = f.iter().map(FinDischarge::gap_sensitivity).collect();
    for (got, want) in dh.iter().zip([0.659_139_4, 1.183_775_4, 1.088_183_4, 1.183_775_4]) {
        assert!((got - want).abs() < 2e-6, "{dh:?}");
    }
}

#[test]
fn kappa_is_the_log_slope_of_the_effective_gap() {
    // Central differences of ln H(c) against the analytic κ, every model.
    let (w, pitch) = (0.15e-3, 3.175e-3);
    let calibrated = DischargeModel::Calibrated {
        gaps: vec![0.2e-3; 3],
        at_clearances: vec![0.3e-3; 3],
        kappa: vec![0.9, 1.2, 1.4],
    };
    for model in [DischargeModel::Laby3, DischargeModel::Constant(vec![0.7; 3]), calibrated] {
        for carry in [CarryOver::Vermes, CarryOver::None] {
            if carry == CarryOver::Vermes && matches!(model, DischargeModel::Calibrated { .. }) {
                continue;
            }
            for c0 in [0.05e-3, 0.2e-3, 0.6e-3, 1.2e-3] {
                let h = |c: f64| {
                    from_drawing(&[c; 3], &[w; 3], pitch, &model, carry)
                        .unwrap()
                        .iter()
                        .map(|f| f.effective_gap.ln())
                        .collect::<Vec<_>>()
                };
                let eps = 1e-6;
                let (up, dn) = (h(c0 * (1.0 + eps)), h(c0 * (1.0 - eps)));
                let fins = from_drawing(&[c0; 3], &[w; 3], pitch, &model, carry).unwrap();
                for j in 0..3 {
                    let fd = (up[j] - dn[j]) / ((1.0 + eps).ln() - (1.0 - eps).ln());
                    assert!(
                        (fd - fins[j].kappa).abs() < 1e-7,
                        "{model:?} {carry:?} c {c0} fin {j}: fd {fd} vs {}",
                        fins[j].kappa
                    );
                }
            }
        }
    }
}

#[test]
fn calibrated_gaps_follow_their_power_law() {
    // H_0 = 0.21 mm measured at c_0 = 0.30 mm with κ = 1.3: at
    // c = 0.33 mm the gap is 0.21 (1.1)^1.3 = 0.2377 mm (1.1^1.3 =
    // exp(1.3 x 0.0953102) = 1.1319063), and κ is 1.3 there too.
    let model = DischargeModel::Calibrated {
        gaps: vec![0.21e-3, 0.25e-3],
        at_clearances: vec![0.30e-3, 0.30e-3],
        kappa: vec![1.3, 0.8],
    };
    let f = from_drawing(&[0.33e-3, 0.30e-3], &[0.15e-3; 2], 3.175e-3, &model, CarryOver::None).unwrap();
    assert!((f[0].effective_gap - 0.21e-3 * 1.131_906_34).abs() < 1e-12, "{:?}", f[0]);
    assert_eq!(f[1].effective_gap, 0.25e-3, "at its own clearance the measured gap");
    assert!((f[0].kappa - 1.3).abs() < 1e-14 && (f[1].kappa - 0.8).abs() < 1e-14);
    assert!(f.iter().all(|f| f.mu == 1.0 && !f.carry_over));
    // dH/dc = κ H/c.
    assert!((f[1].gap_sensitivity() - 0.8 * 0.25 / 0.30).abs() < 1e-14);
    // The carry-over is in the measured gap: asking for it again is refused.
    let e = from_drawing(&[0.3e-3; 2], &[0.15e-3; 2], 3.175e-3, &model, CarryOver::Vermes).unwrap_err();
    assert_eq!(e.param().map(|p| p.name), Some("carry_over"));
    for (bad, name) in [
        (
            DischargeModel::Calibrated { gaps: vec![0.2e-3], at_clearances: vec![0.3e-3; 2], kappa: vec![1.0; 2] },
            "gaps",
        ),
        (
            DischargeModel::Calibrated { gaps: vec![0.2e-3; 2], at_clearances: vec![0.3e-3; 2], kappa: vec![1.0, 0.0] },
            "kappa",
        ),
        (
            DischargeModel::Calibrated { gaps: vec![0.2e-3; 2], at_clearances: vec![-0.3e-3; 2], kappa: vec![1.0; 2] },
            "at_clearances",
        ),
    ] {
        let e = from_drawing(&[0.3e-3; 2], &[0.15e-3; 2], 3.175e-3, &bad, CarryOver::None).unwrap_err();
        assert_eq!(e.param().map(|p| p.name), Some(name));
    }
}

#[test]
fn the_effective_gap_at_the_drawn_clearance_is_the_fins_own() {
    let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
    let d = Drawing::new(&c, &[0.15e-3; 4], 3.175e-3, DischargeModel::Laby3, CarryOver::Vermes).unwrap();
    for (j, f) in d.fins.iter().enumerate() {
        assert_eq!(d.effective_gap_at(j, f.clearance), Some(f.effective_gap));
        // Its log slope is κ.
        let e = 1e-6;
        let (up, dn) =
            (d.effective_gap_at(j, c[j] * (1.0 + e)).unwrap(), d.effective_gap_at(j, c[j] * (1.0 - e)).unwrap());
        assert!(((up.ln() - dn.ln()) / ((1.0 + e).ln() - (1.0 - e).ln()) - f.kappa).abs() < 1e-7);
    }
    assert_eq!(d.effective_gap_at(1, -1e-4), None);
    assert_eq!(d.effective_gap_at(1, 3e-3), None, "alpha >= 1");
}

#[test]
fn unphysical_inputs_are_refused_by_name() {
    let name = |e: FlowError| e.param().map(|p| p.name).unwrap_or_default();
    let run = |c: &[f64], w: &[f64], m: &DischargeModel, co| from_drawing(c, w, 3e-3, m, co);
    // X = (L − w)/c below 1.29: α ≥ 1 at fin 2.
    assert_eq!(
        name(run(&[1e-3, 2.5e-3], &[0.1e-3; 2], &DischargeModel::Laby3, CarryOver::Vermes).unwrap_err()),
        "carry_over"
    );
    // The first fin has no carry-over, so the same clearance there is fine.
    assert!(run(&[2.5e-3, 1e-3], &[0.1e-3; 2], &DischargeModel::Laby3, CarryOver::Vermes).is_ok());
    assert_eq!(name(run(&[0.0, 1e-4], &[1e-4; 2], &DischargeModel::Laby3, CarryOver::None).unwrap_err()), "clearances");
    assert_eq!(name(run(&[1e-4; 2], &[1e-4], &DischargeModel::Laby3, CarryOver::None).unwrap_err()), "tip_widths");
    assert_eq!(name(run(&[1e-4; 2], &[4e-3; 2], &DischargeModel::Laby3, CarryOver::None).unwrap_err()), "tip_widths");
    let m = DischargeModel::Constant(vec![0.7, f64::NAN]);
    assert_eq!(name(run(&[1e-4; 2], &[1e-4; 2], &m, CarryOver::None).unwrap_err()), "cd");
    let m = DischargeModel::Constant(vec![0.7]);
    assert_eq!(name(run(&[1e-4; 2], &[1e-4; 2], &m, CarryOver::None).unwrap_err()), "cd");
}

/// The fin and quantity of a correlation refusal.
fn refused(e: FlowError) -> (usize, &'static str, f64) {
    match e {
        FlowError::Correlation { fin, quantity, w_over_c, .. } => (fin, quantity, w_over_c),
        other => panic!("not a correlation refusal: {other}"),
    }
}

#[test]
fn the_laby3_polynomial_is_refused_where_it_means_nothing() {
    // w/c = 10 (c = 15 µm, w = 150 µm): the polynomial gives
    // C_d = 0.67675 − 0.8519 + 8.78 − 18.19 + 11.1 = 1.51485 > 1.
    let (cd, _) = laby3(10.0);
    assert!((cd - 1.51485).abs() < 1e-12, "{cd}");
    let e = from_drawing(&[1.5e-5; 4], &[1.5e-4; 4], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap_err();
    assert_eq!(refused(e.clone()), (1, "C_d", 1.5e-4 / 1.5e-5));
    assert!(e.to_string().starts_with("fin 1: w/c = 10 gives C_d = 1.514"), "{e}");
    // Only the second fin out of range: it is the one named.
    let e = from_drawing(&[3e-4, 1.5e-5], &[1.5e-4; 2], 3.175e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
    assert_eq!(refused(e).0, 2);
    // w/c = 8.5: C_d = 0.935 is below 1, but κ = 1 + d ln C_d/d ln c is
    // negative (opening the clearance would shrink the gap): refused.
    let (cd, dln) = laby3(8.5);
    assert!(cd < 1.0 && 1.0 + dln < 0.0, "{cd} {dln}");
    let e = from_drawing(&[1e-5; 2], &[8.5e-5; 2], 3e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
    assert_eq!(refused(e).1, "kappa = d ln H/d ln c");
    // A clearance of 1e-12 m: refused, not an effective gap of 1e17 m.
    let e = from_drawing(&[1e-12, 1e-4], &[1.5e-4; 2], 3e-3, &DischargeModel::Laby3, CarryOver::None).unwrap_err();
    assert_eq!(refused(e).0, 1);
    // The constant model is no correlation: C_d as given, κ = 1.
    let m = DischargeModel::Constant(vec![0.7; 4]);
    let f = from_drawing(&[1.5e-5; 4], &[1.5e-4; 4], 3.175e-3, &m, CarryOver::None).unwrap();
    assert!(f.iter().all(|f| f.kappa == 1.0 && f.cd == 0.7));
}

#[test]
fn between_the_fitted_range_and_the_limits_the_fins_are_warned_about() {
    // w/c = 8 (c = 15 µm, w = 120 µm): C_d = 0.84771, κ of fin 1 =
    // 1 − 8 C_d′(8)/C_d = 0.0524 (> 0, so evaluated), beyond the fit.
    let f = from_drawing(&[1.5e-5, 3e-4], &[1.2e-4; 2], 3.175e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap();
    assert!((f[0].cd - 0.84771).abs() < 1e-9 && (f[0].kappa - 0.0524118).abs() < 1e-6, "{:?}", f[0]);
    assert_eq!(laby3_outside_fit(&f), vec![(1, 1.2e-4 / 1.5e-5)]);
    let w = laby3_fit_warning(&f).unwrap();
    assert!(w.contains("fin 1 (w/c = 8)") && !w.contains("fin 2"), "{w}");
    // w/c = 0.4 and 0.5: inside the fit, no warning.
    let f = from_drawing(&[3e-4, 3e-4], &[1.5e-4, 1.2e-4], 3.175e-3, &DischargeModel::Laby3, CarryOver::None).unwrap();
    assert_eq!(laby3_fit_warning(&f), None);
}

#[test]
fn carry_over_per_fin() {
    // The reference fins with Vermes only at fin 3: fins 2 and 4 keep μ = 1.
    let c = [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3];
    let d = Drawing::with_carry(
        &c,
        &[0.15e-3; 4],
        3.175e-3,
        DischargeModel::Laby3,
        CarryOver::Vermes,
        &[true, false, true, false],
    )
    .unwrap();
    let mu: Vec<f64> = d.fins.iter().map(|f| f.mu).collect();
    assert_eq!(mu[0], 1.0, "fin 1 never has carry-over");
    assert_eq!((mu[1], mu[3]), (1.0, 1.0));
    assert!((mu[2] - 1.33722067).abs() < 5e-9, "{mu:?}");
    assert_eq!(d.carry_over_fins(), vec![3]);
    // The law H(c) follows each fin's own flag.
    assert_eq!(d.effective_gap_at(1, 0.3e-3), Some(d.fins[1].effective_gap));
    assert!(
        Drawing::with_carry(&c, &[0.15e-3; 4], 3.175e-3, DischargeModel::Laby3, CarryOver::Vermes, &[true]).is_err()
    );
}

#[test]
fn a_model_knows_its_kind_and_the_kind_makes_the_model() {
    assert_eq!(DischargeModel::of(DischargeKind::Laby3, None).unwrap().kind(), DischargeKind::Laby3);
    assert_eq!(DischargeModel::ScaledLaby3(1.1).kind(), DischargeKind::Laby3);
    let c = DischargeModel::of(DischargeKind::Constant, Some(vec![0.7; 3])).unwrap();
    assert_eq!((c.kind(), c.kind().name()), (DischargeKind::Constant, "constant"));
    assert!(DischargeModel::of(DischargeKind::Constant, None).unwrap_err().contains("needs cd"));
    assert!(DischargeModel::of(DischargeKind::Laby3, Some(vec![0.7])).unwrap_err().contains("cd is for"));
    assert!(DischargeModel::of(DischargeKind::Calibrated, None).is_err());
    // By name, as the Python module takes it.
    assert_eq!(DischargeModel::from_name("constant", Some(vec![0.6])).unwrap(), DischargeModel::Constant(vec![0.6]));
    assert!(DischargeModel::from_name("lab3", None).unwrap_err().contains("unknown"));
}
