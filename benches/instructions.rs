//! Instructions per control step, counted by callgrind: the noise-free
//! companion of the criterion timings on a shared machine.
//!
//! Not a criterion bench: `benches/count.py` runs this binary under
//! `valgrind --tool=callgrind --toggle-collect=...run_steps...` once per case
//! and divides the instructions counted inside `run_steps` by the steps taken.
//! Run directly it steps every case (or those whose name contains the first
//! argument) and prints one line per case; `--test` (from `make bench-test`)
//! takes a few steps only.

mod common;

use std::hint::black_box;

use nsb::nalgebra::{SVector, Vector2};
use nsb::prelude::*;
use nsb::{Real, paper};

/// The steps each case takes; the count is divided by it.
const STEPS: usize = 10_000;

/// Steps `controller` `n` times at `p`. Never inlined, so callgrind can
/// count exactly the instructions spent in here.
#[inline(never)]
fn run_steps<T: Real, const CAP: usize>(
    controller: &mut Controller<T, Builtin<T, 2>, 2, CAP>,
    p: &SVector<T, 2>,
    n: usize,
) {
    for _ in 0..n {
        black_box(controller.step(black_box(p)));
    }
}

/// The paper's controller (`paper::controller`) with the growth benches'
/// capacity, so that the binary holds one controller type per scalar and the
/// compiler inlines as it does in a program with one controller (the CLI, the
/// Python module, the criterion benches): with two types its inliner treats
/// the tasks' shared code differently and the counts no longer match them.
fn paper_controller<T: Real>(
    scheme: Scheme,
) -> Controller<T, Builtin<T, 2>, 2, { common::GROWTH_CAP }> {
    let paper = paper::controller::<T>(scheme);
    let limit = paper
        .speed_limit()
        .expect("the paper saturates the command");
    let mut c = Controller::new(scheme).with_speed_limit(limit).unwrap();
    for slot in paper.slots() {
        c.push_tuned(slot.task, *slot.tuning()).unwrap();
    }
    c
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let test = args.iter().any(|a| a == "--test");
    let filter = args.iter().find(|a| !a.starts_with("--")).cloned();
    let n = if test { 10 } else { STEPS };
    let wanted = |name: &str| filter.as_deref().is_none_or(|f| name == f);
    for scheme in Scheme::ALL {
        for (place, p) in [("outside", common::outside()), ("inside", common::inside())] {
            let name = format!("step/{}_f64/{place}", scheme.name());
            if wanted(&name) {
                run_steps(&mut paper_controller::<f64>(scheme), &p, n);
                println!("{name} {n}");
            }
            let name = format!("step/{}_f32/{place}", scheme.name());
            if wanted(&name) {
                let p32: SVector<f32, 2> = if place == "inside" {
                    common::inside()
                } else {
                    common::outside()
                };
                run_steps(&mut paper_controller::<f32>(scheme), &p32, n);
                println!("{name} {n}");
            }
        }
    }
    for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
        for k in common::GROWTH_COUNTS {
            let name = format!("growth_{}/{k}", scheme.name());
            if wanted(&name) {
                run_steps(&mut common::growth(scheme, k), &Vector2::new(0.0, 0.0), n);
                println!("{name} {n}");
            }
        }
    }
}
