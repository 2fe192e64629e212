//! `goalcom sweep lambda`, the built binary in a fresh folder: the frontier's files and columns,
//! λ = 1 being the paper's training, the baselines' rows being `goalcom eval`'s, the plot, and
//! bad input (one line, no output folder). Plots with the project venv's Python (like
//! `tests/plot_cli.rs`).

mod common;

use common::{fails_one_line, header, ok, rows};
use std::collections::HashMap;
use std::path::Path;

const COLUMNS: &str = "policy,lambda,per_object,travel_time,tx_per_step,full_per_step,tx_objects,steps,arrived,runs,observed_violations,true_violations,observed_violations_in_range,tx_bytes_per_step,full_bytes_per_step";
const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

fn num(row: &HashMap<String, String>, col: &str) -> f64 {
    row[col]
        .parse()
        .unwrap_or_else(|_| panic!("{col} = {:?}", row[col]))
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The folder holds nothing but `names` (no staging folder left over).
fn only(dir: &Path, names: &[&str]) {
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut want: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    want.sort();
    assert_eq!(found, want, "{}", dir.display());
}

#[test]
fn grid_sweep_writes_the_frontier_with_the_paper_at_lambda_1() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let args = [
        "sweep", "lambda", "--values", "0,1,8", "--seeds", "1..2", "--out", "sw",
    ];
    let stdout = ok(dir, &args);
    assert!(stdout.contains("1 (paper)"), "{stdout}");
    let sw = dir.join("sw");
    only(
        &sw,
        &[
            "baselines",
            "frontier.csv",
            "frontier.png",
            "lambda_0",
            "lambda_1",
            "lambda_8",
        ],
    );

    // frontier.csv: the columns, one row per λ in the given order, then the baselines.
    assert_eq!(header(&sw.join("frontier.csv")), COLUMNS);
    let f = rows(&sw.join("frontier.csv"));
    let policies: Vec<&str> = f.iter().map(|r| r["policy"].as_str()).collect();
    assert_eq!(
        policies,
        ["learned", "learned", "learned", "optimal", "full", "silent"]
    );
    for (r, (lambda, per_object)) in f.iter().zip([(0.0, 0.0), (1.0, -2.0), (8.0, -16.0)]) {
        assert_eq!(num(r, "lambda"), lambda);
        assert_eq!(num(r, "per_object"), per_object);
    }
    for r in &f[3..] {
        assert_eq!(r["lambda"], "", "{r:?}");
        assert_eq!(r["per_object"], "", "{r:?}");
    }
    for r in &f {
        // 2 seeds × the 2 default densities; pooled rate = total objects / total steps.
        assert_eq!(r["runs"], "4", "{r:?}");
        let rate = num(r, "tx_objects") / num(r, "steps");
        assert!((num(r, "tx_per_step") - rate).abs() < 1e-12, "{r:?}");
        assert_ne!(r["observed_violations_in_range"], "", "{r:?}");
    }
    // Free transmissions send more than costly ones (measured on train seeds 1–5 with these
    // evaluation seeds: λ = 0 sends 0.54–1.33 objects per step, λ = 8 at most 0.036).
    assert!(
        num(&f[0], "tx_per_step") >= num(&f[2], "tx_per_step"),
        "λ = 0: {:?}, λ = 8: {:?}",
        f[0],
        f[2]
    );

    // λ = 1 is the paper's config: the same training as `goalcom train grid`.
    ok(dir, &["train", "grid", "--seed", "1", "--out", "t"]);
    for file in ["policy.json", "training.csv"] {
        assert!(
            read(&sw.join("lambda_1").join(file)) == read(&dir.join("t").join(file)),
            "lambda_1/{file} differs from `train grid`"
        );
    }

    // Each λ's evaluation holds the learned pair only, exactly as `goalcom eval` runs it.
    let learned = rows(&sw.join("lambda_8/eval/summary.csv"));
    assert_eq!(learned.len(), 4);
    assert!(learned.iter().all(|r| r["policy"] == "learned"));
    ok(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "sw/lambda_8/policy.json",
            "--seeds",
            "1..2",
            "--out",
            "e8",
        ],
    );
    let e8: Vec<_> = rows(&dir.join("e8/summary.csv"))
        .into_iter()
        .filter(|r| r["policy"] == "learned")
        .collect();
    assert_eq!(learned, e8);

    // The baselines are evaluated once, and equal `goalcom eval grid --policy <baseline>`.
    let base = rows(&sw.join("baselines/summary.csv"));
    assert_eq!(base.len(), 3 * 4);
    ok(
        dir,
        &[
            "eval", "grid", "--policy", "optimal", "--seeds", "1..2", "--out", "eo",
        ],
    );
    let eo = rows(&dir.join("eo/summary.csv"));
    let optimal: Vec<_> = base
        .iter()
        .filter(|r| r["policy"] == "optimal")
        .cloned()
        .collect();
    assert_eq!(optimal, eo);
    let sum = |col: &str| eo.iter().map(|r| num(r, col)).sum::<f64>();
    assert_eq!(num(&f[3], "tx_objects"), sum("tx_objects"));
    assert_eq!(num(&f[3], "steps"), sum("steps"));
    assert_eq!(num(&f[3], "true_violations"), sum("true_violations"));

    // The plot is a real PNG; a rerun into the same folder replaces it with the same bytes.
    let png = read(&sw.join("frontier.png"));
    assert!(
        png.starts_with(PNG_MAGIC) && png.len() > 20_000,
        "{}",
        png.len()
    );
    let csv = read(&sw.join("frontier.csv"));
    ok(dir, &args);
    assert!(read(&sw.join("frontier.png")) == png, "PNG bytes differ");
    assert_eq!(read(&sw.join("frontier.csv")), csv);
    only(
        &sw,
        &[
            "baselines",
            "frontier.csv",
            "frontier.png",
            "lambda_0",
            "lambda_1",
            "lambda_8",
        ],
    );
}

