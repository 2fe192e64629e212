//! `goalcom batch` and `goalcom merge`, the built binary in a fresh folder per test: bad plans
//! refused before any run, failed runs recorded while the others go on, resume after a kill,
//! shards merged back into the whole plan, and the same results with 1 or 2 jobs. SUMO plans
//! run the real libsumo on the default scenarios (about 0.5 s a run).

mod common;

use common::{goalcom, ok, project, rows};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A command that must fail with one error line naming `needle`, without a panic.
fn fails(dir: &Path, args: &[&str], needle: &str) -> String {
    let o = goalcom(dir, args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!o.status.success(), "goalcom {args:?} succeeded");
    assert!(!err.contains("panicked"), "{err}");
    let last = err.trim_end().lines().last().unwrap_or("").to_string();
    assert!(last.starts_with("goalcom: error: "), "{err}");
    assert!(
        last.contains(needle),
        "{args:?}: {last:?} does not name {needle:?}"
    );
    err
}

type Rows = Vec<HashMap<String, String>>;

/// Rows by key, without `wall_seconds`.
fn by_key(rows: &Rows) -> BTreeMap<String, BTreeMap<String, String>> {
    rows.iter()
        .map(|r| {
            let mut m: BTreeMap<String, String> = r.clone().into_iter().collect();
            m.remove("wall_seconds");
            (r["key"].clone(), m)
        })
        .collect()
}

fn write(path: &Path, text: &str) {
    std::fs::write(path, text).unwrap();
}

/// A plan over the default SUMO scenarios: `configs` × seeds 1..`seeds` × `policies`.
fn sumo_plan(dir: &Path, name: &str, configs: &[&str], seeds: u32, extra: &str) -> PathBuf {
    let configs: Vec<String> = configs
        .iter()
        .map(|c| {
            format!(
                "{:?}",
                project().join("sumo/default").join(c).display().to_string()
            )
        })
        .collect();
    let path = dir.join(name);
    write(
        &path,
        &format!(
            "world = \"sumo\"\nconfigs = [{}]\nseeds = \"1..{seeds}\"\n{extra}\n",
            configs.join(", ")
        ),
    );
    path
}

#[test]
fn bad_plans_are_refused_before_any_run() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let p = |name: &str, text: &str| {
        write(&dir.join(name), text);
        name.to_string()
    };
    let cases = [
        (
            p("missing.toml", "world = \"sumo\"\nconfigs = [\"nope.sumocfg\"]\nseeds = \"1..2\"\npolicies = [\"optimal\"]\n"),
            "nope.sumocfg: no such file",
        ),
        (
            p("unknown.toml", "world = \"line\"\nseeds = [1, 2]\npolicies = [\"optimal\", \"clever\"]\n"),
            "unknown policy \"clever\"",
        ),
        (
            p("typo.toml", "world = \"line\"\nseed = [1]\npolicies = [\"optimal\"]\n"),
            "unknown field `seed`",
        ),
        (
            p("twice.toml", "world = \"line\"\nseeds = [1, 1]\npolicies = [\"optimal\"]\n"),
            "twice",
        ),
        (
            p("rate.toml", "world = \"line\"\nseeds = [1]\np_enter = [1.5]\npolicies = [\"optimal\"]\n"),
            "not a probability",
        ),
        (
            p("sumo_rate.toml", &format!("world = \"sumo\"\nconfigs = [{:?}]\nseeds = [1]\np_enter = [0.1]\npolicies = [\"optimal\"]\n", project().join("sumo/default/normal.sumocfg").display().to_string())),
            "p_enter",
        ),
        (
            p("seed_opt.toml", &format!("world = \"sumo\"\nconfigs = [{:?}]\nseeds = [1]\npolicies = [\"optimal\"]\nsumo_options = [[\"--seed\", \"3\"]]\n", project().join("sumo/default/normal.sumocfg").display().to_string())),
            "--seed",
        ),
    ];
    for (plan, needle) in &cases {
        let err = fails(dir, &["batch", "--plan", plan, "--out", "out"], needle);
        assert!(err.contains(plan.as_str()), "{err} does not name {plan}");
        assert_eq!(err.lines().count(), 1, "not one line: {err}");
        assert!(!dir.join("out").exists(), "{plan} created the output");
    }
    write(
        &dir.join("good.toml"),
        "world = \"line\"\nseeds = [1]\npolicies = [\"optimal\"]\n",
    );
    for shard in ["3/2", "0/4", "1/0", "x"] {
        fails(
            dir,
            &[
                "batch",
                "--plan",
                "good.toml",
                "--out",
                "out",
                "--shard",
                shard,
            ],
            "--shard",
        );
    }
    fails(
        dir,
        &[
            "batch",
            "--plan",
            "good.toml",
            "--out",
            "out",
            "--jobs",
            "0",
        ],
        "--jobs",
    );
    fails(
        dir,
        &["batch", "--plan", "absent.toml", "--out", "out"],
        "absent.toml",
    );
    assert!(!dir.join("out").exists());
    // A policy file for another environment: a grid policy in a line plan.
    ok(dir, &["train", "grid", "--runs", "2", "--out", "grid"]);
    write(
        &dir.join("wrong_env.toml"),
        "world = \"line\"\nseeds = [1]\npolicies = [\"grid/policy.json\"]\n",
    );
    fails(
        dir,
        &["batch", "--plan", "wrong_env.toml", "--out", "out"],
        "grid/policy.json",
    );
    assert!(!dir.join("out").exists());
}

