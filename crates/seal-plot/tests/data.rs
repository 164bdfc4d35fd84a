//! The charts carry the values and colours they claim: the SVG is parsed
//! back (circles, rectangles and their fills) and compared with the data
//! drawn; and every chart's bytes are deterministic.

use seal_plot::{Campbell, HeatMap, Tornado, campbell_chart, heat_map, tornado_chart};

/// The Okabe–Ito vermillion (unstable) and blue (stable).
const RED: &str = "#D55E00";
const BLUE: &str = "#0072B2";

/// The value of attribute `name` in an SVG element line.
fn attr<'a>(line: &'a str, name: &str) -> &'a str {
    let key = format!(" {name}=\"");
    let start = line.find(&key).unwrap_or_else(|| panic!("no {name} in {line}")) + key.len();
    let end = line[start..].find('"').unwrap() + start;
    &line[start..end]
}

fn num(line: &str, name: &str) -> f64 {
    attr(line, name).parse().unwrap()
}

fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    svg.lines().filter(|l| l.trim_start().starts_with(&format!("<{tag} "))).collect()
}

/// The contents of every `<text>` element (plotters writes the content on
/// the line after the opening tag).
fn texts(svg: &str) -> Vec<&str> {
    let lines: Vec<&str> = svg.lines().collect();
    lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with("<text"))
        .filter_map(|(i, l)| match l.split_once('>') {
            Some((_, rest)) if !rest.trim().is_empty() => rest.split('<').next(),
            _ => lines.get(i + 1).map(|n| n.trim()),
        })
        .collect()
}

fn rgb(hex: &str) -> (u8, u8, u8) {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap();
    ((v >> 16) as u8, (v >> 8) as u8, v as u8)
}

#[test]
fn campbell_points_are_red_where_w_is_positive_and_sized_by_its_magnitude() {
    let line = |nd: i32, sign: f64| {
        (
            format!("ND {nd}"),
            (0..5)
                .map(|i| {
                    (
                        1000.0 * f64::from(i + 1),
                        100.0 * f64::from(nd) + 3.0 * f64::from(i),
                        sign * f64::from(i * i + 1) * 1e-6,
                    )
                })
                .collect::<Vec<_>>(),
        )
    };
    let c = Campbell {
        title: "t".into(),
        speed_label: "rpm".into(),
        lines: vec![line(2, 1.0), line(4, -1.0), line(6, 1.0)],
        eo_hz_per_speed: Some(1.0 / 60.0),
        acoustic: vec![vec![(1000.0, 150.0), (5000.0, 170.0)], vec![], vec![(1000.0, 900.0), (5000.0, 900.0)]],
        crossings: vec![],
    };
    let svg = campbell_chart(&c).unwrap();
    assert_eq!(svg, campbell_chart(&c).unwrap(), "deterministic bytes");
    let points: Vec<(f64, f64, f64)> = c.lines.iter().flat_map(|(_, v)| v.iter().copied()).collect();
    // Stable points are open blue circles, unstable ones vermillion
    // triangles (told apart by shape as well as hue), in order; the
    // legend's samples come after.
    let circles: Vec<&str> = elements(&svg, "circle").into_iter().filter(|c| attr(c, "stroke") == BLUE).collect();
    let stable: Vec<&(f64, f64, f64)> = points.iter().filter(|p| p.2 <= 0.0).collect();
    assert_eq!(circles.len(), stable.len() + 1, "one circle per stable point (+ legend)");
    let triangles = elements(&svg, "polygon").into_iter().filter(|p| attr(p, "fill") == RED).count();
    assert_eq!(triangles, points.len() - stable.len() + 1, "one triangle per unstable point (+ legend)");
    // Every ND is labelled, and the engine orders that cross the modes'
    // band: the chart starts at 1000 − 5 % of the 4000 rpm span = 800 rpm,
    // the modes span 200..612 Hz up to 5000 rpm, so EO k crosses them for
    // k·5000/60 ≥ 200 and k·800/60 ≤ 612: k = 3..45, 43 orders, every
    // fourth drawn (at most 12): EO 3, 7, …, 43.
    let t = texts(&svg);
    for name in ["ND 2", "ND 4", "ND 6"] {
        assert!(t.contains(&name), "{name} not labelled: {t:?}");
    }
    // Each drawn order is a dashed grey line; its label is kept where it
    // covers no other label (the orders crowd at the top left).
    let dashed = svg.matches("stroke=\"#969696\"").count();
    assert!(dashed >= 11 * 2, "eleven dashed EO lines: {dashed} grey strokes");
    let eo: Vec<u32> = t.iter().filter_map(|s| s.strip_prefix("EO ")?.parse().ok()).collect();
    assert!(eo.len() >= 8 && eo.contains(&3), "{eo:?}");
    assert!(eo.iter().all(|k| (3..=43).contains(k) && (k - 3) % 4 == 0), "{eo:?}");
    let wmax = points.iter().fold(0.0f64, |a, p| a.max(p.2.abs()));
    for (circle, p) in circles.iter().zip(&stable) {
        let r = (3.0 + 8.0 * (p.2.abs() / wmax).sqrt()).round();
        assert_eq!(num(circle, "r"), r, "{p:?}: {circle}");
    }
    // Positions: x grows with speed, y falls with frequency (SVG y runs down).
    for pair in circles[..stable.len()].windows(2).take(3) {
        assert!(num(pair[1], "cx") > num(pair[0], "cx") && num(pair[1], "cy") < num(pair[0], "cy"));
    }
}

