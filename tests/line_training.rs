//! What training on the cell road must show (issue 2), learned from the paper's protocol
//! (1,000 runs, P_enter and P_exit from U[0, 0.5]) for seeds 1–5.

mod common;

use goalcom::agent::vehicle;
use goalcom::domain::{CityAction, Zone};
use goalcom::metrics::{aggregate, PolicyKind};
use goalcom::protocol::{evaluate, train, Density, Learnable, Trained};
use goalcom::road::config::LineConfig;

fn trained_seeds() -> Vec<(u64, Trained)> {
    let cfg = LineConfig::default();
    common::seeds_1_to_5(|seed| train(&cfg, seed).unwrap())
}

#[test]
fn learned_pair_matches_the_paper_for_seeds_1_to_5() {
    let cfg = LineConfig::default();
    for (seed, t) in trained_seeds() {
        learned_tables(&cfg, seed, &t);
        let dir = tempfile::tempdir().unwrap();
        evaluation(&cfg, seed, &t, dir.path());
        learned_traces(dir.path());
    }
}

/// Table 1, learned; the city never chooses "all" where it acted, and sends only while the EV
/// is in range.
fn learned_tables(cfg: &LineConfig, seed: u64, t: &Trained) {
    let rules = cfg.rules();
    let names = rules.city_states.names();
    assert_eq!(
        t.vehicle.greedy_table().0,
        vehicle::table1(),
        "seed {seed}: vehicle greedy {:?}",
        t.vehicle.greedy_table()
    );
    // The city never chooses "all" where it acted, and sends only while the EV is in range.
    let greedy = t.city.greedy_table().0;
    for (s, &a) in greedy.iter().enumerate() {
        let acted: u64 = t.city.visits[s * 3..s * 3 + 3].iter().sum();
        if acted == 0 {
            continue;
        }
        assert_ne!(
            a,
            CityAction::All.index(),
            "seed {seed}: city sends everything in {}",
            names[s]
        );
        if rules.city_states.zone_of(s) != Some(Zone::In) {
            assert_eq!(
                a,
                CityAction::None.index(),
                "seed {seed}: city sends outside its range in {}",
                names[s]
            );
        }
    }
}

/// Eval: zero observed violations, travel time within 2% of optimal, far faster than silent.
fn evaluation(cfg: &LineConfig, seed: u64, t: &Trained, dir: &std::path::Path) {
    let pair = (t.vehicle.greedy_table(), t.city.greedy_table());
    let policies = [PolicyKind::Learned, PolicyKind::Optimal, PolicyKind::Silent];
    let seeds: Vec<u64> = (1..=10).collect();
    let rows = evaluate(
        cfg,
        Some(&pair),
        &policies,
        &Density::list(&[0.01, 0.05], Some(&[0.5])),
        &seeds,
        dir,
    )
    .unwrap();
    assert!(
        rows.iter().all(|r| r.arrived),
        "seed {seed}: a run did not arrive"
    );
    let aggs = aggregate(&rows);
    for p_enter in [0.01, 0.05] {
        let get = |name: &str| {
            aggs.iter()
                .find(|a| a.policy == name && a.p_enter == Some(p_enter))
                .unwrap()
        };
        let (learned, optimal, silent) = (get("learned"), get("optimal"), get("silent"));
        assert_eq!(
            learned.observed_violations, 0,
            "seed {seed} p_enter {p_enter}"
        );
        let (tl, to, ts) = (
            learned.travel_time.unwrap(),
            optimal.travel_time.unwrap(),
            silent.travel_time.unwrap(),
        );
        assert!(
            (tl - to).abs() <= 0.02 * to,
            "seed {seed} p_enter {p_enter}: learned {tl} vs optimal {to}"
        );
        assert!(
            ts > 1.3 * tl,
            "seed {seed} p_enter {p_enter}: silent {ts} is not far slower than learned {tl}"
        );
        // Full transmission is every pedestrian on the city's cells every step: about the
        // stationary π × 5,501 per step (measured 108 and 500), and over the same steps
        // more than 100× what the learned city sends (measured 606× and 3,760×).
        let pi = p_enter / (p_enter + 0.5);
        let cells = (cfg.road.city_last - cfg.road.city_first + 1) as f64;
        let per_step = learned.full_per_step;
        assert!(
            (per_step - pi * cells).abs() < 0.03 * pi * cells,
            "seed {seed} p_enter {p_enter}: full {per_step} per step, π × cells {}",
            pi * cells
        );
        assert!(
            learned.full_objects > 100 * learned.tx_objects.max(1),
            "seed {seed} p_enter {p_enter}: full {} vs sent {}",
            learned.full_objects,
            learned.tx_objects
        );
    }
}

/// Traces: at most one pedestrian per step, only in range, never "all".
fn learned_traces(dir: &std::path::Path) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if !path
            .file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with("trace_learned")
        {
            continue;
        }
        let mut r = csv::Reader::from_path(&path).unwrap();
        let h = r.headers().unwrap().clone();
        let col = |n: &str| h.iter().position(|x| x == n).unwrap();
        let (tx, inr, act) = (col("tx_objects"), col("in_city_range"), col("city_action"));
        for rec in r.records() {
            let rec = rec.unwrap();
            let sent: u32 = rec[tx].parse().unwrap();
            assert!(sent <= 1, "{}: {sent} objects in one step", path.display());
            if sent > 0 {
                assert_eq!(&rec[inr], "true", "{}: sent outside range", path.display());
                assert_eq!(&rec[act], "nearest", "{}", path.display());
            }
        }
    }
}

#[test]
fn table3_only_city_never_sends() {
    let mut cfg = LineConfig::default();
    cfg.city.objective = goalcom::rewards::CityObjective::Table3;
    cfg.training.runs = 300;
    let t = train(&cfg, 1).unwrap();
    let greedy = t.city.greedy_table().0;
    let rules = cfg.rules();
    for (s, &a) in greedy.iter().enumerate() {
        let acted: u64 = t.city.visits[s * 3..s * 3 + 3].iter().sum();
        if acted > 0 {
            assert_eq!(
                a,
                CityAction::None.index(),
                "a Table-3-only city sends in {}",
                rules.city_states.names()[s]
            );
        }
    }
}
