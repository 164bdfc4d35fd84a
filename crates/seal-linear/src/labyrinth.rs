//! The cavity rows of a labyrinth with any number of fins (docs/theory.md
//! §8–§10) and their O(N) block-tridiagonal solve.
//!
//! Unknowns per cavity k = 1..N−1, normalised by the cavity's own steady
//! pressure and density: x_k = (P_k, Rh_k, V_k). With Ω_k the cavity's
//! discharge group, d_k = ω_f,k/ω its Doppler ratio (§9; 1 without swirl),
//! σ = ND a_c/(ωR) (signed), g_j fin j's log-slope, ã_j the gap forcing and
//! F_v,k the volume forcing (complex for a general mode shape, §10), the rows
//! are, per unit modal amplitude:
//!
//! ```text
//! mass k:     iγΩ_k d_k Rh_k + iΩ_k σ V_k + (g_k + 1 + g_{k+1}) P_k − (1 + g_k) P_{k−1} − g_{k+1} P_{k+1}
//!                 = ã_k − ã_{k+1} − iγΩ_k d_k F_v,k
//! energy k:   (1 + iΩ_k d_k) P_k − (1 + iγΩ_k d_k) Rh_k = P_{k−1} − Rh_{k−1}    (HO; CV P_k = γRh_k; isothermal P_k = Rh_k)
//! momentum k: σ P_k + (d_k − i x/(γΩ_k)) V_k + (i x/(γΩ_k)) V_{k−1} = 0        (x = 1 with the through-flow exchange)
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

use crate::error::LinearError;
use crate::solve::{RESIDUAL_TOL, abs1};
use crate::system::{Barotropy, Options};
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
    /// σ = ND a_c/(ωR), signed.
    pub sigma: f64,
    /// ã_j per unit modal amplitude (N values).
    pub gap_forcing: &'a [c64],
    /// F_v,k per unit modal amplitude (N − 1 values).
    pub volume_forcing: &'a [c64],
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

    /// The blocks of cavity `c` (0-based).
    fn block(&self, c: usize) -> Block {
        let i = c64::new(0.0, 1.0);
        let (g, o, df) = (self.gamma, self.omega[c], self.doppler[c]);
        let of = o * df;
        let half = if self.options.exit_temperature { 0.5 } else { 0.0 };
        let x = if self.options.throughflow_momentum { 1.0 } else { 0.0 };
        let nc = self.cavities();
        let mut d = [[ZERO; 3]; 3];
        let mut l = [[ZERO; 3]; 3];
        // Mass.
        d[0][0] = re(self.g[c] + 1.0 + self.g[c + 1] - half);
        d[0][1] = c64::new(half, g * of);
        d[0][2] = c64::new(0.0, o * self.sigma);
        if c > 0 {
            l[0][0] = re(-(1.0 + self.g[c]) + half);
            l[0][1] = re(-half);
        }
        let up = if c + 1 < nc { re(-self.g[c + 1]) } else { ZERO };
        let b0 = self.gap_forcing[c] - self.gap_forcing[c + 1] - i * (g * of) * self.volume_forcing[c];
        // Energy (barotropy).
        match self.barotropy {
            Barotropy::HigherOrder => {
                d[1][0] = c64::new(1.0, of);
                d[1][1] = c64::new(-1.0, -g * of);
                if c > 0 {
                    l[1][0] = re(-1.0);
                    l[1][1] = re(1.0);
                }
            }
            Barotropy::Isentropic => {
                d[1][0] = re(1.0);
                d[1][1] = re(-g);
            }
            Barotropy::Isothermal => {
                d[1][0] = re(1.0);
                d[1][1] = re(-1.0);
            }
        }
        // Momentum, divided by Ω_k: regular at d_k = 0.
        d[2][0] = re(self.sigma);
        d[2][2] = c64::new(df, -x / (g * o));
        if c > 0 {
            l[2][2] = c64::new(0.0, x / (g * o));
        }
        Block { d, l, up, b: [b0, ZERO, ZERO] }
    }
}

