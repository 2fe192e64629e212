//! `goalcom sumo --policy python:MODULE:FUNCTION` and `--vehicle python:MODULE:FUNCTION`: a
//! Python callable as the city or the vehicle, through the real binary and real libsumo (the
//! module lives in the test's folder, the run's current folder).

mod common;

use common::{fails_one_line, ok, project, rows};
use std::collections::HashMap;
use std::path::Path;

const MODULE: &str = "\
TABLE1 = [1, 0, 1, 2]  # S0 slow, S1 idle, S2 slow, S3 fast


def table1(state):
    return TABLE1[state]


def nearest(state):
    return 1


def boom(state):
    raise RuntimeError('boom in state %d' % state)


def out_of_range(state):
    return 7
";

/// Callables on the rich observation (`--python-observation rich`); each logs what it was
/// called with, one JSON line per call, into `calls_<name>.jsonl` in the run's folder.
const RICH: &str = "\
import json

import numpy as np


def log(name, obs):
    with open('calls_%s.jsonl' % name, 'a') as f:
        f.write(json.dumps({'type': type(obs).__name__, 'dtype': str(getattr(obs, 'dtype', '')),
                            'obs': [float(x) for x in obs]}) + '\\n')


def fast(obs):  # ignores what it sees
    log('fast', obs)
    return 2


def fast_state(state):
    log('fast_state', [state])
    return 2


def slots(obs):
    return (len(obs) - 2) // 6


def send_all(obs):
    log('send_all', obs)
    return np.ones(slots(obs), dtype=np.int8)


def send_none(obs):
    log('send_none', obs)
    return [0] * slots(obs)


def nearest_state(state):
    return 1


def none_state(state):
    log('none_state', [state])
    return 0


def short_mask(obs):
    return [1]
";

/// The calls `name` logged in `dir`: each observation (`type`, `dtype`, `obs`).
fn calls(dir: &Path, name: &str) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(dir.join(format!("calls_{name}.jsonl"))).unwrap_or_default();
    text.lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// A rich observation's slots, checked as docs/python.md says them: `2 + 6K` values, present
/// slots first and nearest first, empty ones zero; returns how many are present.
fn present_slots(call: &serde_json::Value, k: usize) -> usize {
    assert_eq!(call["type"], "ndarray", "a numpy array");
    assert_eq!(call["dtype"], "float32");
    let obs: Vec<f64> = serde_json::from_value(call["obs"].clone()).unwrap();
    assert_eq!(obs.len(), 2 + 6 * k, "own speed, load, {k} slots");
    let slots: Vec<&[f64]> = obs[2..].chunks(6).collect();
    let n = slots.iter().take_while(|s| s[0] == 1.0).count();
    assert!(
        slots[n..].iter().all(|s| s.iter().all(|&x| x == 0.0)),
        "{obs:?}"
    );
    let dist: Vec<f64> = slots[..n].iter().map(|s| s[1].hypot(s[2])).collect();
    assert!(dist.windows(2).all(|w| w[1] >= w[0] - 1e-3), "{dist:?}");
    n
}

/// `goalcom sumo` on the default normal scenario at seed 3 into `dir/out` with `extra`; the
/// summary row and the trace's bytes.
fn sumo(dir: &Path, out: &str, extra: &[&str]) -> (HashMap<String, String>, Vec<u8>) {
    let cfg = project().join("sumo/default/normal.sumocfg");
    let mut args = vec![
        "sumo",
        "-c",
        cfg.to_str().unwrap(),
        "--seed",
        "3",
        "--out",
        out,
    ];
    args.extend(extra);
    ok(dir, &args);
    let row = rows(&dir.join(out).join("summary.csv")).remove(0);
    let trace = std::fs::read(common::sumo_trace(&dir.join(out), &row)).unwrap();
    (row, trace)
}

#[test]
fn a_python_vehicle_drives_as_the_table_it_returns_and_a_python_city_sends() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("mypolicy.py"), MODULE).unwrap();
    let (builtin, builtin_trace) = sumo(d.path(), "builtin", &["--policy", "optimal"]);
    let (py, py_trace) = sumo(
        d.path(),
        "py",
        &["--policy", "optimal", "--vehicle", "python:mypolicy:table1"],
    );
    for (k, v) in &builtin {
        if k != "trace" {
            assert_eq!(
                &py[k], v,
                "{k}: the Python Table 1 vehicle drives as the built-in one"
            );
        }
    }
    assert_eq!(py_trace, builtin_trace, "the same trace, step for step");
    assert_ne!(
        py["trace"], builtin["trace"],
        "--vehicle is part of the run's key"
    );

    let (city, _) = sumo(d.path(), "city", &["--policy", "python:mypolicy:nearest"]);
    assert_eq!(city["policy"], "python");
    assert!(
        city["trace"].starts_with("trace_python_3_"),
        "{}",
        city["trace"]
    );
    assert!(
        city["tx_objects"].parse::<u64>().unwrap() > 0,
        "the city sent"
    );
}

