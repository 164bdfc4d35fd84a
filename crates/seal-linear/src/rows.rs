//! The cavity rows of a labyrinth with any number of fins (docs/theory.md
//! §8–§10) and their O(N) block-tridiagonal solve.
//!
//! Unknowns per cavity k = 1..N−1, normalised by the cavity's own steady
//! pressure and density: x_k = (P_k, Rh_k, V_k). With Ω_k the cavity's
//! discharge group, d_k = ω_f,k/ω its Doppler ratio (§9; 1 without swirl),
//! σ_k = ND a_c/(ω R̄_k) (signed; R̄_k the cavity's mean radius, R for a
//! straight seal, §14), g_j fin j's log-slope, ã_j the gap forcing and
//! F_v,k the volume forcing (complex for a general mode shape, §10), the rows
//! are, per unit modal amplitude:
//!
//! ```text
//! mass k:     iγΩ_k d_k Rh_k + iΩ_k σ_k V_k + (g_k + 1 + g_{k+1}) P_k − (1 + g_k) P_{k−1} − g_{k+1} P_{k+1}
//!                 = ã_k − ã_{k+1} − iγΩ_k d_k F_v,k
//! energy k:   (1 + iΩ_k d_k) P_k − (1 + iγΩ_k d_k) Rh_k = P_{k−1} − Rh_{k−1}    (HO; CV P_k = γRh_k; isothermal P_k = Rh_k)
//! momentum k: σ_k P_k + (d_k − i x/(γΩ_k)) V_k + (i x/(γΩ_k)) V_{k−1} = 0        (x = 1 with the through-flow exchange)
//! ```
//!
//! with P_0 = P_N = Rh_0 = V_0 = 0. The momentum row is §9's Ω-multiplied row
//! divided by Ω_k (not by Ω_f,k), so it stays regular where the wave is frozen
//! in the gas (d_k = 0). The exit-temperature option adds +1/2 (P_{j−1} −
//! Rh_{j−1}) to the left side of the balance of fin j's flow (§7).
//!
//! Solve: cavity k couples to every unknown of cavity k−1 (the lower block
//! L_k) and to cavity k+1 only through P_{k+1} in its mass row (the upper
//! coupling is rank one). Forward elimination keeps x_k = y_k − z_k P_{k+1}:
//! the diagonal block of cavity k loses L_k z_{k−1} from its P column and the
//! right side loses L_k y_{k−1}; each 3×3 block is solved with partial
//! pivoting for two right sides. Back substitution from the last cavity
//! (z = 0) gives every x_k. O(N) time and memory; the normwise backward error
//! of the whole system is checked afterwards ([`crate::RESIDUAL_TOL`]).

// The 3×3 block algebra reads best with explicit row and column indices.
#![allow(clippy::needless_range_loop)]

use crate::cavity::{Barotropy, Cavity, Coeffs, Options, abs1, i_times};
use crate::error::LinearError;
use crate::solve::RESIDUAL_TOL;
use faer::c64;

/// The coefficients of one labyrinth's cavity rows (docs/theory.md §8–§10).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rows<'a> {
    /// γ.
    pub gamma: f64,
    /// Log-slope g_j of every fin (N values).
    pub g: &'a [f64],
    /// Ω_k of every cavity (N − 1 values, > 0).
    pub omega: &'a [f64],
    /// ω_f,k/ω of every cavity (N − 1 values).
    pub doppler: &'a [f64],
    /// σ_k = ND a_c/(ω R̄_k) of every cavity (N − 1 values), signed.
    pub sigma: &'a [f64],
    /// ã_j per unit modal amplitude (N values).
    pub gap_forcing: &'a [c64],
    /// F_v,k per unit modal amplitude (N − 1 values).
    pub volume_forcing: &'a [c64],
    /// R̄_{k−1}/R̄_k of every cavity (1 for the first) of a stepped seal,
    /// read by the through-flow exchange (docs/theory.md §14); `None` at
    /// one radius.
    pub inflow: Option<&'a [f64]>,
    /// The honeycomb cells' storage Ω_k (ω_land,k/ω)(γ/n) φ_k of every
    /// cavity (docs/theory.md §15); `None` for smooth lands.
    pub cells: Option<&'a [f64]>,
    /// Row 2 of each cavity.
    pub barotropy: Barotropy,
    /// Exit temperature and through-flow exchange.
    pub options: Options,
}

