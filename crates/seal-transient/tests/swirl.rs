//! The nonlinear equations with a mean cavity swirl (docs/theory.md §9), in
//! the frame of the vibrating part with v = U + v′ and the internal-energy
//! form of the energy equation, against the Doppler-shifted linear W.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, Options};
use seal_transient::{TransientSettings, simulate};

/// W/Δθ² at Δθ = 1e-5 matches the linear W to this relative tolerance (the
/// nonlinear error is O(Δθ²)), as the README and docs/theory.md §9 state:
/// the worst case here is 1.9e-6 (U = +590 m/s, ω_f/ω = −0.92, without the
/// exchange); the snapshot's rows are within 1e-6.
const SWIRL_RATIO_TOL: f64 = 2e-6;

fn seal(u: f64) -> Labyrinth {
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
    Labyrinth::new(Gas::new(1.4, 287.0).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap(), geo)
        .unwrap()
        .with_uniform_swirl(u)
        .unwrap()
}

fn both(u: f64, nd: i32, f: f64, r_over_l: f64, opts: Options) -> (f64, f64) {
    let s = seal(u);
    let amp = 1e-5;
    let mode = Mode::new(f, nd, r_over_l * 7.9e-3, amp, None).unwrap();
    let lin = s.evaluate(&mode, Barotropy::HigherOrder, opts).unwrap().work_per_cycle;
    let settings = TransientSettings {
        exit_temperature: opts.exit_temperature,
        throughflow_momentum: opts.throughflow_momentum,
        ..TransientSettings::default()
    };
    let non = simulate(&s, &mode, &settings).unwrap().work_per_cycle;
    (non / (amp * amp), lin / (amp * amp))
}

#[test]
fn the_frozen_wave_reference_of_the_theory_manual_holds_in_the_nonlinear_equations() {
    // docs/theory.md §9: ND 6, 2450 Hz, r = L/2, U = +300 m/s (ω_f/ω = 0.0256):
    // W/Δθ² = +0.8689949 J, the nonlinear equations agreeing to 1e-9 absolute.
    let (non, lin) = both(300.0, 6, 2450.0, 0.5, Options::default());
    assert!((lin - 0.8689949).abs() < 2e-7, "{lin}");
    assert!((non - lin).abs() < SWIRL_RATIO_TOL * lin.abs(), "{non} vs {lin}");
}

#[test]
fn swirl_that_overtakes_the_wave_flips_the_sign_in_both_models() {
    // ω_f/ω from about −1 to +1.6 (U from +590 to −185 m/s at ND 6, 2450 Hz),
    // with and without the exchange.
    for opts in [Options::default(), Options { exit_temperature: false, throughflow_momentum: true }] {
        for u in [-185.0, -100.0, 100.0, 450.0, 590.0] {
            let (non, lin) = both(u, 6, 2450.0, 0.5, opts);
            assert!((non - lin).abs() < SWIRL_RATIO_TOL * lin.abs(), "U = {u}, {opts:?}: {non} vs {lin}");
        }
    }
    // Backward wave with the swirl reversed: the same work.
    let (a, _) = both(100.0, 6, 2450.0, 0.5, Options::default());
    let (b, _) = both(-100.0, -6, 2450.0, 0.5, Options::default());
    assert!((a - b).abs() < 1e-9 * a.abs(), "{a} vs {b}");
}
