//! Every claim of docs/theory.md §4–§6 that the closed forms must reproduce.

use approx::assert_relative_eq;
use seal_analytic::asymptotes::*;
use seal_analytic::*;

const G: f64 = 1.4;

#[test]
fn opposite_sign_example_of_section_4() {
    // Ω = 0.1, St = 1, ẽh′ = −0.2, h′ = 2.5: exact −0.00764, printed +0.00798.
    let exact = p_hat_c_exact(0.1, 1.0, -0.2, 2.5, G);
    let printed = p_hat_c_eq29(0.1, 1.0, -0.2, 2.5, G);
    assert_relative_eq!(exact, -0.00764, max_relative = 1e-3);
    assert_relative_eq!(printed, 0.00798, max_relative = 1e-3);
    // By hand: Ω̃ = 0.04, Ω̂ = 1 + 0.4/1.0196, α = 0.56·0.004/1.0196.
    let (oh, al, ot): (f64, f64, f64) = (1.0 + 0.4 / 1.0196, 0.56 * 0.004 / 1.0196, 0.04);
    let d = oh - 1.0;
    let hand = -ot * (d - 0.2 * (1.0 + al)) / ((1.0 + al).powi(2) + ot * ot * d * d);
    assert_relative_eq!(exact, hand, max_relative = 1e-14);
}

#[test]
fn omega_hat_asymptote_for_large_omega() {
    for omega in [1e2, 1e3] {
        let exact = omega_hat(omega, G) - 1.0;
        let asym = omega_hat_large_omega(omega, G) - 1.0;
        assert_relative_eq!(exact, asym, max_relative = 2.0 / (G * G * omega * omega));
    }
    assert_relative_eq!(omega_hat(1e-9, G), omega_hat_zero(G), max_relative = 1e-15);
    assert_relative_eq!(omega_hat(0.0, G), G);
}

#[test]
fn alpha_tends_to_its_limit_and_is_about_0_11_when_choked() {
    let h_min = 2.55295;
    assert_relative_eq!(alpha(1e6, h_min, G), alpha_infinity(h_min, G), max_relative = 1e-12);
    assert!((alpha_infinity(h_min, G) - 0.11).abs() < 0.005);
    // Bounded: 0 ≤ α < (γ−1)/(γh′).
    for omega in [1e-3, 0.1, 1.0, 10.0, 1e3] {
        let a = alpha(omega, h_min, G);
        assert!(a >= 0.0 && a < alpha_infinity(h_min, G));
    }
    assert_eq!(alpha(0.0, 2.5, G), 0.0);
}

#[test]
fn eh_eff_ratio_runs_between_its_limits() {
    for h in [1.0, 2.5, 2.87191, 20.0] {
        let lo = Auxiliaries::new(1e-7, h, G).eh_eff_ratio;
        let hi = Auxiliaries::new(1e7, h, G).eh_eff_ratio;
        assert_relative_eq!(lo, eh_eff_ratio_zero(G), max_relative = 1e-12);
        assert_relative_eq!(hi, eh_eff_ratio_infinity(h, G), max_relative = 1e-12);
    }
    // "about 1.1 for choked seals".
    assert!((eh_eff_ratio_infinity(2.55295, G) - 1.1).abs() < 0.015);
}

#[test]
fn zero_nd_limits() {
    let ho = |o: f64, h: f64| eh_critical_zero_nd(Model::HigherOrder, o, h, G).unwrap();
    assert_relative_eq!(ho(1e-8, 2.5), eh_critical_zero_omega(G), max_relative = 1e-12);
    assert_relative_eq!(ho(1e-8, 2.5), -1.4, max_relative = 1e-12);
    assert_relative_eq!(ho(1e8, 2.5), -0.897, max_relative = 5e-4);
    assert_relative_eq!(ho(1e8, 2.553), -0.899, max_relative = 5e-4);
    assert_relative_eq!(ho(1e8, 2.5), eh_critical_infinite_omega(2.5, G), max_relative = 1e-12);
    assert_eq!(eh_critical_zero_nd(Model::Isentropic, 3.0, 2.5, G).unwrap(), -1.0);
    assert_eq!(eh_critical_zero_nd(Model::Isothermal, 3.0, 2.5, G).unwrap(), -G);
    // Eq. 29 is exact at ND = 0: same limit as the exact form.
    assert_relative_eq!(
        eh_critical_zero_nd(Model::Published, 3.0, 2.5, G).unwrap(),
        ho(3.0, 2.5),
        max_relative = 1e-15
    );
    // Unstable iff ẽh′_c < ẽh′ < 0: check the sign of W̃ on both sides.
    let o = 1.0;
    let ec = ho(o, 2.5);
    let w = |e: f64| w_tilde(e, p_hat_c_exact(o, 0.0, e, 2.5, G));
    assert!(w(ec + 1e-6) > 0.0 && w(ec - 1e-6) < 0.0 && w(0.3) < 0.0);
}