#[test]
fn line_sweep_has_no_in_range_counts() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(
        dir,
        &[
            "sweep",
            "lambda",
            "--world",
            "line",
            "--values",
            "0.5,4",
            "--runs",
            "30",
            "--seeds",
            "1",
            "--p-enter",
            "0.05",
            "--out",
            "sl",
        ],
    );
    let f = rows(&dir.join("sl/frontier.csv"));
    assert_eq!(f.len(), 2 + 3);
    assert_eq!(num(&f[0], "per_object"), -1.0);
    assert_eq!(num(&f[1], "per_object"), -8.0);
    for r in &f {
        assert_eq!(r["runs"], "1");
        assert_eq!(r["observed_violations_in_range"], "", "{r:?}");
    }
    let policy: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("sl/lambda_4/policy.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(policy["env"], "line");
    assert_eq!(policy["runs"], 30);
    assert_eq!(policy["config"]["city"]["rewards"]["per_object"], -8.0);
    assert!(dir
        .join("sl/lambda_0.5/eval/trace_learned_0.05_0.5_1.csv")
        .is_file());
    assert!(dir.join("sl/frontier.png").is_file());
}

#[test]
fn bad_input_is_one_line_and_leaves_no_folder() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let cases: &[(&[&str], &[&str])] = &[
        (&["--values", "0,-1"], &["--values", "-1"]),
        (&["--values", "NaN"], &["--values", "NaN"]),
        (&["--values", "inf"], &["--values", "inf"]),
        (&["--values", ""], &["--values", "empty"]),
        (&["--values", "1,1"], &["--values", "twice"]),
        (&["--values", "1,x"], &["--values", "\"x\""]),
        (&["--world", "sumo"], &["--world", "sumo"]),
        (&["--world", "road"], &["--world", "road"]),
        (&["--seeds", "3..1"], &["--seeds"]),
        (&["--p-enter", "1.5"], &["--p-enter", "1.5"]),
        (&["--p-exit", "0.5"], &["--p-exit", "grid"]),
        (&["--world", "line", "--p-exit", "NaN"], &["--p-exit"]),
        (&["--runs", "0"], &["--runs"]),
        (&["--config", "missing.toml"], &["missing.toml"]),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["sweep", "lambda", "--out", "bad/sw"];
        args.extend_from_slice(extra);
        fails_one_line(dir, &args, needles);
        assert!(!dir.join("bad").exists(), "{args:?} left bad/");
    }
    // A config whose per-object cost is 0 has nothing to scale.
    std::fs::write(dir.join("free.toml"), "[city.rewards]\nper_object = 0.0\n").unwrap();
    fails_one_line(
        dir,
        &[
            "sweep",
            "lambda",
            "--config",
            "free.toml",
            "--out",
            "bad/sw",
        ],
        &["per_object", "0"],
    );
    assert!(!dir.join("bad").exists());
}

#[test]
fn frontier_plot_draws_a_point_that_never_arrived_and_rejects_other_csvs() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let csv = dir.join("frontier.csv");
    std::fs::write(
        &csv,
        format!(
            "{COLUMNS}\n\
             learned,0.0,0.0,120.0,1.5,2.0,300,200,2,2,0,1,0\n\
             learned,1.0,-2.0,,0.0,2.0,0,4000,0,2,0,0,0\n\
             optimal,,,240.0,0.3,1.2,100,300,2,2,0,0,0\n"
        ),
    )
    .unwrap();
    let written = goalcom::cmd::plot::frontier(&csv, &dir.join("png")).unwrap();
    assert_eq!(written, vec![dir.join("png/frontier.png")]);
    assert!(read(&written[0]).starts_with(PNG_MAGIC));

    std::fs::write(dir.join("summary.csv"), "policy,seed\nlearned,1\n").unwrap();
    let e = goalcom::cmd::plot::frontier(&dir.join("summary.csv"), dir)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("summary.csv") && e.contains("not a goalcom frontier"),
        "{e}"
    );
}

#[test]
fn a_sweep_that_fails_after_training_leaves_nothing_behind() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    std::fs::create_dir(dir.join("kept")).unwrap();
    std::fs::write(dir.join("kept/mine.txt"), "x").unwrap();
    for out in ["new/sw", "kept"] {
        // No plotting runtime: training and evaluation succeed, drawing the frontier fails.
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_goalcom"))
            .current_dir(dir)
            .env("GOALCOM_VENV", dir.join("no-venv"))
            .args([
                "sweep", "lambda", "--values", "0,1", "--seeds", "1", "--out", out,
            ])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains("GOALCOM_VENV"), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
    assert!(!dir.join("new").exists(), "left new/");
    only(&dir.join("kept"), &["mine.txt"]);
}
