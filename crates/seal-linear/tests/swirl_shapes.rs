//! Cavity swirl (docs/theory.md §9) and general mode shapes (§10): the
//! reference values of the theory manual, the block solve against the dense
//! faer LU, and the identities the physics demands.

use approx::assert_relative_eq;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, GeneralShape, Labyrinth, Mode, MultiGeometry, Options, Verdict, c64};

/// Reference values are quoted to 7 significant figures.
const REF_RTOL: f64 = 2e-7;
/// Two exact paths to the same solution agree to rounding.
const SAME_RTOL: f64 = 1e-12;

const ALL_OPTIONS: [Options; 4] = [
    Options { exit_temperature: false, throughflow_momentum: false },
    Options { exit_temperature: true, throughflow_momentum: false },
    Options { exit_temperature: false, throughflow_momentum: true },
    Options { exit_temperature: true, throughflow_momentum: true },
];

/// The theory manual's §9 and §10 reference values were computed with
/// R_g = 287.0 J/(kg K) (the case files' default is 287.05, which moves them
/// by about 2.5e-4 relative; checked when this test was written).
fn air() -> Gas {
    Gas::new(1.4, 287.0).unwrap()
}

/// The paper's two-fin seal (the closed form inside the labyrinth's solve).
fn default_seal() -> Labyrinth {
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
    Labyrinth::new(air(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap(), geo).unwrap()
}

fn w(seal: &Labyrinth, mode: &Mode) -> f64 {
    seal.evaluate(mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle
}

#[test]
fn the_theory_manual_swirl_reference_values_hold() {
    // docs/theory.md §9: ND 6 of the default seal, r = L/2, 2450 Hz, W per unit Δθ².
    let seal = default_seal();
    let mode = Mode::new(2450.0, 6, 7.9e-3 / 2.0, 1.0, None).unwrap();
    assert_relative_eq!(w(&seal, &mode), 104.0554, max_relative = REF_RTOL);
    assert_relative_eq!(w(&seal.clone().with_uniform_swirl(100.0).unwrap(), &mode), 34.37979, max_relative = REF_RTOL);
    assert_relative_eq!(
        w(&seal.clone().with_uniform_swirl(-100.0).unwrap(), &mode),
        -118.7932,
        max_relative = REF_RTOL
    );
    assert_relative_eq!(w(&seal.clone().with_uniform_swirl(300.0).unwrap(), &mode), 0.8689949, max_relative = REF_RTOL);
    let frozen = 2.0 * std::f64::consts::PI * 2450.0 * 0.12 / 6.0;
    assert_relative_eq!(frozen, 307.876, max_relative = 2e-6);
    let at_frozen = seal
        .clone()
        .with_uniform_swirl(frozen)
        .unwrap()
        .evaluate(&mode, Barotropy::HigherOrder, Options::default())
        .unwrap();
    assert!(at_frozen.work_per_cycle.abs() < 1e-12 * at_frozen.work_scale, "{}", at_frozen.work_per_cycle);
    assert_eq!(at_frozen.verdict, Verdict::Neutral);
    let d = seal.clone().with_uniform_swirl(100.0).unwrap().groups(&mode).unwrap().doppler;
    assert_relative_eq!(d, 0.6752, max_relative = 1e-4);
}

#[test]
fn a_backward_wave_with_reversed_swirl_is_the_same_mode() {
    let seal = default_seal();
    for opts in ALL_OPTIONS {
        for u in [-250.0, -40.0, 0.0, 65.0, 180.0] {
            let fwd = Mode::new(2450.0, 6, 3.95e-3, 1.0, None).unwrap();
            let bwd = fwd.with_nodal_diameter(-6);
            let a = seal.clone().with_uniform_swirl(u).unwrap().evaluate(&fwd, Barotropy::HigherOrder, opts).unwrap();
            let b = seal.clone().with_uniform_swirl(-u).unwrap().evaluate(&bwd, Barotropy::HigherOrder, opts).unwrap();
            assert_relative_eq!(a.work_per_cycle, b.work_per_cycle, max_relative = SAME_RTOL);
        }
    }
}

#[test]
fn swirl_leaves_an_axisymmetric_mode_alone_and_overtaking_flips_the_sign() {
    let seal = default_seal();
    let nd0 = Mode::new(2450.0, 0, 3.95e-3, 1.0, None).unwrap();
    assert_eq!(w(&seal, &nd0), w(&seal.clone().with_uniform_swirl(150.0).unwrap(), &nd0));
    // Beyond the frozen swirl the gas overtakes the wave: ω_f < 0.
    let nd6 = Mode::new(2450.0, 6, 3.95e-3, 1.0, None).unwrap();
    assert!(w(&seal, &nd6) > 0.0 && w(&seal.clone().with_uniform_swirl(400.0).unwrap(), &nd6) < 0.0);
}

#[test]
fn the_critical_swirl_contains_the_frozen_wave_and_brackets_sign_changes() {
    let seal = default_seal();
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1.0, None).unwrap();
    let roots = seal.critical_swirl(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let frozen = mode.omega() * 0.12 / 6.0;
    assert!(roots.iter().any(|u| (u - frozen).abs() < 1e-9 * frozen), "{roots:?}");
    assert!(roots.windows(2).all(|p| p[0] < p[1]));
    for &u in &roots {
        let wu = |du: f64| w(&seal.clone().with_uniform_swirl(u + du).unwrap(), &mode);
        assert!(wu(-0.5) * wu(0.5) < 0.0, "no sign change at {u}");
    }
    // Between the roots the sign of W is constant: check one point per gap.
    let mut edges = vec![-2.0 * seal.a_c()];
    edges.extend(&roots);
    edges.push(2.0 * seal.a_c());
    let mut last = 0.0f64;
    for pair in edges.windows(2) {
        let mid = 0.5 * (pair[0] + pair[1]);
        let s = w(&seal.clone().with_uniform_swirl(mid).unwrap(), &mode).signum();
        assert!(last != s, "two gaps in a row with sign {s}");
        last = s;
    }
}

/// N fins through the N-fin march and block solve (N = 2 included: not the
/// two-fin fast path).
fn multi(n: usize, p0: f64) -> Labyrinth {
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).unwrap();
    Labyrinth::new_general(air(), OperatingPoint::new(p0, 300.0, 1e5).unwrap(), geo).unwrap()
}

#[test]
fn two_fins_equal_the_n_fin_solver_with_swirl_and_every_option() {
    let two = default_seal();
    let n2 = multi(2, 2e5);
    for opts in ALL_OPTIONS {
        for b in Barotropy::ALL {
            for (nd, u) in [(0, 0.0), (3, 120.0), (-5, 60.0), (8, -200.0)] {
                let mode = Mode::new(2450.0, nd, -2.0e-3, 1e-3, Some(0.02)).unwrap();
                let a = two.clone().with_uniform_swirl(u).unwrap().evaluate(&mode, b, opts).unwrap();
                let m = n2.clone().with_swirl(vec![u]).unwrap().evaluate(&mode, b, opts).unwrap();
                assert_relative_eq!(a.work_per_cycle, m.work_per_cycle, max_relative = 1e-13);
                assert_relative_eq!(a.damping_ratio.unwrap(), m.damping_ratio.unwrap(), max_relative = 1e-13);
            }
        }
    }
}

#[test]
fn the_block_solve_equals_the_dense_lu_with_swirl_per_cavity() {
    let seal = multi(10, 6e5).with_swirl((0..9).map(|k| 40.0 + 7.0 * k as f64).collect()).unwrap();
    for opts in ALL_OPTIONS {
        for b in Barotropy::ALL {
            for nd in [0, 2, -7, 15] {
                let mode = Mode::new(1800.0, nd, 0.01, 1e-3, None).unwrap();
                let blk = seal.evaluate(&mode, b, opts).unwrap();
                let dense = seal.evaluate_dense(&mode, b, opts).unwrap();
                // The block solve's backward error is its certificate's
                // bound (docs/theory.md §8); the dense LU's is measured.
                assert!(blk.residual <= seal_linear::RESIDUAL_TOL, "{}", blk.residual);
                assert!(dense.residual < 1e-14, "{}", dense.residual);
                for (x, y) in blk.cavity_work.iter().zip(&dense.cavity_work) {
                    assert!((x - y).abs() <= SAME_RTOL * blk.work_scale, "{x} vs {y}");
                }
            }
        }
    }
}

#[test]
fn uniform_swirl_on_n_fins_is_the_frame_change_of_the_whole_labyrinth() {
    // With every U_k = U the rows are those of U = 0 at Ω_f = Ω ω_f/ω and
    // σ_f = σ ω/ω_f: a mode at frequency f with swirl U equals, up to the
    // factor ω/ω_f in the forcing's time derivative, the gas-frame problem.
    // The checkable consequence: the work vanishes where ω_f = 0 and the
    // response is conjugate for ω_f → −ω_f (backward wave, reversed swirl).
    let seal = multi(5, 4e5);
    let mode = Mode::new(1500.0, 4, 0.004, 1.0, None).unwrap();
    let frozen = mode.omega() * 0.12 / 4.0;
    let r = seal
        .clone()
        .with_swirl(vec![frozen; 4])
        .unwrap()
        .evaluate(&mode, Barotropy::HigherOrder, Options::default())
        .unwrap();
    assert!(r.work_per_cycle.abs() < 1e-12 * r.work_scale);
    assert!(r.response.iter().all(|x| x[0].norm() < 1e-13), "P = 0 where the wave is frozen");
    let fwd = seal
        .clone()
        .with_swirl(vec![90.0; 4])
        .unwrap()
        .evaluate(&mode, Barotropy::HigherOrder, Options::default())
        .unwrap();
    let bwd = seal
        .with_swirl(vec![-90.0; 4])
        .unwrap()
        .evaluate(&mode.with_nodal_diameter(-4), Barotropy::HigherOrder, Options::default())
        .unwrap();
    for (a, b) in fwd.response.iter().zip(&bwd.response) {
        assert!((a[0] - b[0]).norm() < 1e-13 * a[0].norm());
    }
}

fn c(re: f64, im: f64) -> c64 {
    c64::new(re, im)
}

#[test]
fn the_theory_manual_general_shape_reference_values_hold() {
    // docs/theory.md §10, W per unit Δq², J.
    let two = default_seal();
    let shape = GeneralShape::new(vec![c(1e-3, 0.0), c(5e-4, 2e-4)], vec![c(3e-6, -1e-6)]).unwrap();
    let m0 = Mode::general(2450.0, 0, shape.clone(), 1.0, None).unwrap();
    let m3 = Mode::general(2450.0, 3, shape, 1.0, None).unwrap();
    assert_relative_eq!(w(&two, &m0), -0.31322453, max_relative = REF_RTOL);
    assert_relative_eq!(w(&two, &m3), -0.46317092, max_relative = REF_RTOL);
    let four = multi(4, 3e5);
    let shape = GeneralShape::new(
        vec![c(1e-3, 0.0), c(8e-4, 1e-4), c(6e-4, 2e-4), c(4e-4, 0.0)],
        vec![c(4e-6, 0.0), c(3e-6, 1e-6), c(2e-6, -1e-6)],
    )
    .unwrap();
    let ev = |nd| {
        four.evaluate(
            &Mode::general(1200.0, nd, shape.clone(), 1.0, None).unwrap(),
            Barotropy::HigherOrder,
            Options::default(),
        )
        .unwrap()
        .work_per_cycle
    };
    assert_relative_eq!(ev(0), -0.78125422, max_relative = REF_RTOL);
    assert_relative_eq!(ev(4), 0.37008743, max_relative = REF_RTOL);
}

#[test]
fn torsion_through_the_general_path_equals_the_torsion_path() {
    let two = default_seal();
    let l = 7.9e-3;
    for opts in ALL_OPTIONS {
        for b in Barotropy::ALL {
            for (nd, u, r) in [(0, 0.0, 0.5 * l), (4, 80.0, -1.3 * l), (-9, -30.0, 3.0 * l)] {
                let s = two.clone().with_uniform_swirl(u).unwrap();
                let t = Mode::new(2450.0, nd, r, 1e-3, Some(0.03)).unwrap();
                let shape =
                    GeneralShape::new(vec![c(r + 0.5 * l, 0.0), c(r - 0.5 * l, 0.0)], vec![c(l * r, 0.0)]).unwrap();
                let g = Mode::general(2450.0, nd, shape, 1e-3, Some(0.03)).unwrap();
                let (a, bb) = (s.evaluate(&t, b, opts).unwrap(), s.evaluate(&g, b, opts).unwrap());
                // The two solves (the closed 3×3 elimination and the labyrinth
                // rows' structured elimination) agree on P to 1e-13 relative;
                // W = k Im P with the work scale k (per unit |P|), so W agrees
                // to 1e-13 k |P|.
                let p = a.response[0][0].norm();
                assert!(
                    (a.response[0][0] - bb.response[0][0]).norm() <= 1e-13 * p,
                    "{opts:?} {b:?} {nd}: {a:?} {bb:?}"
                );
                assert!(
                    (a.work_per_cycle - bb.work_per_cycle).abs() <= 1e-13 * a.work_scale * p,
                    "{opts:?} {b:?} {nd}: {} vs {}",
                    a.work_per_cycle,
                    bb.work_per_cycle
                );
                assert_relative_eq!(a.damping_ratio.unwrap(), bb.damping_ratio.unwrap(), max_relative = 1e-12);
            }
        }
    }
    let four = multi(4, 3e5).with_swirl(vec![50.0, 60.0, 70.0]).unwrap();
    let r = 0.004;
    let geo = four.geometry();
    let shape = GeneralShape::new(
        (1..=4).map(|j| c(r - geo.fin_position(j), 0.0)).collect(),
        (1..=3).map(|k| c(l * (r - geo.cavity_midpoint(k)), 0.0)).collect(),
    )
    .unwrap();
    for opts in ALL_OPTIONS {
        let t = four.evaluate(&Mode::new(1200.0, 3, r, 1e-3, None).unwrap(), Barotropy::HigherOrder, opts).unwrap();
        let g = four
            .evaluate(&Mode::general(1200.0, 3, shape.clone(), 1e-3, None).unwrap(), Barotropy::HigherOrder, opts)
            .unwrap();
        assert!((t.work_per_cycle - g.work_per_cycle).abs() <= 1e-13 * t.work_scale);
    }
}

#[test]
fn a_radial_translation_matches_the_hand_derivation() {
    // δH_j = δ, δA = Lδ on two equal gaps H: ã1 = ã2 = δ/H, so the gap
    // forcing cancels (F_a = 0) and only the volume forcing F_v = δ/s acts:
    // the HO system with F_a = 0 at ND 0 gives, from rows 1–2,
    // P = −iγΩ F_v (1 + iΩ)... solved here directly: h′P + iγΩ Rh = −iγΩ F_v,
    // (1 + iΩ)P = (1 + iγΩ) Rh ⇒ P = −iγΩ F_v / (h′ + iγΩ (1 + iΩ)/(1 + iγΩ)).
    let two = default_seal();
    let delta = 1.0;
    let shape = GeneralShape::new(vec![c(delta, 0.0), c(delta, 0.0)], vec![c(7.9e-3 * delta, 0.0)]).unwrap();
    let mode = Mode::general(2450.0, 0, shape, 1.0, None).unwrap();
    let r = two.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let g = two.groups(&mode).unwrap();
    let (o, gam, h) = (g.omega, 1.4, two.h_primes()[0]);
    let i = c(0.0, 1.0);
    let fv = delta / 5e-3;
    let p = -i * (gam * o * fv) / (h + i * (gam * o) * (1.0 + i * o) / (1.0 + i * (gam * o)));
    assert!((r.response[0][0] - p).norm() < 1e-13 * p.norm());
    let hand = 2.0 * std::f64::consts::PI.powi(2) * 0.12 * two.cavity_pressures()[0] * 7.9e-3 * delta * p.im;
    assert_relative_eq!(r.work_per_cycle, hand, max_relative = 1e-13);
    assert!(r.work_per_cycle < 0.0, "a pure breathing of the cavity is damped");
}

#[test]
fn a_common_phase_of_the_shape_leaves_the_work_unchanged() {
    let four = multi(4, 3e5).with_swirl(vec![30.0, 45.0, 55.0]).unwrap();
    let shape = GeneralShape::new(
        vec![c(1e-3, 0.0), c(8e-4, 1e-4), c(6e-4, 2e-4), c(4e-4, 0.0)],
        vec![c(4e-6, 0.0), c(3e-6, 1e-6), c(2e-6, -1e-6)],
    )
    .unwrap();
    for phi in [0.3, 1.7, -2.9] {
        for nd in [0, 4, -6] {
            let a = four
                .evaluate(
                    &Mode::general(1200.0, nd, shape.clone(), 1.0, None).unwrap(),
                    Barotropy::HigherOrder,
                    Options::default(),
                )
                .unwrap();
            let b = four
                .evaluate(
                    &Mode::general(1200.0, nd, shape.rotated(phi), 1.0, None).unwrap(),
                    Barotropy::HigherOrder,
                    Options::default(),
                )
                .unwrap();
            assert!((a.work_per_cycle - b.work_per_cycle).abs() <= 1e-13 * a.work_scale);
        }
    }
}

#[test]
fn bad_shapes_are_refused_with_the_field_named() {
    let name = |e: seal_linear::LinearError| match e {
        seal_linear::LinearError::Param(p) => p.name,
        other => panic!("{other}"),
    };
    assert_eq!(name(GeneralShape::new(vec![c(1.0, 0.0)], vec![]).unwrap_err()), "gap_change");
    assert_eq!(name(GeneralShape::new(vec![c(1.0, 0.0); 3], vec![c(1.0, 0.0)]).unwrap_err()), "area_change");
    assert_eq!(name(GeneralShape::new(vec![c(0.0, 0.0); 2], vec![c(0.0, 0.0)]).unwrap_err()), "gap_change");
    assert_eq!(name(GeneralShape::new(vec![c(f64::NAN, 0.0); 2], vec![c(0.0, 0.0)]).unwrap_err()), "gap_change");
    let three_fin = GeneralShape::new(vec![c(1e-3, 0.0); 3], vec![c(1e-6, 0.0); 2]).unwrap();
    let m = Mode::general(100.0, 1, three_fin, 1e-3, None).unwrap();
    assert_eq!(
        name(default_seal().evaluate(&m, Barotropy::HigherOrder, Options::default()).unwrap_err()),
        "gap_change"
    );
    assert_eq!(name(multi(4, 3e5).evaluate(&m, Barotropy::HigherOrder, Options::default()).unwrap_err()), "gap_change");
    assert_eq!(name(multi(4, 3e5).with_swirl(vec![1.0]).unwrap_err()), "swirl");
    assert_eq!(name(default_seal().with_uniform_swirl(f64::INFINITY).unwrap_err()), "swirl");
}

#[test]
fn ten_thousand_fins_solve_in_linear_storage() {
    let n = 10_000;
    let geo = MultiGeometry::new(0.2, 5e-3, vec![4e-3; n - 1], vec![1e-4; n]).unwrap();
    let seal = Labyrinth::new(air(), OperatingPoint::new(1e7, 300.0, 1e5).unwrap(), geo).unwrap();
    let r = seal
        .evaluate(&Mode::new(500.0, 3, 0.0, 1e-6, None).unwrap(), Barotropy::HigherOrder, Options::default())
        .unwrap();
    assert!(r.work_per_cycle.is_finite() && r.residual < 1e-12);
    assert_eq!(r.cavity_work.len(), n - 1);
}

#[test]
fn the_damping_ratio_and_verdict_do_not_depend_on_the_amplitude_even_when_w_underflows() {
    // Δq = 1e-300 once gave ζ = 0/0 = NaN (found by the CLI fuzz test).
    let four = multi(4, 3e5);
    let two = default_seal();
    for dq in [1e-3, 1e-200, 1e-300] {
        let m = Mode::new(1200.0, 3, 0.004, dq, Some(0.05)).unwrap();
        let a = four.evaluate(&m, Barotropy::HigherOrder, Options::default()).unwrap();
        let b = two.evaluate(&m, Barotropy::HigherOrder, Options::default()).unwrap();
        let m0 = Mode::new(1200.0, 3, 0.004, 1e-3, Some(0.05)).unwrap();
        let (a0, b0) = (
            four.evaluate(&m0, Barotropy::HigherOrder, Options::default()).unwrap(),
            two.evaluate(&m0, Barotropy::HigherOrder, Options::default()).unwrap(),
        );
        assert_relative_eq!(a.damping_ratio.unwrap(), a0.damping_ratio.unwrap(), max_relative = 1e-15);
        assert_relative_eq!(b.damping_ratio.unwrap(), b0.damping_ratio.unwrap(), max_relative = 1e-15);
        assert_eq!((a.verdict, b.verdict), (a0.verdict, b0.verdict));
        assert_ne!(a.verdict, Verdict::Neutral);
    }
}

#[test]
fn uniform_swirl_is_the_still_labyrinth_at_the_doppler_shifted_frequency() {
    // docs/theory.md §9: with every U_k = U the rows are those of U = 0 at
    // ω_f = ω − ND U/R (Ω_f σ_f = Ω σ), so W(f, U) = W(f_f, 0) for f_f > 0,
    // and, for f_f < 0, the conjugate system: W(f, U) = −W(|f_f|, 0) of the
    // conjugate shape (time reversal turns phase leads into lags). Four fins,
    // every option and barotropy, with a general shape.
    let still = multi(4, 3e5);
    let shape = GeneralShape::new(
        vec![c(1e-3, 0.0), c(8e-4, 1e-4), c(6e-4, 2e-4), c(4e-4, 0.0)],
        vec![c(4e-6, 0.0), c(3e-6, 1e-6), c(2e-6, -1e-6)],
    )
    .unwrap();
    let (f, nd) = (1500.0, 5);
    let omega = 2.0 * std::f64::consts::PI * f;
    for opts in ALL_OPTIONS {
        for b in Barotropy::ALL {
            for u in [-120.0, 60.0, 200.0, 400.0] {
                let ff = f * (1.0 - f64::from(nd) * u / (omega * 0.12));
                let swirled = still.clone().with_swirl(vec![u; 3]).unwrap();
                let w = swirled.evaluate(&Mode::general(f, nd, shape.clone(), 1.0, None).unwrap(), b, opts).unwrap();
                let seen = if ff > 0.0 {
                    shape.clone()
                } else {
                    GeneralShape::new(
                        shape.gap_change().iter().map(|z| z.conj()).collect(),
                        shape.area_change().iter().map(|z| z.conj()).collect(),
                    )
                    .unwrap()
                };
                let frame = still.evaluate(&Mode::general(ff.abs(), nd, seen, 1.0, None).unwrap(), b, opts).unwrap();
                let expect = frame.work_per_cycle * ff.signum();
                assert!(
                    (w.work_per_cycle - expect).abs() <= 1e-12 * w.work_scale,
                    "U = {u}, {b:?}, {opts:?}: {} vs {expect}",
                    w.work_per_cycle
                );
            }
        }
    }
}

#[test]
fn the_frozen_wave_on_n_fins_takes_the_pivoted_path_and_matches_the_dense_lu() {
    // At U = ωR/ND in every cavity the wave is frozen in the gas (d_k = 0):
    // without the through-flow exchange the momentum row's V pivot vanishes,
    // so the structured elimination hands over to partial pivoting. Both
    // must agree with the dense faer LU, and W vanishes (docs/theory.md §9).
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-3, None).unwrap();
    let frozen = mode.omega() * 0.12 / 6.0;
    for (u, opts) in [(frozen, ALL_OPTIONS[0]), (frozen, ALL_OPTIONS[2]), (0.7 * frozen, ALL_OPTIONS[0])] {
        let four = multi(4, 3e5).with_swirl(vec![u; 3]).unwrap();
        for b in Barotropy::ALL {
            let fast = four.evaluate(&mode, b, opts).unwrap();
            let dense = four.evaluate_dense(&mode, b, opts).unwrap();
            let scale = fast.work_scale * fast.response.iter().map(|x| x[0].norm()).fold(1.0, f64::max);
            assert!((fast.work_per_cycle - dense.work_per_cycle).abs() <= 1e-12 * scale, "{b:?} {opts:?} U {u}");
            for (x, y) in fast.response.iter().zip(&dense.response) {
                for (p, q) in x.iter().zip(y) {
                    assert!((p - q).norm() <= 1e-12 * (1.0 + q.norm()), "{b:?} {opts:?}: {x:?} vs {y:?}");
                }
            }
            if u == frozen {
                assert!(fast.work_per_cycle.abs() <= 1e-12 * scale, "{b:?} {opts:?}: W = {}", fast.work_per_cycle);
            }
        }
    }
}
