//! nsb-core on a Cortex-M4F: the paper's scenario (section IV) in `f32` under
//! LCS, MSC and NSB, one report line per scheme over semihosting, then exit.
//!
//! Runs on QEMU's `mps2-an386` (`cargo run --release` here; the runner is in
//! `.cargo/config.toml`). The report lines come from `nsb-firmware-report`,
//! the same code the host check (`report/tests/firmware.rs`) runs, so the two
//! outputs can be compared byte for byte. Lines starting with `#` are extra
//! measurements (stack use, the square-root self-check), not compared.
//!
//! Given the word `count` on its command line (`qemu-system-arm … -append
//! count`, as `count-instructions.sh` does), the same image runs only the
//! scenario between its instruction-count markers: no stack probe and no
//! self-check, whose millions of instructions would only lengthen the trace.
//!
//! The exit status is 0 on success and 1 on any failure (a panic included).
#![no_std]
#![no_main]

mod cmdline;
mod marker;
mod sqrt_check;
mod stack;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use nsb_core::nalgebra::Vector2;
use nsb_core::paper::{self, PaperController};
use nsb_core::sim::Sample;
use nsb_firmware_report::{PaperSimulation, SCHEMES, run_with};

/// The deepest stack use seen so far, bytes.
#[derive(Default)]
struct Deepest {
    sim: usize,
    control: usize,
}

// The two calls measured, kept out of line so that their whole frames are
// below the stack probe and their call overhead is in the count, as for a
// firmware that calls into the library from its control loop.

#[inline(never)]
fn sim_step(sim: &mut PaperSimulation) -> Option<Sample<f32, 2>> {
    sim.step()
}

#[inline(never)]
fn control_step(control: &mut PaperController<f32>, p: &Vector2<f32>) -> Vector2<f32> {
    control.step(p)
}

/// Runs `f`, through the stack probe when `measure` is set.
fn probe<R>(measure: bool, deepest: &mut usize, f: impl FnOnce() -> R) -> R {
    if !measure {
        return f();
    }
    let (r, used) = stack::measure(f);
    *deepest = (*deepest).max(used);
    r
}

#[entry]
fn main() -> ! {
    let measure = !cmdline::has_word("count");
    if !measure {
        hprintln!("# mode: count (no stack probe, no self-check)");
    }
    marker::calibrate();
    for scheme in SCHEMES {
        marker::nsb_mark_scheme();
        // A second controller fed the positions the simulation's own one saw:
        // it isolates the control law (`Controller::step`) for counting, and
        // must command exactly what the simulation's controller commanded.
        let mut control = paper::controller::<f32>(scheme);
        let mut deepest = Deepest::default();
        let outcome = run_with(scheme, |sim| {
            let sample = probe(measure, &mut deepest.sim, || {
                marker::nsb_mark_sim_begin();
                let sample = sim_step(sim);
                marker::nsb_mark_sim_end();
                sample
            });
            let Some(sample) = sample else {
                return false;
            };
            let v = probe(measure, &mut deepest.control, || {
                marker::nsb_mark_control_begin();
                let v = control_step(&mut control, &sample.position);
                marker::nsb_mark_control_end();
                v
            });
            assert!(
                v.iter()
                    .zip(sample.command.iter())
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "{scheme}: the second controller disagrees at k = {}",
                sample.k
            );
            true
        });
        hprintln!("{}", outcome.line());
        if measure {
            hprintln!(
                "# {scheme} stack: Simulation::step {} B, Controller::step {} B",
                deepest.sim,
                deepest.control
            );
        }
        if !outcome.reached_goal {
            hprintln!("# {scheme}: the goal was not reached");
            fail();
        }
    }
    if measure {
        sqrt_self_check();
    }
    exit(debug::EXIT_SUCCESS)
}

fn sqrt_self_check() {
    if cfg!(feature = "hw-sqrt") {
        match sqrt_check::check() {
            Ok(n) => hprintln!("# sqrt: vsqrt.f32 == libm sqrtf on {n} inputs"),
            Err(x) => {
                hprintln!(
                    "# sqrt: vsqrt.f32 != libm sqrtf at {x:e} ({:08x})",
                    x.to_bits()
                );
                fail();
            }
        }
    } else {
        hprintln!("# sqrt: libm sqrtf (hw-sqrt off)");
    }
}

/// Exits QEMU with failure.
fn fail() -> ! {
    exit(debug::EXIT_FAILURE)
}

/// Ends the program with `status`: QEMU exits with 0 or 1. Without a host
/// that takes the semihosting call, the core sleeps.
fn exit(status: debug::ExitStatus) -> ! {
    debug::exit(status);
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("# panic: {}", info);
    fail()
}
