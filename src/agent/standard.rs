//! Standard city baselines for the SUMO co-simulation: what a city would send without learning.
//!
//! - [`CpmCity`]: the object-inclusion rules of ETSI collective perception (TS 103 324) as a
//!   city policy. Generation is checked at every multiple of `check_period_s` (100 ms); a
//!   person (pedestrian or bystander) is included if it was not sent in the last
//!   `person_interval_s` (500 ms), and then every person seen is included with it (ETSI TR 103
//!   562's rule for persons and animals, "to reduce the CPM generation frequency"; as
//!   AutowareV2X's `cpm_application.cpp` implements it); any
//!   other object if it moved more than `position_m` (4 m), changed speed by more than
//!   `speed_mps` (0.5 m/s) or heading by more than `heading_deg` (4°) since it was last sent,
//!   or `max_interval_s` (1 s) has passed; an object never sent before is always included. At
//!   most one message per check period; nothing to include, no message.
//! - [`PeriodicCity`]: every object the cameras see, broadcast at `rate_hz` (10 Hz).
//! - [`EffectiveCity`] (`--policy effective`): the paper's optimal city made memoryful, a
//!   goal-oriented baseline rather than a standard. It models the vehicle's receiver exactly
//!   (a [`Receiver`] of the vehicle's own config, fed what the city sent: the vehicle's tracks
//!   and their ages) and sends only when the vehicle's Table 1 state under what it holds
//!   differs from its state under what the cameras see, now or (tracking receiver) at the end
//!   of the next check period with every person and track moved at its current velocity (the
//!   EV where it is); then it sends persons until both states agree, greedily: the first
//!   that makes them agree with those already chosen, else the nearest hazard ahead (the
//!   candidates: the hazards ahead, nearest first, then the persons the vehicle still tracks
//!   as hazards that no longer are, whose report corrects the track). It checks
//!   every `check_period_s` (0.1 s, as CPM). What it cannot model: the vehicle's onboard
//!   sensor (its detections are true positions, so they only bring the vehicle nearer to the
//!   truth) and the channel (it assumes what it sends arrives at once: under loss or latency
//!   its model is optimistic).
//!
//! Both send *every* object the cameras see, not only those ahead of the EV: in SUMO every
//! person a camera detects, hazard or bystander ([`ObjectClass::Bystander`]), as the `full`
//! baseline does. ETSI collective perception shares the perceived objects themselves; which of
//! them matter is the receiver's business (TS 103 324's inclusion rules look at an object's age
//! and motion, never at its relevance to one vehicle), so a standard city has no hazard rule.
//!
//! Both are decided on the simulation's clock, one call per simulation step, so a step longer
//! than the rule's period makes every step a check (CPM) or a broadcast (periodic): with SUMO's
//! default 1 s step, CPM sends every pedestrian seen at every step and periodic sends every
//! step. Not modelled: ETSI's "include the objects due at the next generation too" rule, the
//! free-space and sensor-information containers, and message segmentation.

use crate::domain::VehicleState;
use crate::frame::{self, Detection, EgoState, ObjectClass};
use crate::receiver::{Receiver, ReceiverConfig};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Slack (s) on time comparisons, so `0.1 + 0.4` counts as 0.5 s.
const EPS: f64 = 1e-6;

/// Below this speed (m/s) an object has no heading and the heading trigger is not applied.
const STILL_MPS: f64 = 0.1;

/// The ETSI CPM rules (defaults: TS 103 324's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CpmConfig {
    /// Generation check period (s; default 0.1): at most one message per period.
    pub check_period_s: f64,
    /// A pedestrian is re-sent once this long (s; default 0.5) has passed since it was sent.
    pub person_interval_s: f64,
    /// Other objects: position change that triggers inclusion (m; default 4).
    pub position_m: f64,
    /// Other objects: speed change that triggers inclusion (m/s; default 0.5).
    pub speed_mps: f64,
    /// Other objects: heading change that triggers inclusion (degrees; default 4).
    pub heading_deg: f64,
    /// Other objects: included at least this often (s; default 1).
    pub max_interval_s: f64,
    /// Redundancy mitigation (all off by default).
    pub redundancy: RedundancyConfig,
}

