//! The report's study sections beyond the nominal point: the `[sweep]`
//! figures and engine-order crossings, and the Monte Carlo's figures and
//! tables.

use super::tables::num;
use super::{escape, figure, opt, sci, verdict_class};
use crate::case::Case;
use crate::error::UserError;
use crate::run::{RunResult, digits};
use crate::sweep::Sweep;
use crate::uncertainty::Uncertainty;
use seal_linear::Verdict;
use std::fmt::Write as _;

/// The sweep chart (W against speed per ND) and the Campbell chart of a
/// `[sweep]` operating line (`run --sweep-svg`, `--campbell-svg`).
///
/// # Errors
/// A chart that cannot be drawn.
pub fn sweep_figures(case: &Case, sw: &Sweep) -> Result<(String, String), UserError> {
    let mut by_nd: Vec<(i32, Vec<seal_plot::CampbellPoint>)> = Vec::new();
    for p in &sw.points {
        for m in &p.modes {
            match by_nd.iter_mut().find(|(nd, _)| *nd == m.nd) {
                Some((_, v)) => v.push((p.speed, m.frequency, m.work_per_cycle)),
                None => by_nd.push((m.nd, vec![(p.speed, m.frequency, m.work_per_cycle)])),
            }
        }
    }
    let label = format!("rotor speed ({})", sw.speed_unit);
    let series: Vec<seal_plot::Series> = by_nd
        .iter()
        .map(|(nd, v)| seal_plot::Series::solid(format!("ND {nd}"), v.iter().map(|p| (p.0, p.2)).collect()))
        .collect();
    let all: Vec<(f64, f64, f64)> = by_nd.iter().flat_map(|(_, v)| v.iter().copied()).collect();
    let (lo, hi) = all.iter().fold((0.0f64, 0.0f64), |acc, p| (acc.0.min(p.2), acc.1.max(p.2)));
    let (s0, s1) = match (sw.points.first(), sw.points.last()) {
        (Some(a), Some(b)) => (a.speed, b.speed),
        _ => (0.0, 1.0),
    };
    let pad = 0.05 * (hi - lo).max(1e-30);
    let chart = seal_plot::Chart::new(
        format!("{}: work per cycle along the operating line (> 0 unstable)", case.file_name()),
        label.clone(),
        "W (J per cycle)",
        (s0, s1),
        (lo - pad, hi + pad),
    );
    let sweep_svg = seal_plot::line_chart(&chart, &series)?;
    // Per ND the cavity acoustic frequency in the vibrating part's frame:
    // St_f = 1 in the gas frame, ω_f = ND a_c/R, shifted by the mean swirl,
    // f = ND (a_c + U)/(2πR) (docs/theory.md §9), at every point's a_c and U.
    let acoustic = by_nd
        .iter()
        .map(|(nd, _)| {
            if *nd == 0 {
                return Vec::new();
            }
            sw.points
                .iter()
                .filter_map(|p| {
                    let (a_c, u, r) = p.acoustic?;
                    Some((p.speed, (f64::from(*nd) * (a_c + u) / (2.0 * std::f64::consts::PI * r)).abs()))
                })
                .collect()
        })
        .collect();
    let campbell = seal_plot::Campbell {
        title: format!("{}: Campbell chart with the work per cycle", case.file_name()),
        speed_label: label,
        lines: by_nd.iter().map(|(nd, v)| (format!("ND {nd}"), v.clone())).collect(),
        eo_hz_per_speed: Some(sw.speed_unit.hz_per_unit()),
        acoustic,
        crossings: crate::sweep::crossings(sw).iter().map(|x| (x.speed, x.frequency, x.unstable)).collect(),
    };
    Ok((sweep_svg, seal_plot::campbell_chart(&campbell)?))
}

/// The engine-order crossings of the Campbell chart as a table: speed
/// (± the spacing of the points that bracket it), EO, ND, frequency and W
/// there, unstable ones flagged.
pub(super) fn crossings_table(o: &mut String, sw: &Sweep, id: &str) {
    let all = crate::sweep::crossings(sw);
    if all.is_empty() {
        let _ = writeln!(o, "<p id=\"{id}\">No engine order crosses a mode's frequency along the operating line.</p>");
        return;
    }
    let _ = write!(
        o,
        "<table id=\"{id}\">\n<tr><th>speed ({u})</th><th>± ({u})</th><th>EO</th><th>ND</th><th>f (Hz)</th><th>W (J per cycle)</th><th>there</th></tr>\n",
        u = sw.speed_unit
    );
    for x in &all {
        let v = if x.unstable { Verdict::Unstable } else { Verdict::Stable };
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"v-{}\">{}</td></tr>",
            crate::output::to_spacing(x.speed, x.spacing),
            crate::output::half_spacing(x.spacing),
            x.engine_order,
            x.nd,
            digits(x.frequency, 1),
            sci(x.work_per_cycle),
            verdict_class(v),
            v.name()
        );
    }
    let _ = writeln!(
        o,
        "</table>\n<p>{} engine-order crossings, interpolated linearly between the points of the line (± half their spacing); W there is interpolated too.</p>",
        all.len()
    );
}

