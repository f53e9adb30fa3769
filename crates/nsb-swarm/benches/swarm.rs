//! Agent-steps per second of the swarm engine on the RVO2 "Circle"
//! benchmark (250 robots on a 200 m circle to the antipodes, Δt 0.25 s,
//! radius 1.5 m, max speed 2 m/s, at most 10 neighbours), on tiled copies of
//! it 450 m apart (the same work per robot at every size) and on one big
//! crowd (a single circle whose radius grows with n, neighbours as far apart
//! as in the classic one), on 1 and 2 threads.
//!
//! nsb runs with its default detection gap `thr = d + 3 V Δt` (3 m here):
//! the damper cannot act beyond `d + 2V/λ` (2.5 m), so farther neighbours
//! only cost time. The `rvo2-thr` group repeats the classic circle with
//! RVO2's 15 m neighbour distance (a 12 m gap), the setting of earlier tables.
//!
//! Each sample steps a copy of the swarm taken at step 300, when every robot
//! is still running (the classic rings are about to crowd; the big crowd is
//! still sparse), for a window of steps; criterion's throughput is then
//! robot-steps per second. The full-run average (fewer robots running near
//! the end) is what the `circle` example prints.

use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nsb_swarm::{Swarm, SwarmOptions, layout};

/// The swarm on `starts`/`goals`, advanced to step 300.
fn snapshot(
    starts: &[[f64; 2]],
    goals: &[[f64; 2]],
    detection: Option<f64>,
    jitter_keys: Option<Vec<u64>>,
) -> Swarm {
    let options = SwarmOptions {
        neighbours: 10,
        detection,
        jitter_keys,
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(starts, goals, 1.5, 2.0, 0.25, options).expect("valid benchmark");
    for _ in 0..300 {
        s.step();
    }
    s
}

/// Times `start` over a window of steps on 1 and 2 threads.
fn race(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    start: &Swarm,
) {
    let robots = start.len();
    let window = (20_000 / robots).clamp(2, 40);
    group.throughput(Throughput::Elements((robots * window) as u64));
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        group.bench_function(
            BenchmarkId::new(format!("threads-{threads}"), robots),
            |b| {
                b.iter_batched(
                    || start.clone(),
                    |mut s| {
                        pool.install(|| {
                            for _ in 0..window {
                                s.step();
                            }
                        });
                        black_box(s)
                    },
                    BatchSize::LargeInput,
                )
            },
        );
    }
}

fn circle(c: &mut Criterion) {
    let mut group = c.benchmark_group("circle");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500));
    for copies in [1usize, 4, 16, 64, 256] {
        let (starts, goals) = layout::tiled_circles(copies, 250, 200.0, 450.0);
        let keys = Some(layout::tiled_keys(copies, 250));
        race(&mut group, &snapshot(&starts, &goals, None, keys));
    }
    group.finish();
}

fn crowd(c: &mut Criterion) {
    let mut group = c.benchmark_group("crowd");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500));
    for n in [1000usize, 4000, 16_000, 64_000] {
        let (starts, goals) = layout::crowd(n, TAU * 200.0 / 250.0, [0.0, 0.0]);
        race(&mut group, &snapshot(&starts, &goals, None, None));
    }
    group.finish();
}

fn rvo2_thr(c: &mut Criterion) {
    let mut group = c.benchmark_group("rvo2-thr");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500));
    let (starts, goals) = layout::circle(250, 200.0, [0.0, 0.0]);
    // RVO2's 10 neighbours within 15 m (centre to centre): a detection gap of 12 m.
    race(
        &mut group,
        &snapshot(&starts, &goals, Some(15.0 - 3.0), None),
    );
    group.finish();
}

criterion_group!(benches, circle, crowd, rvo2_thr);
criterion_main!(benches);
