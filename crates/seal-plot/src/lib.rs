//! SVG figures (plotters' SVG backend, no system fonts needed): line charts
//! for the reference figures and the stability heat map.
//!
//! Output is deterministic: the same data give the same bytes.
//!
//! # seal-plot: the figures of seal-flutter
//!
//! One job: turn curves and maps that the other layers computed into SVG
//! text. It knows nothing of seals; the paper crate (`seal-paper`) and the
//! command line (`seal-flutter`) use it.

/// Why a figure could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// An axis has fewer than two cells.
    #[error("a heat map needs at least 2 points per axis, got {nx} x {ny}")]
    TooFewPoints {
        /// Cells along x.
        nx: usize,
        /// Cells along y.
        ny: usize,
    },
    /// The values do not fill the grid.
    #[error("a heat map of {nx} x {ny} cells needs {} values, got {got}", nx * ny)]
    ValuesLength {
        /// Cells along x.
        nx: usize,
        /// Cells along y.
        ny: usize,
        /// Values given.
        got: usize,
    },
    /// The plotting backend failed.
    #[error("plotting failed: {0}")]
    Backend(String),
}

use plotters::coord::Shift;
use plotters::prelude::*;

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; empty keeps the series out of the legend.
    pub name: String,
    /// Points (x, y); non-finite points break the curve.
    pub points: Vec<(f64, f64)>,
    /// Dashed (true) or solid.
    pub dashed: bool,
    /// Palette index; `None` takes the series' position.
    pub color: Option<usize>,
}

impl Series {
    /// A solid curve.
    pub fn solid(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, dashed: false, color: None }
    }
    /// A dashed curve.
    pub fn dashed(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, dashed: true, color: None }
    }

    /// The same curve drawn in palette colour `k` (pairs of solid and
    /// dashed curves share a colour).
    pub fn colored(mut self, k: usize) -> Self {
        self.color = Some(k);
        self
    }
}

/// A line chart's axes.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// x range.
    pub x: (f64, f64),
    /// y range.
    pub y: (f64, f64),
    /// Put the legend in the lower right corner instead of the upper right.
    pub legend_low: bool,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(200, 30, 30),
    RGBColor(30, 90, 200),
    RGBColor(20, 140, 60),
    RGBColor(150, 60, 170),
    RGBColor(220, 130, 0),
];

fn err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Backend(e.to_string())
}

fn draw_series<'a, 'b: 'a, X: Ranged<ValueType = f64>, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>,
    series: &[Series],
    legend_low: bool,
) -> Result<(), PlotError> {
    for (k, s) in series.iter().enumerate() {
        let color = PALETTE[s.color.unwrap_or(k) % PALETTE.len()];
        let style = color.stroke_width(2);
        // Split at non-finite points.
        let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for &(x, y) in &s.points {
            if x.is_finite() && y.is_finite() {
                segments.last_mut().expect("non-empty").push((x, y));
            } else if !segments.last().expect("non-empty").is_empty() {
                segments.push(Vec::new());
            }
        }
        let mut labelled = false;
        for seg in segments.into_iter().filter(|s| !s.is_empty()) {
            let anno = if s.dashed {
                chart.draw_series(DashedLineSeries::new(seg, 6, 4, style)).map_err(err)?
            } else {
                chart.draw_series(LineSeries::new(seg, style)).map_err(err)?
            };
            // A series without a name (a marker line) stays out of the legend.
            if !labelled && !s.name.is_empty() {
                anno.label(s.name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
                labelled = true;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(if legend_low { SeriesLabelPosition::LowerRight } else { SeriesLabelPosition::UpperRight })
        .draw()
        .map_err(err)
}

fn mesh<'a, 'b: 'a, X, Y>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>,
    c: &Chart,
) -> Result<(), PlotError>
where
    X: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let (fx, fy) = (narrow_axis(c.x, c.log_x), narrow_axis(c.y, c.log_y));
    let label_x = move |v: &f64| narrow_tick(*v, fx.unwrap_or(3));
    let label_y = move |v: &f64| narrow_tick(*v, fy.unwrap_or(3));
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(c.x_label.as_str()).y_desc(c.y_label.as_str()).light_line_style(WHITE.mix(0.0));
    // Other axes keep plotters' default labels (and every figure its bytes).
    if fx.is_some() {
        mesh.x_label_formatter(&label_x);
    }
    if fy.is_some() {
        mesh.y_label_formatter(&label_y);
    }
    mesh.draw().map_err(err)
}

/// For a linear axis whose span is below 1 % of its magnitude (a p–V loop
/// at small amplitude), the significant digits its ticks need; `None` for
/// other axes, which keep plotters' default labels.
fn narrow_axis(range: (f64, f64), log: bool) -> Option<usize> {
    let (lo, hi) = range;
    let (span, mag) = ((hi - lo).abs(), lo.abs().max(hi.abs()));
    if log || !(span > 0.0 && span.is_finite()) || span >= 1e-2 * mag {
        return None;
    }
    // Digits to tell ticks a fifth of the span apart, plus one.
    Some(((mag / (span / 5.0)).log10().ceil() as usize + 1).clamp(3, 16))
}

/// A tick label with `digits` significant digits in exponent form.
fn narrow_tick(v: f64, digits: usize) -> String {
    format!("{v:.prec$e}", prec = digits - 1)
}

fn build(root: &DrawingArea<SVGBackend<'_>, Shift>, c: &Chart, series: &[Series]) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(err)?;
    let mut b = ChartBuilder::on(root);
    b.caption(c.title.as_str(), ("sans-serif", 20)).margin(12).x_label_area_size(45).y_label_area_size(70);
    let (x0, x1, y0, y1) = (c.x.0, c.x.1, c.y.0, c.y.1);
    match (c.log_x, c.log_y) {
        (false, false) => {
            let mut ch = b.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
            mesh(&mut ch, c)?;
            draw_series(&mut ch, series, c.legend_low)
        }
        (true, false) => {
            let mut ch = b.build_cartesian_2d((x0..x1).log_scale(), y0..y1).map_err(err)?;
            mesh(&mut ch, c)?;
            draw_series(&mut ch, series, c.legend_low)
        }
        (false, true) => {
            let mut ch = b.build_cartesian_2d(x0..x1, (y0..y1).log_scale()).map_err(err)?;
            mesh(&mut ch, c)?;
            draw_series(&mut ch, series, c.legend_low)
        }
        (true, true) => {
            let mut ch = b.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()).map_err(err)?;
            mesh(&mut ch, c)?;
            draw_series(&mut ch, series, c.legend_low)
        }
    }
}

/// Renders a line chart to an SVG string (800×560).
///
/// # Errors
/// A [`PlotError`] if plotters fails (for example an empty range).
pub fn line_chart(c: &Chart, series: &[Series]) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 560)).into_drawing_area();
        build(&root, c, series)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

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
}

