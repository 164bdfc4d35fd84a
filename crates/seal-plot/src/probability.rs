//! P(unstable) per mode from a Monte Carlo: a percentage on 0–100 % with
//! each mode's 95 % interval as a bar.

use crate::style::{Marker, STABLE, UNSTABLE};
use crate::{DESC_PX, Entry, PlotError, Sample, TICK_PX, draw_legend, err, font, legend_width};
use plotters::prelude::*;

/// The probability of flutter per mode.
#[derive(Debug, Clone)]
pub struct Probability {
    /// Title.
    pub title: String,
    /// Per mode: its nodal diameter, P(unstable) and the low and high ends
    /// of its 95 % interval, all fractions in 0…1.
    pub modes: Vec<(i32, f64, f64, f64)>,
}

/// Renders a [`Probability`] chart to an SVG string (900×480 and the
/// legend's column): a vermillion triangle per mode where P > 50 %, an
/// open blue circle otherwise, its interval as a bar with end caps.
///
/// # Errors
/// [`PlotError::TooFewPoints`] without modes; [`PlotError::Backend`] if a
/// value is not a fraction or plotters fails.
pub fn probability_chart(c: &Probability) -> Result<String, PlotError> {
    if c.modes.is_empty() {
        return Err(PlotError::TooFewPoints { nx: 0, ny: 0 });
    }
    if c.modes.iter().any(|m| ![m.1, m.2, m.3].iter().all(|v| (0.0..=1.0).contains(v))) {
        return Err(PlotError::Backend("a probability is not in 0…1".into()));
    }
    let lo = c.modes.iter().map(|m| m.0).min().unwrap_or(0);
    let hi = c.modes.iter().map(|m| m.0).max().unwrap_or(0);
    let (x0, x1) = (f64::from(lo) - 0.5, f64::from(hi) + 0.5);
    let entries = vec![
        UNSTABLE.entry("P(unstable) > 50 %"),
        STABLE.entry("P(unstable) ≤ 50 %"),
        Entry {
            name: "95 % interval (Wilson)".into(),
            sample: Sample::Line { color: BLACK, dash: None, marker: Marker::None, width: 1 },
        },
    ];
    let lw = legend_width(&entries);
    let width = 900 + lw;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = crate::frame(&root, &c.title, 70, lw).build_cartesian_2d(x0..x1, 0.0..100.0).map_err(err)?;
        let n = usize::try_from(hi - lo + 1).unwrap_or(1).clamp(2, 21);
        let nd_label =
            |x: &f64| if (x - x.round()).abs() < 1e-9 { format!("{}", x.round() as i64) } else { String::new() };
        ch.configure_mesh()
            .x_desc("nodal diameter ND")
            .x_labels(n)
            .x_label_formatter(&nd_label)
            .y_desc("P(unstable) (%)")
            .y_labels(11)
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        ch.draw_series(DashedLineSeries::new(vec![(x0, 50.0), (x1, 50.0)], 4, 4, BLACK.mix(0.5).stroke_width(1)))
            .map_err(err)?;
        for &(nd, _, a, b) in &c.modes {
            let x = f64::from(nd);
            let (a, b) = (100.0 * a, 100.0 * b);
            ch.draw_series(std::iter::once(PathElement::new(vec![(x, a), (x, b)], BLACK.stroke_width(1))))
                .map_err(err)?;
            for y in [a, b] {
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![(x - 0.15, y), (x + 0.15, y)],
                    BLACK.stroke_width(1),
                )))
                .map_err(err)?;
            }
        }
        ch.draw_series(c.modes.iter().map(|&(nd, p, _, _)| {
            let at = (f64::from(nd), 100.0 * p);
            if p > 0.5 { UNSTABLE.at(at, 5) } else { STABLE.at(at, 5) }
        }))
        .map_err(err)?;
        draw_legend(&root, crate::legend_left(width, lw), 44, &entries)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
