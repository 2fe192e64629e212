//! What a new user types first, and what they must get: a network given to `-c` is named as
//! one, with the `-n` form that runs it (which runs as `sumo -n … -r … -a …` does); a near
//! miss of a baseline, a flag, a subcommand or a plan key gets "did you mean" in one line; no
//! clap tip points into SUMO's options; `--ev-type` alone runs on a demand without a vehicle
//! `ev`. (Each was a bug report: a 14 kB line of SUMO's option errors, `optimall: No such file
//! or directory`, a tip to pass `-- -1` to SUMO, `--ev ev: a fleet's vehicles must be defined`.)

mod common;

use common::{fails_one_line, ok, project, rows};

fn path(rel: &str) -> String {
    project().join(rel).to_string_lossy().into_owned()
}

#[test]
fn a_network_given_to_c_is_named_with_the_n_form() {
    let d = tempfile::tempdir().unwrap();
    let net = path("sumo/default/road.net.xml");
    let line = fails_one_line(
        d.path(),
        &["sumo", "-c", &net],
        &["-c ", "is a SUMO network"],
    );
    assert!(
        line.contains(&format!("goalcom sumo -n {net} -r ")),
        "{line}"
    );
    let routes = path("sumo/default/demand_normal.rou.xml");
    fails_one_line(d.path(), &["sumo", "-c", &routes], &["route file", "-r"]);
    fails_one_line(
        d.path(),
        &["sumo", "-n", &net],
        &["missing", "--route-files"],
    );
    fails_one_line(
        d.path(),
        &["sumo", "-n", &routes, "-r", &routes],
        &["-n ", "not a SUMO network"],
    );
}

#[test]
fn n_r_a_runs_as_the_config_that_names_those_files() {
    let d = tempfile::tempdir().unwrap();
    let cfg = path("sumo/default/normal.sumocfg");
    ok(d.path(), &["sumo", "-c", &cfg, "--out", "c"]);
    // normal.sumocfg's own options, given as sumo takes them.
    let options = "--end 600 --step-length 1 --collision.action warn \
                   --intermodal-collision.action warn --time-to-teleport -1 \
                   --pedestrian.striping.dawdling 0 --no-step-log --duration-log.disable";
    let (net, routes, cameras) = (
        path("sumo/default/road.net.xml"),
        path("sumo/default/demand_normal.rou.xml"),
        path("sumo/default/cameras.add.xml"),
    );
    let mut args = vec![
        "sumo", "-n", &net, "-r", &routes, "-a", &cameras, "--out", "n", "--",
    ];
    args.extend(options.split(' '));
    ok(d.path(), &args);
    let (c, n) = (
        rows(&d.path().join("c/summary.csv")).remove(0),
        rows(&d.path().join("n/summary.csv")).remove(0),
    );
    assert_eq!(n["scenario"], net);
    assert_eq!(n["demand"], routes);
    assert!(n["trace"].contains("_default-road_"), "{}", n["trace"]);
    let trace = |dir: &str, r: &std::collections::HashMap<String, String>| {
        std::fs::read(d.path().join(dir).join(&r["trace"])).unwrap()
    };
    assert_eq!(
        trace("c", &c),
        trace("n", &n),
        "the same run, the same trace"
    );
    for col in [
        "travel_time",
        "tx_objects",
        "true_violations",
        "sumo_collisions",
    ] {
        assert_eq!(c[col], n[col], "{col}");
    }
}

#[test]
fn a_policy_that_is_neither_a_baseline_nor_a_file_names_both() {
    let d = tempfile::tempdir().unwrap();
    let cfg = path("sumo/default/normal.sumocfg");
    let line = fails_one_line(
        d.path(),
        &["sumo", "-c", &cfg, "--policy", "optimall"],
        &[
            "--policy optimall",
            "optimal, full, silent, cpm, periodic",
            "did you mean optimal?",
        ],
    );
    assert!(!line.contains("os error"), "{line}");
    ok(
        d.path(),
        &["train", "grid", "--runs", "20", "--out", "grid"],
    );
    fails_one_line(
        d.path(),
        &["sumo", "-c", &cfg, "--policy", "grid"],
        &[
            "--policy grid",
            "is a folder",
            "did you mean grid/policy.json?",
        ],
    );
    fails_one_line(
        d.path(),
        &["eval", "grid", "--policy", "silnet", "--out", "e"],
        &["--policy silnet", "did you mean silent?"],
    );
}