#[test]
fn a_failing_python_policy_is_one_line_naming_it_and_writes_nothing() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("mypolicy.py"), MODULE).unwrap();
    let cfg = project().join("sumo/default/normal.sumocfg");
    let cfg = cfg.to_str().unwrap();
    let cases: [(&str, &str, &[&str]); 5] = [
        (
            "--vehicle",
            "python:mypolicy:boom",
            &[
                "--vehicle python:mypolicy:boom",
                "RuntimeError: boom in state",
            ],
        ),
        (
            "--vehicle",
            "python:mypolicy:out_of_range",
            &["returned 7 in state", "not an action index"],
        ),
        (
            "--policy",
            "python:nomodule:f",
            &["--policy python:nomodule:f", "ModuleNotFoundError"],
        ),
        (
            "--policy",
            "python:mypolicy:nothere",
            &["AttributeError", "nothere"],
        ),
        (
            "--policy",
            "python:mypolicy",
            &["give python:MODULE:FUNCTION"],
        ),
    ];
    for (flag, spec, needles) in cases {
        let out = format!("out_{}", spec.replace(':', "_"));
        let mut args = vec!["sumo", "-c", cfg, "--seed", "3", "--out", &out, flag, spec];
        if flag == "--vehicle" {
            args.extend(["--policy", "optimal"]);
        }
        fails_one_line(d.path(), &args, needles);
        assert!(
            !d.path().join(&out).join("summary.csv").exists(),
            "{spec}: wrote a summary"
        );
    }
}

#[test]
fn a_rich_python_vehicle_sees_its_slots_and_drives_as_the_same_choices_on_the_state() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("rich.py"), RICH).unwrap();
    let (state, state_trace) = sumo(d.path(), "state", &["--vehicle", "python:rich:fast_state"]);
    let rich = [
        "--vehicle",
        "python:rich:fast",
        "--python-observation",
        "rich",
        "--python-slots",
        "5",
    ];
    let (row, trace) = sumo(d.path(), "rich", &rich);
    for (k, v) in &state {
        if k != "trace" {
            assert_eq!(
                &row[k], v,
                "{k}: the observation changes nothing but the callable's"
            );
        }
    }
    assert_eq!(trace, state_trace, "the same trace, step for step");
    assert_ne!(
        row["trace"], state["trace"],
        "the observation is part of the key"
    );
    let steps: usize = row["steps"].parse().unwrap();
    let seen = calls(d.path(), "fast");
    assert_eq!(seen.len(), steps, "asked once every step");
    assert_eq!(calls(d.path(), "fast_state").len(), steps);
    let known: Vec<usize> = seen.iter().map(|c| present_slots(c, 5)).collect();
    assert!(known.iter().any(|&n| n > 0), "the vehicle knew of someone");
    let speeds = seen.iter().map(|c| c["obs"][0].as_f64().unwrap());
    assert!(speeds.clone().any(|v| v > 0.0) && speeds.clone().all(|v| v >= 0.0));
}

#[test]
fn a_rich_python_city_sends_its_mask_in_the_steps_a_table_city_decides() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("rich.py"), RICH).unwrap();
    let rich = |name: &str| {
        [
            "--policy".to_string(),
            format!("python:rich:{name}"),
            "--python-observation".into(),
            "rich".into(),
        ]
    };
    let run = |name: &str| {
        let args = rich(name);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        sumo(d.path(), name, &args).0
    };
    let all = run("send_all");
    let asked = calls(d.path(), "send_all");
    let present: usize = asked.iter().map(|c| present_slots(c, 8)).sum();
    let tx: usize = all["tx_objects"].parse().unwrap();
    assert!(tx > 0, "the city sent");
    assert_eq!(tx, present, "every present slot of every decision was sent");
    assert_eq!(all["policy"], "python");

    let none = run("send_none");
    assert_eq!(none["tx_objects"], "0", "an empty mask sends nothing");
    let (silent, _) = sumo(d.path(), "state", &["--policy", "python:rich:none_state"]);
    let decided = calls(d.path(), "none_state").len();
    assert!(decided > 0);
    // Nothing sent either way, so the same drive: asked in the same steps as on the state.
    assert_eq!(
        calls(d.path(), "send_none").len(),
        decided,
        "asked where a table city decides"
    );
    assert_eq!(none["travel_time"], silent["travel_time"]);
}

#[test]
fn the_rich_observation_flags_are_refused_where_they_do_not_apply() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("rich.py"), RICH).unwrap();
    let cfg = project().join("sumo/default/normal.sumocfg");
    let cfg = cfg.to_str().unwrap();
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["--python-observation", "rich"],
            &["--python-observation rich", "applies to --policy python:"],
        ),
        (
            &["--vehicle", "python:rich:fast", "--python-slots", "5"],
            &[
                "--python-slots 5",
                "applies to --python-observation rich only",
            ],
        ),
        (
            &[
                "--vehicle",
                "python:rich:fast",
                "--python-observation",
                "rich",
                "--python-slots",
                "0",
            ],
            &["--python-slots 0", "give 1 to 32 object slots"],
        ),
        (
            &[
                "--policy",
                "python:rich:short_mask",
                "--python-observation",
                "rich",
            ],
            &[
                "--policy python:rich:short_mask",
                "send mask of 1 values: give 8",
            ],
        ),
        (
            &[
                "--policy",
                "python:rich:send_all",
                "--python-observation",
                "everything",
            ],
            &["--python-observation", "everything"],
        ),
    ];
    for (k, (extra, needles)) in cases.into_iter().enumerate() {
        let out = format!("out_{k}");
        let mut args = vec!["sumo", "-c", cfg, "--seed", "3", "--out", &out];
        args.extend(extra);
        fails_one_line(d.path(), &args, needles);
        assert!(
            !d.path().join(&out).join("summary.csv").exists(),
            "{extra:?}: wrote a summary"
        );
    }
}
