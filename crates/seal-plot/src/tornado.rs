//! The one-at-a-time sensitivity (tornado) chart of `[uncertainty]`.

use crate::style::text_width;
use crate::{Axis, DESC_PX, Entry, PALETTE, PlotError, Sample, TICK_PX, draw_legend, err, font, legend_width};
use plotters::prelude::*;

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
    /// Per bar (in the order of `bars`), the input's own low and high values,
    /// written in the bar's label with their unit; empty for none.
    pub inputs: Vec<(f64, f64)>,
    /// Per bar (in the order of `bars`), the input's unit ("Pa", "m", "-");
    /// empty for none.
    pub units: Vec<String>,
}

/// A bar's label: the input, then its 5 % and 95 % values in the unit
/// with an SI prefix ("[operating] p0: 95.0 … 105.0 kPa").
fn bar_label(name: &str, values: Option<(f64, f64)>, unit: Option<&str>) -> String {
    let Some((lo, hi)) = values else { return name.to_owned() };
    let unit = unit.unwrap_or("-");
    let axis = Axis::linear(&format!("x ({unit})"), lo, hi);
    let shown = axis.label.trim_start_matches("x (").trim_end_matches(')');
    let shown = if shown == "-" { String::new() } else { format!(" {shown}") };
    let digits = |v: f64| {
        let x = v / axis.factor;
        let d = if x.abs() >= 100.0 {
            1
        } else if x.abs() >= 10.0 {
            2
        } else {
            3
        };
        format!("{x:.d$}")
    };
    format!("{name}: {} … {}{shown}", digits(lo), digits(hi))
}

/// Renders a [`Tornado`] chart to an SVG string, widest bar on top: each
/// bar labelled with its input's range and unit, the legend beside it.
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
    // Each bar with its label, widest on top.
    let mut bars: Vec<(Bar, String)> = t
        .bars
        .iter()
        .cloned()
        .enumerate()
        .map(|(k, b)| {
            let label = bar_label(&b.0, t.inputs.get(k).copied(), t.units.get(k).map(String::as_str));
            (b, label)
        })
        .collect();
    bars.sort_by(|a, b| (a.0.2 - a.0.1).abs().total_cmp(&(b.0.2 - b.0.1).abs()));
    let labels: Vec<String> = bars.iter().map(|b| b.1.clone()).collect();
    let bars: Vec<Bar> = bars.into_iter().map(|b| b.0).collect();
    let lo = bars.iter().fold(t.nominal, |m, b| m.min(b.1).min(b.2));
    let hi = bars.iter().fold(t.nominal, |m, b| m.max(b.1).max(b.2));
    let pad = 0.08 * (hi - lo).max(1e-300);
    let n = bars.len();
    let (red, blue) = (PALETTE[1], PALETTE[2]);
    let entries = vec![
        Entry {
            name: "nominal".into(),
            sample: Sample::Line { color: BLACK, dash: None, marker: crate::style::Marker::None, width: 2 },
        },
        Entry { name: "input at its 5 % quantile (light)".into(), sample: Sample::Swatch { color: blue, alpha: 0.25 } },
        Entry { name: "input at its 95 % quantile (solid)".into(), sample: Sample::Swatch { color: red, alpha: 0.85 } },
    ];
    let lw = legend_width(&entries);
    let label_area = labels.iter().map(|l| text_width(l, TICK_PX)).fold(120.0, f64::max).ceil() as u32 + 16;
    let width = 560 + label_area + lw;
    let height = 140 + 44 * u32::try_from(n).unwrap_or(1);
    let axis = Axis::linear(&t.value_label, lo - pad, hi + pad);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = crate::frame(&root, &t.title, label_area, lw)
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
        let tick = |v: &f64| axis.tick(*v);
        ch.configure_mesh()
            .x_desc(axis.label.as_str())
            .x_label_formatter(&tick)
            .y_labels(n)
            .y_label_formatter(&label_y)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        for (k, b) in bars.iter().enumerate() {
            let y = k as f64;
            // Low end light blue in a blue outline, high end solid
            // vermillion, each from the nominal line.
            ch.draw_series(std::iter::once(Rectangle::new(
                [(t.nominal, y - 0.3), (b.1, y + 0.3)],
                blue.mix(0.25).filled(),
            )))
            .map_err(err)?;
            ch.draw_series(std::iter::once(Rectangle::new(
                [(t.nominal, y - 0.3), (b.1, y + 0.3)],
                blue.stroke_width(1),
            )))
            .map_err(err)?;
            ch.draw_series(std::iter::once(Rectangle::new(
                [(t.nominal, y - 0.3), (b.2, y + 0.3)],
                red.mix(0.85).filled(),
            )))
            .map_err(err)?;
        }
        ch.draw_series(LineSeries::new(vec![(t.nominal, -0.5), (t.nominal, n as f64 - 0.5)], BLACK.stroke_width(2)))
            .map_err(err)?;
        draw_legend(&root, crate::legend_left(width, lw), 44, &entries)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
