//! Why a swarm was refused: which parameter (or which robot's), and why.

use std::fmt;

/// A swarm that cannot be built as asked.
///
/// # Example
/// ```
/// use nsb_swarm::{Swarm, SwarmError, SwarmOptions};
/// let err = Swarm::new(&[[0.0, 0.0]], &[[1.0, 0.0], [2.0, 0.0]], 0.5, 1.0, 0.1,
///                      SwarmOptions::default()).unwrap_err();
/// assert_eq!(err, SwarmError::Length { what: "goals", expected: 1, got: 2 });
/// assert_eq!(err.to_string(), "`goals` has 2 entries; expected 1 (one per robot)");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SwarmError {
    /// A per-robot array has the wrong length.
    Length {
        /// The argument: `goals`, `radii`, `max_speeds` or `jitter_keys`.
        what: &'static str,
        /// One per robot.
        expected: usize,
        /// What was given.
        got: usize,
    },
    /// One robot's value was refused by nsb-core's checks.
    Robot {
        /// The robot's index.
        index: usize,
        /// The argument: `starts`, `goals`, `radii` or `max_speeds`.
        what: &'static str,
        /// The core's reason.
        error: nsb_core::Error,
    },
    /// A static obstacle (`obstacles[index]`) has a coordinate or radius out of range.
    Obstacle {
        /// Its index in the options' list.
        index: usize,
        /// The core's reason.
        error: nsb_core::Error,
    },
    /// There is no robot `index`.
    NoRobot {
        /// The index asked for.
        index: usize,
        /// How many robots there are.
        robots: usize,
    },
    /// A swarm-wide parameter was refused by nsb-core's checks.
    Core {
        /// The [`SwarmOptions`](crate::SwarmOptions) field (or `dt`).
        what: &'static str,
        /// The core's reason.
        error: nsb_core::Error,
    },
    /// More robots or obstacles than the engine's 32-bit indices hold.
    TooMany {
        /// The argument: `starts` or `obstacles`.
        what: &'static str,
        /// How many were given.
        got: usize,
        /// The most there may be.
        most: usize,
    },
    /// A swarm-wide parameter is out of the range the engine needs.
    Option {
        /// The [`SwarmOptions`](crate::SwarmOptions) field.
        what: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

impl fmt::Display for SwarmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SwarmError::Length {
                what,
                expected,
                got,
            } => write!(
                f,
                "`{what}` has {got} entries; expected {expected} (one per robot)"
            ),
            SwarmError::Robot { index, what, error } => {
                write!(f, "robot {index}, `{what}`: {error}")
            }
            SwarmError::Obstacle { index, error } => write!(f, "`obstacles[{index}]`: {error}"),
            SwarmError::NoRobot { index, robots } => {
                write!(f, "there is no robot {index}; the swarm has {robots}")
            }
            SwarmError::Core { what, error } => write!(f, "`{what}`: {error}"),
            SwarmError::TooMany { what, got, most } => write!(
                f,
                "`{what}` has {got} entries; the engine indexes at most {most}"
            ),
            SwarmError::Option {
                what,
                value,
                expected,
            } => write!(
                f,
                "`{what}` = {} is out of range; it must be {expected}",
                nsb_core::error::Number(*value)
            ),
        }
    }
}

impl std::error::Error for SwarmError {}

#[cfg(test)]
mod tests {
    use super::SwarmError;

    /// Too many robots for the 32-bit indices cannot be built in a test
    /// (64 GB of starts), so only the message is checked.
    #[test]
    fn too_many_names_the_argument_and_the_limit() {
        let e = SwarmError::TooMany {
            what: "starts",
            got: 70_000,
            most: 65_535,
        };
        assert_eq!(
            e.to_string(),
            "`starts` has 70000 entries; the engine indexes at most 65535"
        );
    }
}
