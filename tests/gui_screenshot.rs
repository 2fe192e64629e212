//! `scripts/gui_screenshot.sh`: the demo's dense SUMO run in real sumo-gui under Xvfb, through
//! traci, with SUMO's own screenshot. Skipped only where Xvfb is not installed (Debian/Ubuntu:
//! `apt-get install -y xvfb`; `.ci/run` installs it), and then said so in `cargo test`'s own
//! output: this binary has no libtest harness (`harness = false` in Cargo.toml), whose capture
//! would swallow the reason and print a silent `ok`.

mod common;

use common::{ok, project, rows};
use std::process::Command;

/// Pixels of `png` within 12 of each of `colours` (the venv's Pillow counts them).
fn pixels(png: &std::path::Path, colours: &[[u8; 3]]) -> Vec<usize> {
    let code = "import sys\nfrom PIL import Image\n\
        im = Image.open(sys.argv[1]).convert('RGB')\n\
        cols = [tuple(int(v) for v in c.split(',')) for c in sys.argv[2:]]\n\
        counts = [0] * len(cols)\n\
        for n, p in im.getcolors(1 << 24):\n\
        \x20   for i, c in enumerate(cols):\n\
        \x20       if max(abs(a - b) for a, b in zip(p, c)) <= 12:\n\
        \x20           counts[i] += n\n\
        print(' '.join(map(str, counts)))\n";
    let args: Vec<String> = colours
        .iter()
        .map(|c| format!("{},{},{}", c[0], c[1], c[2]))
        .collect();
    let out = Command::new(project().join(".venv/bin/python"))
        .args(["-c", code])
        .arg(png)
        .args(&args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .map(|n| n.parse().unwrap())
        .collect()
}

const NAME: &str = "sumo_gui_shows_coverage_persons_and_the_ev_state";

fn main() {
    println!("\nrunning 1 test");
    if Command::new("xvfb-run").arg("--help").output().is_err() {
        println!("test {NAME} ... skipped: Xvfb is not installed (apt-get install -y xvfb)");
        println!("\ntest result: ok. 0 passed; 0 failed; 1 skipped\n");
        return;
    }
    sumo_gui_shows_coverage_persons_and_the_ev_state();
    println!("test {NAME} ... ok");
    println!("\ntest result: ok. 1 passed; 0 failed\n");
}

fn sumo_gui_shows_coverage_persons_and_the_ev_state() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("gui");
    let o = Command::new(project().join("scripts/gui_screenshot.sh"))
        .arg(&out)
        .arg("70")
        .env("GOALCOM", env!("CARGO_BIN_EXE_goalcom"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // sumo-gui's run is the libsumo run: drawing changes nothing.
    ok(d.path(), &["train", "grid", "--seed", "1", "--out", "grid"]);
    let cfg = project().join("sumo/default/dense.sumocfg");
    let args = [
        "sumo",
        "-c",
        cfg.to_str().unwrap(),
        "--policy",
        "grid/policy.json",
    ];
    ok(d.path(), &[&args[..], &["--out", "lib"]].concat());
    // (the two runs' trace names differ: the SUMO options after `--` are part of a run's key)
    let trace_of = |dir: &std::path::Path| dir.join(&rows(&dir.join("summary.csv"))[0]["trace"]);
    let trace = |dir: &std::path::Path| std::fs::read(trace_of(dir)).unwrap();
    assert_eq!(trace(&out), trace(&d.path().join("lib")));
    // The picture at t = 70 s: the EV in its state's colour, the camera's coverage polygon
    // (blended over white), and the pedestrians the log says were seen, sent or received then.
    let step = rows(&trace_of(&out))
        .into_iter()
        .find(|r| r["time"].parse::<f64>().unwrap() >= 70.0)
        .unwrap();
    let ev = match step["state"].as_str() {
        "S0" => [86, 180, 233],
        "S1" => [213, 94, 0],
        "S2" => [240, 228, 66],
        _ => [204, 121, 167],
    };
    let objects = trace_of(&out)
        .to_string_lossy()
        .replace("trace_learned", "objects_learned");
    let log = rows(std::path::Path::new(&objects));
    let now: Vec<_> = log
        .iter()
        .filter(|r| r["step"] == step["step"] && r["class"] == "pedestrian")
        .collect();
    let received = now.iter().any(|r| r["received"] == "true");
    let seen = now
        .iter()
        .any(|r| r["sensor"] != "none" && r["sent"] == "false");
    let [ev_px, coverage, green, blue] = pixels(
        &out.join("screenshot.png"),
        &[ev, [185, 216, 234], [0, 158, 115], [0, 114, 178]],
    )[..] else {
        panic!("four counts")
    };
    assert!(ev_px > 1000, "EV colour {ev:?}: {ev_px} px");
    assert!(coverage > 100_000, "coverage polygon: {coverage} px");
    assert!(received && green > 20, "received: {received}, {green} px");
    assert!(seen && blue > 20, "seen: {seen}, {blue} px");
}
