//! The README's quickstart runs as written: every `sh` block of its "Quickstart" section, with
//! the plan of its `toml` block saved as `plan.toml`, in a fresh folder that holds the shipped
//! scenarios (`sumo/`), with `goalcom` on PATH. A failing command fails the test with the
//! command's output.

mod common;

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
    let since = common::truth::before_now();
    for script in scripts {
        common::run_script(dir, &script, "README quickstart");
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
