//! The resources a scenario may ask for, checked when it is read so that a
//! typo in `duration` or `dt` is refused up front instead of exhausting
//! memory: the program honours every limit it lets pass.

/// Default [`Limits::max_records`]: 5 M, so that a run at the limit stays
/// well under 2 GB and 30 s.
///
/// A run keeps every step in memory (a [`crate::trace::Trace`] row with a
/// [`crate::trace::TaskRow`] per task) and `nsb run` renders all its CSV and
/// SVG text before writing anything, so memory grows with the records of all
/// schemes together. Measured with `nsb run --release` (CSV, JSON and every
/// plot) at exactly 5 M records on a 2-core machine shared with other jobs:
/// peak memory 1.15–1.28 GB, CPU time 4.2–6.7 s (wall clock 6.5–16.5 s), that
/// is 230–255 bytes and 0.8–1.3 µs per record, alike for one goal over 2.5 M
/// steps (holonomic or unicycle, one scheme), a goal and an obstacle over
/// 556 k steps and 3 schemes, and 11 tasks over 104 k steps and 4 schemes.
/// The former limit, 2e7 records without counting schemes, let a scenario
/// pass `nsb check` that then took 112 s and 13 GB.
pub const DEFAULT_MAX_RECORDS: u64 = 5_000_000;

/// Bounds on what a scenario may ask of the program.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::{Limits, Scenario};
/// let text = "[robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\n";
/// // 1200 steps × (1 task + 1) × 3 schemes = 7200 records.
/// assert!(Scenario::from_toml_str(text, "<string>").is_ok());
/// let small = Limits::default().with_max_records(1000);
/// let err = Scenario::from_toml_str_with(text, "<string>", &small).unwrap_err();
/// assert!(err.to_string().contains("more than the limit of 1000"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct Limits {
    /// The most task values all the scheme runs of a scenario may record
    /// together: ⌈duration / dt⌉ steps × (tasks + 1) × schemes listed.
    pub max_records: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_records: DEFAULT_MAX_RECORDS,
        }
    }
}

impl Limits {
    /// These limits with [`Limits::max_records`] set to `max_records`.
    pub fn with_max_records(self, max_records: u64) -> Self {
        Self { max_records }
    }
}
