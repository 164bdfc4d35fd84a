//! The one style of every figure: text sizes a printed page reads (≥ 12
//! px), the Okabe–Ito palette with a marker per colour so that no two
//! series differ by hue alone, legends outside the data, and axis units
//! with an SI prefix (µJ, kPa, mm, krpm) instead of mantissas on the ticks.

use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendCoord, DrawingErrorKind};

use crate::{PlotError, err};

/// The Okabe–Ito palette (colour-blind safe): black, vermillion (the
/// unstable side), blue (the stable side), bluish green, reddish purple,
/// orange, sky blue, yellow.
pub(crate) const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(213, 94, 0),
    RGBColor(0, 114, 178),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(240, 228, 66),
];

/// Tick labels and notes, px.
pub(crate) const TICK_PX: f64 = 13.0;
/// Axis titles, px.
pub(crate) const DESC_PX: f64 = 14.0;
/// Chart titles, px (smaller, to 12 px, when a title is long).
pub(crate) const TITLE_PX: f64 = 17.0;

/// A font of `px` pixels: plotters' SVG backend writes a font of size s as
/// s/1.24 px.
pub(crate) fn font(px: f64) -> FontDesc<'static> {
    ("sans-serif", px * 1.24).into_font()
}

/// The estimated width of `text` at `px`, as [`crate::layout`] estimates it.
pub(crate) fn text_width(text: &str, px: f64) -> f64 {
    crate::layout::GLYPH_WIDTH * px * crate::layout::glyphs(text) as f64
}

/// A title that fits `width` px: at [`TITLE_PX`], else smaller down to
/// 12 px, else cut with an ellipsis.
pub(crate) fn fit_title(title: &str, width: f64) -> (String, f64) {
    let room = width - 24.0;
    let px = (room / text_width(title, 1.0)).clamp(12.0, TITLE_PX);
    if text_width(title, px) <= room {
        return (title.to_owned(), px);
    }
    let mut t: String = title.to_owned();
    while !t.is_empty() && text_width(&t, 12.0) + text_width("…", 12.0) > room {
        t.pop();
    }
    (format!("{}…", t.trim_end()), 12.0)
}

/// A point marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marker {
    /// No marker (colour 0, black, is told by having none).
    None,
    /// An upward triangle.
    Triangle,
    /// A circle.
    Circle,
    /// A square.
    Square,
    /// A diamond.
    Diamond,
    /// A diagonal cross.
    Cross,
}

/// The marker of palette colour `k`: each colour its own shape.
pub(crate) fn marker_of(k: usize) -> Marker {
    [Marker::None, Marker::Triangle, Marker::Circle, Marker::Square, Marker::Diamond, Marker::Cross][k % 6]
}

/// A dash pattern (dash, gap in px); solid is `None`.
pub(crate) type Dash = Option<(u32, u32)>;

/// The line of palette colour `k`: solid for the first six colours,
/// dotted beyond (their markers repeat).
pub(crate) fn dash_of(k: usize, dashed: bool) -> Dash {
    if dashed {
        Some((6, 4))
    } else if k % PALETTE.len() >= 6 {
        Some((2, 3))
    } else {
        None
    }
}

/// A marker of `size` px at a point: one element type for every shape,
/// drawn with the backend's own primitives.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MarkerElement<C> {
    at: C,
    shape: Marker,
    color: RGBColor,
    size: i32,
    filled: bool,
}