fn cell_color(v: f64, scale: f64) -> RGBColor {
    // Unstable (W̃ > 0) red, stable blue, intensity √(|W̃|/max).
    let t = if scale > 0.0 { (v.abs() / scale).sqrt().min(1.0) } else { 0.0 };
    let fade = |c: f64| (255.0 - t * (255.0 - c)).round() as u8;
    if v > 0.0 { RGBColor(fade(200.0), fade(20.0), fade(20.0)) } else { RGBColor(fade(20.0), fade(70.0), fade(200.0)) }
}

/// Renders the heat map to an SVG string (900×640).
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
        let root = SVGBackend::with_string(&mut svg, (900, 640)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = ChartBuilder::on(&root)
            .caption(h.title.as_str(), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d((ex[0]..ex[nx]).log_scale(), ey[0]..ey[ny])
            .map_err(err)?;
        ch.configure_mesh().x_desc(h.x_label.as_str()).y_desc(h.y_label.as_str()).disable_mesh().draw().map_err(err)?;
        ch.draw_series((0..ny).flat_map(|iy| {
            let ex = &ex;
            let ey = &ey;
            (0..nx).map(move |ix| {
                let v = h.values[iy * nx + ix];
                Rectangle::new([(ex[ix], ey[iy]), (ex[ix + 1], ey[iy + 1])], cell_color(v, scale).filled())
            })
        }))
        .map_err(err)?;
        ch.draw_series(std::iter::once(Rectangle::new(
            [(ex[0], ey[0]), (ex[0], ey[0])],
            RGBColor(200, 20, 20).filled(),
        )))
        .map_err(err)?
        .label(h.legend.0)
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], RGBColor(200, 20, 20).filled()));
        ch.draw_series(std::iter::once(Rectangle::new(
            [(ex[0], ey[0]), (ex[0], ey[0])],
            RGBColor(20, 70, 200).filled(),
        )))
        .map_err(err)?
        .label(h.legend.1)
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], RGBColor(20, 70, 200).filled()));
        if !h.curve.is_empty() {
            ch.draw_series(
                h.curve
                    .iter()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|&p| Circle::new(p, 2, BLACK.filled())),
            )
            .map_err(err)?
            .label("critical St (W~ = 0)")
            .legend(|(x, y)| Circle::new((x + 6, y), 3, BLACK.filled()));
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw().map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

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
}

