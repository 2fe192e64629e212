//! The objects log (`--objects`) against SUMO's own FCD output (real libsumo) and against the
//! run's trace, on SUMO and the grid; the flag never changes a run.

mod common;

use common::{fails_one_line, ok, project, rows};
use std::collections::HashMap;
use std::path::Path;

type Row = HashMap<String, String>;

fn num(r: &Row, k: &str) -> f64 {
    r[k].parse()
        .unwrap_or_else(|_| panic!("{k} = {:?} is not a number", r[k]))
}

/// (time in centiseconds, id) → (x, y) of every vehicle and person in an FCD file.
fn fcd(path: &Path) -> HashMap<(i64, String), (f64, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let mut out = HashMap::new();
    for ts in doc.descendants().filter(|n| n.has_tag_name("timestep")) {
        let t: f64 = ts.attribute("time").unwrap().parse().unwrap();
        for o in ts.children().filter(|n| n.is_element()) {
            let xy = |k| o.attribute(k).unwrap().parse::<f64>().unwrap();
            let key = (
                (t * 100.0).round() as i64,
                o.attribute("id").unwrap().into(),
            );
            out.insert(key, (xy("x"), xy("y")));
        }
    }
    out
}

/// Per step of the trace, the log's counts agree with it: persons (pedestrians and
/// bystanders) sent = `tx_objects`, delivered = `rx_objects` (free-space reports excluded),
/// pedestrians seen by a camera = `pedestrians_in_range`, persons seen by a camera =
/// `full_objects`; one `ev` row per step, at the trace's time.
fn agrees_with_trace(log: &[Row], trace: &[Row]) {
    assert!(!trace.is_empty());
    let mut sent_total = 0;
    for t in trace {
        let step = &t["step"];
        let here: Vec<&Row> = log.iter().filter(|r| &r["step"] == step).collect();
        let evs: Vec<&&Row> = here.iter().filter(|r| r["class"] == "ev").collect();
        assert_eq!(evs.len(), 1, "step {step}: one ev row");
        assert_eq!(num(evs[0], "time"), num(t, "time"), "step {step}");
        let persons = here
            .iter()
            .filter(|r| r["class"] == "pedestrian" || r["class"] == "bystander");
        let count = |f: &dyn Fn(&Row) -> bool| persons.clone().filter(|r| f(r)).count().to_string();
        let camera = |r: &Row| r["sensor"].contains("camera");
        assert_eq!(
            count(&|r| r["sent"] == "true"),
            t["tx_objects"],
            "step {step}"
        );
        assert_eq!(
            count(&|r| r["received"] == "true"),
            t["rx_objects"],
            "step {step}"
        );
        assert_eq!(count(&camera), t["full_objects"], "step {step}");
        assert_eq!(
            count(&|r| r["class"] == "pedestrian" && camera(r)),
            t["pedestrians_in_range"],
            "step {step}"
        );
        sent_total += t["tx_objects"].parse::<u32>().unwrap();
    }
    assert!(sent_total > 0, "a run that sends nothing checks little");
}

#[test]
fn sumo_objects_agree_with_fcd_and_the_trace() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let cfg = cfg.to_str().unwrap();
    let run = |out: &str, objects: bool| {
        let mut args = vec!["sumo", "-c", cfg, "--seed", "2", "--out", out];
        if objects {
            args.push("--objects");
        }
        args.extend(["--", "--fcd-output", "fcd.xml"]);
        ok(d.path(), &args);
    };
    run("plain", false);
    run("o", true);
    let (a, b) = (d.path().join("plain"), d.path().join("o"));
    let trace = &sumo_stem(&b);
    let stem = &trace["trace_".len()..trace.len() - ".csv".len()];
    assert_eq!(
        std::fs::read(a.join(trace)).unwrap(),
        std::fs::read(b.join(trace)).unwrap(),
        "--objects changed the run"
    );
    assert!(!a.join(format!("objects_{stem}.csv")).exists());
    let log = rows(&b.join(format!("objects_{stem}.csv")));
    agrees_with_trace(&log, &rows(&b.join(trace)));
    // Every position is SUMO's own at that time label (FCD rounds to 0.01 m).
    let truth = fcd(&d.path().join("fcd.xml"));
    let mut checked = 0;
    for r in log.iter().filter(|r| !r["x"].is_empty()) {
        let id = if r["class"] == "ev" { "ev" } else { &r["id"] };
        let key = ((num(r, "time") * 100.0).round() as i64, id.to_string());
        let (x, y) = truth[&key];
        assert!(
            (num(r, "x") - x).abs() <= 0.006 && (num(r, "y") - y).abs() <= 0.006,
            "{r:?} vs FCD ({x}, {y})"
        );
        checked += 1;
    }
    assert!(checked > log.len() / 2, "{checked} of {}", log.len());
    let scene: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(b.join(format!("objects_{stem}.json"))).unwrap(),
    )
    .unwrap();
    assert_eq!(scene["world"], "sumo");
    assert_eq!(scene["cameras"].as_array().unwrap().len(), 2);
    // The crossings of the EV's path are SUMO's crossing lanes: each spans the path.
    let crossings = scene["crossings"].as_array().unwrap();
    assert!(!crossings.is_empty());
    for c in crossings {
        let ys: Vec<f64> = c
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p[1].as_f64().unwrap())
            .collect();
        assert!(
            ys.iter().any(|&y| y > 0.0) && ys.iter().any(|&y| y < 0.0),
            "{c}"
        );
    }
}

