//! Issue 21: eight `goalcom sumo … --seed 1..8 --out O` started at once wrote 8 traces but
//! only 7 (or fewer) rows into `O/summary.csv`: each run re-read the summary, added its row and
//! renamed its copy over the others'. Now the read-modify-write is under a file lock.

mod common;

use common::{goalcom_command, project, rows};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::Stdio;

/// Starts `n` runs of `normal.sumocfg` (seeds `first..first+n`) into `dir/out` at once and
/// waits for them all; each must succeed.
fn parallel_runs(dir: &Path, first: u64, n: u64) {
    let config = project().join("sumo/default/normal.sumocfg");
    let children: Vec<_> = (first..first + n)
        .map(|seed| {
            goalcom_command()
                .current_dir(dir)
                .args([
                    "sumo",
                    "-c",
                    config.to_str().unwrap(),
                    "--policy",
                    "optimal",
                ])
                .args(["--seed", &seed.to_string(), "--out", "out"])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
}

/// The trace files (not SUMO's collision outputs beside them) in `out`.
fn traces(out: &Path) -> BTreeSet<String> {
    std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("trace_") && n.ends_with(".csv"))
        .collect()
}

/// Every trace has exactly one row naming it, every row a trace; `expected` of each.
fn every_trace_named_once(out: &Path, expected: usize) {
    let summary = rows(&out.join("summary.csv"));
    let named: Vec<String> = summary.iter().map(|r| r["trace"].clone()).collect();
    let unique: BTreeSet<String> = named.iter().cloned().collect();
    assert_eq!(named.len(), unique.len(), "a row twice: {named:?}");
    assert_eq!(summary.len(), expected, "rows: {named:?}");
    assert_eq!(traces(out), unique, "traces and rows differ");
    // No temporary or lock file is left behind.
    let left: Vec<String> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn eight_parallel_runs_into_one_out_give_eight_rows() {
    let d = tempfile::tempdir().unwrap();
    parallel_runs(d.path(), 1, 8);
    every_trace_named_once(&d.path().join("out"), 8);
    let seeds: BTreeSet<String> = rows(&d.path().join("out/summary.csv"))
        .iter()
        .map(|r| r["seed"].clone())
        .collect();
    assert_eq!(seeds, (1..=8).map(|s| s.to_string()).collect());
}

/// `GOALCOM_STRESS_ROUNDS` rounds (default 2) of `GOALCOM_STRESS_RUNS` runs (default 8) at
/// once, each round adding its rows to the same folder (the 20 × 10 is
/// `GOALCOM_STRESS_RUNS=20 GOALCOM_STRESS_ROUNDS=10`; CI keeps it small).
#[test]
fn repeated_rounds_of_parallel_runs_never_lose_a_row() {
    let var = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let (runs, rounds) = (
        var("GOALCOM_STRESS_RUNS", 8),
        var("GOALCOM_STRESS_ROUNDS", 2),
    );
    let d = tempfile::tempdir().unwrap();
    for round in 0..rounds {
        parallel_runs(d.path(), 100 + round * runs, runs);
        every_trace_named_once(&d.path().join("out"), ((round + 1) * runs) as usize);
    }
}
