//! The nonlinear check of a case (docs/theory.md §7): one mode of the case
//! integrated in time by the nonlinear cavity equations (seal-transient) at
//! one or more amplitudes, each against the linear W of the same mode: the
//! periodic state solved on collocation points in the phase ωt − ND φ (a
//! travelling wave; time alone at ND 0), any N, stepped or from the
//! drawing, a swirl per cavity, honeycomb cells. (The time-domain runs of
//! seal-transient, shooting for the same state, are its cross-check.)
//! `seal-flutter transient` parses its arguments, calls [`study`] and
//! renders the result ([`Study::to_text`], [`Study::document`],
//! [`Study::loop_chart`]).

use crate::case::Case;
use crate::documents::{TransientJson, TransientRunJson};
use crate::error::{UserError, flag_err, param_message};
use seal_linear::{Barotropy, LinearError, Mode, Options, Verdict};
use seal_transient::{Method, TransientSettings, simulate_wave};

/// The Ω range over which the nonlinear run's agreement with the linear W
/// was shown (docs/theory.md §7, §12); outside it the study warns.
pub const TRANSIENT_OMEGA_SHOWN: (f64, f64) = (0.05, 100.0);

/// One amplitude of a [`Study`].
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The modal amplitude (rad for a rotation).
    pub amplitude: f64,
    /// W of the nonlinear run, J.
    pub work_per_cycle: f64,
    /// The linear W of the same mode, J.
    pub work_per_cycle_linear: f64,
    /// The linear verdict.
    pub verdict_linear: Verdict,
    /// Periods integrated in all (start-up cycles, Newton's and the error
    /// estimate's).
    pub cycles: usize,
    /// Time steps per period.
    pub steps_per_period: usize,
    /// The periodicity residual of the periodic state (docs/theory.md §7).
    pub periodicity_residual: f64,
    /// Newton iterations on the period map.
    pub newton_iterations: usize,
    /// The discretisation error of W, J: from twice the steps (shooting) or
    /// half the collocation points (`None` where that run did not reach
    /// the tolerance).
    pub work_error_estimate: Option<f64>,
    /// How the periodic state was found.
    pub method: Method,
}

impl Run {
    /// W nonlinear / W linear; `None` where the linear W is neutral (0/0 at
    /// a torsion centre at the cavity midpoint), never NaN.
    pub fn ratio(&self) -> Option<f64> {
        (self.verdict_linear != Verdict::Neutral).then(|| self.work_per_cycle / self.work_per_cycle_linear)
    }
}

/// The nonlinear study of one mode of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The case file.
    pub source: String,
    /// The mode studied (its amplitude the case's).
    pub mode: Mode,
    /// The physics options of both the nonlinear and the linear W.
    pub options: Options,
    /// The cavity swirl, m/s per cavity.
    pub swirl: Vec<f64>,
    /// One run per amplitude, in the order given.
    pub runs: Vec<Run>,
    /// The p-V loop of cavity 1 over the last cycle of the largest
    /// amplitude: (volume per unit length m², pressure Pa).
    pub loop_pv: Vec<(f64, f64)>,
    /// The case's warnings and the study's own.
    pub warnings: Vec<String>,
}

