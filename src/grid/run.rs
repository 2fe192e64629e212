//! The one loop that joins the semantic grid, the city and the vehicle (and learns, if asked).
//! The agents and the judge see only frames (see [`super::env`] for the step order).

use super::config::GridConfig;
use super::env::{GridEnv, IN};
use crate::agent::city::{self, CityStates};
use crate::agent::learning::Policy;
use crate::channel::Channel;
use crate::frame::{self, Detection, EgoState, SemanticFrame};
use crate::road::config::CityObjective;

/// Everything the loop needs from the config, resolved once.
#[derive(Clone, Debug)]
pub struct GridRules {
    /// Metres per step of idle, slow, fast.
    pub speeds: [f64; 3],
    progress: [f64; 3],
    near: f64,
    far: f64,
    d_min: f64,
    standing_is_safe: bool,
    vehicle_collision: f64,
    city_collision: f64,
    no_transmission: f64,
    per_object: f64,
    progress_weight: f64,
    may_send_outside_range: bool,
    /// Free-space reports are on.
    pub free_space: bool,
    /// Message sizes.
    pub message: crate::message::MessageConfig,
    /// Seconds per step (the channel's clock: step `t` is at `t · step_seconds`).
    pub step_seconds: f64,
    /// The city's state space.
    pub city_states: CityStates,
}

impl GridRules {
    /// Resolves the rules of a (validated) config.
    pub fn new(cfg: &GridConfig) -> Self {
        let v = &cfg.vehicle;
        let c = &cfg.city.rewards;
        GridRules {
            speeds: [0.0, v.slow_speed, v.fast_speed],
            progress: [v.rewards.idle, v.rewards.slow, v.rewards.fast],
            near: v.near,
            far: v.far,
            d_min: cfg.road.d_min,
            standing_is_safe: cfg.road.standing_is_safe,
            vehicle_collision: v.rewards.collision,
            city_collision: c.collision,
            no_transmission: c.no_transmission,
            per_object: c.per_object,
            progress_weight: match cfg.city.objective {
                CityObjective::Team => c.vehicle_progress_weight,
                CityObjective::Table3 => 0.0,
            },
            may_send_outside_range: cfg.city.may_send_outside_range,
            free_space: cfg.city.free_space_reports,
            message: cfg.message.clone(),
            step_seconds: cfg.road.step_seconds,
            city_states: CityStates::new(cfg.city.buckets.clone()),
        }
    }

    /// Does the city decide this step? Only when it sees a pedestrian ahead and may send.
    #[inline]
    pub fn city_acts(&self, zone: usize, nearest_seen: Option<f64>) -> bool {
        if self.free_space && zone == IN {
            return true; // with nobody to report it may still report free space
        }
        nearest_seen.is_some() && (zone == IN || self.may_send_outside_range)
    }

    /// Adds a free-space report up to `clear_until` to `message` when they are on and apply
    /// (see [`frame::add_free_space`]); returns the number added (0 or 1).
    #[inline]
    pub fn free_space(
        &self,
        seen: &SemanticFrame,
        action: usize,
        clear_until: f64,
        message: &mut Vec<Detection>,
    ) -> u32 {
        (self.free_space && frame::add_free_space(seen, action, clear_until, message)) as u32
    }

    /// Judges a move of `speed` metres (step order item 4): against the known pedestrians
    /// (`known`: onboard ∪ received) and against every pedestrian (`truth`).
    #[inline]
    pub fn judge(
        &self,
        ev: &EgoState,
        known: &[&[Detection]],
        truth: &[Detection],
        speed: f64,
    ) -> Judgement {
        let min_observed = frame::min_judged(ev, known, speed);
        let min_true = frame::min_judged(ev, &[truth], speed);
        let judged = !(self.standing_is_safe && speed == 0.0);
        let below = |d: Option<f64>| matches!(d, Some(d) if d < self.d_min);
        let observed_violation = judged && below(min_observed);
        Judgement {
            min_observed,
            min_true,
            observed_violation,
            true_violation: judged && below(min_true),
            unavoidable: observed_violation
                && self.speeds.iter().all(|&v| {
                    !(self.standing_is_safe && v == 0.0) && below(frame::min_judged(ev, known, v))
                }),
        }
    }

    /// The vehicle's and the city's reward for a step (Tables 4 and 5, team return).
    #[inline]
    pub fn rewards(&self, action: usize, true_violation: bool, tx: u32) -> (f64, f64) {
        let progress = self.progress[action];
        let r_vehicle = progress
            + if true_violation {
                self.vehicle_collision
            } else {
                0.0
            };
        let r_city = if true_violation {
            self.city_collision
        } else {
            0.0
        } + if tx == 0 {
            self.no_transmission
        } else {
            self.per_object * tx as f64
        } + self.progress_weight * progress;
        (r_vehicle, r_city)
    }

