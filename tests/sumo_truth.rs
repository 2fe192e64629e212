//! SUMO is the ground truth: on the straight road (`sumo/default`) and on the real OSM network
//! (`sumo/city`), seeds 1–20, every policy (optimal, full, silent, cpm, periodic and a
//! grid-trained policy), each run's outputs are checked against SUMO's own collision and FCD
//! outputs of the same run. Real libsumo, one child process per run (libsumo holds one
//! simulation per process), two at a time.

mod common;

use common::{ok, project, rows};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// SUMO's default person width (m): every person type of the shipped scenarios uses it.
const PERSON_WIDTH: f64 = 0.478;
/// The EV type's body (sumo/*/demand_*.rou.xml: length 4.5, width 1.8).
const EV_LENGTH: f64 = 4.5;
const EV_HALF_WIDTH: f64 = 0.9;

fn attr(line: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let i = line.find(&key)? + key.len();
    Some(line[i..i + line[i..].find('"')?].to_string())
}

fn num(line: &str, name: &str) -> f64 {
    attr(line, name).unwrap().parse().unwrap()
}

/// One FCD time step: the EV's (x, y, angle) and the persons' (id, x, y, vx, vy).
#[derive(Default)]
struct Step {
    ev: Option<(f64, f64, f64)>,
    persons: Vec<(String, f64, f64, f64, f64)>,
}

fn parse_fcd(path: &Path) -> HashMap<String, Step> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut steps: HashMap<String, Step> = HashMap::new();
    let mut time = String::new();
    for l in text.lines().map(str::trim) {
        if l.starts_with("<timestep") {
            time = format!("{:.2}", num(l, "time"));
        } else if l.starts_with("<vehicle") && attr(l, "id").as_deref() == Some("ev") {
            steps.entry(time.clone()).or_default().ev =
                Some((num(l, "x"), num(l, "y"), num(l, "angle")));
        } else if l.starts_with("<person") {
            let (v, a) = (num(l, "speed"), num(l, "angle").to_radians());
            steps.entry(time.clone()).or_default().persons.push((
                attr(l, "id").unwrap(),
                num(l, "x"),
                num(l, "y"),
                v * a.sin(),
                v * a.cos(),
            ));
        }
    }
    steps
}

/// The gap between the body swept by a move of `moved` m along the EV's heading and the
/// disc of a person at (px, py), in world coordinates.
fn swept_gap((x, y, angle): (f64, f64, f64), moved: f64, (px, py): (f64, f64)) -> f64 {
    let a = angle.to_radians();
    let (ux, uy) = (a.sin(), a.cos()); // SUMO: clockwise from north
    let (rx, ry) = (px - x, py - y);
    let along = rx * ux + ry * uy;
    let side = ux * ry - uy * rx;
    let gs = if along > moved {
        along - moved
    } else if along < -EV_LENGTH {
        along + EV_LENGTH
    } else {
        0.0
    };
    let gd = (side.abs() - EV_HALF_WIDTH).max(0.0);
    (gs.hypot(gd) - PERSON_WIDTH / 2.0).max(0.0)
}

/// The cameras of a scenario's cameras.add.xml: (x, y, range).
fn cameras(dir: &Path) -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(dir.join("cameras.add.xml")).unwrap();
    let mut out = Vec::new();
    let mut pos = None;
    for l in text.lines().map(str::trim) {
        if l.starts_with("<poi") {
            pos = Some((num(l, "x"), num(l, "y")));
        } else if l.starts_with("<param key=\"range\"") {
            let (x, y) = pos.take().unwrap();
            out.push((x, y, num(l, "value")));
        }
    }
    out
}

/// SUMO's collision output: (time, collider, victim, victim is a person).
fn collisions(path: &Path, persons: &HashSet<String>) -> Vec<(f64, String, String, bool)> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .map(str::trim)
        .filter(|l| l.starts_with("<collision "))
        .map(|l| {
            let (c, v) = (attr(l, "collider").unwrap(), attr(l, "victim").unwrap());
            let person = persons.contains(&c) || persons.contains(&v);
            (num(l, "time"), c, v, person)
        })
        .collect()
}

