//! `[robot.lidar]`: a simulated planar range scan over the scenario's own
//! obstacles, so that the robot avoids only what the scan returns (see
//! [`crate::lidar`] for the run).

use std::f64::consts::TAU;
use std::ops::Range;

use nsb_core::Param;
use nsb_core::activation::RuleKind;
use toml::Spanned;

use super::TaskSpec;
use super::error::ScenarioError;
use super::raw::{RawLidar, RawRobot};
use super::source::Source;

/// The most beams a scan may have (a 0.1° lidar).
pub const MAX_BEAMS: i64 = 3600;

/// The most obstacle points a scan may give.
pub const MAX_POINTS: i64 = 64;

/// A simulated lidar, as `[robot.lidar]` gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LidarSpec {
    /// How many beams, spread evenly over `fov` (1 to [`MAX_BEAMS`]).
    pub beams: usize,
    /// Returns at or beyond this distance are no hit (> 0).
    pub range_max: f64,
    /// The field of view, rad, centred on the robot's heading (`(0, 2π]`;
    /// 2π: all round).
    pub fov: f64,
    /// The most obstacle points taken from a scan (1 to [`MAX_POINTS`]).
    pub k: usize,
    /// The distance between hit points that splits clusters (> 0).
    pub gap: f64,
}

impl LidarSpec {
    /// The first beam's angle relative to the heading and the angle between beams.
    pub fn angles(&self) -> (f64, f64) {
        if self.fov >= TAU {
            (-TAU / 2.0, TAU / self.beams as f64)
        } else if self.beams == 1 {
            (0.0, self.fov)
        } else {
            (-self.fov / 2.0, self.fov / (self.beams - 1) as f64)
        }
    }
}

fn count(
    src: &Source<'_>,
    field: &str,
    v: &Spanned<i64>,
    most: i64,
) -> Result<usize, ScenarioError> {
    let n = *v.get_ref();
    if !(1..=most).contains(&n) {
        return Err(src.invalid(
            Some(v.span()),
            field,
            format!("must be a whole number from 1 to {most}, got {n}"),
        ));
    }
    Ok(n as usize)
}

/// Reads `[robot.lidar]`, if given; `tasks` are the scenario's tasks (the
/// obstacles it sees; `gap` defaults to their smallest `d`).
pub(super) fn lidar(
    src: &Source<'_>,
    robot: Option<&Spanned<RawRobot>>,
    tasks: &[TaskSpec],
    task_spans: &[Range<usize>],
) -> Result<Option<LidarSpec>, ScenarioError> {
    let Some(raw) = robot.and_then(|r| r.get_ref().lidar.as_ref()) else {
        return Ok(None);
    };
    let span = Some(raw.span());
    let l: &RawLidar = raw.get_ref();
    let beams = src.required(
        "robot.lidar.beams",
        &l.beams,
        span.clone(),
        "the number of beams",
    )?;
    let beams = count(src, "robot.lidar.beams", beams, MAX_BEAMS)?;
    let range_max = src.required(
        "robot.lidar.range_max",
        &l.range_max,
        span.clone(),
        "the maximum range `range_max`",
    )?;
    let range_max = src.number("robot.lidar.range_max", range_max, Param::RangeMax)?;
    let fov = match &l.fov {
        None => TAU,
        Some(f) => {
            let v = *f.get_ref();
            if !(v > 0.0 && v <= TAU) {
                return Err(src.invalid(
                    Some(f.span()),
                    "robot.lidar.fov",
                    format!("must be in (0, 2π] rad, got {v}"),
                ));
            }
            v
        }
    };
    let obstacles: Vec<(usize, &TaskSpec)> = tasks
        .iter()
        .enumerate()
        .filter(|(_, t)| t.obstacle().is_some())
        .collect();
    if obstacles.is_empty() {
        return Err(src.invalid(
            span,
            "robot.lidar",
            "a lidar needs obstacles to see: give at least one task of kind \"obstacle\"".into(),
        ));
    }
    // Unseen, an obstacle is put out of detection: a rule active at any
    // distance would steer by an obstacle the scan does not show.
    if let Some(&(i, _)) = obstacles.iter().find(|(_, t)| {
        t.obstacle()
            .is_some_and(|o| o.rule().kind() == RuleKind::Always)
    }) {
        return Err(src.invalid(
            task_spans.get(i).cloned(),
            &format!("tasks[{i}].activation"),
            "an obstacle seen through [robot.lidar] cannot be \"always\" active: \
             unseen, it has no position"
                .into(),
        ));
    }
    let k = match &l.k {
        None => obstacles.len().min(MAX_POINTS as usize),
        Some(k) => count(src, "robot.lidar.k", k, MAX_POINTS)?,
    };
    let least_d = obstacles
        .iter()
        .filter_map(|(_, t)| t.obstacle().map(|o| o.desired()))
        .fold(f64::INFINITY, f64::min);
    let gap = src.or("robot.lidar.gap", &l.gap, Param::Gap, least_d)?;
    Ok(Some(LidarSpec {
        beams,
        range_max,
        fov,
        k,
        gap,
    }))
}
