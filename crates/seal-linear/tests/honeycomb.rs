//! Honeycomb lands (docs/theory.md §15): the reference values of the theory
//! manual, the smooth limit bit for bit, the block solve against the dense
//! LU and the two-fin fast path against the block path, and the closed form
//! of seal-analytic with cells against the direct solve.

use approx::assert_relative_eq;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{
    Barotropy, CellProcess, Honeycomb, Labyrinth, Land, Mode, Motion, MultiGeometry, MultiWorkspace, Options,
};

/// The reference values are quoted to 9 significant figures.
const REF_RTOL: f64 = 1e-8;
/// Two exact paths to the same number agree to rounding.
const SAME_RTOL: f64 = 1e-12;

const L: f64 = 3.175e-3;
const GAPS: [f64; 4] = [0.20e-3, 0.18e-3, 0.16e-3, 0.19e-3];

fn gas() -> Gas {
    Gas::new(1.4, 287.05).unwrap()
}

fn op() -> OperatingPoint {
    OperatingPoint::new(3e5, 300.0, 1e5).unwrap()
}

/// The four-fin reference seal of §15 at R = 0.12 m with `cells` (depths,
/// process, land speed) or a smooth land.
fn straight(cells: Option<(Vec<f64>, CellProcess, f64)>) -> Labyrinth {
    let mut geo = MultiGeometry::new(0.12, L, vec![L; 3], GAPS.to_vec()).unwrap();
    if let Some((depths, process, u)) = cells {
        let n = depths.len();
        geo = geo.with_honeycomb(Honeycomb::new(depths, 0.88, process, Some(vec![u; n])).unwrap()).unwrap();
    }
    Labyrinth::new(gas(), op(), geo).unwrap()
}

