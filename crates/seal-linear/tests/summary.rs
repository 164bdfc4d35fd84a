//! The summary solve (W, verdict and ζ without the per-cavity solution)
//! against the full O(N) solve: equal to rounding over the physical range,
//! certified there, and refused by its certificate at a frozen wave, where
//! the full solve pivots.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::*;

fn gas() -> Gas {
    Gas::new(1.4, 287.05).unwrap()
}

const ALL_OPTIONS: [Options; 4] = [
    Options { exit_temperature: false, throughflow_momentum: false },
    Options { exit_temperature: true, throughflow_momentum: false },
    Options { exit_temperature: false, throughflow_momentum: true },
    Options { exit_temperature: true, throughflow_momentum: true },
];

fn seal(n: usize, gaps: impl Fn(usize) -> f64) -> Labyrinth {
    let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], (0..n).map(gaps).collect()).unwrap();
    Labyrinth::new(gas(), OperatingPoint::new(1e5 * (1.0 + 0.5 * n as f64), 300.0, 1e5).unwrap(), g).unwrap()
}

/// The summary and the full solve of one mode agree: W to 1e-12 of its
/// work scale (the scale the verdict reads), the verdict, and ζ.
fn agree(s: &Labyrinth, mode: &Mode, b: Barotropy, o: Options) -> ModeSummary {
    let mut ws = MultiWorkspace::new();
    let full = s.evaluate_in(&mut ws, mode, b, o).unwrap();
    scalars_are_the_full_solves(s, &mut ws, mode, b, o, &full);
    let sum = s.summary_in(&mut ws, mode, b, o).unwrap();
    let tol = 1e-12 * full.work_scale;
    assert!(
        (sum.work_per_cycle - full.work_per_cycle).abs() <= tol,
        "N = {} ND {} {b:?} {o:?}: W {} vs {}",
        s.geometry().fins(),
        mode.nodal_diameter(),
        sum.work_per_cycle,
        full.work_per_cycle
    );
    // The scale is formed from F_v,k s_k L rather than δA_k: equal to rounding.
    assert!((sum.work_scale - full.work_scale).abs() <= 1e-14 * full.work_scale);
    assert_eq!(sum.verdict, full.verdict);
    match (sum.damping_ratio, full.damping_ratio) {
        (Some(a), Some(z)) => assert!((a - z).abs() <= 1e-12 * z.abs().max(1e-300) + 1e-300 || (a - z).abs() <= tol),
        (a, z) => assert_eq!(a, z),
    }
    assert!(sum.backward_error <= RESIDUAL_TOL);
    sum
}

/// The one-per-mode numbers without the lists are the full solve's, bit
/// for bit: the same solve, not one equal to rounding.
fn scalars_are_the_full_solves(
    s: &Labyrinth,
    ws: &mut MultiWorkspace,
    mode: &Mode,
    b: Barotropy,
    o: Options,
    full: &LabyrinthResult,
) {
    let lean = s.scalars_in(ws, mode, b, o).unwrap();
    assert_eq!(lean, full.scalars(), "N = {} ND {} {b:?} {o:?}", s.geometry().fins(), mode.nodal_diameter());
    assert_eq!(lean.work_per_cycle.to_bits(), full.work_per_cycle.to_bits());
    assert_eq!(lean.k().to_bits(), full.k().to_bits());
}

#[test]
fn the_summary_equals_the_full_solve_and_is_certified_over_the_physical_range() {
    let mut certified = 0;
    let mut total = 0;
    for n in [3usize, 4, 10, 50, 1000] {
        let straight = seal(n, |_| 1e-4);
        let unequal = seal(n, |j| 1e-4 * (1.0 + 0.3 * ((j * 7 % 5) as f64 - 2.0) / 2.0));
        for s in [&straight, &unequal] {
            for b in Barotropy::ALL {
                for o in ALL_OPTIONS {
                    for (nd, f, r) in
                        [(0, 2450.0, 3.95e-3), (1, 800.0, -0.02), (6, 2450.0, 3.95e-3), (-20, 5000.0, 0.1)]
                    {
                        let mode = Mode::new(f, nd, r, 1e-4, Some(0.05)).unwrap();
                        let sum = agree(s, &mode, b, o);
                        total += 1;
                        certified += usize::from(sum.certified);
                    }
                }
            }
        }
    }
    // Every physical case is certified: the fallback is for the frozen wave
    // and its neighbourhood, not for ordinary seals.
    assert_eq!(certified, total);
}

