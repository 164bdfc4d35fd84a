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

/// A number in engineering notation with four significant digits: the
/// exponent a multiple of 3 (`191.8e3`, `12.50e-3`), none from 1 to 1000.
/// The digits are those of `{:.3e}` (correctly rounded, a carry moving
/// to the next power of ten: 0.09999999999999998 is `100.0e-3`).
pub fn engineering(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x.is_finite() { "0".to_owned() } else { format!("{x}") };
    }
    // "d.ddde±k": the four digits and the decimal exponent after rounding.
    let sci = format!("{:.3e}", x.abs());
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let e: i32 = exp.parse().unwrap_or(0);
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let e3 = 3 * e.div_euclid(3);
    let whole = 1 + usize::try_from(e - e3).unwrap_or(0);
    let sign = if x < 0.0 { "-" } else { "" };
    let text = format!("{sign}{}.{}", &digits[..whole], &digits[whole..]);
    if e3 == 0 { text } else { format!("{text}e{e3}") }
}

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
    /// Kept for callers of the first release; the legend is always beside
    /// the data now, outside it.
    pub legend_low: bool,
    /// x ranges shaded behind the curves, each with its legend text.
    pub bands: Vec<((f64, f64), String)>,
    /// Points marked on the chart (x, y, label), drawn as black diamonds
    /// with the label in the legend.
    pub points: Vec<(f64, f64, String)>,
}

impl Chart {
    /// A chart of `title` with its axis labels and ranges, linear axes,
    /// no bands and no marked points.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x: (f64, f64),
        y: (f64, f64),
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            log_x: false,
            log_y: false,
            x,
            y,
            legend_low: false,
            bands: Vec::new(),
            points: Vec::new(),
        }
    }
}

mod style;
pub(crate) use style::{Axis, DESC_PX, Entry, PALETTE, Sample, TICK_PX, draw_legend, font, legend_width, marker};
use style::{dash_of, fit_title, marker_of};

fn err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Backend(e.to_string())
}

/// The house frame of a chart on `root`: its title fitted to the width
/// (17 px, smaller to 12 px for a long one), a 12 px margin, 50 px under
/// the x axis, `y_labels` px beside the y axis and `legend` px kept clear
/// on the right for the legend.
fn frame<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, Shift>,
    title: &str,
    y_labels: u32,
    legend: u32,
) -> ChartBuilder<'a, 'static, SVGBackend<'b>> {
    let (title, px) = fit_title(title, f64::from(root.dim_in_pixel().0.saturating_sub(legend)));
    let mut b = ChartBuilder::on(root);
    b.caption(title, font(px)).margin(12).margin_right(12 + legend).x_label_area_size(50).y_label_area_size(y_labels);
    b
}

/// The legend column's left edge on a canvas `width` px wide whose
/// legend is `legend` px wide.
fn legend_left(width: u32, legend: u32) -> i32 {
    i32::try_from(width.saturating_sub(legend + 6)).unwrap_or(0)
}

/// The legend entries of `series` (named ones) and of the chart's bands
/// and points.
fn entries(c: &Chart, series: &[Series]) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    for (k, s) in series.iter().enumerate() {
        if s.name.is_empty() || out.iter().any(|e| e.name == s.name) {
            continue;
        }
        let ci = s.color.unwrap_or(k);
        out.push(Entry {
            name: s.name.clone(),
            sample: Sample::Line {
                color: PALETTE[ci % PALETTE.len()],
                dash: dash_of(ci, s.dashed),
                marker: marker_of(ci),
                width: 2,
            },
        });
    }
    for (_, name) in &c.bands {
        out.push(Entry { name: name.clone(), sample: Sample::Swatch { color: PALETTE[6], alpha: 0.25 } });
    }
    for (_, _, name) in &c.points {
        out.push(Entry {
            name: name.clone(),
            sample: Sample::Point { color: BLACK, marker: style::Marker::Diamond, filled: true },
        });
    }
    out
}

