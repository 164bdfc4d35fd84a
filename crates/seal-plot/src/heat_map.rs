//! The stability-map heat map (W̃ over St and ẽh′) with overlaid points.

use crate::style::{Marker, fit_title};
use crate::{Axis, DESC_PX, Entry, PlotError, Sample, TICK_PX, default_tick, draw_legend, err, font, legend_width};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A heat map over (x log-scaled, y linear) with overlaid points; for the
/// stability map x = St, y = ẽh′ and the values are W̃.
#[derive(Debug, Clone)]
pub struct HeatMap {
    /// Title.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// Legend texts for positive and negative values.
    pub legend: (&'static str, &'static str),
    /// Cell centres along x (ascending, log-spaced).
    pub x: Vec<f64>,
    /// Cell centres along y (ascending, linearly spaced).
    pub y: Vec<f64>,
    /// Values, y-major: `values[iy * x.len() + ix]`.
    pub values: Vec<f64>,
    /// The critical-St curve: points (St, ẽh′).
    pub curve: Vec<(f64, f64)>,
    /// The colour bar's label with units ("W̃ (-)"); its black line at 0
    /// is the stability limit.
    pub bar_label: String,
}

fn cell_color(v: f64, scale: f64) -> RGBColor {
    // Unstable (W̃ > 0) red, stable blue, intensity √(|W̃|/max).
    let t = if scale > 0.0 { (v.abs() / scale).sqrt().min(1.0) } else { 0.0 };
    let fade = |c: f64| (255.0 - t * (255.0 - c)).round() as u8;
    if v > 0.0 { RGBColor(fade(200.0), fade(20.0), fade(20.0)) } else { RGBColor(fade(20.0), fade(70.0), fade(200.0)) }
}

/// The colour bar beside the map: the diverging scale symmetric about 0
/// (blue below, red above, intensity √(|v|/max) as the cells), its ticks
/// in engineering notation, and the stability limit v = 0 drawn across.
fn colour_bar(area: &DrawingArea<SVGBackend<'_>, Shift>, scale: f64, label: &str) -> Result<(), PlotError> {
    let s = if scale > 0.0 && scale.is_finite() { scale } else { 1.0 };
    let mut ch = ChartBuilder::on(area)
        .margin_top(44)
        .margin_bottom(57)
        .margin_right(8)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..1.0, -s..s)
        .map_err(err)?;
    let axis = Axis::linear(label, -s, s);
    let label_y = |v: &f64| axis.tick(*v);
    ch.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(axis.label.as_str())
        .y_label_formatter(&label_y)
        .y_labels(9)
        .y_label_style(font(TICK_PX))
        .axis_desc_style(font(DESC_PX))
        .draw()
        .map_err(err)?;
    let n = 120;
    ch.draw_series((0..n).map(|i| {
        let (a, b) = (-s + 2.0 * s * i as f64 / n as f64, -s + 2.0 * s * (i + 1) as f64 / n as f64);
        Rectangle::new([(0.0, a), (1.0, b)], cell_color(0.5 * (a + b), s).filled())
    }))
    .map_err(err)?;
    ch.draw_series(std::iter::once(PathElement::new(vec![(0.0, 0.0), (1.0, 0.0)], BLACK.stroke_width(2))))
        .map_err(err)?;
    ch.draw_series(std::iter::once(Rectangle::new([(0.0, -s), (1.0, s)], BLACK.stroke_width(1)))).map_err(err)?;
    Ok(())
}

/// Renders the heat map to an SVG string (1000×640: the map and its colour
/// bar, then the legend's column).
///
/// # Errors
/// A [`PlotError`] if plotters fails.
pub fn heat_map(h: &HeatMap) -> Result<String, PlotError> {
    let (nx, ny) = (h.x.len(), h.y.len());
    if nx < 2 || ny < 2 {
        return Err(PlotError::TooFewPoints { nx, ny });
    }
    if h.values.len() != nx * ny {
        return Err(PlotError::ValuesLength { nx, ny, got: h.values.len() });
    }
    let scale = h.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // Cell edges: geometric midpoints in x, arithmetic in y.
    let edges = |c: &[f64], log: bool| -> Vec<f64> {
        let mid = |a: f64, b: f64| if log { (a * b).sqrt() } else { 0.5 * (a + b) };
        let n = c.len();
        let mut e = Vec::with_capacity(n + 1);
        let first = if log { c[0] * c[0] / c[1] } else { 2.0 * c[0] - c[1] };
        e.push(mid(first, c[0]).max(if log { f64::MIN_POSITIVE } else { f64::MIN }));
        for w in c.windows(2) {
            e.push(mid(w[0], w[1]));
        }
        let last = if log { c[n - 1] * c[n - 1] / c[n - 2] } else { 2.0 * c[n - 1] - c[n - 2] };
        e.push(mid(c[n - 1], last));
        e
    };
    let ex = edges(&h.x, true);
    let ey = edges(&h.y, false);
    let mut entries = vec![
        Entry { name: h.legend.0.to_owned(), sample: Sample::Swatch { color: RGBColor(200, 20, 20), alpha: 1.0 } },
        Entry { name: h.legend.1.to_owned(), sample: Sample::Swatch { color: RGBColor(20, 70, 200), alpha: 1.0 } },
    ];
    if !h.curve.is_empty() {
        entries.push(Entry {
            name: "critical St (W̃ = 0)".into(),
            sample: Sample::Point { color: BLACK, marker: Marker::Circle, filled: true },
        });
    }
    let lw = legend_width(&entries);
    let width = 1000 + lw;
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (width, 640)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let (maps, _) = full.split_horizontally(1000);
        let (root, bar) = maps.split_horizontally(870);
        let (title, px) = fit_title(&h.title, 870.0);
        let mut ch = ChartBuilder::on(&root)
            .caption(title, font(px))
            .margin(12)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d((ex[0]..ex[nx]).log_scale(), ey[0]..ey[ny])
            .map_err(err)?;
        let label_x = |v: &f64| {
            let k = v.log10().round();
            if *v > 0.0 && (v.log10() - k).abs() < 1e-9 { crate::log_tick(*v) } else { String::new() }
        };
        let label_y = |v: &f64| default_tick::<plotters::coord::types::RangedCoordf64>(v);
        ch.configure_mesh()
            .x_desc(h.x_label.as_str())
            .y_desc(h.y_label.as_str())
            .x_labels(2 * ((ex[nx] / ex[0]).log10().floor().max(1.0) as usize))
            .x_label_formatter(&label_x)
            .y_label_formatter(&label_y)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        ch.draw_series((0..ny).flat_map(|iy| {
            let ex = &ex;
            let ey = &ey;
            (0..nx).map(move |ix| {
                let v = h.values[iy * nx + ix];
                Rectangle::new([(ex[ix], ey[iy]), (ex[ix + 1], ey[iy + 1])], cell_color(v, scale).filled())
            })
        }))
        .map_err(err)?;
        if !h.curve.is_empty() {
            ch.draw_series(
                h.curve
                    .iter()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|&p| Circle::new(p, 2, BLACK.filled())),
            )
            .map_err(err)?;
        }
        colour_bar(&bar, scale, &h.bar_label)?;
        draw_legend(&full, crate::legend_left(width, lw), 44, &entries)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}
