//! The Campbell chart of an operating line (`[sweep]`): every mode's
//! frequency against speed with its work per cycle, the engine orders and
//! the cavity acoustic lines, where what matters is where they cross.

use crate::style::{Marker, Placer, STABLE, UNSTABLE, text_width};
use crate::{
    Axis, DESC_PX, Entry, PALETTE, PlotError, Sample, TICK_PX, draw_legend, err, font, frame, legend_width, marker,
};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One point of a Campbell chart: (speed, frequency in Hz, W in J).
pub type CampbellPoint = (f64, f64, f64);

/// A Campbell chart: every mode's frequency against speed, one line per ND
/// in its own colour and labelled at its end, each point a vermillion
/// triangle (unstable) or an open blue circle (stable) sized by |W|, the
/// engine-order crossings marked (a cross where the mode is unstable); the engine orders EO = k (f = k × `eo_hz_per_speed` ×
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
    /// The engine-order crossings of the modes' frequencies to mark:
    /// (speed, frequency in Hz, unstable there).
    pub crossings: Vec<(f64, f64, bool)>,
}

/// The most engine-order lines drawn: beyond it every n-th order is.
const MAX_EO_LINES: usize = 12;

/// The ND lines' colours: none of them vermillion or blue, which mark
/// unstable and stable points (bluish green, reddish purple, orange, sky
/// blue, black); each line is also labelled at its end.
const ND_PALETTE: [RGBColor; 5] = [PALETTE[3], PALETTE[4], PALETTE[5], PALETTE[6], PALETTE[0]];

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

/// Renders a [`Campbell`] chart to an SVG string (900×560 and the legend's
/// column).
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
    let eo = c.eo_hz_per_speed.filter(|e| e.is_finite() && *e > 0.0);
    let entries = legend_entries(c, eo.is_some());
    let lw = legend_width(&entries);
    let (width, height) = (900 + lw, 560);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = frame(&root, c.title.as_str(), 80, lw).build_cartesian_2d(x0..x1, 0.0..ymax).map_err(err)?;
        let (sx, fy) = (Axis::linear(&c.speed_label, x0, x1), Axis::linear("frequency (Hz)", 0.0, ymax));
        let (tx, ty) = (|v: &f64| sx.tick(*v), |v: &f64| fy.tick(*v));
        ch.configure_mesh()
            .x_desc(sx.label.as_str())
            .y_desc(fy.label.as_str())
            .x_label_formatter(&tx)
            .y_label_formatter(&ty)
            .label_style(font(TICK_PX))
            .axis_desc_style(font(DESC_PX))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        // Labels on the data: each kept only where it covers no other.
        let mut placer = Placer::new(width, height);
        let mut texts = Vec::new();
        if let Some(e) = eo {
            let fmin = pts.iter().fold(f64::INFINITY, |a, p| a.min(p.1));
            let band = Band { x: (x0, x1), s1, f: (fmin, fmax), ymax };
            engine_orders(&mut ch, &mut placer, &mut texts, e, &band)?;
        }
        // Per ND: the acoustic line (dashed, cut at the chart's top), the
        // mode line and its label.
        let acoustic: Vec<Vec<Vec<(f64, f64)>>> = c.acoustic.iter().map(|a| below(a, ymax)).collect();
        for (n, (name, v)) in c.lines.iter().enumerate() {
            let color = ND_PALETTE[n % ND_PALETTE.len()];
            if let Some(pieces) = acoustic.get(n) {
                for piece in pieces {
                    ch.draw_series(DashedLineSeries::new(piece.clone(), 8, 4, color.stroke_width(1))).map_err(err)?;
                }
            }
            ch.draw_series(LineSeries::new(v.iter().map(|p| (p.0, p.1)), color.stroke_width(2))).map_err(err)?;
            if let Some(last) = v.last()
                && let Some(t) = label(&mut placer, &ch, name, (last.0, last.1), color, true)
            {
                texts.push(t);
            }
        }
        let size = |w: f64| if wmax > 0.0 { (3.0 + 8.0 * (w.abs() / wmax).sqrt()).round() as i32 } else { 3 };
        ch.draw_series(pts.iter().filter(|p| p.2 <= 0.0).map(|p| STABLE.at((p.0, p.1), size(p.2)))).map_err(err)?;
        ch.draw_series(pts.iter().filter(|p| p.2 > 0.0).map(|p| UNSTABLE.at((p.0, p.1), size(p.2)))).map_err(err)?;
        ch.draw_series(c.crossings.iter().filter(|x| x.1 <= ymax).map(|&(s, f, unstable)| {
            if unstable {
                marker((s, f), Marker::Cross, BLACK, 7, true)
            } else {
                marker((s, f), Marker::Diamond, BLACK, 6, false)
            }
        }))
        .map_err(err)?;
        for (x, y, color, text) in texts {
            let style = TextStyle::from(font(TICK_PX)).color(&color).pos(Pos::new(HPos::Left, VPos::Top));
            root.draw(&Text::new(text, (x, y), style)).map_err(err)?;
        }
        draw_legend(&root, crate::legend_left(width, lw), 44, &entries)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The chart's plotting area on (speed, frequency in Hz).
