//! `seal-flutter transient`: its arguments and its rendering.

use crate::case::Case;
use crate::cli::{PhysicsFlags, linear_err};
use crate::error::{UserError, param_message};
use crate::output::{check_outputs, emit, write_atomic};
use clap::Args;
use seal_flow::param::show;
use seal_linear::{Barotropy, LinearError};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// `transient`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TransientArgs {
    /// Case file (two fins at any ND, N fins at ND 0; - reads TOML from standard input); the embedded default when omitted.
    pub case: Option<PathBuf>,
    /// Nodal diameter (signed integer, |ND| <= 100000; N fins: 0).
    #[arg(long)]
    pub nd: i64,
    /// Rotation amplitude, rad (default: the case's).
    #[arg(long, conflicts_with = "amplitudes")]
    pub amplitude: Option<f64>,
    /// Several amplitudes, rad, comma-separated (e.g. 1e-4,3e-5,1e-5).
    #[arg(long, value_delimiter = ',')]
    pub amplitudes: Option<Vec<f64>>,
    /// The physics options (also in the linear W), added to the case's.
    #[command(flatten)]
    pub physics: PhysicsFlags,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
    /// Write the cavity p-V loop of the last cycle (largest amplitude) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
}

/// The Ω range over which the nonlinear run's agreement with the linear W
/// was shown (docs/theory.md §7, §12); outside it `transient` warns.
pub const TRANSIENT_OMEGA_SHOWN: (f64, f64) = (0.05, 100.0);

