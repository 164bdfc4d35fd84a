//! The one decision of a run (docs/theory.md §5): computed once here from
//! the case and its modes, and rendered by every output — `run` (text and
//! JSON), `screen` (text, JSON, CSV, HTML and `--fail-on-unstable`) and the
//! report — so that they cannot tell different answers.
//!
//! It states the criterion (aerodynamic, or net of the structure's own
//! damping where the case gives ζ_s for every mode), the least stable mode
//! by a measure that does not depend on the modal amplitude (net ζ, ζ, or
//! W per unit amplitude squared), how many modes are unstable by that
//! criterion and by the aerodynamics alone, the nearest flip the run knows
//! (the critical swirl nearest the case's, the edge of the ND range), the
//! modes on which the CV model's verdict differs, and whether a validity
//! warning makes it advisory.

use crate::case::Case;
use crate::evaluation::{ModeRow, RunResult};
use crate::output::digits;
use crate::ranking::{Ranked, Ranking};
use seal_linear::{Barotropy, Verdict};
use serde::Serialize;

pub mod levers;
pub use crate::ranking::{Criterion, LeastStable, Measure};
pub use levers::{DERIVATIVE_STEP, Lever, LeverKind};

/// The nearest change of verdict with the swirl that the run computed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SwirlFlip {
    /// The mode's nodal diameter.
    pub nd: i32,
    /// Its frequency, Hz.
    pub frequency: f64,
    /// The uniform swirl at which its W changes sign, m/s.
    pub critical_swirl: f64,
    /// The case's mean swirl, m/s.
    pub case_swirl: f64,
    /// Whether the case's swirl is within 0.3 a_c of it (the swirl is
    /// uncertain by more than that in practice).
    pub within_0_3_a_c: bool,
}

/// The one decision of a case's run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decision {
    /// `stable`, `neutral` or `unstable`, by the criterion.
    pub verdict: Verdict,
    /// What decides.
    pub criterion: Criterion,
    /// What ranks the modes.
    pub measure: Measure,
    /// The least stable mode by the measure.
    pub least_stable: Option<LeastStable>,
    /// Modes unstable by the criterion.
    pub unstable_modes: usize,
    /// Modes with W > 0 (the aerodynamics alone).
    pub aerodynamically_unstable_modes: usize,
    /// Modes.
    pub modes: usize,
    /// The critical swirl nearest the case's, over the modes that have one.
    pub nearest_swirl_flip: Option<SwirlFlip>,
    /// The least stable mode's ND where it is the edge of the range
    /// computed (more ND beyond it may be less stable).
    pub range_edge: Option<i32>,
    /// The NDs where the CV model's verdict differs from the decision's
    /// model's; not given where the CV model was not run (`run --json`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cv_disagrees: Option<Vec<i32>>,
    /// Validity warnings fired: the decision is advisory.
    pub advisory: bool,
    /// With a `[sweep]`: the operating line beside the nominal point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operating_line: Option<OperatingLine>,
    /// With `--samples`: how often any mode is unstable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub samples: Option<SampledVerdict>,
    /// What would move the decision, each computed with its number
    /// ([`levers`]): the swirl, the input that matters most, the torsion
    /// centre and the clearance.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub levers: Vec<Lever>,
}

/// What a run has beside its nominal point: a `[sweep]`'s operating line
/// and the Monte Carlo's P(any mode unstable).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Beside {
    /// The operating line, with a `[sweep]`.
    pub operating_line: Option<OperatingLine>,
    /// P(any mode unstable), with `--samples`.
    pub samples: Option<SampledVerdict>,
    /// The levers the Monte Carlo gives (the input that matters most).
    pub levers: Vec<Lever>,
}

