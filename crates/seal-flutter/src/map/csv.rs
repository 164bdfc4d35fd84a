//! The map's CSV text: fixed-width cells, floats spelled as Ryū spells
//! them (zmij), row buffers, and rows streamed in parallel blocks written
//! in order, with a progress bar on a terminal.

use super::{BLOCK_POINTS, INTERRUPTED, PROGRESS_MIN_POINTS, WRITE_BUFFER};
use rayon::prelude::*;
use std::io::Write;

/// A short ASCII text (at most [`Cell::WIDTH`] bytes) zero-padded to its
/// full width, so that it is copied with one fixed-size move.
#[derive(Clone, Copy)]
pub(super) struct Cell {
    bytes: [u8; Cell::WIDTH],
    len: usize,
}

impl Cell {
    /// The width every cell is copied with.
    pub(super) const WIDTH: usize = 32;

    /// `text` (at most `WIDTH` bytes; longer is cut, which the callers'
    /// texts never are).
    pub(super) fn of(text: &[u8]) -> Self {
        let len = text.len().min(Self::WIDTH);
        let mut bytes = [0; Self::WIDTH];
        bytes[..len].copy_from_slice(&text[..len]);
        Self { bytes, len }
    }

    /// `v`'s text ([`fmt_f64`], at most [`MAX_FLOAT_TEXT`] bytes) and a comma.
    pub(super) fn of_float(v: f64) -> Self {
        let mut t = fmt_f64(v).into_bytes();
        t.push(b',');
        Self::of(&t)
    }

    /// Writes the cell at `at` in `buf` (which has `WIDTH` bytes of room
    /// there); returns where its text ends.
    #[inline(always)]
    pub(super) fn put(&self, buf: &mut [u8], at: usize) -> usize {
        buf[at..at + Self::WIDTH].copy_from_slice(&self.bytes);
        at + self.len
    }
}

/// Numbers formatted ahead of their copy in the map's rows.
pub(super) const BATCH: usize = 8;

/// Writes Żmij's text `s` at `at` in `buf` as Ryū spells it (a positive
/// exponent without its '+'); returns where it ends.
#[inline(always)]
pub(super) fn put_ryu_spelling(buf: &mut [u8], at: usize, s: &[u8]) -> usize {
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
pub(super) fn copy_short(buf: &mut [u8], at: usize, s: &[u8]) -> usize {
    let n = s.len();
    let d = &mut buf[at..at + n];
    // Both words are read before either is written, as whole integers:
    // left as two slice copies, the compiler may merge them back into one
    // variable-length copy (a memcpy call per cell).
    match n {
        16..=32 => {
            let (a, b) = (word::<16>(&s[..16]), word::<16>(&s[n - 16..]));
            d[..16].copy_from_slice(&a);
            d[n - 16..].copy_from_slice(&b);
        }
        8..=15 => {
            let (a, b) = (u64::from_ne_bytes(word(&s[..8])), u64::from_ne_bytes(word(&s[n - 8..])));
            d[..8].copy_from_slice(&a.to_ne_bytes());
            d[n - 8..].copy_from_slice(&b.to_ne_bytes());
        }
        4..=7 => {
            let (a, b) = (u32::from_ne_bytes(word(&s[..4])), u32::from_ne_bytes(word(&s[n - 4..])));
            d[..4].copy_from_slice(&a.to_ne_bytes());
            d[n - 4..].copy_from_slice(&b.to_ne_bytes());
        }
        _ => {
            for (t, &c) in d.iter_mut().zip(s) {
                *t = c;
            }
        }
    }
    at + n
}

/// The first `N` bytes of `s` (which has at least `N`).
#[inline(always)]
fn word<const N: usize>(s: &[u8]) -> [u8; N] {
    let mut w = [0; N];
    w.copy_from_slice(&s[..N]);
    w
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

/// A progress bar on stderr (indicatif) with the `cli` feature; nothing
/// without it, so library users do not pay for indicatif.
pub(super) struct Progress {
    #[cfg(feature = "cli")]
    bar: indicatif::ProgressBar,
}

impl Progress {
    pub(super) fn new(len: u64) -> Self {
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

    pub(super) fn inc(&self, n: u64) {
        #[cfg(feature = "cli")]
        self.bar.inc(n);
        #[cfg(not(feature = "cli"))]
        let _ = n;
    }

    pub(super) fn finish_and_clear(self) {
        #[cfg(feature = "cli")]
        self.bar.finish_and_clear();
    }
}

/// The longest shortest-round-trip text of an f64 ([`FloatText`]), e.g.
/// `-2.2250738585072014e-308`.
pub const MAX_FLOAT_TEXT: usize = 24;

/// The bytes of `n` floats' texts, each as [`fmt_f64`] writes it.
pub(super) fn text_len(n: usize, at: impl Fn(usize) -> f64) -> f64 {
    (0..n).map(|i| fmt_f64(at(i)).len() as f64).sum()
}

impl FloatText {
    /// Writes the text of `v` (finite) at `at` in `buf` (which has
    /// [`MAX_FLOAT_TEXT`] bytes of room there); returns where it ends.
    #[inline]
    pub(super) fn put(&mut self, buf: &mut [u8], at: usize, v: f64) -> usize {
        debug_assert!(v.is_finite());
        put_ryu_spelling(buf, at, self.0.format_finite(v).as_bytes())
    }
}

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
