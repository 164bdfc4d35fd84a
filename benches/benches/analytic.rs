//! Closed-form layer: one point per model, the 1e6-point stability map
//! (single-threaded and with rayon), the implicit critical-St root.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rayon::prelude::*;
use seal_analytic::kernel::{ModelCoefficients, fill_w_tilde};
use seal_analytic::{Model, Params, evaluate, st_critical_fixed_k};
use std::hint::black_box;

/// The map of the NumPy baseline: ẽh′ ∈ [−2, 1] × St ∈ [0.1, 10], Ω = 10, h′ = 2.5.
fn map_axes(n: usize) -> (Vec<f64>, Vec<f64>) {
    let eh = (0..n).map(|i| seal_flutter::map::linspace(-2.0, 1.0, n, i)).collect();
    let st = (0..n).map(|j| seal_flutter::map::logspace(0.1, 10.0, n, j)).collect();
    (eh, st)
}

fn points(c: &mut Criterion) {
    let mut g = c.benchmark_group("analytic/point");
    let p = Params::new(10.0, 1.7, -0.4, 2.5, 1.4).unwrap();
    for model in Model::ALL {
        g.bench_with_input(BenchmarkId::from_parameter(model.name()), &model, |b, &m| {
            b.iter(|| evaluate(black_box(m), black_box(&p)).unwrap())
        });
    }
    g.bench_function("p_hat_c_exact", |b| {
        b.iter(|| seal_analytic::p_hat_c_exact(black_box(10.0), black_box(0.6), black_box(-0.4), 2.5, 1.4))
    });
    g.finish();
}

fn map(c: &mut Criterion) {
    let n = 1000;
    let (eh, st) = map_axes(n);
    let mut out = vec![0.0; n * n];
    let mut g = c.benchmark_group("analytic/map");
    g.throughput(Throughput::Elements((n * n) as u64));
    g.sample_size(20);
    let columns = |st: &[f64]| -> Vec<_> {
        st.iter().map(|&s| ModelCoefficients::new(Model::HigherOrder, 10.0, 2.5, 1.4).column(1.0 / s)).collect()
    };
    g.bench_function(BenchmarkId::new("single_thread", n * n), |b| {
        b.iter(|| {
            let cols = columns(black_box(&st));
            for (row, &e) in out.chunks_mut(n).zip(&eh) {
                fill_w_tilde(&cols, e, row);
            }
            black_box(&out);
        })
    });
    g.bench_function(BenchmarkId::new("rayon", n * n), |b| {
        b.iter(|| {
            let cols = columns(black_box(&st));
            out.par_chunks_mut(n).zip(eh.par_iter()).for_each(|(row, &e)| fill_w_tilde(&cols, e, row));
            black_box(&out);
        })
    });
    // The scalar closed form at every point, for comparison with the kernel.
    g.bench_function(BenchmarkId::new("scalar_closed_form", n * n), |b| {
        b.iter(|| {
            for (row, &e) in out.chunks_mut(n).zip(&eh) {
                for (o, &s) in row.iter_mut().zip(&st) {
                    *o = seal_analytic::w_tilde(e, seal_analytic::p_hat_c_exact(10.0, 1.0 / s, e, 2.5, 1.4));
                }
            }
            black_box(&out);
        })
    });
    g.finish();
}

fn critical(c: &mut Criterion) {
    let mut g = c.benchmark_group("analytic/critical_st");
    g.bench_function("implicit_k_0.01_two_roots", |b| {
        b.iter(|| st_critical_fixed_k(Model::HigherOrder, black_box(0.01), black_box(-1.2), 2.5, 1.4).unwrap())
    });
    g.finish();
}

criterion_group!(benches, points, map, critical);
criterion_main!(benches);
