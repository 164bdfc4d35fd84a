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
    insta::assert_snapshot!("eq29_deviation_grid_default", eq29_report(&Grid::default()));
}

#[test]
fn eq35_against_the_zero_nd_limit() {
    let text = eq35_report(&Grid::default());
    // Eq. 35 never changes the sign (docs/theory.md section 4).
    for line in text.lines().skip(2) {
        assert!(line.trim_end().ends_with(" 0"), "{line}");
    }
    insta::assert_snapshot!("eq35_zero_nd_grid_default", text);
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
    // Every HO ratio is 1 to 1e-4, and the linear W's sign is the nonlinear one.
    for r in &rows {
        assert!((r.ratio[0] - 1.0).abs() < 1e-4, "{r:?}");
        assert!(r.ratio.iter().all(|&x| x > 0.0), "{r:?}");
    }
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
    // Every ratio is 1 to 1e-4, sign flips included: some rows change the
    // sign of W against the still gas.
    for r in &rows {
        assert!((r.ratio - 1.0).abs() < 1e-4, "{r:?}");
    }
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