impl<'a, C> PointCollection<'a, C> for &'a MarkerElement<C> {
    type Point = &'a C;
    type IntoIter = std::iter::Once<&'a C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<C, DB: DrawingBackend> Drawable<DB> for MarkerElement<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let Some((x, y)) = pos.next() else { return Ok(()) };
        let s = self.size;
        let style = if self.filled { self.color.filled() } else { self.color.stroke_width(2) };
        let outline = |backend: &mut DB, mut pts: Vec<BackendCoord>| {
            if self.filled {
                backend.fill_polygon(pts, &style)
            } else {
                pts.push(pts[0]);
                backend.draw_path(pts, &style)
            }
        };
        match self.shape {
            Marker::None => Ok(()),
            Marker::Circle => backend.draw_circle((x, y), s.unsigned_abs(), &style, self.filled),
            Marker::Square => backend.draw_rect((x - s, y - s), (x + s, y + s), &style, self.filled),
            Marker::Triangle => outline(backend, vec![(x, y - s - 1), (x + s + 1, y + s), (x - s - 1, y + s)]),
            Marker::Diamond => outline(backend, vec![(x, y - s - 1), (x + s + 1, y), (x, y + s + 1), (x - s - 1, y)]),
            Marker::Cross => {
                let line = self.color.stroke_width(2);
                backend.draw_line((x - s, y - s), (x + s, y + s), &line)?;
                backend.draw_line((x - s, y + s), (x + s, y - s), &line)
            }
        }
    }
}

/// `shape` of `size` px at `at`, filled or drawn in outline.
pub(crate) fn marker<C>(at: C, shape: Marker, color: RGBColor, size: i32, filled: bool) -> MarkerElement<C> {
    MarkerElement { at, shape, color, size, filled }
}

/// Labels placed so that none covers another: each new label's box
/// (px: left, top, right, bottom) is kept only where it is free and
/// inside the canvas.
#[derive(Debug, Default)]
pub(crate) struct Placer {
    taken: Vec<(f64, f64, f64, f64)>,
    canvas: (f64, f64),
}

impl Placer {
    /// A placer over a canvas of `width` × `height` px.
    pub(crate) fn new(width: u32, height: u32) -> Self {
        Self { taken: Vec::new(), canvas: (f64::from(width), f64::from(height)) }
    }

    /// Keeps `b` and says true when it is inside the canvas and clear of
    /// every kept box (2 px apart).
    pub(crate) fn take(&mut self, b: (f64, f64, f64, f64)) -> bool {
        let inside = b.0 >= 0.0 && b.1 >= 0.0 && b.2 <= self.canvas.0 && b.3 <= self.canvas.1;
        let clear =
            self.taken.iter().all(|t| b.2 + 2.0 <= t.0 || t.2 + 2.0 <= b.0 || b.3 + 2.0 <= t.1 || t.3 + 2.0 <= b.1);
        if inside && clear {
            self.taken.push(b);
        }
        inside && clear
    }
}

/// What a legend entry shows beside its text.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Sample {
    /// A line with its dash and marker.
    Line { color: RGBColor, dash: Dash, marker: Marker, width: u32 },
    /// A marker alone.
    Point { color: RGBColor, marker: Marker, filled: bool },
    /// A filled swatch (`alpha` of the colour).
    Swatch { color: RGBColor, alpha: f64 },
}

/// One legend entry.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    pub name: String,
    pub sample: Sample,
}

/// How a verdict is drawn in every chart, in its legend sample and its
/// points alike: unstable a filled vermillion triangle ([`UNSTABLE`]),
/// stable an open blue circle ([`STABLE`]), told apart by shape as well as
/// hue.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Glyph {
    marker: Marker,
    color: RGBColor,
    filled: bool,
}

/// An unstable mode's glyph.
pub(crate) const UNSTABLE: Glyph = Glyph { marker: Marker::Triangle, color: PALETTE[1], filled: true };
/// A stable (or neutral) mode's glyph.
pub(crate) const STABLE: Glyph = Glyph { marker: Marker::Circle, color: PALETTE[2], filled: false };

impl Glyph {
    /// Its legend entry, named `name`.
    pub(crate) fn entry(self, name: &str) -> Entry {
        Entry {
            name: name.into(),
            sample: Sample::Point { color: self.color, marker: self.marker, filled: self.filled },
        }
    }

    /// Its marker at `at`, `size` px.
    pub(crate) fn at<C>(self, at: C, size: i32) -> MarkerElement<C> {
        marker(at, self.marker, self.color, size, self.filled)
    }
}

