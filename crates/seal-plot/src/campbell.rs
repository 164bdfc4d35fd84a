//! The Campbell chart of an operating line (`[sweep]`): every mode's
//! frequency against speed with its work per cycle, the engine orders and
//! the cavity acoustic lines, where what matters is where they cross.

use crate::{PALETTE, PlotError, engineering_tick, err, frame, legend};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One point of a Campbell chart: (speed, frequency in Hz, W in J).
pub type CampbellPoint = (f64, f64, f64);

/// A Campbell chart: every mode's frequency against speed, one line per ND
/// in its own colour and labelled at its end, each point a circle coloured
/// by the sign of W (red unstable, with a black ring; blue stable) and
/// sized by |W|; the engine orders EO = k (f = k × `eo_hz_per_speed` ×
/// speed) that cross the modes' frequencies as grey lines labelled "EO k"
/// (at most 12: every n-th of more); and per ND
/// its cavity acoustic frequency (St_f = 1 in the gas frame, shifted by the
/// swirl) dashed in the ND's colour.
#[derive(Debug, Clone)]
pub struct Campbell {
    /// Title.
    pub title: String,
    /// Speed-axis label with units.
    pub speed_label: String,
    /// Per ND: its label and its points.
    pub lines: Vec<(String, Vec<CampbellPoint>)>,
    /// The frequency of engine order 1 per unit speed, Hz: 1/60 for rpm,
    /// 1/(2π) for rad/s; `None` draws no engine orders.
    pub eo_hz_per_speed: Option<f64>,
    /// Per ND (aligned with `lines`): its acoustic frequency (speed, Hz),
    /// or an empty list (ND 0 has none).
    pub acoustic: Vec<Vec<(f64, f64)>>,
}

/// The most engine-order lines drawn: beyond it every n-th order is.
const MAX_EO_LINES: usize = 12;

/// The ND lines' colours: none of them red or blue, which mark unstable
/// and stable points (the line palette's green, purple and orange, then
/// teal, brown and grey).
const ND_PALETTE: [RGBColor; 6] =
    [PALETTE[3], PALETTE[4], PALETTE[5], RGBColor(0, 150, 160), RGBColor(140, 90, 40), RGBColor(90, 90, 90)];

