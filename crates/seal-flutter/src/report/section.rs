//! The meridional section of a seal over honeycomb cells, drawn to scale
//! from the case (docs/theory.md §14, §15): the fins at their tip radii and
//! pitch, the carrier they stand on, the land facing them with its cells
//! hatched to their depth, and the torsion centre's axial position.

use crate::case::Case;
use crate::error::UserError;
use seal_plot::{Fill, Sketch, SketchBox, sketch_chart};

/// mm per m.
const MM: f64 = 1e3;

/// The section as an SVG, when the land has cells; `None` otherwise.
///
/// # Errors
/// A figure that cannot be drawn.
pub(crate) fn section_figure(case: &Case) -> Result<Option<String>, UserError> {
    let g = case.seal.geometry();
    let Some(cells) = g.honeycomb() else { return Ok(None) };
    let (n, l, sign) = (g.fins(), g.pitch(), g.land().sign());
    let heights = g.heights();
    let s_max = heights.iter().copied().fold(0.0, f64::max);
    // Each fin stands on the carrier as tall as its taller neighbouring cavity.
    let height = |j: usize| heights[j.saturating_sub(1).min(n - 2)].max(heights[j.min(n - 2)]);
    let thickness =
        |j: usize| case.drawing.as_ref().and_then(|d| d.fins.get(j)).map_or(0.08 * l, |f| f.tip_width.min(0.5 * l));
    let b = |from: (f64, f64), to: (f64, f64), fill, color, label: &str| SketchBox {
        from: (from.0 * MM, from.1 * MM),
        to: (to.0 * MM, to.1 * MM),
        fill,
        color,
        label: label.to_owned(),
    };
    let mut boxes = Vec::new();
    let band = 0.25 * s_max;
    let deepest = cells.depths().iter().copied().fold(0.0, f64::max);
    for j in 0..n {
        let (z, r, h) = (g.fin_position(j + 1), g.tip_radii()[j], g.gaps()[j]);
        let (half, s) = (0.5 * thickness(j), height(j));
        // The carrier under the pitch cell of fin j, the fin on it.
        boxes.push(b((z - 0.5 * l, r - sign * s), (z + 0.5 * l, r - sign * (s + band)), Fill::Solid, 2, "fin carrier"));
        boxes.push(b((z - half, r), (z + half, r - sign * s), Fill::Solid, 2, ""));
        // The land beyond the cells' depth, over the same pitch cell.
        let surface = r + sign * h;
        let back = surface + sign * (deepest + band);
        boxes.push(b((z - 0.5 * l, surface + sign * deepest), (z + 0.5 * l, back), Fill::Solid, 0, "land"));
    }
    // The cells over each cavity, half at each fin's land radius.
    for (k, &d) in cells.depths().iter().enumerate() {
        let (z0, z1) = (g.fin_position(k + 1), g.fin_position(k + 2));
        let mid = 0.5 * (z0 + z1);
        for (j, (a, c)) in [(k, (z0, mid)), (k + 1, (mid, z1))] {
            let surface = g.tip_radii()[j] + sign * g.gaps()[j];
            if d > 0.0 {
                boxes.push(b((a, surface), (c, surface + sign * d), Fill::Hatched, 4, "honeycomb cells"));
            }
            // A smooth land over a shallower cavity: solid up to the deepest cells.
            if d < deepest {
                boxes.push(b((a, surface + sign * d), (c, surface + sign * deepest), Fill::Solid, 0, ""));
            }
        }
    }
    let mut points = Vec::new();
    if let Some(zc) = case.torsion_centres.first().copied().flatten() {
        let r = g.tip_radii()[0] - sign * (height(0) + band);
        points.push((zc * MM, r * MM, "torsion centre z_c".to_owned()));
    }
    let sketch = Sketch {
        title: "Meridional section (to scale; the gaps are too small to see)".into(),
        x_label: "axial position z from the seal midpoint (mm), flow toward +z".into(),
        y_label: "radius r (mm)".into(),
        boxes,
        points,
    };
    Ok(Some(sketch_chart(&sketch)?))
}
