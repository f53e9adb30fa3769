//! What a valid scenario says that is almost certainly not what its author
//! meant: reported, not refused, so that front ends can print it.

use std::fmt;

/// A warning about a valid scenario. `Display` gives it on one line, placed
/// as errors are: `<file>:<line>:<col>: <field>: <message>`.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::Scenario;
/// let text = "[robot]\nstart = [0.0, 0.0]\n\
///     [[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n\
///     [[tasks]]\nkind = \"obstacle\"\ncentre = [20.0, -5.0]\nd = 8.0\nthr = 10.0\n";
/// let s = Scenario::from_toml_str(text, "w.toml").unwrap();
/// assert_eq!(
///     s.warnings()[0].to_string(),
///     "w.toml:4:8: tasks[0]: task `goal` has full rank (its null space is {0}): \
///      under NSB the 1 task below it is ignored; list it last"
/// );
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    pub(super) origin: String,
    pub(super) position: (usize, usize),
    pub(super) field: String,
    pub(super) message: String,
}

impl Warning {
    /// The 1-based line and column the warning is about.
    pub fn position(&self) -> (usize, usize) {
        self.position
    }

    /// The dotted path of what the warning is about, e.g. `tasks[0]`.
    pub fn field(&self) -> &str {
        &self.field
    }

    /// What is likely wrong, and what to do.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (line, col) = self.position;
        write!(
            f,
            "{}:{line}:{col}: {}: {}",
            self.origin, self.field, self.message
        )
    }
}
