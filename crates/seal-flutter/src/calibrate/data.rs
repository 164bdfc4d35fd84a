//! The data file of `calibrate`: CSV with a header naming its columns
//! (docs/theory.md §16; the column list in the parent module's
//! documentation), read into measured points with their lines.

use crate::error::UserError;
use seal_calibrate::Point;

/// One measured point as read, with its line in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The line of the data file (the header is line 1).
    pub line: usize,
    /// The measurements.
    pub point: Point,
}

/// The columns a data file may have for `fins` fins.
fn known_column(name: &str, fins: usize) -> bool {
    let indexed = |prefix: &str, max: usize| {
        name.strip_prefix(prefix).and_then(|k| k.parse::<usize>().ok()).is_some_and(|k| (1..=max).contains(&k))
    };
    ["p0", "t0", "pe", "m_dot", "speed", "set", "sd_m_dot"].contains(&name)
        || indexed("p", fins - 1)
        || indexed("sd_p", fins - 1)
        || indexed("c", fins)
}

/// The points of a data file (`name` for messages) for a seal of `fins`
/// fins.
///
/// # Errors
/// One line naming the file, the line and the column: an unknown or
/// repeated column, a missing p0, t0 or pe column, a cell that is not a
/// number, a row of the wrong length, or no data row.
pub fn read_points(text: &str, name: &str, fins: usize) -> Result<Vec<Row>, UserError> {
    let err = |line: usize, msg: String| UserError::new(format!("{name}: line {line}: {msg}"));
    let mut lines =
        text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((head_line, head)) = lines.next() else {
        return Err(err(1, "no header: the first line names the columns (p0, t0, pe, m_dot, p1, ...)".into()));
    };
    let columns: Vec<String> = head.split(',').map(|c| c.trim().to_ascii_lowercase()).collect();
    for (i, c) in columns.iter().enumerate() {
        if !known_column(c, fins) {
            return Err(err(
                head_line,
                format!(
                    "column '{c}' is unknown: expected p0, t0, pe, m_dot, p1 ... p{}, and optionally speed, set, c1 ... c{fins}, sd_m_dot, sd_p1 ... (a seal of {fins} fins)",
                    fins - 1
                ),
            ));
        }
        if columns[..i].contains(c) {
            return Err(err(head_line, format!("column '{c}' is given twice")));
        }
    }
    for need in ["p0", "t0", "pe"] {
        if !columns.iter().any(|c| c == need) {
            return Err(err(
                head_line,
                format!("column '{need}' is missing: every point needs p0 (Pa), t0 (K) and pe (Pa)"),
            ));
        }
    }
    let index = |c: &str| columns.iter().position(|x| x == c);
    let mut rows = Vec::new();
    for (line, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != columns.len() {
            return Err(err(line, format!("{} cells for {} columns", cells.len(), columns.len())));
        }
        let number = |c: &str| -> Result<Option<f64>, UserError> {
            let Some(i) = index(c) else { return Ok(None) };
            let cell = cells[i];
            if cell.is_empty() {
                return Ok(None);
            }
            cell.parse::<f64>().map(Some).map_err(|_| err(line, format!("column {c}: '{cell}' is not a number")))
        };
        let required = |c: &str| -> Result<f64, UserError> {
            number(c)?.ok_or_else(|| err(line, format!("column {c} is empty: every point needs p0, t0 and pe")))
        };
        let pressures = (1..fins).map(|k| number(&format!("p{k}"))).collect::<Result<Vec<_>, _>>()?;
        let sd_pressures = (1..fins).map(|k| number(&format!("sd_p{k}"))).collect::<Result<Vec<_>, _>>()?;
        let clearances = (1..=fins).map(|j| number(&format!("c{j}"))).collect::<Result<Vec<_>, _>>()?;
        let clearances = match clearances.iter().filter(|c| c.is_some()).count() {
            0 => None,
            n if n == fins => Some(clearances.into_iter().flatten().collect()),
            _ => return Err(err(line, format!("a clearance set gives every clearance c1 ... c{fins}, or none"))),
        };
        rows.push(Row {
            line,
            point: Point {
                p0: required("p0")?,
                t0: required("t0")?,
                pe: required("pe")?,
                m_dot: number("m_dot")?,
                pressures,
                sd_m_dot: number("sd_m_dot")?,
                sd_pressures,
                clearances,
                set: index("set").map(|i| cells[i].to_owned()).filter(|s| !s.is_empty()),
            },
        });
    }
    if rows.is_empty() {
        return Err(err(head_line, "no data row under the header".into()));
    }
    Ok(rows)
}

/// The rows grouped by clearance set, in the order the sets first appear.
pub(super) fn sets(rows: &[Row]) -> Vec<(String, Vec<&Row>)> {
    let mut out: Vec<(String, Vec<&Row>)> = Vec::new();
    for r in rows {
        let label = match (&r.point.set, &r.point.clearances) {
            (Some(s), _) => s.clone(),
            (None, Some(c)) => c.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join("/"),
            (None, None) => "all".into(),
        };
        match out.iter_mut().find(|(l, _)| *l == label) {
            Some((_, v)) => v.push(r),
            None => out.push((label, vec![r])),
        }
    }
    out
}
