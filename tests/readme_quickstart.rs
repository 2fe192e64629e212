//! The README's quickstart runs as written: every `sh` block of its "Quickstart" section, with
//! the plan of its `toml` block saved as `plan.toml`, in a fresh folder that holds the shipped
//! scenarios (`sumo/`), with `goalcom` on PATH. A failing command fails the test with the
//! command's output.

mod common;

use std::path::Path;
use std::process::Command;

#[test]
fn every_quickstart_command_runs_as_written() {
    let project = common::project();
    let readme = std::fs::read_to_string(project.join("README.md")).unwrap();
    let heading = "## Quickstart";
    let scripts = common::blocks(&readme, heading, "sh");
    let plans = common::blocks(&readme, heading, "toml");
    assert!(scripts.len() >= 3, "the quickstart lost its commands");
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    std::os::unix::fs::symlink(project.join("sumo"), dir.join("sumo")).unwrap();
    if let Some(plan) = plans.first() {
        std::fs::write(dir.join("plan.toml"), plan).unwrap();
    }
    let bin = Path::new(env!("CARGO_BIN_EXE_goalcom")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let since = common::truth::before_now();
    for script in scripts {
        let out = Command::new("sh")
            .arg("-ec")
            .arg(&script)
            .current_dir(dir)
            .env("PATH", &path)
            .env(common::truth::ENV, "1")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README quickstart failed:\n{script}\n--- stdout\n{}\n--- stderr\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // SUMO is the ground truth on every run the quickstart made.
    assert!(
        common::truth::check_runs(dir, since) > 0,
        "the quickstart ran no SUMO run"
    );
    // What the quickstart says it writes.
    for file in [
        "out/grid/policy.json",
        "out/normal/summary.csv",
        "out/batch/results.csv",
    ] {
        assert!(dir.join(file).is_file(), "{file} was not written");
    }
}