/// Checks one run's outputs against SUMO's; returns the run's summary row.
fn check_run(cfg: &Path, out: &Path, policy_label: &str) -> HashMap<String, String> {
    let summary = rows(&out.join("summary.csv")).remove(0);
    let seed = &summary["seed"];
    let what = format!("{} {policy_label} seed {seed}", cfg.display());
    let trace = rows(&out.join(format!("trace_{}_{seed}.csv", summary["policy"])));
    let fcd = parse_fcd(&out.join("fcd.xml"));
    let persons: HashSet<String> = fcd
        .values()
        .flat_map(|s| s.persons.iter().map(|p| p.0.clone()))
        .collect();
    let hits = collisions(&out.join("collisions.xml"), &persons);
    assert_eq!(summary["arrived"], "true", "{what}: the EV did not arrive");
    assert_eq!(
        summary["signal_violations"], "0",
        "{what}: signal violations"
    );
    assert!(
        hits.iter().all(|h| h.3 || (h.1 != "ev" && h.2 != "ev")),
        "{what}: an EV–vehicle collision: {hits:?}"
    );
    assert_eq!(summary["sumo_vehicle_collisions"], "0", "{what}");
    let by_time: HashMap<String, &HashMap<String, String>> = trace
        .iter()
        .map(|r| (format!("{:.2}", r["time"].parse::<f64>().unwrap()), r))
        .collect();
    // Every EV–person collision SUMO reports is a true violation of the step that caused it
    // (SUMO stamps a collision with the time the step starts from: the row labelled one step
    // earlier, see src/sumo/cosim.rs).
    let mut pairs = HashSet::new();
    for (t, c, v, person) in &hits {
        if !person || (c != "ev" && v != "ev") {
            continue;
        }
        pairs.insert((c.clone(), v.clone()));
        let row = by_time
            .get(&format!("{:.2}", t - 1.0))
            .unwrap_or_else(|| panic!("{what}: no trace row before the collision at {t}"));
        assert_eq!(
            row["true_violation"], "true",
            "{what}: SUMO's collision at {t} ({c} / {v}) is not a true violation"
        );
    }
    assert_eq!(
        summary["sumo_collisions"],
        pairs.len().to_string(),
        "{what}"
    );
    let cams = cameras(cfg.parent().unwrap());
    for r in &trace {
        let t = format!("{:.2}", r["time"].parse::<f64>().unwrap());
        let step = &fcd[&t];
        let ev = step
            .ev
            .unwrap_or_else(|| panic!("{what}: no EV in FCD at {t}"));
        // in_city_range is a disc test of the EV's front against every camera.
        let covered = cams
            .iter()
            .any(|&(x, y, r)| (ev.0 - x).hypot(ev.1 - y) <= r);
        assert_eq!(r["in_city_range"], covered.to_string(), "{what} at {t}");
        // The step's true distance is the swept-body gap to one person's predicted disc,
        // recomputed in world coordinates from SUMO's FCD.
        // (Within 6 m: beyond, the straight swept body of the test departs from the path's
        // curve.)
        if let Some(m) = r["min_true_distance"]
            .parse::<f64>()
            .ok()
            .filter(|&m| m <= 6.0)
        {
            let moved: f64 = r["speed"].parse().unwrap();
            let best = step
                .persons
                .iter()
                .map(|p| (swept_gap(ev, moved, (p.1 + p.3, p.2 + p.4)) - m).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 0.15, "{what} at {t}: {m} matches no person ({best})");
        }
    }
    summary
}

/// Every policy of the test: the baselines and the grid-trained pair.
fn policies(grid: &Path) -> Vec<(String, Vec<String>)> {
    let mut p: Vec<(String, Vec<String>)> = ["optimal", "full", "silent", "cpm", "periodic"]
        .iter()
        .map(|p| (p.to_string(), vec!["--policy".into(), p.to_string()]))
        .collect();
    p.push((
        "learned".into(),
        vec!["--policy".into(), grid.to_string_lossy().into_owned()],
    ));
    p
}

