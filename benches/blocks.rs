//! The building blocks of one step, `f64`: the null-space projector (eq. 9/15),
//! the pseudo-inverse (eq. 3, exact and damped), each task's evaluation
//! (eq. 10–14 and 19–22; also segment and polygon obstacles and wall following)
//! and each scheme's combination of one task.

mod common;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nsb::coordination::{Tuning, lcs, msc, nsb as nested};
use nsb::nalgebra::Vector2;
use nsb::prelude::*;

/// The obstacle row r̂ᵀ (eq. 12) at the paper's inside point.
fn r_hat() -> Vector2<f64> {
    (common::inside::<f64>() - Vector2::new(20.0, -5.0)).normalize()
}

fn linalg(c: &mut Criterion) {
    let mut group = c.benchmark_group("linalg");
    let row = Jacobian::<f64, 2>::from_row(r_hat());
    let identity = Jacobian::<f64, 2>::identity();
    let y = Vector2::new(1.173, 0.0);
    for (name, j) in [("row", row), ("identity", identity)] {
        group.bench_function(BenchmarkId::new("projector", name), |b| {
            b.iter(|| black_box(&j).null_space_projector());
        });
        group.bench_function(BenchmarkId::new("pinv_exact", name), |b| {
            b.iter(|| black_box(&j).pseudo_inverse_apply(black_box(&y), 0.0));
        });
        group.bench_function(BenchmarkId::new("pinv_damped", name), |b| {
            b.iter(|| black_box(&j).pseudo_inverse_apply(black_box(&y), 0.1));
        });
    }
    group.finish();
}

fn tasks(c: &mut Criterion) {
    let mut group = c.benchmark_group("task");
    let goal_velocity = Vector2::new(4.98602, -0.37395);
    let mut goal: Builtin<f64, 2> = Goal::new(Vector2::new(40.0, -3.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap()
        .into();
    let point = Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    let circle = Obstacle::circle(Vector2::new(20.0, -5.0), 2.0, 6.0, 8.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    // A wall at x = 14 and a box around the paper's obstacle: 0.8 cm and 5.2 cm
    // from the inside point, so active there too.
    let (wall_a, wall_b) = (Vector2::new(14.0, -12.0), Vector2::new(14.0, 4.0));
    let segment = Obstacle::segment(wall_a, wall_b, 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    let square =
        [(18.0, -7.0), (22.0, -7.0), (22.0, -3.0), (18.0, -3.0)].map(|(x, y)| Vector2::new(x, y));
    let polygon = Obstacle::polygon(Polygon::new(&square).unwrap(), 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    let mut wall_follow: Builtin<f64, 2> =
        WallFollow::new(Shape::segment(wall_a, wall_b).unwrap(), 3.0, 5.0, 1.0)
            .unwrap()
            .into();
    for (place, p) in [("outside", common::outside()), ("inside", common::inside())] {
        let mut ctx = Context::at(p);
        ctx.lower = goal_velocity;
        group.bench_function(BenchmarkId::new("goal", place), |b| {
            b.iter(|| goal.evaluate(black_box(&ctx)));
        });
        group.bench_function(BenchmarkId::new("wall_follow", place), |b| {
            b.iter(|| wall_follow.evaluate(black_box(&ctx)));
        });
        for (name, obstacle) in [
            ("obstacle_point", point),
            ("obstacle_circle", circle),
            ("obstacle_segment", segment),
            ("obstacle_polygon", polygon),
        ] {
            let mut task: Builtin<f64, 2> = obstacle.into();
            assert_eq!(task.evaluate(&ctx).is_active(), place == "inside");
            group.bench_function(BenchmarkId::new(name, place), |b| {
                b.iter(|| task.evaluate(black_box(&ctx)));
            });
        }
    }
    group.finish();
}

fn combine(c: &mut Criterion) {
    let mut group = c.benchmark_group("combine");
    let mut avoid = TaskOutput::<f64, 2>::inactive();
    avoid.activation = 1.0;
    avoid.jacobian = Jacobian::from_row(r_hat());
    avoid.velocity = r_hat() * 1.173;
    let mut goal = TaskOutput::<f64, 2>::inactive();
    goal.activation = 1.0;
    goal.jacobian = Jacobian::identity();
    goal.velocity = Vector2::new(4.98602, -0.37395);
    let below = goal.velocity;
    let tuning = Tuning::new(1.0, 0.3).unwrap();
    group.bench_function("lcs_subsume", |b| {
        b.iter(|| lcs::subsume(black_box(&avoid), &tuning, black_box(below)));
    });
    group.bench_function("msc_blend", |b| {
        b.iter(|| msc::blend(black_box(&avoid), &tuning, black_box(below)));
    });
    group.bench_function("nsb_nested", |b| {
        b.iter(|| nested::nested(black_box(&avoid), black_box(below)));
    });
    let outputs = [avoid, goal];
    group.bench_function("nsb_strict_two", |b| {
        b.iter(|| nested::strict(black_box(&outputs).iter()));
    });
    group.finish();
}

/// Stepping a batch of robots from one template controller (what Python's
/// `step_many` does per robot), with the controller type of the command line
/// and of Python (`nsb_scenario::PlanarController`: 64 task slots, outlines
/// of up to 64 vertices): a fresh `clone()` per robot against `clone_from`
/// into one scratch controller, which copies only the tasks in use (for
/// controllers with memory), and the memoryless case, where one scratch
/// controller steps every row as it is: `rows_1000` is 1000 robots scattered
/// over the scene as `benches/python/compare.py` scatters them (about a tenth
/// in the detection zone): `step_many`'s memoryless loop, rows whose branches
/// the predictor cannot learn. (Inlined differently in this binary than in the
/// Python module: compare it with itself across changes, not with `step_many`.)
fn batch(c: &mut Criterion) {
    type Planar = Controller<f64, Builtin<f64, 2, 64>, 2, 64>;
    let mut group = c.benchmark_group("batch");
    let paper = nsb::paper::controller::<f64>(Scheme::Nsb);
    let mut template = Planar::new(Scheme::Nsb).with_speed_limit(5.0).unwrap();
    for slot in paper.slots() {
        let task: Builtin<f64, 2, 64> = match slot.task {
            Builtin::Obstacle(o) => o.to_capacity().unwrap().into(),
            Builtin::Goal(g) => g.into(),
            _ => unreachable!("the paper has an obstacle and a goal"),
        };
        template.push_tuned(task, *slot.tuning()).unwrap();
    }
    assert!(template.is_memoryless());
    let p = common::inside::<f64>();
    group.bench_function("clone_step", |b| {
        b.iter(|| black_box(&template).clone().step(black_box(&p)));
    });
    let mut scratch = template.clone();
    group.bench_function("clone_from_step", |b| {
        b.iter(|| {
            scratch.clone_from(black_box(&template));
            scratch.step(black_box(&p))
        });
    });
    // A fixed pseudo-random scatter over [0, 40] × [-15, 5] cm (a 64-bit LCG).
    let mut state = 5_u64;
    let mut uniform = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1_u64 << 53) as f64
    };
    let rows: Vec<Vector2<f64>> = (0..1000)
        .map(|_| Vector2::new(40.0 * uniform(), 20.0 * uniform() - 15.0))
        .collect();
    let mut scratch = template.clone();
    group.bench_function("rows_1000", |b| {
        b.iter(|| {
            for p in black_box(&rows) {
                black_box(scratch.step(p));
            }
        });
    });
    group.finish();
}

criterion_group!(benches, linalg, tasks, combine, batch);
criterion_main!(benches);