/// The tornado of `--samples` (`run --tornado-svg`): the least stable
/// nominal mode's W with one input at a time at its 5 % and 95 % quantiles.
///
/// # Errors
/// A chart that cannot be drawn.
pub fn tornado_figure(case: &Case, run: &RunResult, u: &Uncertainty) -> Result<String, UserError> {
    let worst = run.modes.iter().find(|m| (m.nd, m.frequency) == u.sensitivity_mode);
    let nominal = worst.map_or(0.0, |m| m.work_per_cycle);
    // A bar with one end that left the model is drawn from the nominal W to
    // the end that is left, and its label says which end left.
    let drawn: Vec<&crate::uncertainty::Sensitivity> =
        u.sensitivity.iter().filter(|b| b.w_low.is_some() || b.w_high.is_some()).collect();
    if drawn.is_empty() {
        return Err(UserError::new(format!(
            "--tornado-svg: no bar to draw: at every input's 5 % and 95 % quantiles the case left the model ({})",
            u.sensitivity.iter().map(|b| b.input.as_str()).collect::<Vec<_>>().join(", ")
        )));
    }
    let label = |b: &crate::uncertainty::Sensitivity| match (b.w_low, b.w_high) {
        (None, _) => format!("{} (5 %: left the model)", b.input),
        (_, None) => format!("{} (95 %: left the model)", b.input),
        _ => b.input.clone(),
    };
    let chart = seal_plot::Tornado {
        title: format!(
            "{}: sensitivity of W, ND {} at {} Hz (one input at a time)",
            case.file_name(),
            u.sensitivity_mode.0,
            seal_flow::param::show(u.sensitivity_mode.1)
        ),
        value_label: "W (J per cycle, > 0 unstable)".into(),
        nominal,
        bars: drawn.iter().map(|b| (label(b), b.w_low.unwrap_or(nominal), b.w_high.unwrap_or(nominal))).collect(),
        inputs: drawn.iter().map(|b| (b.low, b.high)).collect(),
        units: drawn.iter().map(|b| crate::uncertainty::unit_of(&b.input).to_owned()).collect(),
    };
    seal_plot::tornado_chart(&chart).map_err(|e| UserError::new(format!("--tornado-svg: {e}")))
}

/// What of a Monte Carlo left the model, for a figure's caption: "" when
/// nothing did, else " 14 of 100 samples left the model ([mode]
/// frequency: 14) and are not counted."
fn left_the_model(u: &Uncertainty) -> String {
    if u.samples_rejected == 0 {
        return String::new();
    }
    let why: Vec<String> = u.samples_rejected_by.iter().map(|(r, n)| format!("{r}: {n}")).collect();
    format!(
        " {} of {} left the model ({}) and are not counted.",
        u.samples_rejected,
        crate::output::count(u.samples, "sample", "samples"),
        why.join(", ")
    )
}

/// P(unstable) of every mode against its ND, 0–100 % with its 95 %
/// (Wilson) interval.
fn p_unstable_figure(case: &Case, u: &Uncertainty) -> Result<String, UserError> {
    let chart = seal_plot::Probability {
        title: format!(
            "{}: probability of flutter per mode ({})",
            case.file_name(),
            crate::output::count(u.samples, "sample", "samples")
        ),
        modes: u
            .modes
            .iter()
            .map(|m| {
                let (lo, hi) = u.interval95(m);
                (m.nd, m.p_unstable, lo, hi)
            })
            .collect(),
    };
    Ok(seal_plot::probability_chart(&chart)?)
}

/// A fraction as a percentage in one format.
pub(super) fn percent(p: f64) -> String {
    format!("{:.1}", 100.0 * p)
}

