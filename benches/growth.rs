//! How the cost of one step grows with the number of tasks: nested and strict
//! NSB (eq. 8 and its augmented-projector variant) with 1, 2, 4, …, 32 obstacle
//! tasks above the go-to-goal task, `f64`.
//!
//! Every obstacle uses [`Rule::Always`] and sits inside its forbidden zone, so
//! each task takes the full path (evaluation, projector, composition) at
//! every step: the worst case, and the same work for every count.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nsb::nalgebra::Vector2;
use nsb::prelude::*;

/// Room for the largest count plus the goal.
const CAP: usize = 33;
const COUNTS: [usize; 6] = [1, 2, 4, 8, 16, 32];

/// `obstacles` point obstacles on a circle of radius 5 cm around the robot at
/// the origin (σ = 5 < d = 8), then the paper's goal.
fn controller(scheme: Scheme, obstacles: usize) -> Controller<f64, Builtin<f64, 2>, 2, CAP> {
    let mut c = Controller::new(scheme).with_speed_limit(5.0).unwrap();
    for i in 0..obstacles {
        let angle = std::f64::consts::TAU * (i as f64 + 0.25) / obstacles as f64;
        let centre = Vector2::new(5.0 * angle.cos(), 5.0 * angle.sin());
        let obstacle = Obstacle::point(centre, 8.0, 10.0)
            .unwrap()
            .with_gain(10.0)
            .unwrap()
            .with_rule(Rule::Always);
        c.push(obstacle.into()).unwrap();
    }
    let goal = Goal::new(Vector2::new(40.0, -3.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap();
    c.push(goal.into()).unwrap();
    c
}

fn growth(c: &mut Criterion) {
    for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
        let mut group = c.benchmark_group(format!("growth_{}", scheme.name()));
        for n in COUNTS {
            let mut ctrl = controller(scheme, n);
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