/// Legend rows are this far apart, px.
const ROW_PX: i32 = 22;

/// The width a legend of `entries` takes to the right of the data, px
/// (0 without entries): the longest text, its sample and margins.
pub(crate) fn legend_width(entries: &[Entry]) -> u32 {
    entries.iter().map(|e| text_width(&e.name, TICK_PX) + 48.0).fold(0.0, f64::max).ceil() as u32
}

/// Draws `entries` on `root` from (`left`, `top`) down, px: outside the
/// data area, which the caller keeps clear of this column.
pub(crate) fn draw_legend(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    left: i32,
    top: i32,
    entries: &[Entry],
) -> Result<(), PlotError> {
    for (i, e) in entries.iter().enumerate() {
        let y = top + ROW_PX * i as i32 + ROW_PX / 2;
        match e.sample {
            Sample::Line { color, dash, marker: m, width } => {
                let style = color.stroke_width(width);
                match dash {
                    None => root.draw(&PathElement::new(vec![(left, y), (left + 30, y)], style)).map_err(err)?,
                    Some((on, off)) => {
                        let mut x = left;
                        while x < left + 30 {
                            let to = (x + on as i32).min(left + 30);
                            root.draw(&PathElement::new(vec![(x, y), (to, y)], style)).map_err(err)?;
                            x = to + off as i32;
                        }
                    }
                }
                root.draw(&marker((left + 15, y), m, color, 4, true)).map_err(err)?;
            }
            Sample::Point { color, marker: m, filled } => {
                root.draw(&marker((left + 15, y), m, color, 5, filled)).map_err(err)?;
            }
            Sample::Swatch { color, alpha } => {
                root.draw(&Rectangle::new([(left + 2, y - 6), (left + 28, y + 6)], color.mix(alpha).filled()))
                    .map_err(err)?;
                root.draw(&Rectangle::new([(left + 2, y - 6), (left + 28, y + 6)], color.stroke_width(1)))
                    .map_err(err)?;
            }
        }
        let style = TextStyle::from(font(TICK_PX)).color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(e.name.clone(), (left + 36, y), style)).map_err(err)?;
    }
    Ok(())
}

/// A linear axis's label and tick format: values of magnitude below 0.1
/// or from 10⁴ up are shown in the unit with an SI prefix (µJ, kPa, mm,
/// krpm), or with a ×10ᵏ factor in the label where the unit takes no
/// prefix, so that the ticks read 50 instead of 50.00e-6.
#[derive(Debug, Clone)]
pub(crate) struct Axis {
    /// The label with its prefixed unit.
    pub label: String,
    /// Tick values are divided by this.
    pub factor: f64,
    /// Decimals of a tick.
    pub decimals: usize,
    /// A tick within this of zero is "0".
    zero: f64,
}

/// Units that take an SI prefix, longest first.
const PREFIXABLE: [&str; 9] = ["J/rad^2", "J/rad²", "m/s", "rpm", "Hz", "Pa", "J", "m", "W"];

/// `k` in superscript digits: −3 is ⁻³.
pub(crate) fn superscript(k: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let digits: String = k.unsigned_abs().to_string().chars().map(|d| SUP[d as usize - '0' as usize]).collect();
    format!("{}{digits}", if k < 0 { "⁻" } else { "" })
}

impl Axis {
    /// The axis of `label` over `lo..hi`.
    pub(crate) fn linear(label: &str, lo: f64, hi: f64) -> Self {
        let mag = lo.abs().max(hi.abs());
        let p = if !(mag.is_finite() && mag > 0.0) || (0.1..1e4).contains(&mag) {
            0
        } else {
            3 * (mag.log10().floor() as i32).div_euclid(3)
        };
        let factor = 10f64.powi(p);
        let span = ((hi - lo).abs() / factor).max(f64::MIN_POSITIVE);
        let decimals = (-(span / 10.0).log10()).ceil().clamp(0.0, 6.0) as usize;
        let label = if p == 0 { label.to_owned() } else { Self::prefixed(label, p) };
        Self { label, factor, decimals, zero: 1e-9 * (hi - lo).abs() }
    }

