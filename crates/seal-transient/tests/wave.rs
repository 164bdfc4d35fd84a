//! The travelling wave of the chained cavities (docs/theory.md §7): against
//! the two independent time-domain runs where they overlap (the shooting
//! chain at ND 0, the two-fin run at any ND), and against the linear W as
//! O(Δθ²) for N fins at ND ≠ 0 with every option the linear model takes.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, GeneralShape, Labyrinth, Land, Mode, Motion, MultiGeometry, Options};
use seal_transient::{Method, TransientError, TransientSettings, simulate, simulate_multi, simulate_wave};

fn gas() -> Gas {
    Gas::new(1.4, 287.05).unwrap()
}

/// The paper seal's cavity repeated over `n` fins at 4e5/1e5 Pa, 300 K.
fn chain(n: usize) -> Labyrinth {
    let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).unwrap();
    Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), g).unwrap()
}

fn settings(options: Options) -> TransientSettings {
    TransientSettings {
        exit_temperature: options.exit_temperature,
        throughflow_momentum: options.throughflow_momentum,
        ..TransientSettings::default()
    }
}

/// `a` within `rtol` of `b`, relative.
fn agree(a: f64, b: f64, rtol: f64, what: &str) {
    let d = a / b - 1.0;
    assert!(d.abs() < rtol, "{what}: {a} vs {b} ({d:e})");
}

fn ratio(seal: &Labyrinth, mode: &Mode, options: Options) -> f64 {
    let nl = simulate_wave(seal, mode, &settings(options), None).unwrap();
    assert_eq!((nl.method, nl.cycles), (Method::Collocation, 0));
    // The collocation residual, relative to the oscillation: 1e-10, or
    // rounding's floor (a few 1e-13 of the steady state) at 1e-6 and below.
    assert!(nl.periodicity_residual <= 1e-10 || mode.amplitude() < 1e-5, "{:e}", nl.periodicity_residual);
    assert!(nl.periodicity_residual <= 1e-8, "{:e}", nl.periodicity_residual);
    nl.work_per_cycle / seal.evaluate(mode, Barotropy::HigherOrder, options).unwrap().work_per_cycle
}

#[test]
fn at_nd_0_the_wave_is_the_shooting_chain() {
    // Two methods that share only the equations' right sides: RK4 with
    // Newton–Krylov on the period map, and collocation in the phase. The
    // shooting run's own W error (from twice the steps) is ~1e-10 here.
    for n in [3, 5] {
        for options in [Options::default(), Options { exit_temperature: true, throughflow_momentum: true }] {
            let seal = chain(n);
            let mode = Mode::new(2450.0, 0, -2.0 * 7.9e-3, 1e-5, None).unwrap();
            let a = simulate_multi(&seal, &mode, &settings(options)).unwrap();
            let b = simulate_wave(&seal, &mode, &settings(options), None).unwrap();
            assert_eq!(a.method, Method::Shooting);
            agree(b.work_per_cycle, a.work_per_cycle, 1e-9, &format!("{n} fins {options:?}: wave vs shooting"));
        }
    }
}

#[test]
fn two_fins_at_nd_6_are_the_two_fin_time_domain_run() {
    // The paper seal at ND 6, without swirl, with a swirl against and with
    // the wave, and with the through-flow exchange: the two-fin run
    // integrates in time (RK4, 32 points per wavelength), the wave solves in
    // the phase on 33. At 1600 steps per period the time-domain W is within
    // 1.5e-10 of the wave's (seen: 2e-11 to 1e-10); at its default 400 it
    // is 2.1e-9 off at every swirl, which its own estimate from twice the
    // steps gives as 2.4e-9 at U = 0 but 2.2e-10 at U = 100: the wave is the
    // better reference.
    let g2 = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
    let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    for (u, throughflow) in [(0.0, false), (-185.0, false), (100.0, false), (100.0, true)] {
        let two = Labyrinth::new(gas(), op, g2.clone()).unwrap().with_uniform_swirl(u).unwrap();
        let lab = Labyrinth::new_general(gas(), op, g2.clone()).unwrap().with_swirl(vec![u]).unwrap();
        let options = Options { exit_temperature: false, throughflow_momentum: throughflow };
        let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-5, None).unwrap();
        let fine = TransientSettings { steps_per_period: 1600, ..settings(options) };
        let a = simulate(&two, &mode, &fine).unwrap();
        let b = simulate_wave(&lab, &mode, &settings(options), None).unwrap();
        agree(
            b.work_per_cycle,
            a.work_per_cycle,
            1.5e-10,
            &format!("U {u} exchange {throughflow}: wave vs time domain"),
        );
        // The wave's own error estimate (half the points) is far below that.
        assert!(b.error_estimate < 1e-10 * b.work_per_cycle.abs(), "{:e}", b.error_estimate);
    }
}

