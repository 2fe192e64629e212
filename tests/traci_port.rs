//! The traci backend's port: goalcom picks a port free on 127.0.0.1, connects to 127.0.0.1
//! only, and only once its own SUMO is the one listening there; a port another program took in
//! between (here: one the test holds open) is never connected to, and the next port is tried.
//! `GOALCOM_TRACI_PORTS` hands goalcom the ports to try first (src/sumo/bridge.py).

mod common;

use common::{goalcom_command, project, rows};
use std::net::TcpListener;
use std::path::Path;

/// `goalcom sumo --backend traci` on `normal.sumocfg` into `dir/out`, trying `ports` first.
fn traci_run(dir: &Path, out: &str, ports: Option<&str>) -> std::process::Output {
    let config = project().join("sumo/default/normal.sumocfg");
    let mut c = goalcom_command();
    c.current_dir(dir)
        .args([
            "sumo",
            "-c",
            config.to_str().unwrap(),
            "--policy",
            "optimal",
        ])
        .args(["--backend", "traci", "--seed", "3", "--out", out]);
    if let Some(p) = ports {
        c.env("GOALCOM_TRACI_PORTS", p);
    }
    c.output().unwrap()
}

/// The one trace of the run in `out`.
fn trace(out: &Path) -> Vec<u8> {
    let row = &rows(&out.join("summary.csv"))[0];
    std::fs::read(common::sumo_trace(out, row)).unwrap()
}

#[test]
fn a_taken_port_is_never_connected_to_and_the_next_one_is_used() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    // Another program listens on the port goalcom is told to try first.
    let squatter = TcpListener::bind("127.0.0.1:0").unwrap();
    squatter.set_nonblocking(true).unwrap();
    let port = squatter.local_addr().unwrap().port();
    let o = traci_run(dir, "taken", Some(&port.to_string()));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    match squatter.accept() {
        Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {}
        other => panic!("goalcom connected to the port it did not own: {other:?}"),
    }
    // The same run as on a free port: same bytes.
    let o = traci_run(dir, "free", None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(trace(&dir.join("taken")), trace(&dir.join("free")));
}

#[test]
fn when_every_port_tried_is_taken_the_error_is_one_line() {
    let d = tempfile::tempdir().unwrap();
    let squatter = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = squatter.local_addr().unwrap().port().to_string();
    let ports = [port.as_str(); 10].join(",");
    let o = traci_run(d.path(), "out", Some(&ports));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    let last = err.trim_end().lines().last().unwrap_or_default();
    assert!(
        last.starts_with("goalcom: error: sumo: SUMO error: no free port"),
        "{err}"
    );
    assert!(!d.path().join("out/summary.csv").exists());
}
