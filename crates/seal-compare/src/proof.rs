//! The nonlinear proof table (docs/theory.md §7, §8): the chained N-fin
//! cavities integrated to their periodic state against the linear W, at
//! three amplitudes, so that 1 − W_nl/W_lin shows its O(Δθ²) fall.

use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, Options};
use std::fmt::Write as _;

/// The fin counts, nodal diameters and amplitudes of [`proof_rows`]. The
/// chained run covers ND 0; travelling waves on N fins are still to come.
pub const PROOF_FINS: [usize; 3] = [3, 5, 8];
/// The nodal diameters of the table.
pub const PROOF_NDS: [i32; 1] = [0];
/// The amplitudes, rad.
pub const PROOF_AMPLITUDES: [f64; 3] = [1e-4, 1e-5, 1e-6];

/// One row of [`proof_table`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProofRow {
    /// Fins.
    pub fins: usize,
    /// Nodal diameter.
    pub nd: i32,
    /// Rotation amplitude, rad.
    pub amplitude: f64,
    /// The nonlinear W, J.
    pub w_nonlinear: f64,
    /// The linear W, J.
    pub w_linear: f64,
    /// The periodicity residual of the nonlinear run (relative to the oscillation).
    pub residual: f64,
}

impl ProofRow {
    /// W nonlinear / W linear.
    pub fn ratio(&self) -> f64 {
        self.w_nonlinear / self.w_linear
    }
}

/// The seal of the table with `n` fins: the paper seal's cavity (R = 0.12 m,
/// L = 7.9 mm, s = 5 mm, gaps 0.1 mm) repeated, P0 = 4e5 Pa, p_e = 1e5 Pa,
/// T0 = 300 K, γ = 1.4, R_g = 287.05.
fn seal(n: usize) -> Labyrinth {
    let gas = seal_flow::Gas::new(1.4, 287.05).expect("valid");
    let op = seal_flow::OperatingPoint::new(4e5, 300.0, 1e5).expect("valid");
    let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).expect("valid");
    Labyrinth::new(gas, op, g).expect("valid")
}

/// Every (fins, ND, amplitude) of the table at 2450 Hz, rotating about
/// z = −2L from the seal midpoint, HO, no options.
///
/// # Panics
/// If a run of these fixed cases fails: a bug.
pub fn proof_rows() -> Vec<ProofRow> {
    let mut rows = Vec::new();
    for &n in &PROOF_FINS {
        let s = seal(n);
        for &nd in &PROOF_NDS {
            for &a in &PROOF_AMPLITUDES {
                let mode = Mode::new(2450.0, nd, -2.0 * 7.9e-3, a, None).expect("valid");
                let nl = seal_transient::simulate_multi(&s, &mode, &seal_transient::TransientSettings::default())
                    .expect("periodic");
                let lin = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).expect("regular");
                rows.push(ProofRow {
                    fins: n,
                    nd,
                    amplitude: a,
                    w_nonlinear: nl.work_per_cycle,
                    w_linear: lin.work_per_cycle,
                    residual: nl.periodicity_residual,
                });
            }
        }
    }
    rows
}

/// The table: 1 − W_nl/W_lin to two digits, which falls by ~100 per decade
/// of amplitude until the floor the periodicity residual leaves (about
/// 1e-9 here, stated in the table's last line).
pub fn proof_table(rows: &[ProofRow]) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "nonlinear proof: chained cavities at their periodic state (shooting) vs linear HO W, 2450 Hz, rotation about -2L"
    );
    let _ = writeln!(
        o,
        "{:>4} {:>3} {:>9} {:>15} {:>15} {:>12}",
        "fins", "ND", "amplitude", "W nl (J)", "W lin (J)", "1 - ratio"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:>4} {:>3} {:>9.0e} {:>+15.6e} {:>+15.6e} {:>+12.1e}",
            r.fins,
            r.nd,
            r.amplitude,
            r.w_nonlinear,
            r.w_linear,
            1.0 - r.ratio()
        );
    }
    let _ = writeln!(o, "floor: 1 - ratio below about 1e-9 is the periodicity residual's (rounding), not the physics");
    o
}