/// ETSI TR 103 562's redundancy-mitigation rules as Artery's `RedundancyMitigationRule`s
/// implement them (`[standard.cpm.redundancy]`), all off by default. Each drops an object that
/// the generation rules chose from the message when the CPMs "received" within `window_s`
/// already carry it. goalcom's city is the only station that sends CPMs (its cameras are one
/// station), so the CPMs it has received are its own: the rules are read against its own
/// messages.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RedundancyConfig {
    /// The window of the frequency and distance rules (s; default 1, Artery's 1000 ms).
    pub window_s: f64,
    /// Frequency: an object included in more than this many messages within the window is
    /// left out (0: off; Artery's default 5).
    pub frequency: u32,
    /// Distance: an object a station within this many metres of the city reported within the
    /// window is left out (0: off; Artery's default 10). The city itself is such a station:
    /// on, every object goes at most once per window.
    pub distance_m: f64,
    /// Dynamics: an object whose position (m) and speed (m/s) differ from its last report by
    /// at most these is left out (off unless both are positive; Artery's 4 m and 0.5 m/s).
    pub dynamics: (f64, f64),
    /// Self-announcement: an object that announces itself (a connected vehicle's CAM) is left
    /// out. goalcom's cameras report persons, who announce nothing, so it changes nothing in
    /// SUMO; on the grid it leaves out vehicles.
    pub self_announcement: bool,
}

impl Default for RedundancyConfig {
    fn default() -> Self {
        RedundancyConfig {
            window_s: 1.0,
            frequency: 0,
            distance_m: 0.0,
            dynamics: (0.0, 0.0),
            self_announcement: false,
        }
    }
}

impl RedundancyConfig {
    /// Does a rule drop `o` (speed `speed` m/s) at `now`, given the times of its earlier
    /// inclusions and its last report?
    fn drops(&self, now: f64, o: &Detection, speed: f64, (times, last): (&[f64], &Sent)) -> bool {
        let recent = times
            .iter()
            .filter(|&&t| now - t <= self.window_s + EPS)
            .count();
        let (dp, dv) = self.dynamics;
        (self.frequency > 0 && recent > self.frequency as usize)
            || (self.distance_m > 0.0 && recent > 0)
            || (dp > 0.0
                && dv > 0.0
                && (o.s - last.s).hypot(o.d - last.d) <= dp
                && (speed - last.speed).abs() <= dv)
            || (self.self_announcement && o.class == ObjectClass::Vehicle)
    }
}

impl Default for CpmConfig {
    fn default() -> Self {
        CpmConfig {
            check_period_s: 0.1,
            person_interval_s: 0.5,
            position_m: 4.0,
            speed_mps: 0.5,
            heading_deg: 4.0,
            max_interval_s: 1.0,
            redundancy: RedundancyConfig::default(),
        }
    }
}

/// Periodic broadcast of everything seen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PeriodicConfig {
    /// Broadcast rate (Hz; default 10). With steps longer than 1/rate it sends every step.
    pub rate_hz: f64,
}

impl Default for PeriodicConfig {
    fn default() -> Self {
        PeriodicConfig { rate_hz: 10.0 }
    }
}

/// The goal-oriented city with a model of the vehicle's receiver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EffectiveConfig {
    /// Decision period (s; default 0.1): at most one message per period, and how far ahead
    /// the vehicle's picture must still be right.
    pub check_period_s: f64,
}

impl Default for EffectiveConfig {
    fn default() -> Self {
        EffectiveConfig {
            check_period_s: 0.1,
        }
    }
}

/// The parameters of the standard city baselines (and of `effective`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StandardCityConfig {
    /// `cpm`.
    pub cpm: CpmConfig,
    /// `periodic`.
    pub periodic: PeriodicConfig,
    /// `effective`.
    pub effective: EffectiveConfig,
}

/// What CPM remembers of an object when it last sent it.
#[derive(Clone, Copy, Debug)]
struct Sent {
    time: f64,
    s: f64,
    d: f64,
    speed: f64,
    heading: f64,
}

/// The ETSI CPM city.
#[derive(Clone, Debug)]
pub struct CpmCity {
    cfg: CpmConfig,
    /// Seconds per velocity unit of the detections (velocities are metres per this many s).
    velocity_step_s: f64,
    /// Index of the check period of the last check.
    last_check: Option<i64>,
    sent: HashMap<u64, Sent>,
    /// The times each object was included (redundancy mitigation), within the window.
    included: HashMap<u64, Vec<f64>>,
}

