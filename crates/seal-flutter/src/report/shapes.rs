//! The report's mode shapes: the distinct general shapes, what each was made
//! from, their table and their figure (docs/theory.md §10, §14).

use super::sci;
use crate::case::Case;
use crate::error::UserError;
use crate::run::digits;
use std::fmt::Write as _;

/// A complex shape entry: its real part, and its imaginary part where the
/// FE model gives a phase.
pub(super) fn complex(re: f64, im: f64) -> String {
    if im == 0.0 { sci(re) } else { format!("{} {} {:.5e}i", sci(re), if im < 0.0 { "−" } else { "+" }, im.abs()) }
}

/// What a row of the mode-shape table was made from.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Made {
    /// The shape as given (`[[modes]]`, `[fe]`; κ-scaled from the drawing).
    Given,
    /// A rigid motion of the fin carrier, by the chord rule (§14).
    Motion(seal_linear::Motion),
    /// A rigid torsion about r (§10), shown as the shape it implies.
    Torsion(f64),
}

/// One row of the mode-shape table: a distinct shape, what it was made
/// from, and its modes as (frequency, the NDs), in the case's order.
type ShapeRow = (seal_linear::GeneralShape, Made, Vec<(f64, Vec<i32>)>);

/// The distinct mode shapes when any mode is a general shape
/// (docs/theory.md §10, §14), with the modes that share each and what
/// each was made from (a torsion mode of the same case as the shape it
/// implies, δH_j = r − ξ_j, δA_k = L(r − ξ̄_k)); empty when every mode is a
/// rigid torsion, which the inputs give. Found by the bits of shape,
/// origin and frequency, so that thousands of FE modes cost no more than
/// their count.
pub(super) fn shape_rows(case: &Case) -> Vec<ShapeRow> {
    if !case.modes().iter().any(|m| matches!(m.mode().shape(), seal_linear::Shape::General(_))) {
        return Vec::new();
    }
    let mut rows: Vec<ShapeRow> = Vec::new();
    let mut row_of: std::collections::HashMap<Vec<u64>, usize> = std::collections::HashMap::new();
    let mut group_of: std::collections::HashMap<(usize, u64), usize> = std::collections::HashMap::new();
    for (i, m) in case.modes().iter().enumerate() {
        let (shape, made) = match m.mode().shape() {
            seal_linear::Shape::General(shape) => {
                let made = match (case.modes()[i].motion(), case.modes()[i].given_torsion_centre()) {
                    (Some(mo), _) => Made::Motion(*mo),
                    // A rotation from the drawing, as its κ-scaled shape.
                    (None, Some(r)) => Made::Torsion(r),
                    (None, None) => Made::Given,
                };
                (shape.clone(), made)
            }
            seal_linear::Shape::Torsion { centre } => {
                // A torsion is kept as such only where r_c does not matter (§14).
                let rotation = seal_linear::Motion::rotation_about(*centre, case.seal().radius());
                let Ok(shape) = case.seal().geometry().rigid_shape(&rotation) else { continue };
                (shape, Made::Torsion(*centre))
            }
        };
        let (f, nd) = (m.mode().frequency(), m.mode().nodal_diameter());
        let mut key: Vec<u64> = match made {
            Made::Given => vec![0],
            Made::Motion(mo) => {
                [1.0, mo.axial, mo.radial, mo.rotation, mo.centre[0], mo.centre[1]].map(f64::to_bits).to_vec()
            }
            Made::Torsion(r) => vec![2, r.to_bits()],
        };
        key.extend(shape.gap_change().iter().chain(shape.area_change()).flat_map(|z| [z.re.to_bits(), z.im.to_bits()]));
        let at = *row_of.entry(key).or_insert_with(|| {
            rows.push((shape, made, Vec::new()));
            rows.len() - 1
        });
        let modes = &mut rows[at].2;
        let group = *group_of.entry((at, f.to_bits())).or_insert_with(|| {
            modes.push((f, Vec::new()));
            modes.len() - 1
        });
        modes[group].1.push(nd);
    }
    rows
}

/// "ND 4, -4 at 1450.000 Hz; ND 8 at 2600.000 Hz": the modes of a shape
/// row, each frequency with `d` decimals.
pub(super) fn modes_label(modes: &[(f64, Vec<i32>)], d: usize) -> String {
    let label: Vec<String> = modes
        .iter()
        .map(|(f, nds)| {
            let nds: Vec<String> = nds.iter().map(i32::to_string).collect();
            format!("ND {} at {} Hz", nds.join(", "), digits(*f, d))
        })
        .collect();
    label.join("; ")
}

