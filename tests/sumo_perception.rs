//! Cameras that see like cameras, against SUMO's own FCD output: a camera with `fov` and
//! `heading` covers only its sector (in_city_range and the city's detections, every step of a
//! real run), and with cars on the road some persons in a camera's range are hidden behind
//! them, each miss checked against the car's body as SUMO reports it. Real libsumo.

mod common;

use common::{ok, project, rows, run_file};
use std::collections::HashMap;
use std::path::Path;

/// SUMO's DEFAULT_VEHTYPE body (the city's car flows have no vType): length 5, width 1.8.
const CAR: (f64, f64) = (5.0, 1.8);

/// (x, y, angle) of every vehicle and person per FCD time label ("{:.2}").
type Fcd = HashMap<String, HashMap<String, (f64, f64, f64)>>;

/// A number attribute of an XML element.
fn number(n: roxmltree::Node, name: &str) -> f64 {
    n.attribute(name).unwrap().parse().unwrap()
}

fn parse_fcd(path: &Path) -> (Fcd, Fcd) {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let (mut vehicles, mut persons) = (Fcd::new(), Fcd::new());
    for step in doc.descendants().filter(|n| n.has_tag_name("timestep")) {
        let time = format!("{:.2}", number(step, "time"));
        for o in step.children().filter(|n| n.is_element()) {
            let into = match o.tag_name().name() {
                "vehicle" => &mut vehicles,
                "person" => &mut persons,
                _ => continue,
            };
            let at = (number(o, "x"), number(o, "y"), number(o, "angle"));
            let id = o.attribute("id").unwrap().to_string();
            into.entry(time.clone()).or_default().insert(id, at);
        }
    }
    (vehicles, persons)
}

/// A camera of a cameras.add.xml: id, x, y, range, heading, fov (360 without).
#[derive(Clone, Debug)]
struct Cam {
    id: String,
    x: f64,
    y: f64,
    range: f64,
    heading: f64,
    fov: f64,
}

fn cameras(path: &Path) -> Vec<Cam> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let pois = doc.descendants().filter(|n| n.has_tag_name("poi"));
    pois.map(|poi| {
        let param = |key: &str| {
            poi.children()
                .find(|c| c.has_tag_name("param") && c.attribute("key") == Some(key))
                .map(|c| number(c, "value"))
        };
        Cam {
            id: poi.attribute("id").unwrap().to_string(),
            x: number(poi, "x"),
            y: number(poi, "y"),
            range: param("range").unwrap(),
            heading: param("heading").unwrap_or(0.0),
            fov: param("fov").unwrap_or(360.0),
        }
    })
    .collect()
}

/// Does the camera cover (x, y), its sector widened by `slack` (m and degrees; negative:
/// narrowed)?
fn covers(c: &Cam, (x, y): (f64, f64), slack: f64) -> bool {
    let (dx, dy) = (x - c.x, y - c.y);
    if dx.hypot(dy) > c.range + slack {
        return false;
    }
    if c.fov >= 360.0 {
        return true;
    }
    let bearing = dx.atan2(dy).to_degrees();
    let off = (bearing - c.heading + 540.0).rem_euclid(360.0) - 180.0;
    off.abs() <= c.fov / 2.0 + slack
}

/// The straight road with two cameras looking into sectors (POI params fov and heading).
fn sector_road(dir: &Path) -> std::path::PathBuf {
    let src = project().join("sumo/default");
    for f in ["road.net.xml", "demand_dense.rou.xml", "dense.sumocfg"] {
        std::fs::copy(src.join(f), dir.join(f)).unwrap();
    }
    let poi = |id: &str, x: f64, heading: f64, fov: f64| {
        format!(
            "    <poi id=\"{id}\" type=\"camera\" x=\"{x}\" y=\"-5\">\n        \
             <param key=\"range\" value=\"31\"/>\n        \
             <param key=\"heading\" value=\"{heading}\"/>\n        \
             <param key=\"fov\" value=\"{fov}\"/>\n    </poi>\n"
        )
    };
    let text = format!(
        "<additional>\n{}{}</additional>\n",
        poi("cam090", 90.0, 50.0, 90.0),
        poi("cam150", 150.0, 310.0, 60.0)
    );
    std::fs::write(dir.join("cameras.add.xml"), text).unwrap();
    dir.join("dense.sumocfg")
}

