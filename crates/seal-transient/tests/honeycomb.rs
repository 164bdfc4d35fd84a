//! Honeycomb cells in the chained nonlinear cavities (docs/theory.md §15):
//! the cell gas at the cavity's pressure, compressed polytropically, the
//! exchange carrying the cavity's enthalpy when the cells fill and theirs
//! when they empty. W/Δq² of the nonlinear run tends to the linear W, whose
//! only change is the mass row's storage term.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, CellProcess, Honeycomb, Labyrinth, Mode, MultiGeometry, Options};
use seal_transient::{TransientSettings, simulate_multi};

const L: f64 = 3.175e-3;

fn seal(process: CellProcess, fins: usize) -> Labyrinth {
    let gaps = [0.20e-3, 0.18e-3, 0.16e-3, 0.19e-3, 0.17e-3][..fins].to_vec();
    let geo = MultiGeometry::new(0.12, L, vec![L; fins - 1], gaps)
        .unwrap()
        .with_honeycomb(Honeycomb::new(vec![3e-3; fins - 1], 0.88, process, None).unwrap())
        .unwrap();
    Labyrinth::new(Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), geo).unwrap()
}

/// 1 − W_nl/W_lin at amplitude `dq` for the §15 reference seal's rotation
/// about −3L at 2450 Hz, ND 0.
fn gap(s: &Labyrinth, dq: f64) -> f64 {
    let mode = Mode::new(2450.0, 0, -3.0 * L, dq, None).unwrap();
    let lin = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
    let nl = simulate_multi(s, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
    1.0 - nl / lin
}

#[test]
fn isentropic_cells_in_the_nonlinear_chain_give_the_linear_work() {
    // docs/theory.md §15: 1.2e-7 at 1e-5 rad and 4e-8 at 3e-6 on the
    // reference seal (the independent integration beside the references).
    let s = seal(CellProcess::Isentropic, 4);
    let (a, b) = (gap(&s, 1e-5), gap(&s, 3e-6));
    assert!(a.abs() < 2.5e-7 && b.abs() < 1e-7, "{a:e} {b:e}");
    // The cells matter: the smooth land's W is 36 % higher at ND 0.
    let mode = Mode::new(2450.0, 0, -3.0 * L, 1e-5, None).unwrap();
    let nl = simulate_multi(&s, &mode, &TransientSettings::default()).unwrap().work_per_cycle;
    assert!((nl / 1e-10 / 88.1639923 - 1.0).abs() < 3e-7, "{nl}");
}

#[test]
fn isothermal_cells_and_a_two_fin_chain_tend_to_the_linear_work() {
    // 1 − W_nl/W_lin falls with the amplitude (O(Δq): the cells' and the
    // cavity's temperatures differ at second order in the exchange), to
    // 1.6e-7 at 1e-6 rad for isothermal cells here.
    for (process, fins) in [(CellProcess::Isothermal, 4), (CellProcess::Isentropic, 2), (CellProcess::Isothermal, 5)] {
        let s = seal(process, fins);
        let (a, b) = (gap(&s, 1e-5), gap(&s, 3e-6));
        assert!(a.abs() < 2e-6 && b.abs() < a.abs() / 2.5, "{process:?} {fins} fins: {a:e} then {b:e}");
    }
}
