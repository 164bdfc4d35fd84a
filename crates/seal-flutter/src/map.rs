//! `seal-flutter map`: stability maps streamed to CSV.
//!
//! Rows are formatted in parallel (rayon) in blocks of about
//! [`BLOCK_POINTS`] points and written in order through a buffered writer,
//! so memory stays flat however large the grid.

use crate::error::UserError;
use seal_analytic::Model;
use seal_analytic::kernel::{Column, ModelCoefficients, fill_w_tilde};
use std::io::Write;

mod csv;
mod dimensional;
use csv::{BATCH, Cell, put_ryu_spelling, text_len};
pub use csv::{FloatText, MAX_FLOAT_TEXT, RowBuf, fmt_f64, stream_rows};
pub use dimensional::{DimAxis, DimMap, RowAxis};

/// Points formatted per parallel block (bounds the memory in flight).
pub const BLOCK_POINTS: usize = 1 << 16;

/// The write buffer of [`stream_rows`]: a block's runs of rows longer than
/// this (a large map's, about 1 MB each) are written from their own
/// buffers without a copy; shorter ones are gathered into writes of this
/// size.
const WRITE_BUFFER: usize = 256 << 10;
/// Grids with more points than this show a progress bar on a terminal.
pub const PROGRESS_MIN_POINTS: usize = 1_000_000;
/// The largest grid side accepted.
pub const MAX_N: usize = 100_000;
/// The largest map written without `--force`, bytes of CSV.
pub const MAP_SIZE_LIMIT: f64 = 2e9;

/// The largest |value| of an --eh-range end (the bound of every ẽh′ the
/// product takes: [`crate::critical::EH_RANGE_MAX`]).
pub use crate::critical::EH_RANGE_MAX;

/// Sizes of a map from which its size is reported before it is written,
/// bytes of CSV.
pub const MAP_NOTE_BYTES: f64 = 1e7;

/// The largest |r/L| of an --r-range end.
pub const R_RANGE_MAX: f64 = 1e6;

/// The St range of the non-dimensional map: 1e-6 ≤ C < D ≤ 1e6.
pub const ST_RANGE: (f64, f64) = (1e-6, 1e6);

/// Ω fixed over the map, or Ω = k·St (Eq. 37): the one type `critical`
/// holds fixed too ([`crate::critical::Fixed`]).
pub use crate::critical::Fixed as Frequency;

/// A non-dimensional map over (ẽh′, St).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    /// The model.
    pub model: Model,
    /// Ω or k.
    pub frequency: Frequency,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
    /// ẽh′ range (linearly spaced).
    pub eh: (f64, f64),
    /// St range (log-spaced).
    pub st: (f64, f64),
    /// Points per axis.
    pub n: usize,
}

pub use seal_analytic::grid::{linspace, logspace};

/// The former name of [`StabilityMap`] ("ND" means nodal diameter in this
/// project; this map is non-dimensional). Kept so that old code builds.
pub type NdMap = StabilityMap;

impl StabilityMap {
    /// The ẽh′ value of row `i`.
    pub fn eh_at(&self, i: usize) -> f64 {
        linspace(self.eh.0, self.eh.1, self.n, i)
    }

    /// The St value of column `j`.
    pub fn st_at(&self, j: usize) -> f64 {
        logspace(self.st.0, self.st.1, self.n, j)
    }

    /// The per-column kernel pairs (see [`seal_analytic::kernel`]).
    pub fn columns_for(&self, st: &[f64]) -> Vec<Column> {
        st.iter()
            .map(|&s| {
                let omega = match self.frequency {
                    Frequency::Omega(o) => o,
                    Frequency::K(k) => k * s,
                };
                ModelCoefficients::new(self.model, omega, self.h_prime, self.gamma).column(1.0 / s)
            })
            .collect()
    }

