//! The nonlinear time-domain W against the linear W (docs/theory.md §7).

use crate::{ALL_OPTIONS, options_name, paper_seal};
use seal_linear::{Barotropy, Options};
use std::fmt::Write as _;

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

/// One row of [`transient_report`]: the nonlinear W and its ratio to the
/// linear W of each barotropy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransientRow {
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// Torsion centre r/L.
    pub r_over_l: f64,
    /// Ω (Eq. 14).
    pub omega: f64,
    /// The options of both runs.
    pub options: Options,
    /// The nonlinear W at Δθ = 1e-5, J.
    pub w_nonlinear: f64,
    /// W nonlinear / W linear (HO, CV, isothermal).
    pub ratio: [f64; 3],
}

/// The nonlinear time-domain W at Δθ = 1e-5 against the linear W of every
/// barotropy (with the same options) for [`TRANSIENT_CASES`].
///
/// # Panics
/// If a nonlinear run of these fixed cases fails to converge: a bug.
pub fn transient_rows() -> Vec<TransientRow> {
    use paper_seal as ps;
    use seal_linear::Mode;
    let seal = ps::seal();
    TRANSIENT_CASES
        .iter()
        .map(|&(nd, f, rl, opts)| {
            let mode = Mode::new(f, nd, rl * ps::PITCH, 1e-5, None).expect("valid");
            let settings = seal_transient::TransientSettings {
                exit_temperature: opts.exit_temperature,
                throughflow_momentum: opts.throughflow_momentum,
                ..Default::default()
            };
            let nl = seal_transient::simulate(&seal, &mode, &settings).expect("converges").work_per_cycle;
            let lin = |b| seal.evaluate(&mode, b, opts).expect("regular");
            let ho = lin(Barotropy::HigherOrder);
            TransientRow {
                nd,
                frequency: f,
                r_over_l: rl,
                omega: ho.groups.expect("two fins at one radius").omega,
                options: opts,
                w_nonlinear: nl,
                ratio: [
                    nl / ho.work_per_cycle,
                    nl / lin(Barotropy::Isentropic).work_per_cycle,
                    nl / lin(Barotropy::Isothermal).work_per_cycle,
                ],
            }
        })
        .collect()
}

/// [`transient_rows`] as a text table.
pub fn transient_table(rows: &[TransientRow]) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "nonlinear time-domain W vs linear W, paper seal, amplitude 1e-5 rad (W in J)");
    let _ = writeln!(
        o,
        "{:>3} {:>7} {:>5} {:>8} {:<16} {:>14} {:>12} {:>10} {:>10}",
        "ND", "f (Hz)", "r/L", "Omega", "options", "W nonlinear", "HO ratio", "CV ratio", "iso ratio"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:>3} {:>7.1} {:>+5.1} {:>8.4} {:<16} {:>+14.6e} {:>12.6} {:>10.4} {:>10.4}",
            r.nd,
            r.frequency,
            r.r_over_l,
            r.omega,
            options_name(r.options),
            r.w_nonlinear,
            r.ratio[0],
            r.ratio[1],
            r.ratio[2]
        );
    }
    o
}

/// The table of [`transient_rows`].
pub fn transient_report() -> String {
    transient_table(&transient_rows())
}
