//! The City → EV channel end to end: the perfect default channel changes nothing, the sweep's
//! columns and counts, lossy training, and a lossy SUMO run.

mod common;

use common::{header, ok, project, rows};

/// `text` split on spaces, as arguments.
fn words(text: &str) -> Vec<&str> {
    text.split_whitespace().collect()
}
use goalcom::batch::axes::default_p_enter;
use goalcom::grid::config::GridConfig;
use goalcom::metrics::PolicyKind;
use goalcom::protocol::{pair_of, run_one, train, Density, Learnable, RunKey};
use goalcom::world::WorldKind;

#[test]
fn the_default_channel_passes_every_report_through_unchanged() {
    // The perfect channel: every report the city sends reaches the EV in the same step (the
    // unit tests of `goalcom::channel` check that the delivered reports are the sent ones).
    let cfg = GridConfig::default();
    let t = train(&cfg, 1).unwrap();
    let learned = (t.vehicle.greedy_table(), t.city.greedy_table());
    let rules = cfg.rules();
    for kind in [PolicyKind::Learned, PolicyKind::Optimal, PolicyKind::Full] {
        let (mut vehicle, mut city) = pair_of(kind, &rules, Some(&learned), None).unwrap();
        for (p_enter, seed) in [(0.35, 1), (0.45, 2)] {
            let key = RunKey {
                policy: kind,
                density: Density {
                    p_enter,
                    p_exit: None,
                },
                seed,
            };
            let (stats, trace) = run_one(&cfg, &rules, &key, &mut vehicle, city.as_mut()).unwrap();
            assert!(trace
                .iter()
                .all(|s| s.rx_objects == Some(s.tx_objects) && s.lost_objects == Some(0)));
            let delivered = stats.extended.unwrap().rx_objects;
            assert_eq!(delivered, stats.tx_objects);
            assert!(
                stats.tx_objects > 0,
                "{kind:?}: nothing was sent, nothing was tested"
            );
        }
    }
}

#[test]
fn sweep_channel_columns_and_counts() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(dir, &["train", "grid", "--seed", "1", "--out", "t"]);
    let (losses, latencies, seeds) = (["0", "0.5"], ["0", "2"], 2);
    let command = format!(
        "sweep channel --policy t/policy.json --loss {} --latency {} --seeds 1..{seeds} --out s",
        losses.join(","),
        latencies.join(",")
    );
    let out = ok(dir, &command.split_whitespace().collect::<Vec<_>>());
    assert!(out.contains("| loss |"), "{out}");
    let csv = dir.join("s/channel.csv");
    assert_eq!(
        header(&csv),
        "loss,latency_s,policy,travel_time,tx_per_step,rx_per_step,observed_violations,true_violations,observed_violations_in_range,arrived,runs,tx_bytes_per_step"
    );
    // The sweep draws its figure next to the CSV (python/plot.py --channel).
    let png = std::fs::read(dir.join("s/channel.png")).unwrap();
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n"),
        "channel.png is not a PNG"
    );
    assert!(
        png.len() > 20_000,
        "channel.png is only {} bytes",
        png.len()
    );
    let rs = rows(&csv);
    // One row per loss × latency × policy (learned, optimal).
    assert_eq!(rs.len(), losses.len() * latencies.len() * 2);
    let densities = default_p_enter(WorldKind::Grid).len();
    let f =
        |r: &std::collections::HashMap<String, String>, c: &str| -> f64 { r[c].parse().unwrap() };
    for r in &rs {
        assert!(f(r, "rx_per_step") <= f(r, "tx_per_step") + 1e-12, "{r:?}");
        assert_eq!(r["runs"], (densities * seeds).to_string(), "{r:?}");
        if r["loss"] == "0.0" && r["latency_s"] == "0.0" {
            assert_eq!(r["rx_per_step"], r["tx_per_step"], "{r:?}");
        }
    }
    // The optimal city sends steadily: at loss 0.5 about half of it arrives.
    for r in rs
        .iter()
        .filter(|r| r["policy"] == "optimal" && r["loss"] == "0.5")
    {
        let share = f(r, "rx_per_step") / f(r, "tx_per_step");
        assert!((0.3..0.7).contains(&share), "{r:?}");
    }
    common::fails_one_line(
        dir,
        &[
            "sweep",
            "channel",
            "--policy",
            "t/policy.json",
            "--loss",
            "1.5",
            "--out",
            "x",
        ],
        &["--loss"],
    );
}

#[test]
fn training_under_a_lossy_channel() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    std::fs::write(dir.join("lossy.toml"), "[channel]\nloss = 0.3\n").unwrap();
    ok(
        dir,
        &[
            "train",
            "grid",
            "--runs",
            "200",
            "--config",
            "lossy.toml",
            "--out",
            "t",
        ],
    );
    let policy: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("t/policy.json")).unwrap()).unwrap();
    assert_eq!(policy["config"]["channel"]["loss"], 0.3);
    // The policy keeps its channel in evaluation: messages are lost.
    ok(
        dir,
        &words("eval grid --policy t/policy.json --seeds 1..2 --out e"),
    );
    let summary = rows(&dir.join("e/summary.csv"));
    let sum = |c: &str| -> u64 { summary.iter().map(|r| r[c].parse::<u64>().unwrap()).sum() };
    assert!(sum("lost_objects") > 0 && sum("rx_objects") < sum("tx_objects"));
    common::fails_one_line(
        dir,
        &["train", "grid", "--config", "bad.toml", "--out", "b"],
        &["bad.toml"],
    );
    std::fs::write(dir.join("bad.toml"), "[channel]\nloss = 2.0\n").unwrap();
    common::fails_one_line(
        dir,
        &["train", "grid", "--config", "bad.toml", "--out", "b"],
        &["channel.loss"],
    );
}

#[test]
fn a_lossy_sumo_run_receives_less_than_it_sends() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let cfg = cfg.to_str().unwrap();
    // The path stays one argument, whatever it holds.
    let sumo = |flags: &'static str| [vec!["sumo", "-c", cfg], words(flags)].concat();
    let out = ok(
        d.path(),
        &sumo("--policy full --loss 0.5 --latency 1 --out o"),
    );
    assert!(out.contains("received"), "{out}");
    let summary = rows(&d.path().join("o/summary.csv"));
    let r = &summary[0];
    let (tx, rx, lost): (u64, u64, u64) = (
        r["tx_objects"].parse().unwrap(),
        r["rx_objects"].parse().unwrap(),
        r["lost_objects"].parse().unwrap(),
    );
    assert!(tx > 0 && rx < tx && lost > 0 && rx + lost <= tx, "{r:?}");
    let trace = rows(&common::sumo_trace(&d.path().join("o"), r));
    assert!(trace.iter().any(|s| s["rx_objects"] != s["tx_objects"]));
    common::fails_one_line(d.path(), &sumo("--loss NaN --out o2"), &["--loss"]);
}
