//! `goalcom doctor` on this machine: with the project's venv every required piece is found;
//! with a venv that is not there it names the missing piece and what to do, and fails.

mod common;

use common::{goalcom, project};

#[test]
fn the_project_venv_passes_every_required_check() {
    let d = tempfile::tempdir().unwrap();
    // Any SUMO command creates the pinned venv when it is missing (a fresh clone).
    let cfg = project().join("sumo/default/normal.sumocfg");
    let cfg = cfg.to_str().unwrap();
    common::ok(d.path(), &["sumo", "-c", cfg, "--out", "o"]);
    let out = goalcom(d.path(), &["doctor"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    for name in [
        "python",
        "venv",
        "package",
        "system libraries",
        "import libsumo",
        "sumo ",
    ] {
        assert!(
            text.lines()
                .any(|l| l.starts_with("ok") && l.contains(name)),
            "{name} not ok:\n{text}"
        );
    }
    assert!(!text.contains("MISSING"), "{text}");
}

#[test]
fn a_missing_venv_is_named_with_its_fix() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_goalcom"))
        .arg("doctor")
        .env("GOALCOM_VENV", "/nonexistent-goalcom-venv")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let venv = text
        .lines()
        .position(|l| l.starts_with("MISSING venv"))
        .expect(&text);
    assert!(
        text.lines().nth(venv + 1).unwrap().contains("GOALCOM_VENV"),
        "{text}"
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("missing venv"), "{err}");
}
