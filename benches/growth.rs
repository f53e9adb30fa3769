//! How the cost of one step grows with the number of tasks: nested and strict
//! NSB (eq. 8 and its augmented-projector variant) with 1, 2, 4, …, 32 obstacle
//! tasks above the go-to-goal task, `f64`.
//!
//! Every obstacle is active at every step (see [`common::growth`]): the worst
//! case, and the same work for every count.

mod common;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nsb::Scheme;
use nsb::nalgebra::Vector2;

fn growth(c: &mut Criterion) {
    for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
        let mut group = c.benchmark_group(format!("growth_{}", scheme.name()));
        for n in common::GROWTH_COUNTS {
            let mut ctrl = common::growth(scheme, n);
            let p = Vector2::new(0.0, 0.0);
            ctrl.step(&p);
            assert!(ctrl.slots().iter().all(|s| s.output().is_active()));
            // Throughput in tasks (obstacles + goal), so criterion also reports time per task.
            group.throughput(Throughput::Elements(n as u64 + 1));
            group.bench_function(BenchmarkId::from_parameter(n), |b| {
                b.iter(|| ctrl.step(black_box(&p)));
            });
        }
        group.finish();
    }
}

criterion_group!(benches, growth);
criterion_main!(benches);