#[test]
fn n_fins_at_nd_3_and_8_tend_to_the_linear_work_as_the_amplitude_squared() {
    // 1 − W_nl/W_lin falls a hundredfold per decade of amplitude (W is even
    // in Δθ), for 3, 5 and 8 fins at ND 3, 8 and −8, to within a few 1e-10.
    for n in [3, 5, 8] {
        let seal = chain(n);
        for nd in [3, 8, -8] {
            let at = |a: f64| ratio(&seal, &Mode::new(2450.0, nd, -2.0 * 7.9e-3, a, None).unwrap(), Options::default());
            let (e1, e2) = (1.0 - at(1e-4), 1.0 - at(1e-5));
            let order = (e1 / e2).ln() / 10f64.ln();
            assert!((1.9..2.1).contains(&order), "{n} fins ND {nd}: 1 - ratio {e1:e}, {e2:e}: order {order}");
            assert!((1.0 - at(1e-6)).abs() < 1e-8 + e2.abs() / 50.0, "{n} fins ND {nd}");
        }
    }
}

/// 1 − W_nl/W_lin at 1e-5 and 1e-6 of `mode`'s shape: the second is a
/// hundredth of the first (order 1.9 to 2.1 per decade) or below 1e-9.
fn falls_as_amplitude_squared(seal: &Labyrinth, mode: &Mode, options: Options, what: &str) {
    let (e1, e2) = (
        1.0 - ratio(seal, &mode.with_amplitude(1e-5).unwrap(), options),
        1.0 - ratio(seal, &mode.with_amplitude(1e-6).unwrap(), options),
    );
    let order = (e1 / e2).ln() / 10f64.ln();
    assert!(
        (1.9..2.1).contains(&order) || e2.abs() < 1e-9,
        "{what} {options:?}: 1 - ratio {e1:e}, {e2:e}: order {order}"
    );
}

#[test]
fn every_option_swirl_per_cavity_stepped_radii_and_general_shapes_meet_the_linear_model() {
    // Whatever the linear model takes, the nonlinear W tends to it as
    // O(Δθ²): both physics options, a different swirl in every cavity (each
    // its own Doppler shift, the jet carrying the upstream swirl
    // perturbation), ND of either sign, a stepped seal with its land inside
    // under an axial-plus-rotation motion, and a general shape with complex
    // (out-of-phase) gap changes.
    let five = chain(5).with_swirl(vec![-60.0, 40.0, 120.0, 200.0]).unwrap();
    let mode = Mode::new(2450.0, 4, -2.0 * 7.9e-3, 1e-6, None).unwrap();
    for options in [
        Options::default(),
        Options { exit_temperature: true, throughflow_momentum: false },
        Options { exit_temperature: false, throughflow_momentum: true },
        Options { exit_temperature: true, throughflow_momentum: true },
    ] {
        falls_as_amplitude_squared(&five, &mode, options, "swirl per cavity ND 4");
        falls_as_amplitude_squared(&five, &mode.with_nodal_diameter(-4), options, "swirl per cavity ND -4");
    }
    // The six-fin stepped seal of issue 42's reproduction at ND -3 and 5.
    let radii = vec![0.1046, 0.1069, 0.1091, 0.1118, 0.114, 0.1162];
    let g = MultiGeometry::stepped(
        radii,
        0.006,
        vec![0.0044; 5],
        vec![0.00012, 0.00011, 0.0001, 0.0001, 0.00011, 9e-5],
        Land::Inside,
        None,
    )
    .unwrap();
    let stepped = Labyrinth::new(gas(), OperatingPoint::new(2.9e5, 350.0, 1.1e5).unwrap(), g.clone()).unwrap();
    let motion = Motion { axial: 0.37, radial: 0.0, rotation: 1.0, centre: [-0.0031, 0.1133] };
    let shape = g.rigid_shape(&motion).unwrap();
    for nd in [-3, 5] {
        let m = Mode::general(2210.0, nd, shape.clone(), 1e-6, None).unwrap();
        for options in [Options::default(), Options { exit_temperature: true, throughflow_momentum: true }] {
            falls_as_amplitude_squared(&stepped, &m, options, &format!("stepped ND {nd}"));
        }
    }
    // A general shape, out of phase fin to fin.
    let four = chain(4);
    let gaps = vec![(1e-2, 0.0), (5e-3, 4e-3), (-3e-3, 6e-3), (-8e-3, -2e-3)];
    let areas = vec![(2e-5, 1e-5), (-1e-5, 3e-5), (-4e-5, 0.0)];
    let c = |v: &[(f64, f64)]| v.iter().map(|&(a, b)| seal_linear::c64::new(a, b)).collect::<Vec<_>>();
    let shape = GeneralShape::new(c(&gaps), c(&areas)).unwrap();
    let m = Mode::general(1800.0, 7, shape, 1e-6, None).unwrap();
    falls_as_amplitude_squared(&four, &m, Options::default(), "general shape ND 7");
}