    fn prefixed(label: &str, p: i32) -> String {
        let prefix = match p {
            -15 => "f",
            -12 => "p",
            -9 => "n",
            -6 => "µ",
            -3 => "m",
            3 => "k",
            6 => "M",
            9 => "G",
            12 => "T",
            _ => "",
        };
        let times = format!("×10{}", superscript(p));
        let Some(open) = label.rfind('(') else { return format!("{label} ({times})") };
        let inner = &label[open + 1..];
        let unit = PREFIXABLE.iter().find(|u| {
            inner.starts_with(**u) && inner[u.len()..].chars().next().is_none_or(|c| c == ')' || c == ',' || c == ' ')
        });
        match unit {
            Some(u) if !prefix.is_empty() => format!("{}({prefix}{u}{}", &label[..open], &inner[u.len()..]),
            _ if ["-)", "-,", "–)", "–,"].iter().any(|d| inner.starts_with(d)) => {
                let dash = inner.chars().next().map_or(1, char::len_utf8);
                format!("{}({times}{}", &label[..open], &inner[dash..])
            }
            _ => format!("{}({times} {inner}", &label[..open]),
        }
    }

    /// The tick label of `v`.
    pub(crate) fn tick(&self, v: f64) -> String {
        if v.abs() <= self.zero {
            return "0".to_owned();
        }
        let text = format!("{:.*}", self.decimals, v / self.factor);
        match text.strip_prefix('-') {
            Some(rest) if rest.parse::<f64>() == Ok(0.0) => rest.to_owned(),
            _ => text,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_take_a_prefix_and_ticks_lose_their_mantissa() {
        let a = Axis::linear("W (J per cycle)", -5e-5, 5e-5);
        assert_eq!(a.label, "W (µJ per cycle)");
        assert_eq!(a.tick(2e-5), "20");
        assert_eq!(a.tick(-3.3e-21), "0");
        let a = Axis::linear("p (Pa)", 1e5, 2e5);
        assert_eq!((a.label.as_str(), a.tick(1.5e5).as_str()), ("p (kPa)", "150"));
        let a = Axis::linear("speed (rpm)", 0.0, 12000.0);
        assert_eq!((a.label.as_str(), a.tick(8000.0).as_str()), ("speed (krpm)", "8"));
        let a = Axis::linear("z (m)", 0.0, 0.012);
        assert_eq!((a.label.as_str(), a.tick(0.004).as_str()), ("z (mm)", "4"));
        let a = Axis::linear("ζ (-)", -2e-3, 2e-3);
        assert_eq!((a.label.as_str(), a.tick(-1e-3).as_str()), ("ζ (×10⁻³)", "-1.0"));
        let a = Axis::linear("leakage (kg/s)", 0.0, 0.03);
        assert_eq!(a.label, "leakage (×10⁻³ kg/s)");
        // Inside 0.1 … 10⁴ the unit stays.
        let a = Axis::linear("f (Hz)", 0.0, 2500.0);
        assert_eq!((a.label.as_str(), a.tick(2000.0).as_str()), ("f (Hz)", "2000"));
        assert_eq!(Axis::linear("Ω̂", 0.0, 0.05).label, "Ω̂ (×10⁻³)");
        assert_eq!(Axis::linear("ζ (-, < 0 unstable)", 0.0, 2e-5).label, "ζ (×10⁻⁶, < 0 unstable)");
    }

    #[test]
    fn long_titles_shrink_then_are_cut() {
        assert_eq!(fit_title("short", 800.0), ("short".to_owned(), TITLE_PX));
        let long = "x".repeat(200);
        let (t, px) = fit_title(&long, 800.0);
        assert_eq!(px, 12.0);
        assert!(t.ends_with('…') && text_width(&t, 12.0) <= 776.0);
    }
}