/// One cavity's blocks: its diagonal block D, its coupling to the cavity
/// upstream L, the coefficient of P_{k+1} in its mass row, and its right side.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Block {
    d: [[c64; 3]; 3],
    l: [[c64; 3]; 3],
    up: c64,
    b: [c64; 3],
}

const ZERO: c64 = c64 { re: 0.0, im: 0.0 };

fn re(x: f64) -> c64 {
    c64::new(x, 0.0)
}

impl Rows<'_> {
    fn cavities(&self) -> usize {
        self.omega.len()
    }

    /// The blocks of every cavity, assembled once into `out`.
    fn blocks_into(&self, out: &mut Vec<Block>) {
        out.clear();
        out.extend((0..self.cavities()).map(|c| self.block(c)));
    }

    /// The blocks of cavity `c` (0-based), laid out from its coefficients
    /// ([`Rows::coeffs`]: the cavity equations are written once).
    #[inline(always)]
    fn block(&self, c: usize) -> Block {
        let (k, _) = self.coeffs(c);
        let upstream = c > 0;
        let mut d = [[ZERO; 3]; 3];
        let mut l = [[ZERO; 3]; 3];
        // Mass.
        d[0][0] = k.d00;
        d[0][1] = k.d01;
        d[0][2] = c64::new(0.0, k.d02);
        // Energy (barotropy).
        d[1][0] = k.d10;
        d[1][1] = k.d11;
        // Momentum, divided by Ω_k: regular at d_k = 0.
        d[2][0] = re(k.sigma);
        d[2][2] = k.d22;
        if upstream {
            l[0][0] = re(k.l00);
            l[0][1] = re(k.l01);
            l[1][0] = re(k.l10);
            l[1][1] = re(k.l11);
            l[2][2] = c64::new(0.0, k.t);
        }
        Block { d, l, up: re(k.up), b: [k.b0, ZERO, ZERO] }
    }
}

/// Reusable storage of the block solve: O(N).
#[derive(Debug, Clone, Default)]
pub(crate) struct BlockStore {
    y: Vec<[c64; 3]>,
    z: Vec<[c64; 3]>,
}

/// Solves the 3×3 system `a [u v] = [p q]` by partial pivoting; `None` on a
/// zero pivot.
#[inline]
fn solve3x2(mut a: [[c64; 3]; 3], mut p: [c64; 3], mut q: [c64; 3]) -> Option<([c64; 3], [c64; 3])> {
    for k in 0..3 {
        let mut piv = k;
        for r in k + 1..3 {
            if abs1(a[r][k]) > abs1(a[piv][k]) {
                piv = r;
            }
        }
        if abs1(a[piv][k]) == 0.0 {
            return None;
        }
        a.swap(k, piv);
        p.swap(k, piv);
        q.swap(k, piv);
        let inv = a[k][k].inv();
        for r in k + 1..3 {
            let f = a[r][k] * inv;
            if f != ZERO {
                for c in k..3 {
                    let t = a[k][c];
                    a[r][c] -= f * t;
                }
                p[r] -= f * p[k];
                q[r] -= f * q[k];
            }
        }
    }
    let mut u = [ZERO; 3];
    let mut v = [ZERO; 3];
    for k in (0..3).rev() {
        let mut su = p[k];
        let mut sv = q[k];
        for c in k + 1..3 {
            su -= a[k][c] * u[c];
            sv -= a[k][c] * v[c];
        }
        let inv = a[k][k].inv();
        u[k] = su * inv;
        v[k] = sv * inv;
    }
    Some((u, v))
}

/// 1/z with one real division.
#[inline(always)]
fn recip(z: c64) -> c64 {
    let s = 1.0 / (z.re * z.re + z.im * z.im);
    c64::new(z.re * s, -z.im * s)
}

/// L v for the structure of a lower block: rows 0 and 1 couple to P and Rh
/// upstream, row 2 to V upstream.
#[inline(always)]
fn lower_vec(l: &[[c64; 3]; 3], v: &[c64; 3]) -> [c64; 3] {
    [l[0][0] * v[0] + l[0][1] * v[1], l[1][0] * v[0] + l[1][1] * v[1], l[2][2] * v[2]]
}

