//! What training on the semantic grid must show (issue 3), learned from the protocol (1,000
//! runs, P_enter from U[0, 0.5]) for seeds 1–5, evaluated at P_enter 0.35 and 0.45.
//!
//! Measured (seeds 1–5, eval seeds 1–10): the greedy vehicle is Table 1 in S1–S3 (idle, slow,
//! fast) but picks *fast* in S0, not slow: with the paper's densities a blind 5 m move meets an
//! unseen pedestrian so rarely that +15 beats +5 despite −200 (Q(S0) ≈ 8 slow vs ≈ 29 fast,
//! seed 1). The learned pair is therefore much *faster* than the optimal expected policy
//! (mean 102 s vs 213 s at 0.35, 124 s vs 266 s at 0.45, seed 1), with no observed violation
//! but a few true ones outside the cameras' range. The two claims this breaks (vehicle equal
//! to Table 1 in S0; travel time within 2% of optimal) are asserted the other way round in
//! the last test; `tests/reproduce.rs` has the variant that reproduces them.
//!
//! "At most one pedestrian per step" holds except in city state `in:d<=2`, where the nearest
//! pedestrian is within the EV's own 2 m sensor range, so sending changes nothing for the EV:
//! after 1,000 runs the city's three actions there are tied within 0.02 (optimistic start, α =
//! 0.01, ~1,400 visits) and seeds 3 and 4 pick "all" (up to 3 objects in one step).

mod common;

use goalcom::agent::vehicle;
use goalcom::domain::{CityAction, VehicleAction, Zone};
use goalcom::grid::config::GridConfig;
use goalcom::metrics::{aggregate, PolicyKind, SummaryRow};
use goalcom::protocol::{evaluate, train, Density, Learnable, Trained};
use std::sync::OnceLock;

/// The pairs of seeds 1–5, trained once for every test here.
fn trained_seeds() -> &'static [(u64, Trained)] {
    static TRAINED: OnceLock<Vec<(u64, Trained)>> = OnceLock::new();
    TRAINED.get_or_init(|| {
        let cfg = GridConfig::default();
        common::seeds_1_to_5(|seed| train(&cfg, seed).unwrap())
    })
}

fn eval(t: &Trained, dir: &std::path::Path) -> Vec<SummaryRow> {
    let pair = (t.vehicle.greedy_table(), t.city.greedy_table());
    let policies = [PolicyKind::Learned, PolicyKind::Optimal, PolicyKind::Silent];
    let seeds: Vec<u64> = (1..=10).collect();
    evaluate(
        &GridConfig::default(),
        Some(&pair),
        &policies,
        &Density::list(&[0.35, 0.45], None),
        &seeds,
        dir,
    )
    .unwrap()
}

