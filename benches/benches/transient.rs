//! Nonlinear runs (seal-transient), each to its periodic state (periodicity
//! or collocation residual 1e-10 relative): the two-fin time-domain run at
//! ND 0 and ND 8 (32 points per wavelength), the travelling wave of two
//! fins at ND 8 and of eight fins at ND 8 and 0, and the eight-fin chain at
//! ND 0 by shooting (docs/theory.md §7).

use criterion::{Criterion, criterion_group, criterion_main};
use seal_linear::{Labyrinth, Mode, MultiGeometry};
use seal_transient::{TransientSettings, simulate, simulate_multi, simulate_wave};
use std::hint::black_box;

fn transient(c: &mut Criterion) {
    let gas = seal_flow::Gas::new(1.4, 287.05).unwrap();
    let op = seal_flow::OperatingPoint::new(2e5, 300.0, 1e5).unwrap();
    let geo = MultiGeometry::new(0.12, 7.9e-3, vec![5e-3], vec![1e-4, 1e-4]).unwrap();
    let two = Labyrinth::new(gas, op, geo).unwrap();
    let seal = two.clone();
    let eight = Labyrinth::new(
        gas,
        seal_flow::OperatingPoint::new(4e5, 300.0, 1e5).unwrap(),
        MultiGeometry::new(0.12, 7.9e-3, vec![5e-3; 7], vec![1e-4; 8]).unwrap(),
    )
    .unwrap();
    let mut g = c.benchmark_group("transient");
    g.sample_size(10);
    let settings = TransientSettings::default();
    let nd0 = Mode::new(2450.0, 0, 3.95e-3, 1e-5, None).unwrap();
    g.bench_function("nd0_omega22", |b| b.iter(|| simulate(&seal, black_box(&nd0), &settings).unwrap()));
    let nd8 = Mode::new(2450.0, 8, -4.0 * 7.9e-3, 1e-5, None).unwrap();
    g.bench_function("nd8_32_points_omega22", |b| b.iter(|| simulate(&seal, black_box(&nd8), &settings).unwrap()));
    g.bench_function("wave_two_fins_nd8", |b| {
        b.iter(|| simulate_wave(&two, black_box(&nd8), &settings, None).unwrap())
    });
    let chain_mode = Mode::new(2450.0, 8, -2.0 * 7.9e-3, 1e-5, None).unwrap();
    g.bench_function("wave_eight_fins_nd8", |b| {
        b.iter(|| simulate_wave(&eight, black_box(&chain_mode), &settings, None).unwrap())
    });
    let chain_nd0 = chain_mode.with_nodal_diameter(0);
    g.bench_function("wave_eight_fins_nd0", |b| {
        b.iter(|| simulate_wave(&eight, black_box(&chain_nd0), &settings, None).unwrap())
    });
    g.bench_function("shooting_eight_fins_nd0", |b| {
        b.iter(|| simulate_multi(&eight, black_box(&chain_nd0), &settings).unwrap())
    });
    g.finish();
}

criterion_group!(benches, transient);
criterion_main!(benches);