    /// Streams the map as CSV (`eh,st,w_tilde,verdict`, ẽh′-major) to
    /// `out`; the verdict is the sign of W̃ (`unstable` where W̃ > 0,
    /// `neutral` where it is exactly 0).
    ///
    /// # Errors
    /// The writer's I/O error.
    pub fn write_csv<W: Write>(&self, out: W, progress: bool) -> std::io::Result<()> {
        let st: Vec<f64> = (0..self.n).map(|j| self.st_at(j)).collect();
        let columns = self.columns_for(&st);
        // Each row's cells are laid out from fixed-width pieces: the row's
        // "ẽh′," and every column's "St," formatted once, and the verdict,
        // each copied as one 32-byte move (a variable-length copy is a
        // memmove call), then W̃ as its text.
        let st_cells: Vec<Cell> = st.iter().map(|&s| Cell::of_float(s)).collect();
        let verdicts = [Cell::of(b",unstable\n"), Cell::of(b",stable\n"), Cell::of(b",neutral\n")];
        stream_rows(out, "eh,st,w_tilde,verdict\n", self.n, self.n, progress, |i, buf| {
            let eh = self.eh_at(i);
            let eh_cell = Cell::of_float(eh);
            let mut w = vec![0.0; columns.len()];
            fill_w_tilde(&columns, eh, &mut w);
            let mut texts: [zmij::Buffer; BATCH] = std::array::from_fn(|_| zmij::Buffer::new());
            // Room for every cell's full width; the row keeps only its text.
            let room = buf.room(w.len() * (3 * Cell::WIDTH + MAX_FLOAT_TEXT));
            let mut at = 0;
            // W̃ formatted BATCH at a time before any is copied, so that the
            // copies do not wait for the formatter's last stores.
            for (cells, ws) in st_cells.chunks(BATCH).zip(w.chunks(BATCH)) {
                let mut shown = [&b""[..]; BATCH];
                for ((t, b), v) in shown.iter_mut().zip(texts.iter_mut()).zip(ws) {
                    *t = b.format_finite(*v).as_bytes();
                }
                for ((s, v), t) in cells.iter().zip(ws).zip(shown) {
                    at = eh_cell.put(room, at);
                    at = s.put(room, at);
                    at = put_ryu_spelling(room, at, t);
                    let verdict = if *v > 0.0 {
                        0
                    } else if *v < 0.0 {
                        1
                    } else {
                        2
                    };
                    at = verdicts[verdict].put(room, at);
                }
            }
            buf.advance(at);
            Ok(())
        })
    }
}

/// The heat map of a non-dimensional map ([`StabilityMap::heat_map`]).
impl StabilityMap {
    /// The heat map of a non-dimensional map on at most 160×160 cells, with the
    /// critical-St curve.
    ///
    /// # Errors
    /// A [`UserError`] if a critical-St solve fails.
    #[cfg(feature = "report")]
    pub fn heat_map(&self) -> Result<crate::plot::HeatMap, UserError> {
        let map = self;
        let m = map.n.min(160);
        let coarse = StabilityMap { n: m, ..map.clone() };
        let x: Vec<f64> = (0..m).map(|j| coarse.st_at(j)).collect();
        let y: Vec<f64> = (0..m).map(|i| coarse.eh_at(i)).collect();
        let cols = coarse.columns_for(&x);
        let mut values = vec![0.0; m * m];
        for (i, row) in values.chunks_mut(m).enumerate() {
            seal_analytic::kernel::fill_w_tilde(&cols, y[i], row);
        }
        let mut curve = Vec::new();
        for i in 0..400 {
            let e = crate::map::linspace(map.eh.0, map.eh.1, 400, i);
            let roots = match map.frequency {
                Frequency::Omega(o) => seal_analytic::st_critical_fixed_omega(map.model, o, e, map.h_prime, map.gamma),
                Frequency::K(k) => seal_analytic::st_critical_fixed_k(map.model, k, e, map.h_prime, map.gamma),
            }
            .map_err(crate::error::flag_err)?;
            curve.extend(roots.into_iter().filter(|s| (map.st.0..=map.st.1).contains(s)).map(|s| (s, e)));
        }
        let what = match map.frequency {
            Frequency::Omega(o) => format!("Ω = {o}"),
            Frequency::K(k) => format!("k = {k}"),
        };
        Ok(crate::plot::HeatMap {
            title: format!("W̃ ({}, {what}, h′ = {}, γ = {})", map.model.name(), map.h_prime, map.gamma),
            x_label: "St = ω R/(ND a_c) (-)".into(),
            y_label: "ẽh′ (-)".into(),
            legend: ("unstable (W̃ > 0)", "stable (W̃ < 0)"),
            x,
            y,
            values,
            curve,
            bar_label: "W̃ (-); black line: W̃ = 0, stability limit".into(),
        })
    }
}