#[test]
fn general_shapes_swirl_and_stepped_seals_agree() {
    // A swirl per cavity and a general shape with complex entries.
    let s = seal(6, |j| 1e-4 * (1.0 + 0.1 * j as f64)).with_swirl(vec![40.0, -30.0, 80.0, 0.0, 120.0]).unwrap();
    let gap: Vec<c64> = (0..6).map(|j| c64::new(1e-5 * (j as f64 - 2.5), 3e-6 * j as f64)).collect();
    let area: Vec<c64> = (0..5).map(|k| c64::new(2e-7 * k as f64, -1e-7)).collect();
    let shape = GeneralShape::new(gap, area).unwrap();
    for nd in [-8, 0, 3, 12] {
        let mode = Mode::general(2450.0, nd, shape.clone(), 1e-3, Some(0.05)).unwrap();
        for o in ALL_OPTIONS {
            assert!(agree(&s, &mode, Barotropy::HigherOrder, o).certified);
        }
    }
    // A stepped seal's rigid rotation (docs/theory.md §14).
    let radii: Vec<f64> = (0..5).map(|j| 0.12 + 0.002 * j as f64).collect();
    let geo = MultiGeometry::stepped(radii, 7.9e-3, vec![5e-3; 4], vec![1e-4; 5], Land::Outside, None).unwrap();
    let stepped = Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), geo).unwrap();
    let shape = stepped.geometry().rigid_shape(&Motion::rotation_about(-0.0158, 0.10)).unwrap();
    for nd in [0, 4, 9] {
        let mode = Mode::general(2450.0, nd, shape.clone(), 1e-4, None).unwrap();
        assert!(agree(&stepped, &mode, Barotropy::HigherOrder, Options::default()).certified);
    }
}

#[test]
fn a_frozen_wave_falls_back_to_the_full_solve() {
    // Cavity 2 swirls with the wave, U = ωR/ND: its Doppler ratio is 0, and
    // without the through-flow exchange its V pivot vanishes.
    let (f, nd) = (2450.0, 6);
    let frozen = 2.0 * std::f64::consts::PI * f * 0.12 / f64::from(nd);
    let mode = Mode::new(f, nd, 3.95e-3, 1e-4, Some(0.05)).unwrap();
    for u in [frozen, frozen * (1.0 + 1e-10)] {
        let s = seal(4, |_| 1e-4).with_swirl(vec![0.0, u, 0.0]).unwrap();
        let mut ws = MultiWorkspace::new();
        let full = s.evaluate_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
        scalars_are_the_full_solves(&s, &mut ws, &mode, Barotropy::HigherOrder, Options::default(), &full);
        let sum = s.summary_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
        assert!(!sum.certified, "U = {u}: certified with a bound {}", sum.backward_error);
        // The fallback is the full solve itself: the same W and its residual.
        assert_eq!(sum.work_per_cycle, full.work_per_cycle);
        assert_eq!(sum.backward_error, full.residual);
        // With the exchange the V pivot is regular and the summary certified.
        let ex = Options { exit_temperature: false, throughflow_momentum: true };
        assert!(agree(&s, &mode, Barotropy::HigherOrder, ex).certified);
    }
}

#[test]
fn the_labyrinth_takes_the_summary_for_n_fins_and_the_solve_for_two() {
    let two = Labyrinth::new(
        gas(),
        OperatingPoint::new(2e5, 300.0, 1e5).unwrap(),
        MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4; 2]).unwrap(),
    )
    .unwrap();
    assert!(two.groups(&Mode::new(2450.0, 3, 3.95e-3, 1e-3, None).unwrap()).is_some());
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-4, Some(0.05)).unwrap();
    let mut ws = MultiWorkspace::new();
    let full = two.evaluate_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    // The closed form's groups come along with the one-per-mode numbers.
    scalars_are_the_full_solves(&two, &mut ws, &mode, Barotropy::HigherOrder, Options::default(), &full);
    assert!(two.scalars_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap().groups.is_some());
    let sum = two.summary_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_eq!(sum.work_per_cycle, full.work_per_cycle);
    assert!(!sum.certified && sum.backward_error <= 1e-15);
    let multi = seal(5, |_| 1e-4);
    let full = multi.evaluate_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let sum = multi.summary_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert!(sum.certified && (sum.work_per_cycle - full.work_per_cycle).abs() <= 1e-12 * full.work_scale);
}