/// Speed (m/s) and heading (radians) of a detection.
fn motion(o: &Detection, velocity_step_s: f64) -> (f64, f64) {
    let (vs, vd) = (o.v_s / velocity_step_s, o.v_d / velocity_step_s);
    (vs.hypot(vd), vd.atan2(vs))
}

impl CpmCity {
    /// A CPM city whose detections carry velocities in metres per `velocity_step_s` seconds.
    pub fn new(cfg: &CpmConfig, velocity_step_s: f64) -> Self {
        CpmCity {
            cfg: cfg.clone(),
            velocity_step_s,
            last_check: None,
            sent: HashMap::new(),
            included: HashMap::new(),
        }
    }

    /// The objects of `seen` to send at time `now_s` (empty: no message).
    pub fn decide(&mut self, now_s: f64, seen: &[Detection]) -> Vec<Detection> {
        let period = ((now_s / self.cfg.check_period_s) + EPS).floor() as i64;
        if self.last_check.is_some_and(|p| p >= period) {
            return Vec::new(); // not a check: already checked in this period
        }
        self.last_check = Some(period);
        let c = &self.cfg;
        let person =
            |o: &Detection| matches!(o.class, ObjectClass::Pedestrian | ObjectClass::Bystander);
        // One person due: every person seen goes with it.
        let persons_due = seen.iter().filter(|o| person(o)).any(|o| {
            self.sent
                .get(&o.id)
                .is_some_and(|p| now_s - p.time + EPS >= c.person_interval_s)
        });
        let mut out = Vec::new();
        for o in seen {
            let (speed, heading) = motion(o, self.velocity_step_s);
            let include = match self.sent.get(&o.id) {
                None => true,
                Some(p) => {
                    let elapsed = now_s - p.time + EPS;
                    match o.class {
                        ObjectClass::Pedestrian | ObjectClass::Bystander => persons_due,
                        // Cameras do not perceive free space as an object.
                        ObjectClass::FreeSpace => false,
                        ObjectClass::Vehicle => {
                            let turned = {
                                let mut a = (heading - p.heading).to_degrees().abs() % 360.0;
                                if a > 180.0 {
                                    a = 360.0 - a;
                                }
                                speed >= STILL_MPS && p.speed >= STILL_MPS && a > c.heading_deg
                            };
                            elapsed >= c.max_interval_s
                                || (o.s - p.s).hypot(o.d - p.d) > c.position_m
                                || (speed - p.speed).abs() > c.speed_mps
                                || turned
                        }
                    }
                }
            };
            let dropped = include
                && self.sent.get(&o.id).is_some_and(|last| {
                    let times = self.included.get(&o.id).map_or(&[][..], Vec::as_slice);
                    c.redundancy.drops(now_s, o, speed, (times, last))
                });
            if include && !dropped {
                let times = self.included.entry(o.id).or_default();
                times.retain(|&t| now_s - t <= c.redundancy.window_s + EPS);
                times.push(now_s);
                self.sent.insert(
                    o.id,
                    Sent {
                        time: now_s,
                        s: o.s,
                        d: o.d,
                        speed,
                        heading,
                    },
                );
                out.push(*o);
            }
        }
        out
    }
}

/// The periodic city.
#[derive(Clone, Debug)]
pub struct PeriodicCity {
    cfg: PeriodicConfig,
    last: Option<f64>,
}

impl PeriodicCity {
    /// A periodic city.
    pub fn new(cfg: &PeriodicConfig) -> Self {
        PeriodicCity {
            cfg: cfg.clone(),
            last: None,
        }
    }

    /// Every object of `seen` if at least 1/rate has passed since the last broadcast (empty: no
    /// message; an empty frame is not a broadcast).
    pub fn decide(&mut self, now_s: f64, seen: &[Detection]) -> Vec<Detection> {
        if seen.is_empty() {
            return Vec::new();
        }
        let due = self
            .last
            .is_none_or(|t| now_s - t + EPS >= 1.0 / self.cfg.rate_hz);
        if !due {
            return Vec::new();
        }
        self.last = Some(now_s);
        seen.to_vec()
    }
}

