//! The variant that reproduces the paper's claims (`configs/grid-reproduce.toml`, issue 10),
//! beside the paper's values: what each learns, on the grid and in SUMO.
//!
//! The variant changes three values against the paper (onboard sensing 4 m, collision −600,
//! the city sends only while the EV is in its range; docs/results.md says why). With it the
//! vehicle learns Table 1, the pair drives exactly as the optimal expected policy, and there is
//! no true violation on the grid and no SUMO collision on `dense.sumocfg` seeds 1–20. At the
//! paper's values the vehicle learns S0 → fast and is much faster than optimal in SUMO too.
//! Full transmission (all sensor data, every step) is compared over the same steps of each run.

mod common;

use common::{ok, project};
use goalcom::agent::vehicle;
use goalcom::grid::config::GridConfig;
use goalcom::metrics::{aggregate, PolicyKind, SummaryRow};
use goalcom::protocol::{evaluate, train, Density, Trained};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn variant_path() -> PathBuf {
    project().join("configs/grid-reproduce.toml")
}

fn variant() -> GridConfig {
    let path = variant_path();
    let text = std::fs::read_to_string(&path).unwrap();
    GridConfig::from_toml(&text, &path.display().to_string()).unwrap()
}

/// The variant's pairs of seeds 1–5, trained once for every test here.
fn trained_seeds() -> &'static [(u64, Trained)] {
    static TRAINED: OnceLock<Vec<(u64, Trained)>> = OnceLock::new();
    TRAINED.get_or_init(|| {
        let cfg = variant();
        common::seeds_1_to_5(|seed| train(&cfg, seed).unwrap())
    })
}

#[test]
fn the_variant_keeps_every_other_value_of_the_paper() {
    let (v, mut paper) = (variant(), GridConfig::default());
    paper.road.onboard_range = 4.0;
    paper.vehicle.rewards.collision = -600.0;
    paper.city.may_send_outside_range = false;
    assert_eq!(v, paper);
}

#[test]
fn the_variant_reproduces_table_1_travel_time_and_safety_on_the_grid() {
    let cfg = variant();
    let seeds: Vec<u64> = (1..=10).collect();
    let densities = Density::list(&[0.35, 0.45], None);
    for (seed, t) in trained_seeds() {
        assert_eq!(t.vehicle.greedy_table().0, vehicle::table1(), "seed {seed}");
        let pair = (t.vehicle.greedy_table(), t.city.greedy_table());
        let dir = tempfile::tempdir().unwrap();
        let policies = [PolicyKind::Learned, PolicyKind::Optimal];
        let rows = evaluate(&cfg, Some(&pair), &policies, &densities, &seeds, dir.path()).unwrap();
        assert!(rows.iter().all(|r| r.arrived), "seed {seed}");
        for a in aggregate(&rows).iter().filter(|a| a.policy == "learned") {
            let optimal = aggregate(&rows)
                .into_iter()
                .find(|o| o.policy == "optimal" && o.p_enter == a.p_enter)
                .unwrap();
            let (tl, to) = (a.travel_time.unwrap(), optimal.travel_time.unwrap());
            assert!(
                (tl - to).abs() <= 0.02 * to,
                "seed {seed} {:?}: {tl} vs {to}",
                a.p_enter
            );
            assert_eq!(a.true_violations, 0, "seed {seed} {:?}", a.p_enter);
            assert!(
                a.full_objects > 10 * a.tx_objects,
                "seed {seed} {:?}: full {} vs sent {}",
                a.p_enter,
                a.full_objects,
                a.tx_objects
            );
        }
    }
}

/// One `goalcom sumo` run's summary row (column → value).
type Row = HashMap<String, String>;

/// `goalcom sumo` on `sumo/default/<density>.sumocfg` for each (policy args, seed), two at a
/// time; the summary row of each, in the order of `runs`.
fn sumo_runs(dir: &Path, density: &str, runs: &[(Vec<String>, u64)]) -> Vec<Row> {
    let cfg = project().join(format!("sumo/default/{density}.sumocfg"));
    let one = |k: usize, (args, seed): &(Vec<String>, u64)| -> Row {
        let out = dir.join(format!("{density}_{k}"));
        let mut all = vec!["sumo".to_string(), "-c".into(), cfg.display().to_string()];
        all.extend(args.iter().cloned());
        all.extend(["--seed".into(), seed.to_string()]);
        all.extend(["--out".into(), out.display().to_string()]);
        let words: Vec<&str> = all.iter().map(String::as_str).collect();
        ok(dir, &words);
        let mut r = csv::Reader::from_path(out.join("summary.csv")).unwrap();
        let h = r.headers().unwrap().clone();
        let rec = r.records().next().unwrap().unwrap();
        h.iter()
            .zip(rec.iter())
            .map(|(k, v)| (k.into(), v.into()))
            .collect()
    };
    let (even, odd) = std::thread::scope(|s| {
        let half = |parity: usize| {
            let one = &one;
            s.spawn(move || {
                runs.iter()
                    .enumerate()
                    .filter(|(k, _)| k % 2 == parity)
                    .map(|(k, run)| (k, one(k, run)))
                    .collect::<Vec<_>>()
            })
        };
        let (a, b) = (half(0), half(1));
        (a.join().unwrap(), b.join().unwrap())
    });
    let mut all: Vec<(usize, Row)> = even.into_iter().chain(odd).collect();
    all.sort_by_key(|(k, _)| *k);
    all.into_iter().map(|(_, r)| r).collect()
}