/// A run of modes solved in turn ([`Labyrinth::scalars_each`]) gives each
/// mode's [`Labyrinth::scalars_in`] bit for bit, and the same errors,
/// whether a mode shares the frequency, the shape, both or neither with
/// the one before it, and after a mode that fails.
#[test]
fn a_run_of_modes_gives_each_modes_own_numbers() {
    let (b, o) = (Barotropy::HigherOrder, Options { exit_temperature: true, throughflow_momentum: true });
    let torsion = |f: f64, nd: i32, r: f64| Mode::new(f, nd, r, 1e-4, Some(0.05)).unwrap();
    // One frequency and centre over many NDs, then each input changed
    // alone, a centre of −0 after +0 (forced with the same bits only), and
    // back.
    let mut modes: Vec<Mode> = (-3..40).map(|nd| torsion(2450.0, nd, 3.95e-3)).collect();
    modes.extend([
        torsion(2450.0, 5, -0.02),
        torsion(800.0, 5, -0.02),
        torsion(800.0, 6, 3.95e-3),
        torsion(2450.0, 6, 0.0),
        torsion(2450.0, 7, -0.0),
        torsion(2450.0, 8, 0.0),
        torsion(2450.0, 9, 3.95e-3),
    ]);
    let swirling = seal(6, |j| 1e-4 * (1.0 + 0.1 * j as f64)).with_swirl(vec![40.0, -30.0, 80.0, 0.0, 120.0]).unwrap();
    let radii: Vec<f64> = (0..5).map(|j| 0.12 + 0.002 * j as f64).collect();
    let geo = MultiGeometry::stepped(radii, 7.9e-3, vec![5e-3; 4], vec![1e-4; 5], Land::Outside, None).unwrap();
    let stepped = Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), geo).unwrap();
    let shape = stepped.geometry().rigid_shape(&Motion::rotation_about(-0.0158, 0.10)).unwrap();
    let other = stepped.geometry().rigid_shape(&Motion::rotation_about(-0.0100, 0.10)).unwrap();
    let mut general: Vec<Mode> =
        (0..12).map(|nd| Mode::general(2450.0, nd, shape.clone(), 1e-4, None).unwrap()).collect();
    general.push(Mode::general(2450.0, 3, other, 1e-4, None).unwrap());
    general.push(Mode::general(2450.0, 4, shape.clone(), 1e-4, None).unwrap());
    // A torsion about a centre whose radius the stepped seal needs fails
    // in the middle of the run; the modes after it still solve.
    general.insert(5, torsion(2450.0, 2, 3.95e-3));
    // Cells whose land speed is not known solve at ND 0 only: a run that
    // starts with a failure, of the frequency and shape that follow.
    let cells = Honeycomb::new(vec![3e-3; 4], 0.88, CellProcess::Isentropic, None).unwrap();
    let celled = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; 4], vec![1e-4; 5]).unwrap().with_honeycomb(cells).unwrap();
    let celled = Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), celled).unwrap();
    let alternating: Vec<Mode> = [1, 0, 2, 0, 0, -1, 0].map(|nd| torsion(2450.0, nd, 3.95e-3)).to_vec();
    let cases: [(&Labyrinth, &[Mode], usize); 5] = [
        (&seal(11, |_| 1e-4), &modes, 0),
        (&swirling, &modes, 0),
        (&stepped, &general, 1),
        (&seal(2, |_| 1e-4), &modes, 0),
        (&celled, &alternating, 3),
    ];
    for (s, modes, failing) in cases {
        let mut ws = MultiWorkspace::new();
        let run: Vec<_> = s.scalars_each(&mut ws, modes, b, o).collect();
        assert_eq!(run.len(), modes.len());
        for (m, got) in modes.iter().zip(&run) {
            let alone = s.scalars_in(&mut MultiWorkspace::new(), m, b, o);
            let tag = format!("N = {} ND {} {:?}", s.fins(), m.nodal_diameter(), m.shape());
            match (got, &alone) {
                (Ok(g), Ok(a)) => {
                    assert_eq!(g, a, "{tag}");
                    assert_eq!(g.work_per_cycle.to_bits(), a.work_per_cycle.to_bits(), "{tag}");
                    assert_eq!(g.residual.to_bits(), a.residual.to_bits(), "{tag}");
                }
                (Err(g), Err(a)) => assert_eq!(g.to_string(), a.to_string(), "{tag}"),
                _ => panic!("{tag}: {got:?} alone {alone:?}"),
            }
        }
        // The stepped seal's torsion fails, and the cells' modes at ND ≠ 0.
        assert_eq!(run.iter().filter(|r| r.is_err()).count(), failing);
    }
}
