//! The simulated lidar of `[robot.lidar]` at run time: each step, every beam
//! is cast against the scenario's obstacles where they are (the nearest
//! surface it meets), nsb-core's rule ([`nsb_core::scan`]) picks at most
//! `k` obstacle points from the ranges, and each obstacle task is pointed
//! at the nearest of those points that fell on its own obstacle: a point
//! obstacle there, or, if the scan shows nothing of it, a point out of its
//! detection distance (so it is inactive). Velocities are fed forward as
//! the file gives them.

use nsb_core::nalgebra::Vector2;
use nsb_core::scan::{Scan, ScanPoint};
use nsb_core::task::{Builtin, Shape};

use crate::scenario::LidarSpec;
use crate::{PlanarController, PlanarShape, Scenario};

/// The world the lidar sees and its scratch space, kept across steps.
#[derive(Clone, Debug)]
pub struct Lidar {
    spec: LidarSpec,
    /// Each obstacle's task slot, shape and velocity, in [`Scenario::obstacles`] order.
    world: Vec<(usize, PlanarShape, Vector2<f64>)>,
    ranges: Vec<f64>,
    /// Which obstacle (index in `world`) each beam hit.
    hits: Vec<Option<usize>>,
    points: Vec<ScanPoint<f64>>,
}

impl Lidar {
    /// The lidar of `scenario`, if it has one.
    pub fn of(scenario: &Scenario) -> Option<Self> {
        let spec = scenario.lidar()?;
        let world = scenario
            .obstacles()
            .iter()
            .map(|o| (o.task, o.shape, Vector2::from(o.velocity)))
            .collect();
        Some(Self {
            spec,
            world,
            ranges: vec![spec.range_max; spec.beams],
            hits: vec![None; spec.beams],
            points: vec![ScanPoint::default(); spec.k],
        })
    }

    /// The ranges of the last scan, one per beam (`range_max`: no hit).
    pub fn ranges(&self) -> &[f64] {
        &self.ranges
    }

    /// Scans from `position` facing `heading` and points each obstacle task
    /// of `controller` at what the scan shows of its obstacle.
    pub fn sense(
        &mut self,
        position: Vector2<f64>,
        heading: f64,
        controller: &mut PlanarController,
    ) {
        let (angle_min, step) = self.spec.angles();
        for (i, (range, hit)) in self.ranges.iter_mut().zip(&mut self.hits).enumerate() {
            let a = heading + angle_min + step * i as f64;
            let d = Vector2::new(a.cos(), a.sin());
            (*range, *hit) = (self.spec.range_max, None);
            for (j, (_, shape, _)) in self.world.iter().enumerate() {
                if let Some(t) = shape.ray(&position, &d).filter(|&t| t < *range) {
                    (*range, *hit) = (t, Some(j));
                }
            }
        }
        let chosen: &[ScanPoint<f64>] =
            match Scan::new(angle_min, step, &self.ranges, self.spec.range_max) {
                Ok(scan) => scan
                    .obstacle_points(&position, heading, self.spec.gap, &mut self.points)
                    .unwrap_or(&[]),
                Err(_) => &[],
            };
        for (j, (slot, _, _)) in self.world.iter().enumerate() {
            // Chosen points come nearest first: the first on this obstacle.
            let seen = chosen.iter().find(|p| self.hits[p.beam] == Some(j));
            let Builtin::Obstacle(o) = &mut controller.slots_mut()[*slot].task else {
                continue;
            };
            let at = match seen {
                Some(p) => p.point,
                None => {
                    let far = self.spec.range_max + o.detection() + 1.0;
                    position + Vector2::new(far, 0.0)
                }
            };
            if let Ok(point) = Shape::new_circle(at, 0.0) {
                o.set_shape(point);
            }
        }
    }

    /// Moves the obstacles on by one step of `dt`.
    pub fn advance(&mut self, dt: f64) {
        for (_, shape, velocity) in &mut self.world {
            shape.translate(&(*velocity * dt));
        }
    }

    /// Where each obstacle's representative point is now.
    pub fn centres(&self) -> Vec<[f64; 2]> {
        self.world
            .iter()
            .map(|(_, s, _)| [s.centre().x, s.centre().y])
            .collect()
    }
}