/// Solves the cavity rows; returns (P_k, Rh_k, V_k) per cavity into `x` and
/// the normwise backward error. The cavities are eliminated by their
/// structure, certified once on the way ([`certificate`]: the summary
/// solve's growth, held against the norms of the computed x̂, returned as
/// the backward error, no second pass over the rows); where the bound
/// exceeds [`RESIDUAL_TOL`], the residual of that
/// same solution is measured ([`residual_structured`]); where a pivot
/// vanishes or the residual fails too, the whole system is solved again
/// with partial pivoting in every 3×3 block.
///
/// # Errors
/// [`LinearError::Singular`] on a zero pivot, a non-finite solution or a
/// backward error above [`RESIDUAL_TOL`].
pub(crate) fn solve(rows: &Rows<'_>, store: &mut BlockStore, x: &mut Vec<[c64; 3]>) -> Result<f64, LinearError> {
    // The blocks are cheap to form and are formed where they are used (here
    // and in the residual) rather than stored: O(1) memory beyond y, z, x.
    let blocks = |c: usize| rows.block(c);
    let nc = rows.cavities();
    match certificate::eliminate_certified(rows, store, x) {
        Some(bound) if bound <= RESIDUAL_TOL => return Ok(bound),
        Some(_) => {
            if let Ok(res) = residual_structured(rows, x) {
                return Ok(res);
            }
        }
        None => {}
    }
    if !eliminate(nc, blocks, store, x) {
        return Err(LinearError::Singular { residual: f64::INFINITY });
    }
    residual(nc, blocks, x)
}

/// Forward elimination with partial pivoting in every 3×3 block, and back
/// substitution, over the blocks of [`Rows::block`]. `false` on a zero pivot.
fn eliminate(nc: usize, block: impl Fn(usize) -> Block, store: &mut BlockStore, x: &mut Vec<[c64; 3]>) -> bool {
    store.y.clear();
    store.z.clear();
    let (mut y_prev, mut z_prev) = ([ZERO; 3], [ZERO; 3]);
    for c in 0..nc {
        let blk = &block(c);
        let mut d = blk.d;
        let mut b = blk.b;
        if c > 0 {
            let lz = lower_vec(&blk.l, &z_prev);
            let ly = lower_vec(&blk.l, &y_prev);
            for r in 0..3 {
                d[r][0] -= lz[r];
                b[r] -= ly[r];
            }
        }
        let Some((y, z)) = solve3x2(d, b, [blk.up, ZERO, ZERO]) else { return false };
        store.y.push(y);
        store.z.push(z);
        (y_prev, z_prev) = (y, z);
    }
    back_substitute(store, x);
    true
}

/// x_k = y_k − z_k P_{k+1}, from the last cavity (z = 0) up; returns the
/// largest |P| or |Rh| and the largest |V| of x (|·|₁; not finite where a
/// value is not).
fn back_substitute(store: &BlockStore, x: &mut Vec<[c64; 3]>) -> [f64; 2] {
    x.clear();
    x.resize(store.y.len(), [ZERO; 3]);
    let mut next_p = ZERO;
    // `zero` adds 0 a over every part a of x: exactly ±0 while they are
    // finite, NaN from the first that is not (never an overflow).
    let (mut pr, mut v, mut zero) = (0.0f64, 0.0f64, 0.0f64);
    for ((xc, y), z) in x.iter_mut().zip(&store.y).zip(&store.z).rev() {
        *xc = [y[0] - z[0] * next_p, y[1] - z[1] * next_p, y[2] - z[2] * next_p];
        let d = |z: c64| z.re * 0.0 + z.im * 0.0;
        zero += d(xc[0]) + d(xc[1]) + d(xc[2]);
        pr = pr.max(abs1(xc[0])).max(abs1(xc[1]));
        v = v.max(abs1(xc[2]));
        next_p = xc[0];
    }
    // f64::max passes over a NaN: a value that is not finite is said so.
    if zero == 0.0 { [pr, v] } else { [f64::NAN, f64::NAN] }
}

