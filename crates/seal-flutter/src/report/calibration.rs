//! The calibration page (`calibrate --report`): what was fitted, every
//! measurement against the model as a table and per point as a pressure
//! line, and the verdict before and after (docs/theory.md §16).

use super::{TAIL, escape, head};
use crate::calibrate::Calibration;
use crate::error::UserError;
use std::fmt::Write as _;

/// The calibration as one self-contained HTML page.
///
/// # Errors
/// A figure that cannot be drawn.
pub fn calibration_report(c: &Calibration) -> Result<String, UserError> {
    let mut o = head(&format!("seal-flutter calibration: {}", c.case));
    let _ = writeln!(o, "<h1>Calibration of {} to {}</h1>", escape(&c.case), escape(&c.data));
    let verdict = |l: &crate::calibrate::Least| {
        format!(
            "<td class=\"v-{}\">{}</td><td>ND {} at {:.3} Hz</td><td>{:+.5e}</td><td>{} of {}</td>",
            l.verdict,
            l.verdict.to_uppercase(),
            l.nd,
            l.frequency,
            l.work_per_cycle,
            l.unstable_modes,
            l.modes
        )
    };
    let _ = write!(
        o,
        "<section id=\"verdict\">\n<h2>Verdict</h2>\n<table>\n<tr><th class=\"l\">case</th><th>verdict</th><th>least stable</th><th>W (J)</th><th>modes unstable</th></tr>\n<tr><td class=\"l\">as given</td>{}</tr>\n<tr><td class=\"l\">calibrated</td>{}</tr>\n</table>\n",
        verdict(&c.before),
        verdict(&c.after)
    );
    if let Some(f) = &c.flutter {
        let _ = writeln!(o, "<p>{}.</p>", escape(&f.sentence()));
    }
    o.push_str("</section>\n");
    let _ = writeln!(
        o,
        "<section id=\"fit\">\n<h2>Fit</h2>\n<p>{} by least squares on ln p and ln ṁ (Levenberg–Marquardt, docs/theory.md §16){}. κ = d ln H/d ln c per fin: {} ({}).{}</p>",
        escape(c.fit.name()),
        c.carry_over.map_or(String::new(), |k| format!(", carry-over {k}")),
        escape(&crate::calibrate::kappa_list(c)).replace("+-", "±"),
        escape(&c.kappa_source),
        if c.sets.len() > 1 {
            format!(" The calibrated case takes set {}.", escape(&c.sets[c.reference].label))
        } else {
            String::new()
        }
    );
    for s in &c.sets {
        let f = &s.fit;
        let _ = writeln!(
            o,
            "<h3>Set {}</h3>\n<p>{} measurements, {} parameters, residual norm {:.4e}, condition number {:.3e}, {}.</p>",
            escape(&s.label),
            f.residuals.len(),
            f.values.len(),
            f.residual_norm,
            f.condition,
            if f.weighted { "weighted by the data's standard deviations" } else { "errors from the residual variance" }
        );
        o.push_str("<table>\n<tr><th class=\"l\">parameter</th><th>value</th><th>standard error</th></tr>\n");
        for (k, n) in f.names.iter().enumerate() {
            let se = f.std_errors.as_ref().map_or("–".to_owned(), |v| format!("{:.4e}", v[k]));
            let _ = writeln!(o, "<tr><td class=\"l\">{}</td><td>{:.6e}</td><td>{se}</td></tr>", escape(n), f.values[k]);
        }
        o.push_str("</table>\n<table>\n<tr><th>data line</th><th class=\"l\">quantity</th><th>measured</th><th>model</th><th>normalised residual</th></tr>\n");
        for r in &f.residuals {
            let line = s.lines.get(r.row - 1).copied().unwrap_or(0);
            let unit = if r.quantity == "m_dot" { "kg/s" } else { "Pa" };
            let _ = writeln!(
                o,
                "<tr><td>{line}</td><td class=\"l\">{} ({unit})</td><td>{:.6e}</td><td>{:.6e}</td><td>{:+.3e}</td></tr>",
                escape(&r.quantity),
                r.measured,
                r.model,
                r.normalised
            );
        }
        o.push_str("</table>\n");
        if let Some(svg) = pressure_lines(s)? {
            let _ = writeln!(
                o,
                "<figure id=\"fig-pressures-{}\">\n{svg}\n<figcaption>Measured cavity pressures (solid) and the calibrated model's (dashed) along the seal, per data line.</figcaption>\n</figure>",
                escape(&s.label)
            );
        }
    }
    o.push_str("</section>\n");
    let _ = writeln!(
        o,
        "<footer>data {} · SHA-256 <code>{}</code> · seal-flutter {}</footer>",
        escape(&c.data),
        c.data_sha256,
        env!("CARGO_PKG_VERSION")
    );
    o.push_str(TAIL);
    Ok(o)
}

/// Measured and model pressures (kPa) against the cavity index, one pair of
/// lines per data line; `None` without pressures.
fn pressure_lines(s: &crate::calibrate::SetFit) -> Result<Option<String>, UserError> {
    let mut series = Vec::new();
    let (mut lo, mut hi, mut last) = (f64::INFINITY, 0.0f64, 0usize);
    for (k, line) in s.lines.iter().enumerate() {
        let at: Vec<(usize, f64, f64)> = s
            .fit
            .residuals
            .iter()
            .filter(|r| r.row == k + 1)
            .filter_map(|r| r.quantity.strip_prefix('p')?.parse::<usize>().ok().map(|i| (i, r.measured, r.model)))
            .collect();
        if at.is_empty() {
            continue;
        }
        for &(i, m, p) in &at {
            (lo, hi, last) = (lo.min(m.min(p)), hi.max(m.max(p)), last.max(i));
        }
        let measured = at.iter().map(|&(i, m, _)| (i as f64, m / 1e3)).collect();
        let model = at.iter().map(|&(i, _, p)| (i as f64, p / 1e3)).collect();
        series.push(seal_plot::Series::solid(format!("line {line}"), measured).colored(k));
        series.push(seal_plot::Series::dashed("", model).colored(k));
    }
    if series.is_empty() {
        return Ok(None);
    }
    let pad = 0.05 * (hi - lo).max(1.0);
    let chart = seal_plot::Chart::new(
        format!("cavity pressures, set {}", s.label),
        "cavity k (1 behind fin 1)",
        "p_k (kPa)",
        (0.8, last as f64 + 0.2),
        ((lo - pad) / 1e3, (hi + pad) / 1e3),
    );
    Ok(Some(seal_plot::line_chart(&chart, &series)?))
}
