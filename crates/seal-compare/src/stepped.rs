//! The stepped labyrinth against the nonlinear equations (docs/theory.md
//! §14): the chained ND 0 cavities of the stepped reference seal, each fin
//! passing 2πR_j A_j(t) and each cavity holding 2πR̄_k V_k(t), forced by the
//! chord rule's gap and area changes of a rigid motion, against the linear W
//! of the same shape.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, Labyrinth, Land, Mode, Motion, MultiGeometry, Options};
use seal_transient::{TransientSettings, simulate_multi};
use std::fmt::Write as _;

/// One row: the motion, the amplitude, the nonlinear and linear W.
#[derive(Debug, Clone, PartialEq)]
pub struct SteppedRow {
    /// What moves ("rotation about (-2L, 0.10 m)", …).
    pub motion: &'static str,
    /// Modal amplitude (rad, or per unit of the motion).
    pub amplitude: f64,
    /// Nonlinear W, J.
    pub w_nonlinear: f64,
    /// Linear W, J.
    pub w_linear: f64,
}

impl SteppedRow {
    /// W nonlinear / W linear.
    pub fn ratio(&self) -> f64 {
        self.w_nonlinear / self.w_linear
    }
}

/// The stepped reference seal of docs/theory.md §14 (tip radii 0.120–0.126
/// m, lands outside, four 0.1 mm gaps, L = 7.9 mm, s = 5 mm, 3 → 1 bar) at
/// ND 0, 2450 Hz: rotations about two centres of different radius, an axial
/// and a mixed motion, each at two amplitudes.
///
/// # Panics
/// If a fixed case fails to solve: a bug.
pub fn stepped_rows() -> Vec<SteppedRow> {
    let pitch = 7.9e-3;
    let geo = MultiGeometry::stepped(
        vec![0.120, 0.122, 0.124, 0.126],
        pitch,
        vec![5e-3; 3],
        vec![1e-4; 4],
        Land::Outside,
        None,
    )
    .expect("valid geometry");
    let seal =
        Labyrinth::new(Gas::new(1.4, 287.05).expect("air"), OperatingPoint::new(3e5, 300.0, 1e5).expect("op"), geo)
            .expect("steady state");
    let motions: [(&'static str, Motion, f64); 4] = [
        ("rotation about (-2L, 0.10 m)", Motion::rotation_about(-2.0 * pitch, 0.10), 1e-5),
        ("rotation about (-2L, 0.14 m)", Motion::rotation_about(-2.0 * pitch, 0.14), 1e-5),
        ("axial 1 m", Motion { axial: 1.0, radial: 0.0, rotation: 0.0, centre: [0.0, 0.0] }, 1e-5),
        (
            "axial 1 m, radial -0.5 m, 2 rad about (L, 0.11 m)",
            Motion { axial: 1.0, radial: -0.5, rotation: 2.0, centre: [pitch, 0.11] },
            1e-6,
        ),
    ];
    // Tighter than the defaults (periodic to 1e-7, 400 steps): at 1e-7 the
    // settling error of the ratio is about 1e-6 itself.
    let settings = TransientSettings { tolerance: 1e-10, steps_per_period: 1600, ..TransientSettings::default() };
    let mut rows = Vec::new();
    for (name, motion, big) in motions {
        let shape = seal.geometry().rigid_shape(&motion).expect("shape");
        for amplitude in [big, big / 10.0] {
            let mode = Mode::general(2450.0, 0, shape.clone(), amplitude, None).expect("mode");
            let w_linear =
                seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).expect("linear").work_per_cycle;
            let w_nonlinear = simulate_multi(&seal, &mode, &settings).expect("nonlinear").work_per_cycle;
            rows.push(SteppedRow { motion: name, amplitude, w_nonlinear, w_linear });
        }
    }
    rows
}

/// [`stepped_rows`] as the reviewed table.
pub fn stepped_table(rows: &[SteppedRow]) -> String {
    let mut o = String::from(
        "nonlinear vs linear W, stepped reference seal of docs/theory.md section 14 (R_j 0.120-0.126 m), ND 0, 2450 Hz, HO\n",
    );
    let _ = writeln!(o, "{:<50} {:>9} {:>15} {:>15} {:>12}", "motion", "amplitude", "W nonlinear", "W linear", "ratio");
    for r in rows {
        let _ = writeln!(
            o,
            "{:<50} {:>9.0e} {:>+15.6e} {:>+15.6e} {:>12.8}",
            r.motion,
            r.amplitude,
            r.w_nonlinear,
            r.w_linear,
            r.ratio()
        );
    }
    o
}
