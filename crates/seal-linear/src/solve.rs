//! Solving the 3×3 harmonic system of `system` (docs/theory.md §3): the
//! [`Response`], its residual check and condition number, and three
//! solvers: faer's partial-pivot LU (the reference, with a reusable
//! workspace), nalgebra's LU (the cross-check) and a fixed-size elimination
//! (the hot path).

use crate::cavity::abs1;
use crate::error::LinearError;
use crate::system::SystemParams;
use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use serde::Serialize;

/// The tolerance on the normwise relative residual
/// ‖A x − b‖ / (‖A‖ ‖x‖ + ‖b‖) above which a solve is rejected as singular.
/// The norms are infinity norms with |z| measured as |Re z| + |Im z| (within
/// √2 of the modulus, and free of square roots in the hot path). A
/// backward-stable LU gives about 1e-16; for a 3×3 partial-pivot LU the
/// growth factor is at most (1 + √2)² with these pivots, so a finite
/// solution fails the test only after an overflow or underflow.
pub const RESIDUAL_TOL: f64 = 1e-12;

/// The solution of the harmonic system: complex amplitudes per unit Δθ of
/// p̃ = p′/p_c, ρ̃ = ρ′/ρ_c and ṽ_θ = γ v_θ/a_c, with q = Im(Q e^{iη}),
/// θ = Δθ sin η (so Re Q is the in-phase and Im Q the out-of-phase part).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Response {
    /// P, the pressure amplitude.
    pub p: c64,
    /// Rh, the density amplitude.
    pub rh: c64,
    /// V, the circumferential-velocity amplitude.
    pub v: c64,
    /// The normwise relative residual of the solve.
    pub residual: f64,
}

impl Response {
    /// The hat pressure p̂ = P/ε = P h′/F_a (Eq. 25); `None` when F_a = 0.
    pub fn p_hat(&self, params: &SystemParams) -> Option<c64> {
        params.epsilon().map(|e| self.p / e)
    }
}

impl Response {
    /// A bound on the absolute error |ΔP| (measured as |Re| + |Im|) of the
    /// computed P, given the condition number κ of the system
    /// ([`condition_number`]): 2κη/(1 − 2κη)·‖x‖∞ with η the backward error
    /// ([`Response::residual`], at least the machine epsilon). It holds to
    /// first order in the rounding of the residual itself, and is ∞ once
    /// 2κη ≥ 1/2 (no digit of P can be vouched for).
    pub fn p_error_bound(&self, kappa: f64) -> f64 {
        let x_norm = max2(max2(abs1(self.p), abs1(self.rh)), abs1(self.v));
        self.relative_error_bound(kappa) * x_norm
    }

    /// The normwise relative forward error bound ‖Δx‖∞/‖x‖∞ ≤ 2κη/(1 − 2κη)
    /// of the whole solution (η the backward error, at least the machine
    /// epsilon), ∞ once 2κη ≥ 1/2. It bounds
    /// |Δp| relative to the largest component, so a p that is itself near
    /// zero (a W̃ near its sign change) is still known to this many digits
    /// of the solution's scale.
    pub fn relative_error_bound(&self, kappa: f64) -> f64 {
        let k_eta = 2.0 * kappa * self.residual.max(f64::EPSILON);
        if k_eta < 0.5 { k_eta / (1.0 - k_eta) } else { f64::INFINITY }
    }
}

/// The condition number κ∞(A) = ‖A‖∞ ‖A⁻¹‖∞ of the assembled system, with
/// |z| measured as |Re z| + |Im z| (a submultiplicative norm on ℂ, so the
/// usual perturbation bounds hold), from three fixed-size solves for the
/// columns of A⁻¹; ∞ when one of them breaks down. A backward-stable solve
/// loses about log10 κ digits: near an acoustic resonance at large Ω the
/// two O(Ω) terms of row 1 cancel and κ grows like Ω².
pub fn condition_number(params: &SystemParams) -> f64 {
    condition3(&params.assemble().0)
}

/// κ∞ of any 3×3 matrix, as [`condition_number`].
fn condition3(a: &[[c64; 3]; 3]) -> f64 {
    let one = c64::new(1.0, 0.0);
    let zero = c64::new(0.0, 0.0);
    let mut inv_row_sums = [0.0; 3];
    for e in [[one, zero, zero], [zero, one, zero], [zero, zero, one]] {
        let Ok(col) = eliminate3(a, &e) else { return f64::INFINITY };
        for (sum, z) in inv_row_sums.iter_mut().zip([col.p, col.rh, col.v]) {
            *sum += abs1(z);
        }
    }
    let row_norm = |i: usize| abs1(a[i][0]) + abs1(a[i][1]) + abs1(a[i][2]);
    let a_norm = max2(max2(row_norm(0), row_norm(1)), row_norm(2));
    a_norm * max2(max2(inv_row_sums[0], inv_row_sums[1]), inv_row_sums[2])
}

/// The larger of two finite numbers (a plain comparison: the callers reject
/// non-finite solutions separately, so NaN handling is not needed here).
#[inline(always)]
fn max2(u: f64, v: f64) -> f64 {
    if u > v { u } else { v }
}

