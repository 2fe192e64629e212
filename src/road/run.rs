//! The one loop that joins the cell road, the city and the vehicle (and learns, if asked).

use super::cells::CellField;
use super::config::{CityObjective, LineConfig};
use super::env::{LineEnv, IN};
use crate::agent::city::{self, CityStates};
use crate::agent::learning::Policy;
use crate::agent::vehicle;

/// Everything the loop needs from the config, resolved once.
#[derive(Clone, Debug)]
pub struct Rules {
    speeds: [u32; 3],
    progress: [f64; 3],
    near: f64,
    far: f64,
    vehicle_collision: f64,
    city_collision: f64,
    no_transmission: f64,
    per_object: f64,
    progress_weight: f64,
    may_send_outside_range: bool,
    message: crate::message::MessageConfig,
    /// The city's state space.
    pub city_states: CityStates,
}

impl Rules {
    /// Resolves the rules of a (validated) config.
    pub fn new(cfg: &LineConfig) -> Self {
        let v = &cfg.vehicle;
        let c = &cfg.city.rewards;
        Rules {
            speeds: [0, v.slow_speed, v.fast_speed],
            progress: [v.rewards.idle, v.rewards.slow, v.rewards.fast],
            near: v.near as f64,
            far: v.far as f64,
            vehicle_collision: v.rewards.collision,
            city_collision: c.collision,
            no_transmission: c.no_transmission,
            per_object: c.per_object,
            progress_weight: match cfg.city.objective {
                CityObjective::Team => c.vehicle_progress_weight,
                CityObjective::Table3 => 0.0,
            },
            may_send_outside_range: cfg.city.may_send_outside_range,
            message: cfg.message.clone(),
            city_states: CityStates::new(cfg.city.buckets.iter().map(|&b| b as f64).collect()),
        }
    }
}

/// One step, as the trace records it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRecord {
    /// Step index, from 0.
    pub step: u32,
    /// Cell of the EV when it decided.
    pub position: u32,
    /// Cells moved this step.
    pub speed: u32,
    /// Vehicle state index.
    pub state: usize,
    /// Vehicle action index.
    pub action: usize,
    /// City state index.
    pub city_state: usize,
    /// City action index.
    pub city_action: usize,
    /// The EV was in the city's range.
    pub in_city_range: bool,
    /// Pedestrians the city sent.
    pub tx_objects: u32,
    /// Pedestrians the full-transmission city would have sent (only when measured).
    pub full_objects: u32,
    /// See [`super::env::MoveOutcome`].
    pub min_observed_distance: Option<i64>,
    /// See [`super::env::MoveOutcome`].
    pub min_true_distance: Option<i64>,
    /// A known pedestrian ended closer than D_min.
    pub observed_violation: bool,
    /// Any pedestrian ended closer than D_min.
    pub true_violation: bool,
    /// Vehicle reward of the step.
    pub reward_vehicle: f64,
    /// City reward of the step.
    pub reward_city: f64,
}

/// Totals of one run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunStats {
    /// Steps taken.
    pub steps: u32,
    /// The EV reached the last cell.
    pub arrived: bool,
    /// The run hit the step cap.
    pub truncated: bool,
    /// Sum of vehicle rewards.
    pub return_vehicle: f64,
    /// Sum of city rewards.
    pub return_city: f64,
    /// Pedestrians sent.
    pub tx_objects: u64,
    /// Pedestrians a full-transmission city would have sent (when measured).
    pub full_objects: u64,
    /// Smallest signed distance to a known pedestrian after a move.
    pub min_observed_distance: Option<i64>,
    /// Smallest signed distance to any pedestrian after a move (when measured).
    pub min_true_distance: Option<i64>,
    /// Steps with an observed violation.
    pub observed_violations: u32,
    /// Steps with a true violation.
    pub true_violations: u32,
    /// Bytes of the city's messages.
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent (when measured).
    pub full_bytes: u64,
}

