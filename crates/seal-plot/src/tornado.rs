//! The one-at-a-time sensitivity (tornado) chart of `[uncertainty]`.

use crate::{PALETTE, PlotError, engineering, engineering_tick, err, legend};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One bar: the input's label, the value at its low quantile, at its high one.
type Bar = (String, f64, f64);

/// A tornado chart: per input, a horizontal bar from the value at its low
/// quantile to the value at its high one, around a nominal line.
#[derive(Debug, Clone)]
pub struct Tornado {
    /// Title.
    pub title: String,
    /// Value-axis label with units.
    pub value_label: String,
    /// The nominal value (a vertical line).
    pub nominal: f64,
    /// Per input: its label, the value at its low quantile, at its high one.
    pub bars: Vec<(String, f64, f64)>,
    /// Per bar (in the order of `bars`), the input's own low and high values
    /// printed at the bar's ends; empty for none.
    pub inputs: Vec<(f64, f64)>,
}

/// Renders a [`Tornado`] chart to an SVG string (900×480), widest bar on top.
///
/// # Errors
/// [`PlotError::TooFewPoints`] without bars; [`PlotError::Backend`] if
/// plotters fails or a value is not finite.
pub fn tornado_chart(t: &Tornado) -> Result<String, PlotError> {
    if t.bars.is_empty() {
        return Err(PlotError::TooFewPoints { nx: 0, ny: 0 });
    }
    if !t.nominal.is_finite() || t.bars.iter().any(|b| !(b.1.is_finite() && b.2.is_finite())) {
        return Err(PlotError::Backend("a tornado value is not finite".into()));
    }
    // Each bar with its input values, widest on top.
    let mut bars: Vec<(Bar, Option<(f64, f64)>)> =
        t.bars.iter().cloned().enumerate().map(|(k, b)| (b, t.inputs.get(k).copied())).collect();
    bars.sort_by(|a, b| (a.0.2 - a.0.1).abs().total_cmp(&(b.0.2 - b.0.1).abs()));
    let inputs: Vec<Option<(f64, f64)>> = bars.iter().map(|b| b.1).collect();
    let bars: Vec<Bar> = bars.into_iter().map(|b| b.0).collect();
    let lo = bars.iter().fold(t.nominal, |m, b| m.min(b.1).min(b.2));
    let hi = bars.iter().fold(t.nominal, |m, b| m.max(b.1).max(b.2));
    let pad = 0.08 * (hi - lo).max(1e-300);
    let n = bars.len();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let labels: Vec<String> = bars.iter().map(|b| b.0.clone()).collect();
        let mut ch = ChartBuilder::on(&root)
            .caption(t.title.as_str(), ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(120)
            .build_cartesian_2d((lo - pad)..(hi + pad), -0.5..(n as f64 - 0.5))
            .map_err(err)?;
        let label_y = move |y: &f64| {
            let k = y.round();
            if (y - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < labels.len() {
                labels[k as usize].clone()
            } else {
                String::new()
            }
        };
        ch.configure_mesh()
            .x_desc(t.value_label.as_str())
            .x_label_formatter(&|v| engineering_tick(*v, hi - lo + 2.0 * pad))
            .y_desc("input (5 % .. 95 % quantile; red: the high end)")
            .y_labels(n)
            .y_label_formatter(&label_y)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let (red, blue) = (PALETTE[1], PALETTE[2]);
        for (k, b) in bars.iter().enumerate() {
            let y = k as f64;
            // Low end blue, high end red, each from the nominal line.
            ch.draw_series(std::iter::once(Rectangle::new(
                [(t.nominal, y - 0.3), (b.1, y + 0.3)],
                blue.mix(0.7).filled(),
            )))
            .map_err(err)?;
            ch.draw_series(std::iter::once(Rectangle::new(
                [(t.nominal, y - 0.3), (b.2, y + 0.3)],
                red.mix(0.5).filled(),
            )))
            .map_err(err)?;
            // The input's own values at the bar's ends (outside the bar).
            if let Some((lo, hi)) = inputs[k] {
                let style = ("sans-serif", 13).into_font().color(&BLACK);
                for (value, at) in [(lo, b.1), (hi, b.2)] {
                    let (text, pos) = (
                        engineering(value),
                        if at < t.nominal {
                            Pos::new(HPos::Right, VPos::Center)
                        } else {
                            Pos::new(HPos::Left, VPos::Center)
                        },
                    );
                    ch.draw_series(std::iter::once(Text::new(text, (at, y), style.clone().pos(pos)))).map_err(err)?;
                }
            }
        }
        ch.draw_series(LineSeries::new(vec![(t.nominal, -0.5), (t.nominal, n as f64 - 0.5)], BLACK.stroke_width(2)))
            .map_err(err)?
            .label("nominal W")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(2)));
        // Legend entries for the two ends (empty series: only their samples).
        for (name, color) in
            [("input at its 5 % quantile", blue.mix(0.7)), ("input at its 95 % quantile", red.mix(0.5))]
        {
            ch.draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                .map_err(err)?
                .label(name)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], color.filled()));
        }
        legend(&mut ch, SeriesLabelPosition::LowerRight)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