/// The figure of the first [`SHAPES_DRAWN`] shape rows: δH_j at each fin's
/// axial position and δA_k/L at each cavity's midpoint (both m per unit
/// modal amplitude, their in-phase parts), one colour per shape; `None`
/// without general shapes.
///
/// # Errors
/// A chart that cannot be drawn.
pub(super) fn shapes_figure(case: &Case, rows: &[ShapeRow]) -> Result<Option<String>, UserError> {
    if rows.is_empty() {
        return Ok(None);
    }
    let (xi, pitch) = (case.seal().fin_positions(), case.seal().pitch());
    let mid: Vec<f64> = xi.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let mut series = Vec::new();
    for (k, (shape, _, modes)) in rows.iter().take(SHAPES_DRAWN).enumerate() {
        let gap = xi.iter().zip(shape.gap_change()).map(|(&x, z)| (x, z.re)).collect();
        let area = mid.iter().zip(shape.area_change()).map(|(&x, z)| (x, z.re / pitch)).collect();
        // The row's first mode names it ("…" where it has more).
        let (f, nds) = &modes[0];
        let more = if modes.len() > 1 || nds.len() > 1 { " …" } else { "" };
        let name = format!("ND {} at {} Hz{more}", nds[0], digits(*f, 1));
        series.push(seal_plot::Series::solid(format!("{name}: δH_j"), gap).colored(k + 1));
        series.push(seal_plot::Series::dashed(format!("{name}: δA_k/L"), area).colored(k + 1));
    }
    let ys = series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (lo, hi) = ys.fold((0.0f64, 0.0f64), |a, y| (a.0.min(y), a.1.max(y)));
    let pad = 0.08 * (hi - lo).max(f64::MIN_POSITIVE);
    // The case bounds a shape by its gaps over the amplitude (≥ 1e-100),
    // but an axis that overflowed would be left to the table, not drawn.
    if !(lo - pad).is_finite() || !(hi + pad).is_finite() {
        return Ok(None);
    }
    let half = 0.5 * pitch;
    let chart = seal_plot::Chart::new(
        format!("{}: mode shapes per unit modal amplitude", case.file_name()),
        "axial position z from the seal midpoint (m, + toward the low-pressure side)",
        "δH_j (solid) and δA_k/L (dashed), m",
        (xi[0] - half, xi[xi.len() - 1] + half),
        (lo - pad, hi + pad),
    );
    Ok(Some(seal_plot::line_chart(&chart, &series)?))
}

/// Shape rows drawn in the figure (the table lists every one).
pub(super) const SHAPES_DRAWN: usize = 4;

/// The mode-shape table (see [`shape_rows`]).
pub(super) fn shapes_section(o: &mut String, case: &Case, rows: &[ShapeRow], id: &str) {
    if rows.is_empty() {
        return;
    }
    let (n, c) = (case.seal().fins(), case.seal().cavities());
    let _ = write!(
        o,
        "<section id=\"{id}\">\n<h2>Mode shapes</h2>\n<p>Per unit modal amplitude: δH<sub>j</sub> the change of fin j's effective gap (m, + opening{}), δA<sub>k</sub> the change of cavity k's cross-section (m²/m, + growing); docs/theory.md §10{}.</p>\n",
        if case.drawing().is_some() { "; the clearance change times dH/dc, docs/theory.md §13" } else { "" },
        if case.modes().iter().any(|m| m.motion().is_some()) {
            ", §14 (a rigid motion by the chord rule)"
        } else {
            ""
        }
    );
    o.push_str("<table>\n<tr><th class=\"l\">modes</th>");
    let with_made = rows.iter().any(|r| r.1 != Made::Given);
    if with_made {
        o.push_str("<th class=\"l\">made from (a rigid motion, or a torsion)</th>");
    }
    for j in 1..=n {
        let _ = write!(o, "<th>δH<sub>{j}</sub> (m)</th>");
    }
    for k in 1..=c {
        let _ = write!(o, "<th>δA<sub>{k}</sub> (m²/m)</th>");
    }
    o.push_str("</tr>\n");
    for (shape, made, modes) in rows {
        let _ = write!(o, "<tr><td class=\"l\">{}</td>", modes_label(modes, 3));
        if with_made {
            let text = match made {
                Made::Given => "–".to_owned(),
                Made::Motion(mo) => crate::run::motion_text(mo),
                Made::Torsion(r) => format!("torsion about r = {} m", sci(*r)),
            };
            let _ = write!(o, "<td class=\"l\">{text}</td>");
        }
        for z in shape.gap_change().iter().chain(shape.area_change()) {
            let _ = write!(o, "<td>{}</td>", complex(z.re, z.im));
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</table>\n</section>\n");
}
