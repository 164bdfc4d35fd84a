//! What every output shares (the command line's, the report's, Python's):
//! printing, and output files checked before any work and written so that
//! nothing at the path is ever destroyed.
//!
//! An output path is resolved before any work ([`check_outputs`]):
//! - `-` (where the flag allows it) is standard output;
//! - a symbolic link is followed to its target (a chain of them too), and
//!   the target is what gets replaced: the link stays a link;
//! - a regular file, or a name that does not exist yet, is written to a
//!   temporary file beside it (created exclusively, with the old file's
//!   permissions) and renamed over it, so a failure or Ctrl-C leaves the
//!   old file as it was and never a partial one;
//! - a device, FIFO or socket (`/dev/null`, a named pipe) is written into
//!   directly: there is no file to replace, and renaming over it would
//!   destroy it;
//! - a folder is refused, and so are two outputs that are one file
//!   (through a link, a hard link or `..`) or an output that is an input.

use crate::error::UserError;
use std::io::Write;
use std::path::{Path, PathBuf};

mod text;
#[cfg(feature = "report")]
pub use text::sha256_hex;
pub use text::{count, digits, half_spacing, sig, to_spacing, unsigned_zero, wrap};
pub(crate) use text::{five_digits, push_exponent_form};

/// The width of `run`'s text (and the sweep's): a prose line longer than
/// this is wrapped, a table is laid out within it.
pub const TEXT_COLUMNS: usize = 100;

/// Prints `text` to `out` (a command's standard output).
///
/// # Errors
/// The write's I/O error as one line.
pub fn emit(out: &mut dyn Write, text: &str) -> Result<(), UserError> {
    emit_bytes(out, text.as_bytes())
}

/// Prints the ASCII or UTF-8 `bytes` to `out`, as [`emit`] does.
///
/// # Errors
/// The write's I/O error as one line.
pub fn emit_bytes(out: &mut dyn Write, bytes: &[u8]) -> Result<(), UserError> {
    out.write_all(bytes).and_then(|()| out.flush()).map_err(|e| {
        closed(&e);
        UserError::new(format!("cannot write output: {e}"))
    })
}

/// Set when standard output's reader went away (`seal-flutter run --json |
/// head`): the command line then exits quietly with 141 (128 + SIGPIPE), as
/// a Unix tool killed by SIGPIPE does, instead of printing "Broken pipe".
pub static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn closed(e: &std::io::Error) {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

/// Where an output goes once its path is resolved.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Dest {
    /// `-`: standard output.
    Stdout,
    /// A regular file, or a new one: the full path of the file to replace
    /// (symbolic links followed).
    Replace(PathBuf),
    /// A device, FIFO or socket: written into directly.
    Special(PathBuf),
}

/// How two destinations are recognised as one file.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Identity {
    Stdout,
    /// An existing file: device and inode (hard links and every path to it).
    #[cfg(unix)]
    Inode(u64, u64),
    /// A file that does not exist yet (or no inodes here): its full path.
    Path(PathBuf),
}

/// The most symbolic links followed for one path (Linux's own limit).
const MAX_LINKS: usize = 40;

/// Follows `path` through symbolic links to what an output would write.
fn resolve(flag: &str, path: &Path, stdout_ok: bool) -> Result<Dest, UserError> {
    let bad = |why: String| UserError::new(format!("{flag} = '{}': {why}", path.display()));
    if path.as_os_str() == "-" {
        return if stdout_ok {
            Ok(Dest::Stdout)
        } else {
            Err(bad("standard output carries the report here: give a file name (./- for a file named '-')".into()))
        };
    }
    if path.as_os_str().is_empty() {
        return Err(bad("is empty: give a file name".into()));
    }
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p).map_err(|e| bad(format!("cannot read the link: {e}")))?;
                p = if target.is_absolute() { target } else { parent_of(&p).join(target) };
            }
            Ok(m) if m.is_dir() => {
                return Err(bad(if p == path {
                    "is a folder, not a file".into()
                } else {
                    format!("links to the folder '{}', not a file", p.display())
                }));
            }
            Ok(m) if m.is_file() => {
                let full = p.canonicalize().map_err(|e| bad(format!("cannot resolve '{}': {e}", p.display())))?;
                return Ok(Dest::Replace(full));
            }
            Ok(_) => return Ok(Dest::Special(p)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let parent = parent_of(&p);
                let dir = parent
                    .canonicalize()
                    .map_err(|e| bad(format!("its folder '{}' is not usable: {e}", parent.display())))?;
                if !dir.is_dir() {
                    return Err(bad(format!("'{}' is not a folder", parent.display())));
                }
                let name = p.file_name().ok_or_else(|| bad("has no file name".into()))?;
                return Ok(Dest::Replace(dir.join(name)));
            }
            Err(e) => return Err(bad(format!("cannot be examined: {e}"))),
        }
    }
    Err(bad(format!("more than {MAX_LINKS} symbolic links in a row")))
}

