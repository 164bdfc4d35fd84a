//! A to-scale sketch of rectangles in a plane: what a caller draws a
//! meridional section with (solid, outlined or hatched boxes and labelled
//! points), at one scale on both axes.

use crate::{PALETTE, PlotError, engineering_tick, err, legend};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// How a box is filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fill {
    /// Filled with its colour.
    Solid,
    /// Its outline with vertical hatching (cells, a porous band).
    Hatched,
    /// Its outline only.
    Outline,
}

/// One axis-aligned box from (x0, y0) to (x1, y1).
#[derive(Debug, Clone, PartialEq)]
pub struct SketchBox {
    /// One corner.
    pub from: (f64, f64),
    /// The opposite corner.
    pub to: (f64, f64),
    /// How it is filled.
    pub fill: Fill,
    /// Palette index.
    pub color: usize,
    /// Legend text (the first box of each text is listed); empty for none.
    pub label: String,
}

/// A sketch: boxes and labelled points, x and y drawn at one scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Sketch {
    /// Title.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// The boxes, drawn in order.
    pub boxes: Vec<SketchBox>,
    /// Points drawn as crosses with their label.
    pub points: Vec<(f64, f64, String)>,
}

/// Renders a [`Sketch`] to an SVG string, 900 px wide and as tall as one
/// scale on both axes needs (200 to 700 px; beyond, the y axis is
/// stretched or squeezed, which its ticks show).
///
/// # Errors
/// [`PlotError::TooFewPoints`] without boxes; [`PlotError::Backend`] if a
/// coordinate is not finite or plotters fails.
pub fn sketch_chart(s: &Sketch) -> Result<String, PlotError> {
    if s.boxes.is_empty() {
        return Err(PlotError::TooFewPoints { nx: 0, ny: 0 });
    }
    let xs = s.boxes.iter().flat_map(|b| [b.from.0, b.to.0]).chain(s.points.iter().map(|p| p.0));
    let ys = s.boxes.iter().flat_map(|b| [b.from.1, b.to.1]).chain(s.points.iter().map(|p| p.1));
    let (xs, ys): (Vec<f64>, Vec<f64>) = (xs.collect(), ys.collect());
    if xs.iter().chain(&ys).any(|v| !v.is_finite()) {
        return Err(PlotError::Backend("a sketch coordinate is not finite".into()));
    }
    let range = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let ((x0, x1), (y0, y1)) = (range(&xs), range(&ys));
    let (w, h) = ((x1 - x0).max(1e-300), (y1 - y0).max(1e-300));
    let (px, py) = (0.06 * w, 0.08 * h);
    // The plot area is about 900 − 95 px wide; its height follows the scale.
    // Room on the right for the legend, outside the drawing.
    let room = if s.boxes.iter().any(|b| !b.label.is_empty()) { 0.45 * w } else { 0.0 };
    let height = ((820.0 * (h + 2.0 * py) / (w + 2.0 * px + room)) + 110.0).clamp(200.0, 700.0) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = ChartBuilder::on(&root)
            .caption(s.title.as_str(), ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d((x0 - px)..(x1 + px + room), (y0 - py)..(y1 + py))
            .map_err(err)?;
        ch.configure_mesh()
            .x_desc(s.x_label.as_str())
            .y_desc(s.y_label.as_str())
            .x_label_formatter(&|v| engineering_tick(*v, w))
            .y_label_formatter(&|v| engineering_tick(*v, h))
            .disable_x_mesh()
            .disable_y_mesh()
            .draw()
            .map_err(err)?;
        let mut listed: Vec<&str> = Vec::new();
        for b in &s.boxes {
            let color = PALETTE[b.color % PALETTE.len()];
            let corners = [b.from, b.to];
            if b.fill == Fill::Hatched {
                // Vertical strokes, about eight per box and at least 1 % of the width apart.
                let (lo, hi) = (b.from.0.min(b.to.0), b.from.0.max(b.to.0));
                let n = (((hi - lo) / (0.01 * w)).floor() as usize).clamp(1, 8);
                let lines = (1..=n).map(|k| {
                    let x = lo + (hi - lo) * k as f64 / (n + 1) as f64;
                    PathElement::new(vec![(x, b.from.1), (x, b.to.1)], color.stroke_width(1))
                });
                ch.draw_series(lines).map_err(err)?;
            }
            let anno = match b.fill {
                Fill::Solid => ch.draw_series(std::iter::once(Rectangle::new(corners, color.mix(0.55).filled()))),
                Fill::Outline | Fill::Hatched => {
                    ch.draw_series(std::iter::once(Rectangle::new(corners, color.stroke_width(1))))
                }
            }
            .map_err(err)?;
            if !b.label.is_empty() && !listed.contains(&b.label.as_str()) {
                listed.push(&b.label);
                let fill = b.fill;
                anno.label(b.label.clone()).legend(move |(x, y)| {
                    let r = Rectangle::new(
                        [(x, y - 5), (x + 18, y + 5)],
                        match fill {
                            Fill::Solid => color.mix(0.55).filled(),
                            _ => color.stroke_width(1),
                        },
                    );
                    EmptyElement::at((0, 0)) + r
                });
            }
        }
        let style = ("sans-serif", 13).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Bottom));
        for (x, y, label) in &s.points {
            ch.draw_series(std::iter::once(Cross::new((*x, *y), 6, BLACK.stroke_width(2)))).map_err(err)?;
            ch.draw_series(std::iter::once(Text::new(format!(" {label}"), (*x, *y), style.clone()))).map_err(err)?;
        }
        if !listed.is_empty() {
            legend(&mut ch, SeriesLabelPosition::UpperRight)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sketch_keeps_one_scale_and_refuses_what_it_cannot_draw() {
        let b = |from, to, fill| SketchBox { from, to, fill, color: 0, label: "fin".into() };
        let wide = Sketch {
            title: "t".into(),
            x_label: "z (mm)".into(),
            y_label: "r (mm)".into(),
            boxes: vec![b((0.0, 0.0), (40.0, 5.0), Fill::Solid), b((0.0, 5.0), (40.0, 8.0), Fill::Hatched)],
            points: vec![(10.0, 2.0, "centre".into())],
        };
        let svg = sketch_chart(&wide).unwrap();
        // 44.8 x 9.28 mm with the padding and 18 mm for the legend, 820 px
        // for the width: 121 px of height at the same scale, plus 110 px of
        // frame.
        let height: u32 = svg.split("height=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        assert!((226..236).contains(&height), "{height}");
        assert!(svg.contains("centre") && svg.contains("fin"));
        assert_eq!(
            svg.matches("fin\n</text>").count() + svg.matches(">fin</text>").count(),
            1,
            "one legend entry per label: {svg}"
        );
        let empty = Sketch { boxes: vec![], ..wide.clone() };
        assert!(sketch_chart(&empty).is_err());
        let nan = Sketch { points: vec![(f64::NAN, 0.0, "x".into())], ..wide };
        assert!(sketch_chart(&nan).is_err());
    }
}
