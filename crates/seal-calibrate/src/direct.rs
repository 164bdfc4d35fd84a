//! The gaps at one complete point, and κ from clearance sets.

use crate::{CalibrationError, Forward, Point};
use std::f64::consts::PI;

/// The effective gaps H_j (m) that give `point`'s leakage and every one of
/// its cavity pressures exactly (docs/theory.md §16): each fin's orifice
/// equation solved for its gap,
/// H_j = ṁ √(R_g T0)/(2π R_j p_{j−1} f(p_{j−1}/p_j)), p_0 = P0, p_N = p_e.
///
/// # Errors
/// [`CalibrationError::Data`] when the point lacks the leakage or a
/// pressure, or its pressure line does not fall (see
/// [`crate::check_points`]).
pub fn direct_gaps(forward: &Forward, point: &Point) -> Result<Vec<f64>, CalibrationError> {
    crate::check_points(std::slice::from_ref(point), forward.fins(), 0)?;
    let missing = |column: &str| CalibrationError::Data {
        row: 1,
        column: column.to_owned(),
        why: "is missing: the direct inversion needs the leakage and every cavity pressure".into(),
    };
    let m = point.m_dot.ok_or_else(|| missing("m_dot"))?;
    let mut line = vec![point.p0];
    for (k, p) in point.pressures.iter().enumerate() {
        line.push(p.ok_or_else(|| missing(&format!("p{}", k + 1)))?);
    }
    line.push(point.pe);
    let gas = forward.gas();
    let rt = (gas.r_gas() * point.t0).sqrt();
    (0..forward.fins())
        .map(|j| {
            let f = gas.orifice().f(line[j] / line[j + 1])?;
            Ok(m * rt / (2.0 * PI * forward.tip_radius(j) * line[j] * f))
        })
        .collect()
}

/// κ_j = d ln H_j/d ln c_j per fin from effective gaps fitted at two or
/// more clearance sets (`sets`: each set's clearances and gaps, m): the
/// least-squares slope of ln H_j against ln c_j (two sets: their ratio of
/// logarithmic differences, κ to O(Δc²) at the mean clearance). `None` for
/// a fin whose clearance is the same in every set.
pub fn kappa_from_sets(sets: &[(Vec<f64>, Vec<f64>)]) -> Vec<Option<f64>> {
    let fins = sets.first().map_or(0, |s| s.0.len());
    (0..fins)
        .map(|j| {
            let pts: Vec<(f64, f64)> = sets.iter().map(|(c, h)| (c[j].ln(), h[j].ln())).collect();
            let n = pts.len() as f64;
            let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
            let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
            let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
            (sxx > 0.0).then(|| sxy / sxx)
        })
        .collect()
}

/// The standard error of [`kappa_from_sets`]'s κ_j, with each set's gaps
/// independent (each set's own points) and `ln_variances[i][j]` the
/// variance of ln H_j in set i (its fit's covariance diagonal): the slope
/// is Σ_i w_i ln H_ij with w_i = (x_i − x̄)/Σ(x − x̄)², x = ln c_ij, so its
/// variance is Σ_i w_i² var(ln H_ij) (two sets: √(var_a + var_b)/|Δ ln c|).
/// `None` where κ_j is.
///
/// # Examples
/// ```
/// // Two sets 10 % apart in c, ln H known to 1 % in each.
/// let c = [vec![1.0e-3], vec![1.1e-3]];
/// let se = seal_calibrate::kappa_std_errors(&c, &[vec![1e-4], vec![1e-4]]);
/// let want = (2e-4f64).sqrt() / 1.1f64.ln();
/// assert!((se[0].unwrap() - want).abs() < 1e-15);
/// ```
pub fn kappa_std_errors(clearances: &[Vec<f64>], ln_variances: &[Vec<f64>]) -> Vec<Option<f64>> {
    let fins = clearances.first().map_or(0, Vec::len);
    (0..fins)
        .map(|j| {
            let x: Vec<f64> = clearances.iter().map(|c| c[j].ln()).collect();
            let mx = x.iter().sum::<f64>() / x.len() as f64;
            let sxx: f64 = x.iter().map(|x| (x - mx).powi(2)).sum();
            (sxx > 0.0)
                .then(|| x.iter().zip(ln_variances).map(|(x, v)| ((x - mx) / sxx).powi(2) * v[j]).sum::<f64>().sqrt())
        })
        .collect()
}