fn total(rows: &[&Row], col: &str) -> f64 {
    rows.iter()
        .map(|r| {
            r[col]
                .parse::<f64>()
                .unwrap_or_else(|e| panic!("{col}: {e}"))
        })
        .sum()
}

fn policy_args(policy: &Path) -> Vec<String> {
    vec!["--policy".into(), policy.display().to_string()]
}

#[test]
fn in_sumo_dense_the_variant_has_no_collision_and_the_paper_values_beat_optimal() {
    let d = tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let dir = d.path();
    let variant = variant_path().display().to_string();
    ok(dir, &["train", "grid", "--config", &variant, "--out", "v"]);
    ok(dir, &["train", "grid", "--out", "p"]);
    let (v, p) = (
        policy_args(&dir.join("v/policy.json")),
        policy_args(&dir.join("p/policy.json")),
    );
    let optimal = |cfg: Option<&str>| {
        let mut a = vec!["--policy".to_string(), "optimal".into()];
        a.extend(
            cfg.map(|c| ["--grid-config".to_string(), c.into()])
                .into_iter()
                .flatten(),
        );
        a
    };
    let mut runs: Vec<(Vec<String>, u64)> = (1..=20).map(|s| (v.clone(), s)).collect();
    for seed in 1..=5 {
        runs.push((optimal(Some(&variant)), seed));
        runs.push((p.clone(), seed));
        runs.push((optimal(None), seed));
    }
    let rows = sumo_runs(dir, "dense", &runs);
    let by = |args: &Vec<String>| -> Vec<&Row> {
        rows.iter()
            .zip(&runs)
            .filter(|(_, (a, _))| a == args)
            .map(|(r, _)| r)
            .collect()
    };
    let (variant_learned, variant_optimal) = (by(&v), by(&optimal(Some(&variant))));
    let (paper_learned, paper_optimal) = (by(&p), by(&optimal(None)));
    assert_eq!(variant_learned.len(), 20);
    assert_eq!(total(&variant_learned, "sumo_collisions"), 0.0);
    let first5: Vec<&Row> = variant_learned
        .iter()
        .filter(|r| r["seed"].parse::<u64>().unwrap() <= 5)
        .copied()
        .collect();
    let (tl, to) = (
        total(&first5, "travel_time"),
        total(&variant_optimal, "travel_time"),
    );
    assert!(
        (tl - to).abs() <= 0.05 * to,
        "variant: {tl} vs optimal {to}"
    );
    let (pl, po) = (
        total(&paper_learned, "travel_time"),
        total(&paper_optimal, "travel_time"),
    );
    assert!(pl < 0.8 * po, "paper values: learned {pl} vs optimal {po}");
    // Issue 10: full transmission (every person the cameras detect, every step) sends more
    // than 10× the objects of either learned city over the same steps.
    for (name, learned) in [("variant", &variant_learned), ("paper", &paper_learned)] {
        let (sent, full) = (total(learned, "tx_objects"), total(learned, "full_objects"));
        assert!(full > 10.0 * sent, "{name}: full {full} vs sent {sent}");
    }
}

/// The variant's summary columns agree with what the file says, and severity is measured.
#[test]
fn severity_columns_are_filled_on_the_grid() {
    let (_, t) = &trained_seeds()[0];
    let pair = (t.vehicle.greedy_table(), t.city.greedy_table());
    let dir = tempfile::tempdir().unwrap();
    let rows: Vec<SummaryRow> = evaluate(
        &variant(),
        Some(&pair),
        &[PolicyKind::Learned],
        &Density::list(&[0.45], None),
        &[1, 2, 3],
        dir.path(),
    )
    .unwrap();
    for r in rows {
        assert_eq!(r.distance_m, Some(250.0), "{r:?}");
        assert!(r.close_passes.is_some() && r.conflicts.is_some());
    }
}
