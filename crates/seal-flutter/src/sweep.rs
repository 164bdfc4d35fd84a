//! Operating lines (`[sweep]`): a seal evaluated point by point along a
//! speed line, with the operating point, the clearances and the swirl
//! changing with speed and, from a Campbell table, a frequency per ND and
//! point.
//!
//! ```toml
//! [sweep]
//! speed_unit = "rpm"                     # "rpm" | "rad/s"
//! speed = [3000.0, 6000.0, 9000.0]
//! p0 = [1.5e5, 2.0e5, 2.6e5]             # Pa, optional, one per point (also pe, t0)
//! clearance_factor = [1.1, 1.0, 0.9]     # multiplies every gap, optional
//! swirl = [20.0, 40.0, 60.0]             # m/s uniform cavity swirl, optional
//! campbell = [{ nd = 2, frequency = [2400.0, 2420.0, 2450.0] },
//!             { nd = 4, frequency = [2500.0, 2530.0, 2580.0] }]   # Hz per point, optional
//! ```
//!
//! Without a Campbell table each point keeps the case's modes. With one,
//! the modes are the `[mode]` section's (torsion centre, amplitude, inertia)
//! at each listed ND with that point's frequency, and every ND of
//! `nodal_diameters` must be listed.

pub use crate::case::{CampbellLine, SpeedUnit, SweepSection};
use crate::case::{CaseFile, Edit};
use crate::error::UserError;
use crate::evaluation;
use crate::output::digits;
use seal_linear::Verdict;
use serde::Serialize;

impl SpeedUnit {
    /// The unit as written in case files and output.
    pub fn name(self) -> &'static str {
        match self {
            SpeedUnit::Rpm => "rpm",
            SpeedUnit::RadPerSecond => "rad/s",
        }
    }

    /// Revolutions per second per unit of speed: the engine-order frequency
    /// of order 1, Hz per unit.
    pub fn hz_per_unit(self) -> f64 {
        match self {
            SpeedUnit::Rpm => 1.0 / 60.0,
            SpeedUnit::RadPerSecond => 1.0 / (2.0 * std::f64::consts::PI),
        }
    }
}

impl std::fmt::Display for SpeedUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One mode at one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepMode {
    /// Nodal diameter.
    pub nd: i32,
    /// Frequency, Hz.
    pub frequency: f64,
    /// Work per cycle, J.
    pub work_per_cycle: f64,
    /// Verdict.
    pub verdict: Verdict,
}

/// One point of the sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Speed, in `speed_unit`.
    pub speed: f64,
    /// Every mode, or the error that stopped this point.
    pub modes: Vec<SweepMode>,
    /// The one-line error, when the point failed.
    pub error: Option<String>,
    /// The point's validity warnings (inputs outside the model's
    /// assumptions at this point, docs/theory.md §12).
    pub warnings: Vec<String>,
    /// The point's cavity sound speed a_c (m/s), mean cavity swirl U
    /// relative to the vibrating part (m/s) and seal radius R (m), for the
    /// Campbell chart's acoustic lines f = ND (a_c + U)/(2πR) (St_f = 1,
    /// docs/theory.md §9); not part of the JSON.
    #[serde(skip)]
    pub acoustic: Option<(f64, f64, f64)>,
}

/// A speed where a mode's verdict flips, by linear interpolation of W.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flip {
    /// Nodal diameter.
    pub nd: i32,
    /// The interpolated speed where W = 0, in `speed_unit`.
    pub speed: f64,
    /// The spacing of the two points that bracket it (the resolution of
    /// the interpolation), in `speed_unit`.
    pub spacing: f64,
    /// "stable -> unstable" or "unstable -> stable" with increasing speed.
    pub change: &'static str,
}

/// The whole sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    /// The unit of the speeds.
    pub speed_unit: SpeedUnit,
    /// Every point.
    pub points: Vec<SweepPoint>,
    /// Every verdict flip.
    pub flips: Vec<Flip>,
}

