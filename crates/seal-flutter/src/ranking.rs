//! Which mode is least stable, and by what: the criterion (aerodynamic, or
//! net of the structure's own damping where every mode gives ζ_s), the
//! amplitude-free measure the modes are ranked by (net ζ, ζ, or W per unit
//! amplitude squared) and the count of unstable modes (docs/theory.md §5).
//! The [`crate::decision`] is built on it; the Monte Carlo's tornado
//! follows its least stable mode.

use crate::case::Case;
use crate::evaluation::{ModeRow, RunResult};
use seal_linear::Verdict;
use serde::Serialize;

/// What decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// W > 0 (the gas feeds the vibration) is unstable.
    Aerodynamic,
    /// ζ + ζ_s < 0 is unstable: every mode has a modal inertia (or mass)
    /// and the structure's damping ratio ζ_s.
    Net,
}

/// The amplitude-free measure the least stable mode is ranked by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The net damping ratio ζ + ζ_s (smallest least stable).
    NetDampingRatio,
    /// The aerodynamic damping ratio ζ (smallest least stable).
    DampingRatio,
    /// W per unit modal amplitude squared (largest least stable).
    WorkPerAmplitudeSquared,
}

impl Measure {
    /// The measure's name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Measure::NetDampingRatio => "net zeta",
            Measure::DampingRatio => "zeta",
            Measure::WorkPerAmplitudeSquared => "W per amplitude^2",
        }
    }
}

/// The least stable mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LeastStable {
    /// Its place among the case's modes (0-based).
    pub index: usize,
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// W at the case's amplitude, J.
    pub work_per_cycle: f64,
    /// W per unit amplitude squared, in `work_unit`.
    pub work_per_amplitude_squared: f64,
    /// `J/rad^2` for a rotation, `J per unit amplitude^2` otherwise.
    pub work_unit: &'static str,
    /// ζ, with a modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// ζ + ζ_s, with the structure's damping.
    pub net_damping_ratio: Option<f64>,
    /// ζ_s, when given.
    pub structural_damping: Option<f64>,
    /// The logarithmic decrement of ζ.
    pub log_decrement: Option<f64>,
    /// Its aerodynamic verdict.
    pub aerodynamic_verdict: Verdict,
}

/// The modes ranked as they pass, by every measure at once: the least
/// stable by each (the first where equal), and the unstable counts.
#[derive(Debug, Clone)]
pub(crate) struct Ranking {
    modes: usize,
    all_net: bool,
    all_zeta: bool,
    aero_unstable: usize,
    net_unstable: usize,
    /// The least stable by each measure, with its key.
    by_net: Option<(f64, LeastStable, Verdict)>,
    by_zeta: Option<(f64, LeastStable, Verdict)>,
    by_work: Option<(f64, LeastStable, Verdict)>,
}

impl Default for Ranking {
    fn default() -> Self {
        Self {
            modes: 0,
            all_net: true,
            all_zeta: true,
            aero_unstable: 0,
            net_unstable: 0,
            by_net: None,
            by_zeta: None,
            by_work: None,
        }
    }
}

/// What the ranking decides.
pub(crate) struct Ranked {
    pub(crate) criterion: Criterion,
    pub(crate) measure: Measure,
    /// By the criterion: unstable when any mode is, else the least stable
    /// mode's verdict (neutral without modes).
    pub(crate) verdict: Verdict,
    pub(crate) least_stable: Option<LeastStable>,
    pub(crate) unstable_modes: usize,
    pub(crate) aerodynamically_unstable_modes: usize,
    pub(crate) modes: usize,
}

impl Ranking {
    /// Adds mode `index` of `case`, its row `m`.
    pub(crate) fn push(&mut self, case: &Case, index: usize, m: &ModeRow) {
        self.modes += 1;
        let amplitude = case.modes().get(index).map_or(1.0, |md| md.mode().amplitude());
        let per_amp2 = m.work_per_cycle / (amplitude * amplitude);
        let least = LeastStable {
            index,
            nd: m.nd,
            frequency: m.frequency,
            work_per_cycle: m.work_per_cycle,
            work_per_amplitude_squared: per_amp2,
            work_unit: if case.rotations() { "J/rad^2" } else { "J per unit amplitude^2" },
            damping_ratio: m.damping_ratio,
            net_damping_ratio: m.net_damping_ratio(),
            structural_damping: m.structural_damping,
            log_decrement: m.log_decrement(),
            aerodynamic_verdict: m.verdict,
        };
        let net_verdict = m.net_verdict().unwrap_or(m.verdict);
        self.aero_unstable += usize::from(m.verdict == Verdict::Unstable);
        self.net_unstable += usize::from(net_verdict == Verdict::Unstable);
        // Keep the smallest key of each measure (the first where equal).
        let keep = |slot: &mut Option<(f64, LeastStable, Verdict)>, key: f64, v: Verdict| {
            if slot.as_ref().is_none_or(|(k, _, _)| key < *k) {
                *slot = Some((key, least.clone(), v));
            }
        };
        match m.net_damping_ratio() {
            Some(n) => keep(&mut self.by_net, n, net_verdict),
            None => self.all_net = false,
        }
        match m.damping_ratio {
            Some(z) => keep(&mut self.by_zeta, z, m.verdict),
            None => self.all_zeta = false,
        }
        keep(&mut self.by_work, -per_amp2, m.verdict);
    }

    /// The criterion: net where every mode has ζ + ζ_s, else aerodynamic,
    /// ranked by ζ where every mode has it, else by W per amplitude².
    pub(crate) fn finish(self) -> Ranked {
        let any = self.modes > 0;
        let (criterion, measure, chosen, unstable_modes) = if any && self.all_net {
            (Criterion::Net, Measure::NetDampingRatio, self.by_net, self.net_unstable)
        } else if any && self.all_zeta {
            (Criterion::Aerodynamic, Measure::DampingRatio, self.by_zeta, self.aero_unstable)
        } else {
            (Criterion::Aerodynamic, Measure::WorkPerAmplitudeSquared, self.by_work, self.aero_unstable)
        };
        let verdict = match &chosen {
            _ if unstable_modes > 0 => Verdict::Unstable,
            Some((_, _, v)) => *v,
            None => Verdict::Neutral,
        };
        Ranked {
            criterion,
            measure,
            verdict,
            least_stable: chosen.map(|(_, l, _)| l),
            unstable_modes,
            aerodynamically_unstable_modes: self.aero_unstable,
            modes: self.modes,
        }
    }
}

/// The least stable mode of `run` of `case` by the decision's measure
/// (what the decision's `least_stable` is, without its levers' solves).
pub fn least_stable(case: &Case, run: &RunResult) -> Option<LeastStable> {
    let mut r = Ranking::default();
    for (i, m) in run.modes.iter().enumerate() {
        r.push(case, i, m);
    }
    r.finish().least_stable
}