fn run_with_fcd(dir: &Path, cfg: &Path, out: &str, extra: &[&str]) {
    std::fs::create_dir_all(dir.join(out)).unwrap();
    let fcd = dir.join(out).join("fcd.xml");
    let mut args = vec!["sumo", "-c", cfg.to_str().unwrap(), "--seed", "1"];
    args.extend(["--out", out, "--misses"]);
    args.extend(extra);
    args.extend(["--", "--fcd-output", fcd.to_str().unwrap()]);
    ok(dir, &args);
}

#[test]
fn a_camera_with_a_fov_covers_only_its_sector() {
    let d = tempfile::tempdir().unwrap();
    let cfg = sector_road(d.path());
    let cams = cameras(&d.path().join("cameras.add.xml"));
    run_with_fcd(d.path(), &cfg, "o", &[]);
    let (vehicles, persons) = parse_fcd(&d.path().join("o/fcd.xml"));
    let trace = rows(&run_file(&d.path().join("o"), "trace"));
    let (mut covered, mut disc_only, mut detected, mut outside) = (0, 0, 0, 0);
    for r in &trace {
        let t = format!("{:.2}", r["time"].parse::<f64>().unwrap());
        let &(x, y, _) = &vehicles[&t]["ev"];
        // in_city_range is the sector test of the EV's front (steps within 5 cm or 0.05° of
        // an edge left out: FCD rounds to 1 cm).
        let (inner, outer) = (
            cams.iter().any(|c| covers(c, (x, y), -0.05)),
            cams.iter().any(|c| covers(c, (x, y), 0.05)),
        );
        if inner == outer {
            assert_eq!(r["in_city_range"], inner.to_string(), "at {t}");
            covered += inner as u32;
        }
        let disc = cams
            .iter()
            .any(|c| (x - c.x).hypot(y - c.y) <= c.range && !covers(c, (x, y), 0.05));
        disc_only += disc as u32;
        // The city detects no more persons than stand in the sectors.
        let ps = persons.get(&t).map(|m| m.values().collect::<Vec<_>>());
        let in_sectors = ps
            .iter()
            .flatten()
            .filter(|p| cams.iter().any(|c| covers(c, (p.0, p.1), 0.05)))
            .count();
        let seen: usize = r["pedestrians_in_range"].parse().unwrap();
        assert!(
            seen <= in_sectors,
            "at {t}: {seen} detected, {in_sectors} in the sectors"
        );
        detected += seen;
        let in_discs = ps
            .iter()
            .flatten()
            .filter(|p| cams.iter().any(|c| (p.0 - c.x).hypot(p.1 - c.y) <= c.range))
            .count();
        outside += in_discs - in_sectors.min(in_discs);
    }
    // The test can fail: the EV was in a sector, and in a disc outside its sector; persons
    // were detected, and others stood in the discs outside the sectors.
    assert!(covered > 5 && disc_only > 5, "{covered} {disc_only}");
    assert!(detected > 0 && outside > 0, "{detected} {outside}");
}

/// Does the segment a–b pass through the body (front (x, y), heading angle), widened by
/// `slack`? Sampled every 2 cm: independent of the controller's clipping.
fn hidden_by(a: (f64, f64), b: (f64, f64), (x, y, angle): (f64, f64, f64), slack: f64) -> bool {
    let (ux, uy) = (angle.to_radians().sin(), angle.to_radians().cos());
    let n = ((b.0 - a.0).hypot(b.1 - a.1) / 0.02).ceil() as usize;
    (0..=n).any(|i| {
        let t = i as f64 / n as f64;
        let (px, py) = (a.0 + (b.0 - a.0) * t - x, a.1 + (b.1 - a.1) * t - y);
        let along = px * ux + py * uy;
        let side = ux * py - uy * px;
        along <= slack && along >= -CAR.0 - slack && side.abs() <= CAR.1 / 2.0 + slack
    })
}