type Area<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A text placed on the chart: (x, y) in pixels, colour, text.
type Placed = (i32, i32, RGBColor, String);

/// The engine orders' grey.
const EO_GREY: RGBColor = RGBColor(150, 150, 150);

/// The legend of `c`: the points, and the engine orders (`engine_orders`),
/// the acoustic lines and the crossings where the chart has them.
fn legend_entries(c: &Campbell, engine_orders: bool) -> Vec<Entry> {
    let mut entries = vec![STABLE.entry("stable (W < 0), area ~ |W|"), UNSTABLE.entry("unstable (W > 0), area ~ |W|")];
    if engine_orders {
        entries.push(Entry {
            name: "engine order EO k (f = k × speed)".into(),
            sample: Sample::Line { color: EO_GREY, dash: Some((3, 3)), marker: Marker::None, width: 1 },
        });
    }
    if c.acoustic.iter().any(|a| !a.is_empty()) {
        entries.push(Entry {
            name: "cavity acoustic St_f = 1 (per ND)".into(),
            sample: Sample::Line { color: ND_PALETTE[0], dash: Some((8, 4)), marker: Marker::None, width: 1 },
        });
    }
    if !c.crossings.is_empty() {
        entries.push(Entry {
            name: "EO crossing".into(),
            sample: Sample::Point { color: BLACK, marker: Marker::Diamond, filled: false },
        });
        entries.push(Entry {
            name: "unstable EO crossing".into(),
            sample: Sample::Point { color: BLACK, marker: Marker::Cross, filled: true },
        });
    }
    entries
}

/// `text` beside the point `at` (then above or below it; from the left
/// first with `left`), kept only where it covers no other text.
fn label(
    placer: &mut Placer,
    ch: &Area<'_, '_>,
    text: &str,
    at: (f64, f64),
    color: RGBColor,
    left: bool,
) -> Option<Placed> {
    let (px, py) = ch.backend_coord(&at);
    let w = text_width(text, TICK_PX);
    let (px, py) = (f64::from(px), f64::from(py));
    // Beside the point, then above or below it.
    let spots = [(4.0, -TICK_PX - 2.0), (4.0, 2.0), (-w - 4.0, -TICK_PX - 2.0), (-w - 4.0, 2.0)];
    let order: Vec<_> = if left { spots.iter().rev().copied().collect() } else { spots.to_vec() };
    order.into_iter().find_map(|(dx, dy)| {
        let b = (px + dx, py + dy, px + dx + w, py + dy + TICK_PX);
        placer.take(b).then_some((b.0 as i32, b.1 as i32, color, text.to_owned()))
    })
}

/// Where the engine orders are drawn: the speed axis (x0, x1), the highest
/// speed s1 of the data, the modes' frequency band and the chart's top.
struct Band {
    x: (f64, f64),
    s1: f64,
    f: (f64, f64),
    ymax: f64,
}

/// Engine orders f = k e s that cross the modes' band (between the lowest
/// and the highest mode frequency over the speeds), at most MAX_EO_LINES of
/// them (every n-th); each runs to the chart's edge, labelled "EO k" where
/// the label covers no other text.
fn engine_orders(
    ch: &mut Area<'_, '_>,
    placer: &mut Placer,
    texts: &mut Vec<Placed>,
    e: f64,
    band: &Band,
) -> Result<(), PlotError> {
    let Band { x: (x0, x1), s1, f: (fmin, fmax), ymax } = *band;
    let lo = x0.max(0.0);
    let kmin = ((fmin / (e * s1.max(f64::MIN_POSITIVE))).ceil() as usize).max(1);
    let kmax = if lo > 0.0 { (fmax / (e * lo)).floor() as usize } else { kmin + MAX_EO_LINES };
    let step = (kmax.saturating_sub(kmin) + 1).div_ceil(MAX_EO_LINES).max(1);
    for k in (kmin..=kmax).step_by(step) {
        let f = |s: f64| k as f64 * e * s;
        let end = if f(x1) <= ymax { (x1, f(x1)) } else { (ymax / (k as f64 * e), ymax) };
        if end.0 <= lo {
            continue;
        }
        ch.draw_series(DashedLineSeries::new(vec![(lo, f(lo)), end], 3, 3, EO_GREY.stroke_width(1))).map_err(err)?;
        // Inside the data area, left of and below the line's end.
        let text = format!("EO {k}");
        let (px, py) = ch.backend_coord(&end);
        let w = text_width(&text, TICK_PX);
        let b = (f64::from(px) - w - 3.0, f64::from(py) + 3.0, f64::from(px) - 3.0, f64::from(py) + 3.0 + TICK_PX);
        if placer.take(b) {
            texts.push((b.0 as i32, b.1 as i32, RGBColor(110, 110, 110), text));
        }
    }
    Ok(())
}
