//! `nsb run` on a scenario of several robots (a team or a swarm): each
//! scheme's run, then everything rendered first (the per-run CSVs, the
//! summary JSON, the figures, the results on stdout), the files written
//! all together or not at all.

use nsb_core::Scheme;

use super::{Failure, Format, RunArgs, finish, runtime, schemes};
use crate::plot::{Figure, PlotError};

/// What `nsb run` simulates and renders of one kind of scenario.
pub(super) trait Several {
    /// One scheme's run.
    type Trace;
    /// A run's results.
    type Summary: Clone;
    /// What the results heading calls the scenario (`team scenario`).
    const WHAT: &'static str;
    /// The scenario's name, the prefix of every file.
    fn name(&self) -> &str;
    /// The schemes the file lists.
    fn listed(&self) -> &[Scheme];
    /// The run under `scheme`.
    fn simulate(&self, scheme: Scheme) -> Self::Trace;
    /// The scheme of `trace`.
    fn scheme(trace: &Self::Trace) -> Scheme;
    /// The results of `trace`.
    fn summary(trace: &Self::Trace) -> &Self::Summary;
    /// The per-step CSV of `trace`.
    fn csv(&self, trace: &Self::Trace) -> String;
    /// The figures of the runs.
    fn figures(&self, traces: &[Self::Trace]) -> Result<Vec<Figure>, PlotError>;
    /// The human-readable results table.
    fn table(&self, traces: &[Self::Trace]) -> String;
    /// The results as JSON.
    fn json(summaries: &[Self::Summary]) -> String;
    /// The results as CSV.
    fn results_csv(&self, summaries: &[Self::Summary]) -> String;
}

/// `nsb run` on a valid scenario `s`.
pub(super) fn run<S: Several>(args: &RunArgs, s: &S) -> Result<(), Failure> {
    let traces: Vec<S::Trace> = schemes(s.listed(), args.scheme)
        .into_iter()
        .map(|k| s.simulate(k))
        .collect();
    let summaries: Vec<S::Summary> = traces.iter().map(|t| S::summary(t).clone()).collect();
    let name = s.name();
    let mut files: Vec<(String, String)> = traces
        .iter()
        .map(|t| (format!("{name}-{}.csv", S::scheme(t).name()), s.csv(t)))
        .collect();
    files.push((format!("{name}-summary.json"), S::json(&summaries)));
    if !args.no_plots {
        let figures = s.figures(&traces).map_err(|e| runtime(e.to_string()))?;
        files.extend(
            figures
                .into_iter()
                .map(|f| (format!("{name}-{}.svg", f.kind), f.svg)),
        );
    }
    let text = match args.format {
        Format::Table => format!(
            "{} `{name}` ({})\n\n{}",
            S::WHAT,
            args.file.display(),
            s.table(&traces)
        ),
        Format::Json => S::json(&summaries),
        Format::Csv => s.results_csv(&summaries),
    };
    finish(args, &files, &text)
}
