//! The measurement of docs/sumo.md ("Measured on every shipped scenario"), as a test that can
//! fail: every shipped SUMO scenario (single EV: `default` and `rotated` at sparse, normal and
//! dense, `city` and `ingolstadt` at normal and dense; fleets of 20: every `fleet_*.sumocfg`)
//! × seeds × every policy (optimal, full, silent, cpm, periodic and the grid-trained pair),
//! each run checked against SUMO's own outputs by `common::truth` (every EV–person collision a
//! true violation, SUMO's counts, arrival by SUMO's trip info, teleports from its log, no
//! EV–vehicle collision), and then: every vehicle arrived, no teleport, no red light passed, no
//! stand over 60 s with nothing ahead (its reason is a person, a red light or the vehicle
//! ahead). Ignored by default (about 40 min on 2 cores at 20 seeds):
//!
//! ```sh
//! cargo test --release --test every_shipped_scenario -- --ignored --nocapture
//! GOALCOM_MEASURE_SEEDS=3 GOALCOM_MEASURE_FLEET_SEEDS=1 \
//!     cargo test --release --test every_shipped_scenario -- --ignored --nocapture
//! GOALCOM_MEASURE_ONLY=city/fleet \
//!     cargo test --release --test every_shipped_scenario -- --ignored --nocapture
//! ```
//!
//! It prints one markdown table row per scenario and policy.

mod common;

use common::{ok, project, rows};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

const SINGLE: [&str; 10] = [
    "default/sparse",
    "default/normal",
    "default/dense",
    "rotated/sparse",
    "rotated/normal",
    "rotated/dense",
    "city/normal",
    "city/dense",
    "ingolstadt/normal",
    "ingolstadt/dense",
];

const FLEETS: [&str; 7] = [
    "default/fleet_sparse",
    "default/fleet_normal",
    "default/fleet_dense",
    "city/fleet_normal",
    "city/fleet_dense",
    "ingolstadt/fleet_normal",
    "ingolstadt/fleet_dense",
];

const POLICIES: [&str; 6] = ["optimal", "full", "silent", "cpm", "periodic", "learned"];

/// Seeds 1..=N, N from the environment variable `var` (default 20).
fn seeds(var: &str) -> u64 {
    std::env::var(var)
        .ok()
        .map_or(20, |s| s.parse().expect("a number of seeds"))
}

/// Sums of one scenario and policy.
#[derive(Default)]
struct Tally {
    vehicles: usize,
    arrived: usize,
    travel: f64,
    teleports: u64,
    vehicle_collisions: u64,
    person_collisions: u64,
    signals: u64,
    true_violations: u64,
    long_stands: BTreeMap<String, usize>,
}

impl Tally {
    /// Adds one vehicle's summary row; what is wrong with it.
    fn add(&mut self, what: &str, r: &HashMap<String, String>) -> Vec<String> {
        let num = |c: &str| r[c].parse::<u64>().unwrap_or(0);
        self.vehicles += 1;
        self.arrived += usize::from(r["arrived"] == "true");
        self.travel += r["travel_time"].parse::<f64>().unwrap_or(0.0);
        self.teleports += num("teleports");
        self.vehicle_collisions += num("sumo_vehicle_collisions");
        self.person_collisions += num("sumo_collisions");
        self.signals += num("signal_violations");
        self.true_violations += num("true_violations");
        let stood: f64 = r["longest_stand_s"].parse().unwrap_or(0.0);
        let reason = r["longest_stand_reason"].split(':').next().unwrap_or("");
        if stood > 60.0 {
            *self.long_stands.entry(reason.to_string()).or_default() += 1;
        }
        let mut wrong = Vec::new();
        if r["arrived"] != "true" {
            wrong.push(format!("{what}: did not arrive ({})", r["end_reason"]));
        }
        if num("teleports") + num("signal_violations") > 0 {
            wrong.push(format!("{what}: teleported or passed a red light"));
        }
        if stood > 60.0 && !["person", "red_light", "leader"].contains(&reason) {
            wrong.push(format!("{what}: stood {stood} s for {reason}"));
        }
        wrong
    }

    fn row(&self, scenario: &str, policy: &str) -> String {
        let stands: Vec<String> = self
            .long_stands
            .iter()
            .map(|(k, n)| format!("{n} {k}"))
            .collect();
        format!(
            "| `{scenario}` | {policy} | {}/{} | {:.1} | {} | {} | {} | {} | {} | {} |",
            self.arrived,
            self.vehicles,
            self.travel / self.arrived.max(1) as f64,
            self.teleports,
            self.vehicle_collisions,
            self.signals,
            self.true_violations,
            self.person_collisions,
            if stands.is_empty() {
                "0".to_string()
            } else {
                stands.join(", ")
            }
        )
    }
}

