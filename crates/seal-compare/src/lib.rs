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
//! - [`claims_report`]: every check of MODEL.md §6 with the paper's value,
//!   the computed value and a verdict.
//!
//! Everything here is deterministic: the same code gives the same bytes.

use seal_analytic as an;
use seal_analytic::Model;
use seal_linear::{Barotropy, FaerWorkspace, Options, SystemParams};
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
    /// Ω values.
    pub omega: Vec<f64>,
    /// St values; `f64::INFINITY` is ND = 0.
    pub st: Vec<f64>,
    /// ẽh′ values.
    pub eh: Vec<f64>,
    /// h′ values.
    pub h_prime: Vec<f64>,
    /// γ values.
    pub gamma: Vec<f64>,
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
/// # Panics
/// Never on the grid's values (all valid, all well conditioned).
pub fn solve_hat(ws: &mut FaerWorkspace, b: Barotropy, p: &GridPoint) -> (f64, f64) {
    let sp = SystemParams::from_hat(p.omega, p.sigma(), p.eh, p.h_prime, p.gamma, b, Options::default())
        .expect("grid values are valid");
    let x = ws.solve(&sp).expect("grid systems are regular");
    let ph = x.p_hat(&sp).expect("F_a = 1");
    (ph.re, ph.im)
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
            let mut worst = (0.0f64, None);
            for p in grid.points() {
                let (s, c) = solve_hat(&mut ws, b, &p);
                let (cs, cc) = closed_form(b, &p);
                let rel = (s - cs).hypot(c - cc) / cs.hypot(cc);
                if rel > worst.0 || worst.1.is_none() {
                    worst = (rel, Some(p));
                }
            }
            Agreement { barotropy: b, points: grid.len(), max_relative: worst.0, at: worst.1.expect("non-empty grid") }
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

/// The St bands of the Eq. 29 report.
const ST_BANDS: [(f64, f64, &str); 4] = [
    (0.3, 1.0, "[0.3, 1)"),
    (1.0, 3.0, "[1, 3)"),
    (3.0, 10.0 + 1e-9, "[3, 10]"),
    (f64::INFINITY, f64::INFINITY, "inf (ND 0)"),
];

fn band_of(st: f64) -> usize {
    ST_BANDS
        .iter()
        .position(|&(lo, hi, _)| if lo.is_infinite() { st.is_infinite() } else { st >= lo && st < hi })
        .expect("grid St in a band")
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
        let (_, exact) = solve_hat(&mut ws, Barotropy::HigherOrder, &p);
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
                    let (_, exact) = solve_hat(&mut ws, Barotropy::HigherOrder, &p);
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

/// One claim of MODEL.md §6.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// What is claimed.
    pub what: &'static str,
    /// The paper's (or MODEL.md's) value, as quoted.
    pub quoted: f64,
    /// The computed value.
    pub computed: f64,
    /// The allowed relative difference, from the quoted precision.
    pub rtol: f64,
}

impl Claim {
    /// Whether the computed value matches the quoted one.
    pub fn holds(&self) -> bool {
        (self.computed - self.quoted).abs() <= self.rtol * self.quoted.abs()
    }
}

/// Every numerical claim of MODEL.md §6 (and the quoted examples of §1, §4, §5).
pub fn claims() -> Vec<Claim> {
    let g = 1.4;
    let air = seal_flow::Orifice::new(g).expect("valid");
    let h2 = seal_flow::two_fin(&air, 2.0, 1.0).expect("valid").h_prime;
    let hmin = seal_flow::two_fin(&air, 3.0, 1.0).expect("valid").h_prime;
    let st = |m, o, e, h| an::st_critical_fixed_omega(m, o, e, h, g).expect("valid").first().copied().unwrap_or(0.0);
    let ho9 = an::st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.9, 2.5, g).expect("valid");
    vec![
        Claim { what: "h'(pi_T = 2), A2/A1 = 1 (MODEL.md 1; paper 2.87)", quoted: 2.87191, computed: h2, rtol: 5e-6 },
        Claim { what: "h'_min, choked exit (MODEL.md 1; paper ~2.6)", quoted: 2.55295, computed: hmin, rtol: 5e-6 },
        Claim {
            what: "Omega^(100) - 1 vs (g-1)/(g^2 Omega^2)",
            quoted: 0.4 / (1.96 * 1e4),
            computed: an::omega_hat(100.0, g) - 1.0,
            rtol: 1e-4,
        },
        Claim {
            what: "alpha(Omega -> inf), choked: (g-1)/(g h'_min) ~ 0.11",
            quoted: 0.11,
            computed: an::alpha(1e9, hmin, g),
            rtol: 0.02,
        },
        Claim {
            what: "eh'_eff/eh' as Omega -> 0: 1/gamma",
            quoted: 1.0 / g,
            computed: an::Auxiliaries::new(1e-9, 2.5, g).eh_eff_ratio,
            rtol: 1e-9,
        },
        Claim {
            what: "eh'_eff/eh' as Omega -> inf, choked: ~1.1",
            quoted: 1.1,
            computed: an::Auxiliaries::new(1e9, hmin, g).eh_eff_ratio,
            rtol: 0.015,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> 0: -gamma",
            quoted: -1.4,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e-9, 2.5, g).expect("valid"),
            rtol: 1e-9,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> inf, h' = 2.5: -0.897",
            quoted: -0.897,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e9, 2.5, g).expect("valid"),
            rtol: 5e-4,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> inf, h' = 2.553: -0.899",
            quoted: -0.899,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e9, 2.553, g).expect("valid"),
            rtol: 5e-4,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.75, HO: 2.449",
            quoted: 2.449,
            computed: st(Model::HigherOrder, 10.0, -0.75, 2.5),
            rtol: 2e-4,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.75, CV: 2.000",
            quoted: 2.0,
            computed: st(Model::Isentropic, 10.0, -0.75, 2.5),
            rtol: 1e-12,
        },
        Claim {
            what: "Fig. 9: eh' = -0.9, HO critical St count: 0 (stable at all St)",
            quoted: 0.0,
            computed: ho9.len() as f64,
            rtol: 0.0,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.9, CV: 3.16",
            quoted: 3.16,
            computed: st(Model::Isentropic, 10.0, -0.9, 2.5),
            rtol: 2e-3,
        },
        Claim {
            what: "Fig. 10: eh' at r/L = 0.5 (L/s 1.58, H/s 0.02): 0.040",
            quoted: 0.040,
            computed: g * h2 * 0.5 * 0.02,
            rtol: 0.013,
        },
        Claim {
            what: "4: exact p^_c at Omega 0.1, St 1, eh' -0.2, h' 2.5",
            quoted: -0.00764,
            computed: an::p_hat_c_exact(0.1, 1.0, -0.2, 2.5, g),
            rtol: 1e-3,
        },
        Claim {
            what: "4: Eq. 29 printed p^_c at the same point",
            quoted: 0.00798,
            computed: an::p_hat_c_eq29(0.1, 1.0, -0.2, 2.5, g),
            rtol: 1e-3,
        },
        Claim {
            what: "5: implicit St_c roots, eh' -1.2, h' 2.5, k 0.01",
            quoted: 2.0,
            computed: an::st_critical_fixed_k(Model::HigherOrder, 0.01, -1.2, 2.5, g).expect("valid").len() as f64,
            rtol: 0.0,
        },
    ]
}

/// The §6 claims as a text table.
pub fn claims_report() -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:<66} {:>13} {:>13}  verdict",
        "claim (MODEL.md section 6 and quoted examples)", "quoted", "computed"
    );
    for c in claims() {
        let _ = writeln!(
            o,
            "{:<66} {:>+13.5e} {:>+13.5e}  {}",
            c.what,
            c.quoted,
            c.computed,
            if c.holds() { "holds" } else { "FAILS" }
        );
    }
    o
}
