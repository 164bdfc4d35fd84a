//! The per-ND stability chart of `run --svg`: the aero-damping chart — ζ
//! (or W per unit amplitude squared) per mode with its frequency on a
//! second axis, the zero line, the structure's ζ_s as a threshold, the
//! unstable band shaded and the least stable ND marked.

use crate::style::{Marker, STABLE, UNSTABLE};
use crate::{
    Axis, DESC_PX, Entry, PALETTE, PlotError, Sample, TICK_PX, draw_legend, err, font, frame, legend_width, marker,
};
use plotters::prelude::*;

/// One mode of a per-ND stability chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModePoint {
    /// Nodal diameter (signed).
    pub nd: i32,
    /// Frequency, Hz (right axis).
    pub frequency: f64,
    /// The plotted value (W in J, or ζ) on the left axis.
    pub value: f64,
    /// Whether the mode is unstable (drawn red) or not (blue).
    pub unstable: bool,
}

/// A per-ND stability chart: the value (W or ζ) of every mode against its
/// nodal diameter on the left axis, and each mode's frequency on the right
/// axis, the picture of a design review.
#[derive(Debug, Clone)]
pub struct ModeChart {
    /// Title.
    pub title: String,
    /// Left-axis label with units.
    pub value_label: String,
    /// The modes.
    pub modes: Vec<ModePoint>,
    /// The value at which a mode turns unstable (0 for W and ζ; −ζ_s for
    /// ζ against the structure's damping), drawn dashed with its label when
    /// not 0.
    pub threshold: (f64, String),
    /// Whether values above the threshold are the unstable side (W), or
    /// below it (ζ): that side is shaded.
    pub unstable_above: bool,
    /// The least stable mode's ND, marked on the chart.
    pub least_stable: Option<i32>,
}

