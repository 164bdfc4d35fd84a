//! A to-scale sketch of rectangles in a plane: what a caller draws a
//! meridional section with (solid, outlined or hatched boxes and labelled
//! points), at one scale on both axes.

use crate::style::{Marker, Placer, text_width};
use crate::{Axis, DESC_PX, Entry, PALETTE, PlotError, Sample, TICK_PX, draw_legend, err, font, legend_width, marker};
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

/// An arrow from a point to another, with its legend text.
pub type Arrow = ((f64, f64), (f64, f64), String);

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
    /// Arrows from a point to another (a mode's gap change at a fin), in
    /// palette colour 1, listed once in the legend by their text.
    pub arrows: Vec<Arrow>,
}

/// Renders a [`Sketch`] to an SVG string, 900 px wide (and the legend's
/// column) and as tall as one scale on both axes needs (220 to 700 px;
/// beyond, the y axis is stretched or squeezed, which its ticks show).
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
    let xs = xs.chain(s.arrows.iter().flat_map(|a| [a.0.0, a.1.0]));
    let ys = ys.chain(s.arrows.iter().flat_map(|a| [a.0.1, a.1.1]));
    let (xs, ys): (Vec<f64>, Vec<f64>) = (xs.collect(), ys.collect());
    if xs.iter().chain(&ys).any(|v| !v.is_finite()) {
        return Err(PlotError::Backend("a sketch coordinate is not finite".into()));
    }
    let range = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let ((x0, x1), (y0, y1)) = (range(&xs), range(&ys));
    let (w, h) = ((x1 - x0).max(1e-300), (y1 - y0).max(1e-300));
    let (px, py) = (0.06 * w, 0.08 * h);
    // The legend: one entry per box label, the arrows' and the points'.
    let mut entries: Vec<Entry> = Vec::new();
    for b in s.boxes.iter().filter(|b| !b.label.is_empty()) {
        if entries.iter().all(|e| e.name != b.label) {
            let color = PALETTE[b.color % PALETTE.len()];
            let alpha = if b.fill == Fill::Solid { 0.55 } else { 0.0 };
            entries.push(Entry { name: b.label.clone(), sample: Sample::Swatch { color, alpha } });
        }
    }
    for (_, _, label) in s.arrows.iter().filter(|a| !a.2.is_empty()) {
        if entries.iter().all(|e| &e.name != label) {
            entries.push(Entry {
                name: label.clone(),
                sample: Sample::Line { color: PALETTE[1], dash: None, marker: Marker::Triangle, width: 2 },
            });
        }
    }
    let lw = legend_width(&entries);
    // The plot area is about 900 − 95 px wide; its height follows the scale.
    let height = ((805.0 * (h + 2.0 * py) / (w + 2.0 * px)) + 120.0).clamp(220.0, 700.0) as u32;
    let width = 900 + lw;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = crate::frame(&root, &s.title, 80, lw)
            .build_cartesian_2d((x0 - px)..(x1 + px), (y0 - py)..(y1 + py))
            .map_err(err)?;
        let (ax, ay) = (Axis::linear(&s.x_label, x0 - px, x1 + px), Axis::linear(&s.y_label, y0 - py, y1 + py));
        let (tx, ty) = (|v: &f64| ax.tick(*v), |v: &f64| ay.tick(*v));
        ch.configure_mesh()
            .x_desc(ax.label.as_str())
            .y_desc(ay.label.as_str())
            .x_label_formatter(&tx)
            .y_label_formatter(&ty)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .disable_x_mesh()
            .disable_y_mesh()
            .draw()
            .map_err(err)?;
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
            match b.fill {
                Fill::Solid => ch.draw_series(std::iter::once(Rectangle::new(corners, color.mix(0.55).filled()))),
                Fill::Outline | Fill::Hatched => {
                    ch.draw_series(std::iter::once(Rectangle::new(corners, color.stroke_width(1))))
                }
            }
            .map_err(err)?;
        }
        // Arrows: a shaft and a head of two strokes, in pixels.
        for (from, to, _) in &s.arrows {
            let (a, b) = (ch.backend_coord(from), ch.backend_coord(to));
            let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
            let len = dx.hypot(dy);
            if len < 1.0 {
                continue;
            }
            let style = PALETTE[1].stroke_width(2);
            root.draw(&PathElement::new(vec![a, b], style)).map_err(err)?;
            let (ux, uy) = (dx / len, dy / len);
            for side in [-1.0, 1.0] {
                let hx = f64::from(b.0) - 7.0 * ux + side * 4.0 * uy;
                let hy = f64::from(b.1) - 7.0 * uy - side * 4.0 * ux;
                root.draw(&PathElement::new(vec![b, (hx.round() as i32, hy.round() as i32)], style)).map_err(err)?;
            }
        }
        let mut placer = Placer::new(width, height);
        for (x, y, label) in &s.points {
            ch.draw_series(std::iter::once(marker((*x, *y), Marker::Cross, BLACK, 6, true))).map_err(err)?;
            let (px, py) = ch.backend_coord(&(*x, *y));
            let tw = text_width(label, TICK_PX);
            let spots = [(8.0, -TICK_PX - 4.0), (8.0, 4.0), (-tw - 8.0, -TICK_PX - 4.0), (-tw - 8.0, 4.0)];
            for (dx, dy) in spots {
                let b = (f64::from(px) + dx, f64::from(py) + dy, f64::from(px) + dx + tw, f64::from(py) + dy + TICK_PX);
                if placer.take(b) {
                    let style = TextStyle::from(font(TICK_PX)).color(&BLACK).pos(Pos::new(HPos::Left, VPos::Top));
                    root.draw(&Text::new(label.clone(), (b.0 as i32, b.1 as i32), style)).map_err(err)?;
                    break;
                }
            }
        }
        draw_legend(&root, crate::legend_left(width, lw), 44, &entries)?;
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
            arrows: vec![],
        };
        let svg = sketch_chart(&wide).unwrap();
        // 44.8 x 9.28 mm with the padding, 805 px for the width: 167 px of
        // height at the same scale, plus 120 px of frame.
        let height: u32 = svg.split("height=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        assert!((282..292).contains(&height), "{height}");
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
