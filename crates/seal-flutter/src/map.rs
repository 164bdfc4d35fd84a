//! `seal-flutter map`: stability maps streamed to CSV.
//!
//! Rows are formatted in parallel (rayon) in blocks of about
//! [`BLOCK_POINTS`] points and written in order through a buffered writer,
//! so memory stays flat however large the grid.

use crate::case::Case;
use crate::error::UserError;
use rayon::prelude::*;
use seal_analytic::Model;
use seal_analytic::kernel::{Column, ModelCoefficients, fill_w_tilde};
use seal_flow::param::show;
use seal_linear::{Barotropy, Labyrinth, Mode, MultiWorkspace, Options};
use std::io::Write;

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

/// The largest |value| of an --eh-range end: beyond it W̃ leaves double
/// precision's comfortable range and ẽh′ means a torsion centre that zeroes
/// the gap forcing.
pub const EH_RANGE_MAX: f64 = 1e12;

/// The largest |r/L| of an --r-range end.
pub const R_RANGE_MAX: f64 = 1e6;

/// The St range of the non-dimensional map: 1e-6 ≤ C < D ≤ 1e6.
pub const ST_RANGE: (f64, f64) = (1e-6, 1e6);

/// Ω fixed, or Ω = k·St (Eq. 37).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frequency {
    /// Ω fixed over the map.
    Omega(f64),
    /// k = Ω/St fixed over the map.
    K(f64),
}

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

/// A short ASCII text (at most [`Cell::WIDTH`] bytes) zero-padded to its
/// full width, so that it is copied with one fixed-size move.
#[derive(Clone, Copy)]
struct Cell {
    bytes: [u8; Cell::WIDTH],
    len: usize,
}

impl Cell {
    /// The width every cell is copied with.
    const WIDTH: usize = 32;

    /// `text` (at most `WIDTH` bytes; longer is cut, which the callers'
    /// texts never are).
    fn of(text: &[u8]) -> Self {
        let len = text.len().min(Self::WIDTH);
        let mut bytes = [0; Self::WIDTH];
        bytes[..len].copy_from_slice(&text[..len]);
        Self { bytes, len }
    }

    /// `v`'s text ([`fmt_f64`], at most [`MAX_FLOAT_TEXT`] bytes) and a comma.
    fn of_float(v: f64) -> Self {
        let mut t = fmt_f64(v).into_bytes();
        t.push(b',');
        Self::of(&t)
    }

    /// Writes the cell at `at` in `buf` (which has `WIDTH` bytes of room
    /// there); returns where its text ends.
    #[inline(always)]
    fn put(&self, buf: &mut [u8], at: usize) -> usize {
        buf[at..at + Self::WIDTH].copy_from_slice(&self.bytes);
        at + self.len
    }
}

impl FloatText {
    /// Writes the text of `v` (finite) at `at` in `buf` (which has
    /// [`MAX_FLOAT_TEXT`] bytes of room there); returns where it ends.
    #[inline]
    fn put(&mut self, buf: &mut [u8], at: usize, v: f64) -> usize {
        debug_assert!(v.is_finite());
        put_ryu_spelling(buf, at, self.0.format_finite(v).as_bytes())
    }
}

/// Numbers formatted ahead of their copy in the map's rows.
const BATCH: usize = 8;

/// Writes Żmij's text `s` at `at` in `buf` as Ryū spells it (a positive
/// exponent without its '+'); returns where it ends.
#[inline(always)]
fn put_ryu_spelling(buf: &mut [u8], at: usize, s: &[u8]) -> usize {
    // A '+' in the text is an exponent's, followed by its one to three
    // digits ("e+308"): three compares, not a scan.
    let n = s.len();
    let plus = (2..=4).find(|&k| n >= k && s[n - k] == b'+').map(|k| n - k);
    match plus {
        Some(i) => {
            let end = copy_short(buf, at, &s[..i]);
            copy_short(buf, end, &s[i + 1..])
        }
        None => copy_short(buf, at, s),
    }
}

