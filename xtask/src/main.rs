//! `cargo xtask tables [--check]`: regenerates (or checks) the reference
//! tables `tables/*.csv` and figures `figures/*.svg` from
//! `seal_paper::reference::generate`.

use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};

/// Whether to write the files or only check them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Check {
    Yes,
    No,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf()
}

fn normalize(s: &str) -> String {
    s.replace("\r\n", "\n")
}

/// Writes `contents` to `path`, or in check mode reports it as stale.
fn ensure_file_contents(path: &Path, contents: &str, check: Check) -> Result<bool> {
    let contents = normalize(contents);
    if std::fs::read_to_string(path).is_ok_and(|old| normalize(&old) == contents) {
        return Ok(true);
    }
    match check {
        Check::Yes => {
            eprintln!("{} is stale: run `cargo xtask tables` and commit", path.display());
            Ok(false)
        }
        Check::No => {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            }
            std::fs::write(path, contents).with_context(|| format!("writing {}", path.display()))?;
            eprintln!("wrote {}", path.display());
            Ok(true)
        }
    }
}

fn regen(check: Check) -> Result<()> {
    let root = workspace_root();
    let files = seal_paper::reference::generate()?;
    let mut stale = 0;
    for f in &files {
        if !ensure_file_contents(&root.join(&f.path), &f.contents, check)? {
            stale += 1;
        }
    }
    if stale > 0 {
        bail!("{stale} generated file(s) are stale: run `cargo xtask tables` and commit");
    }
    Ok(())
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["tables"] => regen(Check::No),
        ["tables", "--check"] => regen(Check::Yes),
        _ => bail!("usage: cargo xtask tables [--check]"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_fresh() {
        regen(Check::Yes).unwrap();
    }
}
