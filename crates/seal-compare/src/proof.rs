//! The nonlinear proof table (docs/theory.md §7, §8): the chained N-fin
//! cavities at their periodic state against the linear W, at three
//! amplitudes, so that 1 − W_nl/W_lin shows its O(Δθ²) fall: ND 0 by
//! shooting, every other ND as the travelling wave, for straight chains of
//! 3, 5 and 8 fins, a swirl per cavity, a stepped seal and a drawing.

use seal_flow::discharge::{CarryOver, DischargeModel, Drawing};
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, GeneralShape, Labyrinth, Land, Mode, Motion, MultiGeometry, Options, c64};
use seal_transient::{GapLaw, TransientSettings, simulate_multi_with_gaps, simulate_wave};
use std::fmt::Write as _;

/// The fin counts of the straight chains.
pub const PROOF_FINS: [usize; 3] = [3, 5, 8];
/// The nodal diameters of the straight chains.
pub const PROOF_NDS: [i32; 3] = [0, 3, 8];
/// The amplitudes of the straight chains, rad.
pub const PROOF_AMPLITUDES: [f64; 3] = [1e-4, 1e-5, 1e-6];

/// The collocation residual's floor on 1 − W_nl/W_lin; the table shows
/// smaller values as below it.
pub const COLLOCATION_FLOOR: f64 = 3e-10;

/// One row of [`proof_table`].
#[derive(Debug, Clone, PartialEq)]
pub struct ProofRow {
    /// The seal ("straight", "swirl per cavity", "stepped", "drawing").
    pub case: &'static str,
    /// Fins.
    pub fins: usize,
    /// Nodal diameter.
    pub nd: i32,
    /// `shooting` or `collocation`.
    pub method: &'static str,
    /// Modal amplitude (rad for a rotation).
    pub amplitude: f64,
    /// The nonlinear W, J.
    pub w_nonlinear: f64,
    /// The linear W, J.
    pub w_linear: f64,
    /// The periodicity (or collocation) residual of the nonlinear run,
    /// relative to the oscillation.
    pub residual: f64,
}

impl ProofRow {
    /// W nonlinear / W linear.
    pub fn ratio(&self) -> f64 {
        self.w_nonlinear / self.w_linear
    }
}

fn air() -> Gas {
    Gas::new(1.4, 287.05).expect("valid")
}

/// The straight seal with `n` fins: the paper seal's cavity (R = 0.12 m,
/// L = 7.9 mm, s = 5 mm, gaps 0.1 mm) repeated, P0 = 4e5 Pa, p_e = 1e5 Pa,
/// T0 = 300 K, γ = 1.4, R_g = 287.05.
fn straight(n: usize) -> Labyrinth {
    let op = OperatingPoint::new(4e5, 300.0, 1e5).expect("valid");
    let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).expect("valid");
    Labyrinth::new(air(), op, g).expect("valid")
}

/// The rows of one seal and mode at each of `amplitudes`: ND 0 by
/// shooting, any other ND as the travelling wave.
fn rows_of(
    case: &'static str,
    seal: &Labyrinth,
    mode: &Mode,
    options: Options,
    law: Option<&GapLaw<'_>>,
    amplitudes: &[f64],
) -> Vec<ProofRow> {
    let settings = TransientSettings {
        exit_temperature: options.exit_temperature,
        throughflow_momentum: options.throughflow_momentum,
        ..TransientSettings::default()
    };
    amplitudes
        .iter()
        .map(|&a| {
            let mode = mode.with_amplitude(a).expect("valid");
            let nl = if mode.nodal_diameter() == 0 {
                simulate_multi_with_gaps(seal, &mode, &settings, law)
            } else {
                simulate_wave(seal, &mode, &settings, law)
            }
            .expect("periodic");
            let lin = seal.evaluate(&mode, Barotropy::HigherOrder, options).expect("regular");
            ProofRow {
                case,
                fins: seal.fins(),
                nd: mode.nodal_diameter(),
                method: nl.method.name(),
                amplitude: a,
                w_nonlinear: nl.work_per_cycle,
                w_linear: lin.work_per_cycle,
                residual: nl.periodicity_residual,
            }
        })
        .collect()
}