    /// The vehicle's Table 1 state over what it knows.
    #[inline]
    pub fn vehicle_state(&self, onboard: &SemanticFrame, received: &[Detection]) -> usize {
        frame::vehicle_state(
            &onboard.ev,
            &[&onboard.objects, received],
            self.near,
            self.far,
        )
    }
}

/// How a step is judged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judgement {
    /// Smallest judged distance to a known pedestrian ahead (m).
    pub min_observed: Option<f64>,
    /// Smallest judged distance to any pedestrian ahead (m).
    pub min_true: Option<f64>,
    /// A known pedestrian ahead was judged closer than D_min.
    pub observed_violation: bool,
    /// Any pedestrian ahead was judged closer than D_min.
    pub true_violation: bool,
    /// An observed violation that no speed would have avoided.
    pub unavoidable: bool,
}

/// One step, as the trace records it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridStep {
    /// Step index, from 0.
    pub step: u32,
    /// The EV's `s` when it decided (m).
    pub position: f64,
    /// Metres moved this step.
    pub speed: f64,
    /// Vehicle state index.
    pub state: usize,
    /// Vehicle action index.
    pub action: usize,
    /// City state index.
    pub city_state: usize,
    /// City action index.
    pub city_action: usize,
    /// The EV was inside the cameras' range.
    pub in_city_range: bool,
    /// Pedestrians the city sent.
    pub tx_objects: u32,
    /// Pedestrians full transmission would send (those seen ahead, while in range).
    pub full_objects: u32,
    /// Free-space reports the city sent (0 or 1).
    pub free_space: u32,
    /// Reports the channel delivered to the EV this step.
    pub rx_objects: u32,
    /// Reports found lost this step (never to reach the EV).
    pub lost_objects: u32,
    /// Pedestrians the cameras see.
    pub pedestrians_in_range: u32,
    /// Smallest judged distance to a known pedestrian ahead (m).
    pub min_observed_distance: Option<f64>,
    /// Smallest judged distance to any pedestrian ahead (m).
    pub min_true_distance: Option<f64>,
    /// A known pedestrian ahead was judged closer than D_min.
    pub observed_violation: bool,
    /// Any pedestrian ahead was judged closer than D_min.
    pub true_violation: bool,
    /// An observed violation that no speed would have avoided this step.
    pub unavoidable: bool,
    /// Vehicle reward.
    pub reward_vehicle: f64,
    /// City reward.
    pub reward_city: f64,
}

/// Totals of one run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GridStats {
    /// Steps taken.
    pub steps: u32,
    /// The EV reached B.
    pub arrived: bool,
    /// The run hit the step cap.
    pub truncated: bool,
    /// Sum of vehicle rewards.
    pub return_vehicle: f64,
    /// Sum of city rewards.
    pub return_city: f64,
    /// Pedestrians sent.
    pub tx_objects: u64,
    /// Pedestrians full transmission would have sent.
    pub full_objects: u64,
    /// Smallest judged distance to a known pedestrian.
    pub min_observed_distance: Option<f64>,
    /// Smallest judged distance to any pedestrian.
    pub min_true_distance: Option<f64>,
    /// Steps with an observed violation.
    pub observed_violations: u32,
    /// Steps with a true violation.
    pub true_violations: u32,
    /// Steps with an observed violation while the EV was in the cameras' range.
    pub observed_violations_in_range: u32,
    /// Steps with a true violation while the EV was in the cameras' range.
    pub true_violations_in_range: u32,
    /// Observed violations no speed would have avoided that step.
    pub unavoidable_violations: u32,
    /// Bytes of the city's messages.
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent.
    pub full_bytes: u64,
    /// Free-space reports the city sent.
    pub free_space_reports: u64,
    /// Reports the channel delivered to the EV.
    pub rx_objects: u64,
    /// Reports sent that never reached the EV.
    pub lost_objects: u64,
}

/// Reusable frame buffers of the loop (no allocation per step).
#[derive(Default)]
pub struct Frames {
    /// What the onboard sensor sees.
    pub onboard: SemanticFrame,
    /// What the cameras see.
    pub city: SemanticFrame,
    /// Every pedestrian (metrics only).
    pub truth: SemanticFrame,
    /// What the city sent.
    pub message: Vec<Detection>,
    /// What reached the EV through the channel this step (aged): what the vehicle acts on.
    pub received: Vec<Detection>,
}

