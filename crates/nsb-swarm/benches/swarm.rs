//! Agent-steps per second of the swarm engine on the RVO2 "Circle"
//! benchmark (250 robots on a 200 m circle to the antipodes, Δt 0.25 s,
//! radius 1.5 m, max speed 2 m/s, at most 10 neighbours), and on tiled copies
//! of it 450 m apart (the same work per robot at every size), on 1 and 2 threads.
//!
//! Each sample steps a copy of the swarm taken at step 300, when every robot
//! is still running and the rings are about to crowd, for a window of steps;
//! criterion's throughput is then robot-steps per second. The full-run
//! average (fewer robots running near the end) is what the `circle` example prints.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nsb_swarm::{Swarm, SwarmOptions, layout};

/// The swarm of `copies` circles, advanced to step 300.
fn snapshot(copies: usize) -> Swarm {
    let (starts, goals) = layout::tiled_circles(copies, 250, 200.0, 450.0);
    // RVO2's 10 neighbours within 15 m (centre to centre): a detection gap of 12 m.
    let options = SwarmOptions {
        neighbours: 10,
        detection: Some(15.0 - 3.0),
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options).expect("valid benchmark");
    for _ in 0..300 {
        s.step();
    }
    s
}

fn circle(c: &mut Criterion) {
    let mut group = c.benchmark_group("circle");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500));
    for copies in [1usize, 4, 16, 64, 256] {
        let robots = 250 * copies;
        let window = (20_000 / robots).clamp(2, 40);
        let start = snapshot(copies);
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
    group.finish();
}

criterion_group!(benches, circle);
criterion_main!(benches);
