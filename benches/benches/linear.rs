//! Linear layer: the 3×3 solve with faer (fresh and with reused storage),
//! nalgebra (closed-form inverse, with its LU as fallback) and the fixed-size
//! elimination, and a dimensional case of 21 modes.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use seal_linear::{Barotropy, FaerWorkspace, Options, SystemParams, solve_faer, solve_fixed, solve_nalgebra};
use std::hint::black_box;

fn solves(c: &mut Criterion) {
    let p = SystemParams::from_hat(10.0, 0.6, -0.4, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
    let mut g = c.benchmark_group("linear/solve");
    g.bench_function("faer_fresh", |b| b.iter(|| solve_faer(black_box(&p)).unwrap()));
    let mut ws = FaerWorkspace::new();
    g.bench_function("faer_reused", |b| b.iter(|| ws.solve(black_box(&p)).unwrap()));
    // Assembly, nalgebra's closed-form Matrix3 inverse times b, residual
    // check (the LU fallback is not taken at this point).
    g.bench_function("nalgebra", |b| b.iter(|| solve_nalgebra(black_box(&p)).unwrap()));
    // nalgebra's own costs, without assembly or the residual check, on a
    // pre-assembled Matrix3<Complex<f64>>: the cofactor inverse and product,
    // and the LU with one solve (the fallback path).
    let (a, rhs) = p.assemble();
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let v = nalgebra::Vector3::new(rhs[0], rhs[1], rhs[2]);
    g.bench_function("nalgebra_inverse_bare", |b| b.iter(|| black_box(&m).try_inverse().unwrap() * black_box(&v)));
    g.bench_function("nalgebra_lu_bare", |b| b.iter(|| black_box(&m).lu().solve(black_box(&v)).unwrap()));
    g.bench_function("fixed_3x3", |b| b.iter(|| solve_fixed(black_box(&p)).unwrap()));
    g.finish();
}

fn dimensional(c: &mut Criterion) {
    let case = seal_flutter::case::Case::load(None).unwrap();
    // Two fins at one radius: the closed form, inside the labyrinth's solve
    // (its summary: W, verdict and zeta with nothing per cavity allocated,
    // what the closed form's own call cost before it became private).
    let seal = case.seal();
    let mut ws = seal_linear::MultiWorkspace::new();
    let mut g = c.benchmark_group("linear/dimensional");
    g.throughput(Throughput::Elements(case.modes().len() as u64));
    g.bench_function("default_case_21_modes", |b| {
        b.iter(|| {
            for m in case.modes() {
                black_box(
                    seal.summary_in(&mut ws, black_box(m.mode()), Barotropy::HigherOrder, Options::default()).unwrap(),
                );
            }
        })
    });
    // The same modes with the cavity swirling at 80 m/s (docs/theory.md §9):
    // the Doppler ratio is one multiply more per mode.
    let swirled = seal.clone().with_uniform_swirl(80.0).unwrap();
    g.bench_function("default_case_21_modes_swirl", |b| {
        b.iter(|| {
            for m in case.modes() {
                black_box(
                    swirled
                        .summary_in(&mut ws, black_box(m.mode()), Barotropy::HigherOrder, Options::default())
                        .unwrap(),
                );
            }
        })
    });
    g.bench_function("default_case_with_steady_state", |b| {
        b.iter(|| seal_flutter::run::evaluate(black_box(&case), Barotropy::HigherOrder).unwrap())
    });
    g.finish();
}

fn multi_fin(c: &mut Criterion) {
    use seal_linear::{Labyrinth, Mode, MultiGeometry, MultiWorkspace};
    let mut g = c.benchmark_group("linear/multi_fin_mode");
    let mut runs = Vec::new();
    // 11: the fins of the README's 10⁵-ND case (`benches/end_to_end.sh`).
    for n in [2usize, 4, 10, 11, 50, 1000] {
        let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).unwrap();
        let op = seal_flow::OperatingPoint::new(2e5 * (n as f64 / 2.0).max(1.0), 300.0, 1e5).unwrap();
        let seal = Labyrinth::new(seal_flow::Gas::new(1.4, 287.05).unwrap(), op, geo).unwrap();
        let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-3, None).unwrap();
        let mut ws = MultiWorkspace::new();
        g.bench_function(criterion::BenchmarkId::new("reused_workspace", n), |b| {
            b.iter(|| seal.evaluate_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
        });
        g.bench_function(criterion::BenchmarkId::new("fresh", n), |b| {
            b.iter(|| seal.evaluate(black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
        });
        // W, verdict and ζ alone: forward elimination with W folded in and
        // its certificate (issue 25's targets: N = 10 ≤ 0.5 µs, N = 1000 ≤ 50 µs).
        g.bench_function(criterion::BenchmarkId::new("summary", n), |b| {
            b.iter(|| seal.summary_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
        });
        // The full solve's one-per-mode numbers without the per-cavity lists
        // (what a `run --csv` row takes; issue 40: within 1.5x of the summary).
        g.bench_function(criterion::BenchmarkId::new("scalars", n), |b| {
            b.iter(|| seal.scalars_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
        });
        // The same over a run of NDs of one frequency and centre, as a
        // `run --csv` chunk solves them (scalars_each), in its own group
        // for its time per mode.
        let run: Vec<Mode> = (0..100).map(|nd| mode.with_nodal_diameter(nd)).collect();
        runs.push((n, seal, run));
    }
    g.finish();
    let mut g = c.benchmark_group("linear/multi_fin_run");
    let mut ws = MultiWorkspace::new();
    for (n, seal, run) in &runs {
        g.throughput(Throughput::Elements(run.len() as u64));
        g.bench_function(criterion::BenchmarkId::new("scalars_each", n), |b| {
            b.iter(|| {
                for s in seal.scalars_each(&mut ws, black_box(run), Barotropy::HigherOrder, Options::default()) {
                    black_box(s.unwrap());
                }
            })
        });
    }
    g.finish();
}

/// A stepped seal (docs/theory.md §14): the rigid motion's shape by the
/// chord rule, and one mode solved with per-cavity radii, against the
/// straight seal of the same fins (`multi_fin_mode/reused_workspace/10`).
fn stepped(c: &mut Criterion) {
    use seal_linear::{Labyrinth, Land, Mode, Motion, MultiGeometry, MultiWorkspace};
    let mut g = c.benchmark_group("linear/stepped_mode");
    let n = 10;
    let radii: Vec<f64> = (0..n).map(|j| 0.12 + 0.002 * j as f64).collect();
    let geo = MultiGeometry::stepped(radii, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n], Land::Outside, None).unwrap();
    let op = seal_flow::OperatingPoint::new(1e6, 300.0, 1e5).unwrap();
    let seal = Labyrinth::new(seal_flow::Gas::new(1.4, 287.05).unwrap(), op, geo).unwrap();
    let motion = Motion::rotation_about(-0.0158, 0.10);
    g.bench_function("rigid_shape_10_fins", |b| b.iter(|| seal.geometry().rigid_shape(black_box(&motion)).unwrap()));
    let mode = Mode::general(2450.0, 6, seal.geometry().rigid_shape(&motion).unwrap(), 1e-4, None).unwrap();
    let mut ws = MultiWorkspace::new();
    g.bench_function("reused_workspace_10_fins", |b| {
        b.iter(|| seal.evaluate_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
    });
    g.finish();
}

/// Honeycomb lands (docs/theory.md §15): one mode of the ten-fin seal of
/// `multi_fin_mode/*/10` over 3 mm cells on a moving land, by the full and
/// the summary solve (the cells are one imaginary term on each mass row).
fn honeycomb(c: &mut Criterion) {
    use seal_linear::{CellProcess, Honeycomb, Labyrinth, Mode, MultiGeometry, MultiWorkspace};
    let mut g = c.benchmark_group("linear/honeycomb_mode");
    let n = 10;
    let cells = Honeycomb::new(vec![3e-3; n - 1], 0.88, CellProcess::Isentropic, Some(vec![-150.0; n - 1])).unwrap();
    let geo =
        MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; n - 1], vec![1e-4; n]).unwrap().with_honeycomb(cells).unwrap();
    let op = seal_flow::OperatingPoint::new(1e6, 300.0, 1e5).unwrap();
    let seal = Labyrinth::new(seal_flow::Gas::new(1.4, 287.05).unwrap(), op, geo).unwrap();
    let mode = Mode::new(2450.0, 6, 3.95e-3, 1e-3, None).unwrap();
    let mut ws = MultiWorkspace::new();
    g.bench_function("reused_workspace_10_fins", |b| {
        b.iter(|| seal.evaluate_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
    });
    g.bench_function("summary_10_fins", |b| {
        b.iter(|| seal.summary_in(&mut ws, black_box(&mode), Barotropy::HigherOrder, Options::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, solves, dimensional, multi_fin, stepped, honeycomb);

criterion_main!(benches);
