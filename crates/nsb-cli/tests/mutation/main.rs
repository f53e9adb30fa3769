//! The mutation fuzz: every shipped scenario with every number set to each
//! of nan, ±inf, ±1e308, 1e-300, 0, -1, ±1e9, 1e-9 (the ends of the range
//! nsb-core accepts), a string and a table; every line deleted; every line
//! duplicated; the file cut short at several points (see [`mutate`]).
//!
//! Each case runs `nsb run` with every scheme and every plot, the release
//! binary (`make fuzz`, i.e. `cargo test --release -p nsb-cli --test
//! mutation -- --nocapture`; in a debug build the test is ignored), and must
//! end with exit 0 and whole, finite outputs (CSV, JSON, SVG), or with exit
//! 2, a one-line `file:line:col: field: problem` message and nothing written
//! (see [`verdict`]): never a panic, a hang, exit 1 or a half-written
//! directory. `nsb check` must agree with `nsb run`. The case counts per
//! kind are printed, and minimums are asserted so that the fuzz cannot
//! silently shrink.

mod mutate;
#[path = "../common/svg.rs"]
mod svg;
mod verdict;

use std::collections::BTreeMap;
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;
use std::thread;
use std::time::{Duration, Instant};

use assert_cmd::Command;

use mutate::Mutation;
use verdict::Verdict;

/// Long enough for any scenario within the record limit; it only turns a
/// hang into a failure (no timing is tested).
const TIMEOUT: Duration = Duration::from_secs(60);
/// The cases are spread over this many threads (CI has 2 cores).
const THREADS: usize = 2;
/// At least this many cases of each kind, so that the fuzz cannot shrink
/// unnoticed (a mutator that stops finding numbers, a lost scenario): the
/// shipped files give 237 per value of [`mutate::VALUES`], 541 deletions
/// and duplications of lines, 90 truncations and 10 originals, 4263 in all.
/// Lower these only with the files.
const MINIMUM_PER_VALUE: usize = 230;
const MINIMUM: [(&str, usize); 4] = [
    ("original", 10),
    ("delete line", 530),
    ("duplicate line", 530),
    ("truncate", 85),
];
const MINIMUM_TOTAL: usize = 4150;

fn shipped() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut files: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        // Sweep files (docs/sweep-format.md) are `nsb sweep`'s: tests/sweep.rs.
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("sweep-"))
        })
        .collect();
    files.sort();
    files
}

/// One case: the shipped file it comes from and its mutation.
struct Case {
    file: String,
    mutation: Mutation,
}

fn cases() -> Vec<Case> {
    let mut all = Vec::new();
    for path in shipped() {
        let text = fs::read_to_string(&path).unwrap();
        let file = path.file_name().unwrap().to_string_lossy().into_owned();
        let original = Mutation {
            kind: "original",
            what: "unchanged".into(),
            text: text.clone(),
            refused_at: None,
        };
        let mutations = std::iter::once(original)
            .chain(mutate::number_mutations(&text))
            .chain(mutate::line_mutations(&text))
            .chain(mutate::truncations(&text));
        all.extend(mutations.map(|mutation| Case {
            file: file.clone(),
            mutation,
        }));
    }
    all
}

/// `nsb` with `args`, stopped after [`TIMEOUT`] (then an error: a hang).
fn nsb(args: &[&OsStr]) -> Result<Output, String> {
    let started = Instant::now();
    let done = Command::cargo_bin("nsb")
        .map_err(|e| e.to_string())?
        .args(args)
        .timeout(TIMEOUT)
        .output()
        .map_err(|e| e.to_string())?;
    if started.elapsed() >= TIMEOUT {
        return Err(format!("hang: killed after {TIMEOUT:?}"));
    }
    Ok(done)
}

