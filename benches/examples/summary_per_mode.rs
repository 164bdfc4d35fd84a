//! The summary solve's time per mode on a case's own seal, as criterion's
//! `multi_fin_mode/summary/*` times it (one mode at ND 6, solved again and
//! again in one workspace), printed in µs: what `benches/csv_vs_summary.sh`
//! holds a `run --csv` of the same case against, round by round.
//!
//! Usage: `summary_per_mode CASE [SOLVES]` (10⁵ solves by default).

use std::hint::black_box;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: summary_per_mode CASE [SOLVES]")?;
    let solves: u32 = args.next().map_or(Ok(100_000), |s| s.parse())?;
    let (file, source, _) = seal_flutter::case::CaseFile::read(Some(std::path::Path::new(&path)))?;
    let case = file.validate(&source)?;
    // The case's mode at ND 6 (criterion's), or its first.
    let modes = case.modes();
    let mode = modes.iter().find(|m| m.mode().nodal_diameter() == 6).unwrap_or(&modes[0]).mode();
    let (seal, barotropy, options) = (case.seal(), case.barotropy(), case.options());
    let mut ws = seal_linear::MultiWorkspace::new();
    seal.summary_in(&mut ws, mode, barotropy, options)?;
    let start = std::time::Instant::now();
    for _ in 0..solves {
        black_box(seal.summary_in(&mut ws, black_box(mode), barotropy, options)?);
    }
    println!("{:.4}", start.elapsed().as_secs_f64() * 1e6 / f64::from(solves));
    Ok(())
}
