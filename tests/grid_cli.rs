//! The built binary on the semantic grid: `train grid`, `eval grid`, `config show grid`, their
//! files and columns, determinism and bad input (one clear line, nothing left behind).

mod common;

use common::{header, ok};
use goalcom::grid::config::GridConfig;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Training runs and seed of the binary's one trained grid pair.
const RUNS: u32 = 50;
const SEED: u64 = 2;

/// `train grid --runs RUNS --seed SEED`, once for every test here.
fn trained() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let (runs, seed) = (RUNS.to_string(), SEED.to_string());
    common::train_once(&DIR, &["grid", "--runs", &runs, "--seed", &seed])
}

/// Must fail with one line naming every needle and leave no output behind.
fn fails(dir: &Path, args: &[&str], needles: &[&str]) {
    common::fails_one_line(dir, args, needles);
    assert!(!dir.join("o").exists(), "{args:?} left output behind");
}

#[test]
fn train_and_eval_grid_write_the_cell_road_files() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let t = trained();
    let policy_file = t.join("policy.json");
    let policy_file = policy_file.to_str().unwrap();
    assert!(header(&t.join("training.csv")).starts_with(
        "run,p_enter,p_exit,steps,truncated,return_vehicle,return_city,tx_objects,epsilon_end"
    ));
    let training = std::fs::read_to_string(t.join("training.csv")).unwrap();
    assert_eq!(training.lines().count(), 1 + RUNS as usize);
    assert!(
        training.lines().nth(1).unwrap().split(',').nth(2) == Some(""),
        "p_exit not empty"
    );
    let policy: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(t.join("policy.json")).unwrap()).unwrap();
    assert_eq!(policy["env"], "grid");
    assert_eq!(policy["seed"], SEED);
    assert!(policy["city"]["greedy"]["in:d>8"].is_string());
    ok(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            policy_file,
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
    let (runs, seed) = (RUNS.to_string(), SEED.to_string());
    ok(
        dir,
        &[
            "train", "grid", "--runs", &runs, "--seed", &seed, "--out", "t2",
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
    for f in ["policy.json", "training.csv"] {
        let again = std::fs::read(dir.join("t2").join(f)).unwrap();
        assert!(std::fs::read(t.join(f)).unwrap() == again, "{f} differs");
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
    let defaults = GridConfig::default();
    assert_eq!(
        GridConfig::from_toml(&toml, "config show grid").unwrap(),
        defaults,
        "{toml}"
    );
    let runs = format!("runs = {}", defaults.training.runs);
    assert!(toml.contains(&runs), "{runs} missing from\n{toml}");
    std::fs::write(dir.join("c.toml"), toml.replace(&runs, "runs = 4")).unwrap();
    ok(dir, &["train", "grid", "--config", "c.toml", "--out", "t"]);
    let rows = std::fs::read_to_string(dir.join("t/training.csv")).unwrap();
    assert_eq!(rows.lines().count(), 5);
}

#[test]
fn bad_grid_input_gets_one_clear_line() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    std::fs::write(dir.join("bad.toml"), "[road]\ncrosswalk = [3.0]\n").unwrap();
    ok(dir, &["train", "line", "--runs", "2", "--out", "l"]);
    let grid = trained().join("policy.json");
    let grid = grid.to_str().unwrap();
    let defaults = GridConfig::default();
    let too_much = (1.0 + defaults.training.p_enter[1]).to_string();
    let below = format!("--p-enter={}", defaults.training.p_enter[0] - 0.1);
    let eval = |world: &'static str, policy: &'static str| vec!["eval", world, "--policy", policy];
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["train", "grid", "--runs", "0"], vec!["--runs"]),
        (
            [eval("grid", "optimal"), vec!["--p-enter", &too_much]].concat(),
            vec!["--p-enter", &too_much],
        ),
        (
            [eval("grid", "optimal"), vec![&below]].concat(),
            vec!["--p-enter"],
        ),
        (
            vec!["train", "grid", "--config", "bad.toml"],
            vec!["bad.toml", "crosswalk"],
        ),
        (eval("grid", "l/policy.json"), vec!["l/policy.json", "line"]),
        (vec!["eval", "line", "--policy", grid], vec![grid, "grid"]),
        (eval("sumo", "optimal"), vec!["eval sumo", "goalcom sumo"]),
        (
            vec!["config", "show", "sumo"],
            vec!["config show sumo", "grid"],
        ),
    ];
    for (mut args, needles) in cases {
        if args[0] != "config" {
            args.extend(["--out", "o"]);
        }
        fails(dir, &args, &needles);
    }
}