#[test]
fn cars_hide_persons_from_the_cameras_on_the_city_network() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/city/dense.sumocfg");
    let cams = cameras(&project().join("sumo/city/cameras.add.xml"));
    run_with_fcd(d.path(), &cfg, "on", &["--objects"]);
    run_with_fcd(d.path(), &cfg, "off", &["--no-occlusion"]);
    let (vehicles, persons) = parse_fcd(&d.path().join("on/fcd.xml"));
    let misses = rows(&run_file(&d.path().join("on"), "misses"));
    assert!(misses.len() >= 5, "{} misses", misses.len());
    // The objects log shows each of them, with the sensor and the car that hid it.
    let log = rows(&run_file(&d.path().join("on"), "objects"));
    for m in &misses {
        let why = format!("{} occluded by {}", m["sensor"], m["by"]);
        let t: f64 = m["time"].parse().unwrap();
        assert!(
            log.iter().any(|r| r["id"] == m["person"]
                && (r["time"].parse::<f64>().unwrap() - t).abs() < 1e-9
                && r["missed"].split("; ").any(|w| w == why)),
            "{m:?} not in the objects log"
        );
    }
    for m in &misses {
        let t = format!("{:.2}", m["time"].parse::<f64>().unwrap());
        let what = format!("{m:?}");
        let p = persons[&t][&m["person"]];
        let car = vehicles[&t][&m["by"]];
        let from = match m["sensor"].strip_prefix("camera:") {
            Some(id) => {
                let c = cams.iter().find(|c| c.id == id).unwrap();
                assert!(
                    covers(c, (p.0, p.1), 0.05),
                    "{what}: not in the camera's range"
                );
                (c.x, c.y)
            }
            None => {
                let ev = vehicles[&t]["ev"];
                (ev.0, ev.1)
            }
        };
        assert_eq!(m["reason"], "occluded", "{what}");
        assert!(
            hidden_by(from, (p.0, p.1), car, 0.05),
            "{what}: the line of sight misses {}'s body",
            m["by"]
        );
    }
    // Nothing is missed without occlusion; the cameras saw fewer objects with it.
    assert!(
        !run_file(&d.path().join("off"), "misses").exists() || {
            rows(&run_file(&d.path().join("off"), "misses")).is_empty()
        }
    );
    let (on, off) = (
        rows(&d.path().join("on/summary.csv")).remove(0),
        rows(&d.path().join("off/summary.csv")).remove(0),
    );
    let full = |r: &HashMap<String, String>| r["full_objects"].parse::<u64>().unwrap();
    assert!(full(&on) < full(&off), "{} {}", full(&on), full(&off));
}

/// Where the EV is the only vehicle (the straight road), occlusion changes nothing.
#[test]
fn occlusion_changes_nothing_without_other_traffic() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let c = cfg.to_str().unwrap();
    ok(d.path(), &["sumo", "-c", c, "--seed", "3", "--out", "on"]);
    let off = [
        "sumo",
        "-c",
        c,
        "--seed",
        "3",
        "--out",
        "off",
        "--no-occlusion",
    ];
    ok(d.path(), &off);
    // The same run: the same trace and summary (their names differ: --no-occlusion is part of
    // a run's key, so its trace has its own name).
    let trace = |dir: &str| std::fs::read(run_file(&d.path().join(dir), "trace")).unwrap();
    assert_eq!(trace("on"), trace("off"), "trace");
    let summary = |dir: &str| {
        let mut row = rows(&d.path().join(dir).join("summary.csv")).remove(0);
        row.remove("trace");
        row
    };
    assert_eq!(summary("on"), summary("off"), "summary");
}

/// Imperfect detection: seeded (the same seed gives the same bytes), perfect by default (the
/// explicit perfect model is the default run), and every missed draw is in the misses log.
#[test]
fn imperfect_detection_is_seeded_and_logged() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let c = cfg.to_str().unwrap();
    let run = |out: &str, extra: &[&str]| {
        let args = ["sumo", "-c", c, "--seed", "2", "--misses", "--out", out];
        ok(d.path(), &[&args[..], extra].concat());
        let read = |f: &str| std::fs::read(d.path().join(out).join(f)).unwrap();
        let trace = std::fs::read(run_file(&d.path().join(out), "trace")).unwrap();
        (read("summary.csv"), trace)
    };
    let noisy = ["--detect", "0.9,0.4", "--noise", "0.3,0.2"];
    assert_eq!(run("a", &noisy), run("b", &noisy));
    assert_eq!(
        run("p", &[]),
        run("q", &["--detect", "1,1", "--noise", "0,0"])
    );
    assert_ne!(run("a", &noisy).1, run("p", &[]).1);
    let misses = rows(&run_file(&d.path().join("a"), "misses"));
    assert!(misses.iter().any(|m| m["reason"] == "not_detected"));
    assert!(misses
        .iter()
        .all(|m| m["reason"] == "not_detected" && m["by"].is_empty()));
}