#[test]
fn tornado_bars_end_at_their_low_and_high_values_widest_on_top() {
    let t = Tornado {
        title: "t".into(),
        value_label: "W (J)".into(),
        nominal: 1.0,
        bars: vec![("p0".into(), 0.2, 3.0), ("t0".into(), 1.5, 0.75), ("gap".into(), -1.0, 2.0)],
        inputs: vec![(191_775.73, 208_224.27), (290.0, 310.0), (0.9, 1.1)],
        units: vec!["Pa".into(), "K".into(), "-".into()],
    };
    let svg = tornado_chart(&t).unwrap();
    assert_eq!(svg, tornado_chart(&t).unwrap(), "deterministic bytes");
    // Skip the background; then per bar a blue (low end) and a red (high end) rectangle.
    // The legend's two swatches (a blue and a red) come last.
    let all: Vec<&str> =
        elements(&svg, "rect").into_iter().filter(|r| [RED, BLUE].contains(&attr(r, "fill"))).collect();
    assert_eq!(all.len(), 2 * t.bars.len() + 2);
    let rects = &all[..2 * t.bars.len()];
    // Every rectangle has one edge on the nominal line; the other end is an
    // affine function of the value: fit it on the widest bar, check the rest.
    let ends = |r: &str| (num(r, "x"), num(r, "x") + num(r, "width"));
    let (a, b) = (ends(rects[0]), ends(rects[1]));
    let x_nominal = [a.0, a.1].into_iter().find(|x| *x == b.0 || *x == b.1).unwrap();
    let far = |r: &str| {
        let (l, h) = ends(r);
        if (l - x_nominal).abs() < 0.5 { h } else { l }
    };
    // Drawn bottom to top by width: the last pair is the widest (gap, on top).
    let sorted = {
        let mut v = t.bars.clone();
        v.sort_by(|x, y| (x.2 - x.1).abs().total_cmp(&(y.2 - y.1).abs()));
        v
    };
    let scale = (far(rects[5]) - x_nominal) / (sorted[2].2 - t.nominal);
    for (k, bar) in sorted.iter().enumerate() {
        let (lo, hi) = (rects[2 * k], rects[2 * k + 1]);
        assert_eq!((attr(lo, "fill"), attr(hi, "fill")), (BLUE, RED));
        for (r, v) in [(lo, bar.1), (hi, bar.2)] {
            let expect = x_nominal + scale * (v - t.nominal);
            assert!((far(r) - expect).abs() <= 1.5, "{}: end at {} px, value {v} maps to {expect}", bar.0, far(r));
        }
    }
    let top = |r: &str| num(r, "y");
    assert!(top(rects[4]) < top(rects[2]) && top(rects[2]) < top(rects[0]), "widest on top");
}

