//! The levers of a decision (docs/theory.md §5): what would move it, each
//! computed from the run and given with its number — never advice that is
//! not computed.
//!
//! - **Swirl** (an unstable decision): the uniform cavity swirl nearest the
//!   case's at which every mode is aerodynamically stable, from the
//!   critical swirls the run scanned (the W sign of each mode between its
//!   roots), checked by solving the case at that swirl; the change is what
//!   swirl brakes (or a pre-swirl change) would have to achieve.
//! - **Sensitivity** (`--samples`): the uncertain input whose +1σ moves the
//!   least stable mode's ζ (or W) most.
//! - **Torsion centre** and **clearance**: one-sided derivatives of the
//!   least stable mode's measure (ζ, or W per amplitude squared) with the
//!   torsion centre moved by 0.1 % of the pitch and every clearance opened
//!   by 0.1 %, and the direction that adds margin.

use super::Measure;
use crate::case::{Case, Edit};
use crate::output::digits;
use seal_linear::{Barotropy, Verdict};
use serde::Serialize;

/// What a lever moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LeverKind {
    /// The cavity swirl (swirl brakes, pre-swirl).
    Swirl,
    /// The uncertain input that matters most.
    Sensitivity,
    /// The torsion centre of the rigid rotations.
    TorsionCentre,
    /// Every fin's clearance.
    Clearance,
}

/// One lever: its number in its unit and the sentence that says it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lever {
    /// What it moves.
    pub kind: LeverKind,
    /// The number: the swirl change (m/s), the change per +1σ, or the
    /// one-sided derivative (per mm).
    pub value: f64,
    /// The unit of `value`.
    pub unit: String,
    /// The lever in words, with its number.
    pub text: String,
}

/// The relative step of the one-sided derivatives.
pub const DERIVATIVE_STEP: f64 = 1e-3;

/// One mode's swirl data as the run gave it: its index among the case's
/// modes, ND, verdict at the case's swirl, and the critical uniform swirls
/// (sorted).
pub(super) type SwirlRoots = (usize, i32, Verdict, Vec<f64>);

/// The measure of mode `index` of `case` with `edits` (the summary solve):
/// ζ for the damping measures, W per amplitude squared otherwise.
fn measure_at(case: &Case, barotropy: Barotropy, index: usize, edits: &[Edit], measure: Measure) -> Option<f64> {
    // No edit: the case itself; an edit re-solves the steady state, of
    // the case with this mode alone (the edit moves every mode alike).
    let owned = if edits.is_empty() { None } else { Some(case.only_mode(index)?.edited(edits).ok()?) };
    let (edited, index) = owned.as_ref().map_or((case, index), |one| (one, 0));
    let mode = edited.modes().get(index)?.mode();
    let mut ws = seal_linear::MultiWorkspace::new();
    let s = edited.seal().summary_in(&mut ws, mode, barotropy, edited.options()).ok()?;
    let a = mode.amplitude();
    let v = match measure {
        Measure::NetDampingRatio | Measure::DampingRatio => s.damping_ratio?,
        Measure::WorkPerAmplitudeSquared => s.work_per_cycle / (a * a),
    };
    v.is_finite().then_some(v)
}

/// The measure's name and whether a larger value adds margin.
fn measure_words(measure: Measure, work_unit: &str) -> (String, String, bool) {
    match measure {
        Measure::NetDampingRatio | Measure::DampingRatio => ("d zeta".into(), String::new(), true),
        Measure::WorkPerAmplitudeSquared => ("d(W/a^2)".into(), format!("{work_unit} "), false),
    }
}

