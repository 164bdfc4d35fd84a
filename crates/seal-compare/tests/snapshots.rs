//! The cross-check and the reports, kept as reviewed snapshots. With
//! `CI=true` a missing or changed snapshot fails.

use seal_compare::*;

#[test]
fn solve_matches_every_closed_form_over_the_grid() {
    let grid = Grid::default();
    for a in cross_check(&grid) {
        assert!(a.max_relative <= CROSS_CHECK_RTOL, "{a:?}");
    }
    insta::assert_snapshot!("cross_check_grid_default", cross_check_report(&grid));
}

#[test]
fn eq29_deviation_by_omega_decade_and_st_band() {
    // README: Eq. 29 flips the verdict at 1347 of 75036 grid points, all but
    // one at Omega < 10 (that one at Omega in [10, 100), St in [1, 3)); it is
    // exact at ND 0.
    let grid = Grid::default();
    let (bands, flips) = eq29_bands(&grid);
    assert_eq!((flips.len(), grid.len()), (1347, 75036));
    let high: Vec<_> = flips.iter().filter(|f| f.0.omega >= 10.0).collect();
    assert_eq!(high.len(), 1, "{high:?}");
    assert!((1.0..3.0).contains(&high[0].0.st), "{high:?}");
    for b in bands.iter().filter(|b| b.band.starts_with("inf")) {
        assert!(b.max_rel <= CROSS_CHECK_RTOL && b.flips == 0, "{b:?}");
    }
    // docs/theory.md §4: for Omega >= 10, at most 0.21 % for St 3-10, up to
    // 5.4 % (St 0.3-1) and 8.0 % (St 1-3) near the resonance.
    let at = |band: &str| bands.iter().find(|b| b.omega_from == 10.0 && b.band == band).map(|b| b.max_rel);
    assert!(at("[3, 10]").is_some_and(|r| r < 2.1e-3 + 1e-5), "{:?}", at("[3, 10]"));
    assert!(at("[0.3, 1)").is_some_and(|r| (r - 5.4e-2).abs() < 5e-4), "{:?}", at("[0.3, 1)"));
    assert!(at("[1, 3)").is_some_and(|r| (r - 8.0e-2).abs() < 5e-4), "{:?}", at("[1, 3)"));
    insta::assert_snapshot!("eq29_deviation_grid_default", eq29_report(&grid));
}

#[test]
fn eq35_against_the_zero_nd_limit() {
    // README: Eq. 35 overstates |p^_c| by up to 14 % (h' = 2.553, gamma = 1.4)
    // and up to 21 % for gamma = 5/3, never changing its sign (it never
    // understates either).
    let grid = Grid::default();
    let rows = eq35_rows(&grid);
    for r in &rows {
        assert_eq!(r.sign_diff, 0, "{r:?}");
        assert!(r.min_ratio >= 1.0, "{r:?}");
    }
    let worst = |g: f64| rows.iter().filter(|r| r.gamma == g).fold((0.0f64, 0.0), |a, r| a.max_by_ratio(r));
    let (air, air_h) = worst(1.4);
    assert!((air - 1.0 - 0.14).abs() < 0.005 && air_h == 2.553, "{air} at h' {air_h}");
    let (mono, _) = worst(5.0 / 3.0);
    assert!((mono - 1.0 - 0.21).abs() < 0.005, "{mono}");
    insta::assert_snapshot!("eq35_zero_nd_grid_default", eq35_report(&grid));
}

/// (largest ratio, its h′) folded over rows.
trait MaxByRatio {
    fn max_by_ratio(self, r: &Eq35Row) -> (f64, f64);
}

impl MaxByRatio for (f64, f64) {
    fn max_by_ratio(self, r: &Eq35Row) -> (f64, f64) {
        if r.max_ratio > self.0 { (r.max_ratio, r.h_prime) } else { self }
    }
}

#[test]
fn every_section_6_claim_holds() {
    for c in claims() {
        assert!(c.holds(), "{c:?}");
    }
    insta::assert_snapshot!("claims_model_section_6", claims_report());
}

#[test]
fn two_fins_in_the_n_fin_solver_equal_the_two_fin_solve() {
    for (b, opts, worst) in multi_fin_equivalence() {
        assert!(worst <= 1e-13, "{b:?} {opts:?}: {worst}");
    }
    insta::assert_snapshot!("multi_fin_n2_equivalence_all_options", multi_fin_equivalence_report());
}

#[test]
fn work_against_fin_count_for_the_paper_seal() {
    insta::assert_snapshot!("fin_count_paper_seal_n2_to_10", fin_count_report());
}

