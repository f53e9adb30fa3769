//! The robot a scenario drives: either of nsb-core's models behind one type,
//! so that one [`nsb_core::sim::Simulation`] runs both.

use nsb_core::nalgebra::SVector;
use nsb_core::robot::{Holonomic, Robot, Unicycle, Wheels};

use crate::scenario::Scenario;

/// A scenario's robot: nsb-core's [`Holonomic`] point or [`Unicycle`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlanarRobot {
    /// The paper's holonomic point robot.
    Holonomic(Holonomic<f64, 2>),
    /// A differential-drive robot steered through its look-ahead point.
    Unicycle(Unicycle<f64>),
}

impl PlanarRobot {
    /// The robot `scenario` describes, at its start.
    ///
    /// For a unicycle the start is the look-ahead point (the controlled
    /// point `p` the tasks see), so the axle starts `b` behind it.
    ///
    /// # Example
    /// ```
    /// use nsb_scenario::{robot::PlanarRobot, scenario::Scenario};
    /// use nsb_core::robot::Robot;
    /// let s = Scenario::from_path("../../scenarios/unicycle.toml".as_ref()).unwrap();
    /// let r = PlanarRobot::for_scenario(&s);
    /// assert_eq!(r.position().x, s.start()[0]);
    /// assert!(r.heading().is_some());
    /// ```
    pub fn for_scenario(scenario: &Scenario) -> Self {
        // Built by nsb-core's constructors when the file was read.
        scenario.robot()
    }

    /// The heading φ of a unicycle, rad.
    pub fn heading(&self) -> Option<f64> {
        match self {
            PlanarRobot::Holonomic(_) => None,
            PlanarRobot::Unicycle(u) => Some(u.heading()),
        }
    }

    /// A unicycle's wheel speeds of the latest command, after the limit.
    pub fn wheels(&self) -> Option<Wheels<f64>> {
        match self {
            PlanarRobot::Holonomic(_) => None,
            PlanarRobot::Unicycle(u) => Some(u.wheels()),
        }
    }
}

impl Robot<f64, 2> for PlanarRobot {
    fn position(&self) -> SVector<f64, 2> {
        match self {
            PlanarRobot::Holonomic(r) => r.position(),
            PlanarRobot::Unicycle(r) => r.position(),
        }
    }

    fn apply(&mut self, v: &SVector<f64, 2>, dt: f64) {
        match self {
            PlanarRobot::Holonomic(r) => r.apply(v, dt),
            PlanarRobot::Unicycle(r) => r.apply(v, dt),
        }
    }
}