/// Copies `s` (at most 32 bytes) to `buf` at `at`; returns where it ends.
/// Two fixed-size moves that overlap where `s` is shorter than both (a
/// variable-length copy is a memmove call, the larger part of a short
/// text's cost).
#[inline(always)]
fn copy_short(buf: &mut [u8], at: usize, s: &[u8]) -> usize {
    let n = s.len();
    let d = &mut buf[at..at + n];
    match n {
        16..=32 => {
            d[..16].copy_from_slice(&s[..16]);
            d[n - 16..].copy_from_slice(&s[n - 16..]);
        }
        8..=15 => {
            d[..8].copy_from_slice(&s[..8]);
            d[n - 8..].copy_from_slice(&s[n - 8..]);
        }
        4..=7 => {
            d[..4].copy_from_slice(&s[..4]);
            d[n - 4..].copy_from_slice(&s[n - 4..]);
        }
        _ => d.copy_from_slice(s),
    }
    at + n
}

/// The text of a run of rows in [`stream_rows`] (each `row` call appends
/// one): its storage only grows (zeroed once, when it does) and is reused
/// from block to block, so laying a row out in room set aside for it costs
/// no clearing.
#[derive(Debug, Default)]
pub struct RowBuf {
    bytes: Vec<u8>,
    len: usize,
}

impl RowBuf {
    /// The text so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    /// Empties the text (its storage is kept).
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// `n` bytes of room after the text, to write into and then
    /// [`RowBuf::advance`] over.
    #[inline]
    pub fn room(&mut self, n: usize) -> &mut [u8] {
        if self.bytes.len() < self.len + n {
            self.bytes.resize(self.len + n, 0);
        }
        &mut self.bytes[self.len..self.len + n]
    }

    /// Keeps the first `n` bytes of the room as text.
    #[inline]
    pub fn advance(&mut self, n: usize) {
        self.len = (self.len + n).min(self.bytes.len());
    }

