//! The robot models a scenario can drive, and their names.

use std::fmt;
use std::str::FromStr;

use nsb_core::error::UnknownName;

/// The robot model of a scenario.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[non_exhaustive]
pub enum Model {
    /// The paper's holonomic point robot, `ṗ = v` (section III).
    #[default]
    Holonomic,
    /// A differential-drive robot steered through a look-ahead point
    /// ([`nsb_core::robot::Unicycle`]); `start` is that point.
    Unicycle(UnicycleSpec),
}

/// The parameters of a [`Model::Unicycle`] robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnicycleSpec {
    /// Initial heading φ, rad (0: facing +x).
    pub heading: f64,
    /// Look-ahead distance `b > 0` of the controlled point ahead of the axle, cm.
    pub look_ahead: f64,
    /// Wheel base (track width) `L > 0`, cm.
    pub wheel_base: f64,
    /// Each wheel's ground-speed limit, cm/s, if any.
    pub max_wheel_speed: Option<f64>,
}

/// Which [`Model`], without its parameters: what `model = "..."` names.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::ModelKind;
/// assert_eq!("unicycle".parse::<ModelKind>(), Ok(ModelKind::Unicycle));
/// let err = "tracked".parse::<ModelKind>().unwrap_err();
/// assert_eq!(
///     err.given("tracked").to_string(),
///     "unknown robot model `tracked`; expected one of holonomic, unicycle"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ModelKind {
    /// [`Model::Holonomic`].
    Holonomic,
    /// [`Model::Unicycle`].
    Unicycle,
}

impl ModelKind {
    /// Every model, in the order the docs list them.
    pub const ALL: [ModelKind; 2] = [ModelKind::Holonomic, ModelKind::Unicycle];

    /// The accepted names, as [`UnknownName::expected`] lists them (checked
    /// against [`ModelKind::ALL`] by a test).
    const EXPECTED: &'static str = "holonomic, unicycle";

    /// The model's name in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Holonomic => "holonomic",
            ModelKind::Unicycle => "unicycle",
        }
    }
}

impl fmt::Display for ModelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ModelKind {
    type Err = UnknownName;

    fn from_str(s: &str) -> Result<Self, UnknownName> {
        ModelKind::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or(UnknownName {
                what: "robot model",
                expected: ModelKind::EXPECTED,
            })
    }
}

impl Model {
    /// The model's kind.
    pub fn kind(self) -> ModelKind {
        match self {
            Model::Holonomic => ModelKind::Holonomic,
            Model::Unicycle(_) => ModelKind::Unicycle,
        }
    }

    /// The model's name in scenario files.
    pub fn name(self) -> &'static str {
        self.kind().name()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_expected_names_are_every_name_in_order() {
        let names: Vec<&str> = ModelKind::ALL.iter().map(|m| m.name()).collect();
        assert_eq!(ModelKind::EXPECTED, names.join(", "));
        for m in ModelKind::ALL {
            assert_eq!(m.name().parse::<ModelKind>(), Ok(m));
        }
    }
}
