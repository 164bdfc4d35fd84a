//! Every quantitative claim of the README and the theory manual names the
//! test that asserts it at the stated tolerance (or, for a speed, the
//! benchmark that measures it). The registry below pairs a fragment of each
//! claim with its test; the checks:
//!
//! - each fragment is in its document and each test exists where it says;
//! - every line of the two documents that reads like a quantitative claim
//!   ("within 2e-5", "to 1e-13", "up to 14 %", "at most 0.21 %", "better
//!   than", "(tested") carries a registered fragment, so a new claim without
//!   a test fails here and is seen in review.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// (document, fragment of the claim, test file, test function or
/// `measured` for a benchmark script named as the test file).
const CLAIMS: &[(&str, &str, &str, &str)] = &[
    (
        "docs/theory.md",
        "within 1 % of a central difference over ±0.5 mm.",
        "crates/seal-flutter/tests/levers.rs",
        "the_torsion_centre_and_clearance_levers_are_the_slopes_the_case_files_give",
    ),
    (
        "README.md",
        "nearest critical swirl to the case's (and whether it is within 0.3 a_c),",
        "crates/seal-flutter/tests/decision.rs",
        "the_nearest_flip_is_a_sign_change_of_its_mode",
    ),
    (
        "docs/theory.md",
        "shooting chain below (ṁ_h = C dp/dt solved with the cavity's energy) within 3e-9",
        "crates/seal-transient/tests/wave.rs",
        "honeycomb_cells_in_the_wave_are_the_shooting_chains_and_meet_the_linear_model",
    ),
    (
        "README.md",
        "the two agree to 1e-9 where both apply (3e-9 with isothermal honeycomb cells).",
        "crates/seal-transient/tests/wave.rs",
        "at_nd_0_the_wave_is_the_shooting_chain",
    ),
    (
        "docs/theory.md",
        "chain agree to 1e-9 (3 and 5 fins, with and without both options)",
        "crates/seal-transient/tests/wave.rs",
        "at_nd_0_the_wave_is_the_shooting_chain",
    ),
    (
        "docs/theory.md",
        "the collocation residual (relative to the oscillation, to 1e-10 or rounding's floor)",
        "crates/seal-transient/tests/wave.rs",
        "n_fins_at_nd_3_and_8_tend_to_the_linear_work_as_the_amplitude_squared",
    ),
    (
        "docs/theory.md",
        "gives the drawing's gaps and W to 2.5e-5 (O(Δ ln c²));",
        "crates/seal-flutter/tests/calibrate.rs",
        "kappa_from_two_clearance_sets_matches_the_drawing",
    ),
    (
        "docs/theory.md",
        "the drawing's own gaps and κ as `model = \"calibrated\"` give its W at every ND to 1e-12;",
        "crates/seal-flutter/tests/drawing.rs",
        "the_drawings_own_gaps_and_kappa_as_calibrated_gaps_give_its_work",
    ),
    (
        "docs/theory.md",
        "finite differences of the slope itself) weighted by that set's variance, to 1e-9;",
        "crates/seal-calibrate/tests/calibrate.rs",
        "kappas_standard_error_is_its_slope_sensitivity_times_each_sets_spread",
    ),
    (
        "docs/theory.md",
        "4000 draws spread κ by it (mean within 3 se/√n, standard deviation within 3.4 %);",
        "crates/seal-flutter/tests/calibrate.rs",
        "draws_over_clearance_sets_spread_kappa_by_its_standard_error",
    ),
    (
        "docs/theory.md",
        "fin against the drawing's 1.008, 1.290, 1.245, 1.290 (each within one standard error;",
        "crates/seal-flutter/tests/calibrate.rs",
        "the_sets_example_gives_kappa_within_a_standard_error_of_the_drawings",
    ),
    (
        "docs/theory.md",
        "each point, to 1e-12 (unchoked, choked and stepped seals), and a",
        "crates/seal-calibrate/tests/calibrate.rs",
        "the_models_own_data_give_back_its_gaps_directly_and_by_least_squares",
    ),
    (
        "docs/theory.md",
        "points to 1e-12, `crates/seal-compare`'s honeycomb snapshot)",
        "crates/seal-compare/tests/snapshots.rs",
        "honeycomb_cells_against_the_nonlinear_run",
    ),
    (
        "docs/theory.md",
        "with the block solve to 1e-11 with every barotropy, option and swirl",
        "crates/seal-linear/tests/honeycomb.rs",
        "the_two_fin_fast_path_with_cells_is_the_block_solve",
    ),
    (
        "docs/theory.md",
        "dense LU and the summary solve), `run --json` and Python, to 1e-8.",
        "crates/seal-flutter/tests/honeycomb.rs",
        "the_reference_values_come_through_run_json",
    ),
    (
        "docs/theory.md",
        "the stepped values below, and the library matches it to 1e-11 on a land",
        "crates/seal-linear/tests/honeycomb.rs",
        "the_independent_generator_agrees_with_cells_on_stepped_seals",
    ),
    (
        "docs/theory.md",
        "normal within 1e-6 rad of radial (CAD writes cos 90° as 6.1e-17) is taken",
        "crates/seal-flutter/tests/messages.rs",
        "a_normal_within_the_stated_angle_of_radial_is_radial",
    ),
    (
        "docs/theory.md",
        "squared (tested in `crates/seal-flutter/tests/correlation.rs`).",
        "crates/seal-flutter/tests/correlation.rs",
        "a_stepped_seal_has_no_carry_over_where_the_step_beats_the_clearance",
    ),
    (
        "docs/theory.md",
        "the rotation's clearances match the κ-forced linear W to 1e-6 at Δθ = 1e-5 on a stepped seal",
        "crates/seal-flutter/tests/stepped.rs",
        "a_stepped_seal_from_the_drawing_matches_its_nonlinear_chain",
    ),
    (
        "docs/theory.md",
        "through `run --json` to 1e-12 without the options, with each and with both",
        "crates/seal-flutter/tests/features.rs",
        "n_fins_with_unequal_heights_gaps_and_choked_fins_match_an_independent_solve",
    ),
    (
        "docs/theory.md",
        "same generator's dense solve, to 1e-12 through the O(N) solve, the dense LU and the summary solve",
        "crates/seal-linear/tests/stepped.rs",
        "the_through_flow_exchange_of_a_stepped_seal_carries_angular_momentum",
    ),
    (
        "docs/theory.md",
        "written in totals (`crates/seal-flow/tests/reference/generate.py`), to 2e-6 m/s on the reference seal",
        "crates/seal-flow/tests/reference.rs",
        "the_stepped_swirl_estimate_balances_torques_as_the_independent_generator",
    ),
    (
        "docs/theory.md",
        "the free-vortex limit of a huge leakage to 1e-6",
        "crates/seal-flow/tests/reference.rs",
        "a_stepped_swirl_without_wall_shear_is_a_free_vortex",
    ),
    (
        "docs/theory.md",
        "equal radii give the straight estimate bit for bit",
        "crates/seal-flow/tests/reference.rs",
        "equal_cavity_radii_give_the_straight_estimate_to_the_bit",
    ),
    (
        "docs/theory.md",
        "gaps, Newton settles every time and its flow equals Brent's",
        "crates/seal-flow/src/multi.rs",
        "newton_settles_and_equals_brent_over_the_range",
    ),
    (
        "docs/theory.md",
        "W agrees with the full solve to 1e-12 of its work scale",
        "crates/seal-linear/tests/summary.rs",
        "the_summary_equals_the_full_solve_and_is_certified_over_the_physical_range",
    ),
    (
        "README.md",
        "computed without cancellation down to 1 + 1e-6",
        "crates/seal-flow/tests/steady.rs",
        "h_prime_is_smooth_down_to_the_smallest_gamma_and_tends_to_the_limit",
    ),
    (
        "README.md",
        "the two-fin steady state is solved for every π_T > 1 there",
        "crates/seal-flow/tests/steady.rs",
        "the_steady_state_solves_down_to_one_ulp_above_pi_t_one",
    ),
    (
        "README.md",
        "St within 1e-6 … 1e6",
        "crates/seal-flutter/tests/cli.rs",
        "nondimensional_map_streams_the_exact_grid",
    ),
    (
        "README.md",
        "W/Δq² matches the linear W to 2e-6 at",
        "crates/seal-transient/tests/convergence.rs",
        "chained_cavities_with_a_general_shape_match_the_linear_work",
    ),
    (
        "README.md",
        "within 2e-5 of 1 at Δθ = 1e-5 for ND 0, 1, 3 and 8",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_time_domain_against_the_linear_models",
    ),
    (
        "README.md",
        "by up to 52 % and the isothermal model by up to 58 %",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_time_domain_against_the_linear_models",
    ),
    (
        "README.md",
        "matches the Doppler-shifted linear W to 2e-6",
        "crates/seal-transient/tests/swirl.rs",
        "swirl_that_overtakes_the_wave_flips_the_sign_in_both_models",
    ),
    (
        "README.md",
        "rows to 1e-6).",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_with_swirl_against_the_doppler_shifted_linear_work",
    ),
    (
        "README.md",
        "the N-fin solver equals the two-fin model to 1e-13",
        "crates/seal-compare/tests/snapshots.rs",
        "two_fins_in_the_n_fin_solver_equal_the_two_fin_solve",
    ),
    (
        "README.md",
        "closed forms to ≤ 1e-12",
        "crates/seal-compare/tests/snapshots.rs",
        "solve_matches_every_closed_form_over_the_grid",
    ),
    (
        "README.md",
        "verdict at 1347 of 75036 grid points, all but one at Ω < 10",
        "crates/seal-compare/tests/snapshots.rs",
        "eq29_deviation_by_omega_decade_and_st_band",
    ),
    (
        "README.md",
        "overstates |p̂_c| by up to 14 % (h′ = 2.553, γ = 1.4) and up to 21 % for",
        "crates/seal-compare/tests/snapshots.rs",
        "eq35_against_the_zero_nd_limit",
    ),
    ("README.md", "within 2× of the map kernel per point", "crates/seal-flutter-py/bench/bench_point.py", "measured"),
    (
        "README.md",
        "within 3× of the outer-grid path per point",
        "crates/seal-flutter-py/bench/bench_point.py",
        "measured",
    ),
    ("README.md", "It meets 3× in this run (2.6×; 3.7× in", "crates/seal-flutter-py/bench/bench_point.py", "measured"),
    (
        "README.md",
        "`outputs=\"w_tilde\"` it writes what the kernel writes: within 2× of the",
        "crates/seal-flutter-py/bench/bench_point.py",
        "measured",
    ),
    ("README.md", "It meets 1 s in this run", "benches/end_to_end.sh", "measured"),
    ("README.md", "formatting's 30–50 ms, so the floor is near 0.025–0.040 s", "benches/map_vs_dd.sh", "measured"),
    (
        "docs/theory.md",
        "totals above, hold to 1e-8 through the library and through `run --json`",
        "crates/seal-flutter/tests/stepped.rs",
        "the_stepped_reference_values_come_through_run_json",
    ),
    (
        "docs/theory.md",
        "1e-6 at the smaller amplitude for rotations about two centre radii",
        "crates/seal-compare/tests/snapshots.rs",
        "the_stepped_seal_against_the_nonlinear_equations",
    ),
    (
        "docs/theory.md",
        "from 0.14 m to 0.10 m multiplies W at ND 0 by 1.83",
        "crates/seal-linear/tests/stepped.rs",
        "the_radial_position_of_the_centre_moves_a_stepped_seals_work_by_about_two",
    ),
    (
        "docs/theory.md",
        "direct solve to 1e-12 over the 75 036-point grid",
        "crates/seal-compare/tests/snapshots.rs",
        "solve_matches_every_closed_form_over_the_grid",
    ),
    (
        "docs/theory.md",
        "For Ω ≥ 10 they differ by",
        "crates/seal-compare/tests/snapshots.rs",
        "eq29_deviation_by_omega_decade_and_st_band",
    ),
    (
        "docs/theory.md",
        "at most 0.21 % for St from 3 to 10, but by up to 5.4 % (St 0.3–1) and 8.0 %",
        "crates/seal-compare/tests/snapshots.rs",
        "eq29_deviation_by_omega_decade_and_st_band",
    ),
    (
        "docs/theory.md",
        "overstates |p̂_c| by up to 14 % (h′ = 2.553, γ = 1.4, at",
        "crates/seal-compare/tests/snapshots.rs",
        "eq35_against_the_zero_nd_limit",
    ),
    (
        "docs/theory.md",
        "p/ρ^γ constant to 1e-10 (Eq. A.3, isentropic)",
        "crates/seal-transient/tests/appendix_a.rs",
        "a_discharging_tank_stays_isentropic_eq_a3",
    ),
    (
        "docs/theory.md",
        "p − (γ−1)c_pT0 ρ constant to 1e-9 (Eq. A.6)",
        "crates/seal-transient/tests/appendix_a.rs",
        "a_charging_tank_follows_eq_a6_and_ends_at_gamma_times_the_supply_temperature",
    ),
    (
        "docs/theory.md",
        "supply pressure ends within 1 % of T = γT0",
        "crates/seal-transient/tests/appendix_a.rs",
        "a_charging_tank_follows_eq_a6_and_ends_at_gamma_times_the_supply_temperature",
    ),
    (
        "docs/theory.md",
        "an O(Δθ²) error for every variant: within 2e-5 at Δθ = 1e-5 for ND 0",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_time_domain_against_the_linear_models",
    ),
    (
        "docs/theory.md",
        "0.2 to 22, TC on either side) and ND 1, 3, 8, while the CV model is off by",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_time_domain_against_the_linear_models",
    ),
    (
        "docs/theory.md",
        "up to 52 % (ND 0, Ω = 0.2) and the isothermal model by up to 58 % (ND 3,",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_time_domain_against_the_linear_models",
    ),
    (
        "docs/theory.md",
        "Checked: N = 2 equals the two-fin model to 1e-13",
        "crates/seal-compare/tests/snapshots.rs",
        "two_fins_in_the_n_fin_solver_equal_the_two_fin_solve",
    ),
    (
        "docs/theory.md",
        "N = 4 at ND 0 the chained nonlinear cavities give W/Δθ² within 2e-6 of the",
        "crates/seal-transient/tests/convergence.rs",
        "chained_cavities_converge_to_the_n_fin_linear_work",
    ),
    (
        "docs/theory.md",
        "1.1–3.6 % on the same cases",
        "crates/seal-transient/tests/convergence.rs",
        "chained_cavities_converge_to_the_n_fin_linear_work",
    ),
    (
        "docs/theory.md",
        "confirms this to 2e-6 at Δθ = 1e-5",
        "crates/seal-transient/tests/swirl.rs",
        "swirl_that_overtakes_the_wave_flips_the_sign_in_both_models",
    ),
    (
        "docs/theory.md",
        "rows to 1e-6). The §7 energy equation",
        "crates/seal-compare/tests/snapshots.rs",
        "nonlinear_with_swirl_against_the_doppler_shifted_linear_work",
    ),
    (
        "docs/theory.md",
        "give W/Δq² equal to this linear W to 2e-6 at",
        "crates/seal-transient/tests/convergence.rs",
        "chained_cavities_with_a_general_shape_match_the_linear_work",
    ),
    (
        "docs/theory.md",
        "two fins agree to 1e-8 at",
        "crates/seal-flutter/tests/drawing.rs",
        "the_nonlinear_run_with_the_instantaneous_effective_gaps_converges_to_the_kappa_forced_work",
    ),
    (
        "docs/theory.md",
        "holds it to 1e-12 like any other",
        "crates/seal-linear/src/rows/tests.rs",
        "the_full_solve_is_certified_at_a_high_nd",
    ),
    (
        "docs/theory.md",
        "2.2361 < St < 1833.8 at",
        "crates/seal-analytic/tests/claims.rs",
        "implicit_critical_st_finds_the_far_root_of_a_small_k",
    ),
];

