//! The block solve, its certificate and the dense LU against each other.

use super::certificate::{CERTIFICATE_C, UNIT_ROUNDOFF, eliminate_certified, summarize};
use super::{BlockStore, Rows, ZERO, back_substitute, residual_structured, solve, solve_dense};
use crate::cavity::{Barotropy, Options, abs1};
use crate::solve::RESIDUAL_TOL;
use faer::c64;
use proptest::prelude::*;

/// ρ = ‖|L||U|‖∞/‖A‖∞ of Gaussian elimination without pivoting on the
/// dense system, unknowns and rows reordered to (Rh_k, V_k, P_k) and
/// (energy_k, momentum_k, mass_k): the growth the summary's certificate
/// accumulates, computed here from the whole matrix.
fn dense_growth(rows: &Rows<'_>) -> f64 {
    let mut blocks = Vec::new();
    rows.blocks_into(&mut blocks);
    let nc = blocks.len();
    let n = 3 * nc;
    // Block row r (mass 0, energy 1, momentum 2) and column j (P, Rh, V)
    // of cavity c go to position 3c + perm[r] / 3c + perm[j].
    let perm = [2usize, 0, 1];
    let mut a = vec![vec![ZERO; n]; n];
    for (c, blk) in blocks.iter().enumerate() {
        for r in 0..3 {
            for j in 0..3 {
                a[3 * c + perm[r]][3 * c + perm[j]] = blk.d[r][j];
                if c > 0 {
                    a[3 * c + perm[r]][3 * (c - 1) + perm[j]] = blk.l[r][j];
                }
            }
        }
        if c + 1 < nc {
            a[3 * c + perm[0]][3 * (c + 1) + perm[0]] = blk.up;
        }
    }
    let a_norm = a.iter().map(|r| r.iter().map(|z| abs1(*z)).sum::<f64>()).fold(0.0, f64::max);
    let mut u = a.clone();
    let mut l = vec![vec![ZERO; n]; n];
    for k in 0..n {
        l[k][k] = c64::new(1.0, 0.0);
        for r in k + 1..n {
            let m = u[r][k] / u[k][k];
            l[r][k] = m;
            for j in k..n {
                let t = u[k][j];
                u[r][j] -= m * t;
            }
        }
    }
    let lu = (0..n)
        .map(|r| (0..n).map(|j| abs1(l[r][j]) * u[j].iter().map(|z| abs1(*z)).sum::<f64>()).sum::<f64>())
        .fold(0.0, f64::max);
    lu / a_norm
}

#[derive(Debug, Clone)]
struct Case {
    g: Vec<f64>,
    omega: Vec<f64>,
    doppler: Vec<f64>,
    sigma: Vec<f64>,
    a: Vec<c64>,
    fv: Vec<c64>,
}

fn rows<'a>(c: &'a Case, barotropy: Barotropy, options: Options) -> Rows<'a> {
    Rows {
        gamma: 1.4,
        g: &c.g,
        omega: &c.omega,
        doppler: &c.doppler,
        sigma: &c.sigma,
        gap_forcing: &c.a,
        volume_forcing: &c.fv,
        inflow: None,
        cells: None,
        barotropy,
        options,
    }
}

fn case() -> impl Strategy<Value = Case> {
    (2usize..7).prop_flat_map(|nc| {
        (
            proptest::collection::vec(0.0f64..4.0, nc + 1),
            proptest::collection::vec(0.05f64..60.0, nc),
            proptest::collection::vec(-2.0f64..2.0, nc),
            proptest::collection::vec(-3.0f64..3.0, nc),
            proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), nc + 1),
            proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), nc),
        )
            .prop_map(|(g, omega, doppler, sigma, a, fv)| Case {
                g,
                omega,
                doppler,
                sigma,
                a: a.into_iter().map(|(x, y)| c64::new(x, y)).collect(),
                fv: fv.into_iter().map(|(x, y)| c64::new(x, y)).collect(),
            })
    })
}

const BAROTROPIES: [Barotropy; 3] = [Barotropy::HigherOrder, Barotropy::Isentropic, Barotropy::Isothermal];