#[test]
fn nonlinear_time_domain_against_the_linear_models() {
    let rows = transient_rows();
    assert_eq!(rows.len(), TRANSIENT_CASES.len());
    // README and docs/theory.md §7: every HO ratio is within 2e-5 of 1 at
    // Δθ = 1e-5 for ND 0, 1, 3 and 8 and Ω from 0.2 to 22, while the CV
    // model is off by up to 52 % and the isothermal one by up to 58 %; the
    // linear W's sign is the nonlinear one.
    for r in &rows {
        assert!((r.ratio[0] - 1.0).abs() < 2e-5, "{r:?}");
        assert!(r.ratio.iter().all(|&x| x > 0.0), "{r:?}");
    }
    for nd in [0, 1, 3, 8] {
        assert!(rows.iter().any(|r| r.nd == nd), "ND {nd}");
    }
    let omega = rows.iter().fold((f64::INFINITY, 0.0f64), |a, r| (a.0.min(r.omega), a.1.max(r.omega)));
    assert!((omega.0 - 0.2).abs() < 0.01 && (omega.1 - 22.0).abs() < 0.1, "{omega:?}");
    let off = |i: usize| rows.iter().map(|r| (r.ratio[i] - 1.0).abs()).fold(0.0, f64::max);
    assert!((off(1) - 0.52).abs() < 0.005, "CV off by {}", off(1));
    assert!((off(2) - 0.58).abs() < 0.005, "isothermal off by {}", off(2));
    insta::assert_snapshot!("transient_vs_linear_amplitude_1e-5", transient_table(&rows));
}

#[test]
fn the_solve_matches_the_closed_forms_with_swirl() {
    for (b, _, worst, frozen, _) in swirl::swirl_cross_check() {
        assert!(worst <= CROSS_CHECK_RTOL && frozen <= CROSS_CHECK_RTOL, "{b:?}: {worst:e}, frozen {frozen:e}");
    }
    insta::assert_snapshot!("swirl_cross_check", swirl::swirl_cross_check_report());
}

#[test]
fn nonlinear_with_swirl_against_the_doppler_shifted_linear_work() {
    let rows = swirl::swirl_transient_rows();
    assert_eq!(rows.len(), swirl::SWIRL_TRANSIENT_CASES.len());
    // README and docs/theory.md §9: every ratio is 1 to better than 1e-6,
    // sign flips included (some rows change the sign of W against the still
    // gas), for ω_f/ω from −1.65 to +1.6.
    for r in &rows {
        assert!((r.ratio - 1.0).abs() < 1e-6, "{r:?}");
    }
    let d = rows.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, r| (a.0.min(r.doppler), a.1.max(r.doppler)));
    assert!(d.0 < -1.65 && d.1 > 1.6, "{d:?}");
    assert!(rows.iter().any(|r| r.w_nonlinear.signum() != r.w_still.signum()), "no sign flip among {rows:?}");
    insta::assert_snapshot!("transient_with_swirl_amplitude_1e-5", swirl::swirl_transient_table(&rows));
}

#[test]
fn custom_grids_are_validated_and_never_panic() {
    // Values outside the validated ranges are refused by name.
    let e = Grid::new(vec![1.0], vec![0.0], vec![0.0], vec![2.5], vec![1.4]).unwrap_err();
    assert!(e.to_string().contains("st"), "{e}");
    let e = Grid::new(vec![1.0], vec![2.0], vec![0.0], vec![0.5], vec![1.4]).unwrap_err();
    assert!(e.to_string().contains("h_prime"), "{e}");
    assert!(Grid::new(vec![1.0], vec![2.0], vec![], vec![2.5], vec![1.4]).is_err());
    // A grid whose St lies outside the default bands (0.1, and a negative St,
    // a wave travelling toward -z) reports them in the "other" band.
    let grid = Grid::new(vec![0.5, 200.0], vec![0.1, -2.0, 2.0], vec![-0.5, 0.5], vec![2.5], vec![1.4]).unwrap();
    let text = eq29_report(&grid);
    assert!(text.lines().any(|l| l.contains("other") && l.contains(" 4 ")), "{text}");
    for a in cross_check(&grid) {
        assert!(a.max_relative <= CROSS_CHECK_RTOL, "{a:?}");
        assert_eq!(a.points, 12);
    }
    // A point outside the ranges is an error, not a panic.
    let bad = GridPoint { omega: -1.0, st: 2.0, eh: 0.0, h_prime: 2.5, gamma: 1.4 };
    let mut ws = seal_linear::FaerWorkspace::new();
    assert!(solve_hat(&mut ws, seal_linear::Barotropy::HigherOrder, &bad).is_err());
}

