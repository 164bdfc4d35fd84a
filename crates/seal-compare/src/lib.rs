//! # seal-compare: the numeric solve cross-checks the closed forms
//!
//! The layer at the centre of the design: it evaluates the direct faer solve
//! of the 3×3 harmonic system (seal-linear) and the closed forms
//! (seal-analytic) on one documented [`Grid`], and renders what it finds as
//! fixed-format text tables that the tests keep as reviewed insta
//! snapshots:
//!
//! - [`cross_check`]: the solve against the exact higher-order, CV and
//!   isothermal closed forms (asserted to [`CROSS_CHECK_RTOL`]);
//! - [`eq29_report`]: where and by how much Eq. 29 as printed departs from
//!   the solve, per Ω decade and St band, and where its stability verdict
//!   differs;
//! - [`eq35_report`]: Eq. 35 as printed against the St → ∞ limit of the solve;
//! - [`claims_report`]: every check of docs/theory.md §6 with the paper's value,
//!   the computed value and a verdict;
//! - [`multi_fin_equivalence_report`], [`fin_count_report`]: the N-fin
//!   solver at N = 2 against the two-fin model, and the paper seal with N fins;
//! - [`transient_report`]: the nonlinear time-domain W against the linear W
//!   of the HO, CV and isothermal models (docs/theory.md §7);
//! - [`swirl`]: with cavity swirl, the solve against the closed forms at
//!   signed (Ω_f, σ_f) and the nonlinear W against the Doppler-shifted
//!   linear W (docs/theory.md §9).
//!
//! Everything here is deterministic: the same code gives the same bytes.

pub mod swirl;

use seal_analytic as an;
use seal_linear::{Barotropy, FaerWorkspace, LinearError, Options, SystemParams};
use std::fmt::Write as _;

/// The relative agreement the cross-check asserts between the faer solve and
/// the closed forms over the whole [`Grid`].
pub const CROSS_CHECK_RTOL: f64 = 1e-12;

/// The comparison grid.
///
/// - Ω: 9 points per decade, log-spaced over [1e-2, 1e2] (37 values);
/// - St: 12 values log-spaced over [0.3, 10], and ∞ (ND = 0);
/// - ẽh′: −2 to 1 in steps of 0.25 (13 values);
/// - h′ ∈ {2.553, 2.872, 5, 20} (choked, π_T = 2, and two low π_T);
/// - γ ∈ {1.3, 1.4, 5/3}.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    omega: Vec<f64>,
    st: Vec<f64>,
    eh: Vec<f64>,
    h_prime: Vec<f64>,
    gamma: Vec<f64>,
}

impl Default for Grid {
    fn default() -> Self {
        let omega = (0..=36).map(|i| 10f64.powf(-2.0 + f64::from(i) / 9.0)).collect();
        let mut st: Vec<f64> = (0..12).map(|i| 0.3 * (10.0f64 / 0.3).powf(f64::from(i) / 11.0)).collect();
        st.push(f64::INFINITY);
        let eh = (0..=12).map(|i| -2.0 + 0.25 * f64::from(i)).collect();
        Self { omega, st, eh, h_prime: vec![2.553, 2.872, 5.0, 20.0], gamma: vec![1.3, 1.4, 5.0 / 3.0] }
    }
}

impl Grid {
    /// A custom grid; every value is validated as [`seal_analytic::Params::new`]
    /// validates it, so that every point of the grid can be solved.
    ///
    /// # Errors
    /// [`an::AnalyticError::Param`] naming the first axis that is empty
    /// (`omega`, `st`, `eh`, `h_prime` or `gamma`: at least one value each) or
    /// the first value out of its range.
    ///
    /// # Examples
    /// ```
    /// let g = seal_compare::Grid::new(vec![1.0, 10.0], vec![2.0, f64::INFINITY], vec![-0.5], vec![2.5], vec![1.4]).unwrap();
    /// assert_eq!(g.len(), 4);
    /// assert!(seal_compare::Grid::new(vec![0.0], vec![2.0], vec![-0.5], vec![2.5], vec![1.4]).is_err());
    /// assert!(seal_compare::Grid::new(vec![], vec![2.0], vec![-0.5], vec![2.5], vec![1.4]).is_err());
    /// ```
    pub fn new(
        omega: Vec<f64>,
        st: Vec<f64>,
        eh: Vec<f64>,
        h_prime: Vec<f64>,
        gamma: Vec<f64>,
    ) -> Result<Self, an::AnalyticError> {
        for (name, axis) in [("omega", &omega), ("st", &st), ("eh", &eh), ("h_prime", &h_prime), ("gamma", &gamma)] {
            if axis.is_empty() {
                return Err(seal_flow::ParamError { name, value: 0.0, range: "at least one value" }.into());
            }
        }
        let grid = Self { omega, st, eh, h_prime, gamma };
        for p in grid.points() {
            an::Params::new(p.omega, p.st, p.eh, p.h_prime, p.gamma)?;
        }
        Ok(grid)
    }