fn draw_series<'a, 'b: 'a, X: Ranged<ValueType = f64>, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>,
    c: &Chart,
    series: &[Series],
) -> Result<(), PlotError> {
    for ((x0, x1), _) in &c.bands {
        let band = [(*x0, c.y.0), (*x1, c.y.1)];
        chart.draw_series(std::iter::once(Rectangle::new(band, PALETTE[6].mix(0.25).filled()))).map_err(err)?;
    }
    for (k, s) in series.iter().enumerate() {
        let ci = s.color.unwrap_or(k);
        let color = PALETTE[ci % PALETTE.len()];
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
        for seg in segments.into_iter().filter(|s| !s.is_empty()) {
            match dash_of(ci, s.dashed) {
                Some((on, off)) => {
                    chart.draw_series(DashedLineSeries::new(seg.clone(), on, off, style)).map_err(err)?;
                }
                None => {
                    chart.draw_series(LineSeries::new(seg.clone(), style)).map_err(err)?;
                }
            }
            // The colour's marker at about eight places along the curve
            // (at the middle of a two-point marker line), so that curves
            // differ by shape as well as by hue.
            let m = marker_of(ci);
            if m != style::Marker::None {
                let at: Vec<(f64, f64)> = if seg.len() <= 2 {
                    vec![(0.5 * (seg[0].0 + seg[seg.len() - 1].0), 0.5 * (seg[0].1 + seg[seg.len() - 1].1))]
                } else {
                    let step = (seg.len() / 8).max(1);
                    seg.iter().skip(step / 2).step_by(step).copied().collect()
                };
                chart.draw_series(at.into_iter().map(|p| marker(p, m, color, 4, true))).map_err(err)?;
            }
        }
    }
    for &(x, y, _) in &c.points {
        chart.draw_series(std::iter::once(marker((x, y), style::Marker::Diamond, BLACK, 6, true))).map_err(err)?;
    }
    Ok(())
}

fn mesh<'a, 'b: 'a, X, Y>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>,
    c: &Chart,
) -> Result<(Axis, Axis), PlotError>
where
    X: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let (fx, fy) = (narrow_axis(c.x, c.log_x), narrow_axis(c.y, c.log_y));
    let (ax, ay) = (Axis::linear(&c.x_label, c.x.0, c.x.1), Axis::linear(&c.y_label, c.y.0, c.y.1));
    // A log axis labels its decades only (the light ticks between them
    // would repeat "10.0"); a narrow axis keeps its exponent form; other
    // axes read in their prefixed unit.
    let label = |log: bool, narrow: Option<usize>, axis: &Axis, v: f64| {
        if log {
            let k = v.log10().round();
            if v > 0.0 && (v.log10() - k).abs() < 1e-9 { log_tick(v) } else { String::new() }
        } else if let Some(digits) = narrow {
            narrow_tick(v, digits)
        } else {
            axis.tick(v)
        }
    };
    let (ax2, ay2) = (ax.clone(), ay.clone());
    let label_x = move |v: &f64| label(c.log_x, fx, &ax2, *v);
    let label_y = move |v: &f64| label(c.log_y, fy, &ay2, *v);
    let x_desc = if c.log_x || fx.is_some() { c.x_label.clone() } else { ax.label.clone() };
    let y_desc = if c.log_y || fy.is_some() { c.y_label.clone() } else { ay.label.clone() };
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(x_desc).y_desc(y_desc).light_line_style(WHITE.mix(0.0));
    mesh.x_label_formatter(&label_x).y_label_formatter(&label_y);
    mesh.label_style(font(TICK_PX)).axis_desc_style(font(DESC_PX));
    // Twice as many labels as decades: plotters then puts its labels on
    // the decades only (more would add light ticks, the last of which
    // lands on the next decade and prints it twice).
    let decades = |(a, b): (f64, f64)| 2 * ((b / a).abs().log10().floor().max(1.0) as usize);
    if c.log_x {
        mesh.x_labels(decades(c.x));
    }
    if c.log_y {
        mesh.y_labels(decades(c.y));
    }
    mesh.draw().map_err(err)?;
    Ok((ax, ay))
}