/// Whether `line` reads like a quantitative accuracy claim.
fn is_claim(line: &str) -> bool {
    let l = line.to_lowercase();
    let digit_after = |key: &str| {
        l.match_indices(key).any(|(i, _)| {
            let rest = l[i + key.len()..].trim_start_matches('~');
            rest.chars().next().is_some_and(|c| c.is_ascii_digit())
        })
    };
    let exponent_after = |key: &str| {
        l.match_indices(key).any(|(i, _)| {
            let rest = &l[i + key.len()..];
            let word: String = rest.chars().take_while(|c| !c.is_whitespace() && *c != ',' && *c != ')').collect();
            word.starts_with(|c: char| c.is_ascii_digit()) && word.contains("e-")
        })
    };
    l.contains("(tested")
        || l.contains("better than")
        || l.contains("off by up to")
        || digit_after("within ")
        || digit_after("up to ") && l.contains('%')
        || digit_after("at most ") && l.contains('%')
        || exponent_after(" to ")
        || exponent_after("to ≤ ")
}

#[test]
fn every_registered_claim_is_in_its_document_and_names_a_test_that_exists() {
    for &(doc, fragment, file, test) in CLAIMS {
        let text = std::fs::read_to_string(root().join(doc)).expect(doc);
        let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains(fragment), "{doc}: the claim '{fragment}' is gone: update the registry");
        let source = std::fs::read_to_string(root().join(file)).unwrap_or_else(|_| panic!("{file} is missing"));
        if test != "measured" {
            assert!(source.contains(&format!("fn {test}(")), "{file} has no test fn {test} (claim '{fragment}')");
        }
    }
}

