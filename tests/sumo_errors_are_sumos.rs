//! A route file SUMO refuses (well-formed XML, an edge the network does not have) used to end
//! `goalcom sumo` with Python's `TraCIException` on libsumo and a bare `FatalTraCIError:
//! Connection closed by SUMO.` on traci. Both backends now end with one error line labelled as
//! SUMO's own, carrying SUMO's reason, and a non-zero exit without a panic.

mod common;

use common::{goalcom, project};

#[test]
fn a_route_sumo_refuses_is_reported_as_sumos_error_on_both_backends() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let edge = "no_such_edge_here";
    std::fs::write(
        dir.join("bad.rou.xml"),
        format!(
            "<routes>\n<person id=\"p\" depart=\"0\"><walk edges=\"{edge}\"/></person>\n</routes>\n"
        ),
    )
    .unwrap();
    let cfg = project().join("sumo/default/normal.sumocfg");
    for backend in ["libsumo", "traci"] {
        let args = [
            "sumo",
            "-c",
            cfg.to_str().unwrap(),
            "--policy",
            "optimal",
            "--demand",
            "bad.rou.xml",
            "--backend",
            backend,
            "--out",
            backend,
        ];
        let o = goalcom(dir, &args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{backend}: succeeded");
        assert!(!err.contains("panicked"), "{backend}: {err}");
        // traci's sumo prints its own lines first (its stderr is the user's); ours is last.
        let last = err.trim_end().lines().last().unwrap_or_default();
        assert!(
            last.starts_with("goalcom: error: sumo: SUMO error: "),
            "{backend}: {err}"
        );
        assert!(last.contains(edge), "{backend}: {last} lacks SUMO's reason");
        assert!(!last.contains("TraCI"), "{backend}: {last}");
        assert!(!dir.join(backend).join("summary.csv").exists());
    }
}
