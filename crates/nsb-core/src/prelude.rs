//! The names most programs need: `use nsb_core::prelude::*;`.

pub use crate::activation::{Approach, ReferenceVelocity, Rule};
pub use crate::controller::{Controller, Slot};
pub use crate::coordination::{Scheme, Tuning};
pub use crate::error::{Error, Param};
pub use crate::linalg::Jacobian;
pub use crate::real::Real;
pub use crate::robot::{Holonomic, Robot, Unicycle};
pub use crate::sim::{Outcome, Sample, Settings, Simulation, Stall, Summary};
pub use crate::task::{
    Builtin, Context, Escape, Goal, Measure, Obstacle, Polygon, Polyline, Shape, Task, TaskOutput,
    WallFollow,
};
