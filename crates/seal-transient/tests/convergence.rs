//! The nonlinear time-domain W converges to the linear layer's W as the
//! amplitude shrinks (docs/theory.md §7), for ND = 0 and ND ≥ 1, torsion centres on
//! both sides, Ω from ~0.2 to ~22, and each option against its linear twin.

use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, Options};
use seal_transient::{TransientError, TransientSettings, simulate};

/// Required agreement of W_nonlinear/W_linear with 1 at Δθ = 1e-5.
/// docs/theory.md §7 states 2e-5; the worst case here is 1.2e-5 (Ω ≈ 0.2 with
/// r/L = −4, where the gaps modulate most), and it is the O(Δθ²)
/// nonlinearity, not the integration, as the order-two tests show.
const RATIO_TOL_AT_1E_5: f64 = 2e-5;

/// The same for the chained N = 4 cavities at Δθ = 1e-5, as docs/theory.md §8
/// states (2e-6); measured 1.4e-8 to 1.1e-6.
const CHAINED_RATIO_TOL: f64 = 2e-6;

fn seal() -> Labyrinth {
    // The Fig. 10 seal of the default case: Ω = 22 at 2450 Hz.
    let gas = seal_flow::Gas::new(1.4, 287.05).unwrap();
    let op = seal_flow::OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    Labyrinth::new(gas, op, MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap()).unwrap()
}

const L: f64 = 7.9e-3;

fn ratio(seal: &Labyrinth, f: f64, nd: i32, r_over_l: f64, amp: f64, opts: Options) -> (f64, usize) {
    let mode = Mode::new(f, nd, r_over_l * L, amp, None).unwrap();
    let settings = TransientSettings {
        exit_temperature: opts.exit_temperature,
        throughflow_momentum: opts.throughflow_momentum,
        ..TransientSettings::default()
    };
    let nl = simulate(seal, &mode, &settings).unwrap();
    let lin = seal.evaluate(&mode, Barotropy::HigherOrder, opts).unwrap();
    (nl.work_per_cycle / lin.work_per_cycle, nl.cycles)
}

#[test]
fn zero_nd_converges_with_order_two() {
    let s = seal();
    // Ω ≈ 0.2 with the torsion centre on the high-pressure side, Ω ≈ 2.2 on the low.
    for (f, r_over_l) in [(22.0, -4.0), (245.0, 2.0), (100.0, -1.0)] {
        let amps = [1e-4, 3e-5, 1e-5];
        let errs: Vec<f64> =
            amps.iter().map(|&a| (ratio(&s, f, 0, r_over_l, a, Options::default()).0 - 1.0).abs()).collect();
        let order = (errs[0] / errs[1]).ln() / (amps[0] / amps[1]).ln();
        assert!((1.8..2.2).contains(&order), "f {f}: errors {errs:?}, order {order}");
        let order2 = (errs[1] / errs[2]).ln() / (amps[1] / amps[2]).ln();
        assert!((1.8..2.2).contains(&order2), "f {f}: errors {errs:?}, order {order2}");
        assert!(errs[2] < RATIO_TOL_AT_1E_5, "f {f}: {errs:?}");
    }
}

#[test]
fn zero_nd_at_high_omega_on_both_sides() {
    let s = seal();
    for r_over_l in [0.5, -4.0] {
        let (r, cycles) = ratio(&s, 2450.0, 0, r_over_l, 1e-5, Options::default());
        assert!((r - 1.0).abs() < RATIO_TOL_AT_1E_5, "r/L {r_over_l}: ratio {r}");
        assert!(cycles > 10, "transients at Ω = 22 take tens of cycles to decay");
    }
}

#[test]
fn travelling_waves_converge_for_nd_1_and_8() {
    let s = seal();
    for (nd, f, r_over_l) in [(1, 2450.0, 0.5), (8, 2450.0, -4.0), (1, 245.0, -4.0)] {
        let (r, _) = ratio(&s, f, nd, r_over_l, 1e-5, Options::default());
        assert!((r - 1.0).abs() < RATIO_TOL_AT_1E_5, "ND {nd} f {f}: ratio {r}");
    }
    // The O(Δθ²) error at ND = 1, Ω ≈ 2.2.
    let e1 = (ratio(&s, 245.0, 1, -4.0, 1e-4, Options::default()).0 - 1.0).abs();
    let e2 = (ratio(&s, 245.0, 1, -4.0, 3e-5, Options::default()).0 - 1.0).abs();
    let order = (e1 / e2).ln() / (1e-4f64 / 3e-5).ln();
    assert!((1.8..2.2).contains(&order), "ND 1 errors {e1} {e2}, order {order}");
}