    /// Appends `s`.
    #[inline]
    pub fn push_bytes(&mut self, s: &[u8]) {
        self.room(s.len()).copy_from_slice(s);
        self.advance(s.len());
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

/// Shortest round-trip text of a finite float, never NaN ([`FloatText`]).
pub fn fmt_f64(v: f64) -> String {
    let mut s = [0; MAX_FLOAT_TEXT];
    let end = FloatText::new().put(&mut s, 0, v);
    // ASCII digits, '.', '-' and 'e' only.
    String::from_utf8_lossy(&s[..end]).into_owned()
}

/// The shortest round-trip text of finite floats: Żmij (`zmij`, a quarter
/// faster than Ryū per number), spelled as Ryū spells it: a positive
/// exponent without its sign ("1e16", not "1e+16"), the maps' spelling
/// since they were first written. Equal to `ryu::Buffer::format_finite`
/// byte for byte (tested on 10⁶ random bit patterns).
pub struct FloatText(zmij::Buffer);

impl FloatText {
    /// A formatter (its buffer reused from number to number).
    pub fn new() -> Self {
        Self(zmij::Buffer::new())
    }

    /// Appends the text of `v` (finite) to `buf`.
    #[inline]
    pub fn push(&mut self, buf: &mut RowBuf, v: f64) {
        let end = self.put(buf.room(MAX_FLOAT_TEXT), 0, v);
        buf.advance(end);
    }
}

impl Default for FloatText {
    fn default() -> Self {
        Self::new()
    }
}

/// Writes `header`, then `n_rows` rows of `points_per_row` points each,
/// formatted by `row(i, buf)` in parallel blocks and written in order.
/// A row that cannot be computed stops the stream before its block is
/// written: `row` returns the reason, which comes back as an
/// [`std::io::ErrorKind::InvalidData`] error carrying it.
///
/// Pipelined: while this thread writes block k, the rayon pool formats
/// block k + 1, so the workers do not wait for the write and the write
/// does not wait for them. A block's rows are formatted in a few runs of
/// consecutive rows (two per worker), each appended to one [`RowBuf`], and
/// a run longer than the write buffer is written from its own storage
/// without a copy; the two blocks' buffers are reused from block to block.
/// The bytes are the same as formatting and writing one row after the
/// other.
///
/// # Errors
/// The writer's I/O error, or the first row's reason.
pub fn stream_rows<W, F>(
    out: W,
    header: &str,
    n_rows: usize,
    points_per_row: usize,
    progress: bool,
    row: F,
) -> std::io::Result<()>
where
    W: Write,
    F: Fn(usize, &mut RowBuf) -> Result<(), String> + Sync,
{
    let mut out = std::io::BufWriter::with_capacity(WRITE_BUFFER, out);
    out.write_all(header.as_bytes())?;
    let total = n_rows.saturating_mul(points_per_row);
    let bar = (progress && total > PROGRESS_MIN_POINTS).then(|| Progress::new(n_rows as u64));
    let block = (BLOCK_POINTS / points_per_row.max(1)).max(1);
    let invalid = |why: String| std::io::Error::new(std::io::ErrorKind::InvalidData, why);
    // A block's rows in `chunks` contiguous runs, one buffer each: rows
    // start..end in runs of `per` rows, the last shorter.
    let chunks = 2 * rayon::current_num_threads().max(1);
    let runs = |start: usize, end: usize| {
        let per = (end - start).div_ceil(chunks).max(1);
        (per, (end - start).div_ceil(per))
    };
    // Formats rows start..end into the first runs of `bufs` (grown, reused).
    let format = |bufs: &mut Vec<RowBuf>, start: usize, end: usize| -> Result<(), String> {
        let (per, k) = runs(start, end);
        if bufs.len() < k {
            bufs.resize_with(k, RowBuf::default);
        }
        bufs[..k].par_iter_mut().enumerate().try_for_each(|(c, buf)| {
            buf.clear();
            (start + c * per..(start + (c + 1) * per).min(end)).try_for_each(|i| row(i, buf))
        })
    };
    let (mut cur, mut next) = (Vec::new(), Vec::new());
    let mut start = 0;
    let mut end = block.min(n_rows);
    if start < end {
        format(&mut cur, start, end).map_err(invalid)?;
    }
    while start < n_rows {
        if INTERRUPTED.load(std::sync::atomic::Ordering::Relaxed) {
            return Err(std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted"));
        }
        let next_end = (end + block).min(n_rows);
        let mut formatted = Ok(());
        let mut written = Ok(());
        // Block k written here while block k + 1 is formatted by the pool.
        rayon::in_place_scope(|s| {
            if end < next_end {
                let (next, formatted) = (&mut next, &mut formatted);
                let format = &format;
                s.spawn(move |_| *formatted = format(next, end, next_end));
            }
            written = cur[..runs(start, end).1].iter().try_for_each(|t| out.write_all(t.as_bytes()));
        });
        written?;
        formatted.map_err(invalid)?;
        if let Some(b) = &bar {
            b.inc((end - start) as u64);
        }
        std::mem::swap(&mut cur, &mut next);
        (start, end) = (end, next_end);
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    out.flush()
}

/// Set (by the command line's Ctrl-C handler) to stop a streamed map at the
/// next block: [`stream_rows`] then returns an `Interrupted` I/O error, so the
/// caller can remove its partial output.
pub static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// A progress bar on stderr (indicatif) with the `cli` feature; nothing
/// without it, so library users do not pay for indicatif.
struct Progress {
    #[cfg(feature = "cli")]
    bar: indicatif::ProgressBar,
}

impl Progress {
    fn new(len: u64) -> Self {
        #[cfg(feature = "cli")]
        {
            let bar = indicatif::ProgressBar::new(len);
            if let Ok(style) =
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} rows {elapsed_precise} eta {eta}")
            {
                bar.set_style(style);
            }
            Self { bar }
        }
        #[cfg(not(feature = "cli"))]
        {
            let _ = len;
            Self {}
        }
    }

    fn inc(&self, n: u64) {
        #[cfg(feature = "cli")]
        self.bar.inc(n);
        #[cfg(not(feature = "cli"))]
        let _ = n;
    }

    fn finish_and_clear(self) {
        #[cfg(feature = "cli")]
        self.bar.finish_and_clear();
    }
}

/// The second axis of a dimensional map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DimAxis {
    /// Frequency, Hz, log-spaced over the range with `n` points.
    Frequency(f64, f64),
    /// Nodal diameters from the first to the last, every integer (signed;
    /// empty when the last is below the first).
    NodalDiameter(i32, i32),
}

/// The first (row) axis of a dimensional map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowAxis {
    /// The torsion centre r/L, linearly spaced: every point is a rigid
    /// rotation about r.
    TorsionCentre(f64, f64),
    /// A uniform cavity swirl U (m/s, relative to the vibrating part),
    /// linearly spaced (docs/theory.md §9): the case's own mode shape.
    Swirl(f64, f64),
}

/// A dimensional map over a case: torsion centre r/L or swirl × frequency
/// or × ND.
#[derive(Debug, Clone)]
pub struct DimMap {
    /// The seal (two or N fins).
    pub seal: Labyrinth,
    /// The case's first mode (frequency, ND, shape, amplitude, inertia).
    pub base: Mode,
    /// Every mode of the case: on an ND axis each ND takes its own entry
    /// (frequency and shape, docs/theory.md §10) when the case has one, and
    /// `base` at that ND otherwise.
    pub modes: Vec<Mode>,
    /// Barotropy and options.
    pub barotropy: Barotropy,
    /// Options.
    pub options: Options,
    /// The row axis, linearly spaced with `n` points.
    pub rows: RowAxis,
    /// The second axis.
    pub axis: DimAxis,
    /// Points on the row axis (and on a frequency axis).
    pub n: usize,
    /// The fins from the drawing, when the case gives clearances: a
    /// torsion-centre row's rotation then moves the clearances and the
    /// effective gaps follow (docs/theory.md §13).
    pub drawing: Option<Vec<seal_flow::discharge::FinDischarge>>,
    /// A stepped seal's rotations: the radius r_c of their centre (m); a
    /// torsion-centre row then rotates about (r/L · L, r_c) by the chord
    /// rule (docs/theory.md §14).
    pub centre_radius: Option<f64>,
}

impl DimMap {
    /// The map of `case` over `rows` × `axis` with `n` points per axis, the
    /// case's checks applied to the axes (docs/theory.md §9, §12): a
    /// torsion-centre row needs rigid rotations (a case of general shapes
    /// is mapped over swirl instead), |U| stays below the low-Mach limit
    /// [`crate::swirl::SWIRL_MAX_MACH`] a_c, and frequencies keep every
    /// cavity's Ω within [`crate::validity::OMEGA_MAX`]. A frequency axis
    /// maps one ND: `nd` (the case's own mode of that ND, or its first mode
    /// moved to it), or the case's only one.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the flag (`--r-range`,
    /// `--swirl-range`, `--frequency-range`, `--nd`) and its valid range.
    pub fn of_case(case: &Case, rows: RowAxis, axis: DimAxis, nd: Option<i32>, n: usize) -> Result<Self, UserError> {
        match rows {
            RowAxis::TorsionCentre(..) => {
                // From the drawing every mode reads as a general shape, but a
                // rotation about each row's centre is rebuilt from the fins.
                if !case.rotations && case.rotation_radius().is_none() {
                    return Err(UserError::new(format!(
                        "--r-range maps rigid rotations about a torsion centre, but {} has general mode shapes: map them over --swirl-range A:B (m/s) instead",
                        case.source
                    )));
                }
            }
            RowAxis::Swirl(x, y) => {
                let limit = crate::swirl::SWIRL_MAX_MACH * case.seal.a_c();
                if x.abs().max(y.abs()) >= limit {
                    return Err(UserError::new(format!(
                        "--swirl-range = {}:{} is out of range: |U| must stay below {} a_c = {} m/s",
                        show(x),
                        show(y),
                        crate::swirl::SWIRL_MAX_MACH,
                        crate::validity::five_digits(limit)
                    )));
                }
            }
        }
        if let DimAxis::Frequency(c, d) = axis {
            let limit = crate::validity::frequency_limit(&case.seal);
            if c <= 0.0 || d > limit || limit.is_nan() {
                return Err(UserError::new(format!(
                    "--frequency-range = {}:{} is out of range: frequencies must be > 0 Hz and at most {} Hz for {} (Omega <= {}, as for run)",
                    show(c),
                    show(d),
                    crate::validity::five_digits(limit),
                    case.source,
                    show(crate::validity::OMEGA_MAX)
                )));
            }
        }
        let base = match (axis, nd) {
            (DimAxis::Frequency(..), Some(nd)) => case
                .modes
                .iter()
                .find(|m| m.nodal_diameter() == nd)
                .cloned()
                .or_else(|| case.modes.first().map(|m| m.with_nodal_diameter(nd))),
            (DimAxis::Frequency(..), None) => {
                let mut nds: Vec<i32> = case.modes.iter().map(|m| m.nodal_diameter()).collect();
                nds.sort_unstable();
                nds.dedup();
                if nds.len() > 1 {
                    return Err(UserError::new(format!(
                        "--frequency-range maps one nodal diameter: give --nd N ({} has NDs {})",
                        case.source,
                        nds.iter().map(i32::to_string).collect::<Vec<_>>().join(", ")
                    )));
                }
                case.modes.first().cloned()
            }
            _ => case.modes.first().cloned(),
        }
        .ok_or_else(|| UserError::new("the case has no mode"))?;
        // Over honeycomb cells a wave at ND != 0 needs the land's speed
        // (docs/theory.md §15), which a case may leave unknown.
        let travelling = match axis {
            DimAxis::NodalDiameter(x, y) => x != 0 || y != 0,
            DimAxis::Frequency(..) => base.nodal_diameter() != 0,
        };
        if travelling && case.seal.geometry().honeycomb().is_some_and(|h| h.land_speed().is_none()) {
            return Err(UserError::new(format!(
                "{}: [honeycomb] land_speed is not known (a given [swirl], or interlocking fins) and the map reaches ND != 0, where the cells see their land's frequency: give land_speed (m/s relative to the vibrating part), or map ND 0 only",
                case.source
            )));
        }
        Ok(DimMap {
            seal: case.seal.clone(),
            base,
            modes: case.modes.clone(),
            barotropy: case.barotropy,
            options: case.options,
            rows,
            axis,
            n,
            centre_radius: case.rotation_radius(),
            drawing: case.drawing.as_ref().map(|d| d.fins.clone()),
        })
    }

