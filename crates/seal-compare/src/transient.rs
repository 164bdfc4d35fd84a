//! The nonlinear time-domain W against the linear W (docs/theory.md §7).

#[allow(clippy::wildcard_imports)]
use super::*;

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
