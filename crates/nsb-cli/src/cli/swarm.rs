//! `nsb check` and `nsb run` on a swarm scenario: the same steps and
//! guarantees as for one robot or a team (everything rendered first, the
//! files written all together or not at all), with the swarm's per-robot
//! CSV, results table and figure.

use std::path::Path;

use nsb_scenario::swarm::{SwarmScenario, SwarmSummary, SwarmTrace, simulate};

use super::{Failure, Format, RunArgs, finish, runtime, schemes, stdout};
use crate::output::swarm;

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

/// `nsb run` on a valid swarm scenario.
pub(super) fn run(args: &RunArgs, s: &SwarmScenario) -> Result<(), Failure> {
    let traces: Vec<SwarmTrace> = schemes(s.schemes(), args.scheme)
        .into_iter()
        .map(|k| simulate(s, k))
        .collect();
    let summaries: Vec<SwarmSummary> = traces.iter().map(|t| t.summary.clone()).collect();
    let name = &s.name;
    let mut files: Vec<(String, String)> = traces
        .iter()
        .map(|t| {
            (
                format!("{name}-{}.csv", t.scheme.name()),
                swarm::render(s, t),
            )
        })
        .collect();
    files.push((
        format!("{name}-summary.json"),
        swarm::render_json(&summaries),
    ));
    if !args.no_plots {
        let figures = crate::plot::render_swarm(s, &traces).map_err(|e| runtime(e.to_string()))?;
        files.extend(
            figures
                .into_iter()
                .map(|f| (format!("{name}-{}.svg", f.kind), f.svg)),
        );
    }
    let text = match args.format {
        Format::Table => format!(
            "swarm scenario `{}` ({})\n\n{}",
            s.name,
            args.file.display(),
            swarm::render_table(s, &traces)
        ),
        Format::Json => swarm::render_json(&summaries),
        Format::Csv => swarm::render_csv(&summaries),
    };
    finish(args, &files, &text)
}
