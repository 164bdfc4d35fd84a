//! Stepped labyrinths and rigid-body kinematics (docs/theory.md §14): the
//! reference values of the theory manual, the straight limit, the chord rule
//! against the rigid torsion of §10, and the paper's claim that pure axial
//! motion of a stepped seal is stable without swirl.

use approx::assert_relative_eq;
use seal_flow::{Gas, OperatingPoint};
use seal_linear::{Barotropy, Labyrinth, Land, Mode, Motion, MultiGeometry, MultiWorkspace, Options, Verdict, c64};

/// The reference values are quoted to 9 significant figures; the issue asks
/// for 1e-8 relative.
const REF_RTOL: f64 = 1e-8;
/// Two exact paths to the same number agree to rounding.
const SAME_RTOL: f64 = 1e-12;

const L: f64 = 7.9e-3;
const STEPPED: [f64; 4] = [0.120, 0.122, 0.124, 0.126];

fn seal(radii: &[f64], land: Land, normals: Option<Vec<[f64; 2]>>) -> Labyrinth {
    let n = radii.len();
    let geo = MultiGeometry::stepped(radii.to_vec(), L, vec![5e-3; n - 1], vec![1e-4; n], land, normals).unwrap();
    let gas = Gas::new(1.4, 287.05).unwrap();
    Labyrinth::new(gas, OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), geo).unwrap()
}