/// The folder a path's file name sits in (`.` for a bare name).
fn parent_of(p: &Path) -> &Path {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

fn identity(dest: &Dest) -> Identity {
    let path = match dest {
        Dest::Stdout => return Identity::Stdout,
        Dest::Replace(p) | Dest::Special(p) => p,
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let Ok(m) = std::fs::metadata(path) {
            return Identity::Inode(m.dev(), m.ino());
        }
    }
    Identity::Path(path.canonicalize().unwrap_or_else(|_| path.clone()))
}

/// Whether a file can be created beside `target` (where its temporary file
/// will go): a probe file is created and removed at once. `/proc/version`
/// is a regular file in a folder where no file can be made.
fn writable_folder(flag: &str, path: &Path, target: &Path) -> Result<(), UserError> {
    let dir = parent_of(target);
    let probe = dir.join(format!(".seal-flutter-probe-{}", std::process::id()));
    match std::fs::OpenOptions::new().write(true).create_new(true).open(&probe) {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(()),
        Err(e) => Err(UserError::new(format!(
            "{flag} = '{}': no file can be written in its folder '{}' ({e}): give a path in a folder you can write to",
            path.display(),
            dir.display()
        ))),
    }
}

/// Checks every output before any work: `(flag, path)` pairs, where
/// `--out` may be `-` for standard output. Each must resolve to a file
/// (see the module doc), no two may be one file, and none may be one of
/// the `inputs` (`(label, path)`: the case file a command reads).
pub fn check_outputs(outputs: &[(&str, &Path)], inputs: &[(&str, &Path)]) -> Result<(), UserError> {
    let mut seen: Vec<(Identity, &str)> = Vec::new();
    for &(label, path) in inputs {
        if path.as_os_str() != "-"
            && let Ok(meta) = std::fs::metadata(path)
            && meta.is_file()
        {
            seen.push((identity(&Dest::Replace(path.to_path_buf())), label));
        }
    }
    let n_inputs = seen.len();
    for &(flag, path) in outputs {
        let dest = resolve(flag, path, flag == "--out")?;
        if let Dest::Replace(target) = &dest {
            writable_folder(flag, path, target)?;
        }
        let id = identity(&dest);
        if let Some(i) = seen.iter().position(|(p, _)| *p == id) {
            let other = seen[i].1;
            let what = if i < n_inputs {
                format!("is the {other}: writing it would destroy the input; give another file")
            } else if id == Identity::Stdout {
                format!("standard output is already taken by {other}: give a file")
            } else {
                format!("is the same file as {other}: give distinct outputs")
            };
            return Err(UserError::new(format!("{flag} = '{}' {what}", path.display())));
        }
        seen.push((id, flag));
    }
    Ok(())
}

/// Writes `bytes` to `path` as the module doc says (a regular file is
/// replaced atomically, a device or FIFO written into).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), UserError> {
    let mut none = std::io::sink();
    stream_atomic(path, &mut none, |w| w.write_all(bytes))
}

