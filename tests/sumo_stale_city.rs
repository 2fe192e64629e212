//! The extended city state (`[city] state = "stale"`, docs/results.md) in real SUMO at 0.1 s
//! steps with the tracking receiver: a pair trained for a few runs in the co-simulation
//! writes the 30 fresh/stale city states into its policy file, loads and runs end to end, and
//! its trace shows the city in both fresh and stale states (the model of the receiver is fed
//! what was sent: a city that never saw a fresh picture, or never a stale one, would be
//! broken). A fleet is refused (the city models one vehicle's receiver).

mod common;

use common::{fails_one_line, ok, project, rows, sumo_trace};

#[test]
fn a_city_with_the_stale_state_trains_loads_and_runs_in_sumo() {
    let d = tempfile::tempdir().unwrap();
    let toml = d.path().join("stale.toml");
    std::fs::write(
        &toml,
        "[receiver]\ntracking = true\n[city]\nstate = \"stale\"\n",
    )
    .unwrap();
    let (cfg, grid) = (
        project().join("sumo/default/dense.sumocfg"),
        toml.to_str().unwrap().to_string(),
    );
    let c = cfg.to_str().unwrap();
    let tail = ["--", "--step-length", "0.1"];
    let train = ["train", "sumo", "-c", c, "--runs", "3", "--seed", "1"];
    let argv = [&train[..], &["--grid-config", &grid, "--out", "t"], &tail].concat();
    ok(d.path(), &argv);
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("t/policy.json")).unwrap())
            .unwrap();
    assert_eq!(file["config"]["city"]["state"], "stale");
    let states = file["city"]["states"].as_array().unwrap();
    assert_eq!(states.len(), 30, "{states:?}");
    assert_eq!(states[5], "in:none:fresh");
    assert_eq!(states[20], "in:none:stale");
    let policy = d.path().join("t/policy.json");
    let p = policy.to_str().unwrap();
    let run = ["sumo", "-c", c, "--policy", p, "--seed", "1", "--out", "r"];
    ok(d.path(), &[&run[..], &tail].concat());
    let row = rows(&d.path().join("r/summary.csv")).remove(0);
    let trace = rows(&sumo_trace(&d.path().join("r"), &row));
    assert!(!trace.is_empty());
    let seen = |suffix: &str| trace.iter().any(|r| r["city_state"].ends_with(suffix));
    assert!(seen(":fresh") && seen(":stale"), "both fresh and stale");
    assert!(trace
        .iter()
        .all(|r| r["city_state"].ends_with("fresh") || r["city_state"].ends_with("stale")));
    let fleet_cfg = project().join("sumo/default/fleet_dense.sumocfg");
    let f = fleet_cfg.to_str().unwrap();
    let fleet = [
        "sumo",
        "-c",
        f,
        "--policy",
        p,
        "--ev-type",
        "fleetType",
        "--out",
        "f",
    ];
    fails_one_line(d.path(), &fleet, &["city.state", "single vehicle"]);
    assert!(!d.path().join("f").exists());
}