/// Checks the `[sweep]` of `file` (named `source`) without evaluating it:
/// what [`evaluate`] refuses, found when the case is loaded.
///
/// # Errors
/// One line naming `[sweep]` and the field: lists of the wrong length, a
/// Campbell table missing an ND, speeds not increasing.
pub fn check(file: &CaseFile, sweep: &SweepSection, source: &str) -> Result<(), UserError> {
    crate::case::check_sweep(file, sweep, source)
}

/// Evaluates the sweep of `file` (named `source`).
///
/// # Errors
/// One line naming `[sweep]` and the field: an unknown unit, lists of the
/// wrong length, a Campbell table missing an ND, speeds not increasing.
pub fn evaluate(file: &CaseFile, sweep: &SweepSection, source: &str) -> Result<Sweep, UserError> {
    check(file, sweep, source)?;
    let n = sweep.speed.len();
    let mut nominal = file.clone();
    nominal.sweep = None;
    // The nominal case edited per point; a nominal file that is not a valid
    // case by itself (its values only placeholders for the sweep's) is
    // edited as a file instead, with the same result.
    let nominal_case = nominal.validate(source).ok();
    let points: Vec<SweepPoint> = (0..n)
        .map(|i| {
            let mut edits = Vec::new();
            if let Some(v) = &sweep.p0 {
                edits.push(Edit::P0(v[i]));
            }
            if let Some(v) = &sweep.pe {
                edits.push(Edit::Pe(v[i]));
            }
            if let Some(v) = &sweep.t0 {
                edits.push(Edit::T0(v[i]));
            }
            if let Some(v) = &sweep.clearance_factor {
                edits.push(Edit::GapFactor(v[i]));
            }
            if let Some(v) = &sweep.swirl {
                edits.push(Edit::UniformSwirl(v[i]));
            }
            if let Some(c) = &sweep.campbell {
                // Per ND its own frequency: one mode per line.
                edits.push(Edit::Campbell(c.iter().map(|l| (l.nd, l.frequency[i])).collect()));
            }
            let case = match &nominal_case {
                Some(c) => c.edited(&edits),
                None => nominal.validate_edited(source, &edits),
            };
            let result = case.and_then(|case| {
                let u = case.swirl().iter().sum::<f64>() / case.swirl().len().max(1) as f64;
                let acoustic = (case.seal().a_c(), u, case.seal().radius());
                evaluation::evaluate(&case, case.barotropy()).map(|r| (r, acoustic, case.warnings().to_vec()))
            });
            match result {
                Ok((r, acoustic, warnings)) => SweepPoint {
                    speed: sweep.speed[i],
                    modes: r
                        .modes
                        .iter()
                        .map(|m| SweepMode {
                            nd: m.nd,
                            frequency: m.frequency,
                            work_per_cycle: m.work_per_cycle,
                            verdict: m.verdict,
                        })
                        .collect(),
                    error: None,
                    warnings,
                    acoustic: Some(acoustic),
                },
                Err(e) => SweepPoint {
                    speed: sweep.speed[i],
                    modes: Vec::new(),
                    error: Some(name_sweep_field(&e.to_string(), sweep, i)),
                    warnings: Vec::new(),
                    acoustic: None,
                },
            }
        })
        .collect();
    let mut flips = Vec::new();
    for pair in points.windows(2) {
        for a in &pair[0].modes {
            let Some(b) = pair[1].modes.iter().find(|m| m.nd == a.nd) else { continue };
            let (ua, ub) = (a.verdict == Verdict::Unstable, b.verdict == Verdict::Unstable);
            if ua != ub {
                let (wa, wb) = (a.work_per_cycle, b.work_per_cycle);
                let t = if wa != wb { wa / (wa - wb) } else { 0.5 };
                flips.push(Flip {
                    nd: a.nd,
                    speed: pair[0].speed + t.clamp(0.0, 1.0) * (pair[1].speed - pair[0].speed),
                    spacing: pair[1].speed - pair[0].speed,
                    change: if ub { "stable -> unstable" } else { "unstable -> stable" },
                });
            }
        }
    }
    Ok(Sweep { speed_unit: sweep.speed_unit, points, flips })
}

