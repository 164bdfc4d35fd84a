//! The meridional section of a seal, drawn to scale from the case
//! (docs/theory.md §14, §15): the fins at their tip radii and pitch (steps
//! included), the carrier they stand on, the land facing them with any
//! honeycomb cells hatched to their depth, the torsion centre's axial
//! position, and the least stable mode's gap change at each fin as an
//! arrow — so a reviewer sees at once whether the input is the seal meant.

use crate::case::Case;
use crate::error::UserError;
use seal_plot::{Fill, Sketch, SketchBox, sketch_chart};

/// mm per m.
const MM: f64 = 1e3;

/// The gap change δH_j (in-phase part, per unit modal amplitude) of mode
/// `i` at every fin: a general shape's own, a torsion's rigid shape.
fn gap_changes(case: &Case, i: usize) -> Option<Vec<f64>> {
    let m = case.modes().get(i)?;
    let shape = match m.mode().shape() {
        seal_linear::Shape::General(shape) => shape.clone(),
        seal_linear::Shape::Torsion { centre } => {
            let rotation = seal_linear::Motion::rotation_about(*centre, case.seal().radius());
            case.seal().geometry().rigid_shape(&rotation).ok()?
        }
    };
    Some(shape.gap_change().iter().map(|z| z.re).collect())
}

/// The section as an SVG, with the gap change of mode `least` (the least
/// stable) drawn at the fins.
///
/// # Errors
/// A figure that cannot be drawn.
pub(crate) fn section_figure(case: &Case, least: Option<usize>) -> Result<Option<String>, UserError> {
    let g = case.seal().geometry();
    let cells = g.honeycomb();
    let (n, l, sign) = (g.fins(), g.pitch(), g.land().sign());
    let heights = g.heights();
    let s_max = heights.iter().copied().fold(0.0, f64::max);
    // Each fin stands on the carrier as tall as its taller neighbouring cavity.
    let height = |j: usize| heights[j.saturating_sub(1).min(n - 2)].max(heights[j.min(n - 2)]);
    let thickness =
        |j: usize| case.drawing().and_then(|d| d.fins.get(j)).map_or(0.08 * l, |f| f.tip_width.min(0.5 * l));
    let b = |from: (f64, f64), to: (f64, f64), fill, color, label: &str| SketchBox {
        from: (from.0 * MM, from.1 * MM),
        to: (to.0 * MM, to.1 * MM),
        fill,
        color,
        label: label.to_owned(),
    };
    let mut boxes = Vec::new();
    let band = 0.25 * s_max;
    let depths: Vec<f64> = cells.map_or_else(|| vec![0.0; n - 1], |c| c.depths().to_vec());
    let deepest = depths.iter().copied().fold(0.0, f64::max);
    for j in 0..n {
        let (z, r, h) = (g.fin_position(j + 1), g.tip_radii()[j], g.gaps()[j]);
        let (half, s) = (0.5 * thickness(j), height(j));
        // The carrier under the pitch cell of fin j, the fin on it.
        boxes.push(b((z - 0.5 * l, r - sign * s), (z + 0.5 * l, r - sign * (s + band)), Fill::Solid, 2, "fin carrier"));
        boxes.push(b((z - half, r), (z + half, r - sign * s), Fill::Solid, 2, ""));
        // The land beyond the cells' depth, over the same pitch cell.
        let surface = r + sign * h;
        let back = surface + sign * (deepest + band);
        let land = if cells.is_some() { "land" } else { "land (smooth)" };
        boxes.push(b((z - 0.5 * l, surface + sign * deepest), (z + 0.5 * l, back), Fill::Solid, 0, land));
    }
    // The cells over each cavity, half at each fin's land radius.
    for (k, &d) in depths.iter().enumerate() {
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
    if let Some(zc) = case.modes().first().and_then(|m| m.given_torsion_centre()) {
        let r = g.tip_radii()[0] - sign * (height(0) + band);
        points.push((zc * MM, r * MM, "torsion centre z_c".to_owned()));
    }
    // The least stable mode's gap change at each fin, from the tip toward
    // the land where the gap closes, scaled so the largest is 60 % of the
    // lowest cavity height.
    let mut arrows = Vec::new();
    if let Some((i, dh)) = least.and_then(|i| Some((i, gap_changes(case, i)?))) {
        let biggest = dh.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let s_min = heights.iter().copied().fold(f64::INFINITY, f64::min);
        if biggest > 0.0 && s_min.is_finite() {
            let scale = 0.6 * s_min / biggest;
            let label = format!(
                "gap change δH_j of ND {} (in phase, scaled; toward the land: closing)",
                case.modes()[i].mode().nodal_diameter()
            );
            for (j, &d) in dh.iter().enumerate() {
                let (z, r) = (g.fin_position(j + 1), g.tip_radii()[j]);
                // δH > 0 opens the gap: the tip moves away from the land.
                let to = r - sign * d * scale;
                if (to - r).abs() > 0.02 * s_min {
                    arrows.push(((z * MM, r * MM), (z * MM, to * MM), label.clone()));
                }
            }
        }
    }
    let sketch = Sketch {
        title: "Meridional section (to scale; the gaps are too small to see)".into(),
        x_label: "axial position z from the seal midpoint (mm), flow toward +z".into(),
        y_label: "radius r (mm)".into(),
        boxes,
        points,
        arrows,
    };
    Ok(Some(sketch_chart(&sketch)?))
}