/// Runs one case in a directory of its own (the scenario under its shipped
/// name, so a deleted `name` gives the same default) and judges it; then
/// `nsb check` must agree (ok exactly when the run went ahead, else the
/// same message), and a value that no field takes must be refused with a
/// message that points at it.
fn run(case: &Case) -> Result<Verdict, String> {
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let file = dir.path().join(&case.file);
    fs::write(&file, &case.mutation.text).map_err(|e| e.to_string())?;
    let out = dir.path().join("out");
    let done = nsb(&[
        "run".as_ref(),
        file.as_ref(),
        "--out".as_ref(),
        out.as_ref(),
    ])?;
    let verdict = verdict::judge(
        done.status.code(),
        &String::from_utf8_lossy(&done.stdout),
        &String::from_utf8_lossy(&done.stderr),
        &file,
        &out,
    )?;
    let checked = nsb(&["check".as_ref(), file.as_ref()])?;
    let stderr = String::from_utf8_lossy(&checked.stderr);
    match (&verdict, checked.status.code()) {
        (Verdict::Ran(_), Some(0)) => {}
        (Verdict::Refused { message, .. }, Some(2)) if *message == stderr => {}
        (_, code) => {
            return Err(format!(
                "`nsb check` disagrees with `nsb run`: exit {code:?}: {}",
                stderr.trim_end()
            ));
        }
    }
    if let Some((line, field)) = &case.mutation.refused_at {
        match &verdict {
            Verdict::Refused {
                line: l, field: f, ..
            } if l == line && f == field => {}
            Verdict::Refused { message, .. } => {
                return Err(format!(
                    "refused, but not at line {line}, `{field}`: {}",
                    message.trim_end()
                ));
            }
            Verdict::Ran(_) => return Err("ran with a value that no field takes".into()),
        }
    }
    Ok(verdict)
}

#[derive(Default)]
struct Tally {
    /// Per kind: cases, refused (exit 2), ran (exit 0).
    kinds: BTreeMap<&'static str, [usize; 3]>,
    /// Outcomes of the runs of the cases that ran.
    outcomes: BTreeMap<String, usize>,
    failures: Vec<String>,
}

impl Tally {
    fn add(&mut self, case: &Case, result: Result<Verdict, String>) {
        let counts = self.kinds.entry(case.mutation.kind).or_default();
        counts[0] += 1;
        match result {
            Ok(Verdict::Refused { .. }) => counts[1] += 1,
            Ok(Verdict::Ran(outcomes)) => {
                counts[2] += 1;
                for o in outcomes {
                    *self.outcomes.entry(o).or_default() += 1;
                }
            }
            Err(e) => self.failures.push(format!(
                "{} ({}, {}): {e}",
                case.file, case.mutation.kind, case.mutation.what
            )),
        }
    }

    fn merge(&mut self, other: Tally) {
        for (k, c) in other.kinds {
            let mine = self.kinds.entry(k).or_default();
            for i in 0..3 {
                mine[i] += c[i];
            }
        }
        for (o, n) in other.outcomes {
            *self.outcomes.entry(o).or_default() += n;
        }
        self.failures.extend(other.failures);
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "thousands of runs: in release only, `make fuzz`"
)]
fn every_mutation_of_every_shipped_scenario_runs_or_is_refused() {
    let cases = cases();
    let started = Instant::now();
    let mut tally = Tally::default();
    thread::scope(|s| {
        let workers: Vec<_> = (0..THREADS)
            .map(|t| {
                let cases = &cases;
                s.spawn(move || {
                    let mut tally = Tally::default();
                    for case in cases.iter().skip(t).step_by(THREADS) {
                        tally.add(case, run(case));
                    }
                    tally
                })
            })
            .collect();
        for w in workers {
            tally.merge(w.join().unwrap());
        }
    });

    let total: usize = tally.kinds.values().map(|c| c[0]).sum();
    eprintln!(
        "mutation fuzz: {total} cases of {} shipped scenarios in {:.1} s",
        shipped().len(),
        started.elapsed().as_secs_f64()
    );
    eprintln!(
        "  {:<16} {:>6} {:>8} {:>6}",
        "kind", "cases", "refused", "ran"
    );
    for (kind, [n, refused, ran]) in &tally.kinds {
        eprintln!("  {kind:<16} {n:>6} {refused:>8} {ran:>6}");
    }
    eprintln!("  outcomes of the runs: {:?}", tally.outcomes);
    for f in tally.failures.iter().take(100) {
        eprintln!("FAIL {f}");
    }
    assert!(
        tally.failures.is_empty(),
        "{} of {total} cases failed (first ones above)",
        tally.failures.len()
    );
    let values = mutate::VALUES.map(|(kind, ..)| (kind, MINIMUM_PER_VALUE));
    for (kind, least) in MINIMUM.into_iter().chain(values) {
        let n = tally.kinds.get(kind).map_or(0, |c| c[0]);
        assert!(n >= least, "only {n} `{kind}` cases, fewer than {least}");
    }
    assert!(
        total >= MINIMUM_TOTAL,
        "only {total} cases, fewer than {MINIMUM_TOTAL}"
    );
}
