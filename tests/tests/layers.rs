//! Cross-crate checks: the layers agree with each other on the shipped cases.

use approx::assert_relative_eq;
use seal_flutter::case::Case;
use seal_paper::paper_seal as ps;

#[test]
fn seal_compare_paper_seal_is_the_default_case() {
    let case = Case::load(None).unwrap();
    let seal = case.seal();
    assert!(seal.groups(case.modes()[0].mode()).is_some(), "two fins at one radius: the closed form");
    assert_eq!(seal.operating().p0, ps::P0);
    assert_eq!(seal.operating().t0, ps::T0);
    assert_eq!(seal.operating().pe, ps::PE);
    assert_eq!(seal.geometry().radius(), ps::RADIUS);
    assert_eq!(seal.geometry().pitch(), ps::PITCH);
    assert_eq!(seal.geometry().heights(), [ps::HEIGHT]);
    assert_eq!(seal.geometry().gaps(), [ps::GAP, ps::GAP]);
    assert_eq!(seal.gas().gamma(), ps::GAMMA);
    assert_eq!(seal.gas().r_gas(), ps::R_GAS);
    let m = case.modes()[0].clone();
    assert_eq!(
        (m.mode().frequency(), m.mode().torsion_centre(), m.mode().amplitude()),
        (ps::FREQUENCY, Some(ps::TORSION_CENTRE), ps::AMPLITUDE)
    );
    assert_eq!(case.modes().len(), 21);
}

#[test]
fn default_case_matches_the_paper_fig10_groups() {
    // docs/theory.md §6: h′ = 2.87, r/L = 0.5 gives ẽh′ = 0.040; Ω ≈ 22 (the paper: "Ω = 22", Ω̃ = 7.6).
    let case = Case::load(None).unwrap();
    let seal = case.seal();
    let g = seal.groups(case.modes()[1].mode()).expect("two fins at one radius");
    assert_relative_eq!(seal.h_primes()[0], 2.87, max_relative = 1e-3);
    assert_relative_eq!(g.eh.unwrap(), 0.040, max_relative = 0.01);
    assert_relative_eq!(g.omega, 22.0, max_relative = 0.01);
    assert_relative_eq!(g.omega / seal.h_primes()[0], 7.6, max_relative = 0.01);
}
