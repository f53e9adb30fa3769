//! A run in numbers: outcomes, makespan, contacts.

use std::fmt;

use nsb_core::sim::Outcome;

use crate::contacts::Contacts;

/// What a run achieved so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Report {
    /// Robots.
    pub robots: usize,
    /// Steps taken.
    pub steps: usize,
    /// Robots that reached their goal.
    pub reached: usize,
    /// Robots the stall detector stopped.
    pub stuck: usize,
    /// Robots still running when the run ended.
    pub timed_out: usize,
    /// Robots whose state left the valid range.
    pub diverged: usize,
    /// Robots still running (before a run's end).
    pub running: usize,
    /// The step at which the last robot arrived, once all have.
    pub makespan: Option<usize>,
    /// Contacts between robots.
    pub contacts: Contacts,
}

impl Report {
    pub(crate) fn new(
        steps: usize,
        outcomes: &[Outcome],
        last_arrival: Option<usize>,
        contacts: Contacts,
    ) -> Self {
        let count = |o: Outcome| outcomes.iter().filter(|x| **x == o).count();
        let reached = count(Outcome::Reached);
        Self {
            robots: outcomes.len(),
            steps,
            reached,
            stuck: count(Outcome::Stuck),
            timed_out: count(Outcome::TimedOut),
            diverged: count(Outcome::Diverged),
            running: count(Outcome::Running),
            makespan: if reached == outcomes.len() {
                Some(last_arrival.unwrap_or(0))
            } else {
                None
            },
            contacts,
        }
    }

    /// Robots that did not reach their goal.
    pub fn not_arrived(&self) -> usize {
        self.robots - self.reached
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} robots, {} steps: {} reached, {} stuck, {} timed out, {} diverged",
            self.robots, self.steps, self.reached, self.stuck, self.timed_out, self.diverged
        )?;
        if let Some(m) = self.makespan {
            write!(f, "; all arrived at step {m}")?;
        }
        let c = &self.contacts;
        write!(
            f,
            "; contacts: {} pair-steps, {} robots touched",
            c.pair_steps, c.robots_touched
        )?;
        if let Some(p) = c.closest {
            write!(
                f,
                "; closest pair {:.3} apart (gap {:.3}) at step {}",
                p.distance, p.gap, p.step
            )?;
        }
        Ok(())
    }
}
