//! The one labyrinth type: a two-fin seal is the N = 2 case, whose
//! closed-form fast path gives the same answers as the N-fin march and
//! block solve of the same seal.

use seal_flow::{Gas, OperatingPoint};
use seal_linear::*;

fn pair() -> (Labyrinth, Labyrinth) {
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1.2e-4]).unwrap();
    let two = Labyrinth::new(gas, op, geo.clone()).unwrap();
    let multi = Labyrinth::new_general(gas, op, geo).unwrap();
    (two, multi)
}

#[test]
#[allow(deprecated)] // `Seal`, kept one release as an alias: it must equal the labyrinth's closed form
fn two_fins_at_one_radius_take_the_paper_seal_and_keep_its_numbers() {
    let (two, multi) = pair();
    assert!(two.two_fin().is_some() && multi.two_fin().is_none());
    let mode = Mode::new(2450.0, 3, 3.95e-3, 1.0, Some(0.02)).unwrap();
    assert!(two.groups(&mode).is_some() && multi.groups(&mode).is_none());
    // The paper's seal as a labyrinth is the same labyrinth, bit for bit.
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    let seal = Seal::new(gas, op, SealGeometry::new(0.12, 7.9e-3, 5e-3, 1e-4, 1.2e-4).unwrap()).unwrap();
    let from: Labyrinth = seal.into();
    assert_eq!(from, two);
    // Its steady state is the closed form's, not recomputed.
    assert_eq!(two.h_primes()[0], seal.steady().state.h_prime);
    assert_eq!(two.cavity_pressures()[0], seal.steady().p_c);
    assert_eq!(two.fin_ratios(), &[seal.steady().state.pi_s, seal.steady().state.pi_c]);
    let mode = Mode::new(2450.0, 3, 3.95e-3, 1.0, Some(0.02)).unwrap();
    let a = two.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    let b = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap();
    assert_eq!((a.work_per_cycle, a.p_hat_c, a.groups), (b.work_per_cycle, b.p_hat_c, Some(b.groups)));
    assert_eq!(a.response, vec![[b.response.p, b.response.rh, b.response.v]]);
}

#[test]
fn two_fins_answer_alike_through_either_solver() {
    let (two, multi) = pair();
    assert_eq!((two.fins(), two.cavities()), (2, 1));
    assert_eq!(two.fin_positions(), multi.fin_positions());
    assert_eq!(two.fin_positions(), vec![-0.5 * 7.9e-3, 0.5 * 7.9e-3]);
    for (a, b) in [
        (two.a_c(), multi.a_c()),
        (two.m_dot(), multi.m_dot()),
        (two.h_primes()[0], multi.h_primes()[0]),
        (two.cavity_pressures()[0], multi.cavity_pressures()[0]),
        (two.omegas(1e4)[0], multi.omegas(1e4)[0]),
    ] {
        assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} vs {b}");
    }
    for u in [0.0, 40.0, -60.0] {
        let (t, m) = (two.clone().with_uniform_swirl(u).unwrap(), multi.clone().with_uniform_swirl(u).unwrap());
        for nd in [0, 3, -5] {
            let mode = Mode::new(2450.0, nd, 3.95e-3, 1.0, Some(0.02)).unwrap();
            let (a, b) = (
                t.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap(),
                m.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap(),
            );
            let tol = 1e-12 * a.work_per_cycle.abs().max(1e-300);
            assert!((a.work_per_cycle - b.work_per_cycle).abs() <= tol, "ND {nd} U {u}: {a:?} vs {b:?}");
            assert_eq!(a.verdict, b.verdict);
            assert!(a.groups.is_some() && b.groups.is_none());
            assert!((a.k() - a.groups.unwrap().k).abs() <= 1e-12 * a.k().abs().max(1.0));
        }
    }
}

#[test]
fn a_swirl_list_of_the_wrong_length_is_refused() {
    let (two, multi) = pair();
    let e = two.with_swirl(vec![1.0, 2.0]).unwrap_err();
    assert_eq!(e.param().map(|p| p.name), Some("swirl"));
    assert!(multi.with_swirl(vec![]).is_err());
}

#[test]
fn a_work_per_cycle_that_overflows_is_its_own_error() {
    // Every input in range, but W = 2π² R p_c Im(P δA*) ~ 1e311 J with a
    // 1e8 m radius at 1e306 Pa: an overflow, reported as such, never inf.
    let gas = Gas::new(1.4, 287.0).unwrap();
    let op = OperatingPoint::new(1e306, 300.0, 5e305).unwrap();
    let two =
        Labyrinth::new(gas, op, MultiGeometry::new(1e8, 7.9e-3, vec![5e-3], vec![1e-4, 1.2e-4]).unwrap()).unwrap();
    let four = Labyrinth::new(gas, op, MultiGeometry::new(1e8, 7.9e-3, vec![5e-3; 3], vec![1e-4; 4]).unwrap()).unwrap();
    let mode = Mode::new(2450.0, 3, 3.95e-3, 1.0, None).unwrap();
    for seal in [two, four] {
        let e = seal.evaluate(&mode, Barotropy::HigherOrder, Options::default()).unwrap_err();
        assert!(matches!(e, LinearError::Overflow { quantity: "work per cycle" }), "{e:?}");
        assert!(e.param().is_none());
    }
}