#[test]
fn each_option_matches_its_linear_twin() {
    let s = seal();
    for (opts, nd, f) in [
        (Options { exit_temperature: true, throughflow_momentum: false }, 0, 245.0),
        (Options { exit_temperature: false, throughflow_momentum: true }, 1, 245.0),
        (Options { exit_temperature: true, throughflow_momentum: true }, 1, 2450.0),
    ] {
        let (r, _) = ratio(&s, f, nd, -4.0, 1e-5, opts);
        assert!((r - 1.0).abs() < RATIO_TOL_AT_1E_5, "{opts:?}: ratio {r}");
        // The option matters: the default linear W is further away.
        let mode = Mode::new(f, nd, -4.0 * L, 1e-5, None).unwrap();
        let with = s.evaluate(&mode, Barotropy::HigherOrder, opts).unwrap().work_per_cycle;
        let without = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
        assert!((with / without - 1.0).abs() > 10.0 * RATIO_TOL_AT_1E_5, "{opts:?} changes W by too little to test");
    }
}

#[test]
fn cv_and_isothermal_do_not_match_at_low_omega() {
    let s = seal();
    for (f, r_over_l) in [(22.0, -4.0), (110.0, 2.0)] {
        let mode = Mode::new(f, 0, r_over_l * L, 1e-5, None).unwrap();
        let nl = simulate(&s, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
        let cv = s.evaluate(&mode, Barotropy::Isentropic, Options::default()).unwrap().work_per_cycle;
        let iso = s.evaluate(&mode, Barotropy::Isothermal, Options::default()).unwrap().work_per_cycle;
        assert!((cv / nl - 1.0).abs() > 0.02, "f {f}: CV {cv} vs {nl}");
        assert!((iso / nl - 1.0).abs() > 1e-3, "f {f}: isothermal {iso} vs {nl}");
    }
}

#[test]
fn a_closing_gap_is_rubbing_not_nan() {
    let s = seal();
    // |θ (r + L/2)| ≥ H1 = 1e-4 m at r = 4L, Δθ = 3e-3.
    let mode = Mode::new(1000.0, 0, 4.0 * L, 3e-3, None).unwrap();
    match simulate(&s, &mode, &TransientSettings::default()) {
        Err(TransientError::Rubbing { fin: 1, .. }) => {}
        other => panic!("{other:?}"),
    }
    let bad = TransientSettings { points_per_wavelength: 7, ..TransientSettings::default() };
    let mode = Mode::new(1000.0, 2, L, 1e-5, None).unwrap();
    assert!(matches!(simulate(&s, &mode, &bad), Err(TransientError::Param(_))));
}

#[test]
fn a_high_nd_is_refused_before_it_runs_for_minutes() {
    let s = seal();
    // Steps per period = 1.2 a_c k_max T/2.5 with k_max = 32 ND/(2R):
    // ND = 10 000 at 2450 Hz asks for ~9e4 steps, above the default 2e4.
    let mode = Mode::new(2450.0, 10_000, L, 1e-5, None).unwrap();
    match simulate(&s, &mode, &TransientSettings::default()) {
        Err(TransientError::TooManySteps { nd: 10_000, steps, limit: 20_000 }) => {
            let a_c = (1.4f64 * 287.05 * 300.0).sqrt();
            let expected = 1.2 * a_c * (32.0 * 10_000.0 / (2.0 * 0.12)) / 2450.0 / 2.5;
            assert!((steps as f64 - expected).abs() <= 1.0, "{steps} vs {expected}");
        }
        other => panic!("{other:?}"),
    }
    // A limit below steps_per_period is itself refused.
    let bad = TransientSettings { max_steps_per_period: 100, ..TransientSettings::default() };
    match simulate(&s, &mode, &bad) {
        Err(TransientError::Param(p)) => assert_eq!(p.name, "max_steps_per_period"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn chained_cavities_converge_to_the_n_fin_linear_work() {
    use seal_linear::{Labyrinth, MultiGeometry};
    let gas = seal_flow::Gas::new(1.4, 287.05).unwrap();
    let op = seal_flow::OperatingPoint::new(3e5, 300.0, 1e5).unwrap();
    let geo = MultiGeometry::new(0.12, L, vec![5e-3; 3], vec![1e-4; 4]).unwrap();
    let lab = Labyrinth::new(gas, op, geo).unwrap();
    let mut cv_off = Vec::new();
    for (f, r_over_l, opts) in [
        (245.0, 2.0, Options::default()),
        (2450.0, -3.0, Options::default()),
        (245.0, -1.0, Options { exit_temperature: true, throughflow_momentum: false }),
    ] {
        let mode = Mode::new(f, 0, r_over_l * L, 1e-5, None).unwrap();
        let settings = TransientSettings { exit_temperature: opts.exit_temperature, ..TransientSettings::default() };
        let nl = seal_transient::simulate_multi(&lab, &mode, &settings).unwrap().work_per_cycle;
        let lin = lab.evaluate(&mode, Barotropy::HigherOrder, opts).unwrap().work_per_cycle;
        assert!((nl / lin - 1.0).abs() < CHAINED_RATIO_TOL, "f {f} r/L {r_over_l}: {nl} vs {lin}");
        let cv = lab.evaluate(&mode, Barotropy::Isentropic, opts).unwrap().work_per_cycle;
        cv_off.push((cv / nl - 1.0).abs());
    }
    // docs/theory.md §8: the CV model is off by 1.1-3.6 % on these cases.
    let (lo, hi) = cv_off.iter().fold((f64::INFINITY, 0.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
    assert!((lo - 0.011).abs() < 5e-4 && (hi - 0.036).abs() < 5e-4, "CV off by {cv_off:?}");
    // N = 2 through the chained path equals the two-fin simulation.
    let two = seal();
    let multi2 = Labyrinth::new_general(
        seal_flow::Gas::new(1.4, 287.05).unwrap(),
        seal_flow::OperatingPoint::new(2e5, 300.0, 1e5).unwrap(),
        MultiGeometry::new(0.12, L, vec![5e-3], vec![1e-4, 1e-4]).unwrap(),
    )
    .unwrap();
    let mode = Mode::new(245.0, 0, 2.0 * L, 1e-5, None).unwrap();
    let a = simulate(&two, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
    let b = seal_transient::simulate_multi(&multi2, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
    assert!((a / b - 1.0).abs() < 1e-9, "{a} vs {b}");
}

#[test]
fn chained_cavities_with_a_general_shape_match_the_linear_work() {
    // docs/theory.md §10: four fins at ND 0 with complex shapes (phase lags
    // between fins), stable and unstable: W/Δq² of the chained nonlinear
    // equations equals the linear W to 1e-6 at Δq = 1e-5.
    use approx::assert_relative_eq;
    use seal_flow::{Gas, OperatingPoint};
    use seal_linear::{GeneralShape, Labyrinth, MultiGeometry, c64};
    let geo = MultiGeometry::new(0.12, L, vec![5e-3; 3], vec![1e-4; 4]).unwrap();
    let seal =
        Labyrinth::new(Gas::new(1.4, 287.0).unwrap(), OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), geo).unwrap();
    let c = c64::new;
    let shapes = [
        // The theory manual's reference shape: W/Δq² = −0.78125422 J at 1200 Hz.
        GeneralShape::new(
            vec![c(1e-3, 0.0), c(8e-4, 1e-4), c(6e-4, 2e-4), c(4e-4, 0.0)],
            vec![c(4e-6, 0.0), c(3e-6, 1e-6), c(2e-6, -1e-6)],
        )
        .unwrap(),
        // Gaps opening where the cavities shrink: the gas feeds the vibration.
        GeneralShape::new(
            vec![c(-2e-4, 0.0), c(-1e-4, 5e-5), c(3e-4, 1e-4), c(6e-4, 0.0)],
            vec![c(4e-6, 0.0), c(2e-6, 0.0), c(-1e-6, 5e-7)],
        )
        .unwrap(),
    ];
    let mut signs = Vec::new();
    for shape in shapes {
        let mode = Mode::general(1200.0, 0, shape, 1e-5, None).unwrap();
        let lin = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
        let non = seal_transient::simulate_multi(&seal, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
        assert!((non / lin - 1.0).abs() < CHAINED_RATIO_TOL, "{non} vs {lin}");
        signs.push(lin.signum());
    }
    assert_relative_eq!(
        seal.evaluate(
            &Mode::general(
                1200.0,
                0,
                GeneralShape::new(
                    vec![c(1e-3, 0.0), c(8e-4, 1e-4), c(6e-4, 2e-4), c(4e-4, 0.0)],
                    vec![c(4e-6, 0.0), c(3e-6, 1e-6), c(2e-6, -1e-6)],
                )
                .unwrap(),
                1.0,
                None
            )
            .unwrap(),
            Barotropy::HigherOrder,
            Options::default()
        )
        .unwrap()
        .work_per_cycle,
        -0.78125422,
        max_relative = 2e-7
    );
    assert_eq!(signs, vec![-1.0, 1.0], "one stable and one unstable shape");
}
