//! The Python runtime layer against real libsumo: locating (and on first use installing) the
//! venv, the version, stepping a real scenario, and the errors of failed starts.
//!
//! libsumo holds one simulation per process, so every scenario runs in a child process: this
//! test binary re-executed with `GOALCOM_TEST_SCENARIO=<name>`, which makes the `scenario`
//! test run that scenario and nothing else. The children inherit no `GOALCOM_VENV` or
//! `VIRTUAL_ENV`, so they use (and on first use create) the checkout's `.venv`; several of
//! them start at once, which also exercises the install lock for real.
//!
//! `cargo test --release --test sumo_runtime bench -- --ignored --nocapture` prints the
//! timings quoted in sumo/NOTES.md.

use goalcom::sumo::{Runtime, Source};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Instant;

const SCENARIO: &str = "GOALCOM_TEST_SCENARIO";

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn config(name: &str) -> String {
    project()
        .join("sumo/default")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// Runs scenario `name` in a child process with `cwd`, extra `envs` and `removed` variables.
fn child(name: &str, cwd: &Path, envs: &[(&str, &str)], removed: &[&str]) -> Output {
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args(["--exact", "scenario", "--nocapture", "--test-threads=1"])
        .current_dir(cwd)
        .env(SCENARIO, name)
        .env_remove("GOALCOM_VENV")
        .env_remove("VIRTUAL_ENV");
    for (k, v) in envs {
        cmd.env(k, v);
    }
    for k in removed {
        cmd.env_remove(k);
    }
    cmd.output().unwrap()
}

/// Runs scenario `name` in the checkout and returns its `key=value` result lines, failing with
/// the child's output if it failed.
fn run(name: &str) -> (Vec<(String, String)>, String) {
    let out = child(name, &project(), &[], &[]);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "scenario {name} failed ({})\nstdout:\n{stdout}\nstderr:\n{stderr}",
        out.status
    );
    let results = stdout
        .lines()
        .filter_map(result_line)
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    (results, stderr)
}

/// The `key=value` part of a result line (libtest may print `test scenario ... ` before it).
fn result_line(line: &str) -> Option<&str> {
    line.find("RESULT ").map(|i| &line[i + "RESULT ".len()..])
}

fn get<'a>(results: &'a [(String, String)], key: &str) -> &'a str {
    results
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
        .unwrap_or_else(|| panic!("no result {key} in {results:?}"))
}

fn result(key: &str, value: impl std::fmt::Display) {
    println!("RESULT {key}={value}");
}

/// The child side: runs the scenario named by `GOALCOM_TEST_SCENARIO`; a no-op otherwise.
#[test]
fn scenario() {
    let Ok(name) = std::env::var(SCENARIO) else {
        return;
    };
    match name.as_str() {
        "locate" => {
            let t = Instant::now();
            let rt = Runtime::locate_or_install().unwrap();
            result("seconds", t.elapsed().as_secs_f64());
            result("source", format!("{:?}", rt.venv().source));
            result("venv", rt.venv().root.display());
            result("version", rt.sumo_version().unwrap());
        }
        "run_normal" => {
            let rt = Runtime::locate_or_install().unwrap();
            let args = vec!["-c".to_string(), config("normal.sumocfg")];
            let mut sim = rt.start(&args).unwrap();
            let second = rt
                .start(&args)
                .err()
                .expect("a second start must be refused");
            result("second_start", second);
            result("t0", sim.time().unwrap());
            result("end", sim.end_time().unwrap());
            let mut last = sim.time().unwrap();
            for _ in 0..20 {
                sim.step().unwrap();
                let t = sim.time().unwrap();
                assert!(t > last, "time went from {last} to {t}");
                last = t;
            }
            result("t20", last);
            sim.close().unwrap();
            // libsumo starts again after close, from time 0.
            let sim = rt.start(&args).unwrap();
            result("restart_t0", sim.time().unwrap());
            drop(sim); // Drop closes.
            let sim = rt.start(&args).unwrap();
            result("after_drop_t0", sim.time().unwrap());
        }
        "missing_cfg" => {
            let rt = Runtime::locate_or_install().unwrap();
            let dir = tempfile::tempdir().unwrap();
            let missing = dir.path().join("nope.sumocfg");
            let args = vec!["-c".to_string(), missing.to_string_lossy().into_owned()];
            result("error", rt.start(&args).err().expect("must fail"));
            // The failed start was closed: a good one works right after.
            let mut sim = rt.start(&["-c".into(), config("normal.sumocfg")]).unwrap();
            sim.step().unwrap();
            result("recovered_t", sim.time().unwrap());
        }
        "broken_net" => {
            let rt = Runtime::locate_or_install().unwrap();
            let dir = tempfile::tempdir().unwrap();
            let net = std::fs::read(project().join("sumo/default/road.net.xml")).unwrap();
            let broken = dir.path().join("broken.net.xml");
            std::fs::write(&broken, &net[..3000]).unwrap(); // cut inside an element
            let args = vec!["-n".to_string(), broken.to_string_lossy().into_owned()];
            result("error", rt.start(&args).err().expect("must fail"));
        }
        "pip_unreachable" => {
            // cwd is a fresh project whose pip index is unreachable.
            let err = Runtime::locate_or_install().err().expect("must fail");
            result("error", err);
        }
        "bench" => bench_scenario(),
        other => panic!("unknown scenario {other}"),
    }
}

