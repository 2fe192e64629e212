//! The extended vehicle (issue 24, "no D_min breach inside coverage"), in real SUMO: on the
//! dense straight road, seed 1, `optimal`, the Table 1 EV drives fast from 87 m onto the zebra
//! at 90 m at t = 109 s (nobody within D_min then), and must then clear it at 1 m/s while
//! `zebra090_ns.12`, who was walking up to the crossing, waits at the kerb 1.5–1.1 m from its
//! body (t = 110–112 s): true violations in camera range that the judge classes avoidable (the
//! person's course threatened the passage when the EV entered). With `--vehicle-model
//! extended` the EV sees that course and does not enter then; the run has no true violation
//! in camera range that is not classed unavoidable. Without `--vehicle-model` the outputs
//! have no classification columns (the default's bytes are unchanged).

mod common;

use common::{ok, project, rows};
use std::collections::HashMap;
use std::path::Path;

type Row = HashMap<String, String>;

/// `goalcom sumo` on the dense straight road, `optimal`, seed 1, with `extra` flags: its
/// summary row and trace.
fn run(dir: &Path, name: &str, extra: &[&str]) -> (Row, Vec<Row>) {
    let cfg = project().join("sumo/default/dense.sumocfg");
    let out = dir.join(name);
    let mut args = vec![
        "sumo",
        "-c",
        cfg.to_str().unwrap(),
        "--policy",
        "optimal",
        "--seed",
        "1",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    ok(dir, &args);
    let row = rows(&out.join("summary.csv")).remove(0);
    let trace = rows(&out.join(&row["trace"]));
    (row, trace)
}

fn at(trace: &[Row], t: f64) -> &Row {
    trace
        .iter()
        .find(|r| r["time"].parse::<f64>().unwrap() == t)
        .unwrap_or_else(|| panic!("no step at t = {t}"))
}

/// The in-range true violations the judge did not class unavoidable.
fn avoidable_in_range(trace: &[Row]) -> Vec<&Row> {
    trace
        .iter()
        .filter(|r| r["true_violation"] == "true" && r["in_city_range"] == "true")
        .filter(|r| r["unavoidable"].is_empty())
        .collect()
}

#[test]
fn the_extended_vehicle_does_not_enter_the_zebra_the_person_is_walking_up_to() {
    let d = tempfile::tempdir().unwrap();
    let (plain, _) = run(d.path(), "plain", &[]);
    for column in ["true_unavoidable", "true_unavoidable_in_range"] {
        assert!(
            !plain.contains_key(column),
            "{column} without --vehicle-model"
        );
    }

    let (row, trace) = run(d.path(), "table1", &["--vehicle-model", "table1"]);
    // The scene: fast onto the zebra at t = 109 s, then clearing it beside the person.
    let entry = at(&trace, 109.0);
    assert_eq!(
        (entry["position"].as_str(), entry["action"].as_str()),
        ("87.0", "fast")
    );
    for t in [110.0, 111.0, 112.0] {
        let r = at(&trace, t);
        assert_eq!(r["action"], "idle", "{r:?}");
        assert_eq!(r["speed"], "1.0", "{r:?}");
        assert_eq!(r["true_violation"], "true", "{r:?}");
        assert_eq!(r["unavoidable"], "", "foreseeable at the entry: {r:?}");
    }
    let table1 = avoidable_in_range(&trace);
    assert!(table1.len() >= 3, "{table1:?}");
    let in_range: u32 = row["true_violations_in_range"].parse().unwrap();
    let unavoidable: u32 = row["true_unavoidable_in_range"].parse().unwrap();
    assert_eq!((in_range - unavoidable) as usize, table1.len());

    let (row, trace) = run(d.path(), "extended", &["--vehicle-model", "extended"]);
    // It does not drive onto the zebra (which begins at 88 m) at t = 109 s, and waits there.
    assert_ne!(at(&trace, 109.0)["action"], "fast");
    for t in [110.0, 111.0, 112.0] {
        let r = at(&trace, t);
        assert!(r["position"].parse::<f64>().unwrap() <= 88.0, "{r:?}");
        assert_eq!(r["true_violation"], "false", "{r:?}");
    }
    assert!(
        avoidable_in_range(&trace).is_empty(),
        "{:?}",
        avoidable_in_range(&trace)
    );
    let in_range: u32 = row["true_violations_in_range"].parse().unwrap();
    let unavoidable: u32 = row["true_unavoidable_in_range"].parse().unwrap();
    assert_eq!(in_range, unavoidable, "{row:?}");
}