#[test]
fn figure_9_critical_strouhal_numbers() {
    let ho = st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.75, 2.5, G).unwrap();
    let cv = st_critical_fixed_omega(Model::Isentropic, 10.0, -0.75, 2.5, G).unwrap();
    assert_eq!(ho.len(), 1);
    assert_relative_eq!(ho[0], 2.449, max_relative = 2e-4);
    assert_relative_eq!(cv[0], 2.0, max_relative = 1e-15);
    // ẽh′ = −0.9: HO stable at every St, CV unstable above √10.
    assert!(st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.9, 2.5, G).unwrap().is_empty());
    for st in [0.3, 1.0, 3.0, 10.0, 100.0] {
        let p = Params::new(10.0, st, -0.9, 2.5, G).unwrap();
        assert!(evaluate(Model::HigherOrder, &p).unwrap().stable, "St = {st}");
    }
    let cv9 = st_critical_fixed_omega(Model::Isentropic, 10.0, -0.9, 2.5, G).unwrap();
    assert_relative_eq!(cv9[0], 10f64.sqrt(), max_relative = 1e-14);
    let above = Params::new(10.0, 3.3, -0.9, 2.5, G).unwrap();
    let below = Params::new(10.0, 3.0, -0.9, 2.5, G).unwrap();
    assert!(!evaluate(Model::Isentropic, &above).unwrap().stable);
    assert!(evaluate(Model::Isentropic, &below).unwrap().stable);
}

#[test]
fn printed_eq36_is_the_st_limit_of_printed_eq29() {
    let (o, e, h) = (3.0, -0.4, 2.5);
    let x = Auxiliaries::new(o, h, G);
    let st = st_critical_fixed_omega(Model::Published, o, e, h, G).unwrap()[0];
    assert_relative_eq!(st * st, 1.0 / (1.0 + x.eh_eff(e)), max_relative = 1e-14);
    assert!(p_hat_c_eq29(o, 1.0 / st, e, h, G).abs() < 1e-14);
    let exact = st_critical_fixed_omega(Model::HigherOrder, o, e, h, G).unwrap()[0];
    assert_relative_eq!(exact * exact, 1.0 / (x.omega_hat * (1.0 + x.eh_eff(e))), max_relative = 1e-14);
    assert!(p_hat_c_exact(o, 1.0 / exact, e, h, G).abs() < 1e-14);
}

#[test]
fn eq35_overstates_by_up_to_14_percent_without_changing_sign() {
    let h = 2.5;
    let (mut worst, mut at) = (0.0f64, 0.0);
    for i in 0..=4000 {
        let o = 10f64.powf(-2.0 + 4.0 * f64::from(i) / 4000.0);
        for e in [-1.3, -0.5, 0.2, 1.0] {
            let printed = p_hat_c_eq35(o, e, h, G);
            let exact = p_hat_c_exact(o, 0.0, e, h, G);
            assert!(printed.signum() == exact.signum(), "Ω {o} ẽh′ {e}");
            let over = printed / exact - 1.0;
            assert!(over >= 0.0);
            if over > worst {
                worst = over;
                at = o;
            }
        }
    }
    assert!((0.13..0.15).contains(&worst), "max overstatement {worst}");
    assert!((1.0..2.0).contains(&at), "at Ω = {at}");
}

#[test]
fn printed_eq29_agrees_within_half_a_percent_for_large_omega_off_resonance() {
    let h = 2.5;
    for o in [10.0, 30.0, 100.0] {
        for e in [-0.5, 0.04, 0.5] {
            for st in [0.3, 0.5, 2.0, 5.0, 10.0] {
                let exact = p_hat_c_exact(o, 1.0 / st, e, h, G);
                let printed = p_hat_c_eq29(o, 1.0 / st, e, h, G);
                assert_relative_eq!(printed, exact, max_relative = 5e-3);
            }
        }
    }
}

#[test]
fn exact_resonance_is_at_st_equal_omega_hat_to_minus_one_half() {
    // The denominator's (Ω̂ − σ²) vanishes at σ² = Ω̂.
    let (o, h) = (0.5, 2.5);
    let oh = omega_hat(o, G);
    let st_res = oh.powf(-0.5);
    assert!(st_res < 1.0 - 0.05);
    // |p̂ − 1 + ...|: at resonance with ẽh′ = 0 the in-phase part is 1/(1+α).
    let x = Auxiliaries::new(o, h, G);
    assert_relative_eq!(p_hat_s_exact(o, 1.0 / st_res, 0.0, h, G), 1.0 / (1.0 + x.alpha), max_relative = 1e-12);
}