/// Reusable storage of the block solve: O(N).
#[derive(Debug, Clone, Default)]
pub(crate) struct BlockStore {
    blocks: Vec<Block>,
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

fn mat_vec(m: &[[c64; 3]; 3], v: &[c64; 3]) -> [c64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// Solves the cavity rows; returns (P_k, Rh_k, V_k) per cavity into `x` and
/// the normwise backward error.
///
/// # Errors
/// [`LinearError::Singular`] on a zero pivot, a non-finite solution or a
/// backward error above [`RESIDUAL_TOL`].
pub(crate) fn solve(rows: &Rows<'_>, store: &mut BlockStore, x: &mut Vec<[c64; 3]>) -> Result<f64, LinearError> {
    rows.blocks_into(&mut store.blocks);
    let nc = store.blocks.len();
    store.y.clear();
    store.z.clear();
    x.clear();
    let singular = || LinearError::Singular { residual: f64::INFINITY };
    for c in 0..nc {
        let Block { mut d, l, up, mut b } = store.blocks[c];
        if c > 0 {
            let lz = mat_vec(&l, &store.z[c - 1]);
            let ly = mat_vec(&l, &store.y[c - 1]);
            for r in 0..3 {
                d[r][0] -= lz[r];
                b[r] -= ly[r];
            }
        }
        let (y, z) = solve3x2(d, b, [up, ZERO, ZERO]).ok_or_else(singular)?;
        store.y.push(y);
        store.z.push(z);
    }
    x.resize(nc, [ZERO; 3]);
    let mut next_p = ZERO;
    for c in (0..nc).rev() {
        let (y, z) = (store.y[c], store.z[c]);
        x[c] = [y[0] - z[0] * next_p, y[1] - z[1] * next_p, y[2] - z[2] * next_p];
        next_p = x[c][0];
    }
    residual(&store.blocks, x)
}

/// The normwise backward error ‖A x − b‖∞/(‖A‖∞ ‖x‖∞ + ‖b‖∞) of the whole
/// system, with |z| measured as |Re z| + |Im z|.
fn residual(blocks: &[Block], x: &[[c64; 3]]) -> Result<f64, LinearError> {
    let nc = blocks.len();
    let (mut rn, mut an, mut bn, mut xn) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for xc in x {
        for z in xc {
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(LinearError::Singular { residual: f64::INFINITY });
            }
            xn = xn.max(abs1(*z));
        }
    }
    for (c, blk) in blocks.iter().enumerate() {
        for r in 0..3 {
            let mut s = -blk.b[r];
            let mut row = 0.0;
            for j in 0..3 {
                s += blk.d[r][j] * x[c][j];
                row += abs1(blk.d[r][j]);
                if c > 0 {
                    s += blk.l[r][j] * x[c - 1][j];
                    row += abs1(blk.l[r][j]);
                }
            }
            if r == 0 && c + 1 < nc {
                s += blk.up * x[c + 1][0];
                row += abs1(blk.up);
            }
            rn = rn.max(abs1(s));
            an = an.max(row);
            bn = bn.max(abs1(blk.b[r]));
        }
    }
    let scale = an * xn + bn;
    let res = if scale == 0.0 { 0.0 } else { rn / scale };
    if res.is_nan() || res > RESIDUAL_TOL {
        return Err(LinearError::Singular { residual: res });
    }
    Ok(res)
}

/// The same system assembled densely and solved by faer's partial-pivot LU:
/// O(N³), the cross-check of the block solve in tests.
///
/// # Errors
/// As [`solve`].
pub(crate) fn solve_dense(rows: &Rows<'_>) -> Result<(Vec<[c64; 3]>, f64), LinearError> {
    use faer::Mat;
    use faer::linalg::solvers::Solve;
    let mut blocks = Vec::new();
    rows.blocks_into(&mut blocks);
    let nc = blocks.len();
    let n = 3 * nc;
    let mut a = Mat::<c64>::zeros(n, n);
    let mut b = Mat::<c64>::zeros(n, 1);
    for (c, blk) in blocks.iter().enumerate() {
        for r in 0..3 {
            for j in 0..3 {
                a[(3 * c + r, 3 * c + j)] = blk.d[r][j];
                if c > 0 {
                    a[(3 * c + r, 3 * (c - 1) + j)] = blk.l[r][j];
                }
            }
            b[(3 * c + r, 0)] = blk.b[r];
        }
        if c + 1 < nc {
            a[(3 * c, 3 * (c + 1))] = blk.up;
        }
    }
    let sol = a.partial_piv_lu().solve(&b);
    let x: Vec<[c64; 3]> = (0..nc).map(|c| [sol[(3 * c, 0)], sol[(3 * c + 1, 0)], sol[(3 * c + 2, 0)]]).collect();
    let res = residual(&blocks, &x)?;
    Ok((x, res))
}
