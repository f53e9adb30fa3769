//! The paper's scenario (section IV) in `f32` under LCS, MSC and NSB, each run
//! summed up in one line of fixed capacity, with no allocator.
//!
//! This is the one computation the Cortex-M firmware (`examples/firmware`)
//! prints and its host check (`tests/firmware.rs`) recomputes: both call
//! [`run_with`] and [`Outcome::line`], so the firmware's output and the host's
//! can be compared byte for byte. The comparison is only meaningful when both
//! sides use the same math, hence the `libm-force` feature, which makes
//! nsb-core (through nalgebra) use libm even where std is linked.
//!
//! # Example
//! ```
//! use nsb_firmware_report::{run, SCHEMES};
//! for scheme in SCHEMES {
//!     let outcome = run(scheme);
//!     assert!(outcome.reached_goal);
//!     assert!(outcome.line().starts_with(scheme.name()));
//! }
//! ```
#![no_std]
#![deny(missing_docs)]

use core::fmt::{self, Write};

use nsb_core::Scheme;
use nsb_core::paper;
use nsb_core::prelude::{Builtin, Holonomic, Robot, Simulation};

/// The schemes the paper compares, in its order.
pub const SCHEMES: [Scheme; 3] = [Scheme::Lcs, Scheme::Msc, Scheme::Nsb];

/// Bytes a [`Line`] holds: enough for the longest line any outcome can give
/// (a 10-byte scheme name, a 20-digit step count and four `f32`s of at most
/// 48 characters each in `Display` form), checked by this crate's tests.
pub const LINE_CAPACITY: usize = 320;

/// One report line, formatted without allocation.
pub type Line = heapless::String<LINE_CAPACITY>;

/// The paper's simulation in `f32`, as [`paper::simulation`] builds it.
pub type PaperSimulation = Simulation<f32, Builtin<f32, 2>, Holonomic<f32, 2>, 2, 2>;

/// What one run ended with: the figures a report line shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// The coordination scheme of the run.
    pub scheme: Scheme,
    /// Control steps taken.
    pub steps: usize,
    /// Whether the goal was reached within the paper's tolerance.
    pub reached_goal: bool,
    /// The robot's final position `p`, cm.
    pub position: [f32; 2],
    /// The smallest clearance σ1 (eq. 10) seen during the run, cm.
    pub min_clearance: Option<f32>,
}

/// Runs the paper's scenario under `scheme`, taking each step through `step`,
/// which must step the simulation once and say whether it moved
/// (`sim.step().is_some()`); the firmware wraps that call in its
/// instruction-count markers.
pub fn run_with(scheme: Scheme, mut step: impl FnMut(&mut PaperSimulation) -> bool) -> Outcome {
    let mut sim = paper::simulation::<f32>(scheme);
    while step(&mut sim) {}
    let p = sim.robot().position();
    let summary = sim.summary();
    Outcome {
        scheme,
        steps: summary.steps(),
        reached_goal: summary.reached_goal(),
        position: [p[0], p[1]],
        min_clearance: summary.min_clearance_any(),
    }
}

/// Runs the paper's scenario under `scheme` to the end.
pub fn run(scheme: Scheme) -> Outcome {
    run_with(scheme, |sim| sim.step().is_some())
}

/// The report lines of all [`SCHEMES`], in order.
pub fn lines() -> [Line; 3] {
    SCHEMES.map(|scheme| run(scheme).line())
}

impl Outcome {
    /// The report line: scheme, steps, whether the goal was reached, the final
    /// position and its raw IEEE-754 bits, the minimum clearance and its bits.
    ///
    /// ```text
    /// nsb steps=201 goal=yes p=[39.5,-2.9] p_bits=[421e0000,c039999a] min_clearance=7.7 min_clearance_bits=40f66666
    /// ```
    pub fn line(&self) -> Line {
        let mut line = Line::new();
        match write!(line, "{self}") {
            Ok(()) => line,
            Err(_) => unreachable!("LINE_CAPACITY holds the longest possible line"),
        }
    }
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y] = self.position;
        write!(
            f,
            "{} steps={} goal={} p=[{x},{y}] p_bits=[{:08x},{:08x}]",
            self.scheme,
            self.steps,
            if self.reached_goal { "yes" } else { "no" },
            x.to_bits(),
            y.to_bits(),
        )?;
        match self.min_clearance {
            Some(c) => write!(
                f,
                " min_clearance={c} min_clearance_bits={:08x}",
                c.to_bits()
            ),
            None => f.write_str(" min_clearance=none"),
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::string::ToString;

    use super::*;

    #[test]
    fn the_longest_possible_line_fits() {
        // The longest `Display` of an f32 is the smallest negative subnormal.
        let longest = -f32::from_bits(1);
        let outcome = Outcome {
            scheme: Scheme::NsbStrict,
            steps: usize::MAX,
            reached_goal: false,
            position: [longest, longest],
            min_clearance: Some(longest),
        };
        let full = outcome.to_string();
        assert!(
            full.len() <= LINE_CAPACITY,
            "{} > {LINE_CAPACITY}",
            full.len()
        );
        assert_eq!(outcome.line().as_str(), full);
    }

    #[test]
    fn f32_runs_track_the_f64_ones() {
        // An independent reference: the same scenario in double precision.
        for scheme in SCHEMES {
            let single = run(scheme);
            let double = paper::run::<f64>(scheme);
            assert_eq!(single.steps, double.steps(), "{scheme}");
            assert_eq!(single.reached_goal, double.reached_goal(), "{scheme}");
            let gap = (f64::from(single.min_clearance.unwrap())
                - double.min_clearance_any().unwrap())
            .abs();
            assert!(gap < 1e-3, "{scheme}: min clearance differs by {gap}");
        }
    }

    #[test]
    fn a_line_shows_the_raw_bits() {
        let outcome = Outcome {
            scheme: Scheme::Nsb,
            steps: 3,
            reached_goal: true,
            position: [1.5, -2.0],
            min_clearance: None,
        };
        assert_eq!(
            outcome.line().as_str(),
            "nsb steps=3 goal=yes p=[1.5,-2] p_bits=[3fc00000,c0000000] min_clearance=none"
        );
    }
}