#[test]
fn command_line_mistakes_are_one_line_without_tips_into_sumos_options() {
    let d = tempfile::tempdir().unwrap();
    let cfg = path("sumo/default/normal.sumocfg");
    for (args, needles) in [
        (
            vec!["sumo", "-c", &cfg, "--seed", "-1"],
            vec!["--seed", "-1", "negative"],
        ),
        (
            vec!["sumo", "-c", &cfg, "--sed", "1"],
            vec!["--sed", "did you mean --seed?"],
        ),
        (vec!["sumu"], vec!["sumu", "did you mean sumo?"]),
        (vec!["sumo"], vec!["missing", "--config", "--net-file"]),
    ] {
        let line = fails_one_line(d.path(), &args, &needles);
        assert!(
            !line.contains("'--"),
            "a tip to pass a value after --: {line}"
        );
    }
}

#[test]
fn a_plan_with_two_typos_names_both_and_every_missing_key() {
    let d = tempfile::tempdir().unwrap();
    let plan = d.path().join("plan.toml");
    let cfg = path("sumo/default/normal.sumocfg");
    std::fs::write(
        &plan,
        format!(
            "world = \"sumo\"\nconfig = [\"{cfg}\"]\nseeds = \"1..2\"\npolices = [\"optimal\"]\n"
        ),
    )
    .unwrap();
    fails_one_line(
        d.path(),
        &["batch", "--plan", "plan.toml", "--out", "o"],
        &[
            "config: unknown key (did you mean configs?)",
            "polices: unknown key (did you mean policies?)",
            "configs: missing key",
            "policies: missing key",
        ],
    );
    assert!(
        !d.path().join("o").exists(),
        "nothing written before the plan is good"
    );
}

#[test]
fn ev_type_alone_controls_that_type_on_a_demand_without_an_ev() {
    let d = tempfile::tempdir().unwrap();
    let cfg = path("sumo/default/fleet_dense.sumocfg");
    // The fleet's route file alone: fleetType vehicles and cars, no vehicle `ev`.
    let demand = path("sumo/default/fleet.rou.xml");
    ok(
        d.path(),
        &[
            "sumo",
            "-c",
            &cfg,
            "--demand",
            &demand,
            "--ev-type",
            "fleetType",
            "--fleet-size",
            "2",
            "--out",
            "o",
        ],
    );
    let summary = rows(&d.path().join("o/summary.csv"));
    let vehicles: Vec<&str> = summary.iter().map(|r| r["vehicle"].as_str()).collect();
    assert_eq!(vehicles.len(), 3, "{vehicles:?}");
    assert!(vehicles.contains(&"fleet"), "{vehicles:?}");
    assert!(!vehicles.contains(&"ev"), "{vehicles:?}");
    assert!(
        vehicles.iter().filter(|v| v.starts_with("fleet.")).count() == 2,
        "{vehicles:?}"
    );
    // Where the demand has an `ev`, --ev-type alone still controls it, as before.
    ok(
        d.path(),
        &[
            "sumo",
            "-c",
            &cfg,
            "--ev-type",
            "fleetType",
            "--fleet-size",
            "2",
            "--out",
            "e",
        ],
    );
    let summary = rows(&d.path().join("e/summary.csv"));
    assert!(summary.iter().any(|r| r["vehicle"] == "ev"));
}

#[test]
fn an_ev_of_sumos_default_vtype_is_warned_about_once() {
    let d = tempfile::tempdir().unwrap();
    let cfg = path("sumo/default/normal.sumocfg");
    // The shipped demand with the EV left at SUMO's default vType (accel 2.6, decel 4.5).
    let demand = std::fs::read_to_string(path("sumo/default/demand_normal.rou.xml")).unwrap();
    let untyped = demand.replace(r#"<vehicle id="ev" type="evType""#, r#"<vehicle id="ev""#);
    assert_ne!(demand, untyped);
    std::fs::write(d.path().join("untyped.rou.xml"), untyped).unwrap();
    let out = common::goalcom(
        d.path(),
        &[
            "sumo",
            "-c",
            &cfg,
            "--demand",
            "untyped.rou.xml",
            "--out",
            "o",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].contains("--ev ev") && warnings[0].contains("DEFAULT_VEHTYPE"),
        "{err}"
    );
    // The shipped evType is fine: no warning.
    let out = common::goalcom(d.path(), &["sumo", "-c", &cfg, "--out", "p"]);
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning"));
}
