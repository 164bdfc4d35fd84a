//! A layout check of an SVG figure's text, as a reviewer's eye does it:
//! every `<text>` element's box estimated from its font size, anchor and
//! rotation, then every box inside the canvas, none over another, none
//! below the smallest size a printed page reads.
//!
//! The extents are estimates (no font is loaded): a glyph is
//! [`GLYPH_WIDTH`] of the font size wide on average (DejaVu Sans, the
//! default sans-serif of Debian, averages 0.55–0.64 em over digits and
//! lower case), a line one font size tall. The vertical placement follows
//! plotters' `dy` offsets (`0.76em` below the anchor, `0.5ex` centred,
//! `-0.5ex` above it, none on the baseline).

/// Average glyph width in em.
pub const GLYPH_WIDTH: f64 = 0.58;

/// The smallest text size the figures use, px.
pub const MIN_TEXT_PX: f64 = 12.0;

/// One text element's estimated box, px: left, top, right, bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct TextBox {
    /// The text.
    pub text: String,
    /// Font size, px.
    pub size: f64,
    /// Left, top, right, bottom, px.
    pub bounds: (f64, f64, f64, f64),
}

fn attribute(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let at = tag.find(&key)? + key.len();
    Some(tag[at..at + tag[at..].find('"')?].to_owned())
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// Characters that take width: combining marks (U+0300–U+036F) sit on
/// the previous glyph.
pub(crate) fn glyphs(text: &str) -> usize {
    text.chars().filter(|c| !('\u{300}'..='\u{36f}').contains(c)).count()
}

/// The canvas size of an SVG (its `width` and `height`), px.
pub fn canvas(svg: &str) -> Option<(f64, f64)> {
    let tag = &svg[svg.find("<svg")?..];
    let tag = &tag[..tag.find('>')?];
    Some((attribute(tag, "width")?.parse().ok()?, attribute(tag, "height")?.parse().ok()?))
}

/// Every non-empty `<text>` element of `svg` with its estimated box.
pub fn text_boxes(svg: &str) -> Vec<TextBox> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        let after = &rest[i..];
        let Some(close) = after.find('>') else { break };
        let tag = &after[..close];
        let Some(end) = after.find("</text>") else { break };
        let text = unescape(after[close + 1..end].trim());
        rest = &after[end..];
        if text.is_empty() {
            continue;
        }
        let num = |name: &str| attribute(tag, name).and_then(|v| v.parse::<f64>().ok());
        let (x, y, size) = (num("x").unwrap_or(0.0), num("y").unwrap_or(0.0), num("font-size").unwrap_or(16.0));
        let width = GLYPH_WIDTH * size * glyphs(&text) as f64;
        let (left, right) = match attribute(tag, "text-anchor").as_deref() {
            Some("middle") => (x - 0.5 * width, x + 0.5 * width),
            Some("end") => (x - width, x),
            _ => (x, x + width),
        };
        let (top, bottom) = match attribute(tag, "dy").as_deref() {
            Some("0.76em") => (y, y + size),
            Some("0.5ex") => (y - 0.5 * size, y + 0.5 * size),
            Some("-0.5ex") => (y - size, y),
            _ => (y - 0.8 * size, y + 0.2 * size),
        };
        // A quarter turn about (x, y) swaps the box's sides.
        let bounds = match attribute(tag, "transform") {
            Some(t) if t.starts_with("rotate(270") || t.starts_with("rotate(90") => {
                let quarter = |(px, py): (f64, f64)| {
                    if t.starts_with("rotate(270") {
                        (x + (py - y), y - (px - x))
                    } else {
                        (x - (py - y), y + (px - x))
                    }
                };
                let (a, b) = (quarter((left, top)), quarter((right, bottom)));
                (a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1))
            }
            _ => (left, top, right, bottom),
        };
        out.push(TextBox { text, size, bounds });
    }
    out
}

/// What a reviewer would mark on `svg`: text below [`MIN_TEXT_PX`], text
/// that leaves the canvas, and pairs of texts that overlap by more than a
/// pixel each way; empty when the figure reads cleanly.
pub fn layout_problems(svg: &str) -> Vec<String> {
    let Some((w, h)) = canvas(svg) else { return vec!["no <svg width height>".into()] };
    let boxes = text_boxes(svg);
    let mut problems = Vec::new();
    for b in &boxes {
        let (l, t, r, bt) = b.bounds;
        if b.size < MIN_TEXT_PX - 1e-9 {
            problems.push(format!("\"{}\" is {:.1} px, below {MIN_TEXT_PX} px", b.text, b.size));
        }
        if l < -0.5 || t < -0.5 || r > w + 0.5 || bt > h + 0.5 {
            problems.push(format!("\"{}\" leaves the {w}×{h} canvas: {l:.0}..{r:.0} × {t:.0}..{bt:.0}", b.text));
        }
    }
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            let dx = a.bounds.2.min(b.bounds.2) - a.bounds.0.max(b.bounds.0);
            let dy = a.bounds.3.min(b.bounds.3) - a.bounds.1.max(b.bounds.1);
            if dx > 1.0 && dy > 1.0 {
                problems.push(format!("\"{}\" overlaps \"{}\"", a.text, b.text));
            }
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    fn svg(body: &str) -> String {
        format!("<svg width=\"200\" height=\"100\" xmlns=\"http://www.w3.org/2000/svg\">{body}</svg>")
    }

    #[test]
    fn a_clean_figure_has_no_problems() {
        let s = svg(
            r#"<text x="10" y="20" font-size="12">left</text><text x="190" y="80" text-anchor="end" font-size="12">right</text>"#,
        );
        assert_eq!(layout_problems(&s), Vec::<String>::new());
    }

    #[test]
    fn small_clipped_and_overlapping_text_is_found() {
        // 9 px: too small.
        let s = svg(r#"<text x="10" y="20" font-size="9">tiny</text>"#);
        assert_eq!(layout_problems(&s).len(), 1);
        // Ends past the right edge: 20 glyphs of 12 px from x = 100.
        let s = svg(r#"<text x="100" y="50" font-size="12">aaaaaaaaaaaaaaaaaaaa</text>"#);
        assert!(layout_problems(&s)[0].contains("leaves"));
        // Two labels on one spot.
        let s = svg(
            r#"<text x="50" y="50" font-size="12">104.5e3</text><text x="60" y="50" font-size="12">95.50e3</text>"#,
        );
        assert!(layout_problems(&s)[0].contains("overlaps"));
        // A rotated axis title near the left edge stays inside: its box
        // runs up and down from (12, 50), 12 px to the right.
        let s = svg(
            r#"<text x="2" y="50" dy="0.76em" text-anchor="middle" font-size="12" transform="rotate(270, 2, 50)">W (J)</text>"#,
        );
        let b = &text_boxes(&s)[0];
        assert!((b.bounds.0 - 2.0).abs() < 1e-9 && (b.bounds.2 - 14.0).abs() < 1e-9, "{b:?}");
        assert!(layout_problems(&s).is_empty());
    }
}