impl Beside {
    /// Of `case`'s `sweep` (the worst point: the one whose least stable
    /// mode has the largest W per unit amplitude squared) and Monte Carlo
    /// `u`, where run.
    pub fn of(case: &Case, sweep: Option<&crate::sweep::Sweep>, u: Option<&crate::uncertainty::Uncertainty>) -> Self {
        let amplitude = |i: usize| case.modes().get(i).map_or(1.0, |m| m.mode().amplitude());
        let operating_line = sweep.and_then(|sweep| {
            let ok: Vec<&crate::sweep::SweepPoint> = sweep.points.iter().filter(|p| p.error.is_none()).collect();
            let worst = ok
                .iter()
                .flat_map(|p| {
                    p.modes
                        .iter()
                        .enumerate()
                        .map(move |(i, m)| (p, m, m.work_per_cycle / (amplitude(i) * amplitude(i))))
                })
                .max_by(|a, b| a.2.total_cmp(&b.2))?;
            let (p, m, w) = worst;
            Some(OperatingLine {
                points: ok.len(),
                unstable_points: ok.iter().filter(|p| p.modes.iter().any(|m| m.verdict == Verdict::Unstable)).count(),
                worst_speed: p.speed,
                speed_unit: sweep.speed_unit.to_string(),
                worst_nd: m.nd,
                worst_work_per_amplitude_squared: w,
            })
        });
        let samples = u.map(|u| SampledVerdict {
            samples: u.samples - u.samples_rejected,
            p_any_unstable: u.p_any_unstable,
            interval95: u.p_any_unstable_interval95,
        });
        let levers = u.and_then(levers::sensitivity).into_iter().collect();
        Self { operating_line, samples, levers }
    }
}

/// The operating line of a `[sweep]` (W > 0 unstable: a sweep solves W).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingLine {
    /// Points evaluated (failed ones not counted).
    pub points: usize,
    /// Points with any mode unstable.
    pub unstable_points: usize,
    /// The worst point: its speed, in `speed_unit`.
    pub worst_speed: f64,
    /// `rpm` or `rad/s`.
    pub speed_unit: String,
    /// Its least stable mode's ND.
    pub worst_nd: i32,
    /// That mode's W per unit amplitude squared there.
    pub worst_work_per_amplitude_squared: f64,
}

/// P(any mode unstable) over the Monte Carlo samples, by the criterion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampledVerdict {
    /// Samples counted (those that left the model are not).
    pub samples: usize,
    /// The fraction with any mode unstable.
    pub p_any_unstable: f64,
    /// Its 95 % Wilson interval (at 0 of n, the upper end is the bound).
    pub interval95: (f64, f64),
}

/// The decision built one mode at a time (what a streamed run needs: no
/// mode is held after it is pushed).
#[derive(Debug, Clone)]
pub struct Builder<'c> {
    case: &'c Case,
    /// The modes ranked by each measure.
    ranking: Ranking,
    flip: Option<SwirlFlip>,
    /// The case's mean swirl, m/s, the flips are measured from.
    case_swirl: f64,
    nd_range: Option<(i32, i32)>,
    /// Up to three distinct NDs (enough to tell a range from a point).
    distinct: Vec<i32>,
    cv_disagrees: Option<Vec<i32>>,
    /// The model the modes were solved with (the levers' solves use it).
    barotropy: Barotropy,
    /// Every mode's critical swirls, while every mode of ND ≠ 0 has them.
    swirl_roots: Option<Vec<levers::SwirlRoots>>,
}

impl<'c> Builder<'c> {
    /// An empty decision on `case`.
    pub fn new(case: &'c Case) -> Self {
        Self {
            case,
            ranking: Ranking::default(),
            flip: None,
            case_swirl: if case.swirl().is_empty() {
                0.0
            } else {
                case.swirl().iter().sum::<f64>() / case.swirl().len() as f64
            },
            nd_range: None,
            distinct: Vec::new(),
            cv_disagrees: None,
            barotropy: case.barotropy(),
            swirl_roots: Some(Vec::new()),
        }
    }

    /// The decision on modes solved with `barotropy` (the case's own by
    /// default).
    pub fn with_barotropy(mut self, barotropy: Barotropy) -> Self {
        self.barotropy = barotropy;
        self
    }