/// The torsion-centre and clearance levers of mode `index` (ND `nd`).
pub(super) fn derivatives(
    case: &Case,
    barotropy: Barotropy,
    index: usize,
    nd: i32,
    measure: Measure,
    work_unit: &str,
) -> Vec<Lever> {
    let mut out = Vec::new();
    let Some(m0) = measure_at(case, barotropy, index, &[], measure) else { return out };
    let (name, unit, larger_is_better) = measure_words(measure, work_unit);
    let pitch = case.seal().pitch();
    // One centre for every mode (the edit moves them all): a torsion's r,
    // or a stepped seal's rotation about (z_c, r_c), whose z_c it moves.
    let centres: Vec<Option<f64>> = case
        .modes()
        .iter()
        .map(|m| m.given_torsion_centre().or_else(|| m.motion().filter(|m| m.rotation != 0.0).map(|m| m.centre[0])))
        .collect();
    let shared = centres.first().copied().flatten().filter(|r| centres.iter().all(|c| *c == Some(*r)));
    if let Some(r) = shared {
        let dr = DERIVATIVE_STEP * pitch;
        if let Some(m1) = measure_at(case, barotropy, index, &[Edit::TorsionCentre(r + dr)], measure) {
            let slope = (m1 - m0) / (dr * 1e3);
            if slope.is_finite() && slope != 0.0 {
                let plus = (slope > 0.0) == larger_is_better;
                out.push(Lever {
                    kind: LeverKind::TorsionCentre,
                    value: slope,
                    unit: format!("{unit}per mm"),
                    text: format!(
                        "torsion centre: {name}/dr = {slope:+.3e} {unit}per mm for ND {nd} (one-sided, r = {} mm moved by {} mm): moving it toward {} adds margin",
                        crate::output::sig(r * 1e3, 4),
                        crate::output::sig(dr * 1e3, 2),
                        if plus { "+r (the low-pressure side)" } else { "-r (the high-pressure side)" }
                    ),
                });
            }
        }
    }
    let clearances = case.given_gaps();
    let mean = clearances.iter().sum::<f64>() / clearances.len().max(1) as f64;
    if mean > 0.0
        && let Some(m1) = measure_at(case, barotropy, index, &[Edit::GapFactor(1.0 + DERIVATIVE_STEP)], measure)
    {
        let slope = (m1 - m0) / (DERIVATIVE_STEP * mean * 1e3);
        if slope.is_finite() && slope != 0.0 {
            let opening = (slope > 0.0) == larger_is_better;
            let what = if case.drawing().is_some() { "clearance" } else { "effective gap" };
            out.push(Lever {
                kind: LeverKind::Clearance,
                value: slope,
                unit: format!("{unit}per mm"),
                text: format!(
                    "clearance: {name}/dc = {slope:+.3e} {unit}per mm of {what} for ND {nd} (one-sided, every {what} opened by {} %, mean {} mm): {} the clearances adds margin",
                    DERIVATIVE_STEP * 100.0,
                    crate::output::sig(mean * 1e3, 4),
                    if opening { "opening" } else { "closing" }
                ),
            });
        }
    }
    out
}

/// The swirl lever of an aerodynamically unstable case whose every mode's
/// critical swirls were scanned (`modes`), at the case's uniform swirl: the
/// nearest uniform swirl with every mode stable, checked by a solve.
pub(super) fn swirl(case: &Case, barotropy: Barotropy, modes: &[SwirlRoots]) -> Option<Lever> {
    if !modes.iter().any(|m| m.2 == Verdict::Unstable) {
        return None;
    }
    // The roots are of a uniform swirl: where the case's swirl differs from
    // cavity to cavity, the signs are taken at its mean, solved uniform.
    let n = case.swirl().len().max(1) as f64;
    let u0 = case.swirl().iter().sum::<f64>() / n;
    let uniform = case.swirl().iter().all(|&u| u == u0);
    let at_mean: Vec<SwirlRoots>;
    let modes = if uniform {
        modes
    } else {
        let c = case.edited(&[Edit::UniformSwirl(u0)]).ok()?;
        let s = crate::evaluation::summaries(&c, barotropy).ok()?;
        at_mean = modes.iter().map(|m| Some((m.0, m.1, s.get(m.0)?.verdict, m.3.clone()))).collect::<Option<_>>()?;
        &at_mean
    };
    if !modes.iter().any(|m| m.2 == Verdict::Unstable) {
        return None;
    }
    // ND 0 does not see a uniform swirl (no Doppler shift): none helps.
    if modes.iter().any(|m| m.1 == 0 && m.2 == Verdict::Unstable) {
        return None;
    }
    let a_c = case.seal().a_c();
    let lim = seal_linear::CRITICAL_SWIRL_MACH_MAX * a_c;
    let mut edges: Vec<f64> = modes.iter().flat_map(|m| m.3.iter().copied()).filter(|u| u.abs() < lim).collect();
    edges.extend([-lim, lim]);
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    // Each interval between roots: stable for every mode by the parity of
    // the roots crossed from the case's swirl (a prediction; checked below).
    let stable_at = |u: f64| {
        modes.iter().filter(|m| m.2 != Verdict::Neutral).all(|(_, _, v, roots)| {
            let crossed = roots.iter().filter(|r| (u0 < **r && **r < u) || (u < **r && **r < u0)).count();
            (*v == Verdict::Unstable) == (crossed % 2 == 1)
        })
    };
    let mut candidates: Vec<(f64, f64, f64)> = edges
        .windows(2)
        .filter(|w| w[1] > w[0] && stable_at(0.5 * (w[0] + w[1])))
        .map(|w| {
            let near = if w[0] > u0 { w[0] } else { w[1] };
            (w[0], w[1], near)
        })
        .collect();
    candidates.sort_by(|a, b| (a.2 - u0).abs().total_cmp(&(b.2 - u0).abs()));
    let checked = candidates.into_iter().take(4).find(|&(lo, hi, _)| {
        let mid = 0.5 * (lo + hi);
        case.edited(&[Edit::UniformSwirl(mid)])
            .and_then(|c| crate::evaluation::summaries(&c, barotropy))
            .is_ok_and(|s| s.iter().all(|m| m.verdict != Verdict::Unstable))
    })?;
    let (lo, hi, near) = checked;
    let change = near - u0;
    // An end of the scan is not a critical swirl: said so.
    let end = |u: f64| {
        if u.abs() >= lim { format!("{} (the scan's end, 2 a_c)", digits(u, 1)) } else { digits(u, 1) }
    };
    let beyond = near.abs() > 0.3 * a_c;
    Some(Lever {
        kind: LeverKind::Swirl,
        value: change,
        unit: "m/s".into(),
        text: format!(
            "swirl: every mode is aerodynamically stable at a uniform swirl from {} to {} m/s (solved at {} m/s); its nearer end, {} m/s, is a change of {change:+.1} m/s from the case's {}{} m/s{}",
            end(lo),
            end(hi),
            digits(0.5 * (lo + hi), 1),
            digits(near, 1),
            if uniform { "" } else { "mean " },
            digits(u0, 1),
            if beyond {
                format!(", beyond 0.3 a_c = {} m/s (outside the model's assumptions)", digits(0.3 * a_c, 1))
            } else {
                String::new()
            }
        ),
    })
}

