//! The built binary on the semantic grid: `train grid`, `eval grid`, `config show grid`, their
//! files and columns, determinism and bad input (one clear line, nothing left behind).

mod common;

use common::{header, ok};
use std::path::Path;

/// Must fail with one line naming every needle and leave no output behind.
fn fails(dir: &Path, args: &[&str], needles: &[&str]) {
    common::fails_one_line(dir, args, needles);
    assert!(!dir.join("o").exists(), "{args:?} left output behind");
}

#[test]
fn train_and_eval_grid_write_the_cell_road_files() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(
        dir,
        &["train", "grid", "--runs", "50", "--seed", "2", "--out", "t"],
    );
    assert!(header(&dir.join("t/training.csv")).starts_with(
        "run,p_enter,p_exit,steps,truncated,return_vehicle,return_city,tx_objects,epsilon_end"
    ));
    let training = std::fs::read_to_string(dir.join("t/training.csv")).unwrap();
    assert_eq!(training.lines().count(), 51);
    assert!(
        training.lines().nth(1).unwrap().split(',').nth(2) == Some(""),
        "p_exit not empty"
    );
    let policy: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("t/policy.json")).unwrap()).unwrap();
    assert_eq!(policy["env"], "grid");
    assert!(policy["city"]["greedy"]["in:d>8"].is_string());
    ok(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "t/policy.json",
            "--seeds",
            "1..2",
            "--out",
            "e",
        ],
    );
    assert!(header(&dir.join("e/summary.csv")).starts_with(
        "policy,seed,p_enter,p_exit,steps,travel_time,arrived,tx_objects,full_objects,min_observed_distance,min_true_distance,observed_violations,true_violations,truncated,return_vehicle,return_city,observed_violations_in_range,true_violations_in_range,unavoidable_violations"
    ));
    let summary = std::fs::read_to_string(dir.join("e/summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 1 + 4 * 2 * 2, "{summary}");
    assert!(summary.lines().nth(1).unwrap().split(',').nth(3) == Some(""));
    for policy in ["learned", "optimal", "full", "silent"] {
        let trace = dir.join(format!("e/trace_{policy}_0.45_2.csv"));
        assert!(
            header(&trace).contains("min_observed_distance,min_true_distance,pedestrians_in_range")
        );
    }
    // Same seed, same bytes.
    ok(
        dir,
        &[
            "train", "grid", "--runs", "50", "--seed", "2", "--out", "t2",
        ],
    );
    ok(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "t2/policy.json",
            "--seeds",
            "1..2",
            "--out",
            "e2",
        ],
    );
    for f in ["t/policy.json", "t/training.csv"] {
        let g = f.replace("t/", "t2/");
        assert!(std::fs::read(dir.join(f)).unwrap() == std::fs::read(dir.join(g)).unwrap());
    }
    for f in ["summary.csv", "trace_learned_0.35_1.csv"] {
        assert!(
            std::fs::read(dir.join("e").join(f)).unwrap()
                == std::fs::read(dir.join("e2").join(f)).unwrap(),
            "{f} differs"
        );
    }
}

#[test]
fn config_show_grid_round_trips() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let toml = ok(dir, &["config", "show", "grid"]);
    for key in [
        "length = 250.0",
        "crosswalks = [90.0, 150.0]",
        "p_crosswalk = 0.8",
        "d_min = 3.0",
        "near = 4.0",
        "far = 8.0",
        "collision = -200.0",
        "collision = -50.0",
        "epsilon_decay = 0.9995",
    ] {
        assert!(toml.contains(key), "{key} missing from\n{toml}");
    }
    std::fs::write(dir.join("c.toml"), toml.replace("runs = 1000", "runs = 4")).unwrap();
    ok(dir, &["train", "grid", "--config", "c.toml", "--out", "t"]);
    let rows = std::fs::read_to_string(dir.join("t/training.csv")).unwrap();
    assert_eq!(rows.lines().count(), 5);
}

#[test]
fn bad_grid_input_gets_one_clear_line() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    fails(
        dir,
        &["train", "grid", "--runs", "0", "--out", "o"],
        &["--runs"],
    );
    fails(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "optimal",
            "--p-enter",
            "1.5",
            "--out",
            "o",
        ],
        &["--p-enter"],
    );
    fails(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "optimal",
            "--p-enter=-0.1",
            "--out",
            "o",
        ],
        &["--p-enter"],
    );
    std::fs::write(dir.join("bad.toml"), "[road]\ncrosswalk = [3.0]\n").unwrap();
    fails(
        dir,
        &["train", "grid", "--config", "bad.toml", "--out", "o"],
        &["bad.toml", "crosswalk"],
    );
    ok(dir, &["train", "line", "--runs", "2", "--out", "l"]);
    fails(
        dir,
        &["eval", "grid", "--policy", "l/policy.json", "--out", "o"],
        &["l/policy.json", "line"],
    );
    ok(dir, &["train", "grid", "--runs", "2", "--out", "g"]);
    fails(
        dir,
        &["eval", "line", "--policy", "g/policy.json", "--out", "o"],
        &["g/policy.json", "grid"],
    );
}