    /// Adds mode `index` of the case, its row `m`, and the CV model's
    /// verdict of it where that was evaluated.
    pub fn push(&mut self, index: usize, m: &ModeRow, cv: Option<Verdict>) {
        let case = self.case;
        self.ranking.push(case, index, m);
        // The critical swirl nearest the case's mean swirl.
        let case_swirl = self.case_swirl;
        let nearest = m.critical_swirl.as_ref().and_then(|roots| {
            roots.iter().copied().min_by(|a, b| (a - case_swirl).abs().total_cmp(&(b - case_swirl).abs()))
        });
        if let Some(u) = nearest
            && self.flip.as_ref().is_none_or(|f| (u - case_swirl).abs() < (f.critical_swirl - case_swirl).abs())
        {
            self.flip = Some(SwirlFlip {
                nd: m.nd,
                frequency: m.frequency,
                critical_swirl: u,
                case_swirl,
                within_0_3_a_c: (u - case_swirl).abs() <= 0.3 * case.seal().a_c(),
            });
        }
        match (&mut self.swirl_roots, &m.critical_swirl) {
            (Some(list), Some(roots)) => list.push((index, m.nd, m.verdict, roots.clone())),
            (_, None) if m.nd != 0 => self.swirl_roots = None,
            _ => {}
        }
        self.nd_range = Some(self.nd_range.map_or((m.nd, m.nd), |(lo, hi)| (lo.min(m.nd), hi.max(m.nd))));
        if self.distinct.len() < 3 && !self.distinct.contains(&m.nd) {
            self.distinct.push(m.nd);
        }
        if let Some(v) = cv {
            let list = self.cv_disagrees.get_or_insert_with(Vec::new);
            if v != m.verdict {
                list.push(m.nd);
            }
        }
    }

    /// The decision.
    pub fn finish(self) -> Decision {
        let Ranked { criterion, measure, verdict, least_stable, unstable_modes, aerodynamically_unstable_modes, modes } =
            self.ranking.finish();
        // The edge of the ND range: the least stable mode at the largest
        // or smallest ND of three or more, not ND 0.
        let range_edge = least_stable.as_ref().map(|l| l.nd).filter(|&nd| {
            nd != 0 && self.distinct.len() >= 3 && self.nd_range.is_some_and(|(lo, hi)| nd == lo || nd == hi)
        });
        // The levers: the swirl (an aerodynamically unstable case), the
        // torsion centre and the clearance of the least stable mode.
        let mut found: Vec<Lever> = Vec::new();
        if let Some(roots) = &self.swirl_roots {
            found.extend(levers::swirl(self.case, self.barotropy, roots));
        }
        if let Some(l) = &least_stable {
            found.extend(levers::derivatives(self.case, self.barotropy, l.index, l.nd, measure, l.work_unit));
        }
        Decision {
            levers: found,
            verdict,
            criterion,
            measure,
            least_stable,
            unstable_modes,
            aerodynamically_unstable_modes,
            modes,
            nearest_swirl_flip: self.flip,
            range_edge,
            cv_disagrees: self.cv_disagrees,
            advisory: !self.case.warnings().is_empty(),
            operating_line: None,
            samples: None,
        }
    }
}

impl Decision {
    /// The decision on `run` of `case`, with the CV model's run `cv` where
    /// it was made (its modes in the same order).
    pub fn of(case: &Case, run: &RunResult, cv: Option<&RunResult>) -> Self {
        let mut b = Builder::new(case).with_barotropy(run.barotropy);
        let cv = cv.filter(|cv| cv.barotropy != run.barotropy);
        for (i, m) in run.modes.iter().enumerate() {
            b.push(i, m, cv.and_then(|cv| cv.modes.get(i)).map(|c| c.verdict));
        }
        b.finish()
    }

    /// The decision on `run` of `case`, with the CV model's run made here
    /// (unless `run` is the CV model's, or it fails).
    pub fn of_run(case: &Case, run: &RunResult) -> Self {
        let cv = (run.barotropy != seal_linear::Barotropy::Isentropic)
            .then(|| crate::evaluation::evaluate(case, seal_linear::Barotropy::Isentropic).ok())
            .flatten();
        Self::of(case, run, cv.as_ref())
    }

