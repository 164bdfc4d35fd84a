//! Values from an independent generator (`tests/reference/generate.py`:
//! plain Python floats and bisection, written from docs/theory.md alone)
//! for inputs the other tests do not pin: unequal areas and other γ for the
//! two-fin steady state, N fins with unequal gaps and a choked exit or
//! middle fin, and the swirl estimate with interlocking fins, a stronger
//! pre-swirl and a given viscosity, and the stepped seal's torque balance
//! (§14); beside them the theory manual's own swirl reference (§9), on the
//! same five-fin seal.

use seal_flow::swirl::{FinsOn, SwirlInputs, estimate_swirl};
use seal_flow::{Orifice, multi_fin, two_fin};

/// (π_T, A2/A1, γ, π_s, π_c, h′) printed by generate.py.
const TWO_FIN: [(f64, f64, f64, f64, f64, f64); 6] = [
    (2.0, 0.5, 1.4, 1.0588540599701548, 1.8888344254508243, 8.960348885102457),
    (2.0, 2.0, 1.4, 1.6255326840065751, 1.2303659100046187, 2.871911514641697),
    (3.0, 1.0, 1.3, 1.2302193876601097, 2.4385894337968708, 2.586751213299864),
    (1.5, 1.0, 1.6666666666666667, 1.1721050184403672, 1.279748807829471, 4.778342192342943),
    (5.0, 0.8, 1.4, 1.1516709732287094, 4.341517773937205, 3.755493752216993),
    (1.05, 3.0, 1.1, 1.0448193589044577, 1.0049584084094445, 111.62905048493229),
];

#[test]
fn the_two_fin_steady_state_matches_the_independent_generator() {
    for (pi_t, ar, g, pi_s, pi_c, h) in TWO_FIN {
        let s = two_fin(&Orifice::new(g).unwrap(), pi_t, ar).unwrap();
        for (got, want, what) in [(s.pi_s, pi_s, "pi_s"), (s.pi_c, pi_c, "pi_c"), (s.h_prime, h, "h'")] {
            assert!((got / want - 1.0).abs() < 1e-11, "pi_T {pi_t}, A {ar}, gamma {g}: {what} {got} vs {want}");
        }
    }
}

/// The swirl estimate of a seal with equal `gap`s (m) and cavity heights
/// B = 5 mm, L = 7.9 mm, T0 = 300 K, R_g = 287.05, Sutherland air unless
/// `viscosity` (Pa s), at `radius` (m; the cavities at `cavity_radii` for a
/// stepped seal), from its leakage m′ (kg/(s m)) at `radius`, its cavity
/// pressures `p` (Pa) and the machine's (Ω_rot, pre-swirl ratio, fins).
fn estimate(
    (radius, gap, cavity_radii): (f64, f64, Option<&[f64]>),
    m_dot_per_length: f64,
    p: &[f64],
    (rotor_speed, inlet_ratio, fins_on): (f64, f64, FinsOn),
    viscosity: Option<f64>,
) -> Vec<f64> {
    estimate_swirl(&SwirlInputs {
        m_dot_per_length,
        radius,
        pitch: 7.9e-3,
        gaps: &vec![gap; p.len() + 1],
        heights: &vec![5e-3; p.len()],
        cavity_pressures: p,
        temperature: 300.0,
        r_gas: 287.05,
        rotor_speed,
        inlet_ratio,
        fins_on,
        viscosity,
        cavity_radii,
    })
    .unwrap()
}

/// The swirl estimate on the theory manual's five-fin reference seal (§9):
/// gaps 0.12 mm, R = 0.15 m, 1200 rad/s, with its leakage m′ (kg/(s m)) and
/// cavity pressures `p` (Pa).
fn five_fin_swirl(m_dot: f64, p: &[f64], inlet_ratio: f64, fins_on: FinsOn, viscosity: Option<f64>) -> Vec<f64> {
    estimate((0.15, 1.2e-4, None), m_dot, p, (1200.0, inlet_ratio, fins_on), viscosity)
}

