//! Evaluation on the semantic grid: the learned pair and the baselines, traces and summaries.
//!
//! Baselines (the vehicle is the Table 1 rule in all three): `optimal`, the city sends the
//! nearest pedestrian ahead while the EV is in range, which gives the vehicle the same state as
//! full knowledge of every pedestrian the cameras see (the state depends on the nearest only):
//! the paper's "optimal expected policy"; `full`, the city sends every pedestrian it sees ahead
//! while in range (the same driving, more traffic); `silent`, the city sends nothing.

use super::config::GridConfig;
use super::env::GridEnv;
use super::run::{run_episode, Frames, GridRules, GridStats, GridStep};
use crate::agent::city;
use crate::agent::learning::TablePolicy;
use crate::agent::vehicle;
use crate::channel::Channel;
use crate::error::Result;
use crate::metrics::{PolicyKind, SummaryRow, TraceRow};
use crate::seed::derive;
use rayon::prelude::*;
use std::path::Path;

/// The pair of fixed tables (vehicle, city) a policy kind runs with.
pub fn tables(
    kind: PolicyKind,
    rules: &GridRules,
    learned: Option<&(TablePolicy, TablePolicy)>,
) -> (TablePolicy, TablePolicy) {
    let cs = &rules.city_states;
    let rule = TablePolicy(vehicle::table1());
    match kind {
        PolicyKind::Learned => learned.expect("learned tables given").clone(),
        PolicyKind::Optimal => (rule, TablePolicy(cs.in_range_rule(city::NEAREST))),
        PolicyKind::Full => (rule, TablePolicy(cs.in_range_rule(city::ALL))),
        PolicyKind::Silent => (rule, TablePolicy(vec![city::NONE; cs.len()])),
        // The city of the standard baselines is no table (`crate::agent::standard`, SUMO
        // only): the Table 1 vehicle and a silent table stand in.
        PolicyKind::Cpm | PolicyKind::Periodic => (rule, TablePolicy(vec![city::NONE; cs.len()])),
    }
}

/// One evaluation run's key.
#[derive(Clone, Copy, Debug)]
pub struct GridKey {
    /// Which policy.
    pub policy: PolicyKind,
    /// P_enter.
    pub p_enter: f64,
    /// Seed.
    pub seed: u64,
}

/// The stream tag of an evaluation run's channel (below the run's seed and P_enter, beside
/// its pedestrian stream).
pub const CHANNEL_STREAM: u64 = 0xC4A7;

/// The trace file name of a run: `trace_<policy>_<p_enter>_<seed>.csv`.
pub fn trace_name(k: &GridKey) -> String {
    format!("trace_{}_{}_{}.csv", k.policy.name(), k.p_enter, k.seed)
}

/// Runs one evaluation run, returning its stats and trace. The pedestrians depend on the seed
/// and P_enter only, so every policy meets the same ones.
pub fn run_one(
    cfg: &GridConfig,
    rules: &GridRules,
    key: &GridKey,
    pair: &(TablePolicy, TablePolicy),
) -> Result<(GridStats, Vec<GridStep>)> {
    let mut env = GridEnv::new(&cfg.road);
    env.reset(key.p_enter, derive(key.seed, &[key.p_enter.to_bits()]))?;
    let mut channel = Channel::new(
        &cfg.channel,
        cfg.road.step_seconds,
        derive(key.seed, &[key.p_enter.to_bits(), CHANNEL_STREAM]),
    );
    let (mut v, mut c) = pair.clone();
    let mut trace = Vec::new();
    let stats = run_episode(
        &mut env,
        rules,
        &mut Frames::default(),
        &mut channel,
        &mut c,
        &mut v,
        |r, _| trace.push(*r),
    );
    Ok((stats, trace))
}

/// Converts a step to its CSV row.
pub fn trace_row<'a>(cfg: &GridConfig, names: &'a [String], r: &GridStep) -> TraceRow<'a> {
    TraceRow {
        step: r.step,
        time: r.step as f64 * cfg.road.step_seconds,
        position: r.position,
        speed: r.speed,
        state: vehicle::STATES[r.state],
        action: vehicle::ACTIONS[r.action],
        in_city_range: r.in_city_range,
        tx_objects: r.tx_objects,
        full_objects: r.full_objects,
        min_observed_distance: r.min_observed_distance,
        min_true_distance: r.min_true_distance,
        pedestrians_in_range: Some(r.pedestrians_in_range),
        city_state: &names[r.city_state],
        city_action: city::ACTIONS[r.city_action],
        observed_violation: r.observed_violation,
        true_violation: r.true_violation,
        reward_vehicle: r.reward_vehicle,
        reward_city: r.reward_city,
        tx_bytes: cfg.message.bytes_with(r.tx_objects, r.free_space),
        full_bytes: cfg.message.bytes(r.full_objects),
        rx_objects: Some(r.rx_objects),
        free_space_reports: Some(r.free_space),
        lost_objects: Some(r.lost_objects),
    }
}

/// The summary row of one run.
pub fn summary_row(cfg: &GridConfig, key: &GridKey, stats: &GridStats) -> SummaryRow {
    SummaryRow {
        policy: key.policy.name().to_string(),
        seed: key.seed,
        p_enter: key.p_enter,
        p_exit: None,
        steps: stats.steps,
        travel_time: stats
            .arrived
            .then_some(stats.steps as f64 * cfg.road.step_seconds),
        arrived: stats.arrived,
        tx_objects: stats.tx_objects,
        full_objects: stats.full_objects,
        min_observed_distance: stats.min_observed_distance,
        min_true_distance: stats.min_true_distance,
        observed_violations: stats.observed_violations,
        true_violations: stats.true_violations,
        truncated: stats.truncated,
        return_vehicle: stats.return_vehicle,
        return_city: stats.return_city,
        observed_violations_in_range: Some(stats.observed_violations_in_range),
        true_violations_in_range: Some(stats.true_violations_in_range),
        unavoidable_violations: Some(stats.unavoidable_violations),
        tx_bytes: stats.tx_bytes,
        full_bytes: stats.full_bytes,
        rx_objects: Some(stats.rx_objects),
        free_space_reports: Some(stats.free_space_reports),
        lost_objects: Some(stats.lost_objects),
    }
}

/// Evaluates every policy × p_enter × seed in parallel, writes one trace per run into `out`,
/// and returns the summary rows in a fixed order.
pub fn evaluate(
    cfg: &GridConfig,
    learned: Option<&(TablePolicy, TablePolicy)>,
    policies: &[PolicyKind],
    p_enters: &[f64],
    seeds: &[u64],
    out: &Path,
) -> Result<Vec<SummaryRow>> {
    let rules = GridRules::new(cfg);
    let names = rules.city_states.names();
    let mut keys = Vec::new();
    for &policy in policies {
        for &p_enter in p_enters {
            for &seed in seeds {
                keys.push(GridKey {
                    policy,
                    p_enter,
                    seed,
                });
            }
        }
    }
    keys.par_iter()
        .map(|key| {
            let pair = tables(key.policy, &rules, learned);
            let (stats, trace) = run_one(cfg, &rules, key, &pair)?;
            let rows: Vec<TraceRow> = trace.iter().map(|r| trace_row(cfg, &names, r)).collect();
            crate::io::write_csv(&out.join(trace_name(key)), &rows)?;
            Ok(summary_row(cfg, key, &stats))
        })
        .collect()
}
