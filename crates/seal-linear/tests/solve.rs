//! The direct solve: against its residual, the closed forms of
//! seal-analytic, independent scalar eliminations of the options, and the
//! dimensional work per cycle against Eq. 33.

use approx::assert_relative_eq;
use num_complex::Complex64 as C;
use proptest::prelude::*;
use seal_analytic as an;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::*;

/// Agreement required between the closed forms and the solve.
const CLOSED_FORM_RTOL: f64 = 1e-10;
/// Agreement required between the faer and nalgebra solves.
const SOLVER_RTOL: f64 = 1e-13;

/// A backward-stable solve has a forward error up to about κ(A)·u; near an
/// acoustic resonance at large Ω the 3×3 system is ill-conditioned (the two
/// O(Ω) terms of row 1 cancel to O(1)), so a comparison's tolerance is the
/// larger of its stated value and this many units of κ(A)·u.
const CONDITION_FACTOR: f64 = 8.0;

/// The infinity-norm condition number of the system matrix.
fn condition(p: &SystemParams) -> f64 {
    let (a, _) = p.assemble();
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let inv = m.try_inverse().unwrap();
    let norm =
        |m: &nalgebra::Matrix3<C>| (0..3).map(|i| (0..3).map(|j| m[(i, j)].norm()).sum::<f64>()).fold(0.0, f64::max);
    norm(&m) * norm(&inv)
}

/// The allowed absolute error in P: `rtol`·|P|, or the forward-error bound
/// κ(A)·u·‖x‖∞ of a backward-stable solve if larger (‖x‖∞ includes V = −σP,
/// which dominates for large σ).
fn allowed(rtol: f64, p: &SystemParams, x: &Response) -> f64 {
    let xn = x.p.norm().max(x.rh.norm()).max(x.v.norm());
    (rtol * x.p.norm()).max(CONDITION_FACTOR * f64::EPSILON * condition(p) * xn)
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn closed_form(b: Barotropy, o: f64, s: f64, e: f64, h: f64, g: f64) -> (f64, f64) {
    match b {
        Barotropy::HigherOrder => (an::p_hat_s_exact(o, s, e, h, g), an::p_hat_c_exact(o, s, e, h, g)),
        Barotropy::Isentropic => (an::p_hat_s_cv(o, s, e, h), an::p_hat_c_cv(o, s, e, h)),
        Barotropy::Isothermal => (an::p_hat_s_isothermal(o, s, e, h, g), an::p_hat_c_isothermal(o, s, e, h, g)),
    }
}

fn barotropies() -> impl Strategy<Value = Barotropy> {
    prop::sample::select(Barotropy::ALL.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, rng_seed: proptest::test_runner::RngSeed::Fixed(0x005e_a111), ..ProptestConfig::default() })]

    #[test]
    fn solve_equals_closed_forms(
        b in barotropies(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-3, 1e3),
        h in 1.0f64..100.0, f_a in prop_oneof![-50.0f64..-0.1, 0.1f64..50.0], f_v in -20.0f64..20.0,
        sigma in prop_oneof![Just(0.0), log_uniform(1e-2, 1e2)],
    ) {
        let p = SystemParams::from_forcing(omega, sigma, f_a, f_v, h, gamma, b, Options::default()).unwrap();
        let x = solve_faer(&p).unwrap();
        let p_hat = x.p_hat(&p).unwrap();
        let e = p.eh().unwrap();
        let (ps, pc) = closed_form(b, omega, sigma, e, h, gamma);
        let eps = p.epsilon().unwrap();
        let err = (p_hat - C::new(ps, pc)).norm() * eps.abs();
        prop_assert!(err <= allowed(CLOSED_FORM_RTOL, &p, &x), "P̂ {} vs {} {}", p_hat, ps, pc);
        prop_assert!(x.residual <= 1e-14);
        let n = solve_nalgebra(&p).unwrap();
        let t = allowed(SOLVER_RTOL, &p, &x);
        prop_assert!((n.p - x.p).norm() <= t, "P {} vs {}", n.p, x.p);
        let w = FaerWorkspace::new().solve(&p).unwrap();
        prop_assert!((w.p - x.p).norm() <= t);
        let f = solve_fixed(&p).unwrap();
        prop_assert!((f.p - x.p).norm() <= t, "fixed {} vs faer {}", f.p, x.p);
        prop_assert!((f.rh - x.rh).norm() <= allowed(SOLVER_RTOL, &p, &x).max(SOLVER_RTOL * x.rh.norm()));
    }

    #[test]
    fn options_match_an_independent_scalar_elimination(
        b in barotropies(), gamma in 1.01f64..=5.0 / 3.0, omega in log_uniform(1e-2, 1e2),
        h in 1.0f64..50.0, f_a in -5.0f64..5.0, f_v in -5.0f64..5.0, sigma in 0.0f64..3.0,
        exit_temperature: bool, throughflow_momentum: bool,
    ) {
        let opts = Options { exit_temperature, throughflow_momentum };
        let p = SystemParams::from_forcing(omega, sigma, f_a, f_v, h, gamma, b, opts).unwrap();
        let x = solve_faer(&p).unwrap();
        // Rh = βP from row 2, V = −σP/c3 from row 3, then row 1 for P.
        let i = C::new(0.0, 1.0);
        let beta = match b {
            Barotropy::HigherOrder => (1.0 + i * omega) / (1.0 + i * gamma * omega),
            Barotropy::Isentropic => C::new(1.0 / gamma, 0.0),
            Barotropy::Isothermal => C::new(1.0, 0.0),
        };
        let c3 = if throughflow_momentum { 1.0 - i / (gamma * omega) } else { C::new(1.0, 0.0) };
        let half = if exit_temperature { 0.5 } else { 0.0 };
        let lhs = (h - half) + (i * gamma * omega + half) * beta - i * omega * sigma * sigma / c3;
        let pp = (f_a - i * gamma * omega * f_v) / lhs;
        let tol = 1e-12 * pp.norm().max(1e-300);
        for (name, r) in [("faer", x), ("fixed", solve_fixed(&p).unwrap()), ("nalgebra", solve_nalgebra(&p).unwrap())] {
            prop_assert!((r.p - pp).norm() <= tol, "{name} {} vs {}", r.p, pp);
            prop_assert!((r.rh - beta * pp).norm() <= tol, "{name} Rh {}", r.rh);
            prop_assert!((r.v + sigma * pp / c3).norm() <= tol, "{name} V {}", r.v);
        }
    }
}

