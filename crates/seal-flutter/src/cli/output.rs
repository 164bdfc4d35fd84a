//! What every command shares to write its output: printing, the digit helper, and output files checked before any work and written atomically.

use super::*;

pub(super) fn emit(out: &mut dyn Write, text: &str) -> Result<(), UserError> {
    out.write_all(text.as_bytes()).map_err(|e| UserError::new(format!("cannot write output: {e}")))
}

/// A result with `decimals` decimals, in exponent form (with as many
/// significant digits) when it is below 1e-3 or from 1e9 up in magnitude.
pub(super) fn digits(x: f64, decimals: usize) -> String {
    if x == 0.0 || (1e-3..1e9).contains(&x.abs()) { format!("{x:.decimals$}") } else { format!("{x:.decimals$e}") }
}

/// Writes `bytes` to a temporary file beside `path` and renames it over
/// `path`, so that a failure never leaves a partial file.
pub(super) fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), UserError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let fail = |e: std::io::Error| UserError::new(format!("cannot write '{}': {e}", path.display()));
    std::fs::write(&tmp, bytes).map_err(fail)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })
}

/// Checks every output path before any work: its folder exists, it is not
/// a folder itself, and no two outputs are the same file.
pub(super) fn check_outputs(outputs: &[(&str, &std::path::Path)]) -> Result<(), UserError> {
    let mut seen: Vec<(std::path::PathBuf, &str)> = Vec::new();
    for &(flag, path) in outputs {
        let bad = |why: String| UserError::new(format!("{flag} = '{}': {why}", path.display()));
        let parent = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => std::path::Path::new("."),
        };
        let dir =
            parent.canonicalize().map_err(|e| bad(format!("its folder '{}' is not usable: {e}", parent.display())))?;
        if !dir.is_dir() {
            return Err(bad(format!("'{}' is not a folder", parent.display())));
        }
        if path.is_dir() {
            return Err(bad("is a folder, not a file".into()));
        }
        let full = dir.join(path.file_name().ok_or_else(|| bad("has no file name".into()))?);
        if let Some((_, other)) = seen.iter().find(|(p, _)| *p == full) {
            return Err(bad(format!("is the same file as {other}: give distinct outputs")));
        }
        seen.push((full, flag));
    }
    Ok(())
}

/// Streams an output through `write` into a temporary file beside `path`
/// and renames it over `path` on success; on an error or Ctrl-C the
/// temporary file is removed, so no partial file is ever left.
pub(super) fn stream_atomic(
    path: &std::path::Path,
    write: impl FnOnce(std::fs::File) -> std::io::Result<()>,
) -> Result<(), UserError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let file =
        std::fs::File::create(&tmp).map_err(|e| UserError::new(format!("cannot create '{}': {e}", path.display())))?;
    let done = write(file).and_then(|()| std::fs::rename(&tmp, path));
    done.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        if e.kind() == std::io::ErrorKind::Interrupted {
            UserError::new(format!("interrupted: nothing was written to '{}'", path.display()))
        } else {
            UserError::new(format!("cannot write '{}': {e}", path.display()))
        }
    })
}
