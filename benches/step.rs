//! One control step of the paper's scenario (section IV) for each scheme, in
//! `f64` and `f32`, with the robot outside and inside the detection zone.

mod common;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nsb::nalgebra::SVector;
use nsb::{Real, Scheme, paper};

fn bench_scheme<T: Real>(c: &mut Criterion, ty: &str) {
    let mut group = c.benchmark_group("step");
    for scheme in Scheme::ALL {
        let positions: [(&str, SVector<T, 2>); 2] =
            [("outside", common::outside()), ("inside", common::inside())];
        for (place, p) in positions {
            let mut controller = paper::controller::<T>(scheme);
            // The benchmark point must be where it claims: check once, outside the timing.
            controller.step(&p);
            let active = controller.slots()[0].output().is_active();
            assert_eq!(active, place == "inside", "{scheme} {ty} {place}");
            let id = BenchmarkId::new(format!("{}_{ty}", scheme.name()), place);
            group.bench_function(id, |b| {
                b.iter(|| controller.step(black_box(&p)));
            });
        }
    }
    group.finish();
}

fn step(c: &mut Criterion) {
    bench_scheme::<f64>(c, "f64");
    bench_scheme::<f32>(c, "f32");
}

criterion_group!(benches, step);
criterion_main!(benches);