#[test]
fn heat_map_cells_carry_the_sign_and_the_magnitude_of_their_values() {
    let (nx, ny) = (6usize, 5usize);
    let x: Vec<f64> = (0..nx).map(|i| 0.1 * 10f64.powf(i as f64 * 2.0 / 5.0)).collect();
    let y: Vec<f64> = (0..ny).map(|j| -2.0 + 0.75 * j as f64).collect();
    let values: Vec<f64> = (0..nx * ny).map(|k| (k as f64 - 13.5) * 0.01).collect();
    let h = HeatMap {
        title: "t".into(),
        x_label: "St".into(),
        y_label: "e h'".into(),
        legend: ("unstable", "stable"),
        x,
        y,
        values: values.clone(),
        curve: vec![],
        bar_label: "v (-)".into(),
    };
    let svg = heat_map(&h).unwrap();
    assert_eq!(svg, heat_map(&h).unwrap(), "deterministic bytes");
    // The cells: filled rectangles that are neither the white background nor the legend swatches.
    let cells: Vec<&str> = elements(&svg, "rect")
        .into_iter()
        .filter(|r| {
            let fill = attr(r, "fill");
            fill.starts_with('#') && fill != "#FFFFFF" && num(r, "width") > 20.0 && num(r, "x") < 870.0
        })
        .collect();
    assert_eq!(cells.len(), nx * ny, "one rectangle per cell");
    // The colour bar right of the map: 120 slices from the most negative
    // value (bottom, full blue) through white at 0 to the most positive
    // (top, full red), the scale symmetric about 0.
    let mut bar: Vec<(f64, (u8, u8, u8))> = elements(&svg, "rect")
        .into_iter()
        .filter(|r| attr(r, "fill").starts_with('#') && num(r, "x") > 870.0 && num(r, "x") < 985.0)
        .map(|r| (num(r, "y"), rgb(attr(r, "fill"))))
        .collect();
    bar.sort_by(|a, b| b.0.total_cmp(&a.0));
    assert_eq!(bar.len(), 120, "the colour bar's slices");
    let (bottom, top) = (bar[0].1, bar[119].1);
    assert!(bottom.2 > 190 && bottom.0 < 40, "full blue at the bottom: {bottom:?}");
    assert!(top.0 > 190 && top.2 < 40, "full red at the top: {top:?}");
    let (below, above) = (bar[59].1, bar[60].1);
    assert!(below.2 > below.0 && above.0 > above.2, "the sign changes at the middle: {below:?} {above:?}");
    assert!(below.0 > 200 && above.2 > 200, "near white at 0");
    // Order cells by position: y-major from the bottom (largest SVG y), x left to right.
    let mut pos: Vec<(f64, f64, &str)> = cells.iter().map(|c| (num(c, "y"), num(c, "x"), *c)).collect();
    pos.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.total_cmp(&b.1)));
    let vmax = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for ((_, _, cell), v) in pos.iter().zip(&values) {
        let (r, g, b) = rgb(attr(cell, "fill"));
        if *v > 0.0 {
            assert!(r > b, "{v}: {cell}")
        } else {
            assert!(b > r, "{v}: {cell}")
        }
        // Intensity √(|v|/max): the fade from white is that fraction of the full colour.
        // Green fades from white (255) to 20 (red cells) or 70 (blue cells).
        let t = (v.abs() / vmax).sqrt();
        let full = if *v > 0.0 { 20.0 } else { 70.0 };
        let expect = 255.0 - t * (255.0 - full);
        assert!((f64::from(g) - expect).abs() <= 1.0, "{v}: green {g} vs {expect}");
    }
}

#[test]
fn tornado_bars_carry_their_input_values_and_mode_charts_integer_nd_ticks() {
    let t = Tornado {
        title: "t".into(),
        value_label: "W (J)".into(),
        nominal: 1.0,
        bars: vec![("p0".into(), 0.2, 3.0), ("t0".into(), 1.5, 0.75)],
        inputs: vec![(191_775.73, 208_224.27), (290.0, 310.0)],
        units: vec!["Pa".into(), "K".into()],
    };
    let svg = tornado_chart(&t).unwrap();
    // Each bar's label gives its input's range in its unit, SI-prefixed.
    let labels = texts(&svg);
    for label in ["p0: 191.8 … 208.2 kPa", "t0: 290.0 … 310.0 K"] {
        assert!(labels.contains(&label), "{label} not on the chart: {labels:?}");
    }
    // Without inputs the label is the input's name alone.
    let bare = tornado_chart(&Tornado { inputs: vec![], ..t }).unwrap();
    assert!(texts(&bare).contains(&"p0") && !texts(&bare).iter().any(|l| l.contains("191.8")));
    // Mode chart: every x tick label is an integer ND, none empty-between.
    use seal_plot::{ModePoint, mode_chart};
    let modes: Vec<ModePoint> = (-4..=4)
        .map(|nd| ModePoint {
            nd,
            frequency: 1000.0 + 10.0 * f64::from(nd),
            value: f64::from(nd) * 1e-6,
            unstable: nd > 0,
        })
        .collect();
    let svg = mode_chart(&w_chart(modes)).unwrap();
    let texts = texts(&svg);
    for nd in -4..=4 {
        assert!(texts.contains(&nd.to_string().as_str()), "ND {nd} tick missing: {texts:?}");
    }
    // No half-ND tick labels (-3.5, 0.5, ...).
    assert!(!texts.iter().any(|t| t.parse::<f64>().is_ok_and(|v| (v.fract().abs() - 0.5).abs() < 1e-9)), "{texts:?}");
    // The value axis in its prefixed unit: W of 4e-6 J reads 4 on an axis
    // in µJ, not 4.000e-6 or 0.0.
    assert!(texts.contains(&"W (µJ)") && texts.contains(&"4") && !texts.contains(&"-0.0"), "{texts:?}");
}

