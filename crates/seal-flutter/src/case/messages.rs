//! The messages of a case file that does not parse: the field a TOML or
//! JSON error belongs to, and its wording; and a library error met while
//! validating one, as the field it is written in ([`field_error`]).

use crate::error::{UserError, param_message};
use seal_flow::FlowError;
use seal_linear::LinearError;

/// A parser's message with a NaN it quotes spelled out, as every other
/// message spells it (the program never prints "NaN").
pub(super) fn no_nan(msg: &str) -> String {
    msg.replace("NaN", "not-a-number")
}

/// The `[section] key` of the `key = value` line holding byte `offset`,
/// so that a value TOML cannot read (an overflowing number, a wrong type)
/// is reported with the field it belongs to.
pub(super) fn field_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[start..].lines().next()?;
    // A table header names itself (a duplicate table, say).
    let trimmed = line.trim();
    if trimmed.starts_with('[') {
        return trimmed.find(']').map(|i| trimmed[..=i].to_owned() + if trimmed.starts_with("[[") { "]" } else { "" });
    }
    let key = line.split_once('=')?.0.trim();
    if key.is_empty() || key.starts_with('#') {
        return None;
    }
    // The nearest header above: `[name]` or `[[name]]`, kept as written.
    let section = text[..start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(|l| l.find(']').map(|i| format!("{}{} ", &l[..=i], if l.starts_with("[[") { "]" } else { "" })))
        .unwrap_or_default();
    Some(format!("{section}{key}"))
}

/// The field a deserialisation error is at, in the case file's words:
/// `[geometry] gaps`, `[[modes]] entry 2 motion centre`, `[swirl] cavity`;
/// `None` at the top level.
pub(super) fn field_path(path: &serde_path_to_error::Path) -> Option<String> {
    use serde_path_to_error::Segment;
    let segs: Vec<&Segment> = path.iter().collect();
    let (first, rest) = segs.split_first()?;
    let Segment::Map { key } = first else { return None };
    let (mut out, rest) = match rest.split_first() {
        Some((Segment::Seq { index }, more)) => (format!("[[{key}]] entry {}", index + 1), more),
        _ => (format!("[{key}]"), rest),
    };
    for seg in rest {
        match seg {
            Segment::Map { key } => {
                out.push(' ');
                out.push_str(key);
            }
            Segment::Seq { index } => out.push_str(&format!(" entry {}", index + 1)),
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    Some(out)
}

/// A TOML reader's message in the case file's words: an enum given a
/// number or a table is "wanted string or table" there.
pub(super) fn toml_message(msg: &str) -> String {
    types_in_words(msg.trim_end()).replace("wanted string or table", "expected a name in quotes (a string)")
}

/// Rust's type names in a reader's message as the user knows them.
pub(super) fn types_in_words(msg: &str) -> String {
    msg.replace("expected f64", "expected a number").replace("expected i64", "expected an integer")
}

/// A JSON reader's message without its own " at line L column C" (the
/// line is given before the field).
pub(super) fn json_message(msg: &str) -> String {
    let msg = match msg.rfind(" at line ") {
        Some(i) => &msg[..i],
        None => msg,
    };
    let msg = if msg == "trailing characters" {
        "trailing characters after the case's closing brace: a JSON case is one object"
    } else {
        msg
    };
    types_in_words(msg)
}

pub(super) fn offset_to_line(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

/// The one-line error of a library error `e` met while validating `section`
/// of the case file `source`, naming the section the parameter is written
/// in, with what it is about; `gaps_listed` when the file writes `gaps =
/// [...]`, `(p0, pe)` its pressures (Pa). The one place the file's load and
/// a typed edit of the case turn a library error into the user's.
pub(super) fn field_error(
    source: &str,
    section: &str,
    e: LinearError,
    gaps_listed: bool,
    (p0, pe): (f64, f64),
) -> UserError {
    match e {
        LinearError::Param(p) | LinearError::Flow(FlowError::Param(p)) => {
            // The section a parameter is written in, whichever
            // constructor checked it (a gap ratio is geometry).
            let section = match p.name.split([' ', '/']).next().unwrap_or_default() {
                "p0" | "pe" | "t0" => "operating",
                "gamma" | "r_gas" => "gas",
                n if n.starts_with("gap")
                    || ["radius", "pitch", "height", "heights", "tip_radii", "land_normals"].contains(&n) =>
                {
                    "geometry"
                }
                _ => section,
            };
            if p.name == "gap_exit/gap_inlet" && gaps_listed {
                // The two-fin check of a `gaps = [H1, H2]` list: a
                // ratio the user did not write, in five digits.
                return UserError::new(format!(
                    "{source}: [geometry] gaps: fin 2's gap is {} times fin 1's, out of range: must be {}",
                    seal_flow::param::show_digits(p.value, 5),
                    p.range
                ))
                .about("[geometry] gaps");
            }
            let field = format!("[{section}] {}", p.name);
            UserError::new(format!("{source}: {}", param_message(&field, &p))).about(field)
        }
        LinearError::Flow(FlowError::NoForwardFlow { p0, pe }) => UserError::new(format!(
            "{source}: [operating] pe = {} Pa is out of range: must be below p0 = {} Pa (forward flow)",
            seal_flow::param::show(pe),
            seal_flow::param::show(p0)
        ))
        .about("[operating] pe"),
        LinearError::Flow(FlowError::Solve(e)) => UserError::new(format!(
            "{source}: [operating] and [geometry]: the steady state could not be solved for pi_T = p0/pe = {} with these gaps (double precision runs out: {e}); bring the gaps or the pressure ratio closer to a real seal",
            seal_flow::param::show(p0 / pe)
        ))
        .about("[operating] and [geometry]"),
        e @ (LinearError::TipRadii { .. } | LinearError::ZeroNormal { .. }) => {
            UserError::new(format!("{source}: [geometry] {e}"))
        }
        other => UserError::new(format!("{source}: {other}")),
    }
}
