//! The scaling picture of docs/performance.md, measured in one run:
//! the time per mode against the fin count N (2 … 10⁵; the full O(N) solve
//! and the summary solve), and the end-to-end time of the Monte Carlo
//! against its samples and of the non-dimensional map against its grid
//! points, on log-log axes.
//!
//! `cargo bench -p seal-flutter-benches --bench scaling` prints the table
//! and writes `docs/performance.svg`. Every time is the median of five
//! batches, each batch at least 50 ms long (a single call for the longest
//! runs), on the machine it runs on; compare rows of one run only.

use seal_flutter::linear::{Barotropy, Labyrinth, Mode, MultiGeometry, MultiWorkspace, Options};
use seal_plot::{Chart, Series, line_chart};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The median over five batches of the time per call of `f`, s.
fn per_call(mut f: impl FnMut()) -> f64 {
    // Calls per batch: enough for 50 ms, one at least.
    let t0 = Instant::now();
    f();
    let one = t0.elapsed().max(Duration::from_nanos(20));
    let calls = (Duration::from_millis(50).as_secs_f64() / one.as_secs_f64()).ceil().clamp(1.0, 1e7) as usize;
    let mut times: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..calls {
                f();
            }
            t.elapsed().as_secs_f64() / calls as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[2]
}

fn seal(n: usize) -> Labyrinth {
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).expect("geometry");
    // About the same pressure drop per fin at every N.
    let op = seal_flutter::flow::OperatingPoint::new(1e5 * (1.0 + 0.5 * n as f64), 300.0, 1e5).expect("operating");
    Labyrinth::new(seal_flutter::flow::Gas::new(1.4, 287.05).expect("gas"), op, geo).expect("steady state")
}

fn main() {
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-4, Some(0.05)).expect("mode");
    let (b, o) = (Barotropy::HigherOrder, Options::default());
    println!("{:>8} {:>14} {:>14}", "N", "full (s/mode)", "summary (s/mode)");
    let (mut full, mut summary) = (Vec::new(), Vec::new());
    for n in [2usize, 3, 5, 10, 30, 100, 300, 1000, 3000, 10_000, 30_000, 100_000] {
        let s = seal(n);
        let mut ws = MultiWorkspace::new();
        let tf = per_call(|| {
            black_box(s.evaluate_in(&mut ws, black_box(&mode), b, o).expect("solve"));
        });
        let ts = per_call(|| {
            black_box(s.summary_in(&mut ws, black_box(&mode), b, o).expect("summary"));
        });
        println!("{n:>8} {tf:>14.3e} {ts:>14.3e}");
        full.push((n as f64, tf));
        summary.push((n as f64, ts));
    }
    // The Monte Carlo of examples/uncertainty.toml (four fins, 21 NDs).
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let path = root.join("examples/uncertainty.toml");
    let (file, source) = seal_flutter::case::CaseFile::load(Some(&path)).expect("examples/uncertainty.toml");
    let section = file.uncertainty.clone().expect("an [uncertainty] section");
    println!("{:>8} {:>14}", "samples", "Monte Carlo (s)");
    let mut mc = Vec::new();
    for samples in [100usize, 1000, 10_000, 100_000] {
        let t = per_call(|| {
            black_box(
                seal_flutter::uncertainty::monte_carlo(&file, &section, &source, samples, 1, &|_| {})
                    .expect("Monte Carlo"),
            );
        });
        println!("{samples:>8} {t:>14.3e}");
        mc.push((samples as f64, t));
    }
    // The non-dimensional map, formatted as CSV into a sink.
    println!("{:>10} {:>14}", "points", "map (s)");
    let mut map = Vec::new();
    for n in [10usize, 30, 100, 300, 1000, 3000] {
        let m = seal_flutter::map::StabilityMap {
            model: seal_flutter::analytic::Model::HigherOrder,
            frequency: seal_flutter::map::Frequency::Omega(10.0),
            h_prime: 2.5,
            gamma: 1.4,
            eh: (-2.0, 1.0),
            st: (0.1, 10.0),
            n,
        };
        let t = per_call(|| {
            m.write_csv(std::io::sink(), false).expect("map");
        });
        let points = (n * n) as f64;
        println!("{points:>10} {t:>14.3e}");
        map.push((points, t));
    }
    // One chart, log-log: seconds against the size of each problem.
    let all: Vec<f64> = full.iter().chain(&summary).chain(&mc).chain(&map).map(|p| p.1).collect();
    let (lo, hi) = all.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &t| (a.min(t), b.max(t)));
    let chart = Chart {
        title: "seal-flutter: time against problem size (one run, 2 cores)".into(),
        x_label: "size: fins N per mode, Monte Carlo samples, or map grid points".into(),
        y_label: "wall time (s)".into(),
        log_x: true,
        log_y: true,
        x: (1.0, 2e7),
        y: (lo / 2.0, hi * 2.0),
        legend_low: true,
        bands: Vec::new(),
        points: Vec::new(),
    };
    let svg = line_chart(
        &chart,
        &[
            Series::solid("one mode, full O(N) solve (N fins)", full),
            Series::dashed("one mode, summary solve (N fins)", summary),
            Series::solid("Monte Carlo, 21 NDs, four fins (samples)", mc),
            Series::solid("non-dimensional map to CSV (grid points)", map),
        ],
    )
    .expect("chart");
    let out = root.join("docs/performance.svg");
    std::fs::write(&out, svg).expect("docs/performance.svg");
    println!("wrote {}", out.display());
}