fn work(s: &Labyrinth, nd: i32, mode_of: impl Fn(i32) -> Mode) -> f64 {
    let mode = mode_of(nd);
    let r = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let dense = s.evaluate_dense(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_relative_eq!(r.work_per_cycle, dense.work_per_cycle, max_relative = SAME_RTOL);
    let summary = s.summary_in(&mut MultiWorkspace::new(), &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_relative_eq!(r.work_per_cycle, summary.work_per_cycle, max_relative = SAME_RTOL);
    // Over cells too, the one-per-mode numbers are the full solve's, bit for bit.
    let lean = s.scalars_in(&mut MultiWorkspace::new(), &mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_eq!(lean, r.scalars());
    r.work_per_cycle
}

fn torsion(nd: i32) -> Mode {
    Mode::new(2450.0, nd, -3.0 * L, 1.0, None).unwrap()
}

#[test]
fn the_cell_volume_ratio_is_the_open_depth_over_the_cavity_height() {
    let s = straight(Some((vec![3e-3; 3], CellProcess::Isentropic, 0.0)));
    for c in 0..3 {
        assert_relative_eq!(s.geometry().cell_ratio(c), 0.8314961, max_relative = 1e-7);
    }
    for (p, want) in s.cavity_pressures().iter().zip([275190.109, 239913.708, 179395.701]) {
        assert_relative_eq!(*p, want, max_relative = 2e-9);
    }
}

#[test]
fn the_theory_manual_honeycomb_reference_values_hold() {
    let smooth = straight(None);
    let cells = |process, u| straight(Some((vec![3e-3; 3], process, u)));
    let isentropic = cells(CellProcess::Isentropic, 0.0);
    let isothermal = cells(CellProcess::Isothermal, 0.0);
    let moving = cells(CellProcess::Isentropic, -150.0);
    let some = straight(Some((vec![3e-3, 0.0, 3e-3], CellProcess::Isentropic, 0.0)));
    let cases: [(&Labyrinth, i32, f64); 13] = [
        (&smooth, 0, 119.644421),
        (&smooth, 4, 44.8485829),
        (&smooth, 8, -201.531984),
        (&isentropic, 0, 88.1639923),
        (&isentropic, 4, 110.217424),
        (&isentropic, 8, -528.087792),
        (&isothermal, 0, 77.8877721),
        (&isothermal, 4, 96.6573405),
        (&isothermal, 8, -621.238733),
        (&moving, 0, 88.1639923),
        (&moving, 4, 99.1148800),
        (&moving, 8, -332.900612),
        (&some, 4, 104.566092),
    ];
    for (s, nd, want) in cases {
        assert_relative_eq!(work(s, nd, torsion), want, max_relative = REF_RTOL);
    }
}

#[test]
fn the_stepped_reference_with_cells_holds() {
    // §15 on the stepped seal of §14: cells 2.5 mm deep, φ_open = 0.9 (φ_k = 0.45).
    let radii = vec![0.120, 0.122, 0.124, 0.126];
    let geo = MultiGeometry::stepped(radii, 7.9e-3, vec![5e-3; 3], vec![1e-4; 4], Land::Outside, None).unwrap();
    let with = geo
        .clone()
        .with_honeycomb(Honeycomb::new(vec![2.5e-3; 3], 0.9, CellProcess::Isentropic, Some(vec![0.0; 3])).unwrap())
        .unwrap();
    assert_relative_eq!(with.cell_ratio(1), 0.45, max_relative = 1e-15);
    let (smooth, cells) = (Labyrinth::new(gas(), op(), geo).unwrap(), Labyrinth::new(gas(), op(), with).unwrap());
    let rot = Motion::rotation_about(-2.0 * 7.9e-3, 0.10);
    let mode = |s: &Labyrinth| {
        let shape = s.geometry().rigid_shape(&rot).unwrap();
        move |nd| Mode::general(2450.0, nd, shape.clone(), 1.0, None).unwrap()
    };
    for (nd, want_smooth, want_cells) in [(0, 776.30181, 552.933980), (4, 1466.37281, 839.791142)] {
        assert_relative_eq!(work(&smooth, nd, mode(&smooth)), want_smooth, max_relative = REF_RTOL);
        assert_relative_eq!(work(&cells, nd, mode(&cells)), want_cells, max_relative = REF_RTOL);
    }
}

#[test]
fn cells_of_depth_zero_are_a_smooth_land_bit_for_bit() {
    let smooth = straight(None);
    let zero = straight(Some((vec![0.0; 3], CellProcess::Isentropic, -150.0)));
    assert!(zero.geometry().honeycomb().is_none());
    for nd in [0, 4, -8] {
        let a = smooth.evaluate(&torsion(nd), Barotropy::HigherOrder, Options::default()).unwrap();
        let b = zero.evaluate(&torsion(nd), Barotropy::HigherOrder, Options::default()).unwrap();
        assert_eq!(a, b);
    }
}

#[test]
fn the_two_fin_fast_path_with_cells_is_the_block_solve() {
    // Two fins at one radius take the 3×3 closed-form path; new_general the
    // block path: with cells on a moving land, every barotropy and option.
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1.2e-4, 0.9e-4])
        .unwrap()
        .with_honeycomb(Honeycomb::new(vec![4e-3], 0.85, CellProcess::Isothermal, Some(vec![-120.0])).unwrap())
        .unwrap();
    let fast = Labyrinth::new(gas(), op(), geo.clone()).unwrap().with_uniform_swirl(35.0).unwrap();
    let block = Labyrinth::new_general(gas(), op(), geo).unwrap().with_uniform_swirl(35.0).unwrap();
    let m = Mode::new(2450.0, 3, 3.95e-3, 1e-4, None).unwrap();
    assert!(fast.groups(&m).is_some() && block.groups(&m).is_none());
    let all = [
        Options::default(),
        Options { exit_temperature: true, throughflow_momentum: false },
        Options { exit_temperature: true, throughflow_momentum: true },
    ];
    for b in Barotropy::ALL {
        for o in all {
            for nd in [0, 3, -6, 12] {
                let m = Mode::new(1800.0, nd, -0.004, 1.0, None).unwrap();
                let (x, y) = (fast.evaluate(&m, b, o).unwrap(), block.evaluate(&m, b, o).unwrap());
                assert_relative_eq!(x.work_per_cycle, y.work_per_cycle, max_relative = 1e-11);
            }
        }
    }
}

#[test]
fn the_closed_form_with_cells_is_the_direct_solve() {
    // seal_analytic::p_hat_with_cells: the cells enter every model's closed
    // form as d → d + c (docs/theory.md §15), against the 3×3 solve.
    use seal_linear::{SystemParams, solve_faer};
    for (model, baro) in [
        (seal_analytic::Model::HigherOrder, Barotropy::HigherOrder),
        (seal_analytic::Model::Isentropic, Barotropy::Isentropic),
        (seal_analytic::Model::Isothermal, Barotropy::Isothermal),
    ] {
        for (omega, sigma, eh, h, c) in
            [(0.3, 0.0, -0.75, 2.5, 0.83), (4.0, 0.7, 1.2, 1.6, 1.9), (30.0, -1.4, 0.2, 3.0, 0.05)]
        {
            let sp = SystemParams::from_hat(omega, sigma, eh, h, 1.4, baro, Options::default())
                .unwrap()
                .with_cells(c)
                .unwrap();
            let p = solve_faer(&sp).unwrap().p_hat(&sp).unwrap();
            let (pc, ps) = seal_analytic::p_hat_with_cells(model, omega, sigma, eh, h, 1.4, c);
            assert_relative_eq!(p.im, pc, max_relative = 1e-12);
            assert_relative_eq!(p.re, ps, max_relative = 1e-12);
        }
    }
}

#[test]
fn an_unknown_land_speed_serves_nd_0_and_is_refused_elsewhere() {
    for fins in [2usize, 4] {
        let geo = MultiGeometry::new(0.12, L, vec![L; fins - 1], GAPS[..fins].to_vec())
            .unwrap()
            .with_honeycomb(Honeycomb::new(vec![3e-3; fins - 1], 0.88, CellProcess::Isentropic, None).unwrap())
            .unwrap();
        let known = MultiGeometry::new(0.12, L, vec![L; fins - 1], GAPS[..fins].to_vec())
            .unwrap()
            .with_honeycomb(
                Honeycomb::new(vec![3e-3; fins - 1], 0.88, CellProcess::Isentropic, Some(vec![0.0; fins - 1])).unwrap(),
            )
            .unwrap();
        let (s, k) = (Labyrinth::new(gas(), op(), geo).unwrap(), Labyrinth::new(gas(), op(), known).unwrap());
        let w = |s: &Labyrinth, nd| s.evaluate(&torsion(nd), Barotropy::HigherOrder, Options::default());
        assert_eq!(w(&s, 0).unwrap().work_per_cycle, w(&k, 0).unwrap().work_per_cycle);
        let e = w(&s, 4).unwrap_err();
        assert_eq!(e.param().map(|p| p.name), Some("land_speed"), "{e}");
        let e = s.summary_in(&mut MultiWorkspace::new(), &torsion(-2), Barotropy::HigherOrder, Options::default());
        assert!(e.is_err());
        let e = s.scalars_in(&mut MultiWorkspace::new(), &torsion(-2), Barotropy::HigherOrder, Options::default());
        assert_eq!(e.unwrap_err().param().map(|p| p.name), Some("land_speed"));
    }
}

#[test]
fn bad_cells_are_refused_naming_the_field() {
    let geo = || MultiGeometry::new(0.12, L, vec![L; 3], GAPS.to_vec()).unwrap();
    let h = |d: Vec<f64>, phi| Honeycomb::new(d, phi, CellProcess::Isentropic, None);
    let name = |e: seal_linear::LinearError| e.param().map(|p| p.name);
    assert_eq!(name(h(vec![f64::NAN; 3], 0.9).unwrap_err()), Some("cell_depth"));
    assert_eq!(name(h(vec![1e-3; 3], 0.0).unwrap_err()), Some("open_fraction"));
    assert_eq!(name(h(vec![1e-3; 3], f64::INFINITY).unwrap_err()), Some("open_fraction"));
    // Two depths for three cavities; a cell volume of 101 times the cavity's.
    assert_eq!(name(geo().with_honeycomb(h(vec![1e-3; 2], 0.9).unwrap()).unwrap_err()), Some("cell_depth"));
    assert_eq!(name(geo().with_honeycomb(h(vec![0.0, 101.0 * L, 0.0], 1.0).unwrap()).unwrap_err()), Some("cell_depth"));
    assert!(geo().with_honeycomb(h(vec![0.0, 100.0 * L, 0.0], 1.0).unwrap()).is_ok());
    assert_eq!(name(Honeycomb::open_fraction_of(1e-3, 1e-3).unwrap_err()), Some("foil_thickness"));
    assert_eq!(name(Honeycomb::open_fraction_of(-1e-3, 0.0).unwrap_err()), Some("cell_size"));
}

#[test]
fn the_independent_generator_agrees_with_cells_on_stepped_seals() {
    // crates/seal-flow/tests/reference/generate.py `stepped_work(cells=…)`:
    // a dense solve written from the theory manual alone. A land inside
    // with falling radii, a mixed motion, swirl per cavity and cells of
    // three depths (one cavity smooth) on a land moving at −90…−100 m/s;
    // and fin 2 facing a riser with cells 3 and 6 mm deep at ND 5.
    let l = 7.9e-3;
    let land = Some(vec![-90.0, -95.0, -100.0]);
    let inside = MultiGeometry::stepped(
        vec![0.126, 0.124, 0.122, 0.120],
        l,
        vec![5e-3, 4e-3, 6e-3],
        vec![1e-4, 0.8e-4, 1.2e-4, 0.9e-4],
        Land::Inside,
        None,
    )
    .unwrap();
    let motion = Motion { axial: 0.5, radial: 0.3, rotation: 1.0, centre: [l, 0.13] };
    for (process, want) in
        [(CellProcess::Isentropic, -439695.7354388505), (CellProcess::Isothermal, -449728.85584890353)]
    {
        let cells = Honeycomb::new(vec![2e-3, 0.0, 4.5e-3], 0.85, process, land.clone()).unwrap();
        let s = Labyrinth::new(gas(), op(), inside.clone().with_honeycomb(cells).unwrap())
            .unwrap()
            .with_swirl(vec![20.0, 35.0, 50.0])
            .unwrap();
        let shape = s.geometry().rigid_shape(&motion).unwrap();
        assert_relative_eq!(
            work(&s, 3, |nd| Mode::general(1800.0, nd, shape.clone(), 1.0, None).unwrap()),
            want,
            max_relative = 1e-11
        );
    }
    let riser = MultiGeometry::stepped(
        vec![0.2, 0.21, 0.215],
        l,
        vec![4e-3, 6e-3],
        vec![1e-4, 1.5e-4, 0.8e-4],
        Land::Outside,
        Some(vec![[0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),
    )
    .unwrap()
    .with_honeycomb(Honeycomb::new(vec![3e-3, 6e-3], 0.9, CellProcess::Isentropic, Some(vec![0.0; 2])).unwrap())
    .unwrap();
    let s = Labyrinth::new(gas(), OperatingPoint::new(4e5, 300.0, 1e5).unwrap(), riser).unwrap();
    let motion = Motion { axial: 0.2, radial: 0.0, rotation: 1.0, centre: [-l, 0.18] };
    let shape = s.geometry().rigid_shape(&motion).unwrap();
    let w = work(&s, 5, |nd| Mode::general(900.0, nd, shape.clone(), 1.0, None).unwrap());
    assert_relative_eq!(w, -117331.80047600699, max_relative = 1e-11);
}

#[test]
fn the_critical_swirl_over_cells_is_the_same_by_both_paths_and_moves_with_the_cells() {
    // The critical swirl scans the same solve: the two-fin fast path and
    // the block path agree over cells on a moving land, and the cells move
    // the swirl at which W changes sign.
    let geo = |cells: bool| {
        let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
        if cells {
            g.with_honeycomb(Honeycomb::new(vec![3e-3], 0.88, CellProcess::Isentropic, Some(vec![-100.0])).unwrap())
                .unwrap()
        } else {
            g
        }
    };
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-3, None).unwrap();
    let fast = Labyrinth::new(gas(), op(), geo(true)).unwrap();
    let block = Labyrinth::new_general(gas(), op(), geo(true)).unwrap();
    let smooth = Labyrinth::new(gas(), op(), geo(false)).unwrap();
    let (a, b) = (
        fast.critical_swirl(&mode, Barotropy::HigherOrder, Options::default()).unwrap(),
        block.critical_swirl(&mode, Barotropy::HigherOrder, Options::default()).unwrap(),
    );
    let c = smooth.critical_swirl(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert!(!a.is_empty() && a.len() == b.len(), "{a:?} {b:?}");
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-6 * x.abs().max(1.0), "{a:?} vs {b:?}");
    }
    // Every root moves but the frozen wave's, U = ωR/ND, where the momentum
    // row without the exchange forces P = 0 whatever the cells store.
    let frozen = 2.0 * std::f64::consts::PI * 2450.0 * 0.12 / 6.0;
    assert!(a.iter().any(|x| (x - frozen).abs() < 1e-6) && c.iter().any(|x| (x - frozen).abs() < 1e-6));
    assert!((a[0] - c[0]).abs() > 50.0, "{a:?} vs smooth {c:?}");
    // W changes sign there.
    for u in &a {
        let w = |du: f64| {
            fast.clone()
                .with_uniform_swirl(u + du)
                .unwrap()
                .evaluate(&mode, Barotropy::HigherOrder, Options::default())
                .unwrap()
                .work_per_cycle
        };
        assert!(w(-0.5) * w(0.5) < 0.0, "{u}");
    }
}