/// Every row of the table at 2450 Hz (2210 Hz for the stepped seal), HO:
///
/// - straight chains of [`PROOF_FINS`] at [`PROOF_NDS`], rotating about
///   z = −2L from the seal midpoint, no options;
/// - five fins with a swirl per cavity (−60, 40, 120, 200 m/s relative to
///   the vibrating part) and the through-flow exchange, at ND 3 and 8;
/// - the six-fin stepped seal of docs/theory.md §7's reproduction (tip
///   radii 104.6–116.2 mm, land inside, axial 0.37 m plus 1 rad about
///   (−3.1 mm, 113.3 mm)) at ND 0, −3 and 5, amplitudes 1e-5 to 1e-7;
/// - the reference drawing of docs/theory.md §13 (four fins, Laby3 with
///   Vermes, the gaps H_j(c_j(t)) of the drawing) about z = −3L at ND 0, 3
///   and 8.
///
/// # Panics
/// If a run of these fixed cases fails: a bug.
pub fn proof_rows() -> Vec<ProofRow> {
    let mut rows = Vec::new();
    let none = Options::default();
    for &n in &PROOF_FINS {
        let s = straight(n);
        for &nd in &PROOF_NDS {
            let mode = Mode::new(2450.0, nd, -2.0 * 7.9e-3, 1.0, None).expect("valid");
            rows.extend(rows_of("straight", &s, &mode, none, None, &PROOF_AMPLITUDES));
        }
    }
    let swirl = straight(5).with_swirl(vec![-60.0, 40.0, 120.0, 200.0]).expect("valid");
    let exchange = Options { exit_temperature: false, throughflow_momentum: true };
    for nd in [3, 8] {
        let mode = Mode::new(2450.0, nd, -2.0 * 7.9e-3, 1.0, None).expect("valid");
        rows.extend(rows_of("swirl per cavity", &swirl, &mode, exchange, None, &PROOF_AMPLITUDES));
    }
    let geo = MultiGeometry::stepped(
        vec![0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162],
        0.006,
        vec![0.0044; 5],
        vec![0.00012, 0.00011, 0.0001, 0.0001, 0.00011, 9e-5],
        Land::Inside,
        None,
    )
    .expect("valid");
    let shape =
        geo.rigid_shape(&Motion { axial: 0.37, radial: 0.0, rotation: 1.0, centre: [-0.0031, 0.1133] }).expect("valid");
    let stepped = Labyrinth::new(air(), OperatingPoint::new(2.9e5, 350.0, 1.1e5).expect("valid"), geo).expect("valid");
    for nd in [0, -3, 5] {
        let mode = Mode::general(2210.0, nd, shape.clone(), 1.0, None).expect("valid");
        rows.extend(rows_of("stepped", &stepped, &mode, none, None, &[1e-5, 1e-6, 1e-7]));
    }
    let (pitch, c) = (3.175e-3, [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]);
    let d = Drawing::new(&c, &[0.15e-3; 4], pitch, DischargeModel::Laby3, CarryOver::Vermes).expect("valid drawing");
    let h = d.effective_gaps();
    let geo = MultiGeometry::new(0.12, pitch, vec![pitch; 3], h).expect("valid geometry");
    let drawn = Labyrinth::new(air(), OperatingPoint::new(3e5, 300.0, 1e5).expect("op"), geo).expect("steady state");
    let xi: Vec<f64> = (1..=4).map(|j| drawn.geometry().fin_position(j)).collect();
    let r = -3.0 * pitch;
    let shape = GeneralShape::new(
        xi.iter().zip(&d.fins).map(|(x, f)| c64::new(f.gap_sensitivity() * (r - x), 0.0)).collect(),
        xi.windows(2).map(|w| c64::new(pitch * (r - 0.5 * (w[0] + w[1])), 0.0)).collect(),
    )
    .expect("valid");
    let law = |j: usize, s: f64| {
        let f = d.fins.get(j)?;
        d.effective_gap_at(j, f.clearance + s / f.gap_sensitivity())
    };
    for nd in [0, 3, 8] {
        let mode = Mode::general(2450.0, nd, shape.clone(), 1.0, None).expect("valid");
        rows.extend(rows_of("drawing", &drawn, &mode, none, Some(&law), &PROOF_AMPLITUDES));
    }
    rows
}

/// The table: 1 − W_nl/W_lin to two digits, which falls by ~100 per decade
/// of amplitude until the floor the residual leaves (up to 5e-9 of W by
/// shooting, 3e-10 by collocation, stated in the table's last line).
pub fn proof_table(rows: &[ProofRow]) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "nonlinear proof: the chained cavities at their periodic state vs linear HO W (ND 0 by shooting, ND != 0 as the travelling wave)"
    );
    let _ = writeln!(
        o,
        "{:<16} {:>4} {:>3} {:<11} {:>9} {:>15} {:>15} {:>12}",
        "case", "fins", "ND", "method", "amplitude", "W nl (J)", "W lin (J)", "1 - ratio"
    );
    for r in rows {
        // Below the collocation floor the digits are rounding's (and the LU
        // kernels' on this machine): the table says so instead.
        let e = 1.0 - r.ratio();
        let shown = if r.method == "collocation" && e.abs() < COLLOCATION_FLOOR {
            format!("< {COLLOCATION_FLOOR:.0e}")
        } else {
            format!("{e:+.1e}")
        };
        let _ = writeln!(
            o,
            "{:<16} {:>4} {:>3} {:<11} {:>9.0e} {:>+15.6e} {:>+15.6e} {:>12}",
            r.case, r.fins, r.nd, r.method, r.amplitude, r.w_nonlinear, r.w_linear, shown
        );
    }
    let _ = writeln!(
        o,
        "floor: 1 - ratio within about 5e-9 of 0 (shooting: a period's rounding) or 3e-10 (collocation, shown as < 3e-10) is the residual's, not the physics"
    );
    o
}