fn work(s: &Labyrinth, f: f64, nd: i32, motion: Motion, swirl: f64) -> f64 {
    let shape = s.geometry().rigid_shape(&motion).unwrap();
    let mode = Mode::general(f, nd, shape, 1.0, None).unwrap();
    let s = s.clone().with_swirl(vec![swirl; s.geometry().cavities()]).unwrap();
    let r = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let dense = s.evaluate_dense(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_relative_eq!(r.work_per_cycle, dense.work_per_cycle, max_relative = SAME_RTOL);
    r.work_per_cycle
}

fn axial() -> Motion {
    Motion { axial: 1.0, radial: 0.0, rotation: 0.0, centre: [0.0, 0.0] }
}

#[test]
fn the_theory_manual_stepped_reference_values_hold() {
    // docs/theory.md §14: four fins at 0.120-0.126 m, lands outside, HO, 2450 Hz.
    let s = seal(&STEPPED, Land::Outside, None);
    for (p, want) in s.cavity_pressures().iter().zip([266882.44, 229523.56, 184192.05]) {
        assert_relative_eq!(*p, want, max_relative = 3e-8);
    }
    let low = Motion::rotation_about(-2.0 * L, 0.10);
    let high = Motion::rotation_about(-2.0 * L, 0.14);
    let cases = [
        (2450.0, 0, low, 0.0, 776.30181),
        (2450.0, 4, low, 0.0, 1466.37281),
        (2450.0, 4, low, 60.0, 2219.33794),
        (2450.0, 0, high, 0.0, 424.926469),
        (2450.0, 4, high, 0.0, 841.793544),
        (2450.0, 0, axial(), 0.0, -14079.3394),
        (2450.0, 4, axial(), 0.0, -64529.7537),
        (300.0, 8, axial(), 150.0, 535.160967),
    ];
    for (f, nd, m, u, want) in cases {
        let got = work(&s, f, nd, m, u);
        assert_relative_eq!(got, want, max_relative = REF_RTOL);
    }
}

#[test]
fn a_straight_seal_does_not_see_the_centres_radius() {
    // docs/theory.md §14: +564.246094 (ND 0) and +1160.80553 (ND 4) for any r_c.
    let s = seal(&[0.12; 4], Land::Outside, None);
    for r_c in [0.0, 0.10, 0.14, -3.0, 7.5] {
        let m = Motion::rotation_about(-2.0 * L, r_c);
        assert_relative_eq!(work(&s, 2450.0, 0, m, 0.0), 564.246094, max_relative = REF_RTOL);
        assert_relative_eq!(work(&s, 2450.0, 4, m, 0.0), 1160.80553, max_relative = REF_RTOL);
    }
}

#[test]
fn the_chord_rule_gives_the_rigid_torsion_of_a_straight_seal() {
    // δH_j = z_c − ξ_j and δA_k = L (z_c − ξ̄_k) (§10), exactly, for every r_c;
    // and the torsion mode evaluates to the same W.
    let s = seal(&[0.12; 5], Land::Outside, None);
    let g = s.geometry();
    for (zc, rc) in [(-2.0 * L, 0.1), (3e-3, 0.0), (0.0, 1.0)] {
        let shape = g.rigid_shape(&Motion::rotation_about(zc, rc)).unwrap();
        for j in 1..=g.fins() {
            assert_relative_eq!(shape.gap_change()[j - 1].re, zc - g.fin_position(j), max_relative = 1e-15);
        }
        for k in 1..g.cavities() + 1 {
            assert_relative_eq!(shape.area_change()[k - 1].re, L * (zc - g.cavity_midpoint(k)), max_relative = 1e-13);
        }
        for nd in [0, 3, -7] {
            let torsion = Mode::new(2450.0, nd, zc, 1.0, None).unwrap();
            let general = Mode::general(2450.0, nd, shape.clone(), 1.0, None).unwrap();
            let (a, b) = (
                s.evaluate(&torsion, Barotropy::HigherOrder, Options::default()).unwrap(),
                s.evaluate(&general, Barotropy::HigherOrder, Options::default()).unwrap(),
            );
            assert_relative_eq!(a.work_per_cycle, b.work_per_cycle, max_relative = 1e-12);
        }
    }
}

#[test]
fn the_radial_position_of_the_centre_moves_a_stepped_seals_work_by_about_two() {
    // docs/theory.md §14: r_c from 0.14 to 0.10 m multiplies W by 1.83 at ND 0.
    let s = seal(&STEPPED, Land::Outside, None);
    let ratio = work(&s, 2450.0, 0, Motion::rotation_about(-2.0 * L, 0.10), 0.0)
        / work(&s, 2450.0, 0, Motion::rotation_about(-2.0 * L, 0.14), 0.0);
    assert!((ratio - 1.83).abs() < 0.005, "ratio {ratio}");
}

#[test]
fn pure_axial_motion_of_a_stepped_seal_is_stable_without_swirl() {
    // Corral, Vega & Greco (2020): a pure axial mode of a stepped seal is
    // always stable. Over supply pressures, frequencies, NDs, both step
    // directions and both land sides.
    let mut n = 0;
    for radii in [STEPPED.to_vec(), vec![0.126, 0.124, 0.122, 0.120], vec![0.3, 0.302, 0.301, 0.305, 0.31]] {
        for land in [Land::Outside, Land::Inside] {
            for p0 in [1.5e5, 3e5, 6e5] {
                let nf = radii.len();
                let geo =
                    MultiGeometry::stepped(radii.clone(), L, vec![5e-3; nf - 1], vec![1e-4; nf], land, None).unwrap();
                let s =
                    Labyrinth::new(Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(p0, 300.0, 1e5).unwrap(), geo)
                        .unwrap();
                for f in [50.0, 400.0, 2450.0, 8000.0] {
                    for nd in [-4, 0, 1, 4, 9, 16] {
                        let mode =
                            Mode::general(f, nd, s.geometry().rigid_shape(&axial()).unwrap(), 1.0, None).unwrap();
                        let r = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
                        assert_eq!(r.verdict, Verdict::Stable, "{radii:?} {land:?} p0 {p0} f {f} nd {nd}: {r:?}");
                        n += 1;
                    }
                }
            }
        }
    }
    assert_eq!(n, 3 * 2 * 3 * 4 * 6);
}

#[test]
fn a_swirl_overtaking_the_wave_makes_axial_motion_unstable() {
    // 300 Hz, ND 8: the wave travels at ωR̄/ND ≈ 29 m/s; 150 m/s overtakes it.
    let s = seal(&STEPPED, Land::Outside, None);
    assert!(work(&s, 300.0, 8, axial(), 0.0) < 0.0);
    assert!(work(&s, 300.0, 8, axial(), 150.0) > 0.0);
}

#[test]
fn a_land_inside_mirrors_a_land_outside() {
    // Fins on the outer part facing an inner land: in r measured toward the
    // land the seal is the mirror image, so a radial motion outward (away
    // from an inner land) is the mirror of a motion inward from an outer one.
    let out = seal(&STEPPED, Land::Outside, None);
    let inside = seal(&STEPPED, Land::Inside, None);
    let m = |radial: f64| Motion { axial: 0.0, radial, rotation: 0.0, centre: [0.0, 0.0] };
    let a = out.geometry().rigid_shape(&m(-1e-3)).unwrap();
    let b = inside.geometry().rigid_shape(&m(1e-3)).unwrap();
    assert_eq!(a, b);
    // Opening every gap by 1 mm: δH_j = +1e-3.
    assert!(b.gap_change().iter().all(|z| (z.re - 1e-3).abs() < 1e-18 && z.im == 0.0));
}

#[test]
fn a_fin_facing_a_riser_sees_the_axial_motion() {
    // n_j = (+1, 0): fin 2's land is a riser downstream of its tip; an axial
    // motion toward it closes that gap by u_z and leaves the others.
    let normals = vec![[0.0, 1.0], [2.0, 0.0], [0.0, 1.0], [0.0, 1.0]];
    let s = seal(&STEPPED, Land::Outside, Some(normals));
    let shape = s.geometry().rigid_shape(&Motion { axial: 1e-3, ..axial() }).unwrap();
    let gaps: Vec<f64> = shape.gap_change().iter().map(|z| z.re).collect();
    assert_eq!(gaps, [0.0, -1e-3, 0.0, 0.0]);
    // δA_k = Δr_k u_z: the chord rule for a translation along z.
    for (k, a) in shape.area_change().iter().enumerate() {
        assert_relative_eq!(a.re, (STEPPED[k + 1] - STEPPED[k]) * 1e-3, max_relative = 1e-12);
    }
}

#[test]
fn equal_radii_through_the_stepped_constructor_are_the_straight_seal() {
    let a = seal(&[0.12; 4], Land::Outside, None);
    let geo = MultiGeometry::new(0.12, L, vec![5e-3; 3], vec![1e-4; 4]).unwrap();
    let b = Labyrinth::new(Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), geo).unwrap();
    assert_eq!(a, b);
    let shape = seal_linear::GeneralShape::new(
        vec![c64::new(1e-3, 0.0), c64::new(8e-4, 1e-4), c64::new(6e-4, 2e-4), c64::new(4e-4, 0.0)],
        vec![c64::new(4e-6, 0.0), c64::new(3e-6, 1e-6), c64::new(2e-6, -1e-6)],
    )
    .unwrap();
    let mode = Mode::general(1200.0, 4, shape, 1.0, None).unwrap();
    let wa = a.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
    let wb = b.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
    assert_eq!(wa, wb);
}