/// What the effective city needs of the vehicle: its Table 1 thresholds, its receiver and
/// the unit of the detections' velocities.
#[derive(Clone, Debug)]
pub struct VehicleModel {
    /// Table 1's `near` (m).
    pub near: f64,
    /// Table 1's `far` (m).
    pub far: f64,
    /// The vehicle's receiver.
    pub receiver: ReceiverConfig,
    /// Seconds per velocity unit of the detections.
    pub velocity_step_s: f64,
}

/// The vehicle's receiver as the city models it (exactly: it is deterministic given what was
/// delivered), fed what the city sent, and the question both goal-oriented cities ask of it:
/// does the vehicle's Table 1 state under what it holds agree with its state under the truth,
/// now and (tracking receiver) `ahead_s` later with every person and track moved at its
/// current velocity? [`EffectiveCity`] decides on it; the learned city's `stale` state
/// ([`crate::agent::city::CityStates`]) is its answer for an empty message.
#[derive(Clone, Debug)]
pub struct ReceiverModel {
    vehicle: VehicleModel,
    /// How far ahead (s) the picture must still be right.
    ahead_s: f64,
    model: Receiver,
}

impl ReceiverModel {
    /// A model of the receiver of `vehicle`, looking `ahead_s` seconds ahead.
    pub fn new(vehicle: &VehicleModel, ahead_s: f64) -> Self {
        ReceiverModel {
            model: Receiver::new(&vehicle.receiver, vehicle.velocity_step_s),
            vehicle: vehicle.clone(),
            ahead_s,
        }
    }

    /// Forgets the vehicle's picture (a new run).
    pub fn reset(&mut self) {
        self.model.reset();
    }

    fn state(&self, ev: &EgoState, known: &[Detection]) -> VehicleState {
        frame::vehicle_state(ev, &[known], self.vehicle.near, self.vehicle.far)
    }

    /// Does the vehicle's picture after it received `msg` at `now` give its state under
    /// `hazards` now, and (tracking) `ahead_s` later?
    pub fn agrees(
        &self,
        (now, ev): (f64, &EgoState),
        msg: &[Detection],
        hazards: &[Detection],
    ) -> bool {
        let mut m = self.model.clone();
        let (mut known, mut ages) = (Vec::new(), Vec::new());
        m.update(
            (now, ev),
            (msg, &vec![0.0; msg.len()]),
            &mut known,
            &mut ages,
        );
        if self.state(ev, &known) != self.state(ev, hazards) {
            return false;
        }
        if !self.vehicle.receiver.tracking {
            return true; // nothing is kept: the next check decides afresh
        }
        let later = self.ahead_s;
        m.update((now + later, ev), (&[], &[]), &mut known, &mut ages);
        let moved: Vec<Detection> = hazards
            .iter()
            .map(|&h| crate::channel::aged(h, later, self.vehicle.velocity_step_s))
            .collect();
        self.state(ev, &known) == self.state(ev, &moved)
    }

    /// Is the vehicle's picture stale at `now`: would it, with nothing sent, disagree with the
    /// truth (the pedestrians of `seen`, the city's frame for the vehicle at `ev`)?
    pub fn stale(&self, (now, ev): (f64, &EgoState), seen: &[Detection]) -> bool {
        !self.agrees((now, ev), &[], &hazards_of(seen))
    }

    /// What the vehicle holds at `now` if nothing is sent.
    fn held(&self, (now, ev): (f64, &EgoState)) -> Vec<Detection> {
        let mut m = self.model.clone();
        let (mut held, mut ages) = (Vec::new(), Vec::new());
        m.update((now, ev), (&[], &[]), &mut held, &mut ages);
        held
    }

    /// The vehicle received `msg` at `now` (at once, as the model assumes).
    pub fn receive(&mut self, (now, ev): (f64, &EgoState), msg: &[Detection]) {
        let (mut known, mut ages) = (Vec::new(), Vec::new());
        let zeros = vec![0.0; msg.len()];
        self.model
            .update((now, ev), (msg, &zeros), &mut known, &mut ages);
    }
}

/// The pedestrians (hazards) of a city frame.
fn hazards_of(seen: &[Detection]) -> Vec<Detection> {
    seen.iter()
        .filter(|o| o.class == ObjectClass::Pedestrian)
        .copied()
        .collect()
}

/// The effective city (module docs).
#[derive(Clone, Debug)]
pub struct EffectiveCity {
    cfg: EffectiveConfig,
    /// The vehicle's receiver as the city models it.
    model: ReceiverModel,
    /// Index of the check period of the last check.
    last_check: Option<i64>,
}

