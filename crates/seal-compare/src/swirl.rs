//! Cavity swirl cross-checks (docs/theory.md §9): the faer solve of the
//! Doppler-shifted 3×3 system against the closed forms at signed
//! (Ω_f, σ_f), and the nonlinear time-domain W with a mean swirl against
//! the Doppler-shifted linear W.

use crate::{CROSS_CHECK_RTOL, options_name, paper_seal as ps};
use seal_analytic::Model;
use seal_analytic::swirl::{doppler, p_hat_swirl};
use seal_linear::{Barotropy, FaerWorkspace, Options, SystemParams};
use std::fmt::Write as _;

/// Ω of the swirl grid.
pub const SWIRL_OMEGA: [f64; 5] = [0.1, 1.0, 3.0, 10.0, 100.0];
/// Signed St of the swirl grid (negative: a backward wave).
pub const SWIRL_ST: [f64; 6] = [-2.0, -0.7, 0.4, 0.9, 1.3, 3.0];
/// ẽh′ of the swirl grid.
pub const SWIRL_EH: [f64; 5] = [-1.5, -0.75, 0.04, 0.5, 2.0];
/// Swirl Mach numbers of the swirl grid; each St also gets M_s = St (the
/// wave frozen in the gas) and M_s = 2 St (ω_f = −ω).
pub const SWIRL_MACH: [f64; 6] = [-1.2, -0.5, -0.1, 0.25, 0.6, 1.5];

fn model_of(b: Barotropy) -> Model {
    match b {
        Barotropy::HigherOrder => Model::HigherOrder,
        Barotropy::Isentropic => Model::Isentropic,
        Barotropy::Isothermal => Model::Isothermal,
    }
}

/// For each barotropy: the points checked, the largest |Δp̂|/|p̂| between the
/// faer solve and the closed form, the largest |p̂| of the solve where the
/// wave is frozen (exactly 0 in closed form), and the points where ω_f < 0
/// flips the sign of W̃ against M_s = 0.
pub fn swirl_cross_check() -> Vec<(Barotropy, usize, f64, f64, usize)> {
    let (h, g) = (2.5, 1.4);
    let mut ws = FaerWorkspace::new();
    Barotropy::ALL
        .iter()
        .map(|&b| {
            let (mut n, mut worst, mut frozen, mut flips) = (0, 0.0f64, 0.0f64, 0);
            for &o in &SWIRL_OMEGA {
                for &st in &SWIRL_ST {
                    let sigma = 1.0 / st;
                    for &eh in &SWIRL_EH {
                        let base = SystemParams::from_hat(o, sigma, eh, h, g, b, Options::default()).expect("valid");
                        let w0 = seal_analytic::w_tilde(eh, p_hat_swirl(model_of(b), o, sigma, eh, h, g, 0.0).0);
                        for m in SWIRL_MACH.iter().copied().chain([st, 2.0 * st]) {
                            let sp = base.with_swirl_mach(m).expect("finite");
                            let x = ws.solve(&sp).expect("regular");
                            let ph = x.p_hat(&sp).expect("F_a = 1");
                            let (pc, ps) = p_hat_swirl(model_of(b), o, sigma, eh, h, g, m);
                            let ps = ps.expect("every barotropy has an in-phase part");
                            n += 1;
                            if doppler(sigma, m) == 0.0 {
                                frozen = frozen.max(ph.norm());
                                continue;
                            }
                            let scale = pc.hypot(ps);
                            worst = worst.max(((ph.re - ps).hypot(ph.im - pc)) / scale);
                            if doppler(sigma, m) < 0.0 && seal_analytic::w_tilde(eh, pc) * w0 < 0.0 {
                                flips += 1;
                            }
                        }
                    }
                }
            }
            (b, n, worst, frozen, flips)
        })
        .collect()
}

/// Bucketed to a power of ten: the last digits of rounding noise depend on
/// the platform's libm.
fn bucket(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { 10f64.powf(x.log10().ceil()) }
}

/// [`swirl_cross_check`] as a text table.
pub fn swirl_cross_check_report() -> String {
    let mut o = String::new();
    let _ =
        writeln!(o, "faer solve vs closed forms with cavity swirl (docs/theory.md section 9), h' = 2.5, gamma = 1.4");
    let _ = writeln!(
        o,
        "grid: Omega {SWIRL_OMEGA:?} x St {SWIRL_ST:?} x eh' {SWIRL_EH:?} x M_s {SWIRL_MACH:?} + St + 2 St"
    );
    let _ = writeln!(
        o,
        "{:<12} {:>7} {:>14} {:>16} {:>12}  verdict",
        "model", "points", "max rel err", "max |p^| frozen", "sign flips"
    );
    for (b, n, worst, frozen, flips) in swirl_cross_check() {
        let _ = writeln!(
            o,
            "{:<12} {:>7} {:>14.0e} {:>16.0e} {:>12}  {}",
            b.name(),
            n,
            bucket(worst),
            bucket(frozen),
            flips,
            if worst <= CROSS_CHECK_RTOL && frozen <= CROSS_CHECK_RTOL { "ok" } else { "FAIL" }
        );
    }
    o
}

