//! The Campbell-style chart of an operating line (`[sweep]`).

#[allow(clippy::wildcard_imports)]
use super::*;

/// One point of a Campbell chart: (speed, frequency in Hz, W in J).
pub type CampbellPoint = (f64, f64, f64);

/// A Campbell-style chart: every mode's frequency against speed, one grey
/// line per ND, each point a circle coloured by the sign of W (red
/// unstable, blue stable) and sized by |W|.
#[derive(Debug, Clone)]
pub struct Campbell {
    /// Title.
    pub title: String,
    /// Speed-axis label with units.
    pub speed_label: String,
    /// Per ND: its label and its points.
    pub lines: Vec<(String, Vec<CampbellPoint>)>,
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
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut ch = ChartBuilder::on(&root)
            .caption(c.title.as_str(), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d((s0 - pad)..(s1 + pad), 0.0..(1.1 * fmax).max(1.0))
            .map_err(err)?;
        ch.configure_mesh()
            .x_desc(c.speed_label.as_str())
            .y_desc("frequency (Hz); circles: W, red unstable, blue stable, area ~ |W|")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let grey = RGBColor(150, 150, 150);
        for (_, v) in &c.lines {
            ch.draw_series(LineSeries::new(v.iter().map(|p| (p.0, p.1)), grey.stroke_width(1))).map_err(err)?;
        }
        let (red, blue) = (PALETTE[1], PALETTE[2]);
        let size = |w: f64| if wmax > 0.0 { (3.0 + 9.0 * (w.abs() / wmax).sqrt()).round() as i32 } else { 3 };
        ch.draw_series(pts.iter().map(|p| {
            let color = if p.2 > 0.0 { red } else { blue };
            Circle::new((p.0, p.1), size(p.2), color.mix(0.8).filled())
        }))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