/// Streams an output through `write` to `path` (resolved as the module doc
/// says; `-` is `stdout`). A regular file is written to a temporary file
/// beside it and renamed over it on success; on an error or Ctrl-C the
/// temporary file is removed, so no partial file is ever left.
pub fn stream_atomic(
    path: &Path,
    stdout: &mut dyn Write,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), UserError> {
    let dest = resolve("output", path, true)?;
    let shown = if dest == Dest::Stdout { "standard output".to_owned() } else { format!("'{}'", path.display()) };
    let done = match &dest {
        Dest::Stdout => write(stdout).and_then(|()| stdout.flush()).inspect_err(closed),
        Dest::Special(p) => std::fs::OpenOptions::new().write(true).open(p).and_then(|mut f| write(&mut f)),
        Dest::Replace(target) => replace(target, write),
    };
    done.map_err(|e| {
        let gone = if matches!(dest, Dest::Replace(_)) { "nothing was written to" } else { "incomplete output to" };
        if e.kind() == std::io::ErrorKind::InvalidData {
            // A row that could not be computed (the map's own message).
            UserError::new(format!("{e}; {gone} {shown}"))
        } else if e.kind() == std::io::ErrorKind::Interrupted {
            match dest {
                Dest::Replace(_) => UserError::new(format!("interrupted: nothing was written to {shown}")),
                _ => UserError::new(format!("interrupted: the output to {shown} is incomplete")),
            }
        } else {
            UserError::new(format!("cannot write {shown}: {e}"))
        }
    })
}

/// The temporary files this process is writing (each with the output it
/// will replace), so that a terminating signal can remove them
/// ([`abandon_partials`]); `closed` once it has, so that no new one starts.
struct Partials {
    files: Vec<(PathBuf, PathBuf)>,
    closed: bool,
}

static PARTIALS: std::sync::Mutex<Partials> = std::sync::Mutex::new(Partials { files: Vec::new(), closed: false });

fn partials() -> std::sync::MutexGuard<'static, Partials> {
    PARTIALS.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Removes every temporary file this process is writing and lets no new
/// one start: what a terminating signal does before the process exits, so
/// that no partial file is left (the outputs they would have replaced are
/// untouched). Returns those outputs, for the message.
pub fn abandon_partials() -> Vec<PathBuf> {
    let mut p = partials();
    p.closed = true;
    p.files
        .drain(..)
        .map(|(tmp, target)| {
            let _ = std::fs::remove_file(&tmp);
            target
        })
        .collect()
}

/// The process id of a temporary file `file_name` of output `name`
/// (`.<name>.partial-<pid>-<k>`), if it is one.
fn partial_pid(file_name: &str, name: &str) -> Option<u32> {
    let rest = file_name.strip_prefix('.')?.strip_prefix(name)?.strip_prefix(".partial-")?;
    let (pid, k) = rest.split_once('-')?;
    (k.bytes().all(|b| b.is_ascii_digit()) && !k.is_empty()).then_some(())?;
    pid.parse().ok()
}

/// Whether process `pid` still runs (Unix: `kill(pid, 0)` does not report
/// "no such process"); elsewhere every process is taken to run.
fn runs(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(raw) = i32::try_from(pid) else { return false };
        !matches!(nix::sys::signal::kill(nix::unistd::Pid::from_raw(raw), None), Err(nix::errno::Errno::ESRCH))
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Removes the temporary files that earlier processes, now gone, left
/// beside `target` (a `SIGKILL` or a power cut gives no process the chance
/// to remove its own), and says so on standard error, with their size.
fn remove_stale_partials(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let file = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = partial_pid(&file, name) else { continue };
        if pid == std::process::id() || runs(pid) {
            continue;
        }
        let size = e.metadata().map(|m| m.len()).unwrap_or(0);
        if std::fs::remove_file(e.path()).is_ok() {
            eprintln!(
                "seal-flutter: removed '{}' ({}), a partial output left by process {pid}, which no longer runs",
                e.path().display(),
                bytes_text(size)
            );
        }
    }
}

/// A size in bytes as people read it: "512 B", "3.7 GB".
fn bytes_text(n: u64) -> String {
    match n {
        0..1_000 => format!("{n} B"),
        1_000..1_000_000 => format!("{:.1} kB", n as f64 / 1e3),
        1_000_000..1_000_000_000 => format!("{:.1} MB", n as f64 / 1e6),
        _ => format!("{:.1} GB", n as f64 / 1e9),
    }
}