impl Rows<'_> {
    /// The nonzeros of cavity `c`'s rows (0-based) and the ∞-norms of its
    /// three rows of A, from the one table of the cavity equations
    /// ([`Coeffs::of`]): the structured elimination, its residual and the
    /// summary solve read them, and [`Rows::block`] lays them out for the
    /// pivoting path and the dense LU.
    #[inline(always)]
    fn coeffs(&self, c: usize) -> (Coeffs, [f64; 3]) {
        let (g_in, g_out) = (self.g[c], self.g[c + 1]);
        let cavity = Cavity {
            gamma: self.gamma,
            omega: self.omega[c],
            doppler: self.doppler[c],
            sigma: self.sigma[c],
            g_in,
            mass: g_in + 1.0 + g_out,
            up: if c + 1 < self.cavities() { -g_out } else { 0.0 },
            gap_forcing: self.gap_forcing[c] - self.gap_forcing[c + 1],
            volume_forcing: self.volume_forcing[c],
            cells: self.cells.map_or(0.0, |s| s[c]),
            upstream: c > 0,
            inflow: self.inflow.map_or(1.0, |r| r[c]),
        };
        Coeffs::of(&cavity, self.barotropy, self.options)
    }
}

/// One cavity's step of the structured elimination: x_k = y − z P_{k+1},
/// with the pivots and multipliers the summary's certificate reads.
#[derive(Debug, Clone, Copy)]
struct Step {
    y: [c64; 3],
    z: [c64; 3],
    /// The P column of the energy and momentum rows after the upstream
    /// elimination (d10 − (L z)_1, σ − (L z)_2).
    d10: c64,
    d20: c64,
    /// 1/d11, 1/d22 and 1/(the Schur complement of P).
    i11: c64,
    i22: c64,
    is: c64,
    /// The multipliers of Rh and V in the mass row, d01/d11 and iΩσ/d22.
    a1: c64,
    a2: c64,
    /// The Schur complement of P (the mass row's pivot).
    schur: c64,
}

/// Eliminates cavity `k` given the y and z of the cavity upstream (zero
/// above the first): the energy row gives Rh and the momentum row V from
/// P, and the mass row's Schur complement gives P. `None` where a pivot
/// vanishes.
///
/// `EXIT` and `EXCH` say whether the exit-temperature and the through-flow
/// exchange terms may be nonzero: `step::<true, true>` is the general step
/// (the full solve), and the summary takes the one its options allow, in
/// which the terms that are zero by construction are not formed (without
/// the exchange nothing downstream reads V, so y\[2\] and z\[2\] are dead).
#[inline(always)]
fn step<const EXIT: bool, const EXCH: bool>(k: &Coeffs, yp: &[c64; 3], zp: &[c64; 3]) -> Option<Step> {
    let lower = |v: &[c64; 3]| -> [c64; 3] {
        [
            if EXIT { v[0] * k.l00 + v[1] * k.l01 } else { v[0] * k.l00 },
            v[0] * k.l10 + v[1] * k.l11,
            if EXCH { i_times(k.t, v[2]) } else { ZERO },
        ]
    };
    let (ly, lz) = (lower(yp), lower(zp));
    // Diagonal block with the eliminated upstream coupling in column P.
    let d00 = k.d00 - lz[0];
    let d10 = k.d10 - lz[1];
    let d20 = if EXCH { c64::new(k.sigma, 0.0) - lz[2] } else { c64::new(k.sigma, 0.0) };
    let b0 = k.b0 - ly[0];
    let (b1, b2) = (-ly[1], -ly[2]);
    if abs1(k.d22) == 0.0 {
        return None;
    }
    let (i11, i22) = (recip(k.d11), recip(k.d22));
    let (a1, a2) = (k.d01 * i11, i_times(k.d02, i22));
    let schur = d00 - a1 * d10 - a2 * d20;
    if abs1(schur) == 0.0 {
        return None;
    }
    let is = recip(schur);
    let y0 = if EXCH { (b0 - a1 * b1 - a2 * b2) * is } else { (b0 - a1 * b1) * is };
    let z0 = is * k.up;
    let y = [y0, (b1 - d10 * y0) * i11, (b2 - d20 * y0) * i22];
    let z = [z0, -(d10 * z0) * i11, -(d20 * z0) * i22];
    Some(Step { y, z, d10, d20, i11, i22, is, a1, a2, schur })
}