#[test]
fn locate_installs_once_then_reuses_the_project_venv() {
    let (first, stderr) = run("locate");
    assert_eq!(get(&first, "version"), "1.28.0");
    let venv = project().join(".venv");
    assert_eq!(get(&first, "venv"), venv.display().to_string());
    if get(&first, "source") == "Installed" {
        assert!(
            stderr.contains("goalcom: no Python venv with libsumo found"),
            "{stderr}"
        );
        assert!(stderr.contains("goalcom: installed"), "{stderr}");
    }
    let (second, stderr) = run("locate");
    assert_eq!(get(&second, "source"), "Project");
    assert_eq!(get(&second, "venv"), venv.display().to_string());
    assert!(
        !stderr.contains("goalcom:"),
        "a warm locate must be silent: {stderr}"
    );
    assert!(!venv.join(goalcom::sumo::venv::INCOMPLETE).exists());
}

/// Regression: with pyo3's auto-initialize the embedded interpreter took its standard library
/// from the first `python3` on PATH; with Debian's first it failed with
/// `ModuleNotFoundError: No module named '_socket'`.
#[test]
fn embedded_python_does_not_depend_on_python3_on_path() {
    let out = child("locate", &project(), &[("PATH", "/usr/bin:/bin")], &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("RESULT version=1.28.0"), "{stdout}");
}