/// Writes a temporary file beside `target` and renames it over `target`.
/// The temporary file is registered while it exists, so that a terminating
/// signal removes it ([`abandon_partials`]); stale ones of dead processes
/// are removed first.
fn replace(target: &Path, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> std::io::Result<()> {
    let dir = parent_of(target);
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    remove_stale_partials(dir, &name);
    let (tmp, file) = {
        let mut reg = partials();
        if reg.closed {
            return Err(std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted"));
        }
        let (tmp, file) = (0u32..)
            .map(|k| dir.join(format!(".{name}.partial-{}-{k}", std::process::id())))
            .find_map(|tmp| match std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp) {
                Ok(f) => Some(Ok((tmp, f))),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => None,
                Err(e) => Some(Err(e)),
            })
            .unwrap_or_else(|| Err(std::io::Error::other("no free temporary name")))?;
        reg.files.push((tmp.clone(), target.to_path_buf()));
        (tmp, file)
    };
    let done = (|| {
        let replacing = std::fs::metadata(target).ok();
        if let Some(old) = &replacing {
            file.set_permissions(old.permissions())?;
        }
        let mut file = Writeback::new(file, replacing.is_some());
        write(&mut file)?;
        file.flush()?;
        drop(file);
        // Renamed under the lock, so that a signal removes either the
        // temporary file or nothing.
        let mut reg = partials();
        if reg.closed {
            return Err(std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted"));
        }
        reg.files.retain(|(t, _)| *t != tmp);
        std::fs::rename(&tmp, target)
    })();
    if done.is_err() {
        let _ = std::fs::remove_file(&tmp);
        partials().files.retain(|(t, _)| *t != tmp);
    }
    done
}

/// Start the write-back of a replacing file every this many bytes...
const WRITEBACK_STEP: u64 = 8 << 20;
/// ...over its first this many bytes: about what the disk takes in while
/// the rest is formatted. Beyond, forcing the write-back would make the
/// writer wait for the disk (a 1 GB map: 1.5–2.4 s instead of 1.2 s); the
/// rest is left to the page cache and the rename, as without.
const WRITEBACK_SPAN: u64 = 128 << 20;

/// The temporary file that will replace an existing one: it starts the
/// write-back of what it has been given every [`WRITEBACK_STEP`] bytes of
/// its first [`WRITEBACK_SPAN`]
/// (Linux: `posix_fadvise(POSIX_FADV_DONTNEED)` on the range just written,
/// which starts the write-back and does not wait for it). ext4 writes a
/// replacing file's data at the rename (`auto_da_alloc`), which otherwise
/// made the rename of a 67 MB map take as long as its formatting; started
/// early, that write overlaps the formatting. A file that replaces nothing
/// is left to the page cache (`enabled` false): forcing its write-back
/// would make a 1 GB map wait for the disk.
struct Writeback {
    file: std::fs::File,
    enabled: bool,
    written: u64,
    started: u64,
}

impl Writeback {
    fn new(file: std::fs::File, enabled: bool) -> Self {
        Self { file, enabled, written: 0, started: 0 }
    }

    /// Starts the write-back of the bytes written since the last start,
    /// once at least `min` (> 0) of them are there, within the span.
    fn start_after(&mut self, min: u64) {
        if !(self.enabled && self.started < WRITEBACK_SPAN && self.written - self.started >= min) {
            return;
        }
        #[cfg(target_os = "linux")]
        {
            use nix::fcntl::{PosixFadviseAdvice, posix_fadvise};
            let (from, len) = (self.started, self.written - self.started);
            if let (Ok(from), Ok(len)) = (i64::try_from(from), i64::try_from(len)) {
                // Advice only: a refusal leaves the rename to write the data.
                let _ = posix_fadvise(&self.file, from, len, PosixFadviseAdvice::POSIX_FADV_DONTNEED);
            }
        }
        self.started = self.written;
    }

    fn wrote(&mut self, n: usize) -> usize {
        self.written += n as u64;
        self.start_after(WRITEBACK_STEP);
        n
    }
}

impl Write for Writeback {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.file.write(buf)?;
        Ok(self.wrote(n))
    }

    fn write_vectored(&mut self, bufs: &[std::io::IoSlice<'_>]) -> std::io::Result<usize> {
        let n = self.file.write_vectored(bufs)?;
        Ok(self.wrote(n))
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()?;
        self.start_after(1);
        Ok(())
    }
}

/// `n` test values from the xorshift generator seeded with `seed`, in
/// turn: random bit patterns (every exponent, subnormals, NaN and
/// infinities), values of random sign and decade, and a decimal grid.
#[cfg(test)]
pub(crate) fn test_floats(seed: u64, n: usize) -> Vec<f64> {
    let mut x = seed;
    (0..n)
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
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn significant_digits_in_one_format() {
        use super::sig;
        assert_eq!(sig(0.12, 5), "0.12000");
        assert_eq!(sig(7.9, 5), "7.9000");
        assert_eq!(sig(200.0, 5), "200.00");
        assert_eq!(sig(-0.012345, 5), "-0.012345");
        assert_eq!(sig(9.99996, 5), "10.000");
        assert_eq!(sig(0.0099999, 5), "0.0099999");
        assert_eq!(sig(0.00999999, 5), "0.010000");
        assert_eq!(sig(99999.9, 5), "1.0000e5");
        assert_eq!(sig(123456.0, 5), "1.2346e5");
        assert_eq!(sig(4.5e-5, 5), "4.5000e-5");
        assert_eq!(sig(0.0, 3), "0.00");
        assert_eq!(sig(-1e-9, 3), "-1.00e-9");
        assert_eq!(sig(f64::NAN, 3), "–");
    }

    #[test]
    fn the_exponent_form_is_core_fmts_byte_for_byte() {
        // Random bit patterns (every exponent, subnormals), values of every
        // decade, decimal grids, and the places where Żmij's spelling
        // changes (plain below 1e16 and from 1e-5, exponents beyond).
        let mut values = super::test_floats(0x2545_F491_4F6C_DD1D, 300_000);
        let mut x: u64 = 0x5851_F42D_4C95_7F2D;
        for e in -325..=309 {
            for m in [1.0, 1.5, 9.999999999999999, 2.45, 100.5, 7.0e-1] {
                values.extend([m * 10f64.powi(e), -m * 10f64.powi(e)]);
            }
        }
        values.extend([0.0, -0.0, 5e-324, f64::MAX, f64::MIN, f64::MIN_POSITIVE, 1e15, 1e16, 1e-5, 1e-4, 0.1]);
        // Ties, where the two spellings part: 1 + 2^-17 is halfway between
        // 1.0000076293945312 and ..313, as is -1149636667324797.25.
        values.extend([1.0 + 2f64.powi(-17), f64::from_bits(0xc310_565a_94b4_e5f5), 0.5, 2450.0, 1.25e-3]);
        // Where ties are possible and near it: m 2^e with few bits after
        // the point, |v| from 2^40 to 2^64.
        for e in -12..=12 {
            for _ in 0..8_000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let m = (1u64 << 52) | (x >> 12);
                values.push(m as f64 * 2f64.powi(e));
            }
        }
        values.extend([f64::INFINITY, f64::NEG_INFINITY, f64::NAN]);
        let mut out = Vec::new();
        for v in values {
            out.clear();
            super::push_exponent_form(&mut out, v);
            assert_eq!(String::from_utf8_lossy(&out), format!("{v:e}"), "bits {:#x}", v.to_bits());
        }
    }

    #[test]
    fn wrapping_keeps_words_and_indents_the_rest() {
        let w = super::wrap("decision: UNSTABLE: 15 of 21 modes unstable; least stable ND 6", 30, 0);
        assert_eq!(w, "decision: UNSTABLE: 15 of 21\n  modes unstable; least stable\n  ND 6\n");
        assert!(w.lines().all(|l| l.chars().count() <= 30));
        assert_eq!(super::wrap("short", 30, 2), "  short\n");
    }

    #[test]
    fn negative_zero_loses_its_sign_and_nothing_else_does() {
        use super::{digits, unsigned_zero};
        assert_eq!(unsigned_zero("-0.000".into()), "0.000");
        assert_eq!(unsigned_zero("-0.00000e0".into()), "0.00000e0");
        assert_eq!(unsigned_zero("-0.001".into()), "-0.001");
        assert_eq!(unsigned_zero("-1.00e-300".into()), "-1.00e-300");
        assert_eq!(unsigned_zero("-0.00e5".into()), "0.00e5");
        assert_eq!(digits(-1e-12, 3), "-1.000e-12");
        assert_eq!(digits(-1e-4, 2), "-1.00e-4");
        assert_eq!(digits(-0.0, 3), "0.000");
    }
}