/// The normwise backward error ‖A x − b‖∞/(‖A‖∞ ‖x‖∞ + ‖b‖∞) of `x` on
/// the rows' own coefficients ([`Rows::coeffs`], formed again here rather
/// than kept): the check of a structured solution the certificate does not
/// vouch for.
fn residual_structured(rows: &Rows<'_>, x: &[[c64; 3]]) -> Result<f64, LinearError> {
    let nc = x.len();
    let (mut rn, mut xn, mut a_norm, mut b_norm) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut prev = [ZERO; 3];
    for (c, xc) in x.iter().enumerate() {
        let (k, row_sums) = rows.coeffs(c);
        a_norm = a_norm.max(row_sums[0]).max(row_sums[1]).max(row_sums[2]);
        b_norm = b_norm.max(abs1(k.b0));
        for z in xc {
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(LinearError::Singular { residual: f64::INFINITY });
            }
            xn = xn.max(abs1(*z));
        }
        let next_p = if c + 1 < nc { x[c + 1][0] } else { ZERO };
        let r0 =
            k.d00 * xc[0] + k.d01 * xc[1] + i_times(k.d02, xc[2]) + prev[0] * k.l00 + prev[1] * k.l01 + next_p * k.up
                - k.b0;
        let r1 = k.d10 * xc[0] + k.d11 * xc[1] + (prev[0] * k.l10 + prev[1] * k.l11);
        let r2 = xc[0] * k.sigma + k.d22 * xc[2] + i_times(k.t, prev[2]);
        rn = rn.max(abs1(r0)).max(abs1(r1)).max(abs1(r2));
        prev = *xc;
    }
    let scale = a_norm * xn + b_norm;
    let res = if scale == 0.0 { 0.0 } else { rn / scale };
    if res.is_nan() || res > RESIDUAL_TOL {
        return Err(LinearError::Singular { residual: res });
    }
    Ok(res)
}

/// The normwise backward error ‖A x − b‖∞/(‖A‖∞ ‖x‖∞ + ‖b‖∞) of the whole
/// system, with |z| measured as |Re z| + |Im z|.
fn residual(nc: usize, block: impl Fn(usize) -> Block, x: &[[c64; 3]]) -> Result<f64, LinearError> {
    let (mut rn, mut an, mut bn, mut xn) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for xc in x {
        for z in xc {
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(LinearError::Singular { residual: f64::INFINITY });
            }
            xn = xn.max(abs1(*z));
        }
    }
    // The structural nonzeros only (see `Rows::block`): the mass row couples
    // to every unknown here, to P and Rh upstream and to P downstream; the
    // energy row to P and Rh here and upstream; the momentum row to P and V
    // here and to V upstream.
    for (c, xc) in x.iter().enumerate().take(nc) {
        let blk = &block(c);
        let (d, l) = (&blk.d, &blk.l);
        let xp = if c > 0 { x[c - 1] } else { [ZERO; 3] };
        let xn0 = if c + 1 < nc { x[c + 1][0] } else { ZERO };
        let s0 = d[0][0] * xc[0] + d[0][1] * xc[1] + d[0][2] * xc[2] + l[0][0] * xp[0] + l[0][1] * xp[1] + blk.up * xn0
            - blk.b[0];
        let s1 = d[1][0] * xc[0] + d[1][1] * xc[1] + l[1][0] * xp[0] + l[1][1] * xp[1] - blk.b[1];
        let s2 = d[2][0] * xc[0] + d[2][2] * xc[2] + l[2][2] * xp[2] - blk.b[2];
        let a0 = abs1(d[0][0]) + abs1(d[0][1]) + abs1(d[0][2]) + abs1(l[0][0]) + abs1(l[0][1]) + abs1(blk.up);
        let a1 = abs1(d[1][0]) + abs1(d[1][1]) + abs1(l[1][0]) + abs1(l[1][1]);
        let a2 = abs1(d[2][0]) + abs1(d[2][2]) + abs1(l[2][2]);
        rn = rn.max(abs1(s0)).max(abs1(s1)).max(abs1(s2));
        an = an.max(a0).max(a1).max(a2);
        bn = bn.max(abs1(blk.b[0])).max(abs1(blk.b[1])).max(abs1(blk.b[2]));
    }
    let scale = an * xn + bn;
    let res = if scale == 0.0 { 0.0 } else { rn / scale };
    if res.is_nan() || res > RESIDUAL_TOL {
        return Err(LinearError::Singular { residual: res });
    }
    Ok(res)
}

mod certificate;
mod dense;
#[cfg(test)]
mod tests;

pub(crate) use certificate::summarize;
pub(crate) use dense::solve_dense;
