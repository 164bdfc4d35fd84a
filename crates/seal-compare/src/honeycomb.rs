//! Honeycomb lands (docs/theory.md §15): the closed forms with cells
//! (d → d + c) against the direct solve, and the chained nonlinear
//! cavities with cell gas against the linear W at three amplitudes.

use seal_linear::{
    Barotropy, CellProcess, Honeycomb, Labyrinth, Land, Mode, Motion, MultiGeometry, Options, SystemParams, solve_faer,
};
use std::fmt::Write as _;

/// The amplitudes of [`honeycomb_rows`], rad.
pub const HONEYCOMB_AMPLITUDES: [f64; 3] = [1e-4, 1e-5, 1e-6];

/// One row of [`honeycomb_table`].
#[derive(Debug, Clone, PartialEq)]
pub struct HoneycombRow {
    /// The seal and its cells.
    pub case: &'static str,
    /// Rotation amplitude, rad.
    pub amplitude: f64,
    /// The nonlinear W, J.
    pub w_nonlinear: f64,
    /// The linear W, J.
    pub w_linear: f64,
}

impl HoneycombRow {
    /// W nonlinear / W linear.
    pub fn ratio(&self) -> f64 {
        self.w_nonlinear / self.w_linear
    }
}

fn gas() -> seal_flow::Gas {
    seal_flow::Gas::new(1.4, 287.05).expect("valid")
}

fn op() -> seal_flow::OperatingPoint {
    seal_flow::OperatingPoint::new(3e5, 300.0, 1e5).expect("valid")
}

/// The four-fin reference seal of §15 (R = 0.12 m, L = s = 3.175 mm,
/// gaps 0.20, 0.18, 0.16, 0.19 mm; two fins: the first two) over cells of
/// `depths` with φ_open = 0.88.
fn straight(depths: &[f64], process: CellProcess) -> Labyrinth {
    let l = 3.175e-3;
    let n = depths.len() + 1;
    let gaps = [0.20e-3, 0.18e-3, 0.16e-3, 0.19e-3][..n].to_vec();
    let geo = MultiGeometry::new(0.12, l, vec![l; n - 1], gaps)
        .and_then(|g| g.with_honeycomb(Honeycomb::new(depths.to_vec(), 0.88, process, None)?))
        .expect("valid");
    Labyrinth::new(gas(), op(), geo).expect("valid")
}

/// Every case of the table at 2450 Hz, ND 0, HO: the §15 reference seal
/// rotating about −3L with isentropic, isothermal and partial cells, two
/// fins, and the stepped seal of §14 rotating about (−2L, 0.10 m) over
/// 2.5 mm cells with φ_open = 0.9.
///
/// # Panics
/// If a run of these fixed cases fails: a bug.
pub fn honeycomb_rows() -> Vec<HoneycombRow> {
    let l = 3.175e-3;
    let rotation = |a: f64| Mode::new(2450.0, 0, -3.0 * l, a, None).expect("valid");
    let stepped = {
        let geo = MultiGeometry::stepped(
            vec![0.120, 0.122, 0.124, 0.126],
            7.9e-3,
            vec![5e-3; 3],
            vec![1e-4; 4],
            Land::Outside,
            None,
        )
        .and_then(|g| g.with_honeycomb(Honeycomb::new(vec![2.5e-3; 3], 0.9, CellProcess::Isentropic, None)?))
        .expect("valid");
        Labyrinth::new(gas(), op(), geo).expect("valid")
    };
    let shape = stepped.geometry().rigid_shape(&Motion::rotation_about(-2.0 * 7.9e-3, 0.10)).expect("valid");
    let stepped_mode = |a: f64| Mode::general(2450.0, 0, shape.clone(), a, None).expect("valid");
    type Case<'a> = (&'static str, Labyrinth, &'a dyn Fn(f64) -> Mode);
    let cases: [Case<'_>; 5] = [
        ("4 fins, 3 mm cells, isentropic", straight(&[3e-3; 3], CellProcess::Isentropic), &rotation),
        ("4 fins, 3 mm cells, isothermal", straight(&[3e-3; 3], CellProcess::Isothermal), &rotation),
        ("4 fins, cells over cavities 1 and 3", straight(&[3e-3, 0.0, 3e-3], CellProcess::Isentropic), &rotation),
        ("2 fins, 3 mm cells, isentropic", straight(&[3e-3], CellProcess::Isentropic), &rotation),
        ("stepped (theory 14), 2.5 mm cells", stepped.clone(), &stepped_mode),
    ];
    let mut rows = Vec::new();
    for (case, seal, mode) in cases {
        for &a in &HONEYCOMB_AMPLITUDES {
            let m = mode(a);
            let nl = seal_transient::simulate_multi(&seal, &m, &seal_transient::TransientSettings::default())
                .expect("periodic");
            let lin = seal.evaluate(&m, Barotropy::HigherOrder, Options::default()).expect("regular");
            rows.push(HoneycombRow {
                case,
                amplitude: a,
                w_nonlinear: nl.work_per_cycle,
                w_linear: lin.work_per_cycle,
            });
        }
    }
    rows
}

