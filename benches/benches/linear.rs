//! Linear layer: the 3×3 solve with faer (fresh and with reused storage)
//! and nalgebra, and a dimensional case of 21 modes.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use seal_linear::{Barotropy, FaerWorkspace, Options, SystemParams, solve_faer, solve_fixed, solve_nalgebra};
use std::hint::black_box;

fn solves(c: &mut Criterion) {
    let p = SystemParams::from_hat(10.0, 0.6, -0.4, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
    let mut g = c.benchmark_group("linear/solve");
    g.bench_function("faer_fresh", |b| b.iter(|| solve_faer(black_box(&p)).unwrap()));
    let mut ws = FaerWorkspace::new();
    g.bench_function("faer_reused", |b| b.iter(|| ws.solve(black_box(&p)).unwrap()));
    g.bench_function("nalgebra_lu", |b| b.iter(|| solve_nalgebra(black_box(&p)).unwrap()));
    g.bench_function("nalgebra_fixed_unrolled", |b| b.iter(|| solve_fixed(black_box(&p)).unwrap()));
    g.finish();
}

fn dimensional(c: &mut Criterion) {
    let case = seal_flutter::case::Case::load(None).unwrap();
    let mut g = c.benchmark_group("linear/dimensional");
    g.throughput(Throughput::Elements(case.modes.len() as u64));
    g.bench_function("default_case_21_modes", |b| {
        b.iter(|| {
            for m in &case.modes {
                black_box(case.seal.evaluate(black_box(m), Barotropy::HigherOrder, Options::default()).unwrap());
            }
        })
    });
    g.bench_function("default_case_with_steady_state", |b| {
        b.iter(|| seal_flutter::run::evaluate(black_box(&case), Barotropy::HigherOrder).unwrap())
    });
    g.finish();
}

criterion_group!(benches, solves, dimensional);
criterion_main!(benches);
