//! Faults injected into real batches (the built binary, real SUMO, each test in its own
//! folder), each followed by the check that nothing is lost and nothing doubled: SIGINT (to the
//! whole process group, as a terminal's Ctrl-C) and SIGTERM (to the batch alone) mid-batch stop
//! it cleanly; SUMO aborting mid-run; a full disk; a read-only `--out`; a `results.csv` whose
//! last line a crash cut. (kill -9 of the batch and of a worker: tests/batch_cli.rs,
//! tests/batch_workers.rs, tests/two_batches_on_one_out_lose_rows.rs.)

mod common;

use common::{goalcom, goalcom_command, project, rows};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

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

/// The demand of [`sumo_aborts_mid_run`]: a person at t = 20 and, after it, a vehicle on an
/// edge that does not exist. With `--route-steps 1` SUMO reads the vehicle only at t = 19 and
/// quits on it then, long after the start.
const LATE_ERROR: &str = r#"<routes>
    <person id="early" depart="20">
        <walk edges="r000"/>
    </person>
    <vehicle id="late" depart="30">
        <route edges="no_such_edge"/>
    </vehicle>
</routes>
"#;

#[test]
fn sumo_aborting_mid_run_fails_that_run_only_and_the_rerun_retries_it() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    std::fs::write(dir.join("late.rou.xml"), LATE_ERROR).unwrap();
    // On its own: one line naming SUMO's error, exit 1, no row, after SUMO ran to t = 19.
    let config = project().join("sumo/default/normal.sumocfg");
    let fcd = dir.join("fcd.xml");
    let args = [
        "sumo",
        "-c",
        config.to_str().unwrap(),
        "--demand",
        "late.rou.xml",
        "--out",
        "one",
        "--",
        "--route-steps",
        "1",
        "--fcd-output",
        fcd.to_str().unwrap(),
    ];
    common::fails_one_line(dir, &args, &["sumo", "no_such_edge"]);
    let steps = std::fs::read_to_string(&fcd).unwrap();
    assert!(
        steps.contains("<timestep time=\"19.00\""),
        "SUMO failed at its start"
    );
    assert!(!dir.join("one/summary.csv").exists());
    // In a batch: those runs fail, the others go on; a rerun retries only them.
    let plan = &plan(
        dir,
        2,
        "demands = [\"\", \"late.rou.xml\"]\nsumo_options = [[\"--route-steps\", \"1\"]]",
    );
    let o = goalcom(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert_eq!(o.status.code(), Some(1));
    let first = rows(&dir.join("out/results.csv"));
    for r in &first {
        let late = r["demand"] == "late.rou.xml";
        assert_eq!(r["status"], if late { "failed" } else { "ok" }, "{r:?}");
        if late {
            assert!(r["error"].contains("no_such_edge"), "{r:?}");
            assert!(r["steps"].is_empty(), "{r:?}");
        }
    }
    assert_eq!(first.len(), 4);
    let o = goalcom(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert_eq!(o.status.code(), Some(1));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("2 of 4 runs") && out.contains("2 were already ok"),
        "{out}"
    );
    let again = rows(&dir.join("out/results.csv"));
    assert_eq!(again.len(), 4);
    let keys: BTreeSet<&String> = again.iter().map(|r| &r["key"]).collect();
    assert_eq!(keys.len(), 4);
    let runs = names(&dir.join("out/runs"));
    assert_eq!(runs.iter().filter(|n| n.ends_with(".failed")).count(), 2);
    assert!(!runs.iter().any(|n| n.starts_with(".tmp-")), "{runs:?}");
}

/// A tmpfs of `kib` KiB mounted on `dir` (needs root, as the tests run in CI), unmounted when
/// dropped.
struct Tmpfs(PathBuf);

impl Tmpfs {
    fn mount(dir: &Path, kib: u32) -> Tmpfs {
        std::fs::create_dir_all(dir).unwrap();
        let o = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={kib}k"), "tmpfs"])
            .arg(dir)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "the full-disk test mounts a tiny tmpfs, which needs root: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        Tmpfs(dir.to_path_buf())
    }

    /// Fills the file system but for about `leave` bytes.
    fn fill(&self, leave: u64) -> PathBuf {
        use std::io::Write;
        let path = self.0.join("filler");
        let mut f = std::fs::File::create(&path).unwrap();
        let chunk = vec![0u8; 4096];
        while f.write_all(&chunk).is_ok() {}
        let len = f.metadata().unwrap().len();
        f.set_len(len.saturating_sub(leave)).unwrap();
        path
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg("-l").arg(&self.0).status();
    }
}

/// The last stderr line of `o`, which must be goalcom's one error line (no panic).
fn error_line(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!o.status.success(), "succeeded: {err}");
    assert!(!err.contains("panicked"), "{err}");
    let last = err
        .trim_end()
        .lines()
        .last()
        .unwrap_or_default()
        .to_string();
    assert!(last.starts_with("goalcom: error: "), "{err}");
    last
}