    /// The number of rows the map writes.
    pub fn row_count(&self) -> f64 {
        let cols = match self.axis {
            DimAxis::Frequency(..) => self.n as f64,
            DimAxis::NodalDiameter(x, y) => f64::from(y) - f64::from(x) + 1.0,
        };
        self.n as f64 * cols
    }
}

/// The longest shortest-round-trip text of an f64 ([`FloatText`]), e.g.
/// `-2.2250738585072014e-308`.
pub const MAX_FLOAT_TEXT: usize = 24;

/// The bytes of `n` floats' texts, each as [`fmt_f64`] writes it.
fn text_len(n: usize, at: impl Fn(usize) -> f64) -> f64 {
    (0..n).map(|i| fmt_f64(at(i)).len() as f64).sum()
}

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

impl DimMap {
    /// An upper bound on the CSV's size in bytes: the row axis's texts
    /// exactly, every other number at the longest float text (an ND at its
    /// longest, `-100000`) and the longest flags.
    pub fn size_bound(&self) -> f64 {
        let (lo, hi) = match self.rows {
            RowAxis::TorsionCentre(a, b) | RowAxis::Swirl(a, b) => (a, b),
        };
        let m = self.axis_len() as f64;
        let per_point = (3 * MAX_FLOAT_TEXT + "-100000".len() + ",,,,,false,unstable\n".len()) as f64;
        "swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n".len() as f64
            + m * text_len(self.n, |i| linspace(lo, hi, self.n, i))
            + self.n as f64 * m * per_point
    }

