//! The N-fin solver at N = 2 against the two-fin model, and the paper seal
//! with N fins.

use crate::paper_seal;
use seal_linear::{Barotropy, Options};
use std::fmt::Write as _;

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
    use seal_linear::{Labyrinth, Mode, MultiGeometry, MultiWorkspace};
    let gas = seal_flow::Gas::new(ps::GAMMA, ps::R_GAS).expect("valid");
    let op = seal_flow::OperatingPoint::new(ps::P0, ps::T0, ps::PE).expect("valid");
    let mut out = Vec::new();
    let mut ws = MultiWorkspace::new();
    for b in Barotropy::ALL {
        for opts in ALL_OPTIONS {
            let mut worst = 0.0f64;
            for ratio in [0.8, 1.0, 1.25] {
                let (h1, h2) = (ps::GAP, ps::GAP * ratio);
                let geo = MultiGeometry::new(ps::RADIUS, ps::PITCH, vec![ps::HEIGHT], vec![h1, h2]).expect("valid");
                // The closed form (Labyrinth::new takes it for two fins) and the block solve.
                let two = Labyrinth::new(gas, op, geo.clone()).expect("valid");
                let multi = Labyrinth::new_general(gas, op, geo).expect("valid");
                let surface = 2.0 * std::f64::consts::PI * ps::RADIUS * ps::PITCH;
                for rl in [-4.0, -1.0, 0.5, 2.0, 7.0] {
                    for nd in [0, 1, 3, 8, 20] {
                        for f in [100.0, 2450.0, 20000.0] {
                            let mode = Mode::new(f, nd, rl * ps::PITCH, ps::AMPLITUDE, None).expect("valid");
                            let a = two.evaluate(&mode, b, opts).expect("regular");
                            let m = multi.evaluate_in(&mut ws, &mode, b, opts).expect("regular");
                            assert!(a.groups.is_some() && m.groups.is_none());
                            let p = a.response[0][0];
                            let d = (m.response[0][0] - p).norm() / p.norm();
                            // W relative to its scale π S |r| p_c Δθ² |P|: W ∝ Im P can
                            // cancel to far below |P|, and the solves agree in P.
                            let scale = std::f64::consts::PI
                                * surface
                                * mode.torsion_centre().unwrap_or_default().abs()
                                * two.cavity_pressures()[0]
                                * mode.amplitude()
                                * mode.amplitude()
                                * p.norm();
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
    use seal_linear::{Labyrinth, Mode, MultiGeometry, MultiWorkspace};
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
        let seal = Labyrinth::new(gas, op, geo).expect("valid");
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