/// Runs one episode from the environment's current (reset) state. With `measure`, counts what
/// full transmission would send and the true nearest pedestrian every step (costly: used by
/// evaluation, not training). `on_step` sees every step.
pub fn run_episode<F, C, V>(
    env: &mut LineEnv<F>,
    rules: &Rules,
    city: &mut C,
    vehicle: &mut V,
    measure: bool,
    mut on_step: impl FnMut(&StepRecord),
) -> RunStats
where
    F: CellField,
    C: Policy,
    V: Policy,
{
    let mut stats = RunStats::default();
    let mut pending_city: Option<(usize, usize, f64)> = None;
    let mut pending_vehicle: Option<(usize, usize, f64)> = None;
    loop {
        // 1. observe
        let zone = env.zone();
        let onboard = env.onboard_nearest();
        let seen = env.city_nearest();
        let city_state = rules.city_states.index(zone, seen.map(|d| d as f64));
        // 2. the city sends
        if let Some((s, a, r)) = pending_city.take() {
            city.learn(s, a, r, Some(city_state));
        }
        // The city decides only when it has something to send and is allowed to send it.
        let city_acts = seen.is_some() && (zone == IN || rules.may_send_outside_range);
        let city_action = if city_acts {
            city.act(city_state)
        } else {
            city::NONE
        };
        let (tx, received) = match (city_action, seen) {
            (_, None) | (city::NONE, _) => (0, None),
            (city::NEAREST, Some(d)) => (1, Some(d)),
            (_, Some(d)) => (env.city_count(), Some(d)),
        };
        let full = if measure && zone == IN {
            env.city_count()
        } else {
            0
        };
        // 3. the vehicle acts
        let known = match (onboard, received) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, None) => a,
            (None, b) => b,
        };
        let state = vehicle::state(known.map(|d| d as f64), rules.near, rules.far);
        if let Some((s, a, r)) = pending_vehicle.take() {
            vehicle.learn(s, a, r, Some(state));
        }
        let action = vehicle.act(state);
        // 4–6. move, judge, pedestrians move
        let step = env.t;
        let position = env.pos;
        let out = env.step(rules.speeds[action], known, measure);
        // 7. rewards
        let progress = rules.progress[action];
        let r_vehicle = progress
            + if out.true_violation {
                rules.vehicle_collision
            } else {
                0.0
            };
        let r_city = if out.true_violation {
            rules.city_collision
        } else {
            0.0
        } + if tx == 0 {
            rules.no_transmission
        } else {
            rules.per_object * tx as f64
        } + rules.progress_weight * progress;
        stats.steps += 1;
        stats.return_vehicle += r_vehicle;
        stats.return_city += r_city;
        stats.tx_objects += tx as u64;
        stats.tx_bytes += rules.message.bytes(tx) as u64;
        stats.full_bytes += rules.message.bytes(full) as u64;
        stats.full_objects += full as u64;
        stats.observed_violations += out.observed_violation as u32;
        stats.true_violations += out.true_violation as u32;
        stats.min_observed_distance =
            crate::metrics::min_option(stats.min_observed_distance, out.min_observed_distance);
        stats.min_true_distance =
            crate::metrics::min_option(stats.min_true_distance, out.min_true_distance);
        on_step(&StepRecord {
            step,
            position,
            speed: out.moved,
            state,
            action,
            city_state,
            city_action,
            in_city_range: zone == IN,
            tx_objects: tx,
            full_objects: full,
            min_observed_distance: out.min_observed_distance,
            min_true_distance: out.min_true_distance,
            observed_violation: out.observed_violation,
            true_violation: out.true_violation,
            reward_vehicle: r_vehicle,
            reward_city: r_city,
        });
        if out.terminated {
            vehicle.learn(state, action, r_vehicle, None);
            if city_acts {
                city.learn(city_state, city_action, r_city, None);
            }
            stats.arrived = true;
            break;
        }
        if out.truncated {
            // Truncation is not an end of the task: the last transition has no successor to
            // bootstrap from and is not learned.
            stats.truncated = true;
            break;
        }
        pending_vehicle = Some((state, action, r_vehicle));
        if city_acts {
            pending_city = Some((city_state, city_action, r_city));
        }
    }
    city.end_run();
    vehicle.end_run();
    stats
}