#[test]
fn learned_pair_is_safe_sparing_and_fast_for_seeds_1_to_5() {
    let cfg = GridConfig::default();
    let rules = cfg.rules();
    for (seed, t) in trained_seeds() {
        // Table 1 where the EV knows of a pedestrian: S1 idle, S2 slow, S3 fast.
        let greedy = t.vehicle.greedy_table().0;
        assert_eq!(
            &greedy[1..],
            &vehicle::table1()[1..],
            "seed {seed}: {greedy:?}"
        );
        let dir = tempfile::tempdir().unwrap();
        let rows = eval(t, dir.path());
        assert!(
            rows.iter().all(|r| r.arrived),
            "seed {seed}: a run did not arrive"
        );
        let aggs = aggregate(&rows);
        for p_enter in [0.35, 0.45] {
            let pick = |name: &str| {
                rows.iter()
                    .filter(|r| r.policy == name && r.p_enter == Some(p_enter))
                    .collect::<Vec<_>>()
            };
            let (learned, optimal) = (pick("learned"), pick("optimal"));
            let obs = |rs: &[&SummaryRow]| rs.iter().map(|r| r.observed_violations).sum::<u32>();
            let in_range = learned
                .iter()
                .map(|r| r.observed_violations_in_range.unwrap())
                .sum::<u32>();
            assert!(
                obs(&learned) <= obs(&optimal),
                "seed {seed} p_enter {p_enter}: learned {} vs optimal {} observed violations",
                obs(&learned),
                obs(&optimal)
            );
            assert_eq!(in_range, 0, "seed {seed} p_enter {p_enter}");
            let get = |name: &str| {
                aggs.iter()
                    .find(|a| a.policy == name && a.p_enter == Some(p_enter))
                    .unwrap()
                    .travel_time
                    .unwrap()
            };
            let (tl, to, ts) = (get("learned"), get("optimal"), get("silent"));
            assert!(
                tl <= 1.02 * to,
                "seed {seed} p_enter {p_enter}: {tl} vs optimal {to}"
            );
            assert!(
                ts > 1.2 * tl,
                "seed {seed} p_enter {p_enter}: silent {ts} vs {tl}"
            );
        }
        // Traces: at most one pedestrian per step, only while the EV is in range.
        for entry in std::fs::read_dir(dir.path()).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if !name.starts_with("trace_learned") {
                continue;
            }
            let mut r = csv::Reader::from_path(&path).unwrap();
            let h = r.headers().unwrap().clone();
            let col = |n: &str| h.iter().position(|x| x == n).unwrap();
            let (tx, inr, cs) = (col("tx_objects"), col("in_city_range"), col("city_state"));
            for rec in r.records() {
                let rec = rec.unwrap();
                let sent: u32 = rec[tx].parse().unwrap();
                // More than one only where the EV's own sensor already sees the nearest (see
                // the module docs: the city's actions are tied there).
                assert!(
                    sent <= 1 || &rec[cs] == "in:d<=2",
                    "{name}: {sent} objects in one step in {}",
                    &rec[cs]
                );
                if sent > 0 {
                    assert_eq!(&rec[inr], "true", "{name}: sent outside range");
                }
            }
        }
        // The greedy city never sends everything in a state it acted in while in range (except
        // the tied state `in:d<=2`).
        for (s, &a) in t.city.greedy_table().0.iter().enumerate() {
            let acted: u64 = t.city.visits[s * 3..s * 3 + 3].iter().sum();
            let redundant = rules.city_states.names()[s] == "in:d<=2";
            if acted > 100 && rules.city_states.zone_of(s) == Some(Zone::In) && !redundant {
                assert_ne!(
                    a,
                    CityAction::All.index(),
                    "seed {seed}: {}",
                    rules.city_states.names()[s]
                );
            }
        }
    }
}

/// What is true at the paper's values instead of the two claims that do not reproduce (see the
/// module docs; `tests/reproduce.rs` has the variant that reproduces them): the vehicle takes
/// S0 → fast and is much faster than optimal; and over the same steps full transmission (all
/// sensor data, every step) sends more than 3× the learned city's objects.
#[test]
fn at_the_paper_values_the_vehicle_takes_s0_fast_and_beats_optimal() {
    for (seed, t) in trained_seeds() {
        let greedy = t.vehicle.greedy_table().0;
        assert_eq!(greedy[0], VehicleAction::Fast.index(), "seed {seed}");
        let dir = tempfile::tempdir().unwrap();
        let aggs = aggregate(&eval(t, dir.path()));
        for p_enter in [0.35, 0.45] {
            let get = |name: &str| {
                aggs.iter()
                    .find(|a| a.policy == name && a.p_enter == Some(p_enter))
                    .unwrap()
            };
            let (l, o) = (get("learned"), get("optimal"));
            let (tl, to) = (l.travel_time.unwrap(), o.travel_time.unwrap());
            assert!(tl < 0.8 * to, "seed {seed} {p_enter}: {tl} vs {to}");
            assert!(
                l.full_objects > 3 * l.tx_objects,
                "seed {seed} {p_enter}: full {} vs sent {}",
                l.full_objects,
                l.tx_objects
            );
        }
    }
}
