//! Reference values of docs/theory.md §1 and properties of the steady flow.

use approx::assert_relative_eq;
use proptest::prelude::*;
use seal_flow::{FlowError, Gas, OperatingPoint, Orifice, steady_seal, two_fin};

/// Tolerance for values quoted in docs/theory.md to 6 significant figures.
const QUOTED_6SF: f64 = 5e-6;

fn air() -> Orifice {
    Orifice::new(1.4).unwrap()
}

#[test]
fn orifice_constants_for_air() {
    let o = air();
    // π* = 1.2^3.5 and f_e = √1.4 · 1.2^(−3), by hand.
    assert_relative_eq!(o.pi_star(), 1.2f64.powf(3.5), max_relative = 1e-15);
    assert_relative_eq!(o.pi_star(), 1.8929, max_relative = 1e-4);
    assert_relative_eq!(o.f_e(), 1.4f64.sqrt() / 1.728, max_relative = 1e-15);
    assert_relative_eq!(o.f_e(), 0.684731, max_relative = QUOTED_6SF);
}

#[test]
fn f_of_one_is_zero_and_f_is_capped() {
    let o = air();
    assert_eq!(o.f(1.0).unwrap(), 0.0);
    assert_eq!(o.f(5.0).unwrap(), o.f_e());
    assert_eq!(o.g(5.0).unwrap(), 0.0);
    // A hand value: π = 1.5, x = 1.5^(2/7).
    let x = 1.5f64.powf(2.0 / 7.0);
    let f = 1.5f64.powf(-6.0 / 7.0) * (7.0 * (x - 1.0)).sqrt();
    assert_relative_eq!(o.f(1.5).unwrap(), f, max_relative = 1e-15);
}

#[test]
fn f_and_g_are_continuous_at_choking() {
    for gamma in [1.1, 1.3, 1.4, 5.0 / 3.0] {
        let o = Orifice::new(gamma).unwrap();
        let below = o.pi_star() * (1.0 - 1e-9);
        assert_relative_eq!(o.f(below).unwrap(), o.f_e(), max_relative = 1e-12);
        assert!(o.g(below).unwrap().abs() < 1e-8, "g just below π* for γ = {gamma}");
    }
}

#[test]
fn reference_two_fin_state_at_pi_t_2() {
    let s = two_fin(&air(), 2.0, 1.0).unwrap();
    assert_relative_eq!(s.pi_s, 1.230366, max_relative = QUOTED_6SF);
    assert_relative_eq!(s.pi_c, 1.625533, max_relative = QUOTED_6SF);
    assert_relative_eq!(s.h_prime, 2.87191, max_relative = QUOTED_6SF);
    assert!(!s.inlet_choked && !s.exit_choked);
    assert!(s.mass_balance_residual(&air()) <= 1e-12);
}

#[test]
fn exit_chokes_at_the_reference_pressure_ratio() {
    let o = air();
    // Onset: π_c = π* with π_s from π_s f(π_s) = f_e.
    let onset = seal_flow::roots::brent(
        |pt| {
            let s = two_fin(&o, pt, 1.0).unwrap();
            s.pi_c - o.pi_star()
        },
        2.0,
        3.0,
        1e-14,
    )
    .unwrap();
    assert_relative_eq!(onset, 2.3443, max_relative = 5e-5);
    assert!(!two_fin(&o, 2.34, 1.0).unwrap().exit_choked);
    let choked = two_fin(&o, 2.35, 1.0).unwrap();
    assert!(choked.exit_choked && !choked.inlet_choked);
    assert_relative_eq!(choked.pi_s, 1.238454, max_relative = QUOTED_6SF);
    assert_relative_eq!(choked.h_prime, 2.55295, max_relative = QUOTED_6SF);
    // Beyond onset the cavity ratio and h′ are frozen.
    let far = two_fin(&o, 10.0, 1.0).unwrap();
    assert_relative_eq!(far.h_prime, choked.h_prime, max_relative = 1e-13);
}

