//! `goalcom::cmd::plot`: real traces from the built binary (cell road and grid) become valid,
//! non-trivial PNGs at most 2000 px wide, the same input gives the same bytes, and a directory
//! without goalcom output is one error naming it. Runs the project venv's Python (like `tests/sumo_runtime.rs`).

mod common;

use goalcom::cmd::plot::{self, PlotOptions};
use std::path::{Path, PathBuf};

const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

fn ok(dir: &Path, args: &[&str]) {
    common::ok(dir, args);
}

fn names(paths: &[PathBuf]) -> Vec<String> {
    paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

/// Figures stay at most about this wide at the default DPI (`fig_summary` of four densities
/// was 2937 px).
const MAX_WIDTH_PX: u32 = 2000;

/// Width and height of a PNG, from its IHDR chunk (bytes 16..24, big-endian).
fn png_size(bytes: &[u8]) -> (u32, u32) {
    let be = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    assert_eq!(&bytes[12..16], b"IHDR");
    (be(16), be(20))
}

fn assert_png(path: &Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.starts_with(PNG_MAGIC),
        "{} is not a PNG",
        path.display()
    );
    let (width, height) = png_size(&bytes);
    assert!(
        width <= MAX_WIDTH_PX && height > 0,
        "{} is {width} x {height} px, wider than {MAX_WIDTH_PX}",
        path.display()
    );
    assert!(
        bytes.len() > 20_000,
        "{} is only {} bytes",
        path.display(),
        bytes.len()
    );
    bytes
}

#[test]
fn cell_road_and_grid_traces_become_the_paper_figures() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    ok(dir, &["train", "line", "--runs", "30", "--out", "pl"]);
    ok(
        dir,
        &[
            "eval",
            "line",
            "--policy",
            "pl/policy.json",
            "--seeds",
            "1..2",
            "--p-enter",
            "0.05",
            "--out",
            "runs/line",
        ],
    );
    ok(dir, &["train", "grid", "--runs", "50", "--out", "pg"]);
    ok(
        dir,
        &[
            "eval",
            "grid",
            "--policy",
            "pg/policy.json",
            "--seeds",
            "1..2",
            "--p-enter",
            "0.35,0.45",
            "--out",
            "runs/grid",
        ],
    );

    // The parent of two eval directories: both worlds are read, one set of figures each.
    let runs = dir.join("runs");
    let written = plot::run(&runs).unwrap();
    let expected: Vec<String> = ["grid", "line"]
        .iter()
        .flat_map(|w| {
            ["position", "transmissions", "distance", "summary"]
                .map(|kind| format!("fig_{kind}_{w}.png"))
        })
        .collect();
    assert_eq!(names(&written), expected);
    for p in &written {
        assert_eq!(p.parent().unwrap(), runs.join("figures"));
        assert_png(p);
    }

    // The grid summary has bytes, so fig_summary_grid has its bytes panel (checked for
    // determinism below with the other figures).
    assert!(common::header(&runs.join("grid/summary.csv"))
        .split(',')
        .any(|c| c == "tx_bytes"));

    // Same input, same bytes: the grid directory alone, into another folder.
    let again = dir.join("again");
    let rewritten = plot::run_with(
        &runs.join("grid"),
        &PlotOptions {
            out: Some(again.clone()),
            ..PlotOptions::default()
        },
    )
    .unwrap();
    assert_eq!(names(&rewritten), expected[..4]);
    for p in &rewritten {
        let first = runs.join("figures").join(p.file_name().unwrap());
        assert!(
            assert_png(p) == assert_png(&first),
            "{} differs from {}",
            p.display(),
            first.display()
        );
    }
}

/// Four densities (2 P_enter × 2 P_exit) on the cell road: every figure, the summary's three
/// panels of four density groups included, stays within [`MAX_WIDTH_PX`].
#[test]
fn four_densities_stay_within_the_width() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let args = "eval line --policy optimal --p-enter 0.02,0.05 --p-exit 0.4,0.5 --seeds 1..2 \
                --out e";
    ok(dir, &args.split_whitespace().collect::<Vec<_>>());
    let written = plot::run(&dir.join("e")).unwrap();
    assert_eq!(written.len(), 4, "{written:?}");
    for p in &written {
        assert_png(p);
    }
}

