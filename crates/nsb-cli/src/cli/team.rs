//! `nsb check` and `nsb run` on a team scenario: the same steps and
//! guarantees as for one robot (everything rendered first, the files
//! written all together or not at all), with the team's CSV, table and figures.

use std::path::Path;

use nsb_scenario::team::{TeamScenario, TeamSummary, TeamTrace, simulate};

use nsb_core::Scheme;

use super::several::Several;
use super::{Failure, stdout};
use crate::output::team;
use crate::plot::{Figure, PlotError};

/// `nsb check` on a valid team scenario.
pub(super) fn check(file: &Path, s: &TeamScenario) -> Result<(), Failure> {
    let schemes: Vec<&str> = s.schemes().iter().map(|k| k.name()).collect();
    stdout(&format!(
        "{}: ok (team scenario `{}`: {} robots, {} tasks ({} in the controller), {} \
         obstacles; schemes {})\n",
        file.display(),
        s.name,
        s.robots(),
        s.entries().len(),
        s.members().len(),
        s.obstacles().len(),
        schemes.join(", ")
    ))
}

impl Several for TeamScenario {
    type Trace = TeamTrace;
    type Summary = TeamSummary;
    const WHAT: &'static str = "team scenario";

    fn name(&self) -> &str {
        &self.name
    }

    fn listed(&self) -> &[Scheme] {
        self.schemes()
    }

    fn simulate(&self, scheme: Scheme) -> TeamTrace {
        simulate(self, scheme)
    }

    fn scheme(trace: &TeamTrace) -> Scheme {
        trace.scheme
    }

    fn summary(trace: &TeamTrace) -> &TeamSummary {
        &trace.summary
    }

    fn csv(&self, trace: &TeamTrace) -> String {
        team::render(self, trace)
    }

    fn figures(&self, traces: &[TeamTrace]) -> Result<Vec<Figure>, PlotError> {
        crate::plot::render_team(self, traces)
    }

    fn table(&self, traces: &[TeamTrace]) -> String {
        team::render_table(self, traces)
    }

    fn json(summaries: &[TeamSummary]) -> String {
        team::render_json(summaries)
    }

    fn results_csv(&self, summaries: &[TeamSummary]) -> String {
        team::render_csv(self, summaries)
    }
}