#[test]
fn the_inlet_can_choke_when_the_exit_gap_is_large() {
    let o = air();
    let s = two_fin(&o, 10.0, 3.0).unwrap();
    assert!(s.inlet_choked, "{s:?}");
    assert!(s.exit_choked, "{s:?}");
    // Both choked: π_s f_e = (A2/A1) f_e ⇒ π_s = A2/A1.
    assert_relative_eq!(s.pi_s, 3.0, max_relative = 1e-14);
    assert_relative_eq!(s.h_prime, 1.0, max_relative = 1e-15);
    let s = two_fin(&o, 3.0, 3.0).unwrap();
    assert!(s.inlet_choked && !s.exit_choked, "{s:?}");
}

#[test]
fn h_prime_grows_without_bound_near_unit_pressure_ratio() {
    let s = two_fin(&air(), 1.0001, 1.0).unwrap();
    assert!(s.h_prime > 1e4, "{}", s.h_prime);
    assert!(s.h_prime.is_finite());
}

#[test]
fn bad_inputs_are_rejected_with_their_names() {
    let name = |e: FlowError| match e {
        FlowError::Param(p) => p.name,
        other => panic!("unexpected {other:?}"),
    };
    assert_eq!(name(Orifice::new(1.0).unwrap_err()), "gamma");
    assert_eq!(name(Orifice::new(f64::NAN).unwrap_err()), "gamma");
    assert_eq!(name(Orifice::new(f64::INFINITY).unwrap_err()), "gamma");
    assert_eq!(name(two_fin(&air(), 1.0, 1.0).unwrap_err()), "pi_t");
    assert_eq!(name(two_fin(&air(), f64::NAN, 1.0).unwrap_err()), "pi_t");
    assert_eq!(name(two_fin(&air(), 0.5, 1.0).unwrap_err()), "pi_t");
    assert_eq!(name(two_fin(&air(), f64::INFINITY, 1.0).unwrap_err()), "pi_t");
    assert_eq!(name(two_fin(&air(), 2.0, 0.0).unwrap_err()), "area_ratio");
    assert_eq!(name(two_fin(&air(), 2.0, -1.0).unwrap_err()), "area_ratio");
    assert_eq!(name(air().f(0.9).unwrap_err()), "pi");
    assert_eq!(name(air().g(1.0).unwrap_err()), "pi");
    assert_eq!(name(Gas::new(1.4, 0.0).unwrap_err()), "r_gas");
    assert_eq!(name(OperatingPoint::new(-1.0, 300.0, 1e5).unwrap_err()), "p0");
    assert_eq!(name(OperatingPoint::new(2e5, f64::NAN, 1e5).unwrap_err()), "t0");
    assert_eq!(name(OperatingPoint::new(2e5, 300.0, 0.0).unwrap_err()), "pe");
    assert!(matches!(OperatingPoint::new(1e5, 300.0, 1e5), Err(FlowError::NoForwardFlow { .. })));
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    assert_eq!(name(steady_seal(&gas, &op, 0.0, 1e-4, 0.1).unwrap_err()), "gap_inlet");
    assert_eq!(name(steady_seal(&gas, &op, 1e-4, -1e-4, 0.1).unwrap_err()), "gap_exit");
    assert_eq!(name(steady_seal(&gas, &op, 1e-4, 1e-4, f64::NAN).unwrap_err()), "radius");
}

