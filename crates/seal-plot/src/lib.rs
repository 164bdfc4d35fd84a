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

/// A tick label in engineering notation on a linear axis spanning `span`:
/// a tick within 1e-9 of the span from zero is "0". plotters places the
/// ticks as sums of steps, so the one meant to be zero lands at a rounding
/// error (−3.388e-21) that [`engineering`] would print as a value.
pub(crate) fn engineering_tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() { "0".to_owned() } else { engineering(v) }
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

/// The house frame of a chart on `root`: `title` in 20 px sans-serif, a
/// 12 px margin, 45 px under the x axis and `y_labels` px beside the y axis.
fn frame<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, Shift>,
    title: &str,
    y_labels: u32,
) -> ChartBuilder<'a, 'static, SVGBackend<'b>> {
    let mut b = ChartBuilder::on(root);
    b.caption(title, ("sans-serif", 20)).margin(12).x_label_area_size(45).y_label_area_size(y_labels);
    b
}

/// Draws the series labels at `position` on a translucent white box with a
/// black border.
fn legend<'a, 'b: 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(position)
        .draw()
        .map_err(err)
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
                // The legend's sample is dashed like its curve.
                let dashed = s.dashed;
                anno.label(s.name.clone()).legend(move |(x, y)| {
                    // Composed elements are placed relative to the anchor (x, y).
                    let seg = |a: i32, b: i32| PathElement::new(vec![(a, 0), (b, 0)], color.stroke_width(2));
                    // Three pieces either way (one type): gaps for a dashed curve.
                    let (a, b) = if dashed { ((0, 5), (8, 13)) } else { ((0, 8), (7, 14)) };
                    EmptyElement::at((x, y)) + seg(a.0, a.1) + seg(b.0, b.1) + seg(if dashed { 16 } else { 13 }, 20)
                });
                labelled = true;
            }
        }
    }
    legend(chart, if legend_low { SeriesLabelPosition::LowerRight } else { SeriesLabelPosition::UpperRight })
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
    let (ex, ey) = (wide_axis(c.x, c.log_x), wide_axis(c.y, c.log_y));
    let (lx, ly) = (wide_log_axis(c.x, c.log_x), wide_log_axis(c.y, c.log_y));
    // Other axes keep plotters' default labels ([`default_tick`]).
    let label = |wide: bool, log: bool, narrow: Option<usize>, span: f64, v: f64| {
        if log {
            Some(log_tick(v))
        } else if wide {
            Some(engineering_tick(v, span))
        } else {
            narrow.map(|digits| narrow_tick(v, digits))
        }
    };
    let (sx, sy) = (c.x.1 - c.x.0, c.y.1 - c.y.0);
    let label_x = move |v: &f64| label(ex, lx, fx, sx, *v).unwrap_or_else(|| default_tick::<X>(v));
    let label_y = move |v: &f64| label(ey, ly, fy, sy, *v).unwrap_or_else(|| default_tick::<Y>(v));
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(c.x_label.as_str()).y_desc(c.y_label.as_str()).light_line_style(WHITE.mix(0.0));
    mesh.x_label_formatter(&label_x).y_label_formatter(&label_y);
    mesh.draw().map_err(err)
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

/// A linear axis whose magnitude is below 1e-2 or from 1e4 up, where
/// plotters' plain labels read "0.00006" or "250000.0": its ticks are in
/// engineering notation ([`engineering`]). A narrow axis (see
/// [`narrow_axis`]) keeps its exponent form.
fn wide_axis(range: (f64, f64), log: bool) -> bool {
    let mag = range.0.abs().max(range.1.abs());
    !log && narrow_axis(range, log).is_none() && mag.is_finite() && mag > 0.0 && !(1e-2..1e4).contains(&mag)
}

/// A logarithmic axis reaching below 1e-2 or to 1e4 and beyond, where
/// plotters' plain labels read "9.99999e-5" or "1000000.0": its ticks are
/// powers of ten ([`log_tick`]).
fn wide_log_axis(range: (f64, f64), log: bool) -> bool {
    let (lo, hi) = (range.0.abs().min(range.1.abs()), range.0.abs().max(range.1.abs()));
    log && lo > 0.0 && hi.is_finite() && (lo < 1e-2 || hi >= 1e4)
}

/// A tick of a logarithmic axis: a power of ten as 10ᵏ (0.01 … 1000
/// written out), any other value in engineering notation.
fn log_tick(v: f64) -> String {
    let k = v.log10().round();
    if v > 0.0 && (v.log10() - k).abs() < 1e-9 {
        let k = k as i32;
        if (-2..=3).contains(&k) {
            return format!("{}", 10f64.powi(k));
        }
        const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
        let digits: String = k.unsigned_abs().to_string().chars().map(|d| SUP[d as usize - '0' as usize]).collect();
        return format!("10{}{digits}", if k < 0 { "⁻" } else { "" });
    }
    engineering(v)
}

/// A tick label with `digits` significant digits in exponent form.
fn narrow_tick(v: f64, digits: usize) -> String {
    format!("{v:.prec$e}", prec = digits - 1)
}

fn build(root: &DrawingArea<SVGBackend<'_>, Shift>, c: &Chart, series: &[Series]) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(err)?;
    let mut b = frame(root, c.title.as_str(), 70);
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

mod campbell;
mod heat_map;
mod mode_chart;
mod sketch;
mod tornado;

pub use campbell::{Campbell, CampbellPoint, campbell_chart};
pub use heat_map::{HeatMap, heat_map};
pub use mode_chart::{ModeChart, ModePoint, mode_chart};
pub use sketch::{Fill, Sketch, SketchBox, sketch_chart};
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
