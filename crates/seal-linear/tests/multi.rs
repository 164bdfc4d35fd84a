//! N-fin labyrinths: N = 2 equals the two-fin model with every option;
//! properties of the N-fin system.

use approx::assert_relative_eq;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::*;

fn gas() -> Gas {
    Gas::new(1.4, 287.05).unwrap()
}

fn op() -> OperatingPoint {
    OperatingPoint::new(2e5, 300.0, 1e5).unwrap()
}

const ALL_OPTIONS: [Options; 4] = [
    Options { exit_temperature: false, throughflow_momentum: false },
    Options { exit_temperature: true, throughflow_momentum: false },
    Options { exit_temperature: false, throughflow_momentum: true },
    Options { exit_temperature: true, throughflow_momentum: true },
];

#[test]
fn two_fins_equal_the_two_fin_model_with_every_option() {
    let (h1, h2, s, l, radius) = (1.1e-4, 0.9e-4, 5e-3, 7.9e-3, 0.12);
    // The closed form (Labyrinth::new takes it for two fins at one radius).
    let two = Labyrinth::new(gas(), op(), MultiGeometry::new(radius, l, vec![s], vec![h1, h2]).unwrap()).unwrap();
    // The N-fin march and block solve at N = 2 (not the two-fin fast path).
    let multi =
        Labyrinth::new_general(gas(), op(), MultiGeometry::new(radius, l, vec![s], vec![h1, h2]).unwrap()).unwrap();
    assert_relative_eq!(multi.cavity_pressures()[0], two.cavity_pressures()[0], max_relative = 1e-13);
    assert_relative_eq!(multi.m_dot_per_length(), two.m_dot_per_length(), max_relative = 1e-13);
    for b in Barotropy::ALL {
        for opts in ALL_OPTIONS {
            for (r_over_l, nd, f) in [(0.5, 0, 2450.0), (-4.0, 3, 2450.0), (7.0, 8, 800.0), (0.1, 1, 50.0)] {
                let mode = Mode::new(f, nd, r_over_l * l, 1e-3, Some(0.02)).unwrap();
                let a = two.evaluate(&mode, b, opts).unwrap();
                let m = multi.evaluate(&mode, b, opts).unwrap();
                let p = m.response[0][0];
                assert!(
                    (p - a.response[0][0]).norm() <= 1e-13 * a.response[0][0].norm(),
                    "{b:?} {opts:?} {p} {}",
                    a.response[0][0]
                );
                assert_relative_eq!(m.work_per_cycle, a.work_per_cycle, max_relative = 1e-12);
                assert_eq!(m.stable, a.stable);
                assert_relative_eq!(m.omega[0], a.groups.unwrap().omega, max_relative = 1e-13);
            }
        }
    }
}

fn four_fin() -> Labyrinth {
    let g = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; 3], vec![1e-4; 4]).unwrap();
    Labyrinth::new(gas(), OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), g).unwrap()
}

#[test]
fn four_fin_steady_state_matches_model_md() {
    let s = four_fin();
    assert_relative_eq!(s.cavity_pressures()[0], 268910.1, max_relative = 4e-7);
    assert_relative_eq!(s.cavity_pressures()[1], 232915.5, max_relative = 4e-7);
    assert_relative_eq!(s.cavity_pressures()[2], 188071.5, max_relative = 4e-7);
}

#[test]
fn cavity_work_adds_up_and_zero_nd_has_no_velocity() {
    let s = four_fin();
    let mode = Mode::new(2000.0, 0, 0.02, 1e-3, None).unwrap();
    let r = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_eq!(r.cavity_work.len(), 3);
    assert_relative_eq!(r.cavity_work.iter().sum::<f64>(), r.work_per_cycle, max_relative = 1e-15);
    assert!(r.response.iter().all(|x| x[2].norm() == 0.0));
    // The block solve reports its certificate's bound on the backward
    // error; the same system by a dense LU has a measured residual at
    // rounding, and the two solutions agree.
    assert!(r.residual <= seal_linear::RESIDUAL_TOL, "{}", r.residual);
    let d = s.evaluate_dense(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert!(d.residual < 1e-15, "{}", d.residual);
    for (x, y) in r.response.iter().zip(&d.response) {
        for (a, b) in x.iter().zip(y) {
            assert!((a - b).norm() <= 1e-13 * b.norm().max(1e-300), "{a} {b}");
        }
    }
}

#[test]
fn isentropic_cavities_do_not_pass_temperature_downstream() {
    // Under the CV model each cavity's T̃ = (1 − 1/γ) P_k is set by its own
    // pressure; under HO the energy row couples each cavity to the one
    // upstream. Check the HO energy row holds in the solution.
    let s = four_fin();
    let mode = Mode::new(2000.0, 2, -0.01, 1e-3, None).unwrap();
    let r = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let i = c64::new(0.0, 1.0);
    for k in 1..3 {
        let o = r.omega[k];
        let lhs = (1.0 + i * o) * r.response[k][0] - (1.0 + i * 1.4 * o) * r.response[k][1];
        let rhs = r.response[k - 1][0] - r.response[k - 1][1];
        assert!((lhs - rhs).norm() <= 1e-12 * rhs.norm().max(lhs.norm()), "cavity {k}");
    }
    let cv = s.evaluate(&mode, Barotropy::Isentropic, Options::default()).unwrap();
    for x in &cv.response {
        assert!((x[0] - 1.4 * x[1]).norm() <= 1e-14 * x[0].norm());
    }
}

#[test]
fn geometry_is_validated() {
    let name = |e: LinearError| match e {
        LinearError::Param(p) => p.name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(MultiGeometry::new(0.1, 1e-2, vec![], vec![1e-4]).unwrap_err()), "gaps");
    assert_eq!(name(MultiGeometry::new(0.1, 1e-2, vec![5e-3], vec![1e-4, 1e-4, 1e-4]).unwrap_err()), "heights");
    assert_eq!(name(MultiGeometry::new(0.1, 1e-2, vec![5e-3, -1.0], vec![1e-4; 3]).unwrap_err()), "heights");
    assert_eq!(name(MultiGeometry::new(0.1, 1e-2, vec![5e-3; 2], vec![1e-4, 0.0, 1e-4]).unwrap_err()), "gaps");
}

#[test]
fn fin_positions_are_symmetric_about_the_midpoint() {
    let g = MultiGeometry::new(0.1, 1e-2, vec![5e-3; 4], vec![1e-4; 5]).unwrap();
    assert_relative_eq!(g.fin_position(1), -2e-2, max_relative = 1e-15);
    assert_relative_eq!(g.fin_position(5), 2e-2, max_relative = 1e-15);
    assert_relative_eq!(g.cavity_midpoint(1), -1.5e-2, max_relative = 1e-15);
    assert_relative_eq!(g.cavity_midpoint(4), 1.5e-2, max_relative = 1e-15);
}
