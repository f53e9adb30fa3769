//! The same swarm gives the same bits whatever the number of threads.

use nsb_swarm::{Model, Swarm, SwarmOptions, layout};

/// `f` run in a pool of `threads` threads.
fn on<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(f)
}

/// Everything a run of `steps` publishes, bit for bit.
fn fingerprint(options: SwarmOptions, threads: usize, steps: usize) -> (Vec<u64>, String) {
    on(threads, || {
        // Two circles of 40 (80 robots: two work chunks per step).
        let (starts, goals) = layout::tiled_circles(2, 40, 8.0, 20.0);
        let mut s = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, options).unwrap();
        let report = s.run(steps);
        let mut bits: Vec<u64> = s.positions_flat().iter().map(|x| x.to_bits()).collect();
        bits.extend(s.velocities_flat().iter().map(|x| x.to_bits()));
        (bits, format!("{report:?} {:?}", s.outcomes()))
    })
}

#[test]
fn one_and_two_threads_agree_bit_for_bit() {
    let unicycle = SwarmOptions {
        model: Model::Unicycle {
            look_ahead: 0.04,
            wheel_base: 0.3,
            max_wheel_speed: None,
        },
        ..SwarmOptions::default()
    };
    for options in [SwarmOptions::default(), unicycle] {
        let one = fingerprint(options.clone(), 1, 200);
        let two = fingerprint(options, 2, 200);
        assert!(one.0 == two.0, "positions or velocities differ");
        assert_eq!(one.1, two.1);
        // Not vacuous: the robots moved and met.
        assert!(one.1.contains("closest: Some"), "{}", one.1);
    }
}

#[test]
fn robots_that_arrive_and_give_way_agree_bit_for_bit_too() {
    // To the end of the swap, where arrived robots yield to late ones.
    let one = fingerprint(SwarmOptions::default(), 1, 3000);
    let two = fingerprint(SwarmOptions::default(), 2, 3000);
    assert!(one.0 == two.0, "positions or velocities differ");
    assert_eq!(one.1, two.1);
    assert!(one.1.contains("reached: 80"), "{}", one.1);
}

/// From 16 384 robots the publishing and the index's sort are split over
/// the threads too (in blocks of 4 096 entries): the same bits.
#[test]
fn a_swarm_published_on_the_threads_agrees_too() {
    let run = |threads: usize| {
        on(threads, || {
            // 66 classic circles, 16 500 robots 5 m apart along their
            // rings, 0.5 m a step in cells of about 7.6 m: robots change
            // cells, so entries move within and across the index's blocks.
            let (starts, goals) = layout::tiled_circles(66, 250, 200.0, 450.0);
            let keys = layout::tiled_keys(66, 250);
            let options = SwarmOptions {
                neighbours: 10,
                jitter_keys: Some(keys),
                ..SwarmOptions::default()
            };
            let mut s = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options).unwrap();
            for _ in 0..25 {
                s.step();
            }
            let bits: Vec<u64> = s.positions_flat().iter().map(|x| x.to_bits()).collect();
            (bits, format!("{:?}", s.report()))
        })
    };
    let (one, two) = (run(1), run(2));
    assert!(one.0 == two.0, "positions differ");
    assert_eq!(one.1, two.1);
}

/// A loop of steps goes to the pool's workers when the swarm steps on
/// threads (`Swarm::on_workers`, as `run` steps), and stays on the caller
/// when the swarm is serial.
#[test]
fn a_run_from_outside_the_pool_steps_on_a_worker() {
    // Two threads if this test is the first to touch the global pool.
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build_global();
    let mut s = Swarm::new(
        &[[0.0, 0.0], [4.0, 0.0]],
        &[[4.0, 0.0], [0.0, 0.0]],
        0.4,
        1.0,
        0.1,
        SwarmOptions::default(),
    )
    .unwrap();
    assert_eq!(rayon::current_thread_index(), None, "the test's own thread");
    let (on_threads, worker) = s.on_workers(|s| {
        assert!(s.step());
        (
            rayon::current_num_threads() > 1,
            rayon::current_thread_index(),
        )
    });
    assert_eq!(worker.is_some(), on_threads);
    s.set_serial(true);
    assert_eq!(s.on_workers(|_| rayon::current_thread_index()), None);
    assert_eq!(s.steps(), 1);
}