/// Renders a [`ModeChart`] to an SVG string (900×560): filled circles for the
/// value (red unstable, blue stable or neutral) with a zero line, hollow
/// squares joined by a grey line for the frequency.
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
    let vmax = c.modes.iter().fold(0.0f64, |a, m| a.max(m.value.abs()));
    let vpad = if vmax > 0.0 { 1.1 * vmax } else { 1.0 };
    let fmax = c.modes.iter().fold(0.0f64, |a, m| a.max(m.frequency));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = ChartBuilder::on(&root)
            .caption(c.title.as_str(), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .right_y_label_area_size(70)
            .build_cartesian_2d(x0..x1, -vpad..vpad)
            .map_err(err)?
            .set_secondary_coord(x0..x1, 0.0..(1.1 * fmax).max(1.0));
        ch.configure_mesh()
            .x_desc("nodal diameter ND (signed: + travels toward +z)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc(c.value_label.as_str())
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        ch.configure_secondary_axes().y_desc("frequency (Hz), grey squares").draw().map_err(err)?;
        ch.draw_series(LineSeries::new(vec![(x0, 0.0), (x1, 0.0)], BLACK.stroke_width(1))).map_err(err)?;
        let grey = RGBColor(120, 120, 120);
        let mut by_nd: Vec<(f64, f64)> = c.modes.iter().map(|m| (f64::from(m.nd), m.frequency)).collect();
        by_nd.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        ch.draw_secondary_series(LineSeries::new(by_nd.clone(), grey.stroke_width(1))).map_err(err)?;
        ch.draw_secondary_series(
            by_nd
                .iter()
                .map(|&(x, f)| Rectangle::new([(x - 0.12, f - 0.012 * fmax), (x + 0.12, f + 0.012 * fmax)], grey)),
        )
        .map_err(err)?;
        let (red, blue) = (PALETTE[1], PALETTE[2]);
        ch.draw_series(
            c.modes.iter().filter(|m| m.unstable).map(|m| Circle::new((f64::from(m.nd), m.value), 5, red.filled())),
        )
        .map_err(err)?
        .label("unstable")
        .legend(move |(x, y)| Circle::new((x + 9, y), 5, red.filled()));
        ch.draw_series(
            c.modes.iter().filter(|m| !m.unstable).map(|m| Circle::new((f64::from(m.nd), m.value), 5, blue.filled())),
        )
        .map_err(err)?
        .label("stable or neutral")
        .legend(move |(x, y)| Circle::new((x + 9, y), 5, blue.filled()));
        ch.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// One point of a Campbell chart: (speed, frequency in Hz, W in J).
pub type CampbellPoint = (f64, f64, f64);

/// A Campbell-style chart: every mode's frequency against speed, one grey
/// line per ND, each point a circle coloured by the sign of W (red
/// unstable, blue stable) and sized by |W|.
#[derive(Debug, Clone)]
pub struct Campbell {
    /// Title.
    pub title: String,
    /// Speed-axis label with units.
    pub speed_label: String,
    /// Per ND: its label and its points.
    pub lines: Vec<(String, Vec<CampbellPoint>)>,
}

/// Renders a [`Campbell`] chart to an SVG string (900×560).
///
/// # Errors
/// [`PlotError::TooFewPoints`] without points; [`PlotError::Backend`] if
/// plotters fails or a value is not finite.
pub fn campbell_chart(c: &Campbell) -> Result<String, PlotError> {
    let pts: Vec<&(f64, f64, f64)> = c.lines.iter().flat_map(|(_, v)| v).collect();
    if pts.is_empty() {
        return Err(PlotError::TooFewPoints { nx: 0, ny: 0 });
    }
    if pts.iter().any(|p| !(p.0.is_finite() && p.1.is_finite() && p.2.is_finite())) {
        return Err(PlotError::Backend("a point is not finite".into()));
    }
    let (s0, s1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let fmax = pts.iter().fold(0.0f64, |a, p| a.max(p.1));
    let wmax = pts.iter().fold(0.0f64, |a, p| a.max(p.2.abs()));
    let pad = 0.05 * (s1 - s0).max(1e-9);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = ChartBuilder::on(&root)
            .caption(c.title.as_str(), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d((s0 - pad)..(s1 + pad), 0.0..(1.1 * fmax).max(1.0))
            .map_err(err)?;
        ch.configure_mesh()
            .x_desc(c.speed_label.as_str())
            .y_desc("frequency (Hz); circles: W, red unstable, blue stable, area ~ |W|")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let grey = RGBColor(150, 150, 150);
        for (_, v) in &c.lines {
            ch.draw_series(LineSeries::new(v.iter().map(|p| (p.0, p.1)), grey.stroke_width(1))).map_err(err)?;
        }
        let (red, blue) = (PALETTE[1], PALETTE[2]);
        let size = |w: f64| if wmax > 0.0 { (3.0 + 9.0 * (w.abs() / wmax).sqrt()).round() as i32 } else { 3 };
        ch.draw_series(pts.iter().map(|p| {
            let color = if p.2 > 0.0 { red } else { blue };
            Circle::new((p.0, p.1), size(p.2), color.mix(0.8).filled())
        }))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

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
    let mut bars = t.bars.clone();
    bars.sort_by(|a, b| (a.2 - a.1).abs().total_cmp(&(b.2 - b.1).abs()));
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
            .x_label_formatter(&|v| format!("{v:.2e}"))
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
        }
        ch.draw_series(LineSeries::new(vec![(t.nominal, -0.5), (t.nominal, n as f64 - 0.5)], BLACK.stroke_width(2)))
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
