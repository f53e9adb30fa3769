//! A team scenario's tasks built into nsb-core's team controller for the
//! team's `N = 2n`.

use nsb_core::nalgebra::{SVector, Vector2};
use nsb_core::task::team::{Barycenter, Formation, KeepApart, RobotObstacle, Spread, Team};
use nsb_core::{Controller, Error, Scheme};

use crate::team::{MAX_TEAM_TASKS, TeamMember, TeamTask};

/// The controller of a team of `N / 2` robots: any mix of team tasks.
pub type TeamController<const N: usize> = Controller<f64, Team<f64, N>, N, MAX_TEAM_TASKS>;

impl TeamTask {
    /// The task as nsb-core's [`Team<f64, N>`], built with its validated
    /// constructors; an error if `N` is not twice the team's size or a value
    /// is refused.
    pub fn build<const N: usize>(&self) -> Result<Team<f64, N>, Error> {
        Ok(match self {
            TeamTask::Barycenter {
                target,
                velocity,
                gain,
                max_speed,
            } => {
                let b = Barycenter::new(Vector2::from(*target), *gain)?
                    .with_target_velocity(Vector2::from(*velocity))?;
                match max_speed {
                    Some(m) => b.with_max_speed(*m)?,
                    None => b,
                }
                .into()
            }
            TeamTask::Formation { offsets, gain } => {
                if 2 * offsets.len() != N {
                    return Err(Error::NotATeam { dim: N });
                }
                let s = SVector::<f64, N>::from_fn(|k, _| offsets[k / 2][k % 2]);
                Formation::new(s, *gain)?.into()
            }
            TeamTask::Spread { desired, gain } => Spread::new(*desired, *gain)?.into(),
            TeamTask::Obstacle { robot, obstacle } => RobotObstacle::new(*robot, *obstacle)?.into(),
            TeamTask::KeepApart {
                robots: (i, j),
                d,
                thr,
                gain,
                rule,
            } => KeepApart::new(*i, *j, *d, *thr)?
                .with_gain(*gain)?
                .with_rule(*rule)
                .into(),
        })
    }
}

/// The controller of `members` under `scheme`, with the per-robot
/// `speed_limit`; on error, the index of the member refused.
pub(crate) fn build<const N: usize>(
    scheme: Scheme,
    speed_limit: Option<f64>,
    members: &[TeamMember],
) -> Result<TeamController<N>, (Option<usize>, Error)> {
    let mut c = TeamController::<N>::new(scheme);
    if let Some(limit) = speed_limit {
        c = c.with_robot_speed_limit(limit).map_err(|e| (None, e))?;
    }
    for (i, m) in members.iter().enumerate() {
        let task = m.task.build::<N>().map_err(|e| (Some(i), e))?;
        c.push_tuned(task, m.tuning).map_err(|e| (Some(i), e))?;
    }
    Ok(c)
}

impl crate::team::TeamScenario {
    /// Exactly the controller the file describes, for `scheme`; `None`
    /// unless `N` is twice [`robots`](crate::team::TeamScenario::robots).
    ///
    /// # Example
    /// ```
    /// use nsb_scenario::team::TeamScenario;
    /// let s = TeamScenario::from_path("../../scenarios/formation.toml".as_ref()).unwrap();
    /// assert_eq!(s.robots(), 4);
    /// assert!(s.controller::<8>(nsb_core::Scheme::Nsb).is_some());
    /// assert!(s.controller::<6>(nsb_core::Scheme::Nsb).is_none());
    /// ```
    pub fn controller<const N: usize>(&self, scheme: Scheme) -> Option<TeamController<N>> {
        if N != 2 * self.robots() {
            return None;
        }
        // Built once when the file was read: this cannot fail.
        build::<N>(scheme, self.speed_limit(), self.members()).ok()
    }
}