/// Set (by the command line's Ctrl-C handler) to stop a streamed map at the
/// next block: [`stream_rows`] then returns an `Interrupted` I/O error, so the
/// caller can remove its partial output.
pub static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

impl StabilityMap {
    /// An upper bound on the CSV's size in bytes: the axes' texts exactly,
    /// every W̃ at the longest float text and the longest verdict.
    pub fn size_bound(&self) -> f64 {
        let n = self.n as f64;
        let per_point = (MAX_FLOAT_TEXT + ",,".len() + ",unstable\n".len()) as f64;
        "eh,st,w_tilde,verdict\n".len() as f64
            + n * text_len(self.n, |i| self.eh_at(i))
            + n * text_len(self.n, |j| self.st_at(j))
            + n * n * per_point
    }
}

/// Parses `A:B` into two finite numbers with A < B, naming `flag` on error.
///
/// # Errors
/// A one-line [`UserError`].
pub fn parse_range(flag: &str, text: &str) -> Result<(f64, f64), UserError> {
    let bad = || UserError::new(format!("{flag} = '{text}' is not a range: expected A:B with finite numbers A < B"));
    let (a, b) = text.split_once(':').ok_or_else(bad)?;
    let a: f64 = a.trim().parse().map_err(|_| bad())?;
    let b: f64 = b.trim().parse().map_err(|_| bad())?;
    if a.is_finite() && b.is_finite() && a < b { Ok((a, b)) } else { Err(bad()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_text_is_ryu_byte_for_byte() {
        // Random bit patterns (every exponent, subnormals), decimal grids,
        // and the values where the spellings part: positive exponents.
        let mut values: Vec<f64> = crate::output::test_floats(0x9E37_79B9_7F4A_7C15, 1_000_000)
            .into_iter()
            .filter(|v| v.is_finite())
            .collect();
        values.extend([
            0.0,
            -0.0,
            1.0,
            1e15,
            1e16,
            -1e16,
            1e21,
            1e-5,
            1e-7,
            5e-324,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
        ]);
        // Every text length from 3 ("1.0") to 24, signed, with and without
        // exponents: each class of `copy_short`'s overlapping moves.
        let digits = "12345678901234567";
        for k in 0..=digits.len() {
            for scale in ["", "e-20", "e20", "e-300", "e300", "e5", "e-5"] {
                let v: f64 = format!("1.{}{scale}", &digits[..k]).parse().unwrap();
                values.extend([v, -v, v / 7.0]);
            }
        }
        let (mut ours, mut theirs) = (FloatText::new(), ryu::Buffer::new());
        let mut buf = RowBuf::default();
        let mut lengths = std::collections::BTreeSet::new();
        for v in values {
            buf.clear();
            ours.push(&mut buf, v);
            assert_eq!(buf.as_bytes(), theirs.format_finite(v).as_bytes(), "{v:e}");
            lengths.insert(buf.as_bytes().len());
        }
        assert!((3..=24).all(|n| lengths.contains(&n)), "lengths covered: {lengths:?}");
        // Texts laid out one after another, as a map row does.
        let mut row = RowBuf::default();
        for v in [1.5, -2.25e-300, 1e16, 0.1] {
            ours.push(&mut row, v);
            row.push_bytes(b",");
        }
        assert_eq!(row.as_bytes(), b"1.5,-2.25e-300,1e16,0.1,");
    }

    #[test]
    fn the_size_bound_bounds_the_bytes_written_and_is_tight() {
        for (eh, st, omega) in [((-2.0, 1.0), (0.1, 10.0), 10.0), ((-0.123_456_789, 0.987_654_321), (1e-6, 1e6), 0.3)] {
            for n in [2, 7, 300] {
                let map = StabilityMap {
                    model: Model::HigherOrder,
                    frequency: Frequency::Omega(omega),
                    h_prime: 2.5,
                    gamma: 1.4,
                    eh,
                    st,
                    n,
                };
                let mut bytes = Vec::new();
                map.write_csv(&mut bytes, false).unwrap();
                let (real, bound) = (bytes.len() as f64, map.size_bound());
                assert!(bound >= real, "n = {n}: bound {bound} < {real}");
                assert!(bound <= 1.35 * real, "n = {n}: bound {bound} is loose against {real}");
            }
        }
    }

    #[test]
    fn map_rows_are_the_cells_formatted_one_by_one() {
        // The rows format W̃ in batches of BATCH: every size around a batch,
        // checked cell by cell against a plain row formatter with Ryū.
        for n in [2, 7, 8, 9, 17, 64] {
            let map = StabilityMap {
                model: Model::HigherOrder,
                frequency: Frequency::Omega(0.3),
                h_prime: 2.5,
                gamma: 1.4,
                eh: (-0.123_456_789, 0.987_654_321),
                st: (1e-6, 1e6),
                n,
            };
            let mut bytes = Vec::new();
            map.write_csv(&mut bytes, false).unwrap();
            let st: Vec<f64> = (0..n).map(|j| map.st_at(j)).collect();
            let columns = map.columns_for(&st);
            let mut want = String::from("eh,st,w_tilde,verdict\n");
            let mut ryu = ryu::Buffer::new();
            for i in 0..n {
                let eh = map.eh_at(i);
                let mut w = vec![0.0; n];
                fill_w_tilde(&columns, eh, &mut w);
                for (s, v) in st.iter().zip(&w) {
                    let verdict = if *v > 0.0 {
                        "unstable"
                    } else if *v < 0.0 {
                        "stable"
                    } else {
                        "neutral"
                    };
                    let (a, b, c) = (ryu.format(eh).to_owned(), ryu.format(*s).to_owned(), ryu.format(*v).to_owned());
                    want.push_str(&format!("{a},{b},{c},{verdict}\n"));
                }
            }
            assert_eq!(String::from_utf8(bytes).unwrap(), want, "n = {n}");
        }
    }

    #[test]
    fn the_dimensional_size_bound_bounds_the_bytes_written() {
        let case = crate::case::Case::load(None).unwrap();
        for rows in [RowAxis::TorsionCentre(-1.0, 1.0), RowAxis::Swirl(-33.3, 77.7)] {
            for axis in [DimAxis::Frequency(100.0, 12_345.678), DimAxis::NodalDiameter(-3, 20)] {
                let map = DimMap {
                    seal: case.seal().clone(),
                    base: case.modes()[0].mode().clone(),
                    modes: case.solver_modes(),
                    barotropy: case.barotropy(),
                    options: case.options(),
                    rows,
                    axis,
                    n: 9,
                    drawing: None,
                    centre_radius: None,
                };
                let mut bytes = Vec::new();
                map.write_csv(&mut bytes, false).unwrap();
                assert!(map.size_bound() >= bytes.len() as f64, "{rows:?} {axis:?}");
            }
        }
    }
}
