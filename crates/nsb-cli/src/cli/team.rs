//! `nsb check` and `nsb run` on a team scenario: the same steps and
//! guarantees as for one robot (everything rendered first, the files
//! written all together or not at all), with the team's CSV, table and figures.

use std::path::Path;

use nsb_scenario::team::{TeamScenario, TeamSummary, TeamTrace, simulate};

use super::{Failure, Format, RunArgs, finish, runtime, schemes, stdout};
use crate::output::team;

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

/// `nsb run` on a valid team scenario.
pub(super) fn run(args: &RunArgs, s: &TeamScenario) -> Result<(), Failure> {
    let traces: Vec<TeamTrace> = schemes(s.schemes(), args.scheme)
        .into_iter()
        .map(|k| simulate(s, k))
        .collect();
    let summaries: Vec<TeamSummary> = traces.iter().map(|t| t.summary.clone()).collect();
    let name = &s.name;
    let mut files: Vec<(String, String)> = traces
        .iter()
        .map(|t| {
            (
                format!("{name}-{}.csv", t.scheme.name()),
                team::render(s, t),
            )
        })
        .collect();
    files.push((
        format!("{name}-summary.json"),
        team::render_json(&summaries),
    ));
    if !args.no_plots {
        let figures = crate::plot::render_team(s, &traces).map_err(|e| runtime(e.to_string()))?;
        files.extend(
            figures
                .into_iter()
                .map(|f| (format!("{name}-{}.svg", f.kind), f.svg)),
        );
    }
    let text = match args.format {
        Format::Table => format!(
            "team scenario `{}` ({})\n\n{}",
            s.name,
            args.file.display(),
            team::render_table(s, &traces)
        ),
        Format::Json => team::render_json(&summaries),
        Format::Csv => team::render_csv(s, &summaries),
    };
    finish(args, &files, &text)
}