/// Runs one episode from the environment's current (reset) state, with the city's messages
/// passing through `channel` (reset by the caller); `on_step` sees every step.
pub fn run_episode<C: Policy, V: Policy>(
    env: &mut GridEnv,
    rules: &GridRules,
    frames: &mut Frames,
    channel: &mut Channel,
    city: &mut C,
    vehicle: &mut V,
    mut on_step: impl FnMut(&GridStep, &Frames),
) -> GridStats {
    let mut stats = GridStats::default();
    let mut pending_city: Option<(usize, usize, f64)> = None;
    let mut pending_vehicle: Option<(usize, usize, f64)> = None;
    loop {
        // 1. observe
        let zone = env.zone();
        let in_range = zone == IN;
        let Frames {
            onboard,
            city: seen,
            truth,
            message,
            received,
        } = frames;
        env.observe(onboard, seen, truth);
        let ev = onboard.ev;
        let nearest_seen = frame::nearest_ahead(&ev, &seen.objects).map(|(_, d)| d);
        let city_state = rules.city_states.index(zone, nearest_seen);
        // 2. the city sends
        if let Some((s, a, r)) = pending_city.take() {
            city.learn(s, a, r, Some(city_state));
        }
        let city_acts = rules.city_acts(zone, nearest_seen);
        let city_action = if city_acts {
            city.act(city_state)
        } else {
            city::NONE
        };
        frame::city_message(seen, city_action, message);
        let free = rules.free_space(seen, city_action, env.config().city_range().1, message);
        let tx = message.len() as u32 - free;
        let full = if in_range {
            seen.objects.iter().filter(|o| frame::ahead(&ev, o)).count() as u32
        } else {
            0
        };
        // the channel: the EV gets what arrives this step, aged
        let now = env.t as f64 * rules.step_seconds;
        channel.send(now, message, &rules.message);
        let mut link = channel.deliver(now, received);
        link.rx_objects -= frame::free_space_count(received); // objects only, like tx
                                                              // 3. the vehicle acts
        let state = rules.vehicle_state(onboard, received);
        if let Some((s, a, r)) = pending_vehicle.take() {
            vehicle.learn(s, a, r, Some(state));
        }
        let action = vehicle.act(state);
        let speed = rules.speeds[action];
        // 4. judge the step from the frames
        let Judgement {
            min_observed,
            min_true,
            observed_violation,
            true_violation,
            unavoidable,
        } = rules.judge(&ev, &[&onboard.objects, received], &truth.objects, speed);
        let pedestrians_in_range = env.pedestrians_in_range();
        // 5–6. the EV moves, the pedestrians walk and appear
        let step = env.t;
        let position = env.s;
        let out = env.step(speed);
        // 7. rewards
        let (r_vehicle, r_city) = rules.rewards(action, true_violation, tx + free); // a free-space report is a report too
        stats.steps += 1;
        stats.return_vehicle += r_vehicle;
        stats.return_city += r_city;
        stats.tx_objects += tx as u64;
        stats.tx_bytes += rules.message.bytes_with(tx, free) as u64;
        stats.free_space_reports += free as u64;
        stats.full_bytes += rules.message.bytes(full) as u64;
        stats.full_objects += full as u64;
        stats.rx_objects += link.rx_objects as u64;
        stats.lost_objects += link.lost_objects as u64;
        stats.observed_violations += observed_violation as u32;
        stats.true_violations += true_violation as u32;
        stats.observed_violations_in_range += (observed_violation && in_range) as u32;
        stats.true_violations_in_range += (true_violation && in_range) as u32;
        stats.unavoidable_violations += unavoidable as u32;
        stats.min_observed_distance =
            crate::metrics::min_option(stats.min_observed_distance, min_observed);
        stats.min_true_distance = crate::metrics::min_option(stats.min_true_distance, min_true);
        on_step(
            &GridStep {
                step,
                position,
                speed: out.moved,
                state,
                action,
                city_state,
                city_action,
                in_city_range: in_range,
                tx_objects: tx,
                full_objects: full,
                free_space: free,
                rx_objects: link.rx_objects,
                lost_objects: link.lost_objects,
                pedestrians_in_range,
                min_observed_distance: min_observed,
                min_true_distance: min_true,
                observed_violation,
                true_violation,
                unavoidable,
                reward_vehicle: r_vehicle,
                reward_city: r_city,
            },
            frames,
        );
        if out.terminated {
            vehicle.learn(state, action, r_vehicle, None);
            if city_acts {
                city.learn(city_state, city_action, r_city, None);
            }
            stats.arrived = true;
            break;
        }
        if out.truncated {
            // Not an end of the task: the last transition has no successor and is not learned.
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
