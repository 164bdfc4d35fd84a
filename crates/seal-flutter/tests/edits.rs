//! Typed edits of a validated case (`Case::edited`) against the edited case
//! file validated from scratch (`CaseFile::validate_edited`): the same JSON,
//! text and warnings, or the same error, on every example, for edits that
//! stay in the model, leave it, and combine.

use seal_flutter::case::{Case, CaseFile, Edit};
use seal_flutter::run;
use std::path::{Path, PathBuf};

fn examples() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut out = Vec::new();
    for dir in [root.clone(), root.join("engine")] {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Everything a user sees of a case: the run's JSON and text, or the error.
fn seen(case: Result<Case, seal_flutter::UserError>) -> String {
    match case {
        Err(e) => format!("error: {e}"),
        Ok(c) => match run::evaluate(&c, c.barotropy()) {
            Err(e) => format!("run error: {e}"),
            Ok(r) => {
                let cv = run::evaluate(&c, seal_flutter::linear::Barotropy::Isentropic).unwrap_or(r.clone());
                format!("{}\n{}\n{:?}", run::to_json(&c, &r), run::to_text(&c, &r, &cv), c.warnings())
            }
        },
    }
}

fn edit_sets() -> Vec<Vec<Edit>> {
    use Edit::*;
    let mut sets: Vec<Vec<Edit>> = vec![
        vec![],
        vec![P0(2.6e5)],
        vec![Pe(1.1e5)],
        vec![T0(340.0)],
        vec![P0(9e4)],  // below pe: no forward flow
        vec![T0(-5.0)], // out of range
        vec![GapFactor(1.15)],
        vec![GapFactor(0.0)],  // a closed gap
        vec![GapFactor(40.0)], // gaps above the cavity height: warnings
        vec![GapFactorOf(0, 1.3)],
        vec![GapFactorOf(1, 0.6)],
        vec![UniformSwirl(35.0)],
        vec![UniformSwirl(1e4)], // beyond the low-Mach model
        vec![Frequency(1800.0)],
        vec![Frequency(-1.0)],
        vec![TorsionCentre(-2e-3)],
        vec![TorsionCentre(f64::INFINITY)],
        vec![TorsionCentre(2.0)],   // a gap closes within the amplitude
        vec![Frequency(5.0e7)],     // Ω beyond what the model resolves
        vec![Pe(2.0e5), P0(2.0e5)], // no forward flow
        vec![TorsionCentreRadius(0.1)],
        vec![GapFactor(0.9), P0(3.1e5), Pe(0.98e5), T0(310.0), UniformSwirl(20.0), TorsionCentre(5e-3)],
        vec![GapFactor(1.1), GapFactorOf(0, 0.95), Frequency(2000.0)],
        // Honeycomb cells (docs/theory.md §15): deeper, none, negative, a
        // smaller and an impossible open fraction, and with other edits.
        vec![CellDepthFactor(1.3)],
        vec![CellDepthFactor(0.0)],
        vec![CellDepthFactor(-1.0)],
        vec![OpenFraction(0.7)],
        vec![OpenFraction(1.5)],
        vec![CellDepthFactor(0.8), OpenFraction(0.95), GapFactor(1.1), UniformSwirl(30.0)],
    ];
    // Campbell tables (a [sweep]'s modes per point): NDs the case has, one
    // it lacks, a duplicate, a frequency out of range; and the centre's
    // edits (a stepped seal's rotations are chord-rule shapes).
    sets.extend([
        vec![Campbell(vec![(0, 2100.0), (2, 2300.0), (4, 2500.0)])],
        vec![Campbell(vec![(2, 2300.0), (7, 2500.0)])],
        vec![Campbell(vec![(0, 2100.0), (0, 2100.0)])],
        vec![Campbell(vec![(2, -5.0)])],
        vec![TorsionCentreRadius(-1.0)],
        vec![TorsionCentre(-5e-3), TorsionCentreRadius(0.11)],
        vec![
            Campbell(vec![(0, 2100.0), (2, 2300.0)]),
            TorsionCentre(-5e-3),
            TorsionCentreRadius(0.09),
            Frequency(2000.0),
            Campbell(vec![(0, 1900.0)]),
        ],
    ]);
    // Edits that leave the model in every other place the load checks, and
    // a value an edit replaces before the case is built.
    sets.extend([
        vec![Frequency(-1.0), Frequency(2000.0)],
        vec![GapFactorOf(0, 0.0)],
        vec![GapFactor(1e-3)],
        vec![GapFactor(50.0), P0(1.5e5)],
        vec![CellDepthFactor(1e6)],
        vec![TorsionCentreRadius(f64::NAN)],
        vec![Campbell(vec![(0, 2100.0), (2, 2300.0)]), Frequency(-3.0)],
        vec![Campbell(vec![(1 << 40, 2100.0)])],
        vec![T0(1e-3), GapFactor(0.0), Frequency(-1.0)],
    ]);
    // An edit after an edit: the second starts from the first's case.
    sets.push(vec![P0(2.4e5), GapFactor(1.05)]);
    sets
}

/// Every example that is a valid case without its `[sweep]` and
/// `[uncertainty]`: its path, that file, its name and the case.
fn nominal_cases() -> Vec<(PathBuf, CaseFile, String, Case)> {
    let mut out = Vec::new();
    for path in examples() {
        let (file, source) = CaseFile::load(Some(&path)).unwrap();
        let mut nominal = file.clone();
        nominal.sweep = None;
        nominal.uncertainty = None;
        if let Ok(case) = nominal.validate(&source) {
            out.push((path, nominal, source, case));
        }
    }
    out
}

#[test]
fn an_edited_case_is_the_edited_file_validated() {
    let mut compared = 0;
    for (path, nominal, source, case) in nominal_cases() {
        for edits in edit_sets() {
            let direct = seen(case.edited(&edits));
            let via_file = seen(nominal.validate_edited(&source, &edits));
            assert_eq!(direct, via_file, "{}: {edits:?}", path.display());
            compared += 1;
        }
        // Two edits in a row equal both at once.
        let twice = case.edited(&[Edit::P0(2.4e5)]).and_then(|c| c.edited(&[Edit::GapFactor(1.05)]));
        assert_eq!(seen(twice), seen(nominal.validate_edited(&source, &[Edit::P0(2.4e5), Edit::GapFactor(1.05)])));
    }
    assert!(compared >= 15 * 21, "only {compared} comparisons");
}

/// A stepped seal whose modes are given every way a centre can be: a
/// rotation by its centre, a motion with its centre, a motion without
/// one, gap and area changes.
const STEPPED_MOTIONS: &str = r#"
[operating]
p0 = 3.0e5
t0 = 300.0
pe = 1.0e5

[geometry]
tip_radii = [0.120, 0.122, 0.124, 0.126]
land = "outside"
pitch = 7.9e-3
height = 5.0e-3
gaps = [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]

[[modes]]
nd = [0, 2]
frequency = 2450.0
torsion_centre = -15.8e-3
torsion_centre_radius = 0.10
amplitude = 1.0e-4
modal_mass = 2.0e-3
structural_damping = 0.002

[[modes]]
nd = 3
frequency = 2450.0
motion = { axial = 1.0e-5, rotation = 1.0e-4, centre = [-5.0e-3, 0.11] }

[[modes]]
nd = 4
frequency = 2450.0
motion = { radial = 2.0e-5 }

[[modes]]
nd = 5
frequency = 2450.0
gap_change = [[1.0e-5, 0.0], [2.0e-5, 0.0], [3.0e-5, 0.0], [4.0e-5, 0.0]]
area_change = [[1.0e-7, 0.0], [1.0e-7, 0.0], [1.0e-7, 0.0]]
"#;

/// The reason a sample that left the model was counted by before it was
/// typed: the message's field, read back from the text. The oracle of
/// `an_error_says_what_it_is_about`.
fn reason_read_from(message: &str, source: &str) -> String {
    let m = message.strip_prefix(source).and_then(|r| r.strip_prefix(": ")).unwrap_or(message);
    let head = |t: &str| {
        let end = [" = ", ":", " is ", " has ", " ("].iter().filter_map(|p| t.find(p)).min().unwrap_or(t.len());
        t[..end].trim_end().to_owned()
    };
    if m.starts_with('[') {
        head(m)
    } else if let Some(rest) = m.strip_prefix("mode ND ").and_then(|r| r.split_once(": ")) {
        format!("mode: {}", head(rest.1))
    } else if m.starts_with("ND ") {
        "a mode's solve".to_owned()
    } else {
        m.split(':').next().unwrap_or(m).to_owned()
    }
}

#[test]
fn an_error_says_what_it_is_about() {
    // Every edit that leaves the model, on every example: the error's typed
    // subject (what a rejected sample is counted by) is the field its
    // message names.
    let mut checked = 0;
    for (path, _, source, case) in nominal_cases() {
        for edits in edit_sets() {
            let err = match case.edited(&edits) {
                Err(e) => e,
                Ok(c) => match run::summaries(&c, c.barotropy()) {
                    Err(e) => e,
                    Ok(_) => continue,
                },
            };
            let read = reason_read_from(&err.to_string(), &source);
            assert_eq!(err.subject(), Some(read.as_str()), "{}: {edits:?}: {err}", path.display());
            checked += 1;
        }
    }
    assert!(checked >= 100, "only {checked} errors");
}

#[test]
fn every_way_a_mode_gives_its_centre_is_edited_as_the_file_is() {
    let source = "stepped-motions.toml";
    let file = CaseFile::parse(STEPPED_MOTIONS, source).unwrap();
    let case = file.validate(source).unwrap();
    assert!(case.modes().iter().filter(|m| m.motion().is_some()).count() == 4, "the rotations and motions");
    for edits in edit_sets() {
        let direct = seen(case.edited(&edits));
        let via_file = seen(file.validate_edited(source, &edits));
        assert_eq!(direct, via_file, "{edits:?}");
    }
    // The radius reaches the rotations and the motion with a centre, and
    // only them: the radial motion keeps its centre, the shape its changes.
    let moved = case.edited(&[Edit::TorsionCentreRadius(0.09)]).unwrap();
    let centres: Vec<Option<[f64; 2]>> = moved.modes().iter().map(|m| m.motion().map(|mo| mo.centre)).collect();
    assert_eq!(
        centres,
        [Some([-15.8e-3, 0.09]), Some([-15.8e-3, 0.09]), Some([-5.0e-3, 0.09]), Some([0.0, 0.0]), None]
    );
    assert_ne!(moved.modes()[0].mode(), case.modes()[0].mode(), "the rotation's shape moved with its centre");
    assert_eq!(moved.modes()[4].mode(), case.modes()[4].mode());
}

#[test]
fn edits_move_what_they_name_and_nothing_else() {
    let case = Case::load(None).unwrap();
    let hot = case.with_operating(2.5e5, 320.0, 1.1e5).unwrap();
    let op = hot.seal().operating();
    assert_eq!((op.p0, op.t0, op.pe), (2.5e5, 320.0, 1.1e5));
    assert_eq!(hot.seal().gaps(), case.seal().gaps());
    assert_eq!(hot.modes(), case.modes());
    let wide = case.with_gap_factor(1.2).unwrap();
    for (a, b) in wide.seal().gaps().iter().zip(case.seal().gaps()) {
        assert_eq!(*a, b * 1.2);
    }
    let swirled = case.with_uniform_swirl(40.0).unwrap();
    assert_eq!(swirled.swirl(), vec![40.0]);
    assert_eq!(swirled.seal().swirl(), &[40.0]);
    let f = case.with_frequency(1000.0).unwrap();
    assert!(f.modes().iter().all(|m| m.mode().frequency() == 1000.0));
    // An exit pressure above the supply names the field.
    let e = case.with_operating(1e5, 300.0, 2e5).unwrap_err().to_string();
    assert!(e.contains("[operating] pe") && e.contains("forward flow"), "{e}");
}