#[test]
fn well_conditioned_solves_agree_to_1e_13_without_allowance() {
    // Moderate Ω and σ away from resonance: κ is small and the stated
    // tolerances hold as they are.
    for (omega, sigma) in [(0.1, 0.0), (1.0, 0.5), (10.0, 0.2), (10.0, 3.0), (50.0, 0.0)] {
        for b in Barotropy::ALL {
            let p = SystemParams::from_hat(omega, sigma, -0.4, 2.87, 1.4, b, Options::default()).unwrap();
            assert!(condition(&p) < 1e3, "κ {}", condition(&p));
            let (x, n) = (solve_faer(&p).unwrap(), solve_nalgebra(&p).unwrap());
            assert!((x.p - n.p).norm() <= SOLVER_RTOL * x.p.norm());
            let f = solve_fixed(&p).unwrap();
            assert!((x.p - f.p).norm() <= SOLVER_RTOL * x.p.norm());
            let (ps, pc) = closed_form(b, omega, sigma, -0.4, 2.87, 1.4);
            let ph = x.p_hat(&p).unwrap();
            assert!((ph - C::new(ps, pc)).norm() <= 1e-13 * ps.hypot(pc));
        }
    }
}

#[test]
fn zero_nd_has_no_velocity_and_matches_the_printed_zero_nd_forms() {
    let p = SystemParams::from_hat(1.4, 0.0, -0.5, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
    let x = solve_faer(&p).unwrap();
    assert_eq!(x.v.norm(), 0.0);
    // Eq. 29 as printed is exact at σ = 0.
    assert_relative_eq!(x.p_hat(&p).unwrap().im, an::p_hat_c_eq29(1.4, 0.0, -0.5, 2.5, 1.4), max_relative = 1e-13);
}

#[test]
fn extreme_omega_and_sigma_solve_cleanly() {
    for omega in [1e-8, 1e-4, 1e4, 1e8] {
        for sigma in [0.0, 1e-6, 1.0, 1e3] {
            for b in Barotropy::ALL {
                let p = SystemParams::from_hat(omega, sigma, 0.3, 2.5, 1.4, b, Options::default()).unwrap();
                let x = solve_faer(&p).unwrap();
                let (ps, pc) = closed_form(b, omega, sigma, 0.3, 2.5, 1.4);
                let ph = x.p_hat(&p).unwrap();
                let err = (ph - C::new(ps, pc)).norm() * p.epsilon().unwrap();
                assert!(err <= allowed(CLOSED_FORM_RTOL, &p, &x), "Ω {omega} σ {sigma} {b:?} κ {}", condition(&p));
            }
        }
    }
}

#[test]
fn the_error_bound_covers_the_solve_up_to_resonance_at_large_omega() {
    // κ grows like Ω at St away from 1 and like Ω² at the acoustic
    // resonance (St = 1 here); the exact closed form is the reference. The
    // bound must cover the actual error wherever it is finite, and it must
    // vouch for six digits over the physical range Ω ≤ 1e3.
    for st in [1.0, 0.999, 0.5, 2.0] {
        for omega in [1e-2, 1e-1, 1.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7] {
            for b in Barotropy::ALL {
                let p = SystemParams::from_hat(omega, 1.0 / st, 0.1, 2.5, 1.4, b, Options::default()).unwrap();
                let x = solve_fixed(&p).unwrap();
                let kappa = condition_number(&p);
                let bound = x.p_error_bound(kappa);
                let (ps, pc) = closed_form(b, omega, 1.0 / st, 0.1, 2.5, 1.4);
                let exact = C::new(ps, pc) * p.epsilon().unwrap();
                let err = (x.p - exact).re.abs() + (x.p - exact).im.abs();
                // The closed form's own rounding, a few ulps of |P|.
                let closed_form_ulps = 16.0 * f64::EPSILON * exact.norm();
                assert!(err <= bound + closed_form_ulps, "St {st} Ω {omega} {b:?}: error {err:e} bound {bound:e}");
                if omega <= 1e3 {
                    assert!(bound <= 1e-6 * x.p.norm(), "St {st} Ω {omega} {b:?}: bound {bound:e}, κ {kappa:e}");
                }
                // |z| ≤ |Re z| + |Im z| ≤ √2 |z|: κ in these norms lies in
                // [κ, 2κ] of the modulus-norm κ of the reference inverse
                // (whose own rounding, ~κu, is the 5 % margin at Ω = 1e7).
                let k2 = condition(&p);
                assert!(kappa <= 2.0 * 1.05 * k2 && k2 <= 1.05 * kappa, "κ {kappa:e} vs {k2:e}");
            }
        }
    }
}

#[test]
fn the_tilde_form_is_well_defined_at_zero_gap_forcing() {
    let p =
        SystemParams::from_forcing(2.0, 0.5, 0.0, 1.0, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
    assert!(p.eh().is_none());
    let x = solve_faer(&p).unwrap();
    assert!(x.p_hat(&p).is_none());
    assert!(x.p.norm() > 0.0 && x.p.re.is_finite());
}

#[test]
fn invalid_system_inputs_are_named() {
    let e = SystemParams::from_forcing(0.0, 0.0, 1.0, 1.0, 2.5, 1.4, Barotropy::HigherOrder, Options::default())
        .unwrap_err();
    assert!(matches!(e, LinearError::Param(ref p) if p.name == "omega"), "{e:?}");
    let e = SystemParams::from_forcing(1.0, f64::NAN, 1.0, 1.0, 2.5, 1.4, Barotropy::HigherOrder, Options::default())
        .unwrap_err();
    assert!(matches!(e, LinearError::Param(ref p) if p.name == "sigma"), "{e:?}");
    let e = SystemParams::from_forcing(1.0, 0.0, f64::NAN, 1.0, 2.5, 1.4, Barotropy::HigherOrder, Options::default())
        .unwrap_err();
    assert!(matches!(e, LinearError::Param(ref p) if p.name == "f_a"), "{e:?}");
    // The accessor names the input here and in the steady state beneath.
    assert_eq!(e.param().map(|p| p.name), Some("f_a"));
    let gas = seal_flow::Gas::new(1.4, 287.0).unwrap();
    let op = seal_flow::OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    let geo = MultiGeometry::new(0.2, 8e-3, vec![5e-3], vec![1e-4, 1e-9]).unwrap();
    // Two fins at one radius: the two-fin closed form's names; the N-fin
    // march's through the general path.
    let e = Labyrinth::new(gas, op, geo.clone()).unwrap_err();
    assert!(matches!(e, LinearError::Flow(_)), "{e:?}");
    assert_eq!(e.param().map(|p| p.name), Some("gap_exit/gap_inlet"));
    let e = Labyrinth::new_general(gas, op, geo).unwrap_err();
    assert!(matches!(e, LinearError::Flow(_)), "{e:?}");
    assert_eq!(e.param().map(|p| p.name), Some("gaps (largest/smallest)"));
    let singular = LinearError::Singular { residual: f64::INFINITY };
    assert!(singular.param().is_none());
}

#[allow(deprecated)]
fn paper_seal(gap_exit_ratio: f64) -> Seal {
    // Fig. 10 proportions: L/s = 1.58, H/s = 0.02, π_T = 2.
    let s = 5e-3;
    let geometry = SealGeometry::new(0.3, 1.58 * s, s, 0.02 * s, 0.02 * s * gap_exit_ratio).unwrap();
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    Seal::new(gas, op, geometry).unwrap()
}

// The closed form's own numbers, through the deprecated two-fin types
// kept one release (`Labyrinth` takes the same closed form inside).
#[test]
#[allow(deprecated)]
fn dimensional_work_matches_eq_33_for_equal_gaps() {
    let seal = paper_seal(1.0);
    let g = seal.geometry();
    let (h, l) = (g.gap_inlet(), g.pitch());
    let hp = seal.steady().state.h_prime;
    for (r_over_l, nd) in [(0.5, 0), (0.5, 4), (-4.0, 6), (2.0, 1)] {
        let r = r_over_l * l;
        let mode = Mode::new(2000.0, nd, r, 1e-3, Some(0.01)).unwrap();
        let res = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
        let gr = res.groups;
        // Equal gaps: F_a = L/H, ẽh′ = γ h′ r H/(sL).
        assert_relative_eq!(gr.f_a, l / h, max_relative = 1e-14);
        assert_relative_eq!(gr.eh.unwrap(), 1.4 * hp * r * h / (g.height() * l), max_relative = 1e-14);
        let wt = res.w_tilde.unwrap();
        // The closed form gives the same W̃.
        let st = gr.st.unwrap_or(f64::INFINITY);
        let pt = an::evaluate(an::Model::HigherOrder, &an::Params::new(gr.omega, st, gr.eh.unwrap(), hp, 1.4).unwrap())
            .unwrap();
        assert_relative_eq!(wt, pt.w_tilde, max_relative = 1e-10);
        // Eq. 33: W = π p_c δ² S L W̃/(|r| H h′), δ = rΔθ.
        let delta = r * 1e-3;
        let eq33 = std::f64::consts::PI * seal.steady().p_c * delta * delta * g.surface() * l * wt / (r.abs() * h * hp);
        assert_relative_eq!(res.work_per_cycle, eq33, max_relative = 1e-12);
        assert_eq!(res.stable, wt < 0.0);
        // ζ = −W/(2π I ω² Δθ²).
        let w = 2.0 * std::f64::consts::PI * 2000.0;
        assert_relative_eq!(
            res.damping_ratio.unwrap(),
            -res.work_per_cycle / (2.0 * std::f64::consts::PI * 0.01 * w * w * 1e-6),
            max_relative = 1e-14
        );
    }
}

#[test]
#[allow(deprecated)]
fn fig10_seal_groups_by_hand() {
    let seal = paper_seal(1.0);
    let g = seal.geometry();
    let st = seal.steady();
    assert_relative_eq!(st.state.h_prime, 2.87191, max_relative = 5e-6);
    let mode = Mode::new(3000.0, 5, 0.5 * g.pitch(), 1e-3, None).unwrap();
    let gr = seal.groups(&mode);
    // ẽh′ at r/L = 0.5 is 0.040 (docs/theory.md §6).
    assert_relative_eq!(gr.eh.unwrap(), 0.040, max_relative = 0.01);
    let w = 2.0 * std::f64::consts::PI * 3000.0;
    let omega = w * st.rho_c * g.height() * g.pitch() / (1.4 * st.m_dot_per_length);
    assert_relative_eq!(gr.omega, omega, max_relative = 1e-14);
    // Ω = ω p_c V_s/(ṁ a_c²) is the same number (Eq. 14).
    assert_relative_eq!(
        gr.omega,
        w * st.p_c * g.height() * g.pitch() / (st.m_dot_per_length * st.a_c * st.a_c),
        max_relative = 1e-12
    );
    assert_relative_eq!(gr.st.unwrap(), w * 0.3 / (5.0 * st.a_c), max_relative = 1e-14);
    assert_relative_eq!(gr.k, gr.omega / gr.st.unwrap(), max_relative = 1e-12);
}

#[test]
#[allow(deprecated)]
fn unequal_gaps_flip_the_torsion_centre_sign_on_the_low_pressure_side() {
    // H2,eff < H1,eff: at r/L = 7 ẽh′ < 0 although r > 0 (the paper's Fig. 7c).
    let seal = paper_seal(0.8);
    let l = seal.geometry().pitch();
    let far = seal.groups(&Mode::new(2000.0, 0, 7.0 * l, 1e-3, None).unwrap());
    assert!(far.f_a < 0.0 && far.eh.unwrap() < 0.0, "{far:?}");
    let near = seal.groups(&Mode::new(2000.0, 0, 0.5 * l, 1e-3, None).unwrap());
    assert!(near.eh.unwrap() > 0.0);
    // The work still follows W = π S r p_c Δθ² Im(P), and W̃ has W's sign.
    for r_over_l in [0.5, 7.0, -3.0] {
        let res = seal
            .evaluate(
                &Mode::new(2000.0, 3, r_over_l * l, 1e-3, None).unwrap(),
                Barotropy::HigherOrder,
                Options::default(),
            )
            .unwrap();
        assert_eq!(res.w_tilde.unwrap() > 0.0, res.work_per_cycle > 0.0, "r/L {r_over_l}");
    }
    // F_a = 0 exactly between: ẽh′ undefined, W still defined.
    let g = seal.geometry();
    let r0 = -0.5 * l * (1.0 / g.gap_inlet() + 1.0 / g.gap_exit()) / (1.0 / g.gap_inlet() - 1.0 / g.gap_exit());
    assert!(g.gap_forcing(r0).abs() < 1e-9 * l / g.gap_inlet());
}

#[test]
#[allow(deprecated)]
fn invalid_mode_and_geometry_are_named() {
    let name = |e: LinearError| match e {
        LinearError::Param(p) => p.name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(SealGeometry::new(0.3, 0.0, 1.0, 1.0, 1.0).unwrap_err()), "pitch");
    assert_eq!(name(SealGeometry::new(0.3, 1.0, 1.0, -1.0, 1.0).unwrap_err()), "gap_inlet");
    assert_eq!(name(Mode::new(0.0, 1, 0.0, 1e-3, None).unwrap_err()), "frequency");
    assert_eq!(name(Mode::new(10.0, 1, f64::NAN, 1e-3, None).unwrap_err()), "torsion_centre");
    assert_eq!(name(Mode::new(10.0, 1, 0.0, 0.0, None).unwrap_err()), "amplitude");
    assert_eq!(name(Mode::new(10.0, 1, 0.0, 1e-3, Some(-1.0)).unwrap_err()), "modal_inertia");
}