/// The part of the polyline `p` below `ymax` (cut where it crosses), as
/// pieces.
fn below(p: &[(f64, f64)], ymax: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (i, &(x, y)) in p.iter().enumerate() {
        if i > 0 {
            let (x0, y0) = p[i - 1];
            if (y0 <= ymax) != (y <= ymax) {
                let t = (ymax - y0) / (y - y0);
                let cut = (x0 + t * (x - x0), ymax);
                out.last_mut().expect("non-empty").push(cut);
                if y > ymax {
                    out.push(Vec::new());
                }
            }
        }
        if y <= ymax {
            out.last_mut().expect("non-empty").push((x, y));
        }
    }
    out.retain(|s| s.len() >= 2);
    out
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
    let (x0, x1) = (s0 - pad, s1 + pad);
    let ymax = (1.25 * fmax).max(1.0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = frame(&root, c.title.as_str(), 80).build_cartesian_2d(x0..x1, 0.0..ymax).map_err(err)?;
        let label_y = |v: &f64| engineering_tick(*v, ymax);
        ch.configure_mesh()
            .x_desc(c.speed_label.as_str())
            .y_desc("frequency (Hz)")
            .y_label_formatter(&label_y)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let grey = RGBColor(150, 150, 150);
        // Engine orders f = k e s that cross the modes' band (between the
        // lowest and the highest mode frequency over the speeds), at most
        // MAX_EO_LINES of them (every n-th); each runs to the chart's edge.
        if let Some(e) = c.eo_hz_per_speed.filter(|e| e.is_finite() && *e > 0.0) {
            let lo = x0.max(0.0);
            let fmin = pts.iter().fold(f64::INFINITY, |a, p| a.min(p.1));
            let kmin = ((fmin / (e * s1.max(f64::MIN_POSITIVE))).ceil() as usize).max(1);
            let kmax = if lo > 0.0 { (fmax / (e * lo)).floor() as usize } else { kmin + MAX_EO_LINES };
            let step = (kmax.saturating_sub(kmin) + 1).div_ceil(MAX_EO_LINES).max(1);
            for k in (kmin..=kmax).step_by(step) {
                let f = |s: f64| k as f64 * e * s;
                let end = if f(x1) <= ymax { (x1, f(x1)) } else { (ymax / (k as f64 * e), ymax) };
                if end.0 <= lo {
                    continue;
                }
                let anno = ch
                    .draw_series(DashedLineSeries::new(vec![(lo, f(lo)), end], 3, 3, grey.stroke_width(1)))
                    .map_err(err)?;
                if k == kmin {
                    anno.label("engine orders EO k (f = k × speed)")
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(1)));
                }
                let style = TextStyle::from(("sans-serif", 11).into_font())
                    .color(&grey)
                    .pos(Pos::new(HPos::Right, VPos::Bottom));
                ch.draw_series(std::iter::once(Text::new(format!("EO {k}"), end, style))).map_err(err)?;
            }
        }
        // Per ND: the acoustic line (dashed, cut at the chart's top), the
        // mode line and its label; one legend entry, on the first ND that
        // has an acoustic line on the chart.
        let acoustic: Vec<Vec<Vec<(f64, f64)>>> = c.acoustic.iter().map(|a| below(a, ymax)).collect();
        let legend_nd = acoustic.iter().position(|pieces| !pieces.is_empty());
        for (n, (name, v)) in c.lines.iter().enumerate() {
            let color = ND_PALETTE[n % ND_PALETTE.len()];
            if let Some(pieces) = acoustic.get(n) {
                for (i, piece) in pieces.iter().enumerate() {
                    let anno = ch
                        .draw_series(DashedLineSeries::new(piece.clone(), 8, 4, color.stroke_width(1)))
                        .map_err(err)?;
                    if i == 0 && legend_nd == Some(n) {
                        anno.label("cavity acoustic St_f = 1 (dashed, per ND)").legend(move |(x, y)| {
                            EmptyElement::at((x, y))
                                + PathElement::new(vec![(0, 0), (8, 0)], color.stroke_width(1))
                                + PathElement::new(vec![(12, 0), (20, 0)], color.stroke_width(1))
                        });
                    }
                }
            }
            ch.draw_series(LineSeries::new(v.iter().map(|p| (p.0, p.1)), color.stroke_width(2))).map_err(err)?;
            if let Some(last) = v.last() {
                let style = TextStyle::from(("sans-serif", 13).into_font())
                    .color(&color)
                    .pos(Pos::new(HPos::Left, VPos::Bottom));
                ch.draw_series(std::iter::once(Text::new(name.clone(), (last.0, last.1), style))).map_err(err)?;
            }
        }
        let (red, blue) = (PALETTE[1], PALETTE[2]);
        let size = |w: f64| if wmax > 0.0 { (3.0 + 9.0 * (w.abs() / wmax).sqrt()).round() as i32 } else { 3 };
        ch.draw_series(pts.iter().map(|p| {
            let color = if p.2 > 0.0 { red } else { blue };
            Circle::new((p.0, p.1), size(p.2), color.mix(0.8).filled())
        }))
        .map_err(err)?
        .label("stable (W < 0), area ~ |W|")
        .legend(move |(x, y)| Circle::new((x + 10, y), 5, blue.mix(0.8).filled()));
        // Unstable points are ringed in black as well as red.
        ch.draw_series(
            pts.iter().filter(|p| p.2 > 0.0).map(|p| Circle::new((p.0, p.1), size(p.2) + 2, BLACK.stroke_width(1))),
        )
        .map_err(err)?
        .label("unstable (W > 0), ringed")
        .legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + Circle::new((10, 0), 5, red.mix(0.8).filled())
                + Circle::new((10, 0), 7, BLACK.stroke_width(1))
        });
        legend(&mut ch, SeriesLabelPosition::LowerRight)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