#[test]
fn the_swirl_estimate_reproduces_the_theory_manual_reference() {
    // docs/theory.md §9: five fins, gaps 0.12 mm, P0 = 4e5 Pa, pe = 1e5 Pa,
    // T0 = 300 K, R = 0.15 m, L = 7.9 mm, s = B = 5 mm, 1200 rad/s, ratio 0.3.
    let air = Orifice::new(1.4).unwrap();
    let st = multi_fin(&air, 4.0, &[1.2e-4; 5]).unwrap();
    let (p0, rt) = (4e5, 287.05 * 300.0);
    let m_dot = st.m_dot_scaled * p0 / f64::sqrt(rt);
    assert!((m_dot - 0.0642538).abs() < 1e-7, "{m_dot}");
    let p: Vec<f64> = st.cavity_pressures.iter().map(|x| x * p0).collect();
    for (got, want) in p.iter().zip([366051.3, 328115.5, 284194.9, 229475.5]) {
        assert!((got - want).abs() < 0.1, "{got} vs {want}");
    }
    let run = |fins_on| five_fin_swirl(m_dot, &p, 0.3, fins_on, None);
    for (got, want) in run(FinsOn::Stator).iter().zip([59.1769, 62.4385, 64.5010, 65.7925]) {
        assert!((got - want).abs() < 1e-4, "stator: {got} vs {want}");
    }
    for (got, want) in run(FinsOn::Rotor).iter().zip([74.2303, 86.3957, 93.8594, 98.4435]) {
        assert!((got - want).abs() < 1e-4, "rotor: {got} vs {want}");
    }
    let inter = run(FinsOn::Interlocking);
    let (stator, rotor) = (run(FinsOn::Stator), run(FinsOn::Rotor));
    assert!(inter.iter().zip(&stator).zip(&rotor).all(|((i, s), r)| s < i && i < r));
}

#[test]
fn the_swirl_estimate_matches_the_independent_generator() {
    // The theory manual's five-fin reference seal (§9), its m' and pressures.
    let p = [366051.3, 328115.5, 284194.9, 229475.5];
    let run = |fins_on, inlet_ratio, viscosity| five_fin_swirl(0.0642538, &p, inlet_ratio, fins_on, viscosity);
    for (fins_on, ratio, mu, want) in [
        (FinsOn::Stator, 0.3, None, [59.176924, 62.438532, 64.500968, 65.792525]),
        (FinsOn::Interlocking, 0.3, None, [66.913996, 74.771023, 79.593673, 82.539390]),
        (FinsOn::Stator, 0.6, None, [94.363328, 86.080763, 80.965293, 77.809721]),
        (FinsOn::Rotor, 0.3, Some(2e-5), [74.486223, 86.723325, 94.185715, 98.744660]),
    ] {
        for (got, want) in run(fins_on, ratio, mu).iter().zip(want) {
            assert!((got - want).abs() < 2e-6, "{fins_on:?}, ratio {ratio}, mu {mu:?}: {got} vs {want}");
        }
    }
}

#[test]
fn the_stepped_swirl_estimate_balances_torques_as_the_independent_generator() {
    // The theory manual's stepped reference seal (§14: tip radii
    // 0.120–0.126 m, P0 = 3e5 Pa, pe = 1e5 Pa), its steady state marched
    // here; generate.py's stepped_swirl balances the torques in totals (not
    // per unit circumference as here).
    let r = 0.123;
    let (p0, rt) = (3e5, 287.05 * 300.0);
    let weighted: Vec<f64> = [0.120, 0.122, 0.124, 0.126].iter().map(|rj| 1e-4 * rj / r).collect();
    let st = multi_fin(&Orifice::new(1.4).unwrap(), 3.0, &weighted).unwrap();
    let m_dot = st.m_dot_scaled * p0 / f64::sqrt(rt);
    assert!((m_dot / 0.044006102212030884 - 1.0).abs() < 1e-12, "{m_dot}");
    let p: Vec<f64> = st.cavity_pressures.iter().map(|x| x * p0).collect();
    for (got, want) in p.iter().zip([266882.44, 229523.56, 184192.05]) {
        assert!((got - want).abs() < 0.01, "{got} vs {want}");
    }
    for (machine, want) in [
        ((1500.0, 0.3, FinsOn::Rotor), [76.573174, 89.162612, 96.816807]),
        ((1500.0, 0.6, FinsOn::Stator), [93.972204, 84.774905, 79.776652]),
        ((-900.0, -0.2, FinsOn::Interlocking), [-0.756986, -16.176740, -26.291899]),
    ] {
        for (got, want) in estimate((r, 1e-4, Some(&[0.121, 0.123, 0.125])), m_dot, &p, machine, None).iter().zip(want)
        {
            assert!((got - want).abs() < 2e-6, "{machine:?}: {got} vs {want}");
        }
    }
}

