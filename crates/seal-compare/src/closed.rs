//! The solve against the closed forms (exact HO, CV, isothermal) over the
//! grid, and Eq. 29 and Eq. 35 as printed against the solve.

use crate::{CROSS_CHECK_RTOL, Grid, GridPoint, closed_form, solve_grid_point};
use seal_analytic as an;
use seal_linear::{Barotropy, FaerWorkspace};
use std::fmt::Write as _;

/// The worst agreement of one closed form with the solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agreement {
    /// The barotropy (and its closed form).
    pub barotropy: Barotropy,
    /// Points compared.
    pub points: usize,
    /// max |P̂_solve − P̂_closed| / |P̂_closed| over the grid.
    pub max_relative: f64,
    /// Where the maximum is.
    pub at: GridPoint,
}

/// Compares the solve with the HO exact, CV and isothermal closed forms
/// over `grid`.
pub fn cross_check(grid: &Grid) -> Vec<Agreement> {
    let mut ws = FaerWorkspace::new();
    Barotropy::ALL
        .iter()
        .map(|&b| {
            // A grid has at least one point (Grid::new refuses an empty axis).
            let first =
                grid.points().next().unwrap_or(GridPoint { omega: 1.0, st: 1.0, eh: 0.0, h_prime: 1.0, gamma: 1.4 });
            let mut worst = (f64::NEG_INFINITY, first);
            for p in grid.points() {
                let (s, c) = solve_grid_point(&mut ws, b, &p);
                let (cs, cc) = closed_form(b, &p);
                let rel = (s - cs).hypot(c - cc) / cs.hypot(cc);
                // A NaN (a failed solve) is the worst of all.
                if rel.is_nan() || rel > worst.0 {
                    worst = (if rel.is_nan() { f64::INFINITY } else { rel }, p);
                }
            }
            Agreement { barotropy: b, points: grid.len(), max_relative: worst.0.max(0.0), at: worst.1 }
        })
        .collect()
}

/// The cross-check as a text table.
pub fn cross_check_report(grid: &Grid) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "faer solve vs closed forms over the seal-compare grid ({} points each)", grid.len());
    let _ = writeln!(o, "tolerance: {CROSS_CHECK_RTOL:.0e} relative on the complex hat pressure");
    let _ = writeln!(
        o,
        "{:<12} {:>14}  {:>10} {:>9} {:>6} {:>6} {:>6}  verdict",
        "model", "max rel err", "Omega", "St", "eh'", "h'", "gamma"
    );
    for a in cross_check(grid) {
        let _ = writeln!(
            o,
            "{:<12} {:>14.3e}  {:>10.4e} {:>9.4} {:>+6.2} {:>6.3} {:>6.4}  {}",
            a.barotropy.name(),
            // Bucketed to a power of ten: the exact last digits depend on the
            // floating-point rounding of the platform's libm.
            10f64.powf(a.max_relative.log10().ceil()),
            a.at.omega,
            a.at.st,
            a.at.eh,
            a.at.h_prime,
            a.at.gamma,
            if a.max_relative <= CROSS_CHECK_RTOL { "ok" } else { "FAIL" }
        );
    }
    o
}

/// The St bands of the Eq. 29 report; the last collects the St of a custom
/// grid outside the default grid's range (and is printed only when used).
const ST_BANDS: [(f64, f64, &str); 5] = [
    (0.3, 1.0, "[0.3, 1)"),
    (1.0, 3.0, "[1, 3)"),
    (3.0, 10.0 + 1e-9, "[3, 10]"),
    (f64::INFINITY, f64::INFINITY, "inf (ND 0)"),
    (f64::NAN, f64::NAN, "other"),
];

/// The band of `st`: one of the first four, or the last ("other").
fn band_of(st: f64) -> usize {
    ST_BANDS[..ST_BANDS.len() - 1]
        .iter()
        .position(|&(lo, hi, _)| if lo.is_infinite() { st.is_infinite() } else { st >= lo && st < hi })
        .unwrap_or(ST_BANDS.len() - 1)
}