/// An axis through zero keeps plotters' labels but not the sign of its
/// zero: the heat map over ẽh′ = −1 … 1 printed its middle tick as "-0.0"
/// (a sum of tick steps at −1e-17), and so could a line chart's default axis.
#[test]
fn ticks_at_zero_have_no_sign() {
    let (nx, ny) = (4usize, 11usize);
    let h = HeatMap {
        title: "t".into(),
        x_label: "St".into(),
        y_label: "e h'".into(),
        legend: ("unstable", "stable"),
        x: (0..nx).map(|i| 0.1 * 10f64.powi(i as i32)).collect(),
        y: (0..ny).map(|j| -1.0 + 0.2 * j as f64).collect(),
        values: vec![0.5; nx * ny],
        curve: vec![],
        bar_label: "v (-)".into(),
    };
    let svg = heat_map(&h).unwrap();
    let ticks = texts(&svg);
    assert!(ticks.contains(&"0.0") && ticks.contains(&"-0.2") && ticks.contains(&"0.2"), "{ticks:?}");
    assert!(!ticks.iter().any(|t| t.starts_with("-0") && t.parse::<f64>() == Ok(0.0)), "{ticks:?}");
    let chart = seal_plot::Chart {
        title: "t".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        log_x: false,
        log_y: false,
        x: (-1.0, 1.0),
        y: (-0.3, 0.3),
        legend_low: false,
        bands: Vec::new(),
        points: Vec::new(),
    };
    let series =
        [seal_plot::Series { name: String::new(), points: vec![(-1.0, -0.3), (1.0, 0.3)], dashed: false, color: None }];
    let ticks: Vec<String> =
        texts(&seal_plot::line_chart(&chart, &series).unwrap()).into_iter().map(str::to_owned).collect();
    assert!(ticks.iter().any(|t| t == "0"), "{ticks:?}");
    assert!(!ticks.iter().any(|t| t.starts_with("-0") && t.parse::<f64>() == Ok(0.0)), "{ticks:?}");
}

/// The engineering-notation axes through zero label their zero tick "0":
/// plotters places it as a sum of steps, a rounding error from zero, which
/// the mode chart of `run --svg` printed as "-3.388e-21" (the LPT
/// interstage example) and the tornado as "-111.0e-18". No label reads a
/// nonzero number within 1e-9 of the charted values' scale, and every mode
/// chart (its value axis symmetric about zero) has its "0".
#[test]
fn engineering_axes_through_zero_label_zero_as_zero() {
    use seal_plot::{ModePoint, mode_chart};
    // Is `t` the text of a number smaller than 1e-9 of `scale` but not 0?
    let tiny = |t: &str, scale: f64| t.parse::<f64>().is_ok_and(|v| v != 0.0 && v.abs() < 1e-9 * scale);
    let mut zeros = 0;
    for k in 0..60 {
        let v = 1e-7 * 1.37f64.powi(k);
        let modes = vec![
            ModePoint { nd: 0, frequency: 100.0, value: v, unstable: true },
            ModePoint { nd: 1, frequency: 100.0, value: -0.3 * v, unstable: false },
        ];
        let ticks = texts(&mode_chart(&w_chart(modes)).unwrap()).into_iter().map(str::to_owned).collect::<Vec<_>>();
        assert!(!ticks.iter().any(|t| tiny(t, v)), "W up to {v}: {ticks:?}");
        zeros += usize::from(ticks.iter().any(|t| t == "0"));
        let t = Tornado {
            title: "t".into(),
            value_label: "W (J)".into(),
            nominal: 0.1 * v,
            bars: vec![("a".into(), -0.37 * v, v)],
            inputs: vec![],
            units: vec![],
        };
        let ticks = texts(&tornado_chart(&t).unwrap()).into_iter().map(str::to_owned).collect::<Vec<_>>();
        assert!(!ticks.iter().any(|t| tiny(t, v)), "tornado to {v}: {ticks:?}");
    }
    // Each chart's symmetric value axis has its zero tick.
    assert_eq!(zeros, 60);
}

/// A W chart of `modes` titled "m": zero threshold, nothing marked.
fn w_chart(modes: Vec<seal_plot::ModePoint>) -> seal_plot::ModeChart {
    seal_plot::ModeChart {
        title: "m".into(),
        value_label: "W (J)".into(),
        modes,
        threshold: (0.0, String::new()),
        unstable_above: true,
        least_stable: None,
    }
}