#[test]
fn line_plan_with_a_learned_policy_resumes_and_shards_merge_back() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(dir, &["train", "line", "--runs", "3", "--out", "train"]);
    // Paths are relative to the plan's directory.
    std::fs::create_dir(dir.join("plans")).unwrap();
    write(
        &dir.join("plans/line.toml"),
        "world = \"line\"\nseeds = \"1..3\"\np_enter = [0.01, 0.05]\np_exit = [0.5]\npolicies = [\"optimal\", \"silent\", \"../train/policy.json\"]\n",
    );
    let plan = "plans/line.toml";
    let listed = ok(dir, &["batch", "--plan", plan, "--out", "all", "--dry-run"]);
    assert_eq!(listed.lines().count(), 3 * 2 * 3);
    assert!(!dir.join("all").exists(), "--dry-run wrote output");
    ok(
        dir,
        &["batch", "--plan", plan, "--out", "all", "--jobs", "2"],
    );
    let all = rows(&dir.join("all/results.csv"));
    assert_eq!(all.len(), 18);
    assert!(all
        .iter()
        .all(|r| r["status"] == "ok" && r["error"].is_empty()));
    assert_eq!(
        all.iter()
            .map(|r| &r["plan"])
            .collect::<BTreeSet<_>>()
            .len(),
        1
    );
    let learned: Vec<_> = all
        .iter()
        .filter(|r| r["policy"] == "../train/policy.json")
        .collect();
    assert_eq!(learned.len(), 6);
    assert!(learned
        .iter()
        .all(|r| !r["steps"].is_empty() && r["arrived"] == "true"));
    assert!(all
        .iter()
        .all(|r| r["world"] == "line" && r["p_exit"] == "0.5"));
    assert!(all.iter().all(|r| r["sumo_version"].is_empty()));
    // The summary's values are the worker's: the same run by `eval line` gives the same row.
    ok(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "optimal",
            "--p-enter",
            "0.05",
            "--seeds",
            "2",
            "--out",
            "one",
        ],
    );
    let one = &rows(&dir.join("one/summary.csv"))[0];
    let same = all
        .iter()
        .find(|r| r["policy"] == "optimal" && r["p_enter"] == "0.05" && r["seed"] == "2")
        .unwrap();
    for c in [
        "steps",
        "travel_time",
        "tx_objects",
        "full_objects",
        "return_city",
    ] {
        assert_eq!(one[c], same[c], "{c}");
    }

    // Resume: nothing new runs, and the file is unchanged.
    let before = std::fs::read(dir.join("all/results.csv")).unwrap();
    let out = ok(dir, &["batch", "--plan", plan, "--out", "all"]);
    assert!(out.contains("0 of 18 runs"), "{out}");
    assert!(out.contains("18 were already ok"), "{out}");
    assert_eq!(std::fs::read(dir.join("all/results.csv")).unwrap(), before);

    // Shards 1/2 and 2/2 merge back into the whole plan.
    ok(
        dir,
        &["batch", "--plan", plan, "--out", "s1", "--shard", "1/2"],
    );
    ok(
        dir,
        &[
            "batch", "--plan", plan, "--out", "s2", "--shard", "2/2", "--jobs", "1",
        ],
    );
    assert_eq!(rows(&dir.join("s1/results.csv")).len(), 9);
    ok(dir, &["merge", "s1", "s2", "--out", "merged"]);
    let merged = rows(&dir.join("merged/results.csv"));
    assert_eq!(by_key(&merged), by_key(&all));
    // The same shard twice: duplicates, kept once.
    let o = goalcom(dir, &["merge", "s1", "s2", "s1", "--out", "merged2"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("duplicate"));
    assert_eq!(rows(&dir.join("merged2/results.csv")).len(), 18);

    // A conflict: the same key with another value.
    std::fs::create_dir(dir.join("tampered")).unwrap();
    let text = std::fs::read_to_string(dir.join("s1/results.csv")).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let cols: Vec<&str> = lines[0].split(',').collect();
    let steps = cols.iter().position(|c| *c == "steps").unwrap();
    let mut cells: Vec<String> = lines[1].split(',').map(String::from).collect();
    let conflicted = cells[1].clone();
    cells[steps] = "1".into();
    lines[1] = cells.join(",");
    write(
        &dir.join("tampered/results.csv"),
        &(lines.join("\n") + "\n"),
    );
    let err = fails(
        dir,
        &["merge", "s1", "tampered", "--out", "bad"],
        "different results",
    );
    assert!(err.contains(&conflicted), "{err}");
    assert!(!dir.join("bad").exists());

    // Results of another plan: refused by merge and by a resume into the same DIR.
    write(
        &dir.join("plans/other.toml"),
        "world = \"line\"\nseeds = \"1..2\"\npolicies = [\"optimal\"]\n",
    );
    ok(
        dir,
        &["batch", "--plan", "plans/other.toml", "--out", "other"],
    );
    fails(
        dir,
        &["merge", "s1", "other", "--out", "bad"],
        "different plans",
    );
    fails(
        dir,
        &["batch", "--plan", "plans/other.toml", "--out", "all"],
        "another plan",
    );
    // Flags for the common case are the same plan as the file.
    let flags = ok(
        dir,
        &[
            "batch",
            "--world",
            "line",
            "--seeds",
            "1..2",
            "--policies",
            "optimal",
            "--out",
            "flags",
        ],
    );
    assert!(flags.contains("4 ok"), "{flags}");
    assert_eq!(
        rows(&dir.join("flags/results.csv"))[0]["plan"],
        rows(&dir.join("other/results.csv"))[0]["plan"]
    );
}

