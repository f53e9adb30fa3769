//! What `nsb run` leaves in its output directory when it fails, and what it
//! does when stdout or stderr cannot be written (`/dev/full`).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn paper() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper.toml")
}

fn nsb() -> Command {
    Command::new(env!("CARGO_BIN_EXE_nsb"))
}

/// Every entry of `dir` with its bytes (`<dir>` for a directory), sorted.
fn listing(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let bytes = if p.is_dir() {
                b"<dir>".to_vec()
            } else {
                fs::read(&p).unwrap()
            };
            (name, bytes)
        })
        .collect();
    v.sort();
    v
}

fn run(file: &Path, out: &Path) -> Output {
    nsb()
        .arg("run")
        .arg(file)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn a_failed_run_writes_nothing_and_leaves_the_old_files_as_they_were() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    assert!(run(&paper(), &out).status.success());
    // The same scenario with another avoidance gain λ1: every file would change.
    let changed = dir.path().join("paper.toml");
    let text = fs::read_to_string(paper()).unwrap();
    assert!(text.contains("gain = 10.0 "));
    fs::write(&changed, text.replace("gain = 10.0 ", "gain = 5.0 ")).unwrap();
    // One of the names it writes, in the middle of the list, taken by a directory.
    for taken in [
        "paper-nsb.csv",
        "paper-summary.json",
        "paper-activation.svg",
    ] {
        fs::remove_file(out.join(taken)).unwrap();
        fs::create_dir(out.join(taken)).unwrap();
        let before = listing(&out);
        let done = run(&changed, &out);
        assert_eq!(done.status.code(), Some(1), "{taken}");
        let stderr = String::from_utf8_lossy(&done.stderr);
        assert!(
            stderr.contains(&format!("{taken}: cannot write: a directory has that name")),
            "{stderr}"
        );
        assert!(done.stdout.is_empty(), "{taken}: a table for a failed run");
        assert_eq!(listing(&out), before, "{taken}: the directory changed");
        fs::remove_dir(out.join(taken)).unwrap();
    }
    // Unblocked, the changed run replaces every file.
    let before = listing(&out);
    assert!(run(&changed, &out).status.success());
    let after = listing(&out);
    let names = |l: &[(String, Vec<u8>)]| l.iter().map(|e| e.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&after).len(), 10);
    for (name, bytes) in &after {
        let old = before.iter().find(|e| &e.0 == name);
        assert!(old.is_none_or(|o| &o.1 != bytes), "{name} unchanged");
    }
}

#[test]
fn a_failed_run_keeps_an_existing_output_directory_and_adds_nothing_to_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new/out");
    fs::create_dir_all(&out).unwrap();
    fs::create_dir(out.join("paper-trajectory.svg")).unwrap();
    // `new/out` existed: it stays, with nothing new in it (no temporaries either).
    assert_eq!(run(&paper(), &out).status.code(), Some(1));
    assert_eq!(listing(&out).len(), 1);
}

#[cfg(target_os = "linux")]
fn full() -> Stdio {
    Stdio::from(fs::File::create("/dev/full").unwrap())
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stdout_is_exit_1_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let file = paper();
    let cases: Vec<Vec<&std::ffi::OsStr>> = vec![
        vec!["check".as_ref(), file.as_os_str()],
        vec!["--help".as_ref()],
        vec!["--version".as_ref()],
        vec!["run".as_ref(), "--help".as_ref()],
        vec![
            "run".as_ref(),
            file.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
        ],
    ];
    for args in cases {
        let done = nsb().args(&args).stdout(full()).output().unwrap();
        let stderr = String::from_utf8_lossy(&done.stderr);
        assert_eq!(done.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: cannot write to stdout: No space left on device"),
            "{args:?}: {stderr}"
        );
    }
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stderr_changes_no_exit_code() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let file = paper();
    let missing = dir.path().join("missing.toml");
    let cases: Vec<(Vec<&std::ffi::OsStr>, i32)> = vec![
        // Success: the table on stdout, "wrote 10 files" lost.
        (
            vec![
                "run".as_ref(),
                file.as_os_str(),
                "--out".as_ref(),
                out.as_os_str(),
            ],
            0,
        ),
        // Bad input: the message lost, the exit code kept.
        (vec!["check".as_ref(), missing.as_os_str()], 2),
        (vec!["run".as_ref(), missing.as_os_str()], 2),
        (vec!["--no-such-flag".as_ref()], 2),
    ];
    for (args, code) in cases {
        let done = nsb().args(&args).stderr(full()).output().unwrap();
        assert_eq!(done.status.code(), Some(code), "{args:?}");
    }
    assert_eq!(listing(&out).len(), 10);
    // Both full: the exit code says what happened.
    let done = nsb()
        .args(["check".as_ref(), file.as_os_str()])
        .stdout(full())
        .stderr(full())
        .output();
    assert_eq!(done.unwrap().status.code(), Some(1));
}
