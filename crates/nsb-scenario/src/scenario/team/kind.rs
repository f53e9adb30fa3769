//! The kinds of a team's `[[tasks]]` entries and their names.
//!
//! nsb-core's [`nsb_core::task::team::Team`] names no kinds: an entry of the
//! format is not always one core task (an `obstacle` entry is one
//! [`RobotObstacle`](nsb_core::task::team::RobotObstacle) per robot, a
//! `keep_apart` entry one [`KeepApart`](nsb_core::task::team::KeepApart) per
//! pair), so the format owns this table, beside the enum it names.

use std::fmt;
use std::str::FromStr;

use nsb_core::error::UnknownName;

/// What a team's `kind = "..."` names.
///
/// # Example
/// ```
/// use nsb_scenario::team::TeamTaskKind;
/// assert_eq!("keep_apart".parse::<TeamTaskKind>(), Ok(TeamTaskKind::KeepApart));
/// let err = "goal".parse::<TeamTaskKind>().unwrap_err();
/// assert_eq!(
///     err.given("goal").to_string(),
///     "unknown team task kind `goal`; expected one of barycenter, formation, keep_apart, obstacle, spread"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum TeamTaskKind {
    /// The team's barycenter to a goal ([`nsb_core::task::team::Barycenter`]).
    Barycenter,
    /// A rigid formation ([`nsb_core::task::team::Formation`]).
    Formation,
    /// Pairs of robots keep their distance ([`nsb_core::task::team::KeepApart`]).
    KeepApart,
    /// Every robot avoids an obstacle ([`nsb_core::task::team::RobotObstacle`]).
    Obstacle,
    /// The team's spread about its barycenter ([`nsb_core::task::team::Spread`]).
    Spread,
}

impl TeamTaskKind {
    /// Every kind, in the order the docs list them.
    pub const ALL: [TeamTaskKind; 5] = [
        TeamTaskKind::Barycenter,
        TeamTaskKind::Formation,
        TeamTaskKind::KeepApart,
        TeamTaskKind::Obstacle,
        TeamTaskKind::Spread,
    ];

    /// The accepted names, as [`UnknownName::expected`] lists them (checked
    /// against [`TeamTaskKind::ALL`] by a test).
    const EXPECTED: &'static str = "barycenter, formation, keep_apart, obstacle, spread";

    /// The kind's name in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            TeamTaskKind::Barycenter => "barycenter",
            TeamTaskKind::Formation => "formation",
            TeamTaskKind::KeepApart => "keep_apart",
            TeamTaskKind::Obstacle => "obstacle",
            TeamTaskKind::Spread => "spread",
        }
    }
}

impl fmt::Display for TeamTaskKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TeamTaskKind {
    type Err = UnknownName;

    fn from_str(s: &str) -> Result<Self, UnknownName> {
        TeamTaskKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or(UnknownName {
                what: "team task kind",
                expected: TeamTaskKind::EXPECTED,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_expected_names_are_every_name_in_order() {
        let names: Vec<&str> = TeamTaskKind::ALL.iter().map(|k| k.name()).collect();
        assert_eq!(TeamTaskKind::EXPECTED, names.join(", "));
        for k in TeamTaskKind::ALL {
            assert_eq!(k.name().parse::<TeamTaskKind>(), Ok(k));
        }
    }
}