/// One (Ω decade, St band) cell of the Eq. 29 comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Eq29Band {
    /// The decade's lower end, 10^k.
    pub omega_from: f64,
    /// The St band's label (`[0.3, 1)`, …, `inf (ND 0)`).
    pub band: &'static str,
    /// Grid points in the cell.
    pub points: usize,
    /// The largest |p̂_c(Eq. 29) − p̂_c(solve)|.
    pub max_abs: f64,
    /// The largest relative deviation over points whose |p̂_c| is at least
    /// 1e-3 of the cell's largest (so that zero crossings do not dominate).
    pub max_rel: f64,
    /// Points whose stability verdict differs.
    pub flips: usize,
}

/// A point where Eq. 29's verdict differs: (point, W̃ exact, W̃ printed).
pub type Eq29Flip = (GridPoint, f64, f64);

/// Where and by how much Eq. 29 as printed departs from the higher-order
/// solve: per Ω decade and St band ([`Eq29Band`]), and every point whose
/// stability verdict differs.
pub fn eq29_bands(grid: &Grid) -> (Vec<Eq29Band>, Vec<Eq29Flip>) {
    let mut ws = FaerWorkspace::new();
    let decades = 4usize;
    let nb = ST_BANDS.len();
    let mut max_abs = vec![0.0f64; decades * nb];
    let mut max_ref = vec![0.0f64; decades * nb];
    let mut n = vec![0usize; decades * nb];
    let mut flips = vec![0usize; decades * nb];
    let mut flipped = Vec::new();
    let mut data = Vec::with_capacity(grid.len());
    for p in grid.points() {
        let (_, exact) = solve_grid_point(&mut ws, Barotropy::HigherOrder, &p);
        let printed = an::p_hat_c_eq29(p.omega, p.sigma(), p.eh, p.h_prime, p.gamma);
        let d = ((p.omega.log10() + 2.0).floor() as usize).min(decades - 1);
        let k = d * nb + band_of(p.st);
        max_ref[k] = max_ref[k].max(exact.abs());
        data.push((p, k, exact, printed));
    }
    let mut max_rel = vec![0.0f64; decades * nb];
    for &(p, k, exact, printed) in &data {
        let dev = (printed - exact).abs();
        max_abs[k] = max_abs[k].max(dev);
        if exact.abs() >= 1e-3 * max_ref[k] {
            max_rel[k] = max_rel[k].max(dev / exact.abs());
        }
        n[k] += 1;
        let (we, wp) = (an::w_tilde(p.eh, exact), an::w_tilde(p.eh, printed));
        if p.eh != 0.0 && (we < 0.0) != (wp < 0.0) {
            flips[k] += 1;
            flipped.push((p, we, wp));
        }
    }
    let mut bands = Vec::new();
    for d in 0..decades {
        for (b, band) in ST_BANDS.iter().enumerate() {
            let k = d * nb + b;
            if b == nb - 1 && n[k] == 0 {
                continue;
            }
            bands.push(Eq29Band {
                omega_from: 10f64.powi(d as i32 - 2),
                band: band.2,
                points: n[k],
                max_abs: max_abs[k],
                max_rel: max_rel[k],
                flips: flips[k],
            });
        }
    }
    (bands, flipped)
}