    /// Ω values.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// St values; `f64::INFINITY` is ND = 0.
    pub fn st(&self) -> &[f64] {
        &self.st
    }

    /// ẽh′ values.
    pub fn eh(&self) -> &[f64] {
        &self.eh
    }

    /// h′ values.
    pub fn h_prime(&self) -> &[f64] {
        &self.h_prime
    }

    /// γ values.
    pub fn gamma(&self) -> &[f64] {
        &self.gamma
    }
}

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridPoint {
    /// Ω.
    pub omega: f64,
    /// St (∞ for ND = 0).
    pub st: f64,
    /// ẽh′.
    pub eh: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
}

impl GridPoint {
    /// σ = 1/St.
    pub fn sigma(&self) -> f64 {
        if self.st.is_infinite() { 0.0 } else { 1.0 / self.st }
    }
}

impl Grid {
    /// Every point, Ω-major.
    pub fn points(&self) -> impl Iterator<Item = GridPoint> + '_ {
        self.omega.iter().flat_map(move |&omega| {
            self.st.iter().flat_map(move |&st| {
                self.eh.iter().flat_map(move |&eh| {
                    self.h_prime.iter().flat_map(move |&h_prime| {
                        self.gamma.iter().map(move |&gamma| GridPoint { omega, st, eh, h_prime, gamma })
                    })
                })
            })
        })
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.omega.len() * self.st.len() * self.eh.len() * self.h_prime.len() * self.gamma.len()
    }

    /// Whether the grid has no point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The hat pressure P̂ = (p̂_s, p̂_c) of the faer solve at a grid point.
///
/// # Errors
/// [`LinearError::Param`] for a point outside the validated ranges (a point
/// of a [`Grid`] never is); [`LinearError::Singular`] if the solve breaks down.
pub fn solve_hat(ws: &mut FaerWorkspace, b: Barotropy, p: &GridPoint) -> Result<(f64, f64), LinearError> {
    let sp = SystemParams::from_hat(p.omega, p.sigma(), p.eh, p.h_prime, p.gamma, b, Options::default())?;
    let x = ws.solve(&sp)?;
    // F_a = 1 in the hat form, so P̂ always exists.
    let ph = x.p_hat(&sp).unwrap_or(x.p);
    Ok((ph.re, ph.im))
}

/// The solve of a point of a validated [`Grid`]: every such point is valid
/// and the seal system with the default options is regular (Re of its Schur
/// complement exceeds h′ ≥ 1), so a failure here is a bug in seal-linear,
/// reported as a NaN that the reports print as `NaN` and the tests reject.
fn solve_grid_point(ws: &mut FaerWorkspace, b: Barotropy, p: &GridPoint) -> (f64, f64) {
    solve_hat(ws, b, p).unwrap_or((f64::NAN, f64::NAN))
}

/// The closed form (p̂_s, p̂_c) of a barotropy.
pub fn closed_form(b: Barotropy, p: &GridPoint) -> (f64, f64) {
    let (o, s, e, h, g) = (p.omega, p.sigma(), p.eh, p.h_prime, p.gamma);
    match b {
        Barotropy::HigherOrder => (an::p_hat_s_exact(o, s, e, h, g), an::p_hat_c_exact(o, s, e, h, g)),
        Barotropy::Isentropic => (an::p_hat_s_cv(o, s, e, h), an::p_hat_c_cv(o, s, e, h)),
        Barotropy::Isothermal => (an::p_hat_s_isothermal(o, s, e, h, g), an::p_hat_c_isothermal(o, s, e, h, g)),
    }
}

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