#[test]
fn a_stepped_seal_refuses_a_torsion_without_the_centres_radius() {
    let torsion = Mode::new(2450.0, 0, 0.0, 1.0, None).unwrap();
    let s = seal(&STEPPED, Land::Outside, None);
    let e = s.evaluate(&torsion, Barotropy::HigherOrder, Options::default());
    assert!(e.unwrap_err().to_string().contains("torsion_centre"));
    // Equal radii with a fin facing a riser: δH of that fin depends on r_c,
    // so §10's torsion does not hold either. Radial normals (either length,
    // land inside or outside) keep it.
    let riser = seal(&[0.12; 4], Land::Outside, Some(vec![[0.0, 1.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]]));
    assert!(riser.geometry().rotation_needs_centre_radius());
    let e = riser.evaluate(&torsion, Barotropy::HigherOrder, Options::default());
    assert!(e.unwrap_err().to_string().contains("torsion_centre"));
    // Two such fins do not take the paper's closed form, which has no normals.
    let two = seal(&[0.12; 2], Land::Outside, Some(vec![[0.0, 1.0], [1.0, 0.0]]));
    assert!(two.groups(&torsion).is_none());
    assert!(two.evaluate(&torsion, Barotropy::HigherOrder, Options::default()).is_err());
    assert!(seal(&[0.12; 2], Land::Outside, Some(vec![[0.0, 1.0]; 2])).groups(&torsion).is_some());
    for (land, n_r) in [(Land::Outside, 2.0), (Land::Inside, -1.0)] {
        let radial = seal(&[0.12; 4], land, Some(vec![[0.0, n_r]; 4]));
        assert!(!radial.geometry().rotation_needs_centre_radius(), "{land:?}");
        assert!(radial.evaluate(&torsion, Barotropy::HigherOrder, Options::default()).is_ok());
    }
    assert!(!seal(&[0.12; 4], Land::Outside, None).geometry().rotation_needs_centre_radius());
    assert!(seal(&STEPPED, Land::Outside, None).geometry().rotation_needs_centre_radius());
}

