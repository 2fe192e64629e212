//! `goalcom::cmd::plot`: real traces from the built binary (cell road and grid) become valid,
//! non-trivial PNGs at most 2000 px wide, whose texts are readable (none smaller than 12 px,
//! none cut off, no value label over a whisker, bar, legend or another label), the same input
//! gives the same bytes, a SUMO scenario gets one city range from its cameras, what is not
//! drawn is named with the reason, and a directory without goalcom output is one error naming
//! it. Runs the project venv's Python (like `tests/sumo_runtime.rs`).

mod common;

use goalcom::cmd::plot::{self, PlotOptions};
use std::collections::HashMap;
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

/// The text keys of a PNG (its `tEXt` and uncompressed `iTXt` chunks): keyword → text.
fn png_text(bytes: &[u8]) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut at = PNG_MAGIC.len();
    while at + 8 <= bytes.len() {
        let len = u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
        let kind = &bytes[at + 4..at + 8];
        let data = &bytes[at + 8..at + 8 + len];
        let split = |d: &[u8]| {
            let nul = d.iter().position(|&b| b == 0).unwrap();
            (String::from_utf8_lossy(&d[..nul]).into_owned(), nul)
        };
        if kind == b"tEXt" {
            let (key, nul) = split(data);
            // Latin-1: every byte is its code point.
            out.insert(key, data[nul + 1..].iter().map(|&b| b as char).collect());
        } else if kind == b"iTXt" {
            let (key, nul) = split(data);
            assert_eq!(data[nul + 1], 0, "{key}: a compressed iTXt chunk");
            // Then the compression method, a language tag and a translated keyword, each
            // NUL-terminated but the first.
            let rest = &data[nul + 3..];
            let lang = rest.iter().position(|&b| b == 0).unwrap();
            let rest = &rest[lang + 1..];
            let translated = rest.iter().position(|&b| b == 0).unwrap();
            out.insert(
                key,
                String::from_utf8(rest[translated + 1..].to_vec()).unwrap(),
            );
        }
        at += 12 + len;
    }
    out
}

/// The smallest text a figure may have, in pixels at its saved size (8 pt at 110 dpi is
/// 12.2 px; the summary's value labels were 6 pt, 9.2 px, digits about 6 px tall).
const MIN_TEXT_PX: f64 = 12.0;

/// What `plot.py` measured on the drawn figure (its PNG text keys): the smallest text, the
/// texts reaching out of the figure (a panel title was cut off at the edge) and the value
/// labels that overlap a whisker, a bar, a legend or another label.
fn assert_readable(path: &Path, bytes: &[u8]) {
    let text = png_text(bytes);
    let key = |k: &str| {
        text.get(k)
            .unwrap_or_else(|| panic!("{}: no text key {k:?} in {text:?}", path.display()))
    };
    let smallest: f64 = key("smallest text (px)").parse().unwrap();
    assert!(
        smallest >= MIN_TEXT_PX,
        "{}: a text of {smallest} px",
        path.display()
    );
    assert_eq!(key("cut-off texts"), "0", "{}", path.display());
    assert_eq!(key("overlapping value labels"), "0", "{}", path.display());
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
    assert_readable(path, &bytes);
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

/// The intervals of `x` where the line `y = lane_y` lies inside the union of the camera POIs'
/// discs of `cameras.add.xml` (the straight road: the EV drives along `y = lane_y`).
fn discs_on_line(cameras: &Path, lane_y: f64) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(cameras).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let mut spans: Vec<(f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("poi") && n.attribute("type") == Some("camera"))
        .map(|poi| {
            let num = |v: Option<&str>| v.unwrap().parse::<f64>().unwrap();
            let (x, y) = (num(poi.attribute("x")), num(poi.attribute("y")));
            let range = num(poi
                .children()
                .find(|p| p.attribute("key") == Some("range"))
                .and_then(|p| p.attribute("value")));
            let half = (range * range - (y - lane_y).powi(2)).sqrt();
            (x - half, x + half)
        })
        .collect();
    spans.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for (a, b) in spans {
        match merged.last_mut() {
            Some(last) if a <= last.1 => last.1 = last.1.max(b),
            _ => merged.push((a, b)),
        }
    }
    merged
}

