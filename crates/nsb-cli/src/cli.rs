//! The `nsb` command line: `nsb run`, `nsb check` and `nsb sweep`
//! (`crate::sweep`).
//!
//! Exit codes: 0 success; 1 a run-time failure (an output file or directory
//! could not be written, a plot could not be drawn); 2 bad input (a usage
//! error, an unreadable or invalid scenario file).

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use nsb_core::Scheme;

use crate::console;
use crate::output::{csv, table, write_all};
use nsb_scenario::scenario::{AnyScenario, DEFAULT_MAX_RECORDS, Limits, Scenario};
use nsb_scenario::summary::RunSummary;
use nsb_scenario::trace::{Trace, simulate};

mod several;
mod swarm;
mod team;

const EXAMPLES: &str = "\
Examples:
  nsb run scenarios/paper.toml                 # LCS, MSC, NSB: table, CSV, JSON, SVG in out/
  nsb run scenarios/formation.toml             # a team of 4 robots keeps a square
  nsb run scenarios/circle-swap.toml           # a swarm of 24 robots swaps places
  nsb run scenarios/paper.toml --scheme nsb    # one scheme only
  nsb run scenarios/field.toml --out results --format json
  nsb check scenarios/chatter.toml             # validate only
  nsb sweep scenarios/sweep-paper.toml         # LCS, MSC, NSB over 10 000 random worlds

Exit codes: 0 ok, 1 run-time error (cannot write output), 2 bad input (usage, invalid scenario).
The scenario format is documented in docs/scenario-format.md, sweeps in docs/sweep-format.md.";

const RUN_EXAMPLES: &str = "\
Examples:
  nsb run scenarios/paper.toml
  nsb run scenarios/paper.toml --scheme nsb-strict --out /tmp/nsb
  nsb run scenarios/collinear.toml --format csv > table.csv

Writes to DIR (default out/): <scenario>-<scheme>.csv (one row per step),
<scenario>-summary.json (the table), <scenario>-<figure>.svg (trajectory, zoom,
velocity, distance, angles, activation; for a team: trajectory, formation-error,
barycenter-error, distance; for a swarm: one CSV row per robot and trajectory). The files appear all together or not at all: if
any cannot be written, none is and the old ones stay as they were.

Exit codes: 0 ok, 1 run-time error (cannot write output), 2 bad input.";

const CHECK_EXAMPLES: &str = "\
Examples:
  nsb check scenarios/paper.toml

Prints `<file>: ok (...)` and exits 0 if the file is valid; otherwise prints
`<file>:<line>:<col>: <field>: <problem>` to stderr and exits 2.";

/// Simulate behaviour-based controllers (NSB, LCS, MSC) on scenario files.
#[derive(Debug, Parser)]
#[command(name = "nsb", version, after_help = EXAMPLES)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate a scenario, print the results table, write CSV, JSON and SVG plots.
    #[command(after_help = RUN_EXAMPLES)]
    Run(RunArgs),
    /// Validate a scenario file without running it.
    #[command(after_help = CHECK_EXAMPLES)]
    Check {
        /// The scenario file (TOML).
        file: PathBuf,
        /// Refuse a scenario whose runs would record more task values than
        /// this (steps × (tasks + 1) × schemes; a run keeps them in memory).
        #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_RECORDS)]
        max_records: u64,
    },
    /// Run a scenario over many random worlds and a parameter grid: runs.csv, summary, SVG.
    #[command(after_help = crate::sweep::command::EXAMPLES)]
    Sweep(crate::sweep::command::SweepArgs),
}

/// Options of `nsb run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The scenario file (TOML).
    pub file: PathBuf,
    /// Which scheme to run; `all` runs those listed in the file's `[scenario].schemes`.
    #[arg(long, value_enum, default_value_t = SchemeChoice::All)]
    pub scheme: SchemeChoice,
    /// Directory for the CSV, JSON and SVG files (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// How to print the results table on stdout.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Do not draw the SVG plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Refuse a scenario whose runs would record more task values than this
    /// (steps × (tasks + 1) × schemes; a run keeps them in memory).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_RECORDS)]
    pub max_records: u64,
}

/// `--scheme`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SchemeChoice {
    /// Layered Control System (subsumption).
    Lcs,
    /// Motor Schema Control (weighted sum).
    Msc,
    /// Null-Space-based Behavioural control, eq. (8).
    Nsb,
    /// NSB with augmented (strict) projectors.
    NsbStrict,
    /// The schemes the scenario file lists.
    All,
}

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// An aligned text table.
    Table,
    /// A JSON array of objects with the fields of `RunSummary`.
    Json,
    /// CSV, one row per scheme.
    Csv,
}

/// A failure with its exit code.
struct Failure {
    code: u8,
    message: String,
}

fn runtime(message: String) -> Failure {
    Failure { code: 1, message }
}

