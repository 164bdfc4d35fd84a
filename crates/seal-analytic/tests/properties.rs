//! Property tests over the physical parameter ranges.

use proptest::prelude::*;
use seal_analytic::kernel::{Column, ModelCoefficients, fill_w_tilde};
use seal_analytic::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 512,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x005e_a1f1),
        ..ProptestConfig::default()
    }
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn models() -> impl Strategy<Value = Model> {
    prop::sample::select(Model::ALL.to_vec())
}

proptest! {
    #![proptest_config(config())]

    /// The evaluator that keeps the auxiliaries between points gives
    /// `pressures_swirl` bit for bit, whether a point repeats the previous
    /// (Ω, h′, γ) or not, with and without swirl, at the frozen wave too.
    #[test]
    fn the_evaluator_is_pressures_swirl_bit_for_bit(
        model in models(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-3, 1e3),
        h in 1.0f64..100.0, points in prop::collection::vec((-3.0f64..3.0, log_uniform(1e-2, 1e2), -1.5f64..1.5, 0u8..4), 1..24),
    ) {
        let mut ev = swirl::Evaluator::new(model);
        for (k, &(eh, st, m, change)) in points.iter().enumerate() {
            // Every other point on average moves Ω or h′; a few sit on the frozen wave.
            let (o, hh) = match change { 0 => (omega * 1.5, h), 1 => (omega, h + 1.0), _ => (omega, h) };
            // Without swirl Ω_f = Ω, so runs of points share (Ω_f, h′, γ).
            let m = if k % 5 == 4 { st } else if k % 3 == 0 { m } else { 0.0 };
            let p = Params::new(o, st, eh, hh, gamma).unwrap();
            let want = swirl::pressures_swirl(model, &p, m);
            let got = ev.pressures(&p, m);
            match (want, got) {
                (Ok(a), Ok(b)) => {
                    prop_assert_eq!(a.0.to_bits(), b.0.to_bits());
                    prop_assert_eq!(a.1.map(f64::to_bits), b.1.map(f64::to_bits));
                    prop_assert_eq!(a.2.to_bits(), b.2.to_bits());
                }
                (a, b) => prop_assert_eq!(a.is_err(), b.is_err()),
            }
        }
    }

    /// A batch that shares (Ω, h′, γ) without swirl gives what the
    /// evaluator gives point by point, bit for bit: both arms of the
    /// overflow-safe quotients (|Ω̃ d| on either side of 1), ND 0 (St = ±∞)
    /// and negative St; an overflow is an error of either.
    #[test]
    fn a_shared_batch_is_the_evaluator_point_by_point(
        model in models(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-3, 1e3),
        h in 1.0f64..100.0,
        points in prop::collection::vec((-3.0f64..3.0, log_uniform(1e-2, 1e2), 0u8..8), 1..80),
    ) {
        let mut sts = Vec::new();
        let mut ehs = Vec::new();
        for &(eh, st, kind) in &points {
            sts.push(match kind { 0 => f64::INFINITY, 1 => f64::NEG_INFINITY, 2 | 3 => -st, _ => st });
            ehs.push(if kind == 7 { 1e308 } else { eh });
        }
        let sigma: Vec<f64> = sts.iter().map(|&s| sigma_of_st(s).unwrap()).collect();
        let n = sigma.len();
        let (mut pc, mut ps, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let got = swirl::Evaluator::new(model).pressures_shared(omega, h, gamma, &sigma, &ehs, [&mut pc, &mut ps, &mut w]);
        let mut ev = swirl::Evaluator::new(model);
        let want: Vec<_> =
            (0..n).map(|i| ev.pressures(&Params::new(omega, sts[i], ehs[i], h, gamma).unwrap(), 0.0)).collect();
        match want.iter().position(Result::is_err) {
            Some(i) => {
                // The batch names the same kind of overflow as the first failing point.
                let first = want[i].clone().unwrap_err().to_string();
                let either = want.iter().filter_map(|r| r.clone().err()).map(|e| e.to_string()).collect::<Vec<_>>();
                let e = got.unwrap_err().to_string();
                prop_assert!(either.contains(&e), "{} vs {:?} (first {})", e, either, first);
            }
            None => {
                prop_assert!(got.is_ok());
                for (i, r) in want.iter().enumerate() {
                    let (c, s, x) = r.clone().unwrap();
                    prop_assert_eq!(pc[i].to_bits(), c.to_bits());
                    prop_assert_eq!(ps[i].to_bits(), s.unwrap_or(f64::NAN).to_bits());
                    prop_assert_eq!(w[i].to_bits(), x.to_bits());
                }
            }
        }
    }

    #[test]
    fn w_tilde_sign_matches_the_side_of_the_critical_st(
        model in models(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-3, 1e3),
        h in 1.0f64..100.0, eh in -3.0f64..3.0, st in log_uniform(1e-2, 1e2),
    ) {
        prop_assume!(eh != 0.0);
        let p = Params::new(omega, st, eh, h, gamma).unwrap();
        let point = evaluate(model, &p).unwrap();
        let roots = st_critical_fixed_omega(model, omega, eh, h, gamma).unwrap();
        let expect_stable = match roots.first() {
            None => {
                prop_assert!(eh < 0.0);
                true
            }
            Some(&stc) => {
                prop_assume!((st / stc - 1.0).abs() > 1e-9);
                if eh > 0.0 { st > stc } else { st < stc }
            }
        };
        prop_assert_eq!(point.stable, expect_stable, "{:?} roots {:?} point {:?}", p, roots, point);
    }

    #[test]
    fn each_implicit_root_is_a_zero_of_the_criterion(
        model in models(), gamma in 1.01f64..=5.0 / 3.0, k in log_uniform(1e-3, 1e2),
        h in 1.0f64..100.0, eh in -3.0f64..3.0,
    ) {
        let roots = st_critical_fixed_k(model, k, eh, h, gamma).unwrap();
        for w in roots.windows(2) {
            prop_assert!(w[0] < w[1]);
        }
        // An independent reference: a log scan of the criterion itself (as
        // Ω = k St) with every sign change bisected, over a range that
        // holds every returned root and six decades more on each side.
        let lo = roots.first().map_or(1e-3, |r| r.min(1e-3)) * 1e-6;
        let hi = roots.last().map_or(1e3, |r| r.max(1e3)) * 1e6;
        let criterion = |st: f64| ModelCoefficients::new(model, k * st, h, gamma).criterion(1.0 / st, eh);
        let n = 20_000;
        let at = |i: usize| lo * (hi / lo).powf(i as f64 / n as f64);
        let mut scanned = Vec::new();
        for i in 0..n {
            let (mut a, mut b) = (at(i), at(i + 1));
            let (fa, fb) = (criterion(a), criterion(b));
            if fa == 0.0 || fa.signum() == fb.signum() {
                continue;
            }
            for _ in 0..200 {
                let m = (a * b).sqrt();
                if criterion(m).signum() == fa.signum() { a = m } else { b = m }
            }
            scanned.push((a * b).sqrt());
        }
        prop_assert_eq!(scanned.len(), roots.len(), "scan {:?} closed form {:?}", scanned, roots);
        for (s, r) in scanned.iter().zip(&roots) {
            prop_assert!((s / r - 1.0).abs() < 1e-9, "scan {} closed form {}", s, r);
        }
        for &st in &roots {
            let m = ModelCoefficients::new(model, k * st, h, gamma);
            let s = 1.0 / st;
            let scale = m.d0.abs() + (eh * m.a).abs() + m.d1 * s * s;
            prop_assert!(m.criterion(s, eh).abs() <= 1e-11 * scale, "St {} criterion {}", st, m.criterion(s, eh));
        }
    }

    #[test]
    fn higher_order_tends_to_isothermal_at_low_omega(
        gamma in 1.01f64..=5.0 / 3.0, h in 1.0f64..100.0, eh in -3.0f64..3.0, st in log_uniform(1e-1, 1e1),
    ) {
        // Away from the sign change of the isothermal numerator.
        let s = 1.0 / st;
        prop_assume!((gamma - s * s + eh).abs() > 0.05);
        let omega = 1e-6;
        let ho = p_hat_c_exact(omega, s, eh, h, gamma);
        let iso = p_hat_c_isothermal(omega, s, eh, h, gamma);
        prop_assert!((ho / iso - 1.0).abs() < 1e-5, "ho {} iso {}", ho, iso);
        prop_assert!((p_hat_s_exact(omega, s, eh, h, gamma) / p_hat_s_isothermal(omega, s, eh, h, gamma) - 1.0).abs() < 1e-5);
    }

    #[test]
    fn higher_order_pressure_tends_to_cv_at_high_omega(
        gamma in 1.01f64..=5.0 / 3.0, h in 1.0f64..100.0, eh in -3.0f64..3.0, st in log_uniform(1e-1, 1e1),
    ) {
        // The complex amplitude |P̂_HO − P̂_CV|/|P̂_CV| = O(1/Ω̃). The
        // out-of-phase part alone keeps an O(α∞) difference (the paper: "the
        // isentropic limit is never recovered").
        let s = 1.0 / st;
        prop_assume!((1.0 - s * s).abs() > 0.05);
        let omega = 1e6;
        let (hs, hc) = (p_hat_s_exact(omega, s, eh, h, gamma), p_hat_c_exact(omega, s, eh, h, gamma));
        let (cs, cc) = (p_hat_s_cv(omega, s, eh, h), p_hat_c_cv(omega, s, eh, h));
        let diff = (hs - cs).hypot(hc - cc);
        let size = cs.hypot(cc);
        prop_assert!(diff <= 1e-4 * size, "diff {} size {}", diff, size);
    }

    #[test]
    fn map_kernel_equals_the_scalar_closed_forms(
        model in models(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-3, 1e3),
        h in 1.0f64..100.0, eh in -3.0f64..3.0, st in log_uniform(1e-2, 1e2),
    ) {
        let s = 1.0 / st;
        let scalar = match model {
            Model::HigherOrder => p_hat_c_exact(omega, s, eh, h, gamma),
            Model::Published => p_hat_c_eq29(omega, s, eh, h, gamma),
            Model::Isentropic => p_hat_c_cv(omega, s, eh, h),
            Model::Isothermal => p_hat_c_isothermal(omega, s, eh, h, gamma),
        };
        let col: Column = ModelCoefficients::new(model, omega, h, gamma).column(s);
        let mut out = [0.0];
        fill_w_tilde(&[col], eh, &mut out);
        let scale = col.cd.abs() + (eh * col.ca).abs();
        prop_assert!((col.p_hat_c(eh) - scalar).abs() <= 1e-14 * scale.max(scalar.abs()));
        prop_assert!((out[0] - w_tilde(eh, scalar)).abs() <= 1e-14 * scale.max(scalar.abs()));
    }

    #[test]
    fn no_input_gives_nan(
        model in models(), omega in proptest::num::f64::ANY, st in proptest::num::f64::ANY,
        eh in proptest::num::f64::ANY, h in proptest::num::f64::ANY, gamma in proptest::num::f64::ANY,
    ) {
        if let Ok(point) = Params::new(omega, st, eh, h, gamma).and_then(|p| evaluate(model, &p)) {
            prop_assert!(point.p_hat_c.is_finite() && point.w_tilde.is_finite());
            prop_assert!(point.p_hat_s.is_none_or(f64::is_finite));
        }
        if let Ok(v) = st_critical_fixed_omega(model, omega, eh, h, gamma) {
            prop_assert!(v.iter().all(|x| x.is_finite()));
        }
    }
}

#[test]
fn extreme_valid_inputs_are_finite_or_an_overflow_error() {
    let values = [1e-300, 1e-150, 1e-8, 1.0, 1e8, 1e150, 1e300];
    for model in Model::ALL {
        for &omega in &values {
            for st in [1e-150, 1e-8, 1.0, 1e8, 1e300, f64::INFINITY] {
                for eh in [-1e300, -1.0, 0.0, 1e-300, 1.0, 1e300] {
                    for h in [1.0, 1e8, 1e300] {
                        let p = Params::new(omega, st, eh, h, 1.4).unwrap();
                        match evaluate(model, &p) {
                            Ok(pt) => assert!(pt.p_hat_c.is_finite() && pt.w_tilde.is_finite(), "{model} {p:?}"),
                            Err(e) => assert!(matches!(e, AnalyticError::Overflow { .. }), "{e:?}"),
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn the_affine_kernel_equals_the_closed_forms_with_swirl() {
    use seal_analytic::kernel::affine_swirl;
    use seal_analytic::swirl::p_hat_swirl;
    for model in Model::ALL {
        for omega in [0.05, 1.0, 22.0, 1e4] {
            for st in [-2.0f64, 0.4, 1.1, 5.0, f64::INFINITY] {
                let sigma = if st.is_infinite() { 0.0 } else { 1.0 / st };
                for m in [0.0, -0.7, 0.35, st.min(3.0)] {
                    let (pc, ps) = affine_swirl(model, omega, sigma, 2.5, 1.4, m);
                    for eh in [-1.5, -0.2, 0.0, 0.04, 1.2] {
                        let (c, s) = p_hat_swirl(model, omega, sigma, eh, 2.5, 1.4, m);
                        let tol = 1e-13 * (c.abs() + 1e-300).max(1e-16);
                        assert!((pc.p_hat_c(eh) - c).abs() <= tol.max(1e-15), "{model:?} {omega} {st} {m} {eh}");
                        match (ps, s) {
                            (Some(k), Some(v)) => assert!((k.p_hat_c(eh) - v).abs() <= 1e-13 * v.abs().max(1e-2)),
                            (None, None) => {}
                            other => panic!("{other:?}"),
                        }
                    }
                }
            }
        }
    }
}