/// Checks a candidate solution: finite, and a normwise relative residual
/// ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞) below [`RESIDUAL_TOL`]. Written as
/// independent straight-line expressions so that it costs little on top of
/// the solve.
#[inline(always)]
fn checked(a: &[[c64; 3]; 3], b: &[c64; 3], x: [c64; 3]) -> Result<Response, LinearError> {
    // v·0 is 0 for finite v and NaN for ±∞ or NaN: the sum is 0 exactly
    // when every component is finite (and cannot overflow).
    let finite = x.iter().map(|z| z.re * 0.0 + z.im * 0.0).sum::<f64>() == 0.0;
    if !finite {
        return Err(LinearError::Singular { residual: f64::INFINITY });
    }
    let row = |i: usize| a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] - b[i];
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let row_norm = |i: usize| abs1(a[i][0]) + abs1(a[i][1]) + abs1(a[i][2]);
    let a_norm = max2(max2(row_norm(0), row_norm(1)), row_norm(2));
    let norm3 = |v: [c64; 3]| max2(max2(abs1(v[0]), abs1(v[1])), abs1(v[2]));
    let scale = a_norm * norm3(x) + norm3(*b);
    let r_norm = norm3([r0, r1, r2]);
    // scale = 0 only for A = 0 and b = 0 (x = 0, residual 0).
    let residual = if scale > 0.0 { r_norm / scale } else { r_norm };
    // A NaN or overflowed residual fails the comparison.
    if residual <= RESIDUAL_TOL {
        Ok(Response { p: x[0], rh: x[1], v: x[2], residual })
    } else {
        Err(LinearError::Singular { residual: if residual.is_nan() { f64::INFINITY } else { residual } })
    }
}

/// Solves the system with faer's partial-pivot LU on a freshly allocated
/// `Mat<c64>`, and checks the residual.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
///
/// # Examples
/// ```
/// use seal_linear::{Barotropy, Options, SystemParams, solve_faer};
/// let p = SystemParams::from_hat(0.1, 1.0, -0.2, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
/// let x = solve_faer(&p).unwrap();
/// let p_hat = x.p_hat(&p).unwrap();
/// assert!((p_hat.im + 0.00764).abs() < 1e-5); // docs/theory.md §4, exact form
/// ```
pub fn solve_faer(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    // Views of the stack arrays: faer's LU copies A into its own Mat.
    // The solution overwrites a stack copy of b.
    let am = faer::MatRef::from_row_major_slice(a.as_flattened(), 3, 3);
    let mut x = b;
    am.partial_piv_lu().solve_in_place(faer::MatMut::from_column_major_slice_mut(&mut x, 3, 1));
    checked(&a, &b, x)
}

/// Reusable storage for repeated faer solves of the 3×3 system: the matrix,
/// right side and LU permutation live in this struct, so a loop of solves
/// allocates nothing after the first.
pub struct FaerWorkspace {
    lu: Mat<c64>,
    rhs: Mat<c64>,
    perm_fwd: [usize; 3],
    perm_bwd: [usize; 3],
    stack: faer::dyn_stack::MemBuffer,
}

impl std::fmt::Debug for FaerWorkspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaerWorkspace").finish_non_exhaustive()
    }
}

impl Default for FaerWorkspace {
    fn default() -> Self {
        Self::new()
    }
}

impl FaerWorkspace {
    /// Allocates the storage for 3×3 solves.
    pub fn new() -> Self {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        let par = faer::Par::Seq;
        let req = factor::lu_in_place_scratch::<usize, c64>(3, 3, par, Default::default())
            .or(solve::solve_in_place_scratch::<usize, c64>(3, 1, par));
        Self {
            lu: Mat::zeros(3, 3),
            rhs: Mat::zeros(3, 1),
            perm_fwd: [0; 3],
            perm_bwd: [0; 3],
            stack: faer::dyn_stack::MemBuffer::new(req),
        }
    }

    /// Solves the system in this workspace and checks the residual.
    ///
    /// # Errors
    /// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
    /// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
    pub fn solve(&mut self, params: &SystemParams) -> Result<Response, LinearError> {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        use faer::{Conj, dyn_stack::MemStack, perm::PermRef};
        let (a, b) = params.assemble();
        for (i, row) in a.iter().enumerate() {
            for (j, z) in row.iter().enumerate() {
                self.lu[(i, j)] = *z;
            }
            self.rhs[(i, 0)] = b[i];
        }
        let par = faer::Par::Seq;
        let stack = MemStack::new(&mut self.stack);
        let (_, perm) = factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm_fwd,
            &mut self.perm_bwd,
            par,
            stack,
            Default::default(),
        );
        let _ = perm;
        let perm = PermRef::new_checked(&self.perm_fwd, &self.perm_bwd, 3);
        let stack = MemStack::new(&mut self.stack);
        solve::solve_in_place_with_conj(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            Conj::No,
            self.rhs.as_mut(),
            par,
            stack,
        );
        checked(&a, &b, [self.rhs[(0, 0)], self.rhs[(1, 0)], self.rhs[(2, 0)]])
    }
}

