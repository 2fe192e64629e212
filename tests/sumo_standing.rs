//! A standing EV is judged by SUMO (issue 24). Once, on the dense straight road, seed 1,
//! `optimal`, the EV stood on the zebra at 150 m at t = 140–141 s while zebra150_sn.19 walked
//! up to its side and stopped there, its predicted disc touching the body (min_true_distance
//! 0) and SUMO reporting no collision; such a step counted as a true violation though
//! standing is never one. Now a standing step is a true violation exactly when SUMO's own
//! collision output has the EV hit by a person in it (`common::truth::check_standing`, which
//! every SUMO run of the suite also passes). Since the clearing move is judged by its front's
//! band (issue 23), that EV clears the zebra instead of standing there; the scene now used is
//! the dense city, `full`, seed 4, t = 106 s (in camera range, a person's disc at the body).

mod common;

use common::truth::{check_standing, collision_file, collisions};
use common::{ok, project, rows};

#[test]
fn a_person_stopping_at_a_standing_ev_is_no_true_violation_unless_sumo_says_it_hit() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/city/dense.sumocfg");
    let out = d.path().join("o");
    ok(
        d.path(),
        &[
            "sumo",
            "-c",
            cfg.to_str().unwrap(),
            "--policy",
            "full",
            "--seed",
            "4",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let row = rows(&out.join("summary.csv")).remove(0);
    let trace_path = out.join(&row["trace"]);
    let trace = rows(&trace_path);
    // The scene is there: standing steps in camera range with a person's predicted disc at
    // the body (gap 0).
    let touching: Vec<_> = trace
        .iter()
        .filter(|r| {
            r["speed"] == "0.0"
                && r["in_city_range"] == "true"
                && r["min_true_distance"]
                    .parse::<f64>()
                    .is_ok_and(|g| g == 0.0)
        })
        .collect();
    assert!(
        !touching.is_empty(),
        "no standing step with a person at 0 m"
    );
    let hits = collisions(&collision_file(&trace_path));
    check_standing(&trace_path.display().to_string(), &trace, &hits, 1.0);
    for r in touching {
        assert_eq!(r["true_violation"], "false", "{r:?}");
    }
}