/// The largest relative difference between the closed forms with cells
/// (`seal_analytic::p_hat_with_cells`) and the direct 3×3 solve over HO, CV
/// and isothermal × Ω ∈ {0.1, 1, 10, 100} × σ ∈ {0, 0.5, 1.5} ×
/// ẽh′ ∈ {−1, 0.5} × c ∈ {0.1, 1, 5}: (p̂_c, p̂_s), relative to |p̂|.
///
/// # Panics
/// If a solve of these fixed points fails: a bug.
pub fn cells_closed_form_deviation() -> f64 {
    use seal_analytic::Model;
    let mut worst = 0.0f64;
    for (model, baro) in [
        (Model::HigherOrder, Barotropy::HigherOrder),
        (Model::Isentropic, Barotropy::Isentropic),
        (Model::Isothermal, Barotropy::Isothermal),
    ] {
        for omega in [0.1, 1.0, 10.0, 100.0] {
            for sigma in [0.0, 0.5, 1.5] {
                for eh in [-1.0, 0.5] {
                    for c in [0.1, 1.0, 5.0] {
                        let sp = SystemParams::from_hat(omega, sigma, eh, 2.5, 1.4, baro, Options::default())
                            .and_then(|s| s.with_cells(c))
                            .expect("valid");
                        let p = solve_faer(&sp).expect("regular").p_hat(&sp).expect("regular");
                        let (pc, ps) = seal_analytic::p_hat_with_cells(model, omega, sigma, eh, 2.5, 1.4, c);
                        worst = worst.max(((p.im - pc).hypot(p.re - ps)) / p.norm());
                    }
                }
            }
        }
    }
    worst
}

/// The table: 1 − W_nl/W_lin to two digits per case and amplitude, and the
/// closed forms' agreement with the solve.
pub fn honeycomb_table(rows: &[HoneycombRow], closed_form: f64) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "honeycomb lands (theory 15): chained cavities with cell gas at their periodic state vs linear HO W, 2450 Hz, ND 0"
    );
    let _ = writeln!(o, "{:<38} {:>9} {:>15} {:>15} {:>12}", "case", "amplitude", "W nl (J)", "W lin (J)", "1 - ratio");
    for r in rows {
        let _ = writeln!(
            o,
            "{:<38} {:>9.0e} {:>+15.6e} {:>+15.6e} {:>+12.1e}",
            r.case,
            r.amplitude,
            r.w_nonlinear,
            r.w_linear,
            1.0 - r.ratio()
        );
    }
    let _ = writeln!(
        o,
        "1 - ratio falls with the amplitude, ~10x per decade where the cells' exchange dominates (filling with the cavity's enthalpy, emptying with their own)"
    );
    let _ = writeln!(
        o,
        "closed forms with cells (d -> d + c) against the 3x3 solve, 216 points: within 1e-12: {}",
        if closed_form < 1e-12 { "yes" } else { "NO" }
    );
    o
}