/// Renders a [`ModeChart`] to an SVG string (900×560 and the legend's
/// column): filled triangles for unstable modes and open circles for the
/// others (vermillion and blue) with a zero line, open grey squares joined
/// by a line for the frequency.
///
/// # Errors
/// [`PlotError::TooFewPoints`] without modes; [`PlotError::Backend`] if
/// plotters fails or a value is not finite.
pub fn mode_chart(c: &ModeChart) -> Result<String, PlotError> {
    if c.modes.is_empty() {
        return Err(PlotError::TooFewPoints { nx: 0, ny: 0 });
    }
    if c.modes.iter().any(|m| !(m.value.is_finite() && m.frequency.is_finite())) {
        return Err(PlotError::Backend("a mode's value or frequency is not finite".into()));
    }
    let nd_lo = c.modes.iter().map(|m| m.nd).min().unwrap_or(0);
    let nd_hi = c.modes.iter().map(|m| m.nd).max().unwrap_or(0);
    let (x0, x1) = (f64::from(nd_lo) - 0.5, f64::from(nd_hi) + 0.5);
    let vmax = c.modes.iter().fold(c.threshold.0.abs(), |a, m| a.max(m.value.abs()));
    let vpad = if vmax > 0.0 { 1.1 * vmax } else { 1.0 };
    let fmax = c.modes.iter().fold(0.0f64, |a, m| a.max(m.frequency));
    let (red, grey) = (PALETTE[1], RGBColor(120, 120, 120));
    let mut entries = vec![
        UNSTABLE.entry("unstable"),
        STABLE.entry("stable or neutral"),
        Entry {
            name: "frequency (right axis)".into(),
            sample: Sample::Point { color: grey, marker: Marker::Square, filled: false },
        },
        Entry { name: "unstable side".into(), sample: Sample::Swatch { color: red, alpha: 0.12 } },
    ];
    if c.threshold.0 != 0.0 {
        entries.push(Entry {
            name: c.threshold.1.clone(),
            sample: Sample::Line { color: red, dash: Some((6, 4)), marker: Marker::None, width: 2 },
        });
    }
    let lw = legend_width(&entries);
    let width = 900 + lw;
    let axis = Axis::linear(&c.value_label, -vpad, vpad);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = frame(&root, c.title.as_str(), 80, lw)
            .right_y_label_area_size(70)
            .build_cartesian_2d(x0..x1, -vpad..vpad)
            .map_err(err)?
            .set_secondary_coord(x0..x1, 0.0..(1.1 * fmax).max(1.0));
        // Integer ticks only: a label where the tick is an ND, none between.
        let nd_ticks = usize::try_from(nd_hi - nd_lo + 1).unwrap_or(1).clamp(2, 21);
        let nd_label =
            |x: &f64| if (x - x.round()).abs() < 1e-9 { format!("{}", x.round() as i64) } else { String::new() };
        let tick = |v: &f64| axis.tick(*v);
        ch.configure_mesh()
            .x_desc("nodal diameter ND (signed: + travels toward +z)")
            .x_labels(nd_ticks)
            .x_label_formatter(&nd_label)
            .y_desc(axis.label.as_str())
            .y_label_formatter(&tick)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let faxis = Axis::linear("frequency (Hz)", 0.0, 1.1 * fmax);
        let ftick = |v: &f64| faxis.tick(*v);
        ch.configure_secondary_axes()
            .y_desc(faxis.label.as_str())
            .y_label_formatter(&ftick)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .draw()
            .map_err(err)?;
        // The unstable side of the threshold, shaded; the threshold dashed
        // where it is not the zero line.
        let t = c.threshold.0.clamp(-vpad, vpad);
        let band = if c.unstable_above { [(x0, t), (x1, vpad)] } else { [(x0, -vpad), (x1, t)] };
        ch.draw_series(std::iter::once(Rectangle::new(band, red.mix(0.12).filled()))).map_err(err)?;
        ch.draw_series(LineSeries::new(vec![(x0, 0.0), (x1, 0.0)], BLACK.stroke_width(1))).map_err(err)?;
        if t != 0.0 {
            ch.draw_series(DashedLineSeries::new(vec![(x0, t), (x1, t)], 6, 4, red.stroke_width(2))).map_err(err)?;
        }
        let mut by_nd: Vec<(f64, f64)> = c.modes.iter().map(|m| (f64::from(m.nd), m.frequency)).collect();
        by_nd.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        ch.draw_secondary_series(LineSeries::new(by_nd.clone(), grey.stroke_width(1))).map_err(err)?;
        ch.draw_secondary_series(by_nd.iter().map(|&p| marker(p, Marker::Square, grey, 4, false))).map_err(err)?;
        // Unstable: filled triangles; stable: open circles (told apart by
        // shape, not by hue alone).
        ch.draw_series(c.modes.iter().filter(|m| m.unstable).map(|m| UNSTABLE.at((f64::from(m.nd), m.value), 5)))
            .map_err(err)?;
        ch.draw_series(c.modes.iter().filter(|m| !m.unstable).map(|m| STABLE.at((f64::from(m.nd), m.value), 5)))
            .map_err(err)?;
        if let Some(m) = c.least_stable.and_then(|nd| c.modes.iter().find(|m| m.nd == nd)) {
            // A ring round the least stable mode and its ND beside it, on
            // the side of the zero line away from the point, toward the
            // middle of the chart.
            let at = (f64::from(m.nd), m.value);
            ch.draw_series(std::iter::once(Circle::new(at, 10, BLACK.stroke_width(2)))).map_err(err)?;
            let text = format!("least stable: ND {}", m.nd);
            let right_half = f64::from(m.nd) > 0.5 * (x0 + x1);
            let dx = if right_half { -14 - crate::style::text_width(&text, TICK_PX) as i32 } else { 14 };
            let dy = if m.value >= 0.0 { 12 } else { -26 };
            ch.draw_series(std::iter::once(EmptyElement::at(at) + Text::new(text, (dx, dy), font(TICK_PX))))
                .map_err(err)?;
        }
        draw_legend(&root, crate::legend_left(width, lw), 44, &entries)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