#[test]
fn dimensional_steady_state_by_hand() {
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(3e5, 500.0, 1.5e5).unwrap();
    let (h, r) = (2e-4, 0.25);
    let s = steady_seal(&gas, &op, h, h, r).unwrap();
    let o = air();
    let st = two_fin(&o, 2.0, 1.0).unwrap();
    let p_c = 3e5 / st.pi_s;
    assert_relative_eq!(s.p_c, p_c, max_relative = 1e-15);
    assert_relative_eq!(s.rho_c, p_c / (287.0 * 500.0), max_relative = 1e-15);
    assert_relative_eq!(s.a_c, (1.4f64 * 287.0 * 500.0).sqrt(), max_relative = 1e-15);
    let m = h * 3e5 * o.f(st.pi_s).unwrap() / (287.0f64 * 500.0).sqrt();
    assert_relative_eq!(s.m_dot_per_length, m, max_relative = 1e-15);
    assert_relative_eq!(s.m_dot, 2.0 * std::f64::consts::PI * r * m, max_relative = 1e-15);
    // The exit fin carries the same flow.
    let m2 = h * s.p_c * o.f(st.pi_c).unwrap() / (287.0f64 * 500.0).sqrt();
    assert_relative_eq!(m2, m, max_relative = 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(0x5ea1), ..ProptestConfig::default() })]

    #[test]
    fn mass_balance_holds(gamma in 1.01f64..=5.0 / 3.0, pi_t in 1.001f64..50.0, ar in 0.2f64..5.0) {
        let o = Orifice::new(gamma).unwrap();
        let s = two_fin(&o, pi_t, ar).unwrap();
        prop_assert!(s.mass_balance_residual(&o) <= 1e-12, "{s:?}");
        prop_assert!(s.h_prime >= 1.0 && s.h_prime.is_finite());
        prop_assert!(s.pi_s > 1.0 && s.pi_c > 1.0);
        prop_assert!((s.pi_s * s.pi_c / pi_t - 1.0).abs() < 1e-14);
    }

    #[test]
    fn h_prime_decreases_with_pressure_ratio(gamma in 1.01f64..=5.0 / 3.0, pi_t in 1.001f64..10.0, step in 1e-3f64..1.0, ar in 0.3f64..3.0) {
        let o = Orifice::new(gamma).unwrap();
        let a = two_fin(&o, pi_t, ar).unwrap();
        let b = two_fin(&o, pi_t * (1.0 + step), ar).unwrap();
        // Non-increasing; constant once the limiting fin is choked.
        prop_assert!(b.h_prime <= a.h_prime * (1.0 + 1e-12), "{a:?} {b:?}");
    }

    #[test]
    fn g_is_the_log_slope_of_f(gamma in 1.05f64..=5.0 / 3.0, t in 0.02f64..0.98) {
        let o = Orifice::new(gamma).unwrap();
        let pi = 1.0 + t * (o.pi_star() - 1.0);
        let h = 1e-5;
        let fd = ((o.f(pi * (1.0 + h)).unwrap()).ln() - (o.f(pi * (1.0 - h)).unwrap()).ln())
            / ((1.0 + h).ln() - (1.0 - h).ln());
        let g = o.g(pi).unwrap();
        prop_assert!((fd - g).abs() <= 1e-6 * g.abs().max(1.0), "pi = {pi}: fd {fd} vs g {g}");
    }

    #[test]
    fn no_input_gives_nan(gamma in proptest::num::f64::ANY, pi_t in proptest::num::f64::ANY, ar in proptest::num::f64::ANY) {
        if let Ok(s) = Orifice::new(gamma).and_then(|o| two_fin(&o, pi_t, ar)) {
            prop_assert!(s.h_prime.is_finite() && s.pi_s.is_finite() && s.pi_c.is_finite(), "{s:?}");
        }
    }
}

#[test]
fn extreme_but_valid_inputs_give_finite_results_or_errors() {
    for gamma in [1.0 + 1e-12, 1.0 + 1e-6, 1.001, 10.0, 1e3, 1e6, 1e12] {
        match Orifice::new(gamma) {
            Ok(o) => {
                for pi_t in [1.0 + 1e-15, 1.0 + 1e-9, 1.5, 1e3, 1e100, 1e300] {
                    for ar in [1e-300, 1e-6, 1.0, 1e6, 1e300] {
                        if let Ok(s) = two_fin(&o, pi_t, ar) {
                            assert!(s.h_prime.is_finite() && s.h_prime >= 1.0, "γ {gamma} π_T {pi_t} ar {ar}: {s:?}");
                        }
                    }
                }
            }
            Err(e) => assert!(matches!(e, FlowError::Param(_))),
        }
    }
}

#[test]
fn four_equal_fins_reference_pressures() {
    // docs/theory.md §8: P0 = 3e5 Pa, p_e = 1e5 Pa, γ = 1.4, four equal gaps.
    let s = seal_flow::multi_fin(&air(), 3.0, &[2e-4; 4]).unwrap();
    let p: Vec<f64> = s.cavity_pressures.iter().map(|x| x * 3e5).collect();
    assert_relative_eq!(p[0], 268910.1, max_relative = 4e-7);
    assert_relative_eq!(p[1], 232915.5, max_relative = 4e-7);
    assert_relative_eq!(p[2], 188071.5, max_relative = 4e-7);
    assert_eq!(s.choked, vec![false; 4]);
    assert_relative_eq!(s.fin_ratios[3], 1.8807, max_relative = 5e-5);
    assert!(s.mass_balance_residual(&air()) <= 1e-12);
}