impl EffectiveCity {
    /// An effective city for a vehicle described by `vehicle`.
    pub fn new(cfg: &EffectiveConfig, vehicle: &VehicleModel) -> Self {
        EffectiveCity {
            cfg: cfg.clone(),
            model: ReceiverModel::new(vehicle, cfg.check_period_s),
            last_check: None,
        }
    }

    /// Forgets the vehicle's picture (a new run).
    pub fn reset(&mut self) {
        self.model.reset();
        self.last_check = None;
    }

    /// The objects of `seen` (the city's frame for the vehicle at `ev`) to send at `now`
    /// (empty: no message).
    pub fn decide(&mut self, now: f64, ev: &EgoState, seen: &[Detection]) -> Vec<Detection> {
        let period = ((now / self.cfg.check_period_s) + EPS).floor() as i64;
        if self.last_check.is_some_and(|p| p >= period) {
            return Vec::new();
        }
        self.last_check = Some(period);
        let hazards = hazards_of(seen);
        // What the vehicle holds as hazards if nothing is sent.
        let held = self.model.held((now, ev));
        let tracked = |o: &Detection| {
            held.iter()
                .any(|h| h.id == o.id && h.class == ObjectClass::Pedestrian)
        };
        // Candidates: the hazards ahead, nearest first; then the persons the vehicle still
        // holds as hazards that no longer are (a report corrects the track).
        let mut candidates: Vec<&Detection> = seen
            .iter()
            .filter(|o| frame::ahead(ev, o) || tracked(o))
            .collect();
        let key = |o: &Detection| (!frame::ahead(ev, o), frame::standstill_distance(ev, o));
        candidates.sort_by(|a, b| {
            let (x, y) = (key(a), key(b));
            x.0.cmp(&y.0).then(x.1.total_cmp(&y.1))
        });
        // Greedy: while the picture is wrong, the first candidate that makes it right with
        // what is already chosen, else the first candidate.
        let m = &self.model;
        let mut msg: Vec<Detection> = Vec::new();
        while !candidates.is_empty() && !m.agrees((now, ev), &msg, &hazards) {
            let fixes = candidates.iter().position(|o| {
                msg.push(**o);
                let ok = m.agrees((now, ev), &msg, &hazards);
                msg.pop();
                ok
            });
            msg.push(*candidates.remove(fixes.unwrap_or(0)));
        }
        self.model.receive((now, ev), &msg);
        msg
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::Sensor;

    fn obj(id: u64, class: ObjectClass, s: f64, v_s: f64) -> Detection {
        Detection {
            id,
            class,
            s,
            d: 0.0,
            v_s,
            v_d: 0.0,
            sensor: Sensor::Camera(0),
            confidence: 1.0,
        }
    }

    fn person(id: u64) -> Detection {
        obj(id, ObjectClass::Pedestrian, 10.0, 0.1)
    }

    /// Steps of `dt` from 0 to `end` (exclusive), as SUMO labels them.
    fn times(dt: f64, end: f64) -> Vec<f64> {
        (0..)
            .map(|k| k as f64 * dt)
            .take_while(|t| *t < end - EPS)
            .collect()
    }

    #[test]
    fn defaults_are_documented_and_typos_rejected() {
        let c = StandardCityConfig::default();
        assert_eq!(c.cpm.check_period_s, 0.1);
        assert_eq!(c.cpm.person_interval_s, 0.5);
        assert_eq!(c.cpm.position_m, 4.0);
        assert_eq!(c.cpm.speed_mps, 0.5);
        assert_eq!(c.cpm.heading_deg, 4.0);
        assert_eq!(c.cpm.max_interval_s, 1.0);
        assert_eq!(c.periodic.rate_hz, 10.0);
        assert!(
            serde_json::from_str::<StandardCityConfig>(r#"{"cpm":{"check_periods":1}}"#).is_err()
        );
        let part: StandardCityConfig =
            serde_json::from_str(r#"{"periodic":{"rate_hz":5}}"#).unwrap();
        assert_eq!(part.periodic.rate_hz, 5.0);
        assert_eq!(part.cpm, CpmConfig::default());
    }

    #[test]
    fn a_person_is_resent_only_after_half_a_second() {
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        let sent: Vec<f64> = times(0.1, 2.05)
            .into_iter()
            .filter(|&t| !c.decide(t, &[person(7)]).is_empty())
            .collect();
        let want = [0.0, 0.5, 1.0, 1.5, 2.0];
        assert_eq!(sent.len(), want.len(), "{sent:?}");
        for (a, b) in sent.iter().zip(want) {
            assert!((a - b).abs() < 1e-9, "{sent:?}");
        }
    }

    #[test]
    fn one_person_due_takes_every_person_seen_with_it() {
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        let sent = |c: &mut CpmCity, t: f64, seen: &[Detection]| -> Vec<u64> {
            c.decide(t, seen).iter().map(|o| o.id).collect()
        };
        let by = obj(2, ObjectClass::Bystander, 20.0, 0.0);
        let car = obj(3, ObjectClass::Vehicle, 30.0, 1.0);
        assert_eq!(sent(&mut c, 0.0, &[person(1)]), [1]);
        // New objects go at once, alone.
        assert_eq!(sent(&mut c, 0.2, &[person(1), by, car]), [2, 3]);
        assert!(sent(&mut c, 0.3, &[person(1), by, car]).is_empty());
        // 1 is due at 0.5 s: the bystander (sent 0.3 s ago) goes with it, the car does not.
        assert_eq!(sent(&mut c, 0.5, &[person(1), by, car]), [1, 2]);
        assert!(sent(&mut c, 0.7, &[person(1), by, car]).is_empty());
        assert_eq!(sent(&mut c, 1.0, &[person(1), by]), [1, 2]);
    }

    #[test]
    fn at_most_one_message_per_check_period() {
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        // 10 ms steps, a new person every step: only one message per 100 ms.
        let mut messages = Vec::new();
        for (k, t) in times(0.01, 1.0).into_iter().enumerate() {
            let seen: Vec<Detection> = (0..=k as u64).map(person).collect();
            if !c.decide(t, &seen).is_empty() {
                messages.push(t);
            }
        }
        assert_eq!(messages.len(), 10, "{messages:?}");
        for w in messages.windows(2) {
            assert!(w[1] - w[0] >= 0.1 - 1e-9, "{messages:?}");
        }
        // Steps longer than the period: every step is a check.
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        for t in times(1.0, 5.0) {
            assert_eq!(c.decide(t, &[person(1), person(2)]).len(), 2, "t = {t}");
        }
    }

    #[test]
    fn nothing_to_send_is_no_message() {
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        assert!(c.decide(0.0, &[]).is_empty());
        assert_eq!(c.decide(0.1, &[person(1)]).len(), 1);
        assert!(c.decide(0.2, &[person(1)]).is_empty());
        let mut p = PeriodicCity::new(&PeriodicConfig::default());
        assert!(p.decide(0.0, &[]).is_empty());
        assert_eq!(p.decide(0.1, &[person(1)]).len(), 1);
    }

    #[test]
    fn vehicles_follow_the_dynamics_triggers() {
        let mut c = CpmCity::new(&CpmConfig::default(), 1.0);
        let car = |s: f64, v: f64| obj(3, ObjectClass::Vehicle, s, v);
        assert_eq!(c.decide(0.0, &[car(0.0, 2.0)]).len(), 1);
        assert!(c.decide(0.1, &[car(0.2, 2.0)]).is_empty());
        assert_eq!(c.decide(0.2, &[car(4.5, 2.0)]).len(), 1, "moved > 4 m");
        assert_eq!(
            c.decide(0.3, &[car(4.6, 2.6)]).len(),
            1,
            "speed change > 0.5"
        );
        let mut turned = car(4.7, 2.6);
        turned.v_d = 2.6 * 5f64.to_radians().tan();
        assert_eq!(c.decide(0.4, &[turned]).len(), 1, "heading change > 4°");
        assert!(c.decide(0.5, &[turned]).is_empty());
        assert_eq!(c.decide(1.4, &[turned]).len(), 1, "1 s elapsed");
    }

    #[test]
    fn periodic_sends_everything_at_its_rate() {
        let mut p = PeriodicCity::new(&PeriodicConfig { rate_hz: 2.0 });
        let seen = [person(1), person(2), person(3)];
        let sent: Vec<f64> = times(0.1, 2.05)
            .into_iter()
            .filter(|&t| {
                let m = p.decide(t, &seen);
                assert!(m.is_empty() || m.len() == 3);
                !m.is_empty()
            })
            .collect();
        assert_eq!(sent.len(), 5, "{sent:?}");
        // 10 Hz with 1 s steps: every step.
        let mut p = PeriodicCity::new(&PeriodicConfig::default());
        assert!(times(1.0, 5.0)
            .into_iter()
            .all(|t| p.decide(t, &seen).len() == 3));
    }

    fn effective(tracking: bool) -> EffectiveCity {
        let receiver = ReceiverConfig {
            tracking,
            ..ReceiverConfig::default()
        };
        let vehicle = VehicleModel {
            near: 4.0,
            far: 8.0,
            receiver,
            velocity_step_s: 1.0,
        };
        EffectiveCity::new(&EffectiveConfig::default(), &vehicle)
    }

    fn ids(msg: &[Detection]) -> Vec<u64> {
        msg.iter().map(|o| o.id).collect()
    }

    #[test]
    fn effective_sends_only_what_changes_the_vehicles_state() {
        let ev = EgoState::default();
        let mut c = effective(true);
        // A standing person 20 m ahead (S3) and one 30 m ahead: the nearest alone gives S3.
        let (a, b) = (
            obj(1, ObjectClass::Pedestrian, 20.0, 0.0),
            obj(2, ObjectClass::Pedestrian, 30.0, 0.0),
        );
        assert_eq!(ids(&c.decide(0.0, &ev, &[a, b])), [1]);
        // Tracked and still right: nothing, check after check.
        for t in [0.1, 0.2, 0.3] {
            assert!(c.decide(t, &ev, &[a, b]).is_empty(), "t = {t}");
        }
        // b steps up to 3 m (S1): only b goes.
        let near = obj(2, ObjectClass::Pedestrian, 3.0, 0.0);
        assert_eq!(ids(&c.decide(0.4, &ev, &[a, near])), [2]);
        // b leaves the corridor (a bystander now) while the vehicle still tracks it at 3 m:
        // its report corrects the track.
        let gone = obj(2, ObjectClass::Bystander, 3.0, 0.0);
        assert_eq!(ids(&c.decide(0.5, &ev, &[a, gone])), [2]);
        assert!(c.decide(0.6, &ev, &[a, gone]).is_empty());
        // At most one decision per check period.
        assert!(c.decide(0.65, &ev, &[a, near]).is_empty());
        // A new run forgets the vehicle's picture.
        c.reset();
        assert_eq!(ids(&c.decide(0.0, &ev, &[a, b])), [1]);
    }

    #[test]
    fn effective_looks_one_check_period_ahead() {
        let ev = EgoState::default();
        // 8.5 m ahead, standing: S3 (far = 8). The vehicle's track is drawn 1.5 m/s × age
        // nearer (receiver.walk_speed_mps), so at age 0.4 s it reads 7.9 m: S2. The city sends
        // again at 0.3 s, when the track would be wrong by the next check.
        let p = obj(1, ObjectClass::Pedestrian, 8.5, 0.0);
        let mut c = effective(true);
        let sent: Vec<f64> = times(0.1, 0.75)
            .into_iter()
            .filter(|&t| !c.decide(t, &ev, &[p]).is_empty())
            .collect();
        assert_eq!(sent.len(), 3, "{sent:?}");
        for (t, want) in sent.iter().zip([0.0, 0.3, 0.6]) {
            assert!((t - want).abs() < 1e-9, "{sent:?}");
        }
        // Memoryless: the vehicle holds nothing, so the nearest goes at every check.
        let mut m = effective(false);
        assert!(times(0.1, 0.5)
            .into_iter()
            .all(|t| ids(&m.decide(t, &ev, &[p])) == [1]));
        assert!(
            m.decide(0.5, &ev, &[]).is_empty(),
            "nothing seen: S0 either way"
        );
    }

    #[test]
    fn a_picture_is_stale_until_what_changes_the_state_is_received() {
        let ev = EgoState::default();
        let vehicle = |tracking| VehicleModel {
            near: 4.0,
            far: 8.0,
            receiver: ReceiverConfig {
                tracking,
                ..ReceiverConfig::default()
            },
            velocity_step_s: 1.0,
        };
        let mut m = ReceiverModel::new(&vehicle(true), 0.1);
        let p = obj(1, ObjectClass::Pedestrian, 20.0, 0.0);
        // Nobody seen, nothing held: S0 either way, fresh.
        assert!(!m.stale((0.0, &ev), &[]));
        // A hazard the vehicle has not received: stale (S0 against S3), until it is sent.
        assert!(m.stale((0.0, &ev), &[p]));
        m.receive((0.0, &ev), &[p]);
        assert!(!m.stale((0.1, &ev), &[p]));
        // It steps up to 3 m (S1) while the vehicle tracks it at 20 m (S3): stale again.
        let near = obj(1, ObjectClass::Pedestrian, 3.0, 0.0);
        assert!(m.stale((0.2, &ev), &[near]));
        // It leaves the corridor (a bystander): the track still says S3 against S0.
        let gone = obj(1, ObjectClass::Bystander, 20.0, 0.0);
        assert!(m.stale((0.2, &ev), &[gone]));
        m.receive((0.2, &ev), &[gone]);
        assert!(!m.stale((0.3, &ev), &[gone]));
        // A standing person at 8.5 m (S3) whose track is drawn 1.5 m/s × age nearer: fresh
        // when received, stale once the track would read S2 within the look-ahead.
        let edge = obj(2, ObjectClass::Pedestrian, 8.5, 0.0);
        m.receive((1.0, &ev), &[edge]);
        assert!(!m.stale((1.1, &ev), &[edge]));
        assert!(m.stale((1.3, &ev), &[edge]));
        // A new run forgets the picture.
        m.reset();
        assert!(m.stale((0.0, &ev), &[p]));
        // Memoryless: nothing is held, so any hazard is stale at every step.
        let mut mem = ReceiverModel::new(&vehicle(false), 0.1);
        mem.receive((0.0, &ev), &[p]);
        assert!(mem.stale((0.1, &ev), &[p]));
    }

    fn cpm_with(r: RedundancyConfig) -> CpmCity {
        let cfg = CpmConfig {
            redundancy: r,
            ..CpmConfig::default()
        };
        CpmCity::new(&cfg, 1.0)
    }

    /// The times (0.1 s checks up to `end`) at which person 7, standing, is sent.
    fn sent_times(c: &mut CpmCity, end: f64) -> Vec<f64> {
        times(0.1, end)
            .into_iter()
            .filter(|&t| !c.decide(t, &[person(7)]).is_empty())
            .collect()
    }

    fn near(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn redundancy_rules_leave_out_what_the_window_already_carries() {
        // Off by default: every 0.5 s.
        let off = sent_times(&mut cpm_with(RedundancyConfig::default()), 2.05);
        assert!(near(&off, &[0.0, 0.5, 1.0, 1.5, 2.0]), "{off:?}");
        // Distance (the city is within any distance of itself): once per 1 s window.
        let distance = RedundancyConfig {
            distance_m: 10.0,
            ..RedundancyConfig::default()
        };
        let d = sent_times(&mut cpm_with(distance), 2.55);
        assert!(near(&d, &[0.0, 1.1, 2.2]), "{d:?}");
        // Frequency: a third inclusion within the window is dropped (more than 1 before it).
        let frequency = RedundancyConfig {
            frequency: 1,
            ..RedundancyConfig::default()
        };
        let f = sent_times(&mut cpm_with(frequency), 2.05);
        assert!(near(&f, &[0.0, 0.5, 1.1, 1.6]), "{f:?}");
        // Dynamics: a person standing still is sent once.
        let dynamics = RedundancyConfig {
            dynamics: (4.0, 0.5),
            ..RedundancyConfig::default()
        };
        let mut c = cpm_with(dynamics);
        assert!(near(&sent_times(&mut c, 2.05), &[0.0]));
        // ... until it has moved more than 4 m.
        let moved = obj(7, ObjectClass::Pedestrian, 15.0, 0.1);
        assert_eq!(c.decide(2.5, &[moved]).len(), 1);
        // Self-announcement leaves out vehicles, never persons.
        let own = RedundancyConfig {
            self_announcement: true,
            ..RedundancyConfig::default()
        };
        let mut c = cpm_with(own);
        let car = obj(3, ObjectClass::Vehicle, 30.0, 1.0);
        assert_eq!(c.decide(0.0, &[car, person(1)]).len(), 2, "first sight");
        assert_eq!(ids(&c.decide(1.5, &[car, person(1)])), [1]);
    }
}