#[test]
fn bad_stepped_inputs_are_named() {
    let bad = |r: Vec<f64>, n: Option<Vec<[f64; 2]>>| {
        MultiGeometry::stepped(r, L, vec![5e-3; 2], vec![1e-4; 3], Land::Outside, n).unwrap_err().to_string()
    };
    assert!(bad(vec![0.1, 0.1], None).contains("tip_radii"));
    assert!(bad(vec![0.1, -0.1, 0.1], None).contains("tip_radii"));
    assert!(bad(vec![0.1; 3], Some(vec![[0.0, 1.0]; 2])).contains("land_normals"));
    assert!(bad(vec![0.1; 3], Some(vec![[0.0, 0.0]; 3])).contains("land_normals"));
    let s = seal(&[0.12; 3], Land::Outside, None);
    // A pure axial motion of a straight seal changes nothing.
    assert!(s.geometry().rigid_shape(&axial()).unwrap_err().to_string().contains("motion"));
}

#[test]
fn stepped_seals_match_the_independent_dense_solve() {
    // crates/seal-flow/tests/reference/generate.py `stepped_work`: the
    // totals, the chord rule and the rows of docs/theory.md §14 written
    // again in plain Python with a dense elimination (land inside, a fin
    // facing a riser, unequal gaps and heights, a swirl per cavity, two
    // stepped fins). W per unit amplitude squared, J.
    let gas = Gas::new(1.4, 287.05).unwrap();
    // (P0, tip radii, heights, gaps, f, motion, swirl, land, normals, [(ND, W)]).
    #[allow(clippy::type_complexity)]
    let cases: [(
        f64,
        Vec<f64>,
        Vec<f64>,
        Vec<f64>,
        f64,
        Motion,
        Vec<f64>,
        Land,
        Option<Vec<[f64; 2]>>,
        Vec<(i32, f64)>,
    ); 3] = [
        (
            3e5,
            vec![0.126, 0.124, 0.122, 0.120],
            vec![5e-3, 4e-3, 6e-3],
            vec![1e-4, 0.8e-4, 1.2e-4, 0.9e-4],
            1800.0,
            Motion { axial: 0.5, radial: 0.3, rotation: 1.0, centre: [L, 0.13] },
            vec![20.0, 35.0, 50.0],
            Land::Inside,
            None,
            vec![(3, -552247.9017096271)],
        ),
        (
            4e5,
            vec![0.2, 0.21, 0.215],
            vec![4e-3, 6e-3],
            vec![1e-4, 1.5e-4, 0.8e-4],
            900.0,
            Motion { axial: 0.2, radial: 0.0, rotation: 1.0, centre: [-L, 0.18] },
            vec![0.0, 0.0],
            Land::Outside,
            Some(vec![[0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),
            vec![(0, -122230.33137651719), (5, 23472.809420228303)],
        ),
        (
            2e5,
            vec![0.15, 0.155],
            vec![5e-3],
            vec![1e-4, 1e-4],
            2450.0,
            Motion::rotation_about(L / 2.0, 0.12),
            vec![0.0],
            Land::Outside,
            None,
            vec![(2, 198.6475260449118)],
        ),
    ];
    for (p0, radii, heights, gaps, f, motion, swirl, land, normals, nd_w) in cases {
        let geo = MultiGeometry::stepped(radii, L, heights, gaps, land, normals).unwrap();
        let s =
            Labyrinth::new(gas, OperatingPoint::new(p0, 300.0, 1e5).unwrap(), geo).unwrap().with_swirl(swirl).unwrap();
        for (nd, want) in nd_w {
            let mode = Mode::general(f, nd, s.geometry().rigid_shape(&motion).unwrap(), 1.0, None).unwrap();
            let own = s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
            assert_relative_eq!(own, want, max_relative = 1e-11);
            let dense = s.evaluate_dense(&mode, Barotropy::HigherOrder, Options::default()).unwrap().work_per_cycle;
            assert_relative_eq!(dense, want, max_relative = 1e-11);
        }
    }
}

#[test]
fn the_through_flow_exchange_of_a_stepped_seal_carries_angular_momentum() {
    // generate.py `stepped_work` with the exchange (docs/theory.md §7, §14):
    // the jet from cavity k − 1 brings its swirl perturbation scaled by
    // R̄_{k−1}/R̄_k. Without that factor the same generator gives the
    // `without` values: 0.07–0.3 % away, far outside SAME_RTOL.
    let exchange = Options { throughflow_momentum: true, ..Options::default() };
    let gas = Gas::new(1.4, 287.05).unwrap();
    let inside = MultiGeometry::stepped(
        vec![0.126, 0.124, 0.122, 0.120],
        L,
        vec![5e-3, 4e-3, 6e-3],
        vec![1e-4, 0.8e-4, 1.2e-4, 0.9e-4],
        Land::Inside,
        None,
    )
    .unwrap();
    let inside = Labyrinth::new(gas, OperatingPoint::new(3e5, 300.0, 1e5).unwrap(), inside).unwrap();
    let reference = seal(&STEPPED, Land::Outside, None);
    let mixed = Motion { axial: 0.5, radial: 0.3, rotation: 1.0, centre: [L, 0.13] };
    let rotation = Motion::rotation_about(-2.0 * L, 0.10);
    for (s, f, nd, motion, swirl, want, without) in [
        (&inside, 1800.0, 3, mixed, [20.0, 35.0, 50.0], -615376.271192599, -616526.1711999406),
        (&reference, 2450.0, 4, rotation, [40.0, 60.0, 80.0], 1948.582230492233, 1954.266423157243),
        (&reference, 2450.0, 8, rotation, [40.0, 60.0, 80.0], -411.1507216755068, -410.84250233624266),
    ] {
        let s = s.clone().with_swirl(swirl.to_vec()).unwrap();
        let mode = Mode::general(f, nd, s.geometry().rigid_shape(&motion).unwrap(), 1.0, None).unwrap();
        let own = s.evaluate(&mode, Barotropy::HigherOrder, exchange).unwrap().work_per_cycle;
        assert_relative_eq!(own, want, max_relative = SAME_RTOL);
        let moved = (own / without - 1.0).abs();
        assert!((7e-4..3e-3).contains(&moved), "the factor moves W by {moved}");
        let dense = s.evaluate_dense(&mode, Barotropy::HigherOrder, exchange).unwrap().work_per_cycle;
        assert_relative_eq!(dense, want, max_relative = SAME_RTOL);
        let summary =
            s.summary_in(&mut MultiWorkspace::new(), &mode, Barotropy::HigherOrder, exchange).unwrap().work_per_cycle;
        assert_relative_eq!(summary, want, max_relative = SAME_RTOL);
    }
}