#[test]
fn what_the_wave_cannot_take_is_refused() {
    let seal = chain(3);
    let s = TransientSettings::default();
    // A gap that closes within the amplitude: about r = −2L, fin 3 at +L
    // has the arm 3L.
    let mode = Mode::new(2450.0, 3, -2.0 * 7.9e-3, 1e-4 / (3.0 * 7.9e-3), None).unwrap();
    assert!(matches!(simulate_wave(&seal, &mode, &s, None), Err(TransientError::Rubbing { fin: 3, .. })));
    let tiny = Mode::new(2450.0, 3, 0.0, 1e-9, None).unwrap();
    assert_eq!(simulate_wave(&seal, &tiny, &s, None).unwrap_err().param().map(|p| p.name), Some("amplitude"));
    let bad = TransientSettings { points_per_wavelength: 5, ..s };
    let ok = Mode::new(2450.0, 3, 0.0, 1e-5, None).unwrap();
    assert_eq!(
        simulate_wave(&seal, &ok, &bad, None).unwrap_err().param().map(|p| p.name),
        Some("points_per_wavelength")
    );
}

#[test]
fn honeycomb_cells_in_the_wave_are_the_shooting_chains_and_meet_the_linear_model() {
    // docs/theory.md §15: cells over every cavity, isentropic and
    // isothermal. At ND 0 the wave's cell gas (ṁ_h = d(V_h ρ_h)/dt from the
    // spectral derivative) and the shooting chain's (ṁ_h = C dp/dt solved
    // with the cavity's energy) are two forms of the same exchange: W within
    // 3e-9 (seen: 1.3e-10 isentropic, the shooting run's own error; 1.8e-9
    // isothermal, whose cells empty at T̄ and fill at the cavity's T, a kink
    // in time that neither method resolves spectrally). At ND 3 the land
    // sweeps the wave at U_land = −150 m/s: 1 − W_nl/W_lin falls a
    // hundredfold per decade isentropic, tenfold isothermal (the kink's
    // O(Δθ), seen 2.3e-6 to 2.4e-7).
    for process in [seal_linear::CellProcess::Isentropic, seal_linear::CellProcess::Isothermal] {
        let cells = |u: Option<Vec<f64>>| {
            let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; 3], vec![1e-4; 4])
                .unwrap()
                .with_honeycomb(seal_linear::Honeycomb::new(vec![3e-3; 3], 0.88, process, u).unwrap())
                .unwrap();
            Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), g).unwrap()
        };
        let seal = cells(None);
        let mode = Mode::new(2450.0, 0, -2.0 * 7.9e-3, 1e-5, None).unwrap();
        let s = TransientSettings::default();
        let a = simulate_multi(&seal, &mode, &s).unwrap();
        let b = simulate_wave(&seal, &mode, &s, None).unwrap();
        let d = b.work_per_cycle / a.work_per_cycle - 1.0;
        assert!(d.abs() < 3e-9, "{process:?}: wave {} vs shooting {} ({d:e})", b.work_per_cycle, a.work_per_cycle);
        let lin = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
        assert!((b.work_per_cycle / lin - 1.0).abs() < 1e-5, "{process:?}: ratio {}", b.work_per_cycle / lin);
        let swept = cells(Some(vec![-150.0; 3]));
        let at = |amp: f64| ratio(&swept, &Mode::new(2450.0, 3, -2.0 * 7.9e-3, amp, None).unwrap(), Options::default());
        let (e1, e2) = (1.0 - at(1e-5), 1.0 - at(1e-6));
        assert!(e2.abs() < e1.abs() / 5.0 && e2.abs() < 1e-5, "{process:?} ND 3: {e1:e}, {e2:e}");
        // Without the land's speed ND != 0 is refused.
        let e = simulate_wave(&seal, &Mode::new(2450.0, 3, 0.0, 1e-5, None).unwrap(), &s, None).unwrap_err();
        assert_eq!(e.param().map(|p| p.name), Some("land_speed"));
    }
}