    fn axis_len(&self) -> usize {
        match self.axis {
            DimAxis::Frequency(..) => self.n,
            DimAxis::NodalDiameter(a, b) => usize::try_from(i64::from(b) - i64::from(a) + 1).unwrap_or(0),
        }
    }

    /// Streams the map as CSV, row-axis-major:
    /// `r_over_l,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict`
    /// over the torsion centre,
    /// `swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict`
    /// over the swirl (`w_tilde` is empty where it is not defined: N ≥ 3
    /// fins or a general shape). A point whose solve fails stops the map
    /// with an error naming the point: no row has empty result cells.
    ///
    /// # Errors
    /// The writer's I/O error, or [`std::io::ErrorKind::InvalidData`]
    /// naming the first point that cannot be solved.
    pub fn write_csv<W: Write>(&self, out: W, progress: bool) -> std::io::Result<()> {
        let m = self.axis_len();
        let pitch = self.seal.pitch();
        // Fin positions once, for rebuilding a drawn rotation per cell.
        let positions = self.seal.fin_positions();
        // A stepped seal's centre radius and geometry, for its rotations.
        let stepped = self.centre_radius.map(|rc| (rc, self.seal.geometry()));
        let (header, (lo, hi)) = match self.rows {
            RowAxis::TorsionCentre(a, b) => {
                ("r_over_l,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n", (a, b))
            }
            RowAxis::Swirl(a, b) => ("swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n", (a, b)),
        };
        stream_rows(out, header, self.n, m, progress, |i, buf| {
            let x = linspace(lo, hi, self.n, i);
            let x_text = fmt_f64(x);
            let mut r = FloatText::new();
            let mut ws = MultiWorkspace::new();
            // The seal with this row's swirl, or the case's own.
            let seal = match self.rows {
                RowAxis::TorsionCentre(..) => Ok(self.seal.clone()),
                RowAxis::Swirl(..) => self.seal.clone().with_uniform_swirl(x),
            };
            for j in 0..m {
                let (own, f, nd) = match self.axis {
                    DimAxis::Frequency(a, b) => (&self.base, logspace(a, b, m, j), self.base.nodal_diameter()),
                    DimAxis::NodalDiameter(a, _) => {
                        let nd = i32::try_from(i64::from(a) + j as i64).unwrap_or(i32::MAX);
                        let own = self.modes.iter().find(|m| m.nodal_diameter() == nd).unwrap_or(&self.base);
                        (own, own.frequency(), nd)
                    }
                };
                let mode = own
                    .with_frequency(f)
                    .and_then(|m| match (self.rows, &self.drawing, stepped) {
                        // A stepped seal's rotation about (r/L · L, r_c) by the chord rule.
                        (RowAxis::TorsionCentre(..), _, Some((rc, geo))) => {
                            let shape = geo.rigid_shape(&seal_linear::Motion::rotation_about(x * pitch, rc))?;
                            let m = Mode::general(
                                m.frequency(),
                                m.nodal_diameter(),
                                shape,
                                m.amplitude(),
                                m.modal_inertia(),
                            )?;
                            match &self.drawing {
                                None => Ok(m),
                                Some(fins) => crate::case::drawn_mode(&m, fins, &positions, pitch),
                            }
                        }
                        (RowAxis::TorsionCentre(..), None, None) => m.with_torsion_centre(x * pitch),
                        (RowAxis::TorsionCentre(..), Some(fins), None) => {
                            crate::case::drawn_mode(&m.with_torsion_centre(x * pitch)?, fins, &positions, pitch)
                        }
                        (RowAxis::Swirl(..), _, _) => Ok(m),
                    })
                    .map(|m| m.with_nodal_diameter(nd));
                buf.push_bytes(x_text.as_bytes());
                buf.push_bytes(b",");
                r.push(buf, f);
                buf.push_bytes(b",");
                buf.push_bytes(nd.to_string().as_bytes());
                let result = mode.and_then(|mode| {
                    seal.as_ref()
                        .map_err(Clone::clone)?
                        .evaluate_in(&mut ws, &mode, self.barotropy, self.options)
                        .map(|x| (x.work_per_cycle, x.w_tilde, x.stable, x.verdict))
                });
                match result {
                    Ok((work, w_tilde, stable, verdict)) => {
                        buf.push_bytes(b",");
                        r.push(buf, work);
                        buf.push_bytes(b",");
                        if let Some(w) = w_tilde {
                            r.push(buf, w);
                        }
                        buf.push_bytes(if stable { b",true," } else { b",false," });
                        buf.push_bytes(verdict.name().as_bytes());
                        buf.push_bytes(b"\n");
                    }
                    Err(e) => {
                        let what = match self.rows {
                            RowAxis::TorsionCentre(..) => format!("r/L = {}", seal_flow::param::show(x)),
                            RowAxis::Swirl(..) => format!("swirl {} m/s", seal_flow::param::show(x)),
                        };
                        return Err(format!(
                            "the point {what}, {} Hz, ND {nd} cannot be solved: {}",
                            seal_flow::param::show(f),
                            crate::error::flag_err(e)
                        ));
                    }
                }
            }
            Ok(())
        })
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
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut values: Vec<f64> = (0..1_000_000)
            .map(|i| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                match i % 3 {
                    0 => f64::from_bits(x),
                    1 => (x as f64 / u64::MAX as f64 - 0.5) * 10f64.powi((x >> 58) as i32 - 30),
                    _ => ((x % 2_000_001) as f64 - 1e6) * 1e-3,
                }
            })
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
                    seal: case.seal.clone(),
                    base: case.modes[0].clone(),
                    modes: case.modes.clone(),
                    barotropy: case.barotropy,
                    options: case.options,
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