/// A point's error with the case field it names replaced by the `[sweep]`
/// list entry the value came from (`[operating] pe` → `[sweep] pe[3]`,
/// 1-based like the points), so the message names what the user wrote.
fn name_sweep_field(msg: &str, sweep: &SweepSection, i: usize) -> String {
    let k = i + 1;
    let mut out = msg.to_owned();
    let overridden = [
        ("[operating] p0", "p0", sweep.p0.is_some()),
        ("[operating] pe", "pe", sweep.pe.is_some()),
        ("[operating] t0", "t0", sweep.t0.is_some()),
        ("[swirl] cavity", "swirl", sweep.swirl.is_some()),
    ];
    for (field, list, given) in overridden {
        if given {
            out = out.replace(field, &format!("[sweep] {list}[{k}]"));
        }
    }
    // With a Campbell table each line became a [[modes]] entry of its own.
    for (e, line) in sweep.campbell.as_deref().unwrap_or_default().iter().enumerate().rev() {
        let entry = format!("[[modes]] entry {}", e + 1);
        out = out.replace(&format!("{entry} frequency"), &format!("[sweep] campbell ND {} frequency[{k}]", line.nd));
        out = out.replace(&entry, &format!("[sweep] campbell ND {} (with [mode])", line.nd));
    }
    // The bound a range names ("below p0 = 50000 Pa") came from the sweep too.
    if sweep.p0.is_some() {
        out = out.replace("below p0 = ", &format!("below [sweep] p0[{k}] = "));
    }
    if sweep.clearance_factor.is_some() {
        for field in ["[geometry] gaps", "[geometry] gap_inlet", "[geometry] gap_exit", "[geometry] clearances"] {
            out = out.replace(field, &format!("{field} times [sweep] clearance_factor[{k}]"));
        }
    }
    format!("point {k}: {out}")
}

/// The number of points that failed, as the error the command exits with
/// after printing every row (like `screen`).
///
/// # Errors
/// When at least one point failed.
pub fn check_points(s: &Sweep) -> Result<(), UserError> {
    let failed: Vec<&SweepPoint> = s.points.iter().filter(|p| p.error.is_some()).collect();
    match failed.first() {
        None => Ok(()),
        Some(first) => Err(UserError::new(format!(
            "{} of {} [sweep] points failed (see their rows); the first: {}",
            failed.len(),
            s.points.len(),
            first.error.as_deref().unwrap_or_default()
        ))),
    }
}

/// Where an engine order's frequency crosses a mode's on the operating
/// line (the resonances of a Campbell chart), by linear interpolation
/// between the two points that bracket it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// The interpolated speed, in the sweep's unit.
    pub speed: f64,
    /// The spacing of the two points that bracket it (the interpolation's
    /// resolution), in the sweep's unit.
    pub spacing: f64,
    /// The engine order k: f = k × speed × (revolutions per second per unit).
    pub engine_order: u32,
    /// The mode's nodal diameter.
    pub nd: i32,
    /// The frequency there, Hz.
    pub frequency: f64,
    /// W there (interpolated), J per cycle.
    pub work_per_cycle: f64,
    /// Whether W > 0 there.
    pub unstable: bool,
}

/// The engine orders above this are not searched for crossings.
pub const MAX_ENGINE_ORDER: u32 = 200;

