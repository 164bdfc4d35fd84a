//! Unit tests of the 3×3 solvers against each other and their residual.

use super::{RESIDUAL_TOL, Response, abs1, condition3, eliminate3, nalgebra_inverse3, nalgebra3};
use crate::error::LinearError;
use crate::system::SystemParams;
use faer::c64;
use faer::linalg::solvers::Solve;

fn c(re: f64, im: f64) -> c64 {
    c64::new(re, im)
}

/// A general complex matrix with entries from a fixed linear
/// congruential sequence in [−1, 1) (seeded, reproducible).
fn random_system(seed: &mut u64) -> ([[c64; 3]; 3], [c64; 3]) {
    let mut next = || {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut a = [[c(0.0, 0.0); 3]; 3];
    for row in &mut a {
        for z in row.iter_mut() {
            *z = c(next(), next());
        }
    }
    let b = [c(next(), next()), c(next(), next()), c(next(), next())];
    (a, b)
}

fn faer_reference(a: &[[c64; 3]; 3], b: &[c64; 3]) -> [c64; 3] {
    let am = faer::MatRef::from_row_major_slice(a.as_flattened(), 3, 3);
    let mut x = *b;
    am.partial_piv_lu().solve_in_place(faer::MatMut::from_column_major_slice_mut(&mut x, 3, 1));
    x
}

type Solver3 = fn(&[[c64; 3]; 3], &[c64; 3]) -> Result<Response, LinearError>;

/// Checks a 3×3 solver against faer on 2000 general dense matrices,
/// which exercise every pivot order (the seal system, with its fixed
/// zeros, does not).
fn matches_faer_on_general_matrices(solve: Solver3) {
    let mut seed = 0x5ea1_f1a7;
    for _ in 0..2000 {
        let (a, b) = random_system(&mut seed);
        let x = solve(&a, &b).unwrap();
        let r = faer_reference(&a, &b);
        let xn = r.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
        // Forward error of two backward-stable solves: κ·u·‖x‖; these
        // random matrices have κ < 1e6 except rarely, hence 1e-9.
        for (u, v) in [x.p, x.rh, x.v].iter().zip(r) {
            assert!(abs1(*u - v) <= 1e-9 * xn, "{u} vs {v}");
        }
        assert!(x.residual < 1e-15, "residual {}", x.residual);
    }
}

#[test]
fn the_fixed_elimination_matches_faer_on_general_matrices() {
    matches_faer_on_general_matrices(eliminate3);
}

#[test]
fn the_nalgebra_solve_matches_faer_on_general_matrices() {
    // On these well-conditioned matrices the cofactor fast path leaves a
    // backward error as small as the LU's (worst measured 2.9e-16).
    matches_faer_on_general_matrices(nalgebra3);
}

#[test]
fn a_pivot_in_each_row_is_found() {
    // A permuted diagonal: the pivot of column 0 sits in row k.
    for k in 0..3 {
        let mut a = [[c(0.0, 0.0); 3]; 3];
        for j in 0..3 {
            a[(k + j) % 3][j] = c(1.0 + j as f64, 0.5);
        }
        let b = [c(1.0, 0.0), c(0.0, 1.0), c(2.0, -1.0)];
        let x = eliminate3(&a, &b).unwrap();
        let xs = [x.p, x.rh, x.v];
        for j in 0..3 {
            let expected = b[(k + j) % 3] / c(1.0 + j as f64, 0.5);
            assert!((xs[j] - expected).norm() <= 1e-15 * expected.norm(), "k {k} j {j}");
        }
    }
}

#[test]
fn breakdowns_are_errors_not_nan() {
    let b = [c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)];
    let r0 = [c(1.0, 2.0), c(0.5, 0.0), c(-1.0, 1.0)];
    let r1 = [c(0.0, 1.0), c(2.0, 0.0), c(1.0, 0.0)];
    let zero = [c(0.0, 0.0); 3];
    let no_col0 = [[c(0.0, 0.0), r0[1], r0[2]], [c(0.0, 0.0), r1[1], r1[2]], [c(0.0, 0.0), c(1.0, 0.0), c(3.0, 0.0)]];
    let huge = [c(1e200, 0.0), c(0.0, 1e200), c(1.0, 0.0)];
    let nan = [c(f64::NAN, 0.0), c(1.0, 0.0), c(0.0, 0.0)];
    let inf = [c(1.0, 0.0), c(f64::INFINITY, 0.0), c(0.0, 0.0)];
    for a in [[r0, zero, r1], no_col0, [huge, r1, r0], [nan, r1, r0], [r0, r1, inf]] {
        match eliminate3(&a, &b) {
            Err(LinearError::Singular { residual }) => assert!(!residual.is_nan()),
            other => panic!("{a:?} gave {other:?}"),
        }
        match nalgebra3(&a, &b) {
            Err(LinearError::Singular { residual }) => assert!(!residual.is_nan()),
            other => panic!("nalgebra: {a:?} gave {other:?}"),
        }
    }
}