#[test]
fn grid_objects_agree_with_the_trace_and_leave_the_run_alone() {
    let d = tempfile::tempdir().unwrap();
    let eval = ["eval", "grid", "--policy", "full", "--seeds", "3", "--out"];
    ok(d.path(), &[&eval[..], &["plain"]].concat());
    ok(d.path(), &[&eval[..], &["o", "--objects"]].concat());
    let (a, b) = (d.path().join("plain"), d.path().join("o"));
    for p in ["0.35", "0.45"] {
        let trace = format!("trace_full_{p}_3.csv");
        assert_eq!(
            std::fs::read(a.join(&trace)).unwrap(),
            std::fs::read(b.join(&trace)).unwrap()
        );
        assert_eq!(
            std::fs::read(a.join("summary.csv")).unwrap(),
            std::fs::read(b.join("summary.csv")).unwrap()
        );
        let log = rows(&b.join(format!("objects_full_{p}_3.csv")));
        agrees_with_trace(&log, &rows(&b.join(&trace)));
        assert!(b.join(format!("objects_full_{p}_3.json")).is_file());
    }
    let line = [
        "eval",
        "line",
        "--policy",
        "full",
        "--out",
        "l",
        "--objects",
    ];
    fails_one_line(d.path(), &line, &["--objects", "cell road"]);
    assert!(!d.path().join("l").exists());
}

/// The trace file of the one SUMO run in `out` (its summary's `trace` column).
fn sumo_stem(out: &Path) -> String {
    rows(&out.join("summary.csv"))[0]["trace"].clone()
}

/// The first `steps` steps of a run's objects log (and its scene and trace) as run `short`.
fn prefix(from: &Path, stem: &str, to: &Path, steps: u32) {
    let cut = |name: String, out: &str| {
        let text = std::fs::read_to_string(from.join(name)).unwrap();
        let kept: Vec<&str> = text
            .lines()
            .enumerate()
            .filter(|(i, l)| {
                *i == 0 || l.split(',').next().unwrap().parse::<u32>().unwrap() < steps
            })
            .map(|(_, l)| l)
            .collect();
        std::fs::write(to.join(out), kept.join("\n") + "\n").unwrap();
    };
    cut(format!("objects_{stem}.csv"), "objects_short.csv");
    cut(format!("trace_{stem}.csv"), "trace_short.csv");
    std::fs::copy(
        from.join(format!("objects_{stem}.json")),
        to.join("objects_short.json"),
    )
    .unwrap();
}

/// The number of images in a GIF (walks its blocks: GIF89a, extensions, image descriptors).
fn gif_images(g: &[u8]) -> usize {
    let skip_sub_blocks = |mut i: usize| {
        while g[i] != 0 {
            i += g[i] as usize + 1;
        }
        i + 1
    };
    let table = |flags: u8| {
        if flags & 0x80 != 0 {
            3 << ((flags & 7) + 1)
        } else {
            0
        }
    };
    let mut i = 13 + table(g[10]);
    let mut images = 0;
    loop {
        match g[i] {
            0x21 => i = skip_sub_blocks(i + 2),
            0x2c => {
                images += 1;
                i = skip_sub_blocks(i + 10 + table(g[i + 9]) + 1);
            }
            0x3b => return images,
            b => panic!("not a GIF block: {b:#x} at {i}"),
        }
    }
}

#[test]
fn plot_animate_draws_a_deterministic_gif_of_a_sumo_run() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let args = ["sumo", "-c", cfg.to_str().unwrap(), "--policy", "full"];
    ok(
        d.path(),
        &[&args[..], &["--objects", "--out", "o"]].concat(),
    );
    // 12 steps keep the test short; the whole run is the same drawing, longer.
    let trace = sumo_stem(&d.path().join("o"));
    let stem = &trace["trace_".len()..trace.len() - ".csv".len()];
    prefix(&d.path().join("o"), stem, d.path(), 12);
    // Beside the log by default, or where --out says: the same bytes from the same log.
    ok(d.path(), &["plot", "--animate", "objects_short.csv"]);
    ok(
        d.path(),
        &["plot", "--animate", "objects_short.csv", "--out", "b.gif"],
    );
    let a = std::fs::read(d.path().join("objects_short.gif")).unwrap();
    let b = std::fs::read(d.path().join("b.gif")).unwrap();
    assert_eq!(a, b, "same log, same bytes");
    assert!(a.starts_with(b"GIF89a"), "not a GIF");
    let width = u16::from_le_bytes([a[6], a[7]]);
    assert!((400..=2000).contains(&width), "{width} px wide");
    // An animation: more than one image (Pillow merges identical consecutive frames).
    let frames = gif_images(&a);
    assert!(frames > 1, "{frames} frames");
    fails_one_line(
        d.path(),
        &["plot", "--animate", "trace_short.csv"],
        &["trace_short.csv", "not an objects log"],
    );
    fails_one_line(
        d.path(),
        &["plot", "--animate", "nope.csv"],
        &["--animate", "nope.csv"],
    );
}