/// Solves the system with nalgebra's fixed-size `Matrix3<Complex<f64>>`,
/// allocation-free. The fast path is nalgebra's closed-form 3×3 inverse
/// (`Matrix3::try_inverse`, cofactors over the determinant), x = A⁻¹ b.
/// A cofactor inverse is not backward stable: its backward error
/// grows with the condition number (measured on random complex matrices:
/// ~1e-14 at κ = 1e4, ~3e-12 at κ = 1e8), so when the residual check
/// rejects it the system is solved again with nalgebra's partial-pivot LU
/// (`Matrix3::lu`, backward error ~1e-16 at any κ) and that result is
/// checked. The seal system at physical Ω is well conditioned and takes
/// the fast path (tested over Ω = 0.1 … 100, σ = 0 … 3). Agrees with
/// [`solve_faer`] to ~κ·1e-16.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or its backward error exceeds [`RESIDUAL_TOL`].
pub fn solve_nalgebra(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    nalgebra3(&a, &b)
}

/// The two nalgebra paths of [`solve_nalgebra`] for any 3×3 system A x = b:
/// the cofactor inverse, then the LU if the check rejects that.
fn nalgebra3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    nalgebra_inverse3(a, b).or_else(|_| {
        let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
        let x = m.lu().solve(&nalgebra::Vector3::new(b[0], b[1], b[2]));
        let x = x.ok_or(LinearError::Singular { residual: f64::INFINITY })?;
        checked(a, b, [x[0], x[1], x[2]])
    })
}

/// The fast path of [`solve_nalgebra`]: x = A⁻¹ b with nalgebra's
/// closed-form `Matrix3::try_inverse`, checked.
#[inline(always)]
fn nalgebra_inverse3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let inv = m.try_inverse().ok_or(LinearError::Singular { residual: f64::INFINITY })?;
    let x = inv * nalgebra::Vector3::new(b[0], b[1], b[2]);
    checked(a, b, [x[0], x[1], x[2]])
}

/// Solves the system by Gaussian elimination with partial pivoting written
/// out for the fixed 3×3 size: the hot path of dimensional maps and N = 2
/// modes. The augmented rows [a_i0, a_i1, a_i2, b_i] are held as values
/// (registers), and a row exchange swaps values instead of memory, so the
/// whole solve, residual check included, is one inlined straight-line
/// block. nalgebra's `Matrix3::lu` is generic over the dimension (pivot
/// search, row swaps and one `axpy` per column on matrix views) and is
/// slower for the same LU and solve, without assembly or the check (the
/// README's speed table has the figures).
/// Pivots are chosen by the largest |Re| + |Im| in the column, as nalgebra
/// does, and the residual is checked as for the other solvers.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
#[inline]
pub fn solve_fixed(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    eliminate3(&a, &b)
}

/// The elimination of [`solve_fixed`] for any 3×3 system A x = b.
#[inline(always)]
fn eliminate3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    let aug = |i: usize| [a[i][0], a[i][1], a[i][2], b[i]];
    let (mut r0, mut r1, mut r2) = (aug(0), aug(1), aug(2));
    // Column 0: the largest of the three becomes the pivot row r0.
    if abs1(r1[0]) > abs1(r0[0]) {
        std::mem::swap(&mut r0, &mut r1);
    }
    if abs1(r2[0]) > abs1(r0[0]) {
        std::mem::swap(&mut r0, &mut r2);
    }
    let i0 = recip(r0[0]);
    let eliminate = |r: [c64; 4]| {
        let l = r[0] * i0;
        [r[1] - l * r0[1], r[2] - l * r0[2], r[3] - l * r0[3]]
    };
    // The reduced 2×2 rows [u_1, u_2, rhs].
    let (mut u1, mut u2) = (eliminate(r1), eliminate(r2));
    // Column 1.
    if abs1(u2[0]) > abs1(u1[0]) {
        std::mem::swap(&mut u1, &mut u2);
    }
    let i1 = recip(u1[0]);
    let l = u2[0] * i1;
    let a22 = u2[1] - l * u1[1];
    let b2 = u2[2] - l * u1[2];
    // Back substitution with the pivot reciprocals (one real division each).
    let i2 = recip(a22);
    let x2 = b2 * i2;
    let x1 = (u1[2] - u1[1] * x2) * i1;
    let x0 = (r0[3] - r0[1] * x1 - r0[2] * x2) * i0;
    checked(a, b, [x0, x1, x2])
}

/// 1/z with one real division. A zero pivot gives non-finite components and
/// a pivot beyond ~1e154 (|z|² overflows) gives 0; either way the solution
/// fails the finiteness or residual test of [`checked`], so no test is
/// needed here, on the critical path of the elimination.
#[inline(always)]
fn recip(z: c64) -> c64 {
    let s = 1.0 / (z.re * z.re + z.im * z.im);
    c64::new(z.re * s, -z.im * s)
}

#[cfg(test)]
mod tests;
