//! Tiled copies of one circle swap run alike when the layout keys the speed
//! jitter by the index within each copy (`layout::tiled_keys`).

use nsb_swarm::{Swarm, SwarmError, SwarmOptions, layout};

const COPIES: usize = 4;
const N: usize = 40;
const SHIFT: f64 = 64.0;

/// Copy c of a row of circle swaps is centred at `(2560 + 64 c, 2560)`: every
/// coordinate of every copy stays in [2048, 4096), where doubles are evenly
/// spaced and a shift by a whole number is exact, so copies can agree bit for
/// bit. (Around the origin, as copy 0 of `layout::tiled_circles`, the copies
/// round differently in the last bits, and the circle swap's jam makes that
/// a different run within a few hundred steps.)
fn row() -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let (mut starts, mut goals) = (Vec::new(), Vec::new());
    for c in 0..COPIES {
        let (s, g) = layout::circle(N, 8.0, [2560.0 + SHIFT * c as f64, 2560.0]);
        starts.extend(s);
        goals.extend(g);
    }
    (starts, goals)
}

/// How many copies (after copy 0) have copy 0's positions, shifted, bit for
/// bit, after `steps` steps; and whether the robots moved and met.
fn alike(keys: Option<Vec<u64>>, steps: usize) -> (usize, bool) {
    let (starts, goals) = row();
    let options = SwarmOptions {
        jitter_keys: keys,
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, options).unwrap();
    for _ in 0..steps {
        s.step();
    }
    let p = s.positions();
    let same = (1..COPIES)
        .filter(|&c| {
            (0..N).all(|k| {
                let (a, b) = (p[k], p[c * N + k]);
                (b[0] - SHIFT * c as f64).to_bits() == a[0].to_bits()
                    && b[1].to_bits() == a[1].to_bits()
            })
        })
        .count();
    let met = s.contacts().closest.is_some() && p[0] != starts[0];
    (same, met)
}

#[test]
fn copies_keyed_by_index_in_copy_run_alike() {
    // 300 steps: past the crush at the centre (the closest pair comes near step 120).
    let (same, met) = alike(Some(layout::tiled_keys(COPIES, N)), 300);
    assert!(met, "the robots did not move or meet");
    assert_eq!(same, COPIES - 1, "keyed copies differ from copy 0");
}

#[test]
fn copies_keyed_by_global_index_do_not() {
    // The default, so the test above is not vacuous.
    let (same, _) = alike(None, 300);
    assert_eq!(same, 0, "unkeyed copies ran alike");
}

#[test]
fn jitter_keys_need_one_per_robot() {
    let (starts, goals) = row();
    let options = SwarmOptions {
        jitter_keys: Some(vec![0; 3]),
        ..SwarmOptions::default()
    };
    let err = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, options).unwrap_err();
    assert_eq!(
        err,
        SwarmError::Length {
            what: "jitter_keys",
            expected: COPIES * N,
            got: 3
        }
    );
}