    /// The decision with what the run has beside the nominal point.
    pub fn beside(mut self, b: &Beside) -> Self {
        self.operating_line = b.operating_line.clone();
        self.samples = b.samples.clone();
        self.levers.extend(b.levers.iter().cloned());
        self
    }

    /// The decision in one line: the verdict and its criterion, the
    /// unstable modes, and the least stable mode by the measure.
    pub fn headline(&self) -> String {
        let mut o = self.verdict.name().to_uppercase();
        if self.criterion == Criterion::Net {
            let zs = self.least_stable.as_ref().and_then(|l| l.structural_damping);
            o += &format!(
                " with the structure's damping{} (net zeta = zeta + zeta_s decides)",
                zs.map_or_else(String::new, |z| format!(" zeta_s = {}", digits(z, 4)))
            );
        }
        o += &format!(": {} of {} modes unstable", self.unstable_modes, self.modes);
        if self.criterion == Criterion::Net && self.aerodynamically_unstable_modes != self.unstable_modes {
            o += &format!(" ({} aerodynamically, W > 0)", self.aerodynamically_unstable_modes);
        }
        if let Some(l) = &self.least_stable {
            o += &format!(
                "; least stable ND {} at {} Hz, {}",
                l.nd,
                digits(l.frequency, 3),
                least_measure(l, self.measure)
            );
        }
        if self.advisory {
            o += " [advisory: see the warnings]";
        }
        o
    }

    /// What else the decision knows, one line each: the nearest flip, the
    /// range edge, the CV model's differing verdicts.
    pub fn notes(&self) -> Vec<String> {
        let mut v = Vec::new();
        if let Some(f) = &self.nearest_swirl_flip {
            v.push(format!(
                "nearest flip: W of ND {} at {} Hz changes sign at a uniform swirl of {:+.1} m/s (the case's: {} m/s{})",
                f.nd,
                digits(f.frequency, 3),
                f.critical_swirl,
                digits(f.case_swirl, 1),
                if f.within_0_3_a_c { ", within 0.3 a_c of it" } else { "" }
            ));
        }
        if let Some(nd) = self.range_edge {
            v.push(format!(
                "the least stable mode, ND {nd}, is at the edge of the NDs computed: extend nodal_diameters beyond it"
            ));
        }
        if let Some(l) = &self.operating_line {
            v.push(format!(
                "over the operating line ([sweep]): {} of {} points unstable (W > 0); the worst at {} {}, ND {} with W/a^2 = {:+.4e} {} (the verdict above is the nominal point's)",
                l.unstable_points,
                l.points,
                digits(l.worst_speed, 1),
                l.speed_unit,
                l.worst_nd,
                l.worst_work_per_amplitude_squared,
                self.least_stable.as_ref().map_or("", |m| m.work_unit)
            ));
        }
        if let Some(s) = &self.samples {
            v.push(format!(
                "P(any mode unstable) over {} samples: {:.4} (95 % Wilson interval {:.4} to {:.4})",
                s.samples, s.p_any_unstable, s.interval95.0, s.interval95.1
            ));
        }
        if let Some(nds) = self.cv_disagrees.as_ref().filter(|v| !v.is_empty()) {
            let list: Vec<String> = nds.iter().map(i32::to_string).collect();
            v.push(format!("the CV model's verdict differs at ND {}", list.join(", ")));
        }
        v
    }
}

/// The least stable mode's measure in words: ζ's (with the net one), or W
/// per amplitude squared, with W at the case's amplitude beside it.
fn least_measure(l: &LeastStable, measure: Measure) -> String {
    let w = format!(
        "W/a^2 = {:+.5e} {} (W = {:+.4e} J at the case's amplitude)",
        l.work_per_amplitude_squared, l.work_unit, l.work_per_cycle
    );
    match (measure, l.damping_ratio, l.net_damping_ratio) {
        (Measure::NetDampingRatio, Some(z), Some(n)) => format!("net zeta = {n:+.4e} (zeta = {z:+.4e}); {w}"),
        (_, Some(z), _) => format!("zeta = {z:+.4e}; {w}"),
        _ => w,
    }
}