/// Runs the nonlinear study of the case's first mode at nodal diameter `nd`
/// (named `--nd` in messages) and each of `amplitudes` (named `amplitude_label` in messages, e.g.
/// `--amplitudes`), with the physics `options` in both the nonlinear and the
/// linear W (`case.options()` for the case as it is);
/// `progress(run, cycle)` after every cycle of every run.
///
/// # Examples
/// ```
/// use seal_flutter::{case::Case, nonlinear};
/// // The default case at ND 0: at a small amplitude the nonlinear W is the
/// // linear one (docs/theory.md §7).
/// let case = Case::load(None).unwrap();
/// let s = nonlinear::study(&case, 0, &[1e-5], "--amplitude", case.options(), &|_, _| {}).unwrap();
/// let ratio = s.runs[0].ratio().unwrap();
/// assert!((ratio - 1.0).abs() < 1e-3, "{ratio}");
/// // ND 0 on a two-fin case is fine; an ND beyond the range is named.
/// let e = nonlinear::study(&case, 1 << 40, &[1e-5], "--amplitude", case.options(), &|_, _| {});
/// assert!(e.unwrap_err().to_string().starts_with("--nd = "));
/// ```
///
/// # Errors
/// A case of another barotropy than HO (the nonlinear equations are the
/// HO ones), an ND out of range (≠ 0 with honeycomb cells of unknown land
/// speed), an amplitude out of range, or a run that fails.
pub fn study(
    case: &Case,
    nd: i64,
    amplitudes: &[f64],
    amplitude_label: &str,
    options: Options,
    progress: &dyn Fn(usize, usize),
) -> Result<Study, UserError> {
    if case.barotropy() != Barotropy::HigherOrder {
        return Err(UserError::new(format!(
            "{}: [model] barotropy = {}: the nonlinear run integrates the higher-order equations only (docs/theory.md section 7); set barotropy = \"ho\" (or remove [model] barotropy) to compare it with the linear HO model",
            case.source(),
            case.barotropy().name()
        )));
    }
    let nd = crate::case::nodal_diameter("--nd", nd).map_err(UserError::new)?;
    // Honeycomb cells (docs/theory.md §15) at ND != 0 see their land's
    // frequency: the land's speed must be known.
    if nd != 0 && case.seal().geometry().honeycomb().is_some_and(|h| h.land_speed().is_none()) {
        return Err(UserError::new(format!(
            "--nd = {nd} is out of range for {}: [honeycomb] land_speed is not known (a given [swirl], or interlocking fins) and at ND != 0 the cells see their land's frequency: give land_speed (m/s relative to the vibrating part), or use --nd 0",
            case.source()
        )));
    }
    let Some(base) = case.modes().first() else {
        return Err(UserError::new(format!("{}: the case has no mode", case.source())));
    };
    if amplitudes.is_empty() {
        return Err(UserError::new(format!("{amplitude_label} needs at least one value")));
    }
    let settings = TransientSettings {
        exit_temperature: options.exit_temperature,
        throughflow_momentum: options.throughflow_momentum,
        ..TransientSettings::default()
    };
    // Every amplitude is checked before the first run starts.
    let modes = amplitudes
        .iter()
        .map(|&amp| {
            base.mode().with_nodal_diameter(nd).with_amplitude(amp).map_err(|e| match e {
                LinearError::Param(p) if p.name == "amplitude" => UserError::new(param_message(amplitude_label, &p)),
                other => flag_err(other),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let omega = case.seal().omegas(base.mode().omega()).into_iter().fold(0.0, f64::max);
    let mut runs: Vec<Run> = Vec::new();
    let mut loop_pv = Vec::new();
    for (k, (&amp, mode)) in amplitudes.iter().zip(&modes).enumerate() {
        let fail = |e: seal_transient::TransientError| {
            UserError::new(format!("{}: ND {nd}, amplitude {amp:e}: {e}", case.source()))
        };
        // The linear W first: a mode it cannot solve (a frozen wave, where
        // the swirl carries the pattern at the wave speed) is refused at
        // once instead of after the whole nonlinear run.
        let lin = case.seal().evaluate(mode, Barotropy::HigherOrder, options).map_err(flag_err)?;
        // The drawing's gaps follow the clearances nonlinearly,
        // H_j(c_j(t)) = C_d(c) μ(c) c with c = c_j + s/(dH/dc)_j.
        let drawn_law = case.drawing().map(|d| {
            move |j: usize, s: f64| {
                let f = d.fins.get(j)?;
                d.effective_gap_at(j, f.clearance + s / f.gap_sensitivity())
            }
        });
        let drawn_law = drawn_law.as_ref().map(|l| l as &seal_transient::GapLaw<'_>);
        // The periodic state on collocation points in the phase ωt − ND φ
        // (at ND 0, time), any N, cells included.
        let nl = simulate_wave(case.seal(), mode, &settings, drawn_law).map_err(fail)?;
        progress(k, nl.cycles);
        if loop_pv.is_empty() || amp >= runs.iter().map(|r| r.amplitude).fold(0.0, f64::max) {
            loop_pv = nl.last_cycle.iter().map(|&(_, p, v)| (v, p)).collect();
        }
        runs.push(Run {
            amplitude: amp,
            work_per_cycle: nl.work_per_cycle,
            work_per_cycle_linear: lin.work_per_cycle,
            verdict_linear: lin.verdict,
            cycles: nl.cycles,
            steps_per_period: nl.steps_per_period,
            periodicity_residual: nl.periodicity_residual,
            newton_iterations: nl.newton_iterations,
            work_error_estimate: Some(nl.error_estimate).filter(|e| e.is_finite()),
            method: nl.method,
        });
    }
    let mut warnings = case.warnings().to_vec();
    if !(TRANSIENT_OMEGA_SHOWN.0..=TRANSIENT_OMEGA_SHOWN.1).contains(&omega) {
        warnings.push(format!(
            "Omega = {omega:.4} is outside {}..{}, where the nonlinear run's agreement with the linear W was shown (docs/theory.md section 12)",
            TRANSIENT_OMEGA_SHOWN.0, TRANSIENT_OMEGA_SHOWN.1
        ));
    }
    Ok(Study {
        source: case.source().to_owned(),
        mode: base.mode().with_nodal_diameter(nd),
        options,
        swirl: case.swirl().to_vec(),
        runs,
        loop_pv,
        warnings,
    })
}

impl Study {
    /// The table a terminal reads: one row per amplitude.
    pub fn to_text(&self) -> String {
        let m = &self.mode;
        let shape = m.torsion_centre().map_or_else(|| "general mode shape".to_owned(), |r| format!("r = {r:e} m"));
        let mut t = format!(
            "nonlinear time-domain run (docs/theory.md section 7): {}, ND {}, {} Hz, {shape}\n",
            self.source,
            m.nodal_diameter(),
            seal_flow::param::show(m.frequency()),
        );
        t += &format!(
            "  {:>10} {:>15} {:>15} {:>13} {:>7} {:>6} {:>9} {:>10}\n",
            "amplitude", "W nonlinear (J)", "W linear (J)", "ratio", "periods", "Newton", "residual", "W err (J)"
        );
        for r in &self.runs {
            let ratio = r.ratio().map_or_else(|| "- (neutral)".to_owned(), |x| format!("{x:.10}"));
            t += &format!(
                "  {:>10.3e} {:>+15.8e} {:>+15.8e} {ratio:>13} {:>7} {:>6} {:>9.1e} {:>10}\n",
                r.amplitude,
                r.work_per_cycle,
                r.work_per_cycle_linear,
                r.cycles,
                r.newton_iterations,
                r.periodicity_residual,
                r.work_error_estimate.map_or_else(|| "-".to_owned(), |e| format!("{e:.1e}"))
            );
        }
        match self.runs.first() {
            Some(r) if r.method == Method::Collocation => {
                t += &format!(
                    "  the periodic state on {} collocation points per period in the phase wt - ND phi (Newton on the collocation equations; periods 0: nothing integrated); W err: the change of W on {} points (docs/theory.md section 7)\n",
                    r.steps_per_period,
                    r.steps_per_period / 2 + 1
                );
            }
            Some(r) => {
                t += &format!(
                    "  the periodic state by shooting (Newton on the period map), {} RK4 steps per period; W err: the time-integration error of W from {} steps (docs/theory.md section 7)\n",
                    r.steps_per_period,
                    2 * r.steps_per_period
                );
            }
            None => {}
        }
        t
    }

    /// The `--json` document.
    pub fn document(&self) -> TransientJson {
        TransientJson {
            case: self.source.clone(),
            nd: self.mode.nodal_diameter(),
            frequency: self.mode.frequency(),
            torsion_centre: self.mode.torsion_centre(),
            exit_temperature: self.options.exit_temperature,
            throughflow_momentum: self.options.throughflow_momentum,
            swirl: self.swirl.clone(),
            runs: self
                .runs
                .iter()
                .map(|r| TransientRunJson {
                    amplitude: r.amplitude,
                    work_per_cycle: r.work_per_cycle,
                    work_per_cycle_linear: r.work_per_cycle_linear,
                    ratio: r.ratio(),
                    verdict_linear: r.verdict_linear.name(),
                    cycles: r.cycles,
                    steps_per_period: r.steps_per_period,
                    periodicity_residual: r.periodicity_residual,
                    newton_iterations: r.newton_iterations,
                    work_error_estimate: r.work_error_estimate,
                    method: r.method.name(),
                })
                .collect(),
            warnings: self.warnings.clone(),
        }
    }

    /// The cavity p-V loop of the last cycle (largest amplitude) as SVG.
    ///
    /// # Errors
    /// A [`UserError`] if the chart cannot be drawn.
    #[cfg(feature = "report")]
    pub fn loop_chart(&self) -> Result<String, UserError> {
        let (vx, px): (Vec<f64>, Vec<f64>) = self.loop_pv.iter().copied().unzip();
        let span = |v: &[f64]| {
            let (lo, hi) =
                (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max));
            let pad = 0.05 * (hi - lo).max(hi.abs() * 1e-12);
            (lo - pad, hi + pad)
        };
        let chart = crate::plot::Chart::new(
            format!(
                "cavity p-V loop (cavity 1), last cycle, ND {} (clockwise: the gas does work)",
                self.mode.nodal_diameter()
            ),
            "cavity volume per unit length (m^2)",
            "cavity pressure (Pa)",
            span(&vx),
            span(&px),
        );
        let mut pts = self.loop_pv.clone();
        if let Some(&first) = pts.first() {
            pts.push(first);
        }
        Ok(crate::plot::line_chart(&chart, &[crate::plot::Series::solid("nonlinear HO", pts)])?)
    }
}
