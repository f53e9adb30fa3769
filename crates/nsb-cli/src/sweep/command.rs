//! `nsb sweep FILE [--jobs N] [--out DIR] [--export K] [--force]`.
//!
//! Everything is rendered in memory and written together at the end
//! ([`write_all`]), so an output directory holds one whole sweep's files or
//! its earlier ones, never a mix or a half-written file. A re-run starts
//! again and overwrites them (it says so); it does not resume. Ctrl-C stops
//! taking new worlds, lets the ones under way finish, writes the complete
//! worlds' rows and summary (`"complete": false` in `summary.json`) and
//! exits 130; a second Ctrl-C exits at once, writing nothing.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use nsb_sweep::{Control, SweepSpec};

use crate::console;
use crate::output::write_all;

/// Options of `nsb sweep`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// The sweep file (TOML: a scenario plus a [sweep] section, docs/sweep-format.md).
    pub file: PathBuf,
    /// Threads to run on (default: one per core). Results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub jobs: Option<u16>,
    /// Directory for runs.csv, summary.csv, summary.json and the SVG figures
    /// (default: out/<scenario name>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Write world K as a plain scenario file (one per grid point) that
    /// `nsb run` reproduces exactly, instead of running the sweep.
    #[arg(long, value_name = "K")]
    pub export: Option<u64>,
    /// Run a sweep of more runs than the limit (worlds × grid points × schemes > 1 000 000).
    #[arg(long)]
    pub force: bool,
    /// Do not draw the SVG figures.
    #[arg(long)]
    pub no_plots: bool,
}

/// `nsb sweep --help`'s examples.
pub(crate) const EXAMPLES: &str = "\
Examples:
  nsb sweep scenarios/sweep-paper.toml --out out/sweep-paper
  nsb sweep scenarios/sweep-paper.toml --jobs 2
  nsb sweep scenarios/sweep-paper.toml --export 17 --out /tmp/w   # then: nsb run /tmp/w/sweep-paper-world17.toml

Writes to DIR (default out/<name>): runs.csv (one row per run), summary.csv and
summary.json (per grid point and scheme: success rate with its Wilson 95 % interval,
stuck and timed-out rates, time to goal, clearance), time-to-goal-ecdf.svg and
success-<field>.svg per swept field; all together or not at all. A re-run overwrites
them. Ctrl-C keeps the complete worlds (written, exit 130).

Exit codes: 0 ok, 1 run-time error (cannot write output), 2 bad input, 130 interrupted.";

/// Exit code of an interrupted sweep (128 + SIGINT, as shells report it).
const INTERRUPTED: u8 = 130;

/// A failure: the exit code and the message.
pub(crate) type Failure = (u8, String);

fn bad_input(e: impl ToString) -> Failure {
    (2, e.to_string())
}

fn runtime(e: impl ToString) -> Failure {
    (1, e.to_string())
}

