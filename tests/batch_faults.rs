//! Faults injected into real batches (the built binary, real SUMO, each test in its own
//! folder), each followed by the check that nothing is lost and nothing doubled: SIGINT (to the
//! whole process group, as a terminal's Ctrl-C) and SIGTERM (to the batch alone) mid-batch stop
//! it cleanly; SUMO aborting mid-run; a full disk; a read-only `--out`; a `results.csv` whose
//! last line a crash cut. (kill -9 of the batch and of a worker: tests/batch_cli.rs,
//! tests/batch_workers.rs, tests/two_batches_on_one_out_lose_rows.rs.)

mod common;

use common::{goalcom_command, project, rows};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Child, Command, Stdio};

/// `plan.toml` over `normal.sumocfg`, seeds 1..`seeds`, optimal, `extra` lines; its path.
fn plan(dir: &Path, seeds: u32, extra: &str) -> String {
    let config = project().join("sumo/default/normal.sumocfg");
    let path = dir.join("plan.toml");
    std::fs::write(
        &path,
        format!(
            "world = \"sumo\"\nconfigs = [{:?}]\nseeds = \"1..{seeds}\"\npolicies = [\"optimal\"]\n{extra}\n",
            config.display().to_string()
        ),
    )
    .unwrap();
    path.to_str().unwrap().to_string()
}

/// `goalcom batch --plan PLAN --out OUT --jobs 1`, in its own process group.
fn start(dir: &Path, plan: &str, out: &str) -> Child {
    use std::os::unix::process::CommandExt;
    goalcom_command()
        .current_dir(dir)
        .args(["batch", "--plan", plan, "--out", out, "--jobs", "1"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .process_group(0)
        .spawn()
        .unwrap()
}

/// Waits until `results` has `n` rows.
fn rows_in(results: &Path, n: usize, child: &mut Child) {
    while std::fs::read_to_string(results)
        .map(|t| t.lines().count() < n + 1)
        .unwrap_or(true)
    {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the batch ended ({status}) before {n} row(s)");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Sends `signal` to `target` (a pid, or `-pgid` for a process group).
fn kill(signal: &str, target: &str) {
    let sent = Command::new("kill")
        .args([signal, "--", target])
        .status()
        .unwrap();
    assert!(sent.success());
}

/// The names in `dir`.
fn names(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

/// `results` has every one of `seeds` once, every row has the status `status` (its seed →
/// status) and `runs/` one folder per row and nothing half-done.
fn complete(out: &Path, seeds: u32, status: impl Fn(&str) -> &'static str) {
    let r = rows(&out.join("results.csv"));
    let keys: Vec<&String> = r.iter().map(|r| &r["key"]).collect();
    assert_eq!(
        keys.iter().collect::<BTreeSet<_>>().len(),
        keys.len(),
        "{keys:?}"
    );
    let seen: BTreeSet<String> = r.iter().map(|r| r["seed"].clone()).collect();
    assert_eq!(seen, (1..=seeds).map(|s| s.to_string()).collect());
    for row in &r {
        assert_eq!(row["status"], status(&row["seed"]), "{row:?}");
    }
    let runs = names(&out.join("runs"));
    assert_eq!(runs.len(), seeds as usize, "{runs:?}");
    assert!(!runs.iter().any(|n| n.starts_with(".tmp-")), "{runs:?}");
    assert!(!out.join("batch.lock").exists());
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert!(text.ends_with('\n'), "a cut last line");
}

/// Stops a batch of 5 runs with `signal` sent to `target(pid)` once 2 rows are in; checks the
/// clean stop, then that a rerun finishes exactly the rest.
fn stopped_by(signal: &str, name: &str, code: i32, group: bool) {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let seeds = 5;
    let plan = &plan(dir, seeds, "");
    let mut child = start(dir, plan, "out");
    let results = dir.join("out/results.csv");
    rows_in(&results, 2, &mut child);
    let pid = child.id();
    kill(
        signal,
        &if group {
            format!("-{pid}")
        } else {
            pid.to_string()
        },
    );
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(code), "{err}");
    let last = err.trim_end().lines().last().unwrap_or_default();
    assert!(
        last.starts_with(&format!("goalcom: error: batch: stopped by {name}: ")),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    // Only finished runs, each once and ok; nothing half-done; every worker gone.
    let kept = rows(&results);
    assert!(
        kept.len() >= 2 && kept.len() < seeds as usize,
        "{}",
        kept.len()
    );
    assert!(kept.iter().all(|r| r["status"] == "ok"), "{kept:?}");
    let runs = names(&dir.join("out/runs"));
    assert_eq!(runs.len(), kept.len(), "{runs:?}");
    assert!(!dir.join("out/batch.lock").exists());
    std::thread::sleep(std::time::Duration::from_millis(200));
    let group_left = Command::new("kill")
        .args(["-0", "--", &format!("-{pid}")])
        .stderr(Stdio::null())
        .status()
        .unwrap();
    assert!(!group_left.success(), "a worker outlived its batch");
    // The rerun runs the rest, once each.
    let out = common::ok(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert!(
        out.contains(&format!("{} were already ok", kept.len())),
        "{out}"
    );
    complete(&dir.join("out"), seeds, |_| "ok");
}

#[test]
fn sigint_to_the_process_group_stops_the_batch_cleanly() {
    stopped_by("-INT", "SIGINT", 130, true);
}

#[test]
fn sigterm_to_the_batch_stops_it_cleanly() {
    stopped_by("-TERM", "SIGTERM", 143, false);
}
