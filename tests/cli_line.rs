//! The built binary, run in a fresh temporary folder per test: the cell-road commands, their
//! files and columns, determinism, and bad input.

mod common;

use common::{header, ok};
use std::path::Path;

/// Must fail with one line naming `needle` and leave nothing in `out` (if given).
fn fails(dir: &Path, args: &[&str], needle: &str, out: Option<&str>) {
    common::fails_one_line(dir, args, &[needle]);
    if let Some(out) = out {
        let p = dir.join(out);
        let left: Vec<_> = std::fs::read_dir(&p)
            .map(|d| d.map(|e| e.unwrap().file_name()).collect())
            .unwrap_or_default();
        assert!(left.is_empty(), "{args:?} left {left:?} in {out}");
    }
}

#[test]
fn train_and_eval_write_the_documented_files() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(
        dir,
        &["train", "line", "--runs", "40", "--seed", "3", "--out", "t"],
    );
    assert!(header(&dir.join("t/training.csv")).starts_with(
        "run,p_enter,p_exit,steps,truncated,return_vehicle,return_city,tx_objects,epsilon_end"
    ));
    let rows = std::fs::read_to_string(dir.join("t/training.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 41);
    let policy: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("t/policy.json")).unwrap()).unwrap();
    for key in ["S0", "S1", "S2", "S3"] {
        assert!(policy["vehicle"]["greedy"][key].is_string(), "{key}");
    }
    assert_eq!(policy["seed"], 3);
    assert_eq!(policy["env"], "line");
    assert!(policy["city"]["greedy"]["in:d>5"].is_string());
    ok(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "t/policy.json",
            "--p-enter",
            "0.05",
            "--seeds",
            "1..2",
            "--out",
            "e",
        ],
    );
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
    for out in ["a", "b"] {
        ok(
            dir,
            &["train", "line", "--runs", "30", "--seed", "9", "--out", out],
        );
        ok(
            dir,
            &[
                "eval",
                "line",
                "--policy",
                &format!("{out}/policy.json"),
                "--seeds",
                "1..2",
                "--out",
                &format!("{out}/e"),
            ],
        );
    }
    let files = [
        "policy.json",
        "training.csv",
        "e/summary.csv",
        "e/trace_learned_0.05_0.5_2.csv",
        "e/trace_full_0.01_0.5_1.csv",
    ];
    for f in files {
        let a = std::fs::read(dir.join("a").join(f)).unwrap();
        let b = std::fs::read(dir.join("b").join(f)).unwrap();
        assert!(a == b, "{f} differs between two runs with the same seed");
    }
    ok(
        dir,
        &[
            "train", "line", "--runs", "30", "--seed", "10", "--out", "c",
        ],
    );
    assert_ne!(
        std::fs::read(dir.join("a/training.csv")).unwrap(),
        std::fs::read(dir.join("c/training.csv")).unwrap()
    );
}

#[test]
fn config_show_round_trips() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let toml = ok(dir, &["config", "show", "line"]);
    for key in [
        "cells = 10000",
        "city_first = 2000",
        "city_last = 7500",
        "d_min = 1",
        "epsilon_decay = 0.9995",
        "learning_rate = 0.01",
        "collision = -50.0",
        "collision = -20.0",
    ] {
        assert!(toml.contains(key), "{key} missing from\n{toml}");
    }
    std::fs::write(dir.join("c.toml"), toml.replace("runs = 1000", "runs = 5")).unwrap();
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
    fails(
        dir,
        &["train", "line", "--runs", "0", "--out", "o"],
        "--runs",
        Some("o"),
    );
    fails(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "optimal",
            "--p-enter",
            "1.5",
            "--out",
            "o",
        ],
        "--p-enter",
        Some("o"),
    );
    fails(
        dir,
        &[
            "eval", "line", "--policy", "optimal", "--p-exit", "NaN", "--out", "o",
        ],
        "--p-exit",
        Some("o"),
    );
    fails(
        dir,
        &[
            "eval", "line", "--policy", "optimal", "--seeds", "5..1", "--out", "o",
        ],
        "--seeds",
        Some("o"),
    );
    fails(
        dir,
        &["eval", "line", "--policy", "missing.json", "--out", "o"],
        "missing.json",
        Some("o"),
    );
    std::fs::write(
        dir.join("corrupt.json"),
        "{\"format\": \"goalcom-policy\", \"vers",
    )
    .unwrap();
    fails(
        dir,
        &["eval", "line", "--policy", "corrupt.json", "--out", "o"],
        "corrupt.json",
        Some("o"),
    );
    std::fs::write(dir.join("bad.toml"), "[road]\ncels = 3\n").unwrap();
    fails(
        dir,
        &["train", "line", "--config", "bad.toml", "--out", "o"],
        "cels",
        Some("o"),
    );
    std::fs::write(dir.join("badp.toml"), "[training]\np_exit = [0.0, 2.0]\n").unwrap();
    fails(
        dir,
        &["train", "line", "--config", "badp.toml", "--out", "o"],
        "training.p_exit",
        Some("o"),
    );
    fails(
        dir,
        &["train", "line", "--config", "nowhere.toml", "--out", "o"],
        "nowhere.toml",
        Some("o"),
    );

    // A policy file for another environment, and one whose table was edited.
    ok(dir, &["train", "line", "--runs", "3", "--out", "t"]);
    let text = std::fs::read_to_string(dir.join("t/policy.json")).unwrap();
    std::fs::write(
        dir.join("grid.json"),
        text.replace("\"env\": \"line\"", "\"env\": \"grid\""),
    )
    .unwrap();
    fails(
        dir,
        &["eval", "line", "--policy", "grid.json", "--out", "o"],
        "grid",
        Some("o"),
    );
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["vehicle"]["q"][0] = serde_json::json!([1.0, 2.0]);
    std::fs::write(dir.join("short.json"), v.to_string()).unwrap();
    fails(
        dir,
        &["eval", "line", "--policy", "short.json", "--out", "o"],
        "q-table",
        Some("o"),
    );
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