/// The sensitivity lever: the input whose +1σ moves the least stable mode's
/// ζ (or, without ζ, its W) most.
pub(super) fn sensitivity(u: &crate::uncertainty::Uncertainty) -> Option<Lever> {
    let zeta = !u.sensitivity.is_empty() && u.sensitivity.iter().all(|s| s.zeta_per_sd.is_some());
    let per = |s: &crate::uncertainty::Sensitivity| if zeta { s.zeta_per_sd } else { s.w_per_sd };
    let s = u
        .sensitivity
        .iter()
        .filter(|s| per(s).is_some())
        .max_by(|a, b| per(a).unwrap_or(0.0).abs().total_cmp(&per(b).unwrap_or(0.0).abs()))?;
    let d = per(s)?;
    if d == 0.0 {
        return None;
    }
    let (unit, k) = crate::uncertainty::shown_unit_of(&s.input);
    let toward = if (d > 0.0) == zeta { "more stable" } else { "less stable" };
    let (what, unit_of_d) = if zeta { ("zeta", "") } else { ("W", " J") };
    Some(Lever {
        kind: LeverKind::Sensitivity,
        value: d,
        unit: if zeta { "per +1 sd".into() } else { "J per +1 sd".into() },
        text: format!(
            "sensitivity: {} matters most: +1 sd ({} {}) moves {what} of ND {} by {d:+.3e}{unit_of_d} ({toward}); tightening it narrows the verdict most",
            s.input,
            crate::output::sig(s.sd * k, 3),
            if unit == "-" { "" } else { unit },
            u.sensitivity_mode.0
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::{Measure, measure_at};
    use crate::case::{Case, Edit};

    /// A lever edits the case with its mode alone: the measure is the one
    /// of that mode in the whole case edited, bit for bit, on every
    /// example (straight, stepped, from the drawing, FE shapes, cells).
    #[test]
    fn a_lever_measures_its_mode_as_the_whole_edited_case_does() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
        let mut paths: Vec<_> = ["", "engine"]
            .iter()
            .flat_map(|d| std::fs::read_dir(dir.join(d)).unwrap())
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        paths.sort();
        let mut compared = 0;
        for path in &paths {
            let case = Case::load(Some(path)).unwrap();
            let centre = case.modes()[0].given_torsion_centre();
            let mut edit_sets = vec![vec![Edit::GapFactor(1.01)]];
            edit_sets.extend(centre.map(|r| vec![Edit::TorsionCentre(r + 1e-4)]));
            for index in 0..case.modes().len().min(6) {
                for edits in &edit_sets {
                    let whole = case.edited(edits).ok().and_then(|e| {
                        let m = e.modes()[index].mode();
                        let mut ws = seal_linear::MultiWorkspace::new();
                        let s = e.seal().summary_in(&mut ws, m, case.barotropy(), e.options()).ok()?;
                        Some(s.work_per_cycle / (m.amplitude() * m.amplitude()))
                    });
                    let one = measure_at(&case, case.barotropy(), index, edits, Measure::WorkPerAmplitudeSquared);
                    assert_eq!(
                        one.map(f64::to_bits),
                        whole.map(f64::to_bits),
                        "{} mode {index} {edits:?}",
                        path.display()
                    );
                    compared += usize::from(one.is_some());
                }
            }
        }
        assert!(compared > 50, "{compared}");
    }
}