#[test]
fn a_failing_sumo_run_is_recorded_and_the_others_go_on() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    write(
        &dir.join("broken.rou.xml"),
        "<routes><vehicle id=\"ev\" depart=\"x\"/>",
    );
    let plan = sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg"],
        1,
        "demands = [\"\", \"broken.rou.xml\"]\npolicies = [\"optimal\"]",
    );
    let plan = plan.to_str().unwrap();
    let err = fails(
        dir,
        &["batch", "--plan", plan, "--out", "out"],
        "1 run(s) failed",
    );
    assert!(err.contains("results.csv"), "{err}");
    let r = rows(&dir.join("out/results.csv"));
    assert_eq!(r.len(), 2);
    let good = r.iter().find(|r| r["demand"].is_empty()).unwrap();
    let bad = r.iter().find(|r| r["demand"] == "broken.rou.xml").unwrap();
    assert_eq!(good["status"], "ok");
    assert!(good["sumo_version"].starts_with("SUMO "), "{good:?}");
    assert_eq!(good["arrived"], "true");
    assert_eq!(bad["status"], "failed");
    assert!(!bad["error"].is_empty() && !bad["error"].contains('\n'));
    assert!(bad["steps"].is_empty());
    // Its stderr is kept; nothing half-done is left.
    let runs: Vec<String> = std::fs::read_dir(dir.join("out/runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(runs.len(), 2, "{runs:?}");
    assert!(runs.iter().any(|n| n.ends_with(".failed")));
    assert!(!runs.iter().any(|n| n.starts_with(".tmp-")));
    // A resume retries only the failed run, replacing its row.
    let o = goalcom(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert!(!o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("1 of 2 runs") && out.contains("1 were already ok"),
        "{out}"
    );
    let again = rows(&dir.join("out/results.csv"));
    assert_eq!(again.len(), 2);
    assert_eq!(by_key(&again)[&good["key"]], by_key(&r)[&good["key"]]);
}

#[test]
fn one_or_two_jobs_give_the_same_results() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let plan = sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg", "dense.sumocfg"],
        2,
        "policies = [\"optimal\", \"silent\"]",
    );
    let plan = plan.to_str().unwrap();
    ok(
        dir,
        &["batch", "--plan", plan, "--out", "j1", "--jobs", "1"],
    );
    ok(
        dir,
        &["batch", "--plan", plan, "--out", "j2", "--jobs", "2"],
    );
    let (a, b) = (
        rows(&dir.join("j1/results.csv")),
        rows(&dir.join("j2/results.csv")),
    );
    assert_eq!(a.len(), 8);
    assert!(a.iter().all(|r| r["status"] == "ok"));
    assert_eq!(by_key(&a), by_key(&b));
    // And each run's trace is the same bytes (a run's directory is named by its key's hash).
    for r in &a {
        let hash = format!("{:016x}", goalcom::batch::fnv1a64(r["key"].as_bytes()));
        let trace = format!("runs/{hash}/trace_{}_{}.csv", r["policy"], r["seed"]);
        assert_eq!(
            std::fs::read(dir.join("j1").join(&trace)).unwrap(),
            std::fs::read(dir.join("j2").join(&trace)).unwrap(),
            "{trace}"
        );
    }
}