/// [`eq29_bands`] as the reviewed table, with the first verdict flips.
pub fn eq29_report(grid: &Grid) -> String {
    let (bands, flipped) = eq29_bands(grid);
    let mut o = String::new();
    let _ = writeln!(o, "Eq. 29 as printed vs the higher-order solve: p^_c deviation and stability-verdict flips");
    let _ = writeln!(
        o,
        "{:<16} {:<11} {:>7} {:>13} {:>13} {:>7}",
        "Omega decade", "St band", "points", "max |dev|", "max rel dev", "flips"
    );
    for b in &bands {
        let lo = b.omega_from.log10().round() as i32;
        let _ = writeln!(
            o,
            "{:<16} {:<11} {:>7} {:>13} {:>13} {:>7}",
            format!("[1e{lo}, 1e{})", lo + 1),
            b.band,
            b.points,
            deviation(b.max_abs),
            deviation(b.max_rel),
            b.flips
        );
    }
    let _ = writeln!(o, "total verdict flips: {} of {} points", flipped.len(), grid.len());
    let _ = writeln!(o, "first flips (Omega, St, eh', h', gamma: W~ exact, W~ printed):");
    for (p, we, wp) in flipped.iter().take(12) {
        let _ = writeln!(
            o,
            "  {:>10.4e} {:>8.4} {:>+6.2} {:>6.3} {:>6.4}: {:>+12.4e} {:>+12.4e}",
            p.omega, p.st, p.eh, p.h_prime, p.gamma, we, wp
        );
    }
    o
}

/// A deviation for the Eq. 29 table: four digits where Eq. 29 departs from
/// the solve, and at rounding level (below [`CROSS_CHECK_RTOL`], where Eq. 29
/// is exact, as at ND = 0) only the power of ten that bounds it, like the
/// cross-check column: the last digits of rounding noise depend on the
/// platform's libm.
fn deviation(x: f64) -> String {
    if x > CROSS_CHECK_RTOL {
        format!("{x:.3e}")
    } else if x > 0.0 {
        format!("<= {:.0e}", 10f64.powf(x.log10().ceil()))
    } else {
        "0".to_owned()
    }
}

/// One (h′, γ) row of the Eq. 35 comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq35Row {
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// The smallest ratio p̂_c(Eq. 35)/p̂_c(solve) over Ω and ẽh′.
    pub min_ratio: f64,
    /// The largest ratio.
    pub max_ratio: f64,
    /// The Ω of the largest ratio.
    pub at_omega: f64,
    /// Points where the two signs differ (there should be none).
    pub sign_diff: usize,
}

/// Eq. 35 as printed against the St → ∞ (ND = 0) limit of the solve, per
/// h′ and γ of the grid.
pub fn eq35_rows(grid: &Grid) -> Vec<Eq35Row> {
    let mut ws = FaerWorkspace::new();
    let mut rows = Vec::new();
    for &h in grid.h_prime() {
        for &g in grid.gamma() {
            let (mut lo, mut hi, mut at, mut signs) = (f64::INFINITY, 0.0f64, 0.0, 0usize);
            for &omega in grid.omega() {
                for &eh in grid.eh() {
                    let p = GridPoint { omega, st: f64::INFINITY, eh, h_prime: h, gamma: g };
                    let (_, exact) = solve_grid_point(&mut ws, Barotropy::HigherOrder, &p);
                    let printed = an::p_hat_c_eq35(omega, eh, h, g);
                    if exact.abs() < 1e-12 {
                        continue;
                    }
                    if exact.signum() != printed.signum() {
                        signs += 1;
                    }
                    let r = printed / exact;
                    lo = lo.min(r);
                    if r > hi {
                        hi = r;
                        at = omega;
                    }
                }
            }
            rows.push(Eq35Row { h_prime: h, gamma: g, min_ratio: lo, max_ratio: hi, at_omega: at, sign_diff: signs });
        }
    }
    rows
}

/// [`eq35_rows`] as the reviewed table.
pub fn eq35_report(grid: &Grid) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "Eq. 35 as printed vs the ND = 0 solve: p^_c(Eq. 35) / p^_c(solve)");
    let _ = writeln!(
        o,
        "{:>6} {:>6} {:>12} {:>12} {:>11} {:>10}",
        "h'", "gamma", "min ratio", "max ratio", "at Omega", "sign diff"
    );
    for r in eq35_rows(grid) {
        let _ = writeln!(
            o,
            "{:>6.3} {:>6.4} {:>12.6} {:>12.6} {:>11.4e} {:>10}",
            r.h_prime, r.gamma, r.min_ratio, r.max_ratio, r.at_omega, r.sign_diff
        );
    }
    o
}