#[test]
fn normal_scenario_steps_and_closes() {
    let (r, _) = run("run_normal");
    assert_eq!(get(&r, "t0"), "0");
    let cfg = std::fs::read_to_string(config("normal.sumocfg")).unwrap();
    let end = cfg
        .split("<end value=\"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .unwrap();
    assert_eq!(
        get(&r, "end").parse::<f64>().unwrap(),
        end.parse::<f64>().unwrap()
    );
    assert_eq!(get(&r, "t20"), "20");
    assert_eq!(get(&r, "restart_t0"), "0");
    assert_eq!(get(&r, "after_drop_t0"), "0");
    assert!(
        get(&r, "second_start").starts_with("sumo: a simulation is already running"),
        "{r:?}"
    );
}

#[test]
fn missing_config_names_the_file() {
    let (r, _) = run("missing_cfg");
    let err = get(&r, "error");
    assert!(
        err.starts_with("sumo: TraCIException: Could not access configuration '"),
        "{err}"
    );
    assert!(err.contains("nope.sumocfg"), "{err}");
    assert_eq!(get(&r, "recovered_t"), "1");
}

#[test]
fn malformed_net_gives_sumos_reason() {
    let (r, stderr) = run("broken_net");
    let err = get(&r, "error");
    assert!(
        err.starts_with("sumo: TraCIException: Process Error ("),
        "{err}"
    );
    assert!(err.contains("In file '"), "{err}");
    assert!(err.contains("broken.net.xml"), "{err}");
    assert!(err.contains("At line/column"), "{err}");
    // SUMO's reasons are in the one-line error, not printed a second time.
    assert!(!stderr.contains("Error: "), "{stderr}");
}

#[test]
fn unreachable_pip_fails_clearly_and_leaves_no_venv() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("python")).unwrap();
    std::fs::write(
        dir.path().join("python/requirements.txt"),
        "libsumo==1.28.0\n",
    )
    .unwrap();
    let out = child(
        "pip_unreachable",
        dir.path(),
        &[
            ("PIP_INDEX_URL", "http://127.0.0.1:9/simple"),
            ("PIP_RETRIES", "0"),
            ("PIP_TIMEOUT", "2"),
            ("PIP_NO_CACHE_DIR", "1"),
        ],
        &["PIP_FIND_LINKS", "PIP_EXTRA_INDEX_URL"],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stdout}\n{stderr}");
    let err = stdout
        .lines()
        .filter_map(result_line)
        .find_map(|l| l.strip_prefix("error="))
        .unwrap_or_else(|| panic!("{stdout}"));
    let venv = dir.path().join(".venv");
    assert!(
        err.starts_with(&format!(
            "python runtime: could not install {} into {} (pip exit status: 1; ",
            dir.path().join("python/requirements.txt").display(),
            venv.display()
        )),
        "{err}"
    );
    assert!(err.contains("libsumo==1.28.0"), "{err}");
    assert!(!venv.exists(), "a failed install left {}", venv.display());
    assert!(
        stderr.contains("goalcom: no Python venv with libsumo found"),
        "{stderr}"
    );
}

/// Timings for sumo/NOTES.md: warm locate, libsumo dense to the end, bare `sumo -c`.
#[test]
#[ignore = "measurement; run with --ignored --nocapture"]
fn bench() {
    let (r, _) = run("bench");
    for (k, v) in &r {
        println!("{k} = {v}");
    }
}

fn bench_scenario() {
    let t = Instant::now();
    let rt = Runtime::locate_or_install().unwrap();
    result("locate_and_import_s", t.elapsed().as_secs_f64());
    assert_ne!(
        rt.venv().source,
        Source::Installed,
        "run the tests once first"
    );
    let args = vec!["-c".to_string(), config("dense.sumocfg")];
    let mut end = 0.0;
    for round in 0..3 {
        let t = Instant::now();
        let mut sim = rt.start(&args).unwrap();
        let start_s = t.elapsed().as_secs_f64();
        end = sim.end_time().unwrap();
        let t = Instant::now();
        let mut steps = 0u32;
        while sim.time().unwrap() < end {
            sim.step().unwrap();
            steps += 1;
        }
        let loop_s = t.elapsed().as_secs_f64();
        sim.close().unwrap();
        result(&format!("rust_start_s_{round}"), start_s);
        result(
            &format!("rust_dense_{round}"),
            format!(
                "{steps} steps in {loop_s:.4} s = {:.0} steps/s",
                steps as f64 / loop_s
            ),
        );
    }
    for round in 0..3 {
        let t = Instant::now();
        let out = Command::new(rt.sumo_binary())
            .args(["-c", &config("dense.sumocfg")])
            .args(["--duration-log.statistics", "true"])
            .args(["--duration-log.disable", "false"])
            .output()
            .unwrap();
        let s = t.elapsed().as_secs_f64();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stdout = String::from_utf8_lossy(&out.stdout);
        let own = |key: &str| {
            stdout
                .lines()
                .find_map(|l| l.trim().strip_prefix(key))
                .unwrap_or("?")
                .trim()
                .to_string()
        };
        result(
            &format!("bare_sumo_dense_{round}"),
            format!(
                "{end} steps, whole process {s:.3} s = {:.0} steps/s; SUMO's own Duration {}, \
                 Real time factor {}",
                end / s,
                own("Duration:"),
                own("Real time factor:")
            ),
        );
    }
}
