//! How the cost of one step grows with the number of tasks: nested and strict
//! NSB (eq. 8 and its augmented-projector variant) with 1, 2, 4, …, 32 obstacle
//! tasks above the go-to-goal task, `f64`.
//!
//! Every obstacle is active at every step (see [`common::growth`]): the worst
//! case, and the same work for every count.
//!
//! `team_nsb/<n>`: one NSB step of a team of `n` = 2…16 planar robots
//! (`N = 2n`): a keep-apart task between each robot and the next, one
//! obstacle task per robot (all active), the formation and the barycenter.
//! One-row tasks are stored and projected as one vector, so the step costs
//! `O(N)` per task rather than `O(N²)`.

mod common;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nsb::Scheme;
use nsb::activation::Rule;
use nsb::nalgebra::{SVector, Vector2};
use nsb::prelude::{Controller, Obstacle};
use nsb::task::team::{Barycenter, Formation, KeepApart, RobotObstacle, Team};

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

/// A team of `n = N/2` robots on a circle, every task active.
fn team<const N: usize>() -> (Controller<f64, Team<f64, N>, N, 40>, SVector<f64, N>) {
    let n = N / 2;
    let at = |i: usize, r: f64| {
        let a = i as f64 * std::f64::consts::TAU / n as f64;
        Vector2::new(r * a.cos(), r * a.sin())
    };
    let mut p = SVector::<f64, N>::zeros();
    let mut shape = SVector::<f64, N>::zeros();
    for i in 0..n {
        let (q, s) = (at(i, 3.0), at(i, 4.0));
        (p[2 * i], p[2 * i + 1]) = (q.x, q.y);
        (shape[2 * i], shape[2 * i + 1]) = (s.x, s.y);
    }
    let mut c = Controller::new(Scheme::Nsb)
        .with_robot_speed_limit(1.0)
        .unwrap();
    for i in 0..n {
        let pair = KeepApart::new(i, (i + 1) % n, 1.0, 2.0).unwrap();
        c.push(pair.with_rule(Rule::Always).into()).unwrap();
        let o = Obstacle::circle(at(i, 6.0), 1.0, 1.0, 4.0).unwrap();
        c.push(
            RobotObstacle::new(i, o.with_rule(Rule::Always))
                .unwrap()
                .into(),
        )
        .unwrap();
    }
    c.push(Formation::new(shape, 1.0).unwrap().into()).unwrap();
    c.push(
        Barycenter::new(Vector2::new(10.0, 0.0), 1.0)
            .unwrap()
            .into(),
    )
    .unwrap();
    (c, p)
}

fn team_growth(c: &mut Criterion) {
    let mut group = c.benchmark_group("team_nsb");
    macro_rules! robots {
        ($($n:literal),*) => {$(
            let (mut ctrl, p) = team::<{ 2 * $n }>();
            ctrl.step(&p);
            assert!(ctrl.slots().iter().all(|s| s.output().is_active()));
            group.throughput(Throughput::Elements($n));
            group.bench_function(BenchmarkId::from_parameter($n), |b| {
                b.iter(|| ctrl.step(black_box(&p)));
            });
        )*};
    }
    robots!(2, 4, 8, 16);
    group.finish();
}

criterion_group!(benches, growth, team_growth);
criterion_main!(benches);