#[test]
fn equal_cavity_radii_give_the_straight_estimate_to_the_bit() {
    // At one radius the carried angular momentum's factor is exactly 1.
    let p = [366051.3, 328115.5, 284194.9, 229475.5];
    let machine = (1200.0, 0.3, FinsOn::Rotor);
    let straight = estimate((0.15, 1.2e-4, None), 0.0642538, &p, machine, None);
    let at_one_radius = estimate((0.15, 1.2e-4, Some(&[0.15; 4])), 0.0642538, &p, machine, None);
    assert_eq!(straight, at_one_radius);
}

#[test]
fn a_stepped_swirl_without_wall_shear_is_a_free_vortex() {
    // A leakage so large that the wall shear does nothing: the swirl only
    // carries its angular momentum, R̄_k U_k = R̄_1 U_1, where a balance of
    // linear momentum would keep U_k = U_1.
    let radii = [0.121, 0.131, 0.141];
    let u = estimate((0.131, 1e-4, Some(&radii)), 1e9, &[2.5e5, 2e5, 1.5e5], (1500.0, 0.4, FinsOn::Rotor), None);
    let u1 = 0.4 * 1500.0 * radii[0];
    for (k, (uk, rk)) in u.iter().zip(radii).enumerate() {
        let want = u1 * radii[0] / rk;
        assert!((uk / want - 1.0).abs() < 1e-6, "cavity {}: {uk} vs the free vortex {want}", k + 1);
    }
}

/// (π_T, gaps, ṁ per (P0/√(R_g T0)), cavity pressures per P0) printed by
/// generate.py (γ = 1.4): unequal gaps with a choked exit, a narrow middle
/// fin that chokes (and chokes the next), five unequal fins unchoked.
const MULTI_FIN: [(f64, &[f64], f64, &[f64]); 3] = [
    (
        3.0,
        &[0.0001, 8e-05, 0.00012, 9e-05],
        4.011987558065274e-05,
        &[0.9110419770253262, 0.7376932262405567, 0.6510236840864143],
    ),
    (6.0, &[0.0001, 4e-05, 0.0001], 2.6396497090228178e-05, &[0.9637536308717627, 0.38550145234870503]),
    (
        2.0,
        &[0.0001, 0.00015, 0.0002, 0.0001, 5e-05],
        2.964844860942529e-05,
        &[0.9537574272226008, 0.932782073244319, 0.9208385351561912, 0.8701151544690426],
    ),
];

#[test]
fn the_n_fin_steady_state_matches_the_independent_generator() {
    let air = Orifice::new(1.4).unwrap();
    // Which fins choke: the exit; the narrow middle fin and the one after it; none.
    let choked = [vec![false, false, false, true], vec![false, true, true], vec![false; 5]];
    for ((pi_t, gaps, m, p), choked) in MULTI_FIN.into_iter().zip(choked) {
        let s = multi_fin(&air, pi_t, gaps).unwrap();
        assert_eq!(s.choked, choked, "pi_T {pi_t} {gaps:?}");
        assert!((s.m_dot_scaled / m - 1.0).abs() < 1e-10, "pi_T {pi_t} {gaps:?}: m {} vs {m}", s.m_dot_scaled);
        assert_eq!(s.cavity_pressures.len(), p.len());
        for (got, want) in s.cavity_pressures.iter().zip(p) {
            assert!((got / want - 1.0).abs() < 1e-10, "pi_T {pi_t} {gaps:?}: p {got} vs {want}");
        }
    }
}
