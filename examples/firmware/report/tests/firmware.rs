//! The Cortex-M4F firmware, run under QEMU, prints exactly the lines the host
//! computes: the same `f32` arithmetic, the same libm, bit for bit.
//!
//! Built only with `--features libm-force` (`make firmware` does that), so that
//! the host side uses libm as the firmware does. The test builds and runs the
//! firmware itself (`cargo run --release` in `examples/firmware`, whose runner
//! is `qemu-system-arm`), once with the hardware square root (`hw-sqrt`, the
//! default) and once with libm's software one. Without QEMU it says so and
//! skips, except in CI (`CI=true`), where that is a failure.

use std::env;
use std::path::{Path, PathBuf};
use std::process::Command;

use nsb_firmware_report::lines;

fn firmware_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn qemu_available() -> bool {
    Command::new("qemu-system-arm")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Builds and runs the firmware under QEMU with `extra` cargo arguments and
/// returns its report lines (the output lines that are not `#` comments).
fn firmware_lines(extra: &[&str]) -> Vec<String> {
    let cargo = env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let dir = firmware_dir();
    let out = Command::new(&cargo)
        // The firmware's own target dir, whatever CARGO_TARGET_DIR says: the
        // outer `cargo test` may still hold the lock on the workspace's.
        .env("CARGO_TARGET_DIR", dir.join("target"))
        .current_dir(&dir)
        .args(["run", "--release", "--quiet"])
        .args(extra)
        .output()
        .unwrap_or_else(|e| panic!("cannot start `{cargo} run` in examples/firmware: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "firmware {extra:?} failed ({}):\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_owned)
        .collect()
}

#[test]
fn firmware_output_is_bit_identical_to_the_host() {
    if !qemu_available() {
        assert!(
            env::var("CI").as_deref() != Ok("true"),
            "CI=true but qemu-system-arm is not installed: run scripts/setup.sh"
        );
        eprintln!("SKIPPED: qemu-system-arm is not installed (scripts/setup.sh installs it)");
        return;
    }
    let host: Vec<String> = lines().iter().map(|l| l.as_str().to_owned()).collect();
    for extra in [&[][..], &["--no-default-features"][..]] {
        let firmware = firmware_lines(extra);
        assert_eq!(
            firmware, host,
            "firmware {extra:?} (left) differs from the host (right)"
        );
        eprintln!("firmware {extra:?} == host:\n{}", host.join("\n"));
    }
}
