//! The built binary, run in a fresh temporary folder per test: the cell-road commands, their
//! files and columns, determinism, and bad input.

mod common;

use common::{header, ok};
use goalcom::road::config::LineConfig;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Must fail with one line naming every needle and leave nothing in `out` (if given).
fn fails(dir: &Path, args: &[&str], needles: &[&str], out: Option<&str>) {
    common::fails_one_line(dir, args, needles);
    if let Some(out) = out {
        let p = dir.join(out);
        let left: Vec<_> = std::fs::read_dir(&p)
            .map(|d| d.map(|e| e.unwrap().file_name()).collect())
            .unwrap_or_default();
        assert!(left.is_empty(), "{args:?} left {left:?} in {out}");
    }
}

/// Training runs and seed of the binary's one trained pair.
const RUNS: u32 = 30;
const SEED: u64 = 9;

/// `train line --runs RUNS --seed SEED`, once for every test here.
fn trained() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let (runs, seed) = (RUNS.to_string(), SEED.to_string());
    common::train_once(&DIR, &["line", "--runs", &runs, "--seed", &seed])
}

/// `eval line --policy POLICY --seeds 1..2 EXTRA… --out OUT` in `dir`.
fn eval(dir: &Path, policy: &Path, extra: &[&str], out: &str) {
    let mut args = vec!["eval", "line", "--policy", policy.to_str().unwrap()];
    args.extend(["--seeds", "1..2"]);
    args.extend_from_slice(extra);
    args.extend(["--out", out]);
    ok(dir, &args);
}