pub(super) fn cmd_transient(a: &TransientArgs, out: &mut dyn Write) -> Result<(), UserError> {
    use seal_linear::Verdict;
    use seal_transient::{TransientSettings, simulate_multi, simulate_with_progress};
    let case = match a.case.as_deref() {
        Some(p) if p.as_os_str() == "-" => Case::from_stdin()?,
        other => Case::load(other)?,
    };
    // The nonlinear equations are the higher-order (non-barotropic) ones:
    // a case of another model has no nonlinear twin here.
    if case.barotropy != Barotropy::HigherOrder {
        return Err(UserError::new(format!(
            "{}: [model] barotropy = {}: the nonlinear run integrates the higher-order equations only (docs/theory.md section 7); set barotropy = \"ho\" (or remove [model] barotropy) to compare it with the linear HO model",
            case.source,
            case.barotropy.name()
        )));
    }
    if !(-crate::case::MAX_ND..=crate::case::MAX_ND).contains(&a.nd) {
        return Err(UserError::new(format!(
            "--nd = {} is out of range: must be an integer with |nd| <= {}",
            a.nd,
            crate::case::MAX_ND
        )));
    }
    let nd = i32::try_from(a.nd).unwrap_or_default();
    if case.seal.fins() > 2 && nd != 0 {
        return Err(UserError::new(format!(
            "--nd = {nd} is out of range for {} (N fins): the chained N-fin cavities run at ND 0 only",
            case.source
        )));
    }
    if let Some(path) = &a.svg {
        let inputs: Vec<(&str, &std::path::Path)> = a.case.iter().map(|c| ("case file", c.as_path())).collect();
        check_outputs(&[("--svg", path.as_path())], &inputs)?;
    }
    if case.drawing.is_some() && case.seal.fins() == 2 && !case.rotations {
        return Err(UserError::new(format!(
            "{}: transient of two fins from the drawing takes a rigid rotation ([mode] or [[modes]] torsion_centre), not a general shape",
            case.source
        )));
    }
    let Some(base) = case.modes.first().cloned() else {
        return Err(UserError::new(format!("{}: the case has no mode", case.source)));
    };
    let amps = match (&a.amplitudes, a.amplitude) {
        (Some(v), None) => v.clone(),
        (None, Some(x)) => vec![x],
        _ => vec![base.amplitude()],
    };
    if amps.is_empty() {
        return Err(UserError::new("--amplitudes needs at least one value"));
    }
    let opts = a.physics.options(case.options);
    let settings = TransientSettings {
        exit_temperature: opts.exit_temperature,
        throughflow_momentum: opts.throughflow_momentum,
        ..TransientSettings::default()
    };
    // Every amplitude is checked before the first run starts.
    let modes = amps
        .iter()
        .map(|&amp| {
            base.with_nodal_diameter(nd).with_amplitude(amp).map_err(|e| match e {
                LinearError::Param(p) if p.name == "amplitude" => {
                    let flag = if a.amplitudes.is_some() { "--amplitudes" } else { "--amplitude" };
                    UserError::new(param_message(flag, &p))
                }
                other => linear_err(other),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let omega = case.seal.omegas(base.omega()).into_iter().fold(0.0, f64::max);
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new_spinner();
        if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {msg} cycle {pos} {elapsed}") {
            b.set_style(style);
        }
        b
    });
    // (amplitude, W nonlinear, W linear, verdict of the linear W, cycles)
    let mut rows: Vec<(f64, f64, f64, Verdict, usize)> = Vec::new();
    let mut loop_pv = Vec::new();
    for (&amp, mode) in amps.iter().zip(&modes) {
        if let Some(b) = &bar {
            b.set_message(format!("amplitude {amp:e}"));
            b.set_position(0);
        }
        let progress = |c: usize| {
            if let Some(b) = &bar {
                b.set_position(c as u64);
            }
        };
        let fail = |e: seal_transient::TransientError| {
            UserError::new(format!("{}: ND {nd}, amplitude {amp:e}: {e}", case.source))
        };
        // The linear W first: a mode it cannot solve (a frozen wave, where
        // the swirl carries the pattern at the wave speed) is refused at
        // once instead of after the whole nonlinear run.
        let lin = case.seal.evaluate(mode, Barotropy::HigherOrder, opts).map_err(linear_err)?;
        let nl = match (case.seal.two_fin(), &case.drawing) {
            // Two fins: the rotation back from its drawn shape (δA = L r),
            // each fin's gap C_d(c) μ(c) c at c = c_j + s.
            (Some(seal), Some(d)) => {
                let r = match mode.shape() {
                    seal_linear::Shape::General(g) => g.area_change()[0].re / seal.geometry().pitch(),
                    seal_linear::Shape::Torsion { centre } => *centre,
                };
                let rotation = mode.with_torsion_centre(r).map_err(linear_err)?;
                let law = |j: usize, s: f64| d.effective_gap_at(j, d.fins.get(j)?.clearance + s);
                seal_transient::simulate_with_gaps(seal, &rotation, &settings, Some(&law), progress).map_err(fail)?
            }
            (Some(seal), None) => simulate_with_progress(seal, mode, &settings, progress).map_err(fail)?,
            // N fins from the drawing: the gaps follow the clearances
            // nonlinearly, H_j(c_j(t)) = C_d(c) μ(c) c with c = c_j + s/(dH/dc)_j.
            (None, Some(d)) => {
                let law = |j: usize, s: f64| {
                    let f = d.fins.get(j)?;
                    d.effective_gap_at(j, f.clearance + s / f.gap_sensitivity())
                };
                seal_transient::simulate_multi_with_gaps(&case.seal, mode, &settings, Some(&law)).map_err(fail)?
            }
            (None, None) => simulate_multi(&case.seal, mode, &settings).map_err(fail)?,
        };
        let (lin_w, verdict) = (lin.work_per_cycle, lin.verdict);
        if loop_pv.is_empty() || amp >= rows.iter().map(|r| r.0).fold(0.0, f64::max) {
            loop_pv = nl.last_cycle.iter().map(|&(_, p, v)| (v, p)).collect();
        }
        rows.push((amp, nl.work_per_cycle, lin_w, verdict, nl.cycles));
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let mut warnings = case.warnings.clone();
    if !(TRANSIENT_OMEGA_SHOWN.0..=TRANSIENT_OMEGA_SHOWN.1).contains(&omega) {
        warnings.push(format!(
            "Omega = {omega:.4} is outside {}..{}, where the nonlinear run's agreement with the linear W was shown (docs/theory.md section 12)",
            TRANSIENT_OMEGA_SHOWN.0, TRANSIENT_OMEGA_SHOWN.1
        ));
    }
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    // The ratio of a neutral linear W (0/0 at a torsion centre at the cavity
    // midpoint) is not defined: absent, not NaN.
    let ratio = |w: f64, wl: f64, v: Verdict| (v != Verdict::Neutral).then(|| w / wl);
    if let Some(path) = &a.svg {
        let (vx, px): (Vec<f64>, Vec<f64>) = loop_pv.iter().copied().unzip();
        let span = |v: &[f64]| {
            let (lo, hi) =
                (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max));
            let pad = 0.05 * (hi - lo).max(hi.abs() * 1e-12);
            (lo - pad, hi + pad)
        };
        let chart = crate::plot::Chart {
            title: format!("cavity p-V loop (cavity 1), last cycle, ND {nd} (clockwise: the gas does work)"),
            x_label: "cavity volume per unit length (m^2)".into(),
            y_label: "cavity pressure (Pa)".into(),
            log_x: false,
            log_y: false,
            x: span(&vx),
            y: span(&px),
            legend_low: false,
        };
        let mut pts = loop_pv.clone();
        if let Some(&first) = pts.first() {
            pts.push(first);
        }
        let svg = crate::plot::line_chart(&chart, &[crate::plot::Series::solid("nonlinear HO", pts)])?;
        write_atomic(path, svg.as_bytes())?;
    }
    let centre = base.torsion_centre();
    let text = if a.json {
        let runs = rows
            .iter()
            .map(|&(amp, w, wl, v, cycles)| crate::documents::TransientRunJson {
                amplitude: amp,
                work_per_cycle: w,
                work_per_cycle_linear: wl,
                ratio: ratio(w, wl, v),
                verdict_linear: v.name(),
                cycles,
            })
            .collect();
        crate::documents::to_pretty(&crate::documents::TransientJson {
            case: case.source.clone(),
            nd,
            frequency: base.frequency(),
            torsion_centre: centre,
            exit_temperature: opts.exit_temperature,
            throughflow_momentum: opts.throughflow_momentum,
            swirl: case.swirl.clone(),
            runs,
            warnings,
        })?
    } else {
        let shape = centre.map_or_else(|| "general mode shape".to_owned(), |r| format!("r = {r:e} m"));
        let mut t = format!(
            "nonlinear time-domain run (docs/theory.md section 7): {}, ND {nd}, {} Hz, {shape}\n",
            case.source,
            show(base.frequency()),
        );
        t += &format!(
            "  {:>12} {:>16} {:>16} {:>14} {:>7}\n",
            "amplitude", "W nonlinear (J)", "W linear (J)", "ratio", "cycles"
        );
        for &(amp, w, wl, v, cycles) in &rows {
            let r = ratio(w, wl, v).map_or_else(|| "- (neutral)".to_owned(), |r| format!("{r:.10}"));
            t += &format!("  {amp:>12.3e} {w:>+16.8e} {wl:>+16.8e} {r:>14} {cycles:>7}\n");
        }
        t
    };
    emit(out, &text)
}