#[cfg(unix)]
#[test]
fn a_killed_batch_resumes_without_partial_rows() {
    use std::os::unix::process::CommandExt;
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let plan = sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg"],
        4,
        "policies = [\"optimal\"]",
    );
    let plan = plan.to_str().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_goalcom"))
        .current_dir(dir)
        .args(["batch", "--plan", plan, "--out", "out", "--jobs", "1"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .process_group(0)
        .spawn()
        .unwrap();
    // Kill the batch and its worker (one process group) once the first row is in.
    let results = dir.join("out/results.csv");
    let start = std::time::Instant::now();
    while std::fs::read_to_string(&results)
        .map(|t| t.lines().count() < 2)
        .unwrap_or(true)
    {
        assert!(start.elapsed().as_secs() < 60, "no row after 60 s");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let killed = Command::new("kill")
        .args(["-KILL", "--", &format!("-{}", child.id())])
        .status()
        .unwrap();
    assert!(killed.success());
    let _ = child.wait();
    let partial = rows(&results);
    assert!(
        !partial.is_empty() && partial.len() < 4,
        "{}",
        partial.len()
    );
    assert!(partial.iter().all(|r| r["status"] == "ok"));
    let out = ok(dir, &["batch", "--plan", plan, "--out", "out"]);
    assert!(
        out.contains(&format!("{} were already ok", partial.len())),
        "{out}"
    );
    let all = rows(&results);
    assert_eq!(all.len(), 4);
    assert_eq!(
        all.iter().map(|r| &r["key"]).collect::<BTreeSet<_>>().len(),
        4
    );
    let left: Vec<String> = std::fs::read_dir(dir.join("out/runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left.len(), 4, "{left:?}");
    assert!(left.iter().all(|n| n.len() == 16), "{left:?}");
}

#[test]
fn sumo_plans_sweep_the_channel_loss() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let plan = sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg"],
        2,
        "policies = [\"optimal\"]\nlosses = [0.0, 0.5]",
    );
    let plan = plan.to_str().unwrap();
    ok(dir, &["batch", "--plan", plan, "--out", "out"]);
    let r = rows(&dir.join("out/results.csv"));
    assert_eq!(r.len(), 4);
    assert!(r.iter().all(|r| r["status"] == "ok"), "{r:?}");
    let lossy: Vec<_> = r
        .iter()
        .filter(|r| r["key"].contains(";loss=0.5"))
        .collect();
    assert_eq!(lossy.len(), 2, "{r:?}");
    for row in &lossy {
        let tx: u64 = row["tx_objects"].parse().unwrap();
        let rx: u64 = row["rx_objects"].parse().unwrap();
        assert!(rx < tx, "loss 0.5: received {rx} of {tx}");
    }
    // The loss-free runs keep the keys of a plan without `losses`.
    for row in r.iter().filter(|r| !r["key"].contains("loss=")) {
        assert!(
            row["key"].ends_with(&format!(";policy=optimal;seed={}", row["seed"])),
            "{}",
            row["key"]
        );
    }
}

#[test]
fn channel_axes_are_checked_and_defaults_keep_the_plan_id() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let lossy = sumo_plan(
        dir,
        "lossy.toml",
        &["normal.sumocfg"],
        1,
        "policies = [\"optimal\"]\nlosses = [1.5]",
    );
    let err = fails(
        dir,
        &["batch", "--plan", lossy.to_str().unwrap(), "--out", "out"],
        "losses",
    );
    assert!(err.contains("not a probability"), "{err}");
    assert!(!dir.join("out").exists());
    for (name, extra, needle) in [
        ("late.toml", "latencies = [-1.0]", "latencies"),
        ("twice.toml", "losses = [0.1, 0.1]", "twice"),
        ("free.toml", "free_space = [true, true]", "twice"),
        ("veh.toml", "vehicle = \"nope.json\"", "vehicle"),
    ] {
        let p = sumo_plan(
            dir,
            name,
            &["normal.sumocfg"],
            1,
            &format!("policies = [\"optimal\"]\n{extra}"),
        );
        fails(
            dir,
            &["batch", "--plan", p.to_str().unwrap(), "--out", "out"],
            needle,
        );
        assert!(!dir.join("out").exists());
    }
    write(
        &dir.join("line.toml"),
        "world = \"line\"\nseeds = [1]\npolicies = [\"optimal\"]\nlosses = [0.0, 0.5]\n",
    );
    fails(
        dir,
        &["batch", "--plan", "line.toml", "--out", "out"],
        "losses: applies to sumo plans",
    );
    assert!(!dir.join("out").exists());
    // Explicit defaults: the same plan id and keys as none.
    let plain = sumo_plan(
        dir,
        "plain.toml",
        &["normal.sumocfg"],
        2,
        "policies = [\"optimal\"]",
    );
    let explicit = sumo_plan(
        dir,
        "explicit.toml",
        &["normal.sumocfg"],
        2,
        "policies = [\"optimal\"]\nlosses = [0]\nlatencies = [0.0]\nfree_space = [false]",
    );
    let other = sumo_plan(
        dir,
        "other.toml",
        &["normal.sumocfg"],
        2,
        "policies = [\"optimal\"]\nlosses = [0.3]",
    );
    let (a, b, c) = (
        goalcom::batch::Plan::load(&plain).unwrap(),
        goalcom::batch::Plan::load(&explicit).unwrap(),
        goalcom::batch::Plan::load(&other).unwrap(),
    );
    assert_eq!(a.id, b.id);
    assert_ne!(a.id, c.id);
    let keys = |p: &goalcom::batch::Plan| p.runs.iter().map(|r| r.key()).collect::<Vec<_>>();
    assert_eq!(keys(&a), keys(&b));
    assert!(keys(&c).iter().all(|k| k.contains(";loss=0.3;seed=")));
}

#[test]
fn a_plan_vehicle_drives_the_city_baselines_only() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(dir, &["train", "grid", "--runs", "2", "--out", "grid"]);
    ok(dir, &["train", "line", "--runs", "2", "--out", "line"]);
    let wrong = sumo_plan(
        dir,
        "wrong.toml",
        &["normal.sumocfg"],
        1,
        "policies = [\"cpm\"]\nvehicle = \"line/policy.json\"",
    );
    fails(
        dir,
        &["batch", "--plan", wrong.to_str().unwrap(), "--out", "out"],
        "vehicle",
    );
    assert!(!dir.join("out").exists());
    // Relative to the plan file.
    let plan = sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg"],
        1,
        "policies = [\"cpm\", \"optimal\"]\nvehicle = \"grid/policy.json\"\nlatencies = [1.0]",
    );
    let elsewhere = tempfile::tempdir().unwrap();
    ok(
        elsewhere.path(),
        &["batch", "--plan", plan.to_str().unwrap(), "--out", "out"],
    );
    let r = rows(&elsewhere.path().join("out/results.csv"));
    assert_eq!(r.len(), 2);
    assert!(r.iter().all(|r| r["status"] == "ok"), "{r:?}");
    let cpm = r.iter().find(|r| r["policy"] == "cpm").unwrap();
    let opt = r.iter().find(|r| r["policy"] == "optimal").unwrap();
    assert!(
        cpm["key"].ends_with(";policy=cpm;vehicle=grid/policy.json;latency=1;seed=1"),
        "{}",
        cpm["key"]
    );
    assert!(!opt["key"].contains("vehicle="), "{}", opt["key"]);
}
