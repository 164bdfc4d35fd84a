//! The stability-map heat map (W̃ over St and ẽh′) with overlaid points.

use crate::{PlotError, default_tick, engineering_tick, err};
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
    let label_y = |v: &f64| engineering_tick(*v, 2.0 * s);
    ch.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        .y_label_formatter(&label_y)
        .y_labels(9)
        .y_label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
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

/// Renders the heat map to an SVG string (1000×640: the map and its colour bar).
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
    let mut svg = String::new();
    {
        let full = SVGBackend::with_string(&mut svg, (1000, 640)).into_drawing_area();
        full.fill(&WHITE).map_err(err)?;
        let (root, bar) = full.split_horizontally(870);
        let mut ch = ChartBuilder::on(&root)
            .caption(h.title.as_str(), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d((ex[0]..ex[nx]).log_scale(), ey[0]..ey[ny])
            .map_err(err)?;
        let label_y = |v: &f64| default_tick::<plotters::coord::types::RangedCoordf64>(v);
        ch.configure_mesh()
            .x_desc(h.x_label.as_str())
            .y_desc(h.y_label.as_str())
            .y_label_formatter(&label_y)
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
        // The legend's two swatches: an empty rectangle each, labelled.
        for (colour, label) in [(RGBColor(200, 20, 20), h.legend.0), (RGBColor(20, 70, 200), h.legend.1)] {
            ch.draw_series(std::iter::once(Rectangle::new([(ex[0], ey[0]), (ex[0], ey[0])], colour.filled())))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], colour.filled()));
        }
        if !h.curve.is_empty() {
            ch.draw_series(
                h.curve
                    .iter()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|&p| Circle::new(p, 2, BLACK.filled())),
            )
            .map_err(err)?
            .label("critical St (W̃ = 0)")
            .legend(|(x, y)| Circle::new((x + 6, y), 3, BLACK.filled()));
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw().map_err(err)?;
        colour_bar(&bar, scale, &h.bar_label)?;
        full.present().map_err(err)?;
    }
    Ok(svg)
}