/// Runs `nsb sweep`.
pub(crate) fn run(args: &SweepArgs) -> Result<(), Failure> {
    let spec = SweepSpec::from_path(&args.file, args.force).map_err(bad_input)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("out").join(&spec.base().name));
    if let Some(k) = args.export {
        return export(&spec, k, &out);
    }
    if out.join("runs.csv").exists() {
        console::err(&format!(
            "note: {} holds an earlier sweep's files; they are overwritten when this one ends \
             (a sweep starts again, it does not resume)\n",
            out.display()
        ));
    }
    let control = Arc::new(Control::new());
    on_ctrl_c(&control);
    let started = Instant::now();
    let jobs = args.jobs.map(usize::from);
    let results = with_progress(&control, spec.runs(), || {
        spec.run(0..spec.worlds, jobs, &control)
    })
    .map_err(bad_input)?;
    let elapsed = started.elapsed().as_secs_f64();
    let groups = spec.summarize(&results.rows);
    let mut files = vec![
        (
            "runs.csv".to_owned(),
            super::render_runs(&spec, &results.rows),
        ),
        (
            "summary.csv".to_owned(),
            super::render_summary_csv(&spec, &groups),
        ),
        (
            "summary.json".to_owned(),
            super::render_summary_json(&spec, &results, &groups),
        ),
    ];
    if !args.no_plots {
        let figures = super::plots::render(&spec, &results.rows).map_err(runtime)?;
        files.extend(
            figures
                .into_iter()
                .map(|f| (format!("{}.svg", f.kind), f.svg)),
        );
    }
    let contents: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_bytes()))
        .collect();
    write_all(&out, &contents).map_err(runtime)?;
    let table = super::render_summary_table(&spec, &groups);
    console::out(&format!(
        "sweep `{}` ({}): {} worlds, seed {}\n\n{table}",
        spec.base().name,
        args.file.display(),
        results.worlds.len(),
        spec.seed
    ))
    .map_err(|e| runtime(format!("cannot write to stdout: {e}")))?;
    let threads = jobs.unwrap_or_else(rayon_threads);
    console::err(&format!(
        "{} runs in {elapsed:.2} s ({:.0} runs/s on {threads} threads); wrote {} files to {}\n",
        results.rows.len(),
        results.rows.len() as f64 / elapsed.max(1e-9),
        files.len(),
        out.display()
    ));
    if results.complete {
        Ok(())
    } else {
        Err((
            INTERRUPTED,
            format!(
                "interrupted: {} of {} worlds complete; their runs are in {}",
                results.worlds.len(),
                spec.worlds,
                out.display()
            ),
        ))
    }
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// `--export K`: world K's scenario, one file per grid point.
fn export(spec: &SweepSpec, k: u64, out: &Path) -> Result<(), Failure> {
    let k = usize::try_from(k)
        .ok()
        .filter(|&k| k < spec.worlds)
        .ok_or_else(|| {
            bad_input(format!(
                "--export {k}: the sweep has {} worlds (0 to {})",
                spec.worlds,
                spec.worlds - 1
            ))
        })?;
    let world = spec.world(k).map_err(bad_input)?;
    let name = &spec.base().name;
    let files: Vec<(String, String)> = (0..spec.points())
        .map(|p| {
            let file = if spec.points() > 1 {
                format!("{name}-world{k}-point{p}.toml")
            } else {
                format!("{name}-world{k}.toml")
            };
            (file, spec.scenario_text(&world, p))
        })
        .collect();
    let contents: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_bytes()))
        .collect();
    write_all(out, &contents).map_err(runtime)?;
    let list: String = files
        .iter()
        .map(|(n, _)| format!("{}\n", out.join(n).display()))
        .collect();
    console::out(&list).map_err(|e| runtime(format!("cannot write to stdout: {e}")))
}

/// The first Ctrl-C cancels the sweep (the complete worlds are written);
/// the second exits at once.
fn on_ctrl_c(control: &Arc<Control>) {
    let control = Arc::clone(control);
    let installed = ctrlc::set_handler(move || {
        if control.cancelled() {
            std::process::exit(i32::from(INTERRUPTED));
        }
        control.cancel();
        console::err(
            "\nstopping: the worlds under way finish, then the complete ones are written \
             (Ctrl-C again to quit without writing)\n",
        );
    });
    if let Err(e) = installed {
        console::err(&format!(
            "warning: Ctrl-C will not stop the sweep cleanly: {e}\n"
        ));
    }
}

/// Runs `work` with a progress bar of `total` runs on stderr when stderr is
/// a terminal (rate and ETA), silently otherwise.
fn with_progress<T>(control: &Control, total: u64, work: impl FnOnce() -> T) -> T {
    if !std::io::stderr().is_terminal() {
        return work();
    }
    let bar = indicatif::ProgressBar::new(total);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} runs  {per_sec}  ETA {eta}  {elapsed}",
    ) {
        bar.set_style(style);
    }
    let finished = AtomicBool::new(false);
    let result = std::thread::scope(|s| {
        s.spawn(|| {
            while !finished.load(Ordering::Relaxed) {
                bar.set_position(control.done());
                std::thread::sleep(Duration::from_millis(100));
            }
        });
        let r = work();
        finished.store(true, Ordering::Relaxed);
        r
    });
    bar.set_position(control.done());
    bar.finish_and_clear();
    result
}