fn run_all(
    scenarios: &[&str],
    seeds: std::ops::RangeInclusive<u64>,
) -> Vec<HashMap<String, String>> {
    let d = tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    ok(d.path(), &["train", "grid", "--seed", "1", "--out", "g"]);
    let mut jobs: Vec<(PathBuf, String, Vec<String>, u64)> = Vec::new();
    for s in scenarios {
        for (label, args) in policies(&d.path().join("g/policy.json")) {
            for seed in seeds.clone() {
                jobs.push((project().join(s), label.clone(), args.clone(), seed));
            }
        }
    }
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some((cfg, label, args, seed)) = jobs.get(i) else {
                    break;
                };
                let out = d.path().join(format!("run{i}"));
                std::fs::create_dir_all(&out).unwrap();
                let (fcd, col) = (out.join("fcd.xml"), out.join("collisions.xml"));
                let seed = seed.to_string();
                let mut argv: Vec<&str> = vec!["sumo", "-c", cfg.to_str().unwrap()];
                argv.extend(args.iter().map(String::as_str));
                argv.extend(["--seed", &seed, "--out", out.to_str().unwrap(), "--"]);
                argv.extend(["--fcd-output", fcd.to_str().unwrap()]);
                argv.extend(["--collision-output", col.to_str().unwrap()]);
                ok(d.path(), &argv);
                let row = check_run(cfg, &out, label);
                results.lock().unwrap().push(row);
            });
        }
    });
    results.into_inner().unwrap()
}

#[test]
fn sumo_agrees_with_us_on_the_straight_road_and_the_city() {
    let rows = run_all(
        &["sumo/default/dense.sumocfg", "sumo/city/normal.sumocfg"],
        1..=20,
    );
    assert_eq!(rows.len(), 2 * 6 * 20);
}

/// An offset copy of the real network (netconvert `--offset.x 500 --offset.y -300`, cameras
/// moved with it) gives the same run; `tests/sumo_cosim.rs` checks the rotated straight road.
#[test]
fn an_offset_copy_of_the_city_gives_the_same_run() {
    let d = tempfile::tempdir().unwrap();
    let city = project().join("sumo/city");
    for f in ["normal.sumocfg", "demand_normal.rou.xml"] {
        std::fs::copy(city.join(f), d.path().join(f)).unwrap();
    }
    let netconvert = project().join(".venv/bin/netconvert");
    let status = std::process::Command::new(netconvert)
        .args(["-s", city.join("city.net.xml").to_str().unwrap()])
        .args([
            "--offset.x",
            "500",
            "--offset.y",
            "-300",
            "--offset.disable-normalization",
        ])
        .args([
            "--no-warnings",
            "-o",
            d.path().join("city.net.xml").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(status.status.success(), "{status:?}");
    let cams = std::fs::read_to_string(city.join("cameras.add.xml")).unwrap();
    let mut moved = cams.clone();
    for l in cams.lines().filter(|l| l.trim().starts_with("<poi")) {
        let (x, y) = (attr(l, "x").unwrap(), attr(l, "y").unwrap());
        let (fx, fy): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
        moved = moved.replace(
            &format!("x=\"{x}\" y=\"{y}\""),
            &format!("x=\"{}\" y=\"{}\"", fx + 500.0, fy - 300.0),
        );
    }
    assert_ne!(moved, cams);
    std::fs::write(d.path().join("cameras.add.xml"), moved).unwrap();
    let mut runs = Vec::new();
    for (name, dir) in [("a", city.as_path()), ("b", d.path())] {
        let cfg = dir.join("normal.sumocfg");
        let args = [
            "sumo",
            "-c",
            cfg.to_str().unwrap(),
            "--seed",
            "2",
            "--out",
            name,
        ];
        ok(d.path(), &args);
        runs.push(rows(&d.path().join(name).join("summary.csv")).remove(0));
    }
    for col in [
        "steps",
        "arrived",
        "tx_objects",
        "full_objects",
        "observed_violations",
        "true_violations",
        "waiting_seconds",
    ] {
        assert_eq!(runs[0][col], runs[1][col], "{col}");
    }
    let m: Vec<f64> = runs
        .iter()
        .map(|r| r["min_true_distance"].parse().unwrap())
        .collect();
    assert!((m[0] - m[1]).abs() < 0.01, "{m:?}");
}
