//! Nonlinear time-domain runs (seal-transient): ND 0 and ND 8 at 32 points
//! per wavelength, from the steady state until W settles.

use criterion::{Criterion, criterion_group, criterion_main};
use seal_linear::{Mode, Seal, SealGeometry};
use seal_transient::{TransientSettings, simulate};
use std::hint::black_box;

fn transient(c: &mut Criterion) {
    let gas = seal_flow::Gas::new(1.4, 287.05).unwrap();
    let op = seal_flow::OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    let seal = Seal::new(gas, op, SealGeometry::new(0.12, 7.9e-3, 5e-3, 1e-4, 1e-4).unwrap()).unwrap();
    let mut g = c.benchmark_group("transient");
    g.sample_size(10);
    let settings = TransientSettings::default();
    let nd0 = Mode::new(2450.0, 0, 3.95e-3, 1e-5, None).unwrap();
    g.bench_function("nd0_omega22", |b| b.iter(|| simulate(&seal, black_box(&nd0), &settings).unwrap()));
    let nd8 = Mode::new(2450.0, 8, -4.0 * 7.9e-3, 1e-5, None).unwrap();
    g.bench_function("nd8_32_points_omega22", |b| b.iter(|| simulate(&seal, black_box(&nd8), &settings).unwrap()));
    g.finish();
}

criterion_group!(benches, transient);
criterion_main!(benches);