#[test]
fn the_drawings_kappa_against_the_nonlinear_equations() {
    // docs/theory.md §13: W_nonlinear/W_linear -> 1 with the kappa-scaled
    // forcing as the amplitude shrinks (O(dtheta^2)), while the effective-gap
    // forcing dH = dc stays far off: that proves kappa.
    let rows = drawing_rows();
    assert_eq!(rows.len(), 4);
    for pair in rows.chunks(2) {
        let (big, small) = (pair[0], pair[1]);
        assert!((small.ratio_kappa - 1.0).abs() < 1e-6, "{small:?}");
        assert!(
            (big.ratio_kappa - 1.0).abs() < 1e-5 && (small.ratio_kappa - 1.0).abs() < (big.ratio_kappa - 1.0).abs()
        );
        assert!((small.ratio_effective - 1.0).abs() > 0.1, "{small:?}");
    }
    insta::assert_snapshot!("drawing_kappa_against_the_nonlinear_run", drawing_table(&rows));
}

#[test]
fn the_stepped_seal_against_the_nonlinear_equations() {
    // docs/theory.md §14: the chained nonlinear ND 0 cavities with stepped
    // radii and off-axis centres give the linear W to 1e-6 at the small
    // amplitude, and the error falls with the amplitude (O(dq)) until it
    // reaches the integration's own 1e-7.
    let rows = stepped_rows();
    assert_eq!(rows.len(), 8);
    for pair in rows.chunks(2) {
        let (big, small) = (&pair[0], &pair[1]);
        assert!((small.ratio() - 1.0).abs() < 1e-6, "{small:?}");
        let (e_big, e_small) = ((big.ratio() - 1.0).abs(), (small.ratio() - 1.0).abs());
        assert!(e_small < e_big || e_big < 1e-7, "{big:?} {small:?}");
    }
    // The radial position of the centre matters on a stepped seal (1.8x).
    let r = rows[0].w_linear / rows[2].w_linear;
    assert!((1.8..1.9).contains(&r), "{r}");
    // Pure axial motion is stable without swirl.
    assert!(rows[4].w_nonlinear < 0.0 && rows[5].w_nonlinear < 0.0);
    insta::assert_snapshot!("stepped_against_the_nonlinear_run", stepped_table(&rows));
}

#[test]
fn the_n_fin_chain_tends_to_the_linear_work_as_the_amplitude_squared() {
    // docs/theory.md §7, §8: the periodic state found directly (shooting at
    // ND 0, the travelling wave elsewhere), so the ratio's error falls as
    // O(dq^2), ~100x per decade, down to the floor the residual leaves (the
    // old stopping rule left an eight-fin chain at +7.7e-6 whatever the
    // amplitude): straight chains of 3, 5 and 8 fins at ND 0, 3 and 8, a
    // swirl per cavity, the stepped reproduction and the drawing.
    let rows = seal_compare::proof_rows();
    assert_eq!(rows.len(), 27 + 6 + 9 + 9);
    for chain in rows.chunks(3) {
        for pair in chain.windows(2) {
            let (e1, e2) = (1.0 - pair[0].ratio(), 1.0 - pair[1].ratio());
            let order = (e1 / e2).ln() / 10f64.ln();
            assert!((1.8..2.2).contains(&order) || e2.abs() < 1e-8, "{pair:?}: order {order}");
        }
        assert!((1.0 - chain[2].ratio()).abs() < 1e-7, "{:?}", chain[2]);
        let method = if chain[0].nd == 0 { "shooting" } else { "collocation" };
        assert!(chain.iter().all(|r| r.method == method), "{chain:?}");
    }
    // The reproduction of docs/theory.md §7: 0.9999957 at 1e-5 rad, ND 0.
    let repro = rows.iter().find(|r| r.case == "stepped" && r.nd == 0 && r.amplitude == 1e-5).unwrap();
    assert!((repro.ratio() - 0.9999957).abs() < 2e-7, "{repro:?}");
    insta::assert_snapshot!("n_fin_proof", seal_compare::proof_table(&rows));
}

#[test]
fn honeycomb_cells_against_the_nonlinear_run() {
    // docs/theory.md §15: the chained cavities with cell gas (isentropic or
    // isothermal, filling with the cavity's enthalpy, emptying with the
    // cells') tend to the linear W, whose only change is the mass row's
    // storage; the isentropic reference seal at 1e-5 rad within 2.5e-7
    // (the theory manual's independent integration: 1.2e-7).
    let rows = seal_compare::honeycomb_rows();
    assert_eq!(rows.len(), 15);
    for case in rows.chunks(3) {
        let e: Vec<f64> = case.iter().map(|r| (1.0 - r.ratio()).abs()).collect();
        assert!(e[1] < 2e-6 && e[2] < e[1] / 5.0, "{case:?}");
    }
    assert!((1.0 - rows[1].ratio()).abs() < 2.5e-7, "{:?}", rows[1]);
    let closed = seal_compare::cells_closed_form_deviation();
    assert!(closed < 1e-12, "{closed:e}");
    insta::assert_snapshot!("honeycomb_against_the_nonlinear_run", seal_compare::honeycomb_table(&rows, closed));
}
