//! Calibration round trips (docs/theory.md §16): the model's own pressures
//! and leakage give back its gaps, C_d and scale; κ from two clearance sets
//! matches the drawing's analytic κ to O(Δc²); noisy data recover the
//! parameters within their reported 95 % intervals at 95 ± 3 %; C_d and μ
//! apart are unidentifiable; bad data are refused naming row and column.

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use seal_calibrate::{
    CalibrationError, Drawn, Forward, Point, Unknowns, direct_gaps, fit, kappa_from_sets, kappa_std_errors,
};
use seal_flow::Gas;
use seal_flow::discharge::{CarryOver, DischargeModel, from_drawing};

fn gas() -> Gas {
    Gas::new(1.4, 287.05).unwrap()
}

/// The model's own data at (p0, t0, pe) for gaps `h`, with the leakage and
/// every cavity pressure.
fn own(forward: &Forward, h: &[f64], p0: f64, pe: f64) -> Point {
    let (m, p) = forward.solve(p0, 300.0, pe, h).unwrap();
    Point::complete(p0, 300.0, pe, m, p)
}

fn close(a: &[f64], b: &[f64], tol: f64) {
    for (x, y) in a.iter().zip(b) {
        assert!((x / y - 1.0).abs() < tol, "{a:?} vs {b:?}");
    }
}

#[test]
fn the_models_own_data_give_back_its_gaps_directly_and_by_least_squares() {
    let straight = Forward::straight(gas(), 0.12, 4);
    let stepped = Forward::stepped(gas(), vec![0.120, 0.122, 0.124, 0.126]);
    let h = [1.0e-4, 0.8e-4, 1.2e-4, 0.9e-4];
    // Not choked (pi_T = 2), the last fin choked (pi_T = 6), stepped.
    for (forward, p0) in [(&straight, 2e5), (&straight, 6e5), (&stepped, 3e5)] {
        let point = own(forward, &h, p0, 1e5);
        close(&direct_gaps(forward, &point).unwrap(), &h, 1e-12);
        // Least squares over three points, one pressure missing at each,
        // from starting values 30 % off.
        let mut points: Vec<Point> = [p0, 1.5 * p0, 2.0 * p0].iter().map(|&p| own(forward, &h, p, 1e5)).collect();
        for (i, p) in points.iter_mut().enumerate() {
            p.pressures[i] = None;
        }
        let start: Vec<f64> = h.iter().map(|x| x * 1.3).collect();
        let f = fit(forward, &points, &Unknowns::Gaps, &start).unwrap();
        close(&f.values, &h, 1e-12);
        assert!(f.residual_norm < 1e-12 && f.dof == 5, "{f:?}");
        assert_eq!(f.names, ["H1", "H2", "H3", "H4"]);
    }
}

fn drawn(carry: bool) -> Drawn {
    Drawn {
        clearances: vec![3.0e-4, 2.8e-4, 3.1e-4, 2.9e-4],
        tip_widths: vec![2.5e-4; 4],
        pitch: 7.9e-3,
        carry_over: vec![false, carry, carry, carry],
    }
}

