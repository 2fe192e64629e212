//! The Python package (`pyproject.toml`, `python/goalcom/`, `src/py/`): `pip install` of the
//! checkout into a fresh venv, then `tests/python/check_envs.py` runs Gymnasium's `check_env`
//! and PettingZoo's `parallel_api_test` and `api_test` on the grid and SUMO environments, and
//! checks the rich observation, the reward hook and `render_mode="rgb_array"`'s frames, and
//! drives a policy file's greedy vehicle; its SUMO run must write the very `summary.csv` and
//! trace that `goalcom sumo --policy FILE` writes for the same request, and its grid run the
//! row of `goalcom eval grid` at the same seed and P_enter.
//!
//! The wheel is built into `target/python-wheel` (its own cargo target folder: the test's
//! cargo holds `target/release`); the first build compiles the crate and its dependencies
//! (minutes on two cores), later ones only what changed. Timings go to stderr.

mod common;

use std::collections::HashMap;
use std::path::Path;
use std::process::{Command, Output};
use std::time::Instant;

fn run(what: &str, c: &mut Command) -> Output {
    let t = Instant::now();
    let out = c.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    eprintln!("{what}: {:.1} s", t.elapsed().as_secs_f64());
    assert!(
        out.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The rows of a CSV file by column name.
fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let h = r.headers().unwrap().clone();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            h.iter()
                .zip(rec.iter())
                .map(|(k, v)| (k.into(), v.into()))
                .collect()
        })
        .collect()
}

#[test]
fn pip_install_gives_environments_that_pass_the_api_checks_and_run_the_clis_runs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let project = common::project();
    let venv = d.join("venv");
    run(
        "python3 -m venv",
        Command::new(env!("GOALCOM_PYTHON"))
            .args(["-m", "venv"])
            .arg(&venv),
    );
    run(
        "pip install <checkout>",
        Command::new(venv.join("bin/pip"))
            .args(["install", "--quiet", "--disable-pip-version-check"])
            .arg(format!("{}[render,gui]", project.display()))
            .env("CARGO_TARGET_DIR", project.join("target/python-wheel"))
            .env_remove("VIRTUAL_ENV"),
    );
    let goalcom = env!("CARGO_BIN_EXE_goalcom");
    run(
        "goalcom train grid",
        Command::new(goalcom)
            .current_dir(d)
            .args(["train", "grid", "--seed", "3", "--out", "g"]),
    );
    let policy = d.join("g/policy.json");
    let example = project.join("python/examples/rich_policy.py");
    std::fs::copy(&example, d.join("rich_policy.py")).unwrap();
    let config = project.join("sumo/default/normal.sumocfg");
    let fleet_config = project.join("sumo/default/fleet_normal.sumocfg");
    let out = run(
        "check_envs.py",
        Command::new(venv.join("bin/python"))
            .current_dir(d)
            .arg(project.join("tests/python/check_envs.py"))
            .arg(&config)
            .arg(&fleet_config)
            .arg(&policy)
            .arg(d.join("py"))
            .arg(d.join("py_fleet"))
            .arg(d.join("py_render"))
            .arg(d.join("py_rich")),
    );
    // The checks print their own lines ("Passed API test"); the report is the last.
    let stdout = String::from_utf8_lossy(&out.stdout);
    let last = stdout.lines().last().unwrap_or_default();
    let report: serde_json::Value = serde_json::from_str(last).expect("a JSON report line");
    eprintln!("{}", report["timings"]);

    // SUMO: the CLI's run of the same request, with the venv's libsumo.
    run(
        "goalcom sumo",
        Command::new(goalcom)
            .current_dir(d)
            .env("GOALCOM_VENV", &venv)
            .args(["sumo", "-c"])
            .arg(&config)
            .arg("--policy")
            .arg(&policy)
            .args(["--seed", "2", "--out", "cli"]),
    );
    let read = |p: &Path| std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let (cli, py) = (
        rows(&d.join("cli/summary.csv")),
        rows(&d.join("py/summary.csv")),
    );
    assert_eq!(cli.len(), 1);
    assert_eq!(py, cli, "the Python env's summary row is the CLI's");
    assert_eq!(
        read(&d.join("py/summary.csv")),
        read(&d.join("cli/summary.csv"))
    );
    let trace = &cli[0]["trace"];
    assert_eq!(
        read(&d.join("py").join(trace)),
        read(&d.join("cli").join(trace)),
        "{trace}: the Python env's trace is the CLI's"
    );

    // A fleet: every vehicle's trace and the summary, the CLI's.
    run(
        "goalcom sumo (fleet)",
        Command::new(goalcom)
            .current_dir(d)
            .env("GOALCOM_VENV", &venv)
            .args(["sumo", "-c"])
            .arg(&fleet_config)
            .arg("--policy")
            .arg(&policy)
            .args(["--ev-type", "fleetType", "--fleet-size", "3"])
            .args(["--seed", "2", "--out", "cli_fleet"]),
    );
    let (cli, py) = (d.join("cli_fleet"), d.join("py_fleet"));
    let cli_rows = rows(&cli.join("summary.csv"));
    assert_eq!(cli_rows.len(), 4, "three vehicles and the fleet");
    assert_eq!(
        read(&py.join("summary.csv")),
        read(&cli.join("summary.csv"))
    );
    for r in &cli_rows[..3] {
        let t = &r["trace"];
        assert_eq!(read(&py.join(t)), read(&cli.join(t)), "{t}");
    }

    rich_callables_run_as_the_env(d, &venv, &config);

    // The grid: `eval grid`'s learned row at the same seed and P_enter.
    run(
        "goalcom eval grid",
        Command::new(goalcom).current_dir(d).args([
            "eval",
            "grid",
            "--policy",
            "g/policy.json",
            "--p-enter",
            "0.4",
            "--seeds",
            "2",
            "--out",
            "e",
        ]),
    );
    let eval = rows(&d.join("e/summary.csv"));
    let learned = eval
        .iter()
        .find(|r| r["policy"] == "learned")
        .expect("a learned row");
    let grid = &report["grid_row"];
    for column in [
        "steps",
        "travel_time",
        "tx_objects",
        "tx_bytes",
        "true_violations",
        "return_vehicle",
        "return_city",
    ] {
        let mine = &grid[column];
        let theirs: f64 = learned[column].parse().unwrap();
        assert_eq!(
            mine.as_f64(),
            Some(theirs),
            "grid {column}: {mine} vs eval's {theirs}"
        );
    }
}

