//! `goalcom batch` and `goalcom merge`, the built binary in a fresh folder per test: bad plans
//! refused before any run, failed runs recorded while the others go on, resume after a kill,
//! shards merged back into the whole plan, and the same results with 1 or 2 jobs. SUMO plans
//! run the real libsumo on the default scenarios (about 0.5 s a run).

mod common;

use common::{goalcom, ok, project, rows};
use goalcom::batch::axes::default_p_enter;
use goalcom::world::WorldKind;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;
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

/// A plan over the default SUMO scenarios: `configs` × seeds 1..`seeds` × `policies`; returns
/// its path.
fn sumo_plan(dir: &Path, name: &str, configs: &[&str], seeds: u32, extra: &str) -> String {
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
    path.to_str().unwrap().to_string()
}

/// A plan file's text: one `key = value` line per key, values as TOML.
fn toml(keys: &[(&str, String)]) -> String {
    keys.iter().map(|(k, v)| format!("{k} = {v}\n")).collect()
}

/// A plan's keys and their values as TOML.
type Keys = Vec<(&'static str, String)>;

/// A TOML list of strings.
fn strings(items: &[&str]) -> String {
    let quoted: Vec<String> = items.iter().map(|i| format!("{i:?}")).collect();
    format!("[{}]", quoted.join(", "))
}

/// `words` split on spaces, as arguments.
fn words(text: &str) -> Vec<&str> {
    text.split_whitespace().collect()
}

/// `plan.toml` over `normal.sumocfg` with seeds 1..`seeds`; returns its path.
fn normal_plan(dir: &Path, seeds: u32, extra: &str) -> String {
    sumo_plan(dir, "plan.toml", &["normal.sumocfg"], seeds, extra)
}

#[test]
fn bad_plans_are_refused_before_any_run() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let normal = project().join("sumo/default/normal.sumocfg");
    let normal = normal.to_str().unwrap();
    let (missing, clever, rate, reserved) = ("nope.sumocfg", "clever", 1.5, "--seed");
    let line = |extra: &[(&'static str, String)]| {
        let mut keys = vec![
            ("world", "\"line\"".to_string()),
            ("seeds", "[1]".into()),
            ("policies", strings(&["optimal"])),
        ];
        for (k, v) in extra {
            match keys.iter_mut().find(|(have, _)| have == k) {
                Some(kv) => kv.1 = v.clone(),
                None => keys.push((k, v.clone())),
            }
        }
        keys
    };
    let sumo = |config: &str, extra: &[(&'static str, String)]| {
        let mut keys = vec![
            ("world", "\"sumo\"".to_string()),
            ("configs", strings(&[config])),
        ];
        keys.extend(line(extra).into_iter().skip(1));
        keys
    };
    // (plan, its keys, the key the error names, what it says of the value written)
    let cases: Vec<(&str, Keys, &str, String)> = vec![
        (
            "missing",
            sumo(missing, &[]),
            "configs",
            format!("{missing}: no such file"),
        ),
        (
            "unknown",
            line(&[("policies", strings(&["optimal", clever]))]),
            "policies",
            format!("unknown policy {clever:?}"),
        ),
        (
            "twice",
            line(&[("seeds", "[1, 1]".into())]),
            "seeds",
            "lists 1 twice".into(),
        ),
        (
            "rate",
            line(&[("p_enter", format!("[{rate}]"))]),
            "p_enter",
            format!("{rate} is not a probability"),
        ),
        (
            "grid_exit",
            line(&[("world", "\"grid\"".into()), ("p_exit", "[0.5]".into())]),
            "p_exit",
            "the grid has no P_exit".into(),
        ),
        (
            "sumo_rate",
            sumo(normal, &[("p_enter", "[0.1]".into())]),
            "p_enter",
            "not to sumo".into(),
        ),
        (
            "seed_opt",
            sumo(
                normal,
                &[("sumo_options", format!("[{}]", strings(&[reserved, "3"])))],
            ),
            "sumo_options",
            format!("{reserved} is set by the plan"),
        ),
    ];
    for (name, keys, key, says) in &cases {
        let plan = format!("{name}.toml");
        write(&dir.join(&plan), &toml(keys));
        let err = fails(dir, &["batch", "--plan", &plan, "--out", "out"], key);
        assert!(err.contains(&format!("plan {plan}: {key}: ")), "{err}");
        assert!(err.contains(says.as_str()), "{err} does not say {says:?}");
        assert_eq!(err.lines().count(), 1, "not one line: {err}");
        assert!(!dir.join("out").exists(), "{plan} created the output");
    }
    // A misspelt key is named with the key it misses, and so is every key its absence (and
    // the others') leaves missing.
    let typo = "seed";
    write(&dir.join("typo.toml"), &toml(&[(typo, "[1]".into())]));
    let err = fails(
        dir,
        &words("batch --plan typo.toml --out out"),
        &format!("plan typo.toml: 4 problems: {typo}: unknown key (did you mean seeds?)"),
    );
    for key in ["world", "seeds", "policies"] {
        assert!(err.contains(&format!("; {key}: missing key")), "{err}");
    }
    write(&dir.join("good.toml"), &toml(&line(&[])));
    for shard in ["3/2", "0/4", "1/0", "x"] {
        let args = format!("batch --plan good.toml --out out --shard {shard}");
        fails(dir, &words(&args), &format!("--shard: {shard:?}"));
    }
    fails(
        dir,
        &words("batch --plan good.toml --out out --jobs 0"),
        "--jobs",
    );
    fails(
        dir,
        &words("batch --plan absent.toml --out out"),
        "--plan absent.toml: no such file",
    );
    assert!(!dir.join("out").exists());
    // A policy file for another environment: a grid policy in a line plan.
    ok(dir, &words("train grid --runs 2 --out grid"));
    let wrong = "grid/policy.json";
    write(
        &dir.join("wrong_env.toml"),
        &toml(&line(&[("policies", strings(&[wrong]))])),
    );
    fails(dir, &words("batch --plan wrong_env.toml --out out"), wrong);
    assert!(!dir.join("out").exists());
}

#[test]
fn a_plan_reports_every_problem_at_once_each_naming_its_key() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    // A typo first must not hide the mistakes after it.
    let (typo, clever, rate) = ("polices", "clever", 1.5);
    let keys: Keys = vec![
        ("world", "\"line\"".into()),
        ("seeds", "[1, 1]".into()),
        (typo, strings(&["optimal"])),
        ("policies", strings(&["optimal", clever])),
        ("p_enter", format!("[{rate}]")),
        ("losses", "[0.2]".into()),
    ];
    write(&dir.join("many.toml"), &toml(&keys));
    let needles = [
        "goalcom: error: plan many.toml: 5 problems: ".to_string(),
        format!("{typo}: unknown key"),
        "seeds: lists 1 twice".into(),
        format!("policies: unknown policy {clever:?}"),
        format!("p_enter: {rate} is not a probability"),
        "losses: applies to sumo plans".into(),
    ];
    let needles: Vec<&str> = needles.iter().map(String::as_str).collect();
    let args = words("batch --plan many.toml --out out");
    let err = common::fails_one_line(dir, &args, &needles);
    // In the order of the checks: the typo first, each once.
    let at: Vec<usize> = needles[1..]
        .iter()
        .map(|n| {
            assert_eq!(err.matches(n).count(), 1, "{err}");
            err.find(n).unwrap()
        })
        .collect();
    assert!(at[0] < at[1] && at[1] < at[2], "{err}");
    assert!(!dir.join("out").exists());
}

#[test]
fn line_plan_with_a_learned_policy_resumes_and_shards_merge_back() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(dir, &words("train line --runs 3 --out train"));
    // Paths are relative to the plan's directory.
    std::fs::create_dir(dir.join("plans")).unwrap();
    let (seeds, p_enter) = (3, [0.01, 0.05]);
    let (learned_file, policies) = (
        "../train/policy.json",
        ["optimal", "silent", "../train/policy.json"],
    );
    let p_exit = goalcom::batch::axes::DEFAULT_P_EXIT[0];
    write(
        &dir.join("plans/line.toml"),
        &toml(&[
            ("world", "\"line\"".into()),
            ("seeds", format!("\"1..{seeds}\"")),
            ("p_enter", format!("{p_enter:?}")),
            ("p_exit", format!("[{p_exit:?}]")),
            ("policies", strings(&policies)),
        ]),
    );
    let total = seeds * p_enter.len() * policies.len();
    let plan = "plans/line.toml";
    let listed = ok(dir, &["batch", "--plan", plan, "--out", "all", "--dry-run"]);
    assert_eq!(listed.lines().count(), total);
    assert!(!dir.join("all").exists(), "--dry-run wrote output");
    ok(
        dir,
        &["batch", "--plan", plan, "--out", "all", "--jobs", "2"],
    );
    let all = rows(&dir.join("all/results.csv"));
    assert_eq!(all.len(), total);
    assert!(all
        .iter()
        .all(|r| r["status"] == "ok" && r["error"].is_empty()));
    let plans: BTreeSet<_> = all.iter().map(|r| &r["plan"]).collect();
    assert_eq!(plans.len(), 1);
    let learned: Vec<_> = all.iter().filter(|r| r["policy"] == learned_file).collect();
    assert_eq!(learned.len(), seeds * p_enter.len());
    assert!(learned
        .iter()
        .all(|r| !r["steps"].is_empty() && r["arrived"] == "true"));
    assert!(all
        .iter()
        .all(|r| r["world"] == "line" && r["p_exit"] == p_exit.to_string()));
    assert!(all.iter().all(|r| r["sumo_version"].is_empty()));
    // The summary's values are the worker's: the same run by `eval line` gives the same row.
    ok(
        dir,
        &words("eval line --policy optimal --p-enter 0.05 --seeds 2 --out one"),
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
    assert!(out.contains(&format!("0 of {total} runs")), "{out}");
    assert!(out.contains(&format!("{total} were already ok")), "{out}");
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
    assert_eq!(rows(&dir.join("s1/results.csv")).len(), total.div_ceil(2));
    ok(dir, &["merge", "s1", "s2", "--out", "merged"]);
    let merged = rows(&dir.join("merged/results.csv"));
    assert_eq!(by_key(&merged), by_key(&all));
    // The same shard twice: duplicates, kept once.
    let o = goalcom(dir, &["merge", "s1", "s2", "s1", "--out", "merged2"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("duplicate"));
    assert_eq!(rows(&dir.join("merged2/results.csv")).len(), total);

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
    let flag_seeds = 2;
    let flags = ok(
        dir,
        &words(&format!(
            "batch --world line --seeds 1..{flag_seeds} --policies optimal --out flags"
        )),
    );
    let runs = flag_seeds * default_p_enter(WorldKind::Line).len();
    assert!(flags.contains(&format!("{runs} ok")), "{flags}");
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
    let plan = &normal_plan(
        dir,
        1,
        "demands = [\"\", \"broken.rou.xml\"]\npolicies = [\"optimal\"]",
    );
    let err = fails(
        dir,
        &["batch", "--plan", plan, "--out", "out"],
        "1 run(s) failed",
    );
    assert!(err.contains("results.csv"), "{err}");
    assert!(err.contains("runs/<hash>.failed/"), "{err}");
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
    let plan = &sumo_plan(
        dir,
        "plan.toml",
        &["normal.sumocfg", "dense.sumocfg"],
        2,
        "policies = [\"optimal\", \"silent\"]",
    );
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
        let trace = |j: &str| {
            let run = dir.join(j).join("runs").join(&hash);
            common::sumo_trace(&run, &rows(&run.join("summary.csv"))[0])
        };
        assert_eq!(trace("j1").file_name(), trace("j2").file_name());
        assert_eq!(
            std::fs::read(trace("j1")).unwrap(),
            std::fs::read(trace("j2")).unwrap(),
            "{}",
            trace("j1").display()
        );
    }
}

#[cfg(unix)]
#[test]
fn a_killed_batch_resumes_without_partial_rows() {
    use std::os::unix::process::CommandExt;
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let seeds = 4;
    let plan = &normal_plan(dir, seeds, "policies = [\"optimal\"]");
    let mut child = common::goalcom_command()
        .current_dir(dir)
        .args(["batch", "--plan", plan, "--out", "out", "--jobs", "1"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .process_group(0)
        .spawn()
        .unwrap();
    // Kill the batch and its worker (one process group) once the first row is in.
    common::first_row(dir, &mut child);
    let results = dir.join("out/results.csv");
    let killed = Command::new("kill")
        .args(["-KILL", "--", &format!("-{}", child.id())])
        .status()
        .unwrap();
    assert!(killed.success());
    let _ = child.wait();
    let partial = rows(&results);
    assert!(
        !partial.is_empty() && partial.len() < seeds as usize,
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
    assert_eq!(all.len(), seeds as usize);
    assert_eq!(
        all.iter().map(|r| &r["key"]).collect::<BTreeSet<_>>().len(),
        seeds as usize
    );
    let left: Vec<String> = std::fs::read_dir(dir.join("out/runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left.len(), seeds as usize, "{left:?}");
    assert!(left.iter().all(|n| n.len() == 16), "{left:?}");
}

#[test]
fn sumo_plans_sweep_the_channel_loss() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let (seeds, losses) = (2, [0.0, 0.5]);
    let extra = format!("policies = [\"optimal\"]\nlosses = {losses:?}");
    let plan = &normal_plan(dir, seeds, &extra);
    ok(dir, &["batch", "--plan", plan, "--out", "out"]);
    let r = rows(&dir.join("out/results.csv"));
    assert_eq!(r.len(), seeds as usize * losses.len());
    assert!(r.iter().all(|r| r["status"] == "ok"), "{r:?}");
    let lossy: Vec<_> = r
        .iter()
        .filter(|r| r["key"].contains(&format!(";loss={}", losses[1])))
        .collect();
    assert_eq!(lossy.len(), seeds as usize, "{r:?}");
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
    // (key, value written, what the error says of it); the vehicle needs a cpm/periodic run.
    let cases = [
        ("losses", "[1.5]", "1.5 is not a probability".to_string()),
        ("latencies", "[-1.0]", "-1 is not a delay".into()),
        ("losses", "[0.1, 0.1]", format!("lists {:?} twice", "0.1")),
        ("free_space", "[true, true]", "lists true twice".into()),
        (
            "vehicle",
            "\"nope.json\"",
            "drives the cpm and periodic runs only".into(),
        ),
    ];
    for (i, (key, value, says)) in cases.iter().enumerate() {
        let name = format!("case{i}.toml");
        let extra = format!("policies = [\"optimal\"]\n{key} = {value}");
        let p = sumo_plan(dir, &name, &["normal.sumocfg"], 1, &extra);
        let p = p.as_str();
        let err = fails(
            dir,
            &["batch", "--plan", p, "--out", "out"],
            &format!("{key}: "),
        );
        assert!(err.contains(&format!("plan {p}: {key}: {says}")), "{err}");
        assert!(!dir.join("out").exists());
    }
    let (key, world) = ("losses", "line");
    write(
        &dir.join("line.toml"),
        &toml(&[
            ("world", format!("{world:?}")),
            ("seeds", "[1]".into()),
            ("policies", strings(&["optimal"])),
            (key, "[0.0, 0.5]".into()),
        ]),
    );
    fails(
        dir,
        &words("batch --plan line.toml --out out"),
        &format!("{key}: applies to sumo plans, not to {world}"),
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
        goalcom::batch::Plan::load(Path::new(&plain)).unwrap(),
        goalcom::batch::Plan::load(Path::new(&explicit)).unwrap(),
        goalcom::batch::Plan::load(Path::new(&other)).unwrap(),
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
    let wrong = &sumo_plan(
        dir,
        "wrong.toml",
        &["normal.sumocfg"],
        1,
        "policies = [\"cpm\"]\nvehicle = \"line/policy.json\"",
    );
    fails(dir, &["batch", "--plan", wrong, "--out", "out"], "vehicle");
    assert!(!dir.join("out").exists());
    // Relative to the plan file.
    let plan = &normal_plan(
        dir,
        1,
        "policies = [\"cpm\", \"optimal\"]\nvehicle = \"grid/policy.json\"\nlatencies = [1.0]",
    );
    let elsewhere = tempfile::tempdir().unwrap();
    ok(elsewhere.path(), &["batch", "--plan", plan, "--out", "out"]);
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