#[test]
fn the_residual_test_certifies_backward_stability_not_conditioning() {
    // Rank 2 in exact arithmetic (row 2 = row 0 + row 1, exactly
    // representable): rounding leaves a pivot of ~1e-16 and a solution
    // of ~1e15 that solves a neighbouring system to the last bit. The
    // residual test accepts it, as it accepts faer's; what it guarantees
    // is a backward error below RESIDUAL_TOL, which this checks.
    let r0 = [c(1.0, 2.0), c(0.5, 0.0), c(-1.0, 1.0)];
    let r1 = [c(0.0, 1.0), c(2.0, 0.0), c(1.0, 0.0)];
    let r2 = [r0[0] + r1[0], r0[1] + r1[1], r0[2] + r1[2]];
    let a = [r0, r1, r2];
    let b = [c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)];
    let x = eliminate3(&a, &b).unwrap();
    let xs = [x.p, x.rh, x.v];
    let an = 7.5; // ‖A‖∞ with |z| = |Re| + |Im|: row 2, 4 + 2.5 + 1.
    let r = (0..3).map(|i| abs1(a[i][0] * xs[0] + a[i][1] * xs[1] + a[i][2] * xs[2] - b[i])).fold(0.0, f64::max);
    let xn = xs.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
    assert!(xn > 1e12, "the solution blows up: ‖x‖ {xn}");
    assert!(r / (an * xn + 1.0) <= RESIDUAL_TOL);
    assert!((x.residual - r / (an * xn + 1.0)).abs() <= 1e-12 * x.residual, "{}", x.residual);
}

#[test]
fn condition_numbers_of_known_matrices() {
    let z = c(0.0, 0.0);
    // Diagonal: ‖A‖ = |4 + 4i|₁ = 8, ‖A⁻¹‖ = max(1, 1/2, 8/32) = 1.
    let d = [[c(1.0, 0.0), z, z], [z, c(0.0, 2.0), z], [z, z, c(4.0, 4.0)]];
    assert!((condition3(&d) - 8.0).abs() <= 1e-15 * 8.0);
    // A shear: A and A⁻¹ = [[1, −t, 0], …] both have norm 1 + |t|₁.
    for t in [c(1e3, 0.0), c(3e5, -7e5)] {
        let a = [[c(1.0, 0.0), t, z], [z, c(1.0, 0.0), z], [z, z, c(1.0, 0.0)]];
        let expected = (1.0 + abs1(t)).powi(2);
        assert!((condition3(&a) - expected).abs() <= 1e-12 * expected, "{} vs {expected}", condition3(&a));
    }
    // Singular: infinite.
    let s = [[c(1.0, 0.0), z, z], [z, z, z], [z, z, c(1.0, 0.0)]];
    assert_eq!(condition3(&s), f64::INFINITY);
}