#[test]
fn constant_cd_and_the_laby3_scale_come_back_from_their_own_data() {
    let forward = Forward::straight(gas(), 0.12, 4);
    for (unknowns, truth, start) in [
        (Unknowns::ConstantCd(drawn(true)), vec![0.70, 0.65, 0.72, 0.68], vec![0.6; 4]),
        (Unknowns::ConstantCd(drawn(false)), vec![0.70, 0.65, 0.72, 0.68], vec![0.8; 4]),
        (Unknowns::Laby3Scale(drawn(true)), vec![0.93], vec![1.0]),
    ] {
        let points: Vec<Point> = [2e5, 3e5, 4.5e5]
            .iter()
            .map(|&p0| {
                let base = Point::complete(p0, 300.0, 1e5, 1.0, vec![0.0; 3]);
                own(&forward, &unknowns.gaps(&truth, &base).unwrap(), p0, 1e5)
            })
            .collect();
        let f = fit(&forward, &points, &unknowns, &start).unwrap();
        close(&f.values, &truth, 1e-12);
    }
    // The scale on Laby3 is the drawing's C_d: H_j = s C_d(w/c) mu c.
    let fins =
        from_drawing(&drawn(true).clearances, &[2.5e-4; 4], 7.9e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap();
    let base = Point::complete(3e5, 300.0, 1e5, 1.0, vec![0.0; 3]);
    let h = Unknowns::Laby3Scale(drawn(true)).gaps(&[1.0], &base).unwrap();
    close(&h, &fins.iter().map(|f| f.effective_gap).collect::<Vec<_>>(), 1e-15);
}

#[test]
fn kappa_from_two_clearance_sets_is_the_drawings_to_second_order() {
    // Gaps fitted at clearances 1 ± δ/2 of nominal (here: the drawing's own
    // effective gaps, as a rig would measure them) against the analytic κ.
    let c0 = [3.0e-4, 2.8e-4, 3.1e-4, 2.9e-4];
    let at = |f: f64| -> Vec<f64> {
        let c: Vec<f64> = c0.iter().map(|c| c * f).collect();
        let fins = from_drawing(&c, &[2.5e-4; 4], 7.9e-3, &DischargeModel::Laby3, CarryOver::Vermes).unwrap();
        fins.iter().map(|f| f.effective_gap).collect()
    };
    let forward = Forward::straight(gas(), 0.12, 4);
    let analytic: Vec<f64> = from_drawing(&c0, &[2.5e-4; 4], 7.9e-3, &DischargeModel::Laby3, CarryOver::Vermes)
        .unwrap()
        .iter()
        .map(|f| f.kappa)
        .collect();
    let error = |delta: f64| -> f64 {
        let sets: Vec<(Vec<f64>, Vec<f64>)> = [1.0 - delta / 2.0, 1.0 + delta / 2.0]
            .iter()
            .map(|&f| {
                let c: Vec<f64> = c0.iter().map(|c| c * f).collect();
                let gaps = direct_gaps(&forward, &own(&forward, &at(f), 3e5, 1e5)).unwrap();
                (c, gaps)
            })
            .collect();
        let k = kappa_from_sets(&sets);
        k.iter().zip(&analytic).map(|(k, a)| (k.unwrap() / a - 1.0).abs()).fold(0.0, f64::max)
    };
    let (e1, e2) = (error(0.01), error(0.005));
    assert!(e1 < 1e-4, "{e1:e}");
    // O(Δc²): halving the difference quarters the error.
    assert!((e1 / e2 - 4.0).abs() < 0.2, "{e1:e} {e2:e}");
}

#[test]
fn kappas_standard_error_is_its_slope_sensitivity_times_each_sets_spread() {
    // κ is linear in the sets' ln H: its sensitivity to set i's ln H_j,
    // by a finite difference of kappa_from_sets itself, squared and
    // weighted by set i's variance, summed, is the variance
    // kappa_std_errors gives (three uneven sets, two fins, the second fin's
    // clearance fixed: no κ and no error).
    let c = vec![vec![0.9e-3, 0.3e-3], vec![1.0e-3, 0.3e-3], vec![1.25e-3, 0.3e-3]];
    let h = [vec![0.6e-3, 0.2e-3], vec![0.7e-3, 0.2e-3], vec![0.95e-3, 0.2e-3]];
    let var = [vec![4e-4, 1e-4], vec![1e-4, 1e-4], vec![9e-4, 1e-4]];
    let kappa = |h: &[Vec<f64>]| kappa_from_sets(&c.iter().cloned().zip(h.iter().cloned()).collect::<Vec<_>>());
    let base = kappa(&h)[0].unwrap();
    let mut want = 0.0;
    for i in 0..3 {
        let mut up = h.to_vec();
        up[i][0] *= 1e-3f64.exp();
        let d = (kappa(&up)[0].unwrap() - base) / 1e-3;
        want += d * d * var[i][0];
    }
    let se = kappa_std_errors(&c, &var);
    assert!((se[0].unwrap() / want.sqrt() - 1.0).abs() < 1e-9, "{se:?} vs {}", want.sqrt());
    assert_eq!(se[1], None);
    assert_eq!(kappa(&h)[1], None);
}

#[test]
fn noisy_data_recover_the_gaps_within_their_95_percent_intervals() {
    // 300 seeded data sets of four points with Gaussian noise in ln p
    // (0.3 %) and ln m (1 %), standard deviations given: the reported 95 %
    // intervals (1.96 standard errors) hold the true gap at 95 ± 3 %.
    let forward = Forward::straight(gas(), 0.12, 4);
    let h = [1.0e-4, 0.8e-4, 1.2e-4, 0.9e-4];
    let clean: Vec<Point> = [2e5, 2.5e5, 3.5e5, 5e5].iter().map(|&p| own(&forward, &h, p, 1e5)).collect();
    let (sp, sm) = (0.003, 0.01);
    let (mut inside, mut total) = (0usize, 0usize);
    for seed in 0..300u64 {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let (np, nm) = (Normal::<f64>::new(0.0, sp).unwrap(), Normal::<f64>::new(0.0, sm).unwrap());
        let points: Vec<Point> = clean
            .iter()
            .map(|p| {
                let m = p.m_dot.unwrap() * nm.sample(&mut rng).exp();
                let pressures: Vec<Option<f64>> =
                    p.pressures.iter().map(|v| Some(v.unwrap() * np.sample(&mut rng).exp())).collect();
                Point {
                    m_dot: Some(m),
                    sd_m_dot: Some(sm * m),
                    sd_pressures: pressures.iter().map(|v| Some(sp * v.unwrap())).collect(),
                    pressures,
                    ..p.clone()
                }
            })
            .collect();
        let f = fit(&forward, &points, &Unknowns::Gaps, &h).unwrap();
        let se = f.std_errors.as_ref().unwrap();
        for j in 0..4 {
            total += 1;
            inside += usize::from((f.values[j] - h[j]).abs() <= 1.96 * se[j]);
        }
    }
    let rate = inside as f64 / total as f64;
    assert!((0.92..=0.98).contains(&rate), "coverage {rate}");
}

#[test]
fn cd_and_mu_apart_are_reported_unidentifiable() {
    let forward = Forward::straight(gas(), 0.12, 4);
    let unknowns = Unknowns::CdAndMu(drawn(true));
    let base = Point::complete(3e5, 300.0, 1e5, 1.0, vec![0.0; 3]);
    let truth = [0.7, 0.65, 0.72, 0.68, 1.0, 1.0, 1.0, 1.0];
    let points: Vec<Point> =
        [2e5, 3e5, 4e5].iter().map(|&p| own(&forward, &unknowns.gaps(&truth, &base).unwrap(), p, 1e5)).collect();
    let e = fit(&forward, &points, &unknowns, &truth).unwrap_err();
    match &e {
        CalibrationError::Unidentifiable { parameters, .. } => {
            assert!(
                parameters.iter().any(|p| p.starts_with("Cd")) && parameters.iter().any(|p| p.starts_with("mu")),
                "{e}"
            );
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("the product C_d mu"), "{e}");
}

#[test]
fn bad_data_are_refused_naming_the_row_and_column() {
    let forward = Forward::straight(gas(), 0.12, 4);
    let h = [1.0e-4, 0.8e-4, 1.2e-4, 0.9e-4];
    let good = own(&forward, &h, 3e5, 1e5);
    let refused = |p: Point, column: &str, words: &str| {
        let e = fit(&forward, &[good.clone(), p], &Unknowns::Gaps, &h).unwrap_err();
        match &e {
            CalibrationError::Data { row: 2, column: c, why } => assert!(c == column && why.contains(words), "{e}"),
            other => panic!("{other}"),
        }
    };
    let mut rising = good.clone();
    rising.pressures[2] = Some(rising.pressures[1].unwrap() * 1.01);
    refused(rising, "p3", "must fall along the flow");
    let mut outside = good.clone();
    outside.pressures[2] = Some(0.9e5);
    refused(outside, "p3", "not above pe");
    let mut negative = good.clone();
    negative.m_dot = Some(-0.1);
    refused(negative, "m_dot", "must be finite and > 0");
    let mut short = good.clone();
    short.pressures.pop();
    refused(short, "p1", "2 cavity pressures for a seal of 4 fins");
    let mut sd = good.clone();
    sd.sd_m_dot = Some(1e-3);
    refused(sd, "sd_m_dot", "not in row 1");
    // Fewer data than parameters: one leakage for four gaps.
    let lone = Point { pressures: vec![None; 3], ..good.clone() };
    assert!(matches!(
        fit(&forward, &[lone], &Unknowns::Gaps, &h),
        Err(CalibrationError::TooFewData { data: 1, parameters: 4 })
    ));
}