#[test]
fn implicit_critical_st_has_two_roots_in_the_low_frequency_window() {
    let roots = st_critical_fixed_k(Model::HigherOrder, 0.01, -1.2, 2.5, G).unwrap();
    assert_eq!(roots.len(), 2, "{roots:?}");
    assert!(roots[0] < roots[1]);
    for &st in &roots {
        let p = p_hat_c_exact(0.01 * st, 1.0 / st, -1.2, 2.5, G);
        assert!(p.abs() < 1e-12, "p̂_c({st}) = {p}");
    }
    // Unstable between the roots (ẽh′ < 0: p̂_c < 0 there), stable outside.
    let mid = (roots[0] * roots[1]).sqrt();
    let w = |st: f64| w_tilde(-1.2, p_hat_c_exact(0.01 * st, 1.0 / st, -1.2, 2.5, G));
    assert!(w(mid) > 0.0);
    assert!(w(roots[0] * 0.9) < 0.0 && w(roots[1] * 1.1) < 0.0);
    // CV has no window here: its criterion 1 − 1.2 − σ² is negative everywhere.
    assert!(st_critical_fixed_k(Model::Isentropic, 0.01, -1.2, 2.5, G).unwrap().is_empty());
}

#[test]
fn implicit_critical_st_finds_the_far_root_of_a_small_k() {
    // k = 3e-4: the window's upper end lies near Ω = k St where
    // d0 + ẽh′a changes sign, at St ≈ 1834, beyond any fixed scan of
    // 1e-3..1e3. Both roots are zeros of p̂_c itself.
    let (k, eh) = (3e-4, -1.2);
    let roots = st_critical_fixed_k(Model::HigherOrder, k, eh, 2.5, G).unwrap();
    assert_eq!(roots.len(), 2, "{roots:?}");
    assert_relative_eq!(roots[0], 2.236_070_6, max_relative = 1e-7);
    assert_relative_eq!(roots[1], 1833.826, max_relative = 1e-6);
    for &st in &roots {
        let m = seal_analytic::kernel::ModelCoefficients::new(Model::HigherOrder, k * st, 2.5, G);
        let s = 1.0 / st;
        let scale = m.d0.abs() + (eh * m.a).abs() + m.d1 * s * s;
        assert!(m.criterion(s, eh).abs() < 1e-13 * scale, "St {st}");
    }
    // Unstable between them, stable beyond the far one.
    let w = |st: f64| w_tilde(eh, p_hat_c_exact(k * st, 1.0 / st, eh, 2.5, G));
    assert!(w(100.0) > 0.0 && w(1900.0) < 0.0 && w(1.0) < 0.0);
}

#[test]
fn fig10_seal_torsion_centre_parameter() {
    // Equal gaps: ẽh′ = γ h′ (r/L)(H/s) with h′(π_T = 2) = 2.87191.
    let h = seal_flow::two_fin(&seal_flow::Orifice::new(G).unwrap(), 2.0, 1.0).unwrap().h_prime;
    assert_relative_eq!(h, 2.87, max_relative = 1e-3);
    let eh = G * h * 0.5 * 0.02;
    assert_relative_eq!(eh, 0.040, max_relative = 0.01);
}

#[test]
fn bad_parameters_are_named() {
    let name = |e: AnalyticError| match e {
        AnalyticError::Param(p) => p.name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(Params::new(0.0, 1.0, 0.1, 2.5, G).unwrap_err()), "omega");
    assert_eq!(name(Params::new(f64::NAN, 1.0, 0.1, 2.5, G).unwrap_err()), "omega");
    assert_eq!(name(Params::new(1.0, 0.0, 0.1, 2.5, G).unwrap_err()), "st");
    // A negative St is a backward wave (docs/theory.md §9): without swirl
    // it gives exactly the forward wave's response.
    let (fwd, bwd) = (Params::new(1.0, 1.3, 0.1, 2.5, G).unwrap(), Params::new(1.0, -1.3, 0.1, 2.5, G).unwrap());
    assert_eq!(
        evaluate(Model::HigherOrder, &fwd).unwrap().p_hat_c,
        evaluate(Model::HigherOrder, &bwd).unwrap().p_hat_c
    );
    assert_eq!(name(Params::new(1.0, f64::NAN, 0.1, 2.5, G).unwrap_err()), "st");
    assert_eq!(name(Params::new(1.0, 1.0, f64::INFINITY, 2.5, G).unwrap_err()), "eh");
    assert_eq!(name(Params::new(1.0, 1.0, 0.1, 0.5, G).unwrap_err()), "h_prime");
    assert_eq!(name(Params::new(1.0, 1.0, 0.1, 2.5, 1.0).unwrap_err()), "gamma");
    assert_eq!(name(st_critical_fixed_k(Model::HigherOrder, 0.0, 0.1, 2.5, G).unwrap_err()), "k");
    assert_eq!("ho".parse::<Model>().unwrap(), Model::HigherOrder);
    assert!("nonsense".parse::<Model>().is_err());
}