#[test]
fn two_fins_equal_the_two_fin_solve() {
    for (pi_t, ar) in [(1.2, 1.0), (2.0, 1.0), (3.0, 1.0), (2.0, 0.7), (10.0, 3.0), (1.01, 1.3)] {
        let two = two_fin(&air(), pi_t, ar).unwrap();
        let n = seal_flow::multi_fin(&air(), pi_t, &[1.0, ar]).unwrap();
        assert_relative_eq!(1.0 / n.cavity_pressures[0], two.pi_s, max_relative = 1e-13);
        assert_relative_eq!(n.h_prime(1).unwrap(), two.h_prime, max_relative = 1e-12);
        assert_eq!(n.choked, vec![two.inlet_choked, two.exit_choked], "π_T {pi_t} ar {ar}");
    }
}

#[test]
fn a_narrow_middle_fin_chokes() {
    let s = seal_flow::multi_fin(&air(), 6.0, &[1.0, 0.3, 1.0, 1.0]).unwrap();
    assert!(s.choked[1], "{s:?}");
    assert!(s.mass_balance_residual(&air()) <= 1e-12);
    // The cavity downstream of the choked fin still balances the flow.
    assert!(s.cavity_pressures.windows(2).all(|w| w[0] > w[1]));
}

#[test]
fn bad_multi_fin_inputs_are_named() {
    let name = |e: FlowError| match e {
        FlowError::Param(p) => p.name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(seal_flow::multi_fin(&air(), 2.0, &[1.0]).unwrap_err()), "gaps");
    assert_eq!(name(seal_flow::multi_fin(&air(), 2.0, &[1.0, 0.0, 1.0]).unwrap_err()), "gaps");
    assert_eq!(name(seal_flow::multi_fin(&air(), 1.0, &[1.0, 1.0, 1.0]).unwrap_err()), "pi_t");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, rng_seed: proptest::test_runner::RngSeed::Fixed(0x0005_ea1f), ..ProptestConfig::default() })]

    #[test]
    fn multi_fin_mass_balance(gamma in 1.05f64..=5.0 / 3.0, pi_t in 1.01f64..20.0, gaps in proptest::collection::vec(0.2f64..2.0, 2..12)) {
        let o = Orifice::new(gamma).unwrap();
        let s = seal_flow::multi_fin(&o, pi_t, &gaps).unwrap();
        prop_assert!(s.mass_balance_residual(&o) <= 1e-11, "{s:?}");
        let prod: f64 = s.fin_ratios.iter().product();
        prop_assert!((prod / pi_t - 1.0).abs() < 1e-12);
    }
}

#[test]
fn h_prime_is_smooth_down_to_the_smallest_gamma_and_tends_to_the_limit() {
    // As γ → 1: f(π) → √(2 ln π)/π, g(π) → −1 + 1/(2 ln π), π* → e^{1/2}.
    use seal_flow::param::{GAMMA_MAX, GAMMA_MIN};
    let lim = Orifice::new(GAMMA_MIN).unwrap();
    for pi in [1.01, 1.2, 1.5] {
        let f1 = (2.0 * f64::ln(pi)).sqrt() / pi;
        let g1 = -1.0 + 0.5 / f64::ln(pi);
        // The γ − 1 = 1e-6 values are within O(1e-6) of the limit.
        assert!((lim.f(pi).unwrap() / f1 - 1.0).abs() < 3e-6, "f({pi})");
        assert!((lim.g(pi).unwrap() / g1 - 1.0).abs() < 3e-6 * (1.0 + g1.abs()), "g({pi})");
    }
    assert!((lim.pi_star() / 0.5f64.exp() - 1.0).abs() < 1e-6);
    // h′ is linear in γ − 1 near the bound: second differences vanish to
    // rounding, no cancellation noise (the old π^((γ−1)/γ) − 1 lost ~1e-10).
    let h = |dg: f64| two_fin(&Orifice::new(1.0 + dg).unwrap(), 2.0, 1.0).unwrap().h_prime;
    let (a, b, c) = (h(1e-6), h(2e-6), h(3e-6));
    assert!(((a - 2.0 * b + c) / (b - a)).abs() < 1e-3, "{a} {b} {c}");
    // Just outside the policy: refused, naming gamma.
    for g in [1.0 + 5e-7, 1.0 + 1e-15, GAMMA_MAX * 1.0001, 1e300] {
        assert!(matches!(Orifice::new(g), Err(FlowError::Param(p)) if p.name == "gamma"), "{g}");
    }
    assert!(Orifice::new(GAMMA_MAX).is_ok());
}

