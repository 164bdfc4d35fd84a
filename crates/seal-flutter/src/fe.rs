//! Modes from a finite-element post-processor: a CSV with one row per
//! shape entry (docs/theory.md §10).
//!
//! ```text
//! nd,frequency_hz,kind,index,re,im
//! 2,2450.0,gap,1,1.0e-3,0.0
//! 2,2450.0,gap,2,8.0e-4,1.0e-5
//! 2,2450.0,area,1,4.0e-6,0.0
//! ```
//!
//! `kind` is `gap` (fin j's effective gap change δH_j, m per unit modal
//! amplitude, + opening) or `area` (cavity k's cross-section change δA_k,
//! m²/m, + growing); `index` is 1-based. One mode per (nd, frequency), in
//! the order of first appearance; an entry a mode does not list is zero.
//!
//! Rows belong to one mode when their ND is the same and their frequencies
//! agree within [`FREQUENCY_MATCH`] (relative): a post-processor that prints
//! a frequency with a different last digit on one row does not split a
//! mode. Several modes of one ND must list the same entries, so that a row
//! whose frequency was mistyped (a split mode, half its shape in each part)
//! is an error naming its rows rather than a bogus second mode.

use crate::error::UserError;
use seal_flow::param::show;
use seal_linear::{GeneralShape, c64};

/// Two rows of one ND are one mode when their frequencies differ by at most
/// this fraction of the larger (FE tables print 7 to 10 significant digits).
pub const FREQUENCY_MATCH: f64 = 1e-6;

/// The columns, in order.
pub const COLUMNS: [&str; 6] = ["nd", "frequency_hz", "kind", "index", "re", "im"];