/// Every engine-order crossing of every mode along `s`, by speed.
pub fn crossings(s: &Sweep) -> Vec<Crossing> {
    let e = s.speed_unit.hz_per_unit();
    let mut out = Vec::new();
    for pair in s.points.windows(2) {
        let (sa, sb) = (pair[0].speed, pair[1].speed);
        if sa <= 0.0 {
            continue;
        }
        for a in &pair[0].modes {
            let Some(b) = pair[1].modes.iter().find(|m| m.nd == a.nd) else { continue };
            // The orders k with f = k e s between the two points.
            let (ka, kb) = (a.frequency / (e * sa), b.frequency / (e * sb));
            let (lo, hi) = (ka.min(kb), ka.max(kb));
            let first = lo.floor() as i64 + 1;
            let last = (hi.floor() as i64).min(i64::from(MAX_ENGINE_ORDER));
            for k in first.max(1)..=last {
                let kf = k as f64;
                let (ga, gb) = (a.frequency - kf * e * sa, b.frequency - kf * e * sb);
                let t = if ga != gb { (ga / (ga - gb)).clamp(0.0, 1.0) } else { 0.5 };
                let work = a.work_per_cycle + t * (b.work_per_cycle - a.work_per_cycle);
                out.push(Crossing {
                    speed: sa + t * (sb - sa),
                    spacing: sb - sa,
                    engine_order: u32::try_from(k).unwrap_or(u32::MAX),
                    nd: a.nd,
                    frequency: a.frequency + t * (b.frequency - a.frequency),
                    work_per_cycle: work,
                    unstable: work > 0.0,
                });
            }
        }
    }
    out.sort_by(|x, y| x.speed.total_cmp(&y.speed).then(x.nd.cmp(&y.nd)));
    out
}

/// Modes per block of the sweep's text table (12 + 14 columns each: six
/// fit 100 columns).
const SWEEP_TEXT_MODES: usize = 6;

/// The sweep section of the text report: W per (point, ND), six modes per
/// block, and the flips.
pub fn to_text(s: &Sweep) -> String {
    let mut o = format!("\noperating line ({} points), W (J) per mode; * unstable\n", s.points.len());
    let nds: Vec<i32> =
        s.points.iter().find(|p| !p.modes.is_empty()).map_or_else(Vec::new, |p| p.modes.iter().map(|m| m.nd).collect());
    // Six modes per block keep every line within 100 columns.
    // (One empty block when no point has modes: the speeds alone.)
    let starts: Vec<usize> = (0..nds.len().max(1)).step_by(SWEEP_TEXT_MODES).collect();
    let blocks = starts.into_iter().map(|i| i.min(nds.len())..(i + SWEEP_TEXT_MODES).min(nds.len()));
    for (b, range) in blocks.enumerate() {
        if b > 0 {
            o += "\n";
        }
        o += &format!("  {:>10}", format!("speed ({})", s.speed_unit));
        for nd in &nds[range.clone()] {
            o += &format!(" {:>13}", format!("ND {nd}"));
        }
        o += "\n";
        for p in &s.points {
            let mut line = format!("  {:>10}", digits(p.speed, 1));
            match &p.error {
                Some(e) if b == 0 => line += &format!(" error: {e}"),
                Some(_) => line += " error (above)",
                None => {
                    for m in p.modes.get(range.clone()).unwrap_or_default() {
                        let star = if m.verdict == Verdict::Unstable { "*" } else { " " };
                        line += &format!(" {:>+12.4e}{star}", m.work_per_cycle);
                    }
                }
            }
            o += line.trim_end();
            o += "\n";
        }
    }
    // Each point's warnings, under the table (the numbers they qualify).
    for p in s.points.iter().filter(|p| !p.warnings.is_empty()) {
        for w in &p.warnings {
            o += &crate::output::wrap(
                &format!("warning at {} {}: {w}", digits(p.speed, 1), s.speed_unit),
                crate::output::TEXT_COLUMNS,
                2,
            );
        }
    }
    if s.flips.is_empty() {
        o += "  no verdict changes along the line\n";
    }
    for f in &s.flips {
        // Honest digits: the interpolated speed to the points' spacing.
        o += &format!(
            "  ND {}: {} at about {} {u} (± {} {u}, half the spacing of the points)\n",
            f.nd,
            f.change,
            crate::output::to_spacing(f.speed, f.spacing),
            crate::output::half_spacing(f.spacing),
            u = s.speed_unit
        );
    }
    o
}