/// `a to b, c to d` of a PNG text line (after its `label: `) as intervals.
fn spans_of(line: &str) -> Vec<(f64, f64)> {
    let (_, rest) = line.rsplit_once(": ").unwrap();
    let numbers = rest.split(" m (").next().unwrap();
    numbers
        .split(", ")
        .map(|s| {
            let (a, b) = s.split_once(" to ").unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

/// Two SUMO runs of one seed, on two scenario files that share the straight road's cameras
/// (`normal`, `dense`): `goalcom plot` draws one city range, the same in both panels, equal
/// to the cameras' discs on the EV's lane centre line (59.4–180.6 m; it was 63–180 in one
/// panel and 60–180 in the other, from each panel's own trace) and agreeing with every step's
/// `in_city_range`; each arrival is labelled on the x-axis's clock (SUMO time: the "arrives
/// 67 s" line ended near 97 s); and the summary it cannot draw from one seed is named on
/// stderr with the reason (it was skipped silently).
#[test]
fn a_sumo_scenario_gets_one_city_range_from_its_cameras() {
    let d = tempfile::tempdir().unwrap();
    let road = common::project().join("sumo/default");
    for demand in ["normal", "dense"] {
        let cfg = road.join(format!("{demand}.sumocfg"));
        let out = format!("runs/{demand}");
        for policy in ["optimal", "silent"] {
            ok(
                d.path(),
                &[
                    "sumo",
                    "-c",
                    cfg.to_str().unwrap(),
                    "--policy",
                    policy,
                    "--out",
                    &out,
                ],
            );
        }
    }
    let runs = d.path().join("runs");
    let o = common::goalcom(d.path(), &["plot", runs.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let skipped: Vec<&str> = stderr.lines().filter(|l| l.contains("skipped")).collect();
    assert_eq!(skipped.len(), 1, "{stderr}");
    for needle in ["fig_summary_sumo.png", "at least 2 seeds", "only seed 1"] {
        assert!(skipped[0].contains(needle), "{needle}: {stderr}");
    }
    let figures = runs.join("figures");
    let mut drawn: Vec<String> = std::fs::read_dir(&figures)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    drawn.sort();
    assert_eq!(
        drawn,
        [
            "fig_distance_sumo.png",
            "fig_position_sumo.png",
            "fig_transmissions_sumo.png"
        ]
    );
    for f in &drawn {
        assert_png(&figures.join(f));
    }
    let text = png_text(&std::fs::read(figures.join("fig_position_sumo.png")).unwrap());

    // The EV's lane: the first edge of its route, its depart lane; the road is straight along
    // y = lane_y from x = start (its front departs there, departPos 0).
    let demand = std::fs::read_to_string(road.join("demand_normal.rou.xml")).unwrap();
    let doc = roxmltree::Document::parse(&demand).unwrap();
    let ev = doc
        .descendants()
        .find(|n| n.has_tag_name("vehicle") && n.attribute("id") == Some("ev"))
        .unwrap();
    assert_eq!(ev.attribute("departPos"), Some("0"));
    let edges = ev.children().find(|n| n.has_tag_name("route")).unwrap();
    let first = edges.attribute("edges").unwrap().split(' ').next().unwrap();
    let lane = format!("{first}_{}", ev.attribute("departLane").unwrap());
    let net = std::fs::read_to_string(road.join("road.net.xml")).unwrap();
    let net = roxmltree::Document::parse(&net).unwrap();
    let shape = net
        .descendants()
        .find(|n| n.has_tag_name("lane") && n.attribute("id") == Some(lane.as_str()))
        .and_then(|n| n.attribute("shape"))
        .unwrap();
    let start: Vec<f64> = shape
        .split(' ')
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let expected: Vec<(f64, f64)> = discs_on_line(&road.join("cameras.add.xml"), start[1])
        .into_iter()
        .map(|(a, b)| (a - start[0], b - start[0]))
        .collect();
    assert_eq!(expected.len(), 1, "the two discs overlap: {expected:?}");

    let lines: Vec<&str> = text["city range"].lines().collect();
    assert_eq!(lines.len(), 2, "one line per panel: {lines:?}");
    for line in &lines {
        let drawn = spans_of(line);
        assert_eq!(drawn.len(), expected.len(), "{line}");
        for ((a, b), (x, y)) in drawn.iter().zip(&expected) {
            // The cameras cover a point 1e-4 m inside their range (src/sumo/safety.rs TIE).
            assert!(
                (a - x).abs() < 2e-3 && (b - y).abs() < 2e-3,
                "{line}: not {expected:?}"
            );
        }
        assert!(line.contains("cameras"), "{line}");
    }

    // SUMO's runs agree: a step is in range exactly where its position is in the band; and
    // each arrival label is the trace's last step's end on its own clock.
    let band = spans_of(lines[0]);
    let arrivals = &text["arrives at"];
    for demand in ["normal", "dense"] {
        let dir = runs.join(demand);
        for row in common::rows(&dir.join("summary.csv")) {
            let trace = common::rows(&common::sumo_trace(&dir, &row));
            for step in &trace {
                let p: f64 = step["position"].parse().unwrap();
                let inside = band.iter().any(|&(a, b)| a <= p && p <= b);
                assert_eq!(
                    inside,
                    step["in_city_range"] == "true",
                    "{} at {p} m",
                    row["trace"]
                );
            }
            let time = |r: &HashMap<String, String>| r["time"].parse::<f64>().unwrap();
            let end = time(trace.last().unwrap()) + 1.0; // the scenario's step-length
            let travel: f64 = row["travel_time"].parse().unwrap();
            assert_eq!(time(&trace[0]) + travel, end, "{}", row["trace"]);
            let panel = arrivals
                .lines()
                .find(|l| l.contains(&format!("{demand}.sumocfg")))
                .unwrap();
            assert!(
                panel.contains(&format!("{} {end}", row["policy"])),
                "{panel}: {} arrives at {end}",
                row["policy"]
            );
        }
    }
}
