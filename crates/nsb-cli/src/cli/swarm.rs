//! `nsb check` and `nsb run` on a swarm scenario: the same steps and
//! guarantees as for one robot or a team (everything rendered first, the
//! files written all together or not at all), with the swarm's per-robot
//! CSV, results table and figure.

use std::path::Path;

use nsb_scenario::swarm::{SwarmScenario, SwarmSummary, SwarmTrace, simulate};

use nsb_core::Scheme;

use super::several::Several;
use super::{Failure, stdout};
use crate::output::swarm;
use crate::plot::{Figure, PlotError};

/// `nsb check` on a valid swarm scenario.
pub(super) fn check(file: &Path, s: &SwarmScenario) -> Result<(), Failure> {
    let schemes: Vec<&str> = s.schemes().iter().map(|k| k.name()).collect();
    let obstacles = s.obstacles().len();
    stdout(&format!(
        "{}: ok (swarm scenario `{}`: {} robots, {obstacles} static obstacle{}, at most {} steps; \
         schemes {})\n",
        file.display(),
        s.name,
        s.robots(),
        if obstacles == 1 { "" } else { "s" },
        s.max_steps(),
        schemes.join(", ")
    ))
}

impl Several for SwarmScenario {
    type Trace = SwarmTrace;
    type Summary = SwarmSummary;
    const WHAT: &'static str = "swarm scenario";

    fn name(&self) -> &str {
        &self.name
    }

    fn listed(&self) -> &[Scheme] {
        self.schemes()
    }

    fn simulate(&self, scheme: Scheme) -> SwarmTrace {
        simulate(self, scheme)
    }

    fn scheme(trace: &SwarmTrace) -> Scheme {
        trace.scheme
    }

    fn summary(trace: &SwarmTrace) -> &SwarmSummary {
        &trace.summary
    }

    fn csv(&self, trace: &SwarmTrace) -> String {
        swarm::render(self, trace)
    }

    fn figures(&self, traces: &[SwarmTrace]) -> Result<Vec<Figure>, PlotError> {
        crate::plot::render_swarm(self, traces)
    }

    fn table(&self, traces: &[SwarmTrace]) -> String {
        swarm::render_table(self, traces)
    }

    fn json(summaries: &[SwarmSummary]) -> String {
        swarm::render_json(summaries)
    }

    fn results_csv(&self, summaries: &[SwarmSummary]) -> String {
        swarm::render_csv(summaries)
    }
}