/// (ND, f Hz, r/L, U m/s, options) of the nonlinear swirl check: ω_f/ω from
/// about −1 to +1.6 on the paper seal, sign flips included.
pub const SWIRL_TRANSIENT_CASES: [(i32, f64, f64, f64, Options); 8] = [
    (6, 2450.0, 0.5, -185.0, crate::ALL_OPTIONS[0]),
    (6, 2450.0, 0.5, 100.0, crate::ALL_OPTIONS[0]),
    (6, 2450.0, 0.5, 300.0, crate::ALL_OPTIONS[0]),
    (6, 2450.0, 0.5, 450.0, crate::ALL_OPTIONS[0]),
    (6, 2450.0, 0.5, 590.0, crate::ALL_OPTIONS[2]),
    (-6, 2450.0, 0.5, -100.0, crate::ALL_OPTIONS[0]),
    (2, 150.0, -1.0, 150.0, crate::ALL_OPTIONS[0]),
    (2, 150.0, -1.0, 150.0, crate::ALL_OPTIONS[2]),
];

/// One row of [`swirl_transient_report`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwirlTransientRow {
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// Torsion centre r/L.
    pub r_over_l: f64,
    /// Mean cavity swirl relative to the vibrating part, m/s.
    pub swirl: f64,
    /// ω_f/ω.
    pub doppler: f64,
    /// The options of both runs.
    pub options: Options,
    /// The linear HO W without swirl, J.
    pub w_still: f64,
    /// The nonlinear W with the swirl, J.
    pub w_nonlinear: f64,
    /// W nonlinear / the Doppler-shifted linear HO W.
    pub ratio: f64,
}

/// The nonlinear W with a mean swirl at Δθ = 1e-5 against the
/// Doppler-shifted linear HO W, for [`SWIRL_TRANSIENT_CASES`] on the paper
/// seal (R = 0.12 m; the ND 2, 150 Hz, r/L = −1 rows are the issue's
/// stable-turned-unstable example scaled to this radius).
///
/// # Panics
/// If a nonlinear run of these fixed cases fails to converge: a bug.
pub fn swirl_transient_rows() -> Vec<SwirlTransientRow> {
    use seal_linear::Mode;
    let seal = ps::seal();
    SWIRL_TRANSIENT_CASES
        .iter()
        .map(|&(nd, f, rl, u, opts)| {
            let mode = Mode::new(f, nd, rl * ps::PITCH, 1e-5, None).expect("valid");
            let s = seal.clone().with_uniform_swirl(u).expect("finite");
            let settings = seal_transient::TransientSettings {
                exit_temperature: opts.exit_temperature,
                throughflow_momentum: opts.throughflow_momentum,
                ..Default::default()
            };
            let nl = seal_transient::simulate(&s, &mode, &settings).expect("converges").work_per_cycle;
            let lin = s.evaluate(&mode, Barotropy::HigherOrder, opts).expect("regular");
            let still = seal.evaluate(&mode, Barotropy::HigherOrder, opts).expect("regular").work_per_cycle;
            SwirlTransientRow {
                nd,
                frequency: f,
                r_over_l: rl,
                swirl: u,
                doppler: lin.groups.expect("two fins at one radius").doppler,
                options: opts,
                w_still: still,
                w_nonlinear: nl,
                ratio: nl / lin.work_per_cycle,
            }
        })
        .collect()
}

/// [`swirl_transient_rows`] as a text table.
pub fn swirl_transient_table(rows: &[SwirlTransientRow]) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "nonlinear W with mean swirl vs Doppler-shifted linear HO W, paper seal, amplitude 1e-5 rad");
    let _ = writeln!(
        o,
        "{:>3} {:>7} {:>5} {:>7} {:>9} {:<12} {:>14} {:>14} {:>12}",
        "ND", "f (Hz)", "r/L", "U (m/s)", "wf/w", "options", "W linear U=0", "W nonlinear", "ratio"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:>3} {:>7.1} {:>+5.1} {:>+7.1} {:>+9.4} {:<12} {:>+14.6e} {:>+14.6e} {:>12.6}",
            r.nd,
            r.frequency,
            r.r_over_l,
            r.swirl,
            r.doppler,
            options_name(r.options),
            r.w_still,
            r.w_nonlinear,
            r.ratio
        );
    }
    o
}

/// The table of [`swirl_transient_rows`].
pub fn swirl_transient_report() -> String {
    swirl_transient_table(&swirl_transient_rows())
}