#[test]
fn every_quantitative_claim_line_is_registered() {
    let mut missing = Vec::new();
    for doc in ["README.md", "docs/theory.md"] {
        let text = std::fs::read_to_string(root().join(doc)).expect(doc);
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if !is_claim(line) {
                continue;
            }
            // A fragment may wrap: compare with this line and its neighbours.
            let window = lines[i.saturating_sub(1)..(i + 2).min(lines.len())].join(" ");
            let window = window.split_whitespace().collect::<Vec<_>>().join(" ");
            let line_flat = line.split_whitespace().collect::<Vec<_>>().join(" ");
            let covered = CLAIMS.iter().any(|&(d, fragment, _, _)| {
                d == doc && window.contains(fragment) && {
                    // The fragment must touch this line, not only a neighbour.
                    let words: Vec<&str> = fragment.split_whitespace().collect();
                    words.iter().any(|w| w.len() > 2 && line_flat.contains(w))
                }
            });
            if !covered {
                missing.push(format!("{doc}:{}: {}", i + 1, line.trim()));
            }
        }
    }
    assert!(missing.is_empty(), "claims without a registered test:\n{}", missing.join("\n"));
}

#[test]
fn the_claim_detector_sees_claims_and_not_prose() {
    assert!(is_claim("W matches the linear W to 2e-6 at"));
    assert!(is_claim("within 2e-5 of 1 at"));
    assert!(is_claim("overstates it by up to 14 % (h' = 2.5)"));
    assert!(is_claim("the steady state is solved (tested)"));
    assert!(!is_claim("both off by default so that the"));
    assert!(!is_claim("up to 200 cavities"));
    assert!(!is_claim("from 1e-4 to 1e4"));
}