#[test]
fn train_and_eval_write_the_documented_files() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let t = trained();
    assert!(header(&t.join("training.csv")).starts_with(
        "run,p_enter,p_exit,steps,truncated,return_vehicle,return_city,tx_objects,epsilon_end"
    ));
    let rows = std::fs::read_to_string(t.join("training.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + RUNS as usize);
    let policy: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(t.join("policy.json")).unwrap()).unwrap();
    for key in ["S0", "S1", "S2", "S3"] {
        assert!(policy["vehicle"]["greedy"][key].is_string(), "{key}");
    }
    assert_eq!(policy["seed"], SEED);
    assert_eq!(policy["env"], "line");
    assert!(policy["city"]["greedy"]["in:d>5"].is_string());
    eval(dir, &t.join("policy.json"), &["--p-enter", "0.05"], "e");
    assert!(header(&dir.join("e/summary.csv")).starts_with(
        "policy,seed,p_enter,p_exit,steps,travel_time,arrived,tx_objects,full_objects,min_observed_distance,min_true_distance,observed_violations,true_violations"
    ));
    let summary = std::fs::read_to_string(dir.join("e/summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 1 + 4 * 2, "{summary}");
    for policy in ["learned", "optimal", "full", "silent"] {
        let trace = dir.join(format!("e/trace_{policy}_0.05_0.5_1.csv"));
        assert!(header(&trace).starts_with(
            "step,time,position,speed,state,action,in_city_range,tx_objects,full_objects,min_observed_distance,min_true_distance"
        ));
    }
    // One baseline alone.
    ok(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "silent",
            "--p-enter",
            "0.01",
            "--seeds",
            "4",
            "--out",
            "s",
        ],
    );
    let summary = std::fs::read_to_string(dir.join("s/summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 2);
    assert!(dir.join("s/trace_silent_0.01_0.5_4.csv").exists());
}

#[test]
fn same_seed_same_bytes() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let (runs, seed) = (RUNS.to_string(), SEED.to_string());
    ok(
        dir,
        &[
            "train", "line", "--runs", &runs, "--seed", &seed, "--out", "b",
        ],
    );
    eval(dir, &trained().join("policy.json"), &[], "a/e");
    eval(dir, &dir.join("b/policy.json"), &[], "b/e");
    for f in ["policy.json", "training.csv"] {
        let a = std::fs::read(trained().join(f)).unwrap();
        let b = std::fs::read(dir.join("b").join(f)).unwrap();
        assert!(a == b, "{f} differs between two runs with the same seed");
    }
    for f in [
        "e/summary.csv",
        "e/trace_learned_0.05_0.5_2.csv",
        "e/trace_full_0.01_0.5_1.csv",
    ] {
        let a = std::fs::read(dir.join("a").join(f)).unwrap();
        let b = std::fs::read(dir.join("b").join(f)).unwrap();
        assert!(a == b, "{f} differs between two runs with the same seed");
    }
    let other = (SEED + 1).to_string();
    ok(
        dir,
        &[
            "train", "line", "--runs", &runs, "--seed", &other, "--out", "c",
        ],
    );
    assert_ne!(
        std::fs::read(trained().join("training.csv")).unwrap(),
        std::fs::read(dir.join("c/training.csv")).unwrap()
    );
}

#[test]
fn config_show_round_trips() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let toml = ok(dir, &["config", "show", "line"]);
    let defaults = LineConfig::default();
    assert_eq!(
        LineConfig::from_toml(&toml, "config show line").unwrap(),
        defaults,
        "{toml}"
    );
    let runs = format!("runs = {}", defaults.training.runs);
    assert!(toml.contains(&runs), "{runs} missing from\n{toml}");
    std::fs::write(dir.join("c.toml"), toml.replace(&runs, "runs = 5")).unwrap();
    ok(dir, &["train", "line", "--config", "c.toml", "--out", "t"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("t/training.csv"))
            .unwrap()
            .lines()
            .count(),
        6
    );
}

#[test]
fn bad_input_gets_one_clear_line() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let defaults = LineConfig::default();
    // Files with one bad key or value each, named by what the error must name.
    std::fs::write(dir.join("bad.toml"), "[road]\ncels = 3\n").unwrap();
    let p_exit = &defaults.training.p_exit;
    let (lo, too_high) = (p_exit[0], 1.0 + p_exit[1]);
    std::fs::write(
        dir.join("badp.toml"),
        format!("[training]\np_exit = [{lo:?}, {too_high:?}]\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("corrupt.json"),
        "{\"format\": \"goalcom-policy\", \"vers",
    )
    .unwrap();
    // A policy file for another environment, and one whose table was edited.
    let text = std::fs::read_to_string(trained().join("policy.json")).unwrap();
    std::fs::write(
        dir.join("grid.json"),
        text.replace("\"env\": \"line\"", "\"env\": \"grid\""),
    )
    .unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["vehicle"]["q"][0] = serde_json::json!([1.0, 2.0]);
    std::fs::write(dir.join("short.json"), v.to_string()).unwrap();

    let too_much = (1.0 + defaults.training.p_enter[1]).to_string();
    let eval = |extra: &'static [&'static str]| [&["eval", "line"][..], extra].concat();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["train", "line", "--runs", "0"], vec!["--runs", "0"]),
        (
            [eval(&["--policy", "optimal", "--p-enter"]), vec![&too_much]].concat(),
            vec!["--p-enter", &too_much],
        ),
        (
            eval(&["--policy", "optimal", "--p-exit", "NaN"]),
            vec!["--p-exit", "NaN"],
        ),
        (
            eval(&["--policy", "optimal", "--seeds", "5..1"]),
            vec!["--seeds", "5..1"],
        ),
        (
            eval(&["--policy", "optimal", "--seeds", "-2..1"]),
            vec!["--seeds", "negative"],
        ),
        (eval(&["--policy", "missing.json"]), vec!["missing.json"]),
        (eval(&["--policy", "corrupt.json"]), vec!["corrupt.json"]),
        (
            vec!["train", "line", "--config", "bad.toml"],
            vec!["bad.toml", "cels"],
        ),
        (
            vec!["train", "line", "--config", "badp.toml"],
            vec!["training.p_exit"],
        ),
        (
            vec!["train", "line", "--config", "nowhere.toml"],
            vec!["nowhere.toml"],
        ),
        (eval(&["--policy", "grid.json"]), vec!["grid.json", "grid"]),
        (eval(&["--policy", "short.json"]), vec!["q-table"]),
        (vec!["train", "sumo"], vec!["train sumo", "grid"]),
    ];
    for (mut args, needles) in cases {
        args.extend(["--out", "o"]);
        fails(dir, &args, &needles, Some("o"));
    }
}

#[test]
fn message_bytes_follow_the_encoding() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "full",
            "--p-enter",
            "0.05",
            "--seeds",
            "2",
            "--out",
            "e",
        ],
    );
    let m = goalcom::message::MessageConfig::default();
    let trace = common::rows(&dir.join("e/trace_full_0.05_0.5_2.csv"));
    let (mut tx, mut full) = (0u64, 0u64);
    for r in &trace {
        let objects: u32 = r["tx_objects"].parse().unwrap();
        let bytes: u32 = r["tx_bytes"].parse().unwrap();
        assert_eq!(bytes, m.bytes(objects), "{r:?}");
        assert_eq!(bytes == 0, objects == 0);
        tx += bytes as u64;
        full += r["full_bytes"].parse::<u64>().unwrap();
    }
    let summary = &common::rows(&dir.join("e/summary.csv"))[0];
    assert_eq!(summary["tx_bytes"], tx.to_string());
    assert_eq!(summary["full_bytes"], full.to_string());
    assert!(tx > 0);
}