/// `goalcom sumo` with `rich_policy`'s vehicle and city as `python:` callables on the rich
/// observation (5 slots, seed 2; run in `d`, which holds the module) drives as the Python env
/// with `observation="rich"` and the same functions did into `d/py_rich/vehicle` and `city`:
/// the same summary row (but for the run's key: `trace`, and `policy` for the city) and the
/// same trace bytes.
fn rich_callables_run_as_the_env(d: &Path, venv: &Path, config: &Path) {
    let cases: [(&str, &[&str]); 2] = [
        (
            "vehicle",
            &[
                "--policy",
                "optimal",
                "--vehicle",
                "python:rich_policy:vehicle",
            ],
        ),
        ("city", &["--policy", "python:rich_policy:city"]),
    ];
    for (agent, flags) in cases {
        let out = format!("cli_rich_{agent}");
        run(
            &format!("goalcom sumo (rich {agent})"),
            Command::new(env!("CARGO_BIN_EXE_goalcom"))
                .current_dir(d)
                .env("GOALCOM_VENV", venv)
                .args(["sumo", "-c"])
                .arg(config)
                .args(flags)
                .args(["--python-observation", "rich", "--python-slots", "5"])
                .args(["--seed", "2", "--out", &out]),
        );
        let (cli, py) = (d.join(&out), d.join("py_rich").join(agent));
        let (cli_row, py_row) = (
            rows(&cli.join("summary.csv")).remove(0),
            rows(&py.join("summary.csv")).remove(0),
        );
        for (k, v) in &py_row {
            if k != "trace" && !(agent == "city" && k == "policy") {
                assert_eq!(
                    &cli_row[k], v,
                    "{agent} {k}: the CLI's rich callable and the env"
                );
            }
        }
        assert_eq!(
            cli_row["policy"],
            if agent == "city" { "python" } else { "optimal" }
        );
        let bytes = |p: &Path| std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert_eq!(
            bytes(&cli.join(&cli_row["trace"])),
            bytes(&py.join(&py_row["trace"])),
            "{agent}: the same trace, step for step"
        );
    }
}