proptest! {
    /// The growth accumulated per cavity bounds the growth of the whole
    /// elimination from above, within the factor its products of
    /// |·|₁ norms may add (|ab|₁ ≤ |a|₁|b|₁): the certificate is neither
    /// optimistic nor far off.
    #[test]
    fn the_certificate_bounds_the_growth_of_the_elimination(c in case(), b in 0usize..3, opt in 0u8..4) {
        let options = Options { exit_temperature: opt & 1 != 0, throughflow_momentum: opt & 2 != 0 };
        let r = rows(&c, BAROTROPIES[b], options);
        let dense = dense_growth(&r);
        if let Some(s) = summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)) {
            let rho = s.bound / (CERTIFICATE_C * UNIT_ROUNDOFF);
            prop_assert!(rho >= dense * (1.0 - 1e-9), "rho {rho} below the dense growth {dense}");
            prop_assert!(rho <= 2.0 * dense, "rho {rho} far above the dense growth {dense}");
        } else {
            // Refused only for growth near or beyond the bound (the
            // accumulated ρ is at most twice the dense one), or a zero pivot.
            prop_assert!(2.0 * CERTIFICATE_C * UNIT_ROUNDOFF * dense > RESIDUAL_TOL || !dense.is_finite());
        }
    }

    /// The folded sum equals Σ c_k P_k of the full structured solve, and
    /// the full solve's measured backward error stays below the bound.
    #[test]
    fn the_folded_sum_is_the_sum_of_the_solution(c in case(), b in 0usize..3, opt in 0u8..4) {
        let options = Options { exit_temperature: opt & 1 != 0, throughflow_momentum: opt & 2 != 0 };
        let r = rows(&c, BAROTROPIES[b], options);
        let weight = |k: usize| c64::new(1.0 + k as f64, 0.5 - k as f64);
        let pair = |k: usize| (weight(k), 0.0);
        let mut store = BlockStore::default();
        let mut x = Vec::new();
        if let (Some(s), Some(bound)) = (summarize(&r, pair), eliminate_certified(&r, &mut store, &mut x)) {
            // The full solve is the same elimination; its bound, held
            // against x̂'s norms, is never looser.
            prop_assert!(bound <= s.bound, "{bound} above the summary's {}", s.bound);
            let full: c64 = x.iter().enumerate().map(|(k, xk)| weight(k) * xk[0]).sum();
            let mag: f64 = x.iter().enumerate().map(|(k, xk)| abs1(weight(k)) * abs1(xk[0])).sum();
            prop_assert!(abs1(s.sum - full) <= 1e-13 * mag.max(f64::MIN_POSITIVE), "{:?} vs {full:?}", s.sum);
            let res = residual_structured(&r, &x).unwrap();
            prop_assert!(res <= bound, "residual {res} above the certificate {bound}");
        }
    }
}

fn high_nd_case() -> impl Strategy<Value = Case> {
    (case(), 2.0f64..5.0, any::<bool>()).prop_map(|(mut c, decades, negative)| {
        // σ = ND a_c/(ωR) of 10² to 10⁵, one sign for the seal, each
        // cavity within a factor two of the others (a stepped seal's R̄_k).
        let s = if negative { -10f64.powf(decades) } else { 10f64.powf(decades) };
        for (k, sigma) in c.sigma.iter_mut().enumerate() {
            *sigma = s * (1.0 + 0.15 * k as f64);
        }
        c
    })
}

proptest! {
    /// At a high ND the growth of the elimination is σ times ‖A‖ (the
    /// Schur complement's Ω σ²/d₂₂), so the a priori bound c u ρ fails
    /// past σ ≈ 10²; held against x̂, whose V is σ/d₂₂ times its P, the
    /// full solve's bound stays within [`RESIDUAL_TOL`], and it is a bound:
    /// the residual measured on the rows is below it.
    #[test]
    fn the_full_solve_is_certified_at_a_high_nd(c in high_nd_case(), b in 0usize..3, opt in 0u8..4) {
        let options = Options { exit_temperature: opt & 1 != 0, throughflow_momentum: opt & 2 != 0 };
        let r = rows(&c, BAROTROPIES[b], options);
        let (mut store, mut x) = (BlockStore::default(), Vec::new());
        let Some(bound) = eliminate_certified(&r, &mut store, &mut x) else {
            // A zero pivot: only where a Doppler ratio vanishes.
            prop_assert!(c.doppler.iter().any(|d| d.abs() < 1e-3));
            return Ok(());
        };
        let res = residual_structured(&r, &x).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        prop_assert!(res <= bound, "residual {res} above the bound {bound}");
        let sigma_max = c.sigma.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        let d22_min = c.doppler.iter().fold(f64::INFINITY, |m, d| m.min(d.abs()));
        if d22_min > 0.05 {
            prop_assert!(bound <= RESIDUAL_TOL, "bound {bound} at sigma {sigma_max}");
        }
        if let Some(s) = summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)) {
            prop_assert!(bound <= s.bound);
        }
    }
}

