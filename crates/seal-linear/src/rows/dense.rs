//! The cavity rows assembled densely and solved by faer's LU: the
//! cross-check of the block solve.

use super::{Rows, residual};
use crate::error::LinearError;
use faer::c64;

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
    let res = residual(nc, |c| blocks[c], &x)?;
    Ok((x, res))
}
