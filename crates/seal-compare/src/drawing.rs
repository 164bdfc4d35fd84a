//! The drawing's κ against the nonlinear equations (docs/theory.md §13):
//! the chained ND 0 cavities of the reference seal forced by the
//! instantaneous effective gaps H_j(c_j(t)) = C_d(c) μ(c) c against the
//! linear W with δH_j = κ_j (H_j/c_j) δc_j, and against the linear W with
//! δH_j = δc_j (effective gaps typed in).

use seal_flow::discharge::{CarryOver, DischargeModel, Drawing};
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, GeneralShape, Labyrinth, Mode, MultiGeometry, Options, c64};
use seal_transient::{TransientSettings, simulate_multi_with_gaps};
use std::fmt::Write as _;

/// One row: torsion centre r/L, amplitude, nonlinear W, and its ratios.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrawingRow {
    /// Torsion centre from the seal midpoint, in pitches.
    pub r_over_l: f64,
    /// Rotation amplitude, rad.
    pub amplitude: f64,
    /// Nonlinear W, J.
    pub w_nonlinear: f64,
    /// W nonlinear / linear W with the κ-scaled forcing.
    pub ratio_kappa: f64,
    /// W nonlinear / linear W with δH = δc.
    pub ratio_effective: f64,
}

/// The reference seal of docs/theory.md §13 (four fins, c = 0.30, 0.30,
/// 0.25, 0.30 mm, w = 0.15 mm, L = s = 3.175 mm, laby3 + Vermes) at ND 0,
/// 2450 Hz, for two torsion centres and two amplitudes.
///
/// # Panics
/// If a fixed case fails to solve: a bug.
pub fn drawing_rows() -> Vec<DrawingRow> {
    let (pitch, c) = (3.175e-3, [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3]);
    let d = Drawing::new(&c, &[0.15e-3; 4], pitch, DischargeModel::Laby3, CarryOver::Vermes).expect("valid drawing");
    let h = d.effective_gaps();
    let geo = MultiGeometry::new(0.12, pitch, vec![pitch; 3], h).expect("valid geometry");
    let seal =
        Labyrinth::new(Gas::new(1.4, 287.05).expect("air"), OperatingPoint::new(3e5, 300.0, 1e5).expect("op"), geo)
            .expect("steady state");
    let xi: Vec<f64> = (1..=4).map(|j| seal.geometry().fin_position(j)).collect();
    let mut rows = Vec::new();
    for r_over_l in [-3.0, 1.5] {
        let r = r_over_l * pitch;
        let area: Vec<c64> = xi.windows(2).map(|w| c64::new(pitch * (r - 0.5 * (w[0] + w[1])), 0.0)).collect();
        let shape = |k: &dyn Fn(usize) -> f64| {
            GeneralShape::new(xi.iter().enumerate().map(|(j, x)| c64::new(k(j) * (r - x), 0.0)).collect(), area.clone())
                .expect("shape")
        };
        let kappa = shape(&|j| d.fins[j].gap_sensitivity());
        let plain = shape(&|_| 1.0);
        for amplitude in [1e-4, 1e-5] {
            let mode = |s: &GeneralShape| Mode::general(2450.0, 0, s.clone(), amplitude, None).expect("mode");
            let linear = |s: &GeneralShape| {
                seal.evaluate(&mode(s), Barotropy::HigherOrder, Options::default()).expect("linear").work_per_cycle
            };
            let law = |j: usize, s: f64| {
                let f = d.fins.get(j)?;
                d.effective_gap_at(j, f.clearance + s / f.gap_sensitivity())
            };
            let nl = simulate_multi_with_gaps(&seal, &mode(&kappa), &TransientSettings::default(), Some(&law))
                .expect("nonlinear")
                .work_per_cycle;
            rows.push(DrawingRow {
                r_over_l,
                amplitude,
                w_nonlinear: nl,
                ratio_kappa: nl / linear(&kappa),
                ratio_effective: nl / linear(&plain),
            });
        }
    }
    rows
}

/// [`drawing_rows`] as the reviewed table.
pub fn drawing_table(rows: &[DrawingRow]) -> String {
    let mut o = String::from(
        "nonlinear W with the drawing's H(c(t)) vs linear W, reference seal of docs/theory.md section 13, ND 0, 2450 Hz\n",
    );
    let _ = writeln!(
        o,
        "{:>6} {:>10} {:>15} {:>14} {:>16}",
        "r/L", "amplitude", "W nonlinear", "ratio kappa", "ratio dH = dc"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:>+6.1} {:>10.0e} {:>+15.6e} {:>14.8} {:>16.4}",
            r.r_over_l, r.amplitude, r.w_nonlinear, r.ratio_kappa, r.ratio_effective
        );
    }
    o
}