#[test]
fn a_full_disk_fails_with_one_line_and_keeps_every_earlier_row_whole() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let disk = Tmpfs::mount(&dir.join("disk"), 2048);
    let plan = &plan(dir, 4, "");
    // Half the plan while there is room.
    let o = goalcom(
        dir,
        &[
            "batch", "--plan", plan, "--out", "disk/out", "--shard", "1/2",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let before = std::fs::read(dir.join("disk/out/results.csv")).unwrap();
    let config = project().join("sumo/default/normal.sumocfg");
    let sumo = |seed: &str| {
        goalcom(
            dir,
            &[
                "sumo",
                "-c",
                config.to_str().unwrap(),
                "--policy",
                "optimal",
                "--seed",
                seed,
                "--out",
                "disk/one",
            ],
        )
    };
    assert!(sumo("1").status.success());
    let summary = std::fs::read(dir.join("disk/one/summary.csv")).unwrap();
    // Then a disk with room for a few KiB, less than one trace.
    let filler = disk.fill(8 * 1024);
    let full = sumo("2");
    let line = error_line(&full);
    let err = String::from_utf8_lossy(&full.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(line.contains("No space left on device"), "{line}");
    assert!(line.contains("disk/one/"), "{line}");
    assert_eq!(
        std::fs::read(dir.join("disk/one/summary.csv")).unwrap(),
        summary
    );
    let left: Vec<String> = names(&dir.join("disk/one"))
        .into_iter()
        .filter(|n| n.starts_with('.') || n.contains("_2_"))
        .collect();
    assert!(left.is_empty(), "half-written files: {left:?}");
    // The batch: exit 1, one error line at the end, the earlier rows intact and whole.
    let o = goalcom(dir, &["batch", "--plan", plan, "--out", "disk/out"]);
    let line = error_line(&o);
    let after = std::fs::read(dir.join("disk/out/results.csv")).unwrap();
    assert!(after.starts_with(&before), "earlier rows changed: {line}");
    assert!(after.ends_with(b"\n"), "a cut last line");
    for r in rows(&dir.join("disk/out/results.csv")).iter().skip(2) {
        assert_eq!(r["status"], "failed", "{r:?}");
        assert!(r["error"].contains("No space left on device"), "{r:?}");
    }
    // With room again, the rerun finishes the plan, each run once.
    std::fs::remove_file(filler).unwrap();
    common::ok(dir, &["batch", "--plan", plan, "--out", "disk/out"]);
    complete(&dir.join("disk/out"), 4, |_| "ok");
    drop(disk);
}

/// Runs `cmd` without CAP_DAC_OVERRIDE, so that a root process cannot write into a folder it
/// may not (chmod alone does not stop root).
fn without_override(cmd: &mut Command) -> &mut Command {
    use std::os::unix::process::CommandExt;
    // SAFETY: the closure only makes one prctl call, which is async-signal-safe.
    unsafe {
        cmd.pre_exec(|| {
            use rustix::thread::{remove_capability_from_bounding_set, CapabilitySet};
            match remove_capability_from_bounding_set(CapabilitySet::DAC_OVERRIDE) {
                // Not root: chmod stops this process already.
                Err(rustix::io::Errno::PERM) | Ok(()) => Ok(()),
                Err(e) => Err(e.into()),
            }
        })
    }
}

#[test]
fn a_read_only_out_fails_at_once_with_one_line_and_changes_nothing() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let plan = &plan(dir, 4, "");
    let o = goalcom(
        dir,
        &["batch", "--plan", plan, "--out", "out", "--shard", "1/2"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let config = project().join("sumo/default/normal.sumocfg");
    let sumo = [
        "sumo",
        "-c",
        config.to_str().unwrap(),
        "--policy",
        "optimal",
        "--out",
        "out",
    ];
    common::ok(dir, &sumo);
    let before = |p: &str| std::fs::read(dir.join(p)).unwrap();
    let (results, summary, listing) = (
        before("out/results.csv"),
        before("out/summary.csv"),
        names(&dir.join("out")),
    );
    let mode = |m: u32| std::fs::set_permissions(dir.join("out"), PermissionsExt::from_mode(m));
    mode(0o555).unwrap();
    // The mechanism must work, or this test proves nothing.
    let probe = without_override(Command::new("touch").current_dir(dir).arg("out/probe"))
        .stderr(Stdio::null())
        .status()
        .unwrap();
    assert!(
        !probe.success(),
        "out/ is still writable: the test cannot work here"
    );
    let run = |args: &[&str]| {
        without_override(goalcom_command().current_dir(dir).args(args))
            .output()
            .unwrap()
    };
    let batch = run(&["batch", "--plan", plan, "--out", "out"]);
    let single = run(&sumo);
    mode(0o755).unwrap();
    for (o, what) in [(&batch, "batch"), (&single, "sumo")] {
        let line = error_line(o);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{what}: {err}");
        assert!(
            line.contains("Permission denied") && line.contains("out"),
            "{line}"
        );
    }
    // The sumo run failed before SUMO ran: it wrote no trace anywhere, not even a temporary one.
    assert_eq!(before("out/results.csv"), results);
    assert_eq!(before("out/summary.csv"), summary);
    assert_eq!(names(&dir.join("out")), listing);
}

#[test]
fn a_results_csv_cut_by_a_crash_is_repaired_not_doubled() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let plan = &plan(dir, 4, "");
    common::ok(
        dir,
        &["batch", "--plan", plan, "--out", "out", "--shard", "1/2"],
    );
    let results = dir.join("out/results.csv");
    let whole = std::fs::read(&results).unwrap();
    let rows_before = rows(&results);
    assert_eq!(rows_before.len(), 2);
    // A crash in the middle of the last row's write.
    let cut = whole.len() - 40;
    std::fs::write(&results, &whole[..cut]).unwrap();
    let out = common::ok(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert!(
        out.contains("3 of 4 runs") && out.contains("1 were already ok"),
        "{out}"
    );
    complete(&dir.join("out"), 4, |_| "ok");
    let after = rows(&results);
    // The row that was whole is kept as it was; the cut one ran again, giving the same values.
    let strip = |r: &std::collections::HashMap<String, String>| {
        let mut r = r.clone();
        r.remove("wall_seconds");
        r
    };
    for r in &rows_before {
        let again = after.iter().find(|a| a["key"] == r["key"]).unwrap();
        assert_eq!(strip(again), strip(r));
    }
}