/// The a priori bound fails at ND 10⁵ where the a posteriori one holds,
/// for the 11-fin seal of the README's speed table in its rows' terms
/// (Ω ≈ 5, σ ≈ 0.19 ND at ω = 2π 2450 rad/s, g ≈ 1).
#[test]
fn the_a_priori_bound_fails_where_the_a_posteriori_one_holds() {
    let c = Case {
        g: vec![1.1; 11],
        omega: vec![5.0; 10],
        doppler: vec![1.0; 10],
        sigma: vec![0.19e5; 10],
        a: vec![c64::new(40.0, 0.0); 11],
        fv: vec![c64::new(0.8, 0.0); 10],
    };
    let r = rows(&c, Barotropy::HigherOrder, Options::default());
    assert!(summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)).is_none(), "the a priori bound holds");
    let (mut store, mut x) = (BlockStore::default(), Vec::new());
    let bound = eliminate_certified(&r, &mut store, &mut x).unwrap();
    // c u (lu_pr x_pr + lu_v x_v)/(‖A‖ ‖x‖) with both products ≈ ‖A‖ ‖x‖:
    // at most 2 c u ≈ 1.4e-14 up to the cavities' spread.
    assert!(bound < 5.0 * CERTIFICATE_C * UNIT_ROUNDOFF, "{bound}");
    assert!(residual_structured(&r, &x).unwrap() <= bound);
}

/// A frozen wave without the through-flow exchange has a zero V pivot:
/// no summary, the caller pivots. Close to it the growth is beyond the
/// bound and the summary is refused too.
#[test]
fn frozen_and_nearly_frozen_waves_are_refused() {
    let mut c = Case {
        g: vec![1.0, 0.8, 0.9, 1.2],
        omega: vec![20.0; 3],
        doppler: vec![1.0, 0.0, 1.0],
        sigma: vec![0.7; 3],
        a: vec![c64::new(1.0, 0.0); 4],
        fv: vec![c64::new(0.5, 0.0); 3],
    };
    let r = rows(&c, Barotropy::HigherOrder, Options::default());
    assert!(summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)).is_none());
    c.doppler[1] = 1e-9;
    let r = rows(&c, Barotropy::HigherOrder, Options::default());
    assert!(dense_growth(&r) > 1e6);
    assert!(summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)).is_none());
    // The full solve's bound is as loose; it measures the residual of its
    // solution instead (or pivots), and agrees with the dense LU.
    let (mut store, mut x) = (BlockStore::default(), Vec::new());
    let bound = eliminate_certified(&r, &mut store, &mut x).unwrap();
    assert!(bound > RESIDUAL_TOL, "{bound}");
    let res = solve(&r, &mut store, &mut x).unwrap();
    assert!(res <= RESIDUAL_TOL && res < bound, "{res} vs {bound}");
    let (dense, _) = solve_dense(&r).unwrap();
    for (a, b) in x.iter().zip(&dense) {
        for (p, q) in a.iter().zip(b) {
            assert!(abs1(p - q) <= 1e-6 * abs1(*q).max(1.0), "{p} vs {q}");
        }
    }
    // With the exchange the V pivot is regular: the summary is certified.
    let ex = Options { exit_temperature: false, throughflow_momentum: true };
    c.doppler[1] = 0.0;
    let r = rows(&c, Barotropy::HigherOrder, ex);
    let s = summarize(&r, |_| (c64::new(1.0, 0.0), 0.0)).unwrap();
    assert!(s.bound < 1e-13, "{}", s.bound);
}