/// Where and by how much Eq. 29 as printed departs from the higher-order
/// solve: per Ω decade and St band, the max absolute deviation of p̂_c, the
/// max relative deviation (over points whose |p̂_c| is at least 1e-3 of the
/// band's largest, so that zero crossings do not dominate), and the count of
/// points whose stability verdict differs; then the first verdict
/// disagreements.
pub fn eq29_report(grid: &Grid) -> String {
    let mut ws = FaerWorkspace::new();
    let decades = 4usize;
    let nb = ST_BANDS.len();
    let mut max_abs = vec![0.0f64; decades * nb];
    let mut max_ref = vec![0.0f64; decades * nb];
    let mut n = vec![0usize; decades * nb];
    let mut flips = vec![0usize; decades * nb];
    let mut samples = Vec::new();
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
            if samples.len() < 12 {
                samples.push((p, we, wp));
            }
        }
    }
    let mut o = String::new();
    let _ = writeln!(o, "Eq. 29 as printed vs the higher-order solve: p^_c deviation and stability-verdict flips");
    let _ = writeln!(
        o,
        "{:<16} {:<11} {:>7} {:>13} {:>13} {:>7}",
        "Omega decade", "St band", "points", "max |dev|", "max rel dev", "flips"
    );
    for d in 0..decades {
        for (b, band) in ST_BANDS.iter().enumerate() {
            let k = d * nb + b;
            if b == nb - 1 && n[k] == 0 {
                continue;
            }
            let lo = -2 + d as i32;
            let _ = writeln!(
                o,
                "{:<16} {:<11} {:>7} {:>13.3e} {:>13.3e} {:>7}",
                format!("[1e{lo}, 1e{})", lo + 1),
                band.2,
                n[k],
                max_abs[k],
                max_rel[k],
                flips[k]
            );
        }
    }
    let total: usize = flips.iter().sum();
    let _ = writeln!(o, "total verdict flips: {total} of {} points", grid.len());
    let _ = writeln!(o, "first flips (Omega, St, eh', h', gamma: W~ exact, W~ printed):");
    for (p, we, wp) in samples {
        let _ = writeln!(
            o,
            "  {:>10.4e} {:>8.4} {:>+6.2} {:>6.3} {:>6.4}: {:>+12.4e} {:>+12.4e}",
            p.omega, p.st, p.eh, p.h_prime, p.gamma, we, wp
        );
    }
    o
}