/// Parses the CSV `text` (named `name` in errors) for a seal with `fins`
/// fins: (nd, frequency in Hz, shape) per mode.
///
/// # Errors
/// One line naming the file, the row and the column: missing or unknown
/// columns, a value that is not a number, an unknown `kind`, an index out of
/// range, a duplicate entry, a shape that is all zero.
pub fn parse_modes_csv(text: &str, name: &str, fins: usize) -> Result<Vec<(i64, f64, GeneralShape)>, UserError> {
    let err = |row: usize, msg: String| UserError::new(format!("{name}:{row}: {msg}"));
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((hrow, header)) = lines.next() else {
        return Err(UserError::new(format!("{name}: empty CSV: expected the header {}", COLUMNS.join(","))));
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    if cols != COLUMNS {
        return Err(err(hrow + 1, format!("header is '{}': expected {}", cols.join(","), COLUMNS.join(","))));
    }
    struct Entry {
        nd: i64,
        f: f64,
        gap: Vec<Option<c64>>,
        area: Vec<Option<c64>>,
        row: usize,
        rows: Vec<usize>,
    }
    let mut modes: Vec<Entry> = Vec::new();
    let mut by_nd: std::collections::BTreeMap<i64, Vec<usize>> = std::collections::BTreeMap::new();
    for (i, line) in lines {
        let row = i + 1;
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != COLUMNS.len() {
            return Err(err(
                row,
                format!("{} columns: expected {} ({})", cells.len(), COLUMNS.len(), COLUMNS.join(",")),
            ));
        }
        let num = |c: usize| -> Result<f64, UserError> {
            cells[c]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| err(row, format!("{} = '{}' is not a finite number", COLUMNS[c], cells[c])))
        };
        let nd: i64 = cells[0].parse().map_err(|_| err(row, format!("nd = '{}' is not an integer", cells[0])))?;
        let f = num(1)?;
        if f <= 0.0 {
            return Err(err(row, format!("frequency_hz = {f} is out of range: must be > 0")));
        }
        let index: usize = cells[3]
            .parse()
            .ok()
            .filter(|&k| k >= 1)
            .ok_or_else(|| err(row, format!("index = '{}' is not an integer >= 1", cells[3])))?;
        let z = c64::new(num(4)?, num(5)?);
        // The modes of this ND so far (a few per ND: linear in the rows).
        let of_nd = by_nd.entry(nd).or_default();
        let pos = match of_nd.iter().copied().find(|&p| (modes[p].f - f).abs() <= FREQUENCY_MATCH * modes[p].f.max(f)) {
            Some(p) => p,
            None => {
                modes.push(Entry { nd, f, gap: vec![None; fins], area: vec![None; fins - 1], row, rows: Vec::new() });
                of_nd.push(modes.len() - 1);
                modes.len() - 1
            }
        };
        let m = &mut modes[pos];
        m.rows.push(row);
        let (slot, count) = match cells[2] {
            "gap" => (&mut m.gap, fins),
            "area" => (&mut m.area, fins - 1),
            other => return Err(err(row, format!("kind = '{other}' is unknown: expected gap or area"))),
        };
        if index > count {
            return Err(err(
                row,
                format!("index = {index} is out of range for kind {}: the seal has {count} (1..={count})", cells[2]),
            ));
        }
        if slot[index - 1].replace(z).is_some() {
            return Err(err(row, format!("duplicate entry: ND {nd}, {f} Hz, {} {index} appears twice", cells[2])));
        }
    }
    if modes.is_empty() {
        return Err(UserError::new(format!("{name}: no mode rows after the header")));
    }
    // Modes of one ND list the same entries (else a mistyped frequency split one).
    let listed = |m: &Entry| -> Vec<bool> { m.gap.iter().chain(&m.area).map(Option::is_some).collect() };
    for of_nd in by_nd.values() {
        let (b, rest) = (&modes[of_nd[0]], &of_nd[1..]);
        if let Some(a) = rest.iter().map(|&p| &modes[p]).find(|a| listed(a) != listed(b)) {
            let rows = |m: &Entry| m.rows.iter().map(usize::to_string).collect::<Vec<_>>().join(", ");
            return Err(UserError::new(format!(
                "{name}: ND {} has rows at {} Hz (rows {}) and at {} Hz (rows {}) that list different entries: \
                 rows of one mode must give one frequency_hz (within a relative {FREQUENCY_MATCH:e}), \
                 and two modes of one ND must each list every entry (0 where it is zero)",
                a.nd,
                show(b.f),
                rows(b),
                show(a.f),
                rows(a)
            )));
        }
    }
    modes
        .into_iter()
        .map(|m| {
            let zero = c64::new(0.0, 0.0);
            let gap: Vec<c64> = m.gap.iter().map(|z| z.unwrap_or(zero)).collect();
            let area: Vec<c64> = m.area.iter().map(|z| z.unwrap_or(zero)).collect();
            let shape = GeneralShape::new(gap, area)
                .map_err(|_| err(m.row, format!("the mode ND {} at {} Hz has an all-zero shape", m.nd, m.f)))?;
            Ok((m.nd, m.f, shape))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str =
        "nd,frequency_hz,kind,index,re,im\n2,100,gap,1,1e-3,0\n2,100,area,1,2e-6,1e-7\n3,120,gap,2,5e-4,0\n";

    #[test]
    fn groups_rows_by_mode_and_fills_missing_entries_with_zero() {
        let m = parse_modes_csv(GOOD, "m.csv", 2).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!((m[0].0, m[0].1), (2, 100.0));
        assert_eq!(m[0].2.gap_change(), &[c64::new(1e-3, 0.0), c64::new(0.0, 0.0)]);
        assert_eq!(m[0].2.area_change(), &[c64::new(2e-6, 1e-7)]);
        assert_eq!(m[1].2.gap_change()[1], c64::new(5e-4, 0.0));
    }

    #[test]
    fn a_frequency_differing_in_the_tenth_digit_is_the_same_mode() {
        let text = "nd,frequency_hz,kind,index,re,im\n2,2450.0,gap,1,1e-3,0\n2,2450.000001,gap,2,5e-4,0\n\
                    2,2450,area,1,2e-6,0\n2,3100,gap,1,1,0\n2,3100,gap,2,1,0\n2,3100,area,1,0,0\n";
        let modes = parse_modes_csv(text, "m.csv", 2).unwrap();
        assert_eq!(modes.len(), 2, "one mode at 2450 Hz and one at 3100 Hz");
        assert_eq!(modes[0].1, 2450.0, "the first row's frequency");
        assert_eq!(modes[0].2.gap_change()[1], c64::new(5e-4, 0.0), "the off-digit row belongs to the first mode");
        assert_eq!(modes[1].2.gap_change()[0], c64::new(1.0, 0.0));
        // Beyond the tolerance with the same entries: two genuine modes.
        let two = "nd,frequency_hz,kind,index,re,im\n2,100,gap,1,1,0\n2,100.001,gap,1,2,0\n";
        assert_eq!(parse_modes_csv(two, "m.csv", 2).unwrap().len(), 2);
    }

    #[test]
    fn bad_tables_name_the_row_and_column() {
        let bad = |t: &str, needle: &str| {
            let e = parse_modes_csv(t, "m.csv", 2).unwrap_err().to_string();
            assert!(e.contains(needle) && e.starts_with("m.csv"), "{e}");
        };
        bad("nd,frequency_hz,kind,index,re\n", "header");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,gapp,1,1,0\n", ":2: kind");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,gap,3,1,0\n", "index = 3");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,area,2,1,0\n", "index = 2");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,gap,1,nan,0\n", "re = 'nan'");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,gap,1,1,0\n2,100,gap,1,2,0\n", "duplicate");
        bad("nd,frequency_hz,kind,index,re,im\n2,100,gap,1,0,0\n", "all-zero");
        bad("nd,frequency_hz,kind,index,re,im\n2.5,100,gap,1,1,0\n", "nd = '2.5'");
        // A mistyped frequency on one row: a split mode, named with its rows.
        bad(
            "nd,frequency_hz,kind,index,re,im\n2,2450,gap,1,1e-3,0\n2,2451,gap,2,1e-3,0\n2,2450,area,1,1e-6,0\n",
            "ND 2 has rows at 2450 Hz (rows 2, 4) and at 2451 Hz (rows 3)",
        );
        bad("", "empty CSV");
    }
}