#[test]
fn a_directory_without_goalcom_output_is_an_error_naming_it() {
    let d = tempfile::tempdir().unwrap();
    let empty = d.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    std::fs::write(empty.join("notes.txt"), "not a trace\n").unwrap();
    let msg = plot::run(&empty).unwrap_err().to_string();
    assert!(msg.starts_with("plot: "), "{msg}");
    assert!(msg.contains(&empty.display().to_string()), "{msg}");
    assert!(msg.contains("no summary.csv"), "{msg}");
    assert_eq!(msg.lines().count(), 1, "{msg}");
    assert!(!empty.join("figures").exists());

    let missing = d.path().join("missing");
    let msg = plot::run(&missing).unwrap_err().to_string();
    assert!(msg.contains(&missing.display().to_string()), "{msg}");
    assert!(msg.contains("no such directory"), "{msg}");
}

/// A batch `results.csv` (SUMO world: `p_enter` empty, `config` instead of `scenario`, a
/// free-space axis that tells runs of one policy apart) draws
/// the per-policy summary figure.
#[test]
fn a_sumo_batch_draws_its_summary_figure() {
    let d = tempfile::tempdir().unwrap();
    let cfg = common::project().join("sumo/default/normal.sumocfg");
    ok(
        d.path(),
        &[
            "batch",
            "--world",
            "sumo",
            "--configs",
            cfg.to_str().unwrap(),
            "--seeds",
            "1..2",
            "--policies",
            "optimal,silent",
            "--free-space",
            "false,true",
            "--out",
            "b",
        ],
    );
    let written = plot::run(&d.path().join("b")).unwrap();
    assert_eq!(names(&written), vec!["fig_summary_sumo.png"]);
    assert_png(&written[0]);
}

/// `plot::channel`: a sweep's channel.csv (one latency with a loss where no run arrived)
/// becomes channel.png, the same bytes twice; another CSV is one error naming it.
#[test]
fn channel_plot_is_deterministic_and_rejects_other_csvs() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let csv = dir.join("channel.csv");
    std::fs::write(
        &csv,
        "loss,latency_s,policy,travel_time,tx_per_step,rx_per_step,observed_violations,\
         true_violations,observed_violations_in_range,arrived,runs\n\
         0.0,0.0,learned,40.5,0.5,0.5,0,0,0,4,4\n\
         0.0,0.0,optimal,38.0,1.0,1.0,0,0,0,4,4\n\
         0.0,1.0,learned,41.5,0.5,0.5,0,1,0,4,4\n\
         0.0,1.0,optimal,39.0,1.0,1.0,0,0,0,4,4\n\
         0.5,0.0,learned,45.5,0.5,0.25,0,3,0,4,4\n\
         0.5,0.0,optimal,,1.0,0.5,0,2,0,0,4\n\
         0.5,1.0,learned,47.5,0.5,0.25,0,5,0,4,4\n\
         0.5,1.0,optimal,43.0,1.0,0.5,0,4,0,4,4\n",
    )
    .unwrap();
    let first = plot::channel(&csv, &dir.join("a")).unwrap();
    assert_eq!(first, dir.join("a/channel.png"));
    let again = plot::channel(&csv, &dir.join("b")).unwrap();
    assert!(
        assert_png(&first) == assert_png(&again),
        "channel.png bytes differ"
    );

    std::fs::write(dir.join("other.csv"), "policy,seed\nlearned,1\n").unwrap();
    let msg = plot::channel(&dir.join("other.csv"), dir)
        .unwrap_err()
        .to_string();
    assert!(
        msg.starts_with("plot: ") && msg.contains("other.csv"),
        "{msg}"
    );
    assert!(msg.contains("not a goalcom channel sweep"), "{msg}");
    assert_eq!(msg.lines().count(), 1, "{msg}");
}