/// A log axis's end values, labelled where the nearest labelled decade
/// is more than a third of a decade away, so that no decade of the axis
/// goes without a number.
fn log_ends<X, Y>(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    chart: &ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
    c: &Chart,
) -> Result<(), PlotError>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    // The decades plotters labels, found as plotters finds them (from
    // 10^⌈ln lo / ln 10⌉, times ten while ≤ hi), which can miss an end
    // that is itself a decade by a rounding.
    let far = |v: f64, lo: f64, hi: f64| {
        let mut d = 10f64.powf((lo.ln() / 10f64.ln()).ceil());
        let mut nearest = f64::INFINITY;
        while d <= hi {
            nearest = nearest.min((v.log10() - d.log10()).abs());
            d *= 10.0;
        }
        nearest > 1.0 / 3.0
    };
    let area = chart.plotting_area();
    let (w, h) = area.dim_in_pixel();
    let (bx, by) = area.get_base_pixel();
    let (w, h) = (i32::try_from(w).unwrap_or(0), i32::try_from(h).unwrap_or(0));
    let style = |pos| TextStyle::from(font(TICK_PX)).color(&BLACK).pos(pos);
    if c.log_x {
        let (lo, hi) = (c.x.0.min(c.x.1), c.x.0.max(c.x.1));
        for (v, x) in [(lo, bx), (hi, bx + w)] {
            if far(v, lo, hi) {
                let at = (x, by + h + 8);
                root.draw(&Text::new(log_end(v), at, style(Pos::new(HPos::Center, VPos::Top)))).map_err(err)?;
            }
        }
    }
    if c.log_y {
        let (lo, hi) = (c.y.0.min(c.y.1), c.y.0.max(c.y.1));
        for (v, y) in [(lo, by + h), (hi, by)] {
            if far(v, lo, hi) {
                root.draw(&Text::new(log_end(v), (bx - 8, y), style(Pos::new(HPos::Right, VPos::Center))))
                    .map_err(err)?;
            }
        }
    }
    Ok(())
}

/// An end value of a log axis in two significant digits: 0.3, 25, 3×10⁻⁵.
fn log_end(v: f64) -> String {
    if (1e-3..1e4).contains(&v.abs()) {
        let k = v.abs().log10().floor() as i32;
        let d = usize::try_from((1 - k).max(0)).unwrap_or(0);
        format!("{v:.d$}")
    } else {
        let k = v.abs().log10().floor() as i32;
        format!("{:.1}×10{}", v / 10f64.powi(k), style::superscript(k))
    }
}

