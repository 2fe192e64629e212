//! Issue 21: two `goalcom batch` on one plan and one `--out`, started together, both ran every
//! run; `results.csv` lost rows (35 of 40) and the second died with `runs/<hash>.failed: No
//! such file or directory`. Now a batch holds `DIR/batch.lock` for its whole run: a second one
//! waits (and says so) or, with `--no-wait`, exits at once naming the holder's pid; a lock left
//! by a killed batch is taken over.

mod common;

use common::{goalcom, goalcom_command, project, rows};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Child, Command, Stdio};

/// `plan.toml`: `normal.sumocfg`, seeds 1..`seeds`, optimal; returns its path.
fn plan(dir: &Path, seeds: u32) -> String {
    let config = project().join("sumo/default/normal.sumocfg");
    let path = dir.join("plan.toml");
    std::fs::write(
        &path,
        format!(
            "world = \"sumo\"\nconfigs = [{:?}]\nseeds = \"1..{seeds}\"\npolicies = [\"optimal\"]\n",
            config.display().to_string()
        ),
    )
    .unwrap();
    path.to_str().unwrap().to_string()
}

/// `goalcom batch --plan PLAN --out out --jobs 1 EXTRA…` started in `dir`, in its own process
/// group (so a test can kill it with its workers).
fn start(dir: &Path, plan: &str, extra: &[&str]) -> Child {
    use std::os::unix::process::CommandExt;
    goalcom_command()
        .current_dir(dir)
        .args(["batch", "--plan", plan, "--out", "out", "--jobs", "1"])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .process_group(0)
        .spawn()
        .unwrap()
}

/// How many runs a batch's last line says ran ok (`…: N ok, M failed; …`).
fn ran_ok(stdout: &str) -> usize {
    let line = stdout.lines().last().unwrap_or_default();
    let before = line.split(" ok, ").next().unwrap_or_default();
    before
        .rsplit(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no ok count in {line:?}"))
}

/// `results.csv` has every run of the plan of `seeds` seeds exactly once, all ok, and the lock
/// is gone.
fn every_run_once(dir: &Path, seeds: u32) {
    let r = rows(&dir.join("out/results.csv"));
    let keys: Vec<&String> = r.iter().map(|r| &r["key"]).collect();
    let unique: BTreeSet<&String> = keys.iter().copied().collect();
    assert_eq!(keys.len(), unique.len(), "a run twice: {keys:?}");
    let seeds_seen: BTreeSet<String> = r.iter().map(|r| r["seed"].clone()).collect();
    assert_eq!(seeds_seen, (1..=seeds).map(|s| s.to_string()).collect());
    assert!(r.iter().all(|r| r["status"] == "ok"), "{r:?}");
    assert!(!dir.join("out/batch.lock").exists(), "the lock is left");
    let runs: Vec<String> = std::fs::read_dir(dir.join("out/runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(runs.len(), seeds as usize, "{runs:?}");
}

#[test]
fn two_batches_started_together_run_every_run_once() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let seeds = 6;
    let plan = &plan(dir, seeds);
    let (a, b) = (start(dir, plan, &[]), start(dir, plan, &[]));
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    for o in [&a, &b] {
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    every_run_once(dir, seeds);
    let ran = ran_ok(&text(&a.stdout)) + ran_ok(&text(&b.stdout));
    assert_eq!(ran, seeds as usize, "runs executed twice");
    let waited = [&a, &b]
        .iter()
        .filter(|o| text(&o.stderr).contains("waiting for the lock"))
        .count();
    assert_eq!(waited, 1, "{}\n{}", text(&a.stderr), text(&b.stderr));
}

#[test]
fn a_second_batch_waits_or_with_no_wait_names_the_holder() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let seeds = 6;
    let plan = &plan(dir, seeds);
    let mut a = start(dir, plan, &[]);
    common::first_row(dir, &mut a);
    let pid = format!("pid {}", a.id());
    // --no-wait: at once, one line naming the holder, nothing written.
    let before = std::fs::read(dir.join("out/results.csv")).unwrap();
    let args = ["batch", "--plan", plan, "--out", "out", "--no-wait"];
    let line = common::fails_one_line(dir, &args, &[&pid, "batch.lock", "--no-wait"]);
    assert!(line.starts_with("goalcom: error: "), "{line}");
    let after = std::fs::read(dir.join("out/results.csv")).unwrap();
    assert!(after.starts_with(&before));
    // Without it: waits, says for whom, then finds everything done.
    let c = start(dir, plan, &[]);
    let (a, c) = (a.wait_with_output().unwrap(), c.wait_with_output().unwrap());
    assert!(a.status.success() && c.status.success());
    let waited = String::from_utf8_lossy(&c.stderr).into_owned();
    assert!(
        waited.contains("waiting for the lock") && waited.contains(&pid),
        "{waited}"
    );
    assert_eq!(ran_ok(&String::from_utf8_lossy(&c.stdout)), 0);
    every_run_once(dir, seeds);
}

#[test]
fn a_lock_left_by_a_killed_batch_is_taken_over() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let seeds = 4;
    let plan = &plan(dir, seeds);
    let mut a = start(dir, plan, &[]);
    common::first_row(dir, &mut a);
    let killed = Command::new("kill")
        .args(["-KILL", "--", &format!("-{}", a.id())])
        .status()
        .unwrap();
    assert!(killed.success());
    let _ = a.wait();
    // The killed batch's lock file is left, naming it; the OS released the lock itself.
    let note = std::fs::read_to_string(dir.join("out/batch.lock")).unwrap();
    assert_eq!(note.trim(), a.id().to_string());
    let o = goalcom(dir, &["batch", "--plan", plan, "--out", "out", "--no-wait"]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("took over") && err.contains(&format!("pid {}", a.id())),
        "{err}"
    );
    every_run_once(dir, seeds);
}