/// The coupling of cavity 2 to cavity 1 (the L block) from the table
/// against docs/theory.md §8's rows written out by hand, g_2 = 0.8,
/// Ω_2 = 2, γ = 1.4: mass −(1 + g_2) P⁻ (with the exit temperature
/// ½(P⁻ − Rh⁻) more), the HO energy row's −(P⁻ − Rh⁻) moved to the
/// left (none for CV and isothermal), the exchange's i/(γΩ) V⁻; the
/// first cavity has none.
#[test]
fn the_upstream_coupling_from_the_table_is_the_rows_written_out() {
    let c = Case {
        g: vec![1.0, 0.8, 0.9, 1.2],
        omega: vec![3.0, 2.0, 5.0],
        doppler: vec![1.0; 3],
        sigma: vec![0.7; 3],
        a: vec![c64::new(1.0, 0.0); 4],
        fv: vec![c64::new(0.5, 0.0); 3],
    };
    let z = c64::new;
    let both = Options { exit_temperature: true, throughflow_momentum: true };
    let ho = rows(&c, Barotropy::HigherOrder, both).block(1).l;
    let expected = [
        [z(0.5 - 1.8, 0.0), z(-0.5, 0.0), z(0.0, 0.0)],
        [z(-1.0, 0.0), z(1.0, 0.0), z(0.0, 0.0)],
        [z(0.0, 0.0), z(0.0, 0.0), z(0.0, 1.0 / 2.8)],
    ];
    for (r, row) in expected.iter().enumerate() {
        for (k, e) in row.iter().enumerate() {
            assert!((ho[r][k] - e).norm() < 1e-15, "HO L[{r}][{k}] = {} against {e}", ho[r][k]);
        }
    }
    for b in [Barotropy::Isentropic, Barotropy::Isothermal] {
        let l = rows(&c, b, Options::default()).block(1).l;
        assert_eq!(l[0], [z(-1.8, 0.0), z(0.0, 0.0), z(0.0, 0.0)], "{b:?}");
        assert_eq!(l[1], [ZERO; 3], "{b:?}");
        assert_eq!(l[2], [ZERO; 3], "{b:?}");
    }
    assert_eq!(rows(&c, Barotropy::HigherOrder, both).block(0).l, [[ZERO; 3]; 3]);
}

#[test]
fn the_back_substitution_gives_x_its_largest_parts_and_says_what_is_not_finite() {
    // x_k = y_k − z_k P_{k+1} from the last cavity up, against the loop
    // written out; its largest |P| or |Rh| and |V| (|·|₁).
    let z = c64::new;
    let store = |y: Vec<[c64; 3]>, zs: Vec<[c64; 3]>| BlockStore { y, z: zs };
    let y = vec![
        [z(1.0, -2.0), z(0.5, 0.0), z(-3.0, 1.0)],
        [z(2.0, 1.0), z(-1.0, 4.0), z(0.25, 0.0)],
        [z(-1.5, 0.5), z(0.0, 2.0), z(1.0, -1.0)],
    ];
    let zs = vec![[z(0.5, 0.5), z(-1.0, 0.0), z(2.0, -1.0)], [z(0.0, 1.0), z(3.0, 0.0), z(-0.5, 0.5)], [ZERO; 3]];
    let mut x = Vec::new();
    let norms = back_substitute(&store(y.clone(), zs.clone()), &mut x);
    let mut want = vec![[ZERO; 3]; 3];
    let mut next = ZERO;
    for c in (0..3).rev() {
        for r in 0..3 {
            want[c][r] = y[c][r] - zs[c][r] * next;
        }
        next = want[c][0];
    }
    assert_eq!(x, want);
    let pr = want.iter().flat_map(|v| [abs1(v[0]), abs1(v[1])]).fold(0.0, f64::max);
    let v = want.iter().map(|v| abs1(v[2])).fold(0.0, f64::max);
    assert_eq!(norms, [pr, v]);
    // One part that is not finite, wherever it is: both norms are NaN
    // (f64::max alone would pass over a NaN); huge finite parts are finite.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (c, r, im) in [(0, 0, false), (1, 2, true), (2, 1, false), (2, 2, true)] {
            let mut y = y.clone();
            if im {
                y[c][r].im = bad
            } else {
                y[c][r].re = bad
            }
            let norms = back_substitute(&store(y, zs.clone()), &mut x);
            assert!(norms[0].is_nan() && norms[1].is_nan(), "{bad} at {c} {r}: {norms:?}");
        }
    }
    let big = vec![[z(f64::MAX, -f64::MAX), z(f64::MAX, f64::MAX), z(-f64::MAX, 0.0)]];
    let norms = back_substitute(&store(big, vec![[ZERO; 3]]), &mut x);
    assert_eq!(norms, [f64::INFINITY, f64::MAX], "|·|₁ of the largest doubles overflows, but they are finite");
}
