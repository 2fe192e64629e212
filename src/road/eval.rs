//! Evaluation on the cell road: the learned pair and the baselines, traces and summaries.

use super::cells::LazyCells;
use super::config::LineConfig;
use super::env::LineEnv;
use super::run::{run_episode, Rules, RunStats, StepRecord};
use crate::agent::city;
use crate::agent::learning::TablePolicy;
use crate::agent::vehicle;
use crate::error::Result;
use crate::metrics::{PolicyKind, SummaryRow, TraceRow};
use crate::seed::derive;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The pair of fixed tables a policy kind runs with.
pub fn tables(
    kind: PolicyKind,
    rules: &Rules,
    learned: Option<&(TablePolicy, TablePolicy)>,
) -> (TablePolicy, TablePolicy) {
    let cs = &rules.city_states;
    match kind {
        PolicyKind::Learned => learned.expect("learned tables given").clone(),
        PolicyKind::Optimal => (
            TablePolicy(vehicle::table1()),
            TablePolicy(cs.in_range_rule(city::NEAREST)),
        ),
        PolicyKind::Full => (
            TablePolicy(vehicle::table1()),
            TablePolicy(cs.in_range_rule(city::ALL)),
        ),
        // The standard city baselines are SUMO only (rejected before this): silent stands in.
        PolicyKind::Silent | PolicyKind::Cpm | PolicyKind::Periodic => (
            TablePolicy(vehicle::table1()),
            TablePolicy(vec![city::NONE; cs.len()]),
        ),
    }
}

/// One evaluation run's key.
#[derive(Clone, Copy, Debug)]
pub struct RunKey {
    /// Which policy.
    pub policy: PolicyKind,
    /// P_enter.
    pub p_enter: f64,
    /// P_exit.
    pub p_exit: f64,
    /// Seed.
    pub seed: u64,
}

/// The trace file name of a run: `trace_<policy>_<p_enter>_<p_exit>_<seed>.csv`.
pub fn trace_name(k: &RunKey) -> String {
    format!(
        "trace_{}_{}_{}_{}.csv",
        k.policy.name(),
        k.p_enter,
        k.p_exit,
        k.seed
    )
}

/// Runs one evaluation run, returning its stats and trace. The pedestrian stream depends on
/// the seed and the probabilities only, so two policies that act alike see the same road.
pub fn run_one(
    cfg: &LineConfig,
    rules: &Rules,
    key: &RunKey,
    pair: &(TablePolicy, TablePolicy),
) -> Result<(RunStats, Vec<StepRecord>)> {
    let mut env = LineEnv::new(&cfg.road, LazyCells::new());
    env.reset(
        key.p_enter,
        key.p_exit,
        derive(key.seed, &[key.p_enter.to_bits(), key.p_exit.to_bits()]),
    )?;
    let (mut v, mut c) = pair.clone();
    let mut trace = Vec::new();
    let stats = run_episode(&mut env, rules, &mut c, &mut v, true, |r| trace.push(*r));
    Ok((stats, trace))
}

/// Converts a step record to its CSV row.
pub fn trace_row<'a>(cfg: &LineConfig, names: &'a [String], r: &StepRecord) -> TraceRow<'a> {
    TraceRow {
        step: r.step,
        time: r.step as f64 * cfg.road.step_seconds,
        position: r.position as f64,
        speed: r.speed as f64,
        state: vehicle::STATES[r.state],
        action: vehicle::ACTIONS[r.action],
        in_city_range: r.in_city_range,
        tx_objects: r.tx_objects,
        full_objects: r.full_objects,
        min_observed_distance: r.min_observed_distance.map(|d| d as f64),
        min_true_distance: r.min_true_distance.map(|d| d as f64),
        pedestrians_in_range: None,
        city_state: &names[r.city_state],
        city_action: city::ACTIONS[r.city_action],
        observed_violation: r.observed_violation,
        true_violation: r.true_violation,
        reward_vehicle: r.reward_vehicle,
        reward_city: r.reward_city,
        tx_bytes: cfg.message.bytes(r.tx_objects),
        full_bytes: cfg.message.bytes(r.full_objects),
        rx_objects: None,
        free_space_reports: None,
        lost_objects: None,
    }
}

/// Evaluates every policy × p_enter × p_exit × seed in parallel, writes one trace per run into
/// `out` as it finishes, and returns the summary rows in a fixed order.
pub fn evaluate(
    cfg: &LineConfig,
    learned: Option<&(TablePolicy, TablePolicy)>,
    policies: &[PolicyKind],
    p_enters: &[f64],
    p_exits: &[f64],
    seeds: &[u64],
    out: &Path,
) -> Result<Vec<SummaryRow>> {
    let rules = Rules::new(cfg);
    let names = rules.city_states.names();
    let mut keys = Vec::new();
    for &policy in policies {
        for &p_enter in p_enters {
            for &p_exit in p_exits {
                for &seed in seeds {
                    keys.push(RunKey {
                        policy,
                        p_enter,
                        p_exit,
                        seed,
                    });
                }
            }
        }
    }
    keys.par_iter()
        .map(|key| {
            let pair = tables(key.policy, &rules, learned);
            let (stats, trace) = run_one(cfg, &rules, key, &pair)?;
            let path: PathBuf = out.join(trace_name(key));
            let rows: Vec<TraceRow> = trace.iter().map(|r| trace_row(cfg, &names, r)).collect();
            crate::io::write_csv(&path, &rows)?;
            Ok(SummaryRow {
                policy: key.policy.name().to_string(),
                seed: key.seed,
                p_enter: key.p_enter,
                p_exit: Some(key.p_exit),
                steps: stats.steps,
                travel_time: stats
                    .arrived
                    .then_some(stats.steps as f64 * cfg.road.step_seconds),
                arrived: stats.arrived,
                tx_objects: stats.tx_objects,
                full_objects: stats.full_objects,
                min_observed_distance: stats.min_observed_distance.map(|d| d as f64),
                min_true_distance: stats.min_true_distance.map(|d| d as f64),
                observed_violations: stats.observed_violations,
                true_violations: stats.true_violations,
                truncated: stats.truncated,
                return_vehicle: stats.return_vehicle,
                return_city: stats.return_city,
                observed_violations_in_range: None,
                true_violations_in_range: None,
                unavoidable_violations: None,
                tx_bytes: stats.tx_bytes,
                full_bytes: stats.full_bytes,
                rx_objects: None,
                free_space_reports: None,
                lost_objects: None,
            })
        })
        .collect()
}
