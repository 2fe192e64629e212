//! Regression: after `cargo run --release -- demo`, `cargo test --release` failed in
//! `doctor_cli`, because the test helpers' SUMO truth check scanned the user's own `out/demo`,
//! whose runs (made without the tests' switch) have no SUMO collision output. The helpers now
//! check only the runs the command under test wrote, and refuse to run in the checkout.

mod common;

use common::{goalcom, project, rows};
use std::process::Command;

#[test]
fn the_helpers_leave_a_users_earlier_runs_alone() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let cfg = cfg.to_str().unwrap();
    // A user's run as the demo makes it: no collision output beside its trace.
    let user = Command::new(env!("CARGO_BIN_EXE_goalcom"))
        .current_dir(d.path())
        .env_remove(common::truth::ENV)
        .args(["sumo", "-c", cfg, "--out", "out/demo/sumo/dense"])
        .output()
        .unwrap();
    assert!(
        user.status.success(),
        "{}",
        String::from_utf8_lossy(&user.stderr)
    );
    let dir = d.path().join("out/demo/sumo/dense");
    let trace = dir.join(&rows(&dir.join("summary.csv"))[0]["trace"]);
    assert!(!common::truth::collision_file(&trace).exists());
    // (file times are a kernel tick coarse: the user's run is a moment in the past)
    std::thread::sleep(std::time::Duration::from_millis(100));
    // A command with no --out (its folder is the whole working directory), then a run that adds
    // a row to the user's summary: both pass, and the new row is checked against SUMO.
    let doctor = goalcom(d.path(), &["doctor"]);
    assert!(
        doctor.status.success(),
        "{}",
        String::from_utf8_lossy(&doctor.stdout)
    );
    common::ok(
        d.path(),
        &[
            "sumo",
            "-c",
            cfg,
            "--seed",
            "2",
            "--out",
            "out/demo/sumo/dense",
        ],
    );
    assert_eq!(rows(&dir.join("summary.csv")).len(), 2);
}

#[test]
#[should_panic(expected = "its own temporary folder")]
fn a_test_may_not_run_goalcom_in_the_checkout() {
    goalcom(&project(), &["doctor"]);
}

#[test]
#[should_panic(expected = "which is not there")]
fn a_new_row_without_its_trace_fails_the_truth_check() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/normal.sumocfg");
    common::ok(
        d.path(),
        &["sumo", "-c", cfg.to_str().unwrap(), "--out", "o"],
    );
    let since = common::truth::before_now();
    let summary = d.path().join("o/summary.csv");
    let text = std::fs::read_to_string(&summary).unwrap();
    let trace = rows(&summary)[0]["trace"].clone();
    std::fs::write(&summary, text.replace(&trace, "trace_gone.csv")).unwrap();
    common::truth::check_runs(&d.path().join("o"), since);
}
