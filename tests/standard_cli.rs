//! The standard city baselines `cpm` and `periodic` through the real binary and real libsumo:
//! they send, obey their rates on SUMO's clock, and are refused outside SUMO.

mod common;

use common::{ok, project, rows};
use std::collections::HashMap;
use std::path::Path;

/// Runs `goalcom sumo --policy <policy>` on the default normal scenario; returns the summary
/// row and the trace.
fn sumo(
    dir: &Path,
    policy: &str,
    extra: &[&str],
) -> (HashMap<String, String>, Vec<HashMap<String, String>>) {
    let cfg = project().join("sumo/default/normal.sumocfg");
    let out = dir.join(format!("{policy}{}", extra.join("_")));
    let mut args = vec![
        "sumo",
        "-c",
        cfg.to_str().unwrap(),
        "--policy",
        policy,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    ok(dir, &args);
    let summary = rows(&out.join("summary.csv")).remove(0);
    let trace = rows(&common::sumo_trace(&out, &summary));
    (summary, trace)
}

fn num(r: &HashMap<String, String>, k: &str) -> u64 {
    r[k].parse().unwrap_or_else(|_| panic!("{k} = {:?}", r[k]))
}

#[test]
fn standard_city_baselines_send_at_their_rates() {
    let d = tempfile::tempdir().unwrap();
    // Learned vehicle from a grid policy file.
    let learned = d.path().join("learned");
    ok(
        d.path(),
        &[
            "train",
            "grid",
            "--seed",
            "1",
            "--out",
            learned.to_str().unwrap(),
        ],
    );
    let vehicle = learned.join("policy.json");
    let vehicle = vehicle.to_str().unwrap();
    for policy in ["cpm", "periodic"] {
        // 1 s steps: every step is a check (cpm) and a broadcast (10 Hz): all seen, every step
        // (every person the cameras detect, hazard or bystander: full transmission's count).
        let (summary, trace) = sumo(d.path(), policy, &["--vehicle", vehicle]);
        assert_eq!(summary["policy"], policy);
        assert_eq!(summary["arrived"], "true");
        assert!(num(&summary, "tx_bytes") > 0, "{policy}: {summary:?}");
        for s in &trace {
            assert_eq!(
                num(s, "tx_objects"),
                num(s, "full_objects"),
                "{policy} at {}",
                s["time"]
            );
        }
        // 0.1 s steps: never more than seen; cpm re-sends a person only every 0.5 s.
        let (summary, trace) = sumo(d.path(), policy, &["--", "--step-length", "0.1"]);
        assert!(num(&summary, "tx_bytes") > 0, "{policy}: {summary:?}");
        let seen: u64 = trace.iter().map(|s| num(s, "full_objects")).sum();
        let tx: u64 = trace.iter().map(|s| num(s, "tx_objects")).sum();
        assert!(
            trace
                .iter()
                .all(|s| num(s, "tx_objects") <= num(s, "full_objects")),
            "{policy}"
        );
        assert!(seen > 50, "{policy}: too few persons seen ({seen}) to test");
        if policy == "cpm" {
            assert!(tx * 3 < seen, "cpm sent {tx} of {seen} seen");
        } else {
            assert_eq!(
                tx, seen,
                "periodic at 10 Hz with 0.1 s steps sends every step"
            );
        }
    }
}

#[test]
fn standard_city_baselines_need_detections() {
    let d = tempfile::tempdir().unwrap();
    for policy in ["cpm", "periodic"] {
        // The cell road has no detections with ids: refused in one line, nothing written.
        common::fails_one_line(
            d.path(),
            &["eval", "line", "--policy", policy, "--out", "o"],
            &[policy, "use the grid or SUMO"],
        );
        // The grid has them: the standard city runs there, beside the Table 1 vehicle.
        let out = format!("g_{policy}");
        common::ok(
            d.path(),
            &[
                "eval", "grid", "--policy", policy, "--seeds", "1..2", "--out", &out,
            ],
        );
        let rows = common::rows(&d.path().join(&out).join("summary.csv"));
        assert_eq!(rows.len(), 4, "{policy}: 2 densities × 2 seeds");
        let sent: u64 = rows
            .iter()
            .map(|r| r["tx_objects"].parse::<u64>().unwrap())
            .sum();
        assert!(sent > 0, "{policy}: the grid's standard city sent nothing");
    }
    let cfg = project().join("sumo/default/normal.sumocfg");
    common::fails_one_line(
        d.path(),
        &[
            "sumo",
            "-c",
            cfg.to_str().unwrap(),
            "--policy",
            "full",
            "--vehicle",
            "x.json",
            "--out",
            "o",
        ],
        &["--vehicle", "cpm or periodic"],
    );
    assert!(!d.path().join("o").exists());
}
