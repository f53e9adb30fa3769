//! A whole run of the paper's scenario (section IV) per scheme, `f64`: build
//! the simulation, step it to the goal (198–356 steps), return the summary.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nsb::{Scheme, paper};

fn simulation(c: &mut Criterion) {
    let mut group = c.benchmark_group("simulation");
    for scheme in Scheme::ALL {
        let steps = paper::run::<f64>(scheme).steps();
        // Throughput in control steps, so criterion reports the per-step time too.
        group.throughput(Throughput::Elements(steps as u64));
        group.bench_function(scheme.name(), |b| {
            b.iter(|| paper::run::<f64>(black_box(scheme)));
        });
    }
    group.finish();
}

criterion_group!(benches, simulation);
criterion_main!(benches);