/// Reads and validates the scenario (one robot, a team or a swarm), and prints its
/// warnings (e.g. a goal ranked above other tasks, which NSB then ignores)
/// on stderr.
fn read(path: &Path, max_records: u64) -> Result<AnyScenario, Failure> {
    let limits = Limits::default().with_max_records(max_records);
    let scenario = AnyScenario::from_path_with(path, &limits).map_err(|e| Failure {
        code: 2,
        message: e.to_string(),
    })?;
    if let AnyScenario::Robot(s) = &scenario {
        for w in s.warnings() {
            console::err(&format!("warning: {w}\n"));
        }
    }
    Ok(scenario)
}

/// Runs the command line and returns the process exit code. Nothing in it
/// panics on a failed write: stdout that cannot be written is exit 1 (with a
/// message on stderr), stderr that cannot be written is ignored.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return parse_failure(&e),
    };
    let result = match cli.command {
        Command::Check { file, max_records } => check(&file, max_records),
        Command::Run(args) => run(&args),
        Command::Sweep(args) => {
            crate::sweep::command::run(&args).map_err(|(code, message)| Failure { code, message })
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            console::err(&format!("error: {}\n", f.message));
            ExitCode::from(f.code)
        }
    }
}

/// `--help` and `--version` (printed on stdout, exit 0) and usage errors
/// (on stderr, exit 2), printed here rather than by clap, which exits
/// whether or not the text could be written.
fn parse_failure(e: &clap::Error) -> ExitCode {
    let printed = e.print().and_then(|()| io::stdout().flush());
    if e.use_stderr() {
        return ExitCode::from(2);
    }
    match printed {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            console::err(&format!("error: cannot write to stdout: {err}\n"));
            ExitCode::from(1)
        }
    }
}

fn stdout(text: &str) -> Result<(), Failure> {
    console::out(text).map_err(|e| runtime(format!("cannot write to stdout: {e}")))
}

fn check(file: &Path, max_records: u64) -> Result<(), Failure> {
    let s = match read(file, max_records)? {
        AnyScenario::Robot(s) => s,
        AnyScenario::Team(t) => return team::check(file, &t),
        AnyScenario::Swarm(w) => return swarm::check(file, &w),
    };
    let schemes: Vec<&str> = s.schemes().iter().map(|k| k.name()).collect();
    stdout(&format!(
        "{}: ok (scenario `{}`: {} tasks, {} obstacles; schemes {})\n",
        file.display(),
        s.name,
        s.tasks().len(),
        s.obstacles().len(),
        schemes.join(", ")
    ))
}

/// The schemes to run: `choice`, or with `all` those the file `listed`.
fn schemes(listed: &[Scheme], choice: SchemeChoice) -> Vec<Scheme> {
    match choice {
        SchemeChoice::Lcs => vec![Scheme::Lcs],
        SchemeChoice::Msc => vec![Scheme::Msc],
        SchemeChoice::Nsb => vec![Scheme::Nsb],
        SchemeChoice::NsbStrict => vec![Scheme::NsbStrict],
        SchemeChoice::All => listed.to_vec(),
    }
}

fn run(args: &RunArgs) -> Result<(), Failure> {
    let scenario: Box<Scenario> = match read(&args.file, args.max_records)? {
        AnyScenario::Robot(s) => s,
        AnyScenario::Team(t) => return several::run(args, &*t),
        AnyScenario::Swarm(w) => return several::run(args, &*w),
    };
    let traces: Vec<Trace> = schemes(scenario.schemes(), args.scheme)
        .into_iter()
        .map(|k| simulate(&scenario, k))
        .collect();
    let summaries: Vec<RunSummary> = traces.iter().map(|t| t.summary.clone()).collect();

    // Render everything first, so a plotting failure writes nothing.
    let name = &scenario.name;
    let mut files: Vec<(String, String)> = traces
        .iter()
        .map(|t| {
            (
                format!("{name}-{}.csv", t.scheme.name()),
                csv::render(&scenario, t),
            )
        })
        .collect();
    files.push((
        format!("{name}-summary.json"),
        table::render_json(&summaries),
    ));
    if !args.no_plots {
        let figures =
            crate::plot::render_all(&scenario, &traces).map_err(|e| runtime(e.to_string()))?;
        files.extend(
            figures
                .into_iter()
                .map(|f| (format!("{name}-{}.svg", f.kind), f.svg)),
        );
    }

    let text = match args.format {
        Format::Table => {
            let mut t = format!("scenario `{}` ({})\n\n", scenario.name, args.file.display());
            t.push_str(&table::render(&scenario, &traces));
            t
        }
        Format::Json => table::render_json(&summaries),
        Format::Csv => table::render_csv(&scenario, &summaries),
    };
    finish(args, &files, &text)
}

/// Writes the rendered `files` into `--out` (all or none), then prints the
/// results `table` on stdout and the file count on stderr.
fn finish(args: &RunArgs, files: &[(String, String)], table: &str) -> Result<(), Failure> {
    let contents: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(name, text)| (name.as_str(), text.as_bytes()))
        .collect();
    write_all(&args.out, &contents).map_err(|e| runtime(e.to_string()))?;
    stdout(table)?;
    // The file list goes to stderr so that stdout stays machine-readable.
    console::err(&format!(
        "wrote {} files to {}\n",
        files.len(),
        args.out.display()
    ));
    Ok(())
}