/// Eq. 35 as printed against the St → ∞ (ND = 0) limit of the solve: per
/// h′ and γ, the largest ratio printed/exact and where, and the count of
/// sign disagreements (there should be none).
pub fn eq35_report(grid: &Grid) -> String {
    let mut ws = FaerWorkspace::new();
    let mut o = String::new();
    let _ = writeln!(o, "Eq. 35 as printed vs the ND = 0 solve: p^_c(Eq. 35) / p^_c(solve)");
    let _ = writeln!(
        o,
        "{:>6} {:>6} {:>12} {:>12} {:>11} {:>10}",
        "h'", "gamma", "min ratio", "max ratio", "at Omega", "sign diff"
    );
    for &h in &grid.h_prime {
        for &g in &grid.gamma {
            let (mut lo, mut hi, mut at, mut signs) = (f64::INFINITY, 0.0f64, 0.0, 0usize);
            for &omega in &grid.omega {
                for &eh in &grid.eh {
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
            let _ = writeln!(o, "{h:>6.3} {g:>6.4} {lo:>12.6} {hi:>12.6} {at:>11.4e} {signs:>10}");
        }
    }
    o
}

pub use seal_paper::{Claim, claims, claims_report, paper_seal};

/// Every option combination of the linear layer.
pub const ALL_OPTIONS: [Options; 4] = [
    Options { exit_temperature: false, throughflow_momentum: false },
    Options { exit_temperature: true, throughflow_momentum: false },
    Options { exit_temperature: false, throughflow_momentum: true },
    Options { exit_temperature: true, throughflow_momentum: true },
];

pub(crate) fn options_name(o: Options) -> &'static str {
    match (o.exit_temperature, o.throughflow_momentum) {
        (false, false) => "default",
        (true, false) => "exit-temperature",
        (false, true) => "throughflow",
        (true, true) => "both",
    }
}

/// The largest relative difference between the N-fin solve at N = 2 and the
/// two-fin solve (|ΔP|/|P|, and |ΔW| over the work scale π S |r| p_c Δθ² |P|),
/// per barotropy and option set, over torsion centres
/// r/L ∈ {−4, −1, 0.5, 2, 7}, ND ∈ {0, 1, 3, 8, 20}, frequencies
/// {100, 2450, 20000} Hz and exit/inlet gap ratios {0.8, 1, 1.25}.
pub fn multi_fin_equivalence() -> Vec<(Barotropy, Options, f64)> {
    use paper_seal as ps;
    use seal_linear::{Mode, MultiGeometry, MultiSeal, MultiWorkspace, Seal, SealGeometry};
    let gas = seal_flow::Gas::new(ps::GAMMA, ps::R_GAS).expect("valid");
    let op = seal_flow::OperatingPoint::new(ps::P0, ps::T0, ps::PE).expect("valid");
    let mut out = Vec::new();
    let mut ws = MultiWorkspace::new();
    for b in Barotropy::ALL {
        for opts in ALL_OPTIONS {
            let mut worst = 0.0f64;
            for ratio in [0.8, 1.0, 1.25] {
                let (h1, h2) = (ps::GAP, ps::GAP * ratio);
                let two =
                    Seal::new(gas, op, SealGeometry::new(ps::RADIUS, ps::PITCH, ps::HEIGHT, h1, h2).expect("valid"))
                        .expect("valid");
                let geo = MultiGeometry::new(ps::RADIUS, ps::PITCH, vec![ps::HEIGHT], vec![h1, h2]).expect("valid");
                let multi = MultiSeal::new(gas, op, geo).expect("valid");
                for rl in [-4.0, -1.0, 0.5, 2.0, 7.0] {
                    for nd in [0, 1, 3, 8, 20] {
                        for f in [100.0, 2450.0, 20000.0] {
                            let mode = Mode::new(f, nd, rl * ps::PITCH, ps::AMPLITUDE, None).expect("valid");
                            let a = two.evaluate(&mode, b, opts).expect("regular");
                            let m = multi.evaluate_in(&mut ws, &mode, b, opts).expect("regular");
                            let d = (m.response[0][0] - a.response.p).norm() / a.response.p.norm();
                            // W relative to its scale π S |r| p_c Δθ² |P|: W ∝ Im P can
                            // cancel to far below |P|, and the solves agree in P.
                            let scale = std::f64::consts::PI
                                * two.geometry().surface()
                                * mode.torsion_centre().unwrap_or_default().abs()
                                * two.steady().p_c
                                * mode.amplitude()
                                * mode.amplitude()
                                * a.response.p.norm();
                            let dw = (m.work_per_cycle - a.work_per_cycle).abs() / scale;
                            worst = worst.max(d).max(dw);
                        }
                    }
                }
            }
            out.push((b, opts, worst));
        }
    }
    out
}

/// The N = 2 equivalence as a text table (bucketed to powers of ten).
pub fn multi_fin_equivalence_report() -> String {
    let mut o = String::new();
    let _ = writeln!(o, "N-fin solve at N = 2 vs the two-fin solve: max relative difference of P and W");
    let _ = writeln!(o, "{:<12} {:<18} {:>12}  verdict", "barotropy", "options", "max rel diff");
    for (b, opts, worst) in multi_fin_equivalence() {
        let bucket = if worst == 0.0 { 0.0 } else { 10f64.powf(worst.log10().ceil()) };
        let _ = writeln!(
            o,
            "{:<12} {:<18} {:>12.0e}  {}",
            b.name(),
            options_name(opts),
            bucket,
            if worst <= 1e-13 { "ok (<= 1e-13)" } else { "FAIL" }
        );
    }
    o
}

/// The paper seal extended to N fins (same pitch, height, gaps, P0, p_e and
/// torsion centre from the seal midpoint): per N, the steady state and the
/// work per cycle (J, HO) at ND 0, 3, 6 and 10, and the least stable ND of 0..20.
pub fn fin_count_report() -> String {
    use paper_seal as ps;
    use seal_linear::{Mode, MultiGeometry, MultiSeal, MultiWorkspace};
    let gas = seal_flow::Gas::new(ps::GAMMA, ps::R_GAS).expect("valid");
    let op = seal_flow::OperatingPoint::new(ps::P0, ps::T0, ps::PE).expect("valid");
    let mut o = String::new();
    let _ = writeln!(
        o,
        "the Fig. 10 seal extended to N fins (P0 = 2e5 Pa, pe = 1e5 Pa, r = 3.95 mm, f = 2450 Hz), HO model"
    );
    let _ = writeln!(
        o,
        "{:>3} {:>12} {:>7} {:>13} {:>13} {:>13} {:>13} {:>6} {:>13} {:>9}",
        "N",
        "p_1 (Pa)",
        "choked",
        "W ND0 (J)",
        "W ND3 (J)",
        "W ND6 (J)",
        "W ND10 (J)",
        "worst",
        "W worst (J)",
        "unstable"
    );
    let mut ws = MultiWorkspace::new();
    for n in 2..=10usize {
        let geo = MultiGeometry::new(ps::RADIUS, ps::PITCH, vec![ps::HEIGHT; n - 1], vec![ps::GAP; n]).expect("valid");
        let seal = MultiSeal::new(gas, op, geo).expect("valid");
        let w = |nd: i32, ws: &mut MultiWorkspace| {
            let mode = Mode::new(ps::FREQUENCY, nd, ps::TORSION_CENTRE, ps::AMPLITUDE, None).expect("valid");
            seal.evaluate_in(ws, &mode, Barotropy::HigherOrder, Options::default()).expect("regular").work_per_cycle
        };
        let all: Vec<f64> = (0..=20).map(|nd| w(nd, &mut ws)).collect();
        let (worst, w_worst) = all.iter().copied().enumerate().max_by(|a, b| a.1.total_cmp(&b.1)).expect("non-empty");
        let choked: Vec<String> = (1..=n).filter(|&j| seal.state().choked[j - 1]).map(|j| j.to_string()).collect();
        let _ = writeln!(
            o,
            "{:>3} {:>12.5e} {:>7} {:>+13.5e} {:>+13.5e} {:>+13.5e} {:>+13.5e} {:>6} {:>+13.5e} {:>9}",
            n,
            seal.cavity_pressures()[0],
            if choked.is_empty() { "none".to_owned() } else { choked.join(",") },
            all[0],
            all[3],
            all[6],
            all[10],
            worst,
            w_worst,
            all.iter().filter(|&&x| x > 0.0).count()
        );
    }
    o
}

/// The cases of [`transient_report`]: (ND, frequency Hz, r/L, options) on the
/// paper seal; Ω ≈ 0.2, 1, 2.2 and 22.
pub const TRANSIENT_CASES: [(i32, f64, f64, Options); 9] = [
    (0, 22.0, -4.0, ALL_OPTIONS[0]),
    (0, 110.0, 2.0, ALL_OPTIONS[0]),
    (0, 245.0, -1.0, ALL_OPTIONS[0]),
    (0, 2450.0, 0.5, ALL_OPTIONS[0]),
    (0, 245.0, -4.0, ALL_OPTIONS[1]),
    (1, 245.0, -4.0, ALL_OPTIONS[0]),
    (1, 245.0, -4.0, ALL_OPTIONS[2]),
    (3, 2450.0, 0.5, ALL_OPTIONS[0]),
    (8, 2450.0, -4.0, ALL_OPTIONS[0]),
];

/// The nonlinear time-domain W at Δθ = 1e-5 against the linear W of every
/// barotropy (with the same options) for [`TRANSIENT_CASES`].
pub fn transient_report() -> String {
    use paper_seal as ps;
    use seal_linear::{Mode, Seal, SealGeometry};
    let gas = seal_flow::Gas::new(ps::GAMMA, ps::R_GAS).expect("valid");
    let op = seal_flow::OperatingPoint::new(ps::P0, ps::T0, ps::PE).expect("valid");
    let seal =
        Seal::new(gas, op, SealGeometry::new(ps::RADIUS, ps::PITCH, ps::HEIGHT, ps::GAP, ps::GAP).expect("valid"))
            .expect("valid");
    let mut o = String::new();
    let _ = writeln!(o, "nonlinear time-domain W vs linear W, paper seal, amplitude 1e-5 rad (W in J)");
    let _ = writeln!(
        o,
        "{:>3} {:>7} {:>5} {:>8} {:<16} {:>14} {:>12} {:>10} {:>10}",
        "ND", "f (Hz)", "r/L", "Omega", "options", "W nonlinear", "HO ratio", "CV ratio", "iso ratio"
    );
    for (nd, f, rl, opts) in TRANSIENT_CASES {
        let mode = Mode::new(f, nd, rl * ps::PITCH, 1e-5, None).expect("valid");
        let settings = seal_transient::TransientSettings {
            exit_temperature: opts.exit_temperature,
            throughflow_momentum: opts.throughflow_momentum,
            ..Default::default()
        };
        let nl = seal_transient::simulate(&seal, &mode, &settings).expect("converges").work_per_cycle;
        let lin = |b| seal.evaluate(&mode, b, opts).expect("regular");
        let ho = lin(Barotropy::HigherOrder);
        let _ = writeln!(
            o,
            "{:>3} {:>7.1} {:>+5.1} {:>8.4} {:<16} {:>+14.6e} {:>12.6} {:>10.4} {:>10.4}",
            nd,
            f,
            rl,
            ho.groups.omega,
            options_name(opts),
            nl,
            nl / ho.work_per_cycle,
            nl / lin(Barotropy::Isentropic).work_per_cycle,
            nl / lin(Barotropy::Isothermal).work_per_cycle
        );
    }
    o
}
