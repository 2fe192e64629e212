//! docs/sumo.md's complete "your own network" example runs exactly as written: its `sh` block
//! (netgenerate, randomTrips, an EV, two cameras, a `.sumocfg`, then `goalcom sumo` with `-c`
//! and with `-n -r -a`), in a fresh folder that stands for the checkout (its `.venv` linked),
//! with `goalcom` on PATH. Both runs arrive and agree with SUMO's own collision output.

mod common;

#[test]
fn the_own_network_example_runs_as_written() {
    let project = common::project();
    let doc = std::fs::read_to_string(project.join("docs/sumo.md")).unwrap();
    let scripts = common::blocks(&doc, "## Your own network", "sh");
    assert_eq!(scripts.len(), 1, "one copyable block");
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    // The pinned runtime exists once any SUMO command ran: make sure, as a user would have.
    let cfg = project.join("sumo/default/normal.sumocfg");
    common::ok(
        dir,
        &["sumo", "-c", cfg.to_str().unwrap(), "--out", "first"],
    );
    std::os::unix::fs::symlink(project.join(".venv"), dir.join(".venv")).unwrap();
    let since = common::truth::before_now();
    let out = common::run_script(dir, &scripts[0], "docs/sumo.md's own-network example");
    let result = dir.join("out/mynet/result");
    assert_eq!(common::truth::check_runs(&result, since), 2);
    let rows = common::rows(&result.join("summary.csv"));
    assert_eq!(rows.len(), 2);
    for r in &rows {
        assert_eq!(r["arrived"], "true", "{r:?}");
    }
    // The EV's vType is right, so no warning about it.
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("warning"), "{err}");
}
