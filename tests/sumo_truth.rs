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

/// A person in one FCD time step.
struct Person {
    id: String,
    x: f64,
    y: f64,
    vx: f64,
    vy: f64,
    speed: f64,
    edge: String,
}

/// One FCD time step: the EV's (x, y, angle) and lane, and the persons.
#[derive(Default)]
struct Step {
    ev: Option<(f64, f64, f64)>,
    ev_lane: String,
    persons: Vec<Person>,
}

fn parse_fcd(path: &Path) -> HashMap<String, Step> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut steps: HashMap<String, Step> = HashMap::new();
    let mut time = String::new();
    for l in text.lines().map(str::trim) {
        if l.starts_with("<timestep") {
            time = format!("{:.2}", num(l, "time"));
        } else if l.starts_with("<vehicle") && attr(l, "id").as_deref() == Some("ev") {
            let step = steps.entry(time.clone()).or_default();
            step.ev = Some((num(l, "x"), num(l, "y"), num(l, "angle")));
            step.ev_lane = attr(l, "lane").unwrap_or_default();
        } else if l.starts_with("<person") {
            let (v, a) = (num(l, "speed"), num(l, "angle").to_radians());
            steps.entry(time.clone()).or_default().persons.push(Person {
                id: attr(l, "id").unwrap(),
                x: num(l, "x"),
                y: num(l, "y"),
                vx: v * a.sin(),
                vy: v * a.cos(),
                speed: v,
                edge: attr(l, "edge").unwrap(),
            });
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

/// The cameras of a scenario's cameras.add.xml.
fn cameras(dir: &Path) -> Vec<Cam> {
    let text = std::fs::read_to_string(dir.join("cameras.add.xml")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("poi"))
        .map(|poi| {
            let param = |key: &str| {
                poi.children()
                    .find(|c| c.has_tag_name("param") && c.attribute("key") == Some(key))
                    .and_then(|c| c.attribute("value")?.parse::<f64>().ok())
            };
            let at = |k: &str| poi.attribute(k).unwrap().parse::<f64>().unwrap();
            Cam {
                x: at("x"),
                y: at("y"),
                range: param("range").unwrap(),
                heading: param("heading").unwrap_or(0.0),
                fov: param("fov").unwrap_or(360.0),
            }
        })
        .collect()
}

/// A camera POI: its disc and, with `heading` and `fov` (degrees clockwise from north), the
/// sector of it that it sees.
struct Cam {
    x: f64,
    y: f64,
    range: f64,
    heading: f64,
    fov: f64,
}

impl Cam {
    /// Whether it sees the point, None on the sector's or the disc's edge (within 1e-6).
    fn covers(&self, (x, y): (f64, f64)) -> Option<bool> {
        let (dx, dy) = (x - self.x, y - self.y);
        let dist = dx.hypot(dy) - self.range;
        let off = if self.fov >= 360.0 {
            -1.0
        } else {
            ((dx.atan2(dy).to_degrees() - self.heading + 540.0).rem_euclid(360.0) - 180.0).abs()
                - self.fov / 2.0
        };
        (dist.abs() > 1e-6 && off.abs() > 1e-6).then_some(dist < 0.0 && off < 0.0)
    }
}

/// From the network file of a config (SUMO's `function` attributes, not id patterns): the
/// walking areas, and each crossing's crossed edges.
fn topology(cfg: &Path) -> (HashSet<String>, HashMap<String, Vec<String>>) {
    let dir = cfg.parent().unwrap();
    let text = std::fs::read_to_string(cfg).unwrap();
    let i = text.find("<net-file").unwrap();
    let net = std::fs::read_to_string(dir.join(attr(&text[i..], "value").unwrap())).unwrap();
    let (mut walking, mut crossings) = (HashSet::new(), HashMap::new());
    for l in net
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("<edge "))
    {
        let id = attr(l, "id").unwrap();
        match attr(l, "function").as_deref() {
            Some("walkingarea") => {
                walking.insert(id);
            }
            Some("crossing") => {
                let crossed = attr(l, "crossingEdges").unwrap_or_default();
                crossings.insert(id, crossed.split(' ').map(String::from).collect());
            }
            _ => {}
        }
    }
    (walking, crossings)
}

/// The EV's route edges in the config's route files.
fn ev_route(cfg: &Path) -> HashSet<String> {
    let dir = cfg.parent().unwrap();
    let text = std::fs::read_to_string(cfg).unwrap();
    let i = text.find("<route-files").unwrap();
    let routes = std::fs::read_to_string(dir.join(attr(&text[i..], "value").unwrap())).unwrap();
    let ev = routes.find("<vehicle id=\"ev\"").unwrap();
    let r = routes[ev..].find("<route ").unwrap() + ev;
    attr(&routes[r..], "edges")
        .unwrap()
        .split(' ')
        .map(String::from)
        .collect()
}

/// Persons who wait at the kerb (standing on a walking area) and one step later are on a
/// crossing of the EV's route, within 15 m of the EV and not behind its rear bumper: each must already count in that step's
/// true distance (a hazard before it steps out). Returns how many were seen.
fn kerb_persons_are_hazards(
    cfg: &Path,
    what: &str,
    trace: &[HashMap<String, String>],
    fcd: &HashMap<String, Step>,
) -> usize {
    let (walking, crossings) = topology(cfg);
    let route = ev_route(cfg);
    let ours = |edge: &str| {
        crossings
            .get(edge)
            .is_some_and(|c| c.iter().any(|e| route.contains(e)))
    };
    let mut seen = 0;
    for r in trace {
        let t: f64 = r["time"].parse().unwrap();
        let (now, next) = (
            &fcd[&format!("{t:.2}")],
            fcd.get(&format!("{:.2}", t + 1.0)),
        );
        let (Some(ev), Some(next)) = (now.ev, next) else {
            continue;
        };
        let moved: f64 = r["speed"].parse().unwrap();
        for p in now
            .persons
            .iter()
            .filter(|p| p.speed < 0.1 && walking.contains(&p.edge))
        {
            let steps_out = next.persons.iter().any(|q| q.id == p.id && ours(&q.edge));
            // In front of the EV's rear bumper (a forward move can reach it), within 15 m.
            let a = ev.2.to_radians();
            let along = (p.x - ev.0) * a.sin() + (p.y - ev.1) * a.cos();
            let near = (p.x - ev.0).hypot(p.y - ev.1) <= 15.0;
            if !steps_out || !near || along < -EV_LENGTH {
                continue;
            }
            seen += 1;
            let gap = swept_gap(ev, moved, (p.x, p.y));
            let counted: Option<f64> = r["min_true_distance"].parse().ok();
            assert!(
                counted.is_some_and(|m| m <= gap + 0.15),
                "{what} at {t}: {} waits at the kerb {gap:.2} m from the EV and steps onto its crossing, \
                 but the step's true distance is {counted:?}",
                p.id
            );
        }
    }
    seen
}

/// Checks one run's outputs against SUMO's; returns the run's summary row and the number of
/// kerb persons who stepped out near the EV.
fn check_run(
    cfg: &Path,
    out: &Path,
    policy_label: &str,
    straight_roads: bool,
) -> (HashMap<String, String>, usize) {
    let summary = rows(&out.join("summary.csv")).remove(0);
    let seed = &summary["seed"];
    let what = format!("{} {policy_label} seed {seed}", cfg.display());
    let trace = rows(&common::sumo_trace(out, &summary));
    let fcd = parse_fcd(&out.join("fcd.xml"));
    assert_eq!(summary["arrived"], "true", "{what}: the EV did not arrive");
    assert_eq!(
        summary["signal_violations"], "0",
        "{what}: signal violations"
    );
    // Every EV–person collision SUMO reports is a true violation of the step that caused it,
    // and no EV–vehicle collision (the check every SUMO run of the suite gets: common::truth).
    common::truth::check_run(out, &summary);
    let cams = cameras(cfg.parent().unwrap());
    // The path is the EV's real path: each step's position moves by the step's move (a lane
    // change's step moves along its diagonal piece: tests/sumo_lane_changes.rs checks those
    // against SUMO's fcd).
    let changes: Vec<usize> = (1..trace.len())
        .filter(|&i| trace[i - 1]["lane"] != trace[i]["lane"])
        .collect();
    let near_change = |i: usize| changes.iter().any(|&c| c.abs_diff(i + 1) <= 1);
    // (Not where SUMO's lane lengths differ from their shapes' and edges bend, as on
    // `sumo/ingolstadt`: there tests/sumo_lane_changes.rs checks `position` against the fcd.)
    let steps = trace
        .windows(2)
        .enumerate()
        .filter(|(i, _)| !near_change(*i));
    for (_, w) in steps.filter(|_| straight_roads) {
        let (a, b): (f64, f64) = (
            w[0]["position"].parse().unwrap(),
            w[1]["position"].parse().unwrap(),
        );
        let moved: f64 = w[0]["speed"].parse().unwrap();
        assert!(
            (b - a - moved).abs() < 0.05,
            "{what} at {}: moved {moved}, position {a} → {b}",
            w[0]["time"]
        );
    }
    for r in &trace {
        let t = format!("{:.2}", r["time"].parse::<f64>().unwrap());
        let step = &fcd[&t];
        let ev = step
            .ev
            .unwrap_or_else(|| panic!("{what}: no EV in FCD at {t}"));
        // in_city_range is a test of the EV's front against every camera's disc and sector.
        let seen: Vec<Option<bool>> = cams.iter().map(|c| c.covers((ev.0, ev.1))).collect();
        if seen.iter().all(Option::is_some) {
            let covered = seen.contains(&Some(true));
            assert_eq!(r["in_city_range"], covered.to_string(), "{what} at {t}");
        }
        // The step's true distance is the swept-body gap to one person's predicted disc,
        // recomputed in world coordinates from SUMO's FCD.
        // (Within D_min, which decides a violation, and on a straight stretch of an edge:
        // beyond, and on a junction's curve, the straight swept body of the test departs from
        // the path's: on `sumo/ingolstadt`, whose edges bend, by up to 0.39 m at 5.6 m.)
        // (And with the body on the path: it begins at the route's first lane, so for the
        // first 5 m after a departure near that lane's start the judged body is shorter than
        // SUMO's, whose rear stands off the lane; a known limit, docs/sumo.md.)
        let on_path = r["position"].parse::<f64>().unwrap() >= 5.0;
        let straight = straight_roads
            && on_path
            && !step.ev_lane.starts_with(':')
            && r["lane"] == fcd_lane_index(&step.ev_lane)
            && next_angle(&fcd, &t).is_none_or(|a| (a - ev.2).abs() < 0.5);
        if let Some(m) = r["min_true_distance"]
            .parse::<f64>()
            .ok()
            .filter(|&m| m <= 3.0 && straight)
        {
            let moved: f64 = r["speed"].parse().unwrap();
            let best = step
                .persons
                .iter()
                .map(|p| (swept_gap(ev, moved, (p.x + p.vx, p.y + p.vy)) - m).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 0.15, "{what} at {t}: {m} matches no person ({best})");
        }
    }
    let kerb = if straight_roads {
        kerb_persons_are_hazards(cfg, &what, &trace, &fcd)
    } else {
        0
    };
    (summary, kerb)
}

/// The index of a lane id (`edge_2` → `2`).
fn fcd_lane_index(lane: &str) -> &str {
    lane.rsplit_once('_').map_or("", |(_, i)| i)
}

/// The EV's FCD angle one second after `t` (the step's end at 1 s steps).
fn next_angle(fcd: &HashMap<String, Step>, t: &str) -> Option<f64> {
    let next = format!("{:.2}", t.parse::<f64>().ok()? + 1.0);
    fcd.get(&next)?.ev.map(|e| e.2)
}

/// Runs `goalcom sumo -c cfg args --seed seed --out out` with SUMO's FCD output into
/// `out/fcd.xml` (and its collision output beside the trace: common::truth).
fn sumo_run(cwd: &Path, cfg: &Path, args: &[String], seed: u64, out: &Path) {
    std::fs::create_dir_all(out).unwrap();
    let fcd = out.join("fcd.xml");
    let seed = seed.to_string();
    let mut argv: Vec<&str> = vec!["sumo", "-c", cfg.to_str().unwrap()];
    argv.extend(args.iter().map(String::as_str));
    argv.extend(["--seed", &seed, "--out", out.to_str().unwrap(), "--"]);
    argv.extend(["--fcd-output", fcd.to_str().unwrap()]);
    ok(cwd, &argv);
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

/// `straight_roads`: the scenarios' roads are straight between junctions, so the test's own
/// straight swept body may recompute each step's true distance and the kerb persons'.
fn run_all(
    scenarios: &[&str],
    seeds: std::ops::RangeInclusive<u64>,
    straight_roads: bool,
) -> Vec<(HashMap<String, String>, usize)> {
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
                sumo_run(d.path(), cfg, args, *seed, &out);
                let row = check_run(cfg, &out, label, straight_roads);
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
        true,
    );
    assert_eq!(rows.len(), 2 * 6 * 20);
}

/// The real cut of Ingolstadt (`sumo/ingolstadt`: multi-lane arms, lane changes, a left turn
/// across the oncoming stream at a signal, jaywalkers), which we did not draw: the same checks
/// but the test's own straight-body distances (its edges bend; SUMO's fcd against the path is
/// checked in tests/sumo_lane_changes.rs).
#[test]
fn sumo_agrees_with_us_on_the_ingolstadt_cut() {
    let rows = run_all(&["sumo/ingolstadt/dense.sumocfg"], 1..=10, false);
    assert_eq!(rows.len(), 6 * 10);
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
        let c = cfg.to_str().unwrap();
        let args = ["sumo", "-c", c, "--seed", "2", "--out", name];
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

/// The EV departing on the city's left lane (`departLane="2"`): the path follows that lane
/// (SUMO's connections from it), so positions move with the EV and the true distances match
/// SUMO's FCD positions, as on every run.
#[test]
fn another_depart_lane_gives_its_own_path() {
    another_depart_lane(&[1]);
}

/// Seed 2 of the same, once a deadlock: from t = 280 s the EV, inside the junction, waited
/// 1 m before a conflict area (the lanes' widths) that SUMO's left-turner `chaussee_left.7`
/// stood in at its internal stop, its body 0.6 m off the EV's band, while that car waited for
/// the EV, which has the right of way, until SUMO ended (t = 1,140 s). Such a car is now
/// passed (`Session._waits_beside`).
#[test]
fn another_depart_lane_gives_its_own_path_seed_2() {
    another_depart_lane(&[2]);
}

fn another_depart_lane(seeds: &[u64]) {
    let d = tempfile::tempdir().unwrap();
    let city = project().join("sumo/city");
    for f in ["city.net.xml", "cameras.add.xml", "normal.sumocfg"] {
        std::fs::copy(city.join(f), d.path().join(f)).unwrap();
    }
    let demand = std::fs::read_to_string(city.join("demand_normal.rou.xml")).unwrap();
    assert!(demand.contains("departLane=\"1\""));
    let left = demand.replace("departLane=\"1\"", "departLane=\"2\"");
    std::fs::write(d.path().join("demand_normal.rou.xml"), left).unwrap();
    let cfg = d.path().join("normal.sumocfg");
    for &seed in seeds {
        let out = d.path().join(format!("o{seed}"));
        sumo_run(d.path(), &cfg, &[], seed, &out);
        let fcd = out.join("fcd.xml");
        let lanes = std::fs::read_to_string(&fcd).unwrap();
        assert!(
            lanes.contains("lane=\"143308546#9_2\""),
            "the EV left lane 2"
        );
        check_run(&cfg, &out, "optimal", true);
    }
}