/// plotters' default tick label of an axis of type `R`, without the sign
/// of a zero: a tick that is a sum of steps lands at −1e-17 and printed as
/// "-0.0", which reads as a value below zero.
pub(crate) fn default_tick<R: plotters::coord::ranged1d::ValueFormatter<f64>>(v: &f64) -> String {
    let text = R::format(v);
    match text.strip_prefix('-') {
        Some(rest) if rest.parse::<f64>() == Ok(0.0) => rest.to_owned(),
        _ => text,
    }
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

/// A tick of a logarithmic axis: a power of ten as 10ᵏ (0.01 … 1000
/// written out), any other value in engineering notation.
pub(crate) fn log_tick(v: f64) -> String {
    let k = v.log10().round();
    if v > 0.0 && (v.log10() - k).abs() < 1e-9 {
        let k = k as i32;
        if (-2..=3).contains(&k) {
            return format!("{}", 10f64.powi(k));
        }
        return format!("10{}", style::superscript(k));
    }
    engineering(v)
}

/// A tick label with `digits` significant digits in exponent form.
fn narrow_tick(v: f64, digits: usize) -> String {
    format!("{v:.prec$e}", prec = digits - 1)
}

fn build(root: &DrawingArea<SVGBackend<'_>, Shift>, c: &Chart, series: &[Series]) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(err)?;
    let legend = entries(c, series);
    let lw = legend_width(&legend);
    let mut b = frame(root, c.title.as_str(), 80, lw);
    let (x0, x1, y0, y1) = (c.x.0, c.x.1, c.y.0, c.y.1);
    match (c.log_x, c.log_y) {
        (false, false) => {
            let mut ch = b.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
            mesh(&mut ch, c)?;
            log_ends(root, &ch, c)?;
            draw_series(&mut ch, c, series)?;
        }
        (true, false) => {
            let mut ch = b.build_cartesian_2d((x0..x1).log_scale(), y0..y1).map_err(err)?;
            mesh(&mut ch, c)?;
            log_ends(root, &ch, c)?;
            draw_series(&mut ch, c, series)?;
        }
        (false, true) => {
            let mut ch = b.build_cartesian_2d(x0..x1, (y0..y1).log_scale()).map_err(err)?;
            mesh(&mut ch, c)?;
            log_ends(root, &ch, c)?;
            draw_series(&mut ch, c, series)?;
        }
        (true, true) => {
            let mut ch = b.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()).map_err(err)?;
            mesh(&mut ch, c)?;
            log_ends(root, &ch, c)?;
            draw_series(&mut ch, c, series)?;
        }
    }
    draw_legend(root, legend_left(root.dim_in_pixel().0, lw), 44, &legend)
}

/// Renders a line chart to an SVG string: 800×560 px for the data and
/// its axes, wider by the legend's column.
///
/// # Errors
/// A [`PlotError`] if plotters fails (for example an empty range).
pub fn line_chart(c: &Chart, series: &[Series]) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let width = 800 + legend_width(&entries(c, series));
        let root = SVGBackend::with_string(&mut svg, (width, 560)).into_drawing_area();
        build(&root, c, series)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

mod campbell;
mod heat_map;
pub mod layout;
mod mode_chart;
mod probability;
mod sketch;
mod tornado;

pub use campbell::{Campbell, CampbellPoint, campbell_chart};
pub use heat_map::{HeatMap, heat_map};
pub use mode_chart::{ModeChart, ModePoint, mode_chart};
pub use probability::{Probability, probability_chart};
pub use sketch::{Arrow, Fill, Sketch, SketchBox, sketch_chart};
pub use tornado::{Tornado, tornado_chart};

#[cfg(test)]
mod tests {
    use super::engineering;

    #[test]
    fn log_ticks_are_powers_of_ten() {
        assert_eq!(super::log_tick(1e-7), "10⁻⁷");
        assert_eq!(super::log_tick(1e6), "10⁶");
        assert_eq!(super::log_tick(1e-12), "10⁻¹²");
        assert_eq!(super::log_tick(0.01), "0.01");
        assert_eq!(super::log_tick(1000.0), "1000");
        assert_eq!(super::log_tick(1.0), "1");
        assert_eq!(super::log_tick(3e5), "300.0e3");
    }

    #[test]
    fn engineering_notation_has_four_digits_and_exponents_in_threes() {
        assert_eq!(engineering(191_775.731_9), "191.8e3");
        assert_eq!(engineering(2e5), "200.0e3");
        assert_eq!(engineering(0.0125), "12.50e-3");
        assert_eq!(engineering(300.0), "300.0");
        assert_eq!(engineering(3.95e-3), "3.950e-3");
        assert_eq!(engineering(-1.5), "-1.500");
        assert_eq!(engineering(999.96), "1.000e3");
        assert_eq!(engineering(0.0), "0");
        // A carry into the next power of ten keeps four digits.
        assert_eq!(engineering(0.09999999999999998), "100.0e-3");
        assert_eq!(engineering(-0.09999999999999998), "-100.0e-3");
        assert_eq!(engineering(9.99951e-7), "1.000e-6");
        assert_eq!(engineering(99.994), "99.99");
        assert_eq!(engineering(1e-300), "1.000e-300");
        assert_eq!(engineering(f64::MAX), "179.8e306");
    }
}

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