/// The Monte Carlo as tables: per mode P(unstable) with its 95 % (Wilson)
/// interval and the W (and ζ) percentiles; the sensitivity per input with
/// its change per +1σ, the largest first.
pub(super) fn uncertainty_section(o: &mut String, u: &crate::uncertainty::Uncertainty, id: &str) {
    let counted = u.samples - u.samples_rejected;
    let why = if u.samples_rejected_by.is_empty() {
        String::new()
    } else {
        let parts: Vec<String> = u.samples_rejected_by.iter().map(|(r, n)| format!("{r}: {n}")).collect();
        format!(" ({})", parts.join(", "))
    };
    let (lo, hi) = u.p_any_unstable_interval95;
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Uncertainty</h2>\n<p>{} drawn (seed {}), {} left the model{}. P(any mode unstable) = {} % (95 % Wilson interval {} to {} %) over the {} counted.</p>\n",
        crate::output::count(u.samples, "sample", "samples"),
        u.seed,
        u.samples_rejected,
        escape(&why),
        percent(u.p_any_unstable),
        percent(lo),
        percent(hi),
        counted
    );
    let zeta = u.modes.iter().any(|m| m.zeta_p50.is_some());
    o.push_str("<table>\n<tr><th>ND</th><th>f (Hz)</th><th>P(unstable) (%)</th><th>95 % interval (%)</th><th>W p5 (J)</th><th>W p50 (J)</th><th>W p95 (J)</th>");
    if zeta {
        o.push_str("<th>ζ p5</th><th>ζ p50</th><th>ζ p95</th>");
    }
    o.push_str("</tr>\n");
    for m in &u.modes {
        let (a, b) = u.interval95(m);
        let _ = write!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{} – {}</td><td>{}</td><td>{}</td><td>{}</td>",
            m.nd,
            digits(m.frequency, 3),
            percent(m.p_unstable),
            percent(a),
            percent(b),
            sci(m.w_p5),
            sci(m.w_p50),
            sci(m.w_p95)
        );
        if zeta {
            let _ = write!(o, "<td>{}</td><td>{}</td><td>{}</td>", opt(m.zeta_p5), opt(m.zeta_p50), opt(m.zeta_p95));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n");
    if u.sensitivity.is_empty() {
        o.push_str("</section>\n");
        return;
    }
    let zeta = u.sensitivity.iter().any(|s| s.zeta_per_sd.is_some());
    let _ = write!(
        o,
        "<h3>Sensitivity of ND {} at {} Hz (the least stable mode)</h3>\n<table>\n<tr><th class=\"l\">input</th><th class=\"l\">unit</th><th>nominal</th><th>σ</th><th>5 %</th><th>95 %</th><th>W at 5 % (J)</th><th>W at 95 % (J)</th><th>ΔW per +1σ (J)</th>{}</tr>\n",
        u.sensitivity_mode.0,
        digits(u.sensitivity_mode.1, 3),
        if zeta { "<th>Δζ per +1σ</th>" } else { "" }
    );
    let key = |s: &crate::uncertainty::Sensitivity| if zeta { s.zeta_per_sd } else { s.w_per_sd }.map_or(0.0, f64::abs);
    let mut rows: Vec<&crate::uncertainty::Sensitivity> = u.sensitivity.iter().collect();
    rows.sort_by(|a, b| key(b).total_cmp(&key(a)));
    for s in rows {
        let (unit, k) = crate::uncertainty::shown_unit_of(&s.input);
        let _ = write!(
            o,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            escape(&s.input),
            unit,
            num(s.nominal * k),
            num(s.sd * k),
            num(s.low * k),
            num(s.high * k),
            opt(s.w_low),
            opt(s.w_high),
            opt(s.w_per_sd)
        );
        if zeta {
            let _ = write!(o, "<td>{}</td>", opt(s.zeta_per_sd));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n<p>One input at a time at its 5 % and 95 % quantiles, the others nominal; the change per +1σ is the secant across the two (to the nominal point where one end left the model, shown “–”) times the input's standard deviation σ. The largest first.</p>\n</section>\n");
}

/// The Monte Carlo's figures: P(unstable) per mode, and the tornado of the
/// least stable mode (or why there is none).
///
/// # Errors
/// A chart that cannot be drawn.
pub(super) fn uncertainty_figures(
    o: &mut String,
    case: &Case,
    run: &RunResult,
    u: &Uncertainty,
    prefix: &str,
) -> Result<(), UserError> {
    figure(
        o,
        &format!("{prefix}fig-p-unstable"),
        &p_unstable_figure(case, u)?,
        &format!(
            "P(unstable): the percentage of Monte Carlo samples in which each mode is unstable, with its 95 % (Wilson) interval.{}",
            left_the_model(u)
        ),
    );
    let left: Vec<&str> =
        u.sensitivity.iter().filter(|b| b.w_low.is_none() || b.w_high.is_none()).map(|b| b.input.as_str()).collect();
    let left_text = if left.is_empty() {
        String::new()
    } else {
        format!(" At a quantile of {} the case left the model: that end of its bar is the nominal W.", left.join(", "))
    };
    if u.sensitivity.iter().any(|b| b.w_low.is_some() || b.w_high.is_some()) {
        figure(
            o,
            &format!("{prefix}fig-tornado"),
            &tornado_figure(case, run, u)?,
            &format!("One input at a time at its 5 % and 95 % quantiles: the least stable mode's W.{left_text}"),
        );
    } else if !u.sensitivity.is_empty() {
        let _ = writeln!(
            o,
            "<p id=\"{prefix}no-tornado\">No sensitivity figure: at both quantiles of every input ({}) the case left the model.</p>",
            escape(&left.join(", "))
        );
    }
    Ok(())
}