#[test]
fn a_steady_state_that_overflows_is_refused_naming_the_quantity() {
    // Every input in range, but rho_c = p_c/(R_g T0) = 1e300/(1e-300 * 300) overflows.
    let gas = Gas::new(1.4, 1e-300).unwrap();
    let op = OperatingPoint::new(1e300, 300.0, 5e299).unwrap();
    let e = steady_seal(&gas, &op, 1e-4, 1e-4, 0.2).unwrap_err();
    assert!(matches!(e, FlowError::Overflow { quantity: "rho_c", value, .. } if value == f64::INFINITY), "{e:?}");
    assert!(e.to_string().contains("rho_c = inf kg/m^3"), "{e}");
    // An underflow is refused too: the leakage per unit length of 1e-300 Pa through 1e-300 m gaps.
    let op = OperatingPoint::new(1e-300, 300.0, 5e-301).unwrap();
    let e = steady_seal(&Gas::new(1.4, 287.0).unwrap(), &op, 1e-300, 1e-300, 0.2).unwrap_err();
    assert!(matches!(e, FlowError::Overflow { quantity: "m_dot_per_length", value, .. } if value == 0.0), "{e:?}");
}

/// Near π_T = 1 the flow is incompressible: f(π) → √(2 ln π), so the mass
/// balance e^u √(2u) = A √(2(L − u)) in u = ln π_s, L = ln π_T gives
/// u = A²L/(1 + A²) and h′ = 1 + g_s + g_c → 1/(2u) + 1/(2(L − u)) to first
/// order in L. Every area ratio of the accepted range and every π_T − 1 of
/// a dense log grid down to one ulp solves, and matches that limit.
#[test]
fn the_steady_state_solves_down_to_one_ulp_above_pi_t_one() {
    let mut solved = 0;
    for gamma in [1.0 + 1e-6, 1.4, 10.0] {
        let o = Orifice::new(gamma).unwrap();
        for i in 0..=40 {
            // π_T − 1 from 2.2e-16 (one ulp) to 1e-6, 41 points per decade band.
            let eps = (f64::EPSILON.ln() + (1e-6f64.ln() - f64::EPSILON.ln()) * f64::from(i) / 40.0).exp();
            let pi_t = 1.0 + eps;
            let l = (pi_t - 1.0).ln_1p();
            for j in 0..=16 {
                let ar = 10f64.powf(-4.0 + 0.5 * f64::from(j));
                let s = two_fin(&o, pi_t, ar).unwrap_or_else(|e| panic!("γ {gamma} π_T − 1 = {eps:e} A = {ar:e}: {e}"));
                let a2 = ar * ar;
                let (u, rest) = (a2 * l / (1.0 + a2), l / (1.0 + a2));
                let h = 1.0 / (2.0 * u) + 1.0 / (2.0 * rest);
                // First-order corrections are O(L) relative, plus rounding.
                let tol = 50.0 * l + 1e-12;
                assert!(
                    (s.h_prime / h - 1.0).abs() <= tol,
                    "γ {gamma} π_T − 1 = {eps:e} A = {ar:e}: h′ {} vs limit {h}",
                    s.h_prime
                );
                assert!(s.pi_s >= 1.0 && s.pi_c >= 1.0 && s.pi_s <= pi_t);
                solved += 1;
            }
        }
    }
    assert_eq!(solved, 3 * 41 * 17);
}