/// A job: folder name, scenario, policy, seed, fleet?
type Job<'a> = (String, &'a str, &'a str, u64, bool);

/// Runs one job in its own folder under `d` (common::ok checks it against SUMO's outputs and
/// panics on a disagreement); its vehicles' summary rows.
fn one(
    d: &Path,
    grid: &Path,
    (name, scenario, policy, seed, fleet): &Job,
) -> Vec<HashMap<String, String>> {
    let dir = d.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = project().join(format!("sumo/{scenario}.sumocfg"));
    let policy_arg = if *policy == "learned" {
        grid.to_str().unwrap()
    } else {
        policy
    };
    let seed_text = seed.to_string();
    let mut args = vec![
        "sumo",
        "-c",
        cfg.to_str().unwrap(),
        "--policy",
        policy_arg,
        "--seed",
        &seed_text,
        "--out",
        "o",
    ];
    if *fleet {
        args.extend(["--ev-type", "fleetType"]);
    }
    ok(&dir, &args);
    rows(&dir.join("o/summary.csv"))
        .into_iter()
        .filter(|r| r.get("vehicle").is_none_or(|v| v != "fleet"))
        .collect()
}

/// Runs `jobs` two at a time in `d`; the tallies by scenario and policy, and every failure
/// (a disagreement with SUMO, a failed run, a check of [`Tally::add`]).
fn run(d: &Path, grid: &Path, jobs: &[Job]) -> (BTreeMap<(String, String), Tally>, Vec<String>) {
    let next = AtomicUsize::new(0);
    let tallies = Mutex::new(BTreeMap::<(String, String), Tally>::new());
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                while let Some(job) = jobs.get(next.fetch_add(1, Ordering::SeqCst)) {
                    let what = format!("{} {} seed {}", job.1, job.2, job.3);
                    let got = std::panic::catch_unwind(|| one(d, grid, job));
                    let Ok(vehicles) = got else {
                        failures
                            .lock()
                            .unwrap()
                            .push(format!("{what}: see the panic above"));
                        continue;
                    };
                    let mut all = tallies.lock().unwrap();
                    let t = all
                        .entry((job.1.to_string(), job.2.to_string()))
                        .or_default();
                    for r in vehicles {
                        let who = format!("{what} {}", r.get("vehicle").map_or("ev", |v| v));
                        failures.lock().unwrap().extend(t.add(&who, &r));
                    }
                }
            });
        }
    });
    (
        tallies.into_inner().unwrap(),
        failures.into_inner().unwrap(),
    )
}

#[test]
#[ignore = "the measurement of docs/sumo.md: about 40 min on 2 cores"]
fn every_shipped_scenario_every_seed_every_policy() {
    let d = tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    ok(d.path(), &["train", "grid", "--seed", "1", "--out", "g"]);
    let grid = d.path().join("g/policy.json");
    let mut jobs = Vec::new();
    // GOALCOM_MEASURE_ONLY=TEXT: only the scenarios whose name contains TEXT.
    let only = std::env::var("GOALCOM_MEASURE_ONLY").unwrap_or_default();
    for (scenarios, fleet) in [(&SINGLE[..], false), (&FLEETS[..], true)] {
        for s in scenarios.iter().filter(|s| s.contains(only.as_str())) {
            for p in POLICIES {
                let var = if fleet {
                    "GOALCOM_MEASURE_FLEET_SEEDS"
                } else {
                    "GOALCOM_MEASURE_SEEDS"
                };
                for seed in 1..=seeds(var) {
                    let name = format!("{}_{p}_{seed}", s.replace('/', "_"));
                    jobs.push((name, *s, p, seed, fleet));
                }
            }
        }
    }
    let (tallies, failures) = run(d.path(), &grid, &jobs);
    println!(
        "| scenario | policy | arrived | mean travel time (s) | teleports | EV–vehicle \
         collisions | red passed | true violations | SUMO EV–person collisions | stands over \
         60 s (reason) |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for s in SINGLE.iter().chain(&FLEETS) {
        for p in POLICIES {
            if let Some(t) = tallies.get(&(s.to_string(), p.to_string())) {
                println!("{}", t.row(s, p));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