#[test]
fn the_error_bound_is_two_kappa_eta_times_the_solution_norm() {
    // η is at least the machine epsilon: with κ = 1e4 and ‖x‖ = 3 the
    // bound is 2e4 ε/(1 − 2e4 ε) · 3.
    let z = c(0.0, 0.0);
    let r = Response { p: c(1.0, -2.0), rh: c(0.5, 0.0), v: z, residual: 1e-18 };
    let k_eta = 2e4 * f64::EPSILON;
    assert!((r.p_error_bound(1e4) - k_eta / (1.0 - k_eta) * 3.0).abs() <= 1e-15 * r.p_error_bound(1e4));
    // A larger backward error counts as it is.
    let r2 = Response { residual: 1e-10, ..r };
    assert!((r2.p_error_bound(1e4) - 2e-6 / (1.0 - 2e-6) * 3.0).abs() <= 1e-12 * r2.p_error_bound(1e4));
    // Past 2κη = 1/2 nothing is vouched for.
    assert_eq!(r.p_error_bound(1.2e15), f64::INFINITY);
}

#[test]
fn a_zero_right_side_gives_the_zero_solution() {
    let (a, _) = random_system(&mut 7);
    let x = eliminate3(&a, &[c(0.0, 0.0); 3]).unwrap();
    assert_eq!([x.p, x.rh, x.v], [c(0.0, 0.0); 3]);
    assert_eq!(x.residual, 0.0);
}

#[test]
fn an_ill_conditioned_system_falls_back_to_the_nalgebra_lu() {
    // U·diag(1, 1e-6, 1e-12)·Vᴴ with random unitary U, V (κ ≈ 2.5e12):
    // the cofactor inverse leaves a backward error of ~1e-10, which the
    // check rejects; the LU's is ~1e-17.
    let a = [
        [
            c(-0.21186707182734899, -0.35527544759209606),
            c(-0.11644582780337079, -0.46495333800506033),
            c(0.06894696364479991, 0.11211282340337012),
        ],
        [
            c(-0.4489230434036846, -0.07680699844059943),
            c(-0.47246629450202365, -0.23513020626758244),
            c(0.1431596887797929, 0.022488979894065002),
        ],
        [
            c(-0.11975344727763934, -0.12767411922846045),
            c(-0.09024102213588842, -0.18165374276287982),
            c(0.03865325953235127, 0.040100477453095904),
        ],
    ];
    let b = [c(1.0, 0.0), c(0.0, 1.0), c(1.0, -1.0)];
    match nalgebra_inverse3(&a, &b) {
        Err(LinearError::Singular { residual }) => assert!(residual > 1e-11, "{residual}"),
        other => panic!("the cofactor inverse should fail the check here: {other:?}"),
    }
    let x = nalgebra3(&a, &b).unwrap();
    assert!(x.residual < 1e-15, "residual {}", x.residual);
    // Two solves with backward error ≤ ε differ by at most ~4κε‖x‖.
    let kappa = condition3(&a);
    assert!(kappa > 1e12 && kappa < 1e13, "κ {kappa}");
    let r = faer_reference(&a, &b);
    let xn = r.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
    for (u, w) in [x.p, x.rh, x.v].iter().zip(r) {
        assert!(abs1(*u - w) <= 4.0 * kappa * f64::EPSILON * xn, "{u} vs {w}");
    }
}

#[test]
fn the_seal_system_takes_the_cofactor_path_at_physical_omega() {
    // The default case's ẽh′ = −0.4, h′ = 2.87 over Ω = 0.1 … 100 and
    // σ = 0 … 3: the inverse alone passes the check, so solve_nalgebra
    // costs one cofactor inverse there.
    for omega in [0.1, 1.0, 10.0, 100.0] {
        for sigma in [0.0, 0.5, 3.0] {
            for b in crate::Barotropy::ALL {
                let p = SystemParams::from_hat(omega, sigma, -0.4, 2.87, 1.4, b, crate::Options::default()).unwrap();
                let (a, rhs) = p.assemble();
                let r = nalgebra_inverse3(&a, &rhs).unwrap();
                assert!(r.residual < 1e-15, "Ω {omega} σ {sigma}: {}", r.residual);
            }
        }
    }
}
