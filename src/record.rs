//! What a run records: one [`StepRecord`] per step (with its [`Judgement`]), the run's
//! [`Totals`] folded from them by [`Totals::add`] (the only place that totals a run), and the
//! rows of the objects log ([`ObjectRow`]); a SUMO run's [`EndReason`] and its longest stand
//! ([`Stands`], [`StandReason`]). The pipeline produces them; `metrics` turns them
//! into trace and summary rows and `objects` builds the objects log, so they sit below all
//! three.

use crate::domain::{CityAction, VehicleAction, VehicleState};
use crate::receiver::AoiStep;
use serde::Serialize;

/// How a step is judged.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Judgement {
    /// Smallest judged distance to a known pedestrian ahead.
    pub min_observed: Option<f64>,
    /// Smallest judged distance to any pedestrian ahead (when measured).
    pub min_true: Option<f64>,
    /// A known pedestrian ahead was judged closer than D_min.
    pub observed_violation: bool,
    /// Any pedestrian ahead was judged closer than D_min.
    pub true_violation: bool,
    /// An observed violation that no speed would have avoided (frame worlds; None on the cell
    /// road, which does not judge it).
    pub unavoidable: Option<bool>,
    /// Frame worlds: the smallest distance between the EV's body and any person during the
    /// move (both at constant velocity; [`crate::metrics::severity::closest_approach`]).
    pub min_body_distance: Option<f64>,
    /// Frame worlds: `min_body_distance` fell below the close-pass threshold.
    pub close_pass: bool,
    /// Frame worlds: the smallest time-to-collision with any person at the step's start (s).
    pub min_ttc: Option<f64>,
    /// Frame worlds: conflicts (encounters with TTC below the threshold) that began this step.
    pub conflicts: u32,
    /// Frame worlds: the age of information of the hazards when the vehicle acted
    /// ([`crate::receiver`]).
    pub aoi: Option<AoiStep>,
    /// SUMO with `--vehicle-model`: the judge's class of a true violation (None: not
    /// classified; [`Unavoidable::No`] also for a step without one).
    pub true_unavoidable: Option<Unavoidable>,
}

/// Why a true violation could not have been avoided (SUMO's judge with `--vehicle-model`,
/// `crate::sumo::cosim`; docs/sumo.md): the trace's `unavoidable` column.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Unavoidable {
    /// No true violation, or one the EV could have avoided.
    #[default]
    No,
    /// The EV stood and SUMO reports that a person walked into it.
    StandingHit,
    /// No sensor (camera or onboard) saw the person in this step: nothing could be known.
    Unseen,
    /// The EV was on a keep-clear block (it may not stand there) that it entered while the
    /// person, at its velocity then, was not on course to come within D_min of it before the
    /// body had cleared the block: it appeared, started, stopped or turned afterwards.
    Unforeseen,
}

impl Unavoidable {
    /// Its name in the trace (empty for [`Unavoidable::No`]).
    pub fn name(self) -> &'static str {
        match self {
            Unavoidable::No => "",
            Unavoidable::StandingHit => "standing_hit",
            Unavoidable::Unseen => "unseen",
            Unavoidable::Unforeseen => "unforeseen",
        }
    }
}

/// One step, as every world records it (the trace's source).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRecord {
    /// Step index, from 0.
    pub step: u32,
    /// Trace time (s).
    pub time: f64,
    /// The EV's position when it decided.
    pub position: f64,
    /// Distance moved this step.
    pub speed: f64,
    /// Vehicle state.
    pub state: VehicleState,
    /// Vehicle action.
    pub action: VehicleAction,
    /// City state index.
    pub city_state: usize,
    /// City action.
    pub city_action: CityAction,
    /// The EV was in the city's range.
    pub in_city_range: bool,
    /// Pedestrians the city sent.
    pub tx_objects: u32,
    /// Objects full transmission would have sent (everything the city's sensors see).
    pub full_objects: u32,
    /// Bytes of the city's message.
    pub tx_bytes: u32,
    /// Bytes of full transmission's message.
    pub full_bytes: u32,
    /// Free-space reports sent (None where the world has none).
    pub free_space: Option<u32>,
    /// Objects delivered to the EV (None: no channel).
    pub rx_objects: Option<u32>,
    /// Objects found lost (None: no channel).
    pub lost_objects: Option<u32>,
    /// Pedestrians the city's sensors see (None on the cell road).
    pub pedestrians_in_range: Option<u32>,
    /// How the move was judged.
    pub judgement: Judgement,
    /// Vehicle reward.
    pub reward_vehicle: f64,
    /// City reward.
    pub reward_city: f64,
    /// SUMO: the index of the EV's lane on its edge when it decided (None in the other
    /// worlds; the trace's `lane`).
    pub lane: Option<u32>,
}

/// Totals of one run, folded from its step records.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Totals {
    /// Steps taken.
    pub steps: u32,
    /// The EV arrived.
    pub arrived: bool,
    /// The run hit the step cap.
    pub truncated: bool,
    /// Sum of vehicle rewards.
    pub return_vehicle: f64,
    /// Sum of city rewards.
    pub return_city: f64,
    /// Pedestrians sent.
    pub tx_objects: u64,
    /// Objects full transmission would have sent (everything the city's sensors saw).
    pub full_objects: u64,
    /// Bytes sent.
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent.
    pub full_bytes: u64,
    /// Smallest judged distance to a known pedestrian.
    pub min_observed_distance: Option<f64>,
    /// Smallest judged distance to any pedestrian.
    pub min_true_distance: Option<f64>,
    /// Steps with an observed violation.
    pub observed_violations: u32,
    /// Steps with a true violation.
    pub true_violations: u32,
    /// Frame worlds only: in-range and unavoidable counts, channel and free-space totals.
    pub extended: Option<Extended>,
}

/// The totals only frame worlds (grid, SUMO) have.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Extended {
    /// Steps with an observed violation while the EV was in the city's range.
    pub observed_violations_in_range: u32,
    /// Steps with a true violation while the EV was in the city's range.
    pub true_violations_in_range: u32,
    /// Observed violations no speed would have avoided.
    pub unavoidable_violations: u32,
    /// Objects delivered to the EV.
    pub rx_objects: u64,
    /// Objects sent that never reached the EV.
    pub lost_objects: u64,
    /// Free-space reports sent.
    pub free_space_reports: u64,
    /// Metres driven.
    pub distance_m: f64,
    /// Steps with a close pass (body-to-person distance below the threshold).
    pub close_passes: u32,
    /// Conflicts: encounters whose TTC fell below the threshold.
    pub conflicts: u32,
    /// The smallest TTC of the run (s).
    pub min_ttc: Option<f64>,
    /// The smallest body-to-person distance of the run (m).
    pub min_body_distance: Option<f64>,
    /// Age of information ([`crate::receiver`]): the sum of the known hazard samples' ages
    /// (s), their number, the unknown samples, the sum of the encounters' peaks (s) and the
    /// encounters.
    pub aoi: AoiStep,
    /// The steps were classified ([`Judgement::true_unavoidable`]).
    pub classified: bool,
    /// True violations classed unavoidable.
    pub true_unavoidable: u32,
    /// Those while the EV was in the city's range.
    pub true_unavoidable_in_range: u32,
}

impl Totals {
    /// Adds one step.
    #[inline(always)]
    pub fn add(&mut self, r: &StepRecord) {
        let j = &r.judgement;
        self.steps += 1;
        self.return_vehicle += r.reward_vehicle;
        self.return_city += r.reward_city;
        self.tx_objects += r.tx_objects as u64;
        self.tx_bytes += r.tx_bytes as u64;
        self.full_bytes += r.full_bytes as u64;
        self.full_objects += r.full_objects as u64;
        self.observed_violations += j.observed_violation as u32;
        self.true_violations += j.true_violation as u32;
        self.min_observed_distance = min_option(self.min_observed_distance, j.min_observed);
        self.min_true_distance = min_option(self.min_true_distance, j.min_true);
        if let Some(unavoidable) = j.unavoidable {
            let e = self.extended.get_or_insert_with(Extended::default);
            e.observed_violations_in_range += (j.observed_violation && r.in_city_range) as u32;
            e.true_violations_in_range += (j.true_violation && r.in_city_range) as u32;
            e.unavoidable_violations += unavoidable as u32;
            e.rx_objects += r.rx_objects.unwrap_or(0) as u64;
            e.lost_objects += r.lost_objects.unwrap_or(0) as u64;
            e.free_space_reports += r.free_space.unwrap_or(0) as u64;
            e.distance_m += r.speed;
            e.close_passes += j.close_pass as u32;
            e.conflicts += j.conflicts;
            e.min_ttc = min_option(e.min_ttc, j.min_ttc);
            e.min_body_distance = min_option(e.min_body_distance, j.min_body_distance);
            if let Some(a) = j.aoi {
                e.aoi.add(&a);
            }
            if let Some(u) = j.true_unavoidable {
                let counted = (j.true_violation && u != Unavoidable::No) as u32;
                e.classified = true;
                e.true_unavoidable += counted;
                e.true_unavoidable_in_range += counted * r.in_city_range as u32;
            }
        }
    }

    /// Totals of a whole trace.
    pub fn of(trace: &[StepRecord]) -> Totals {
        let mut t = Totals::default();
        for r in trace {
            t.add(r);
        }
        t
    }
}

/// Why a controlled vehicle's run in SUMO ended (the summary's `end_reason`,
/// docs/outputs.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EndReason {
    /// SUMO reported its arrival and never teleported it.
    Arrived,
    /// SUMO teleported it at least once (a jam, yielding or a wrong lane too long, a
    /// collision), whatever happened after: never an arrival.
    Teleported,
    /// It left the simulation without an arrival SUMO reported and without a teleport
    /// (SUMO removed it), before SUMO's end time.
    Truncated,
    /// It was still driving at SUMO's end time (the default until its run ends otherwise).
    #[default]
    EndTime,
}

impl EndReason {
    /// Its name in files: `arrived`, `teleported`, `truncated`, `end_time`.
    pub fn name(self) -> &'static str {
        match self {
            EndReason::Arrived => "arrived",
            EndReason::Teleported => "teleported",
            EndReason::Truncated => "truncated",
            EndReason::EndTime => "end_time",
        }
    }
}

/// What held a controlled vehicle at the start of a stand (the summary's
/// `longest_stand_reason`): the constraint of the controller that bound its speed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum StandReason {
    /// A person: SUMO's id of the hazard the vehicle yielded to or knew nearest ahead.
    Person(String),
    /// The stop line of a red or yellow signal.
    RedLight,
    /// The gap to the vehicle ahead (SUMO's minGap kept).
    Leader,
    /// A junction conflict area it keeps out of while another vehicle uses it.
    JunctionFoe,
    /// A lane change.
    LaneChange,
    /// Nothing of the controller's: the policy chose to stand with no person known.
    #[default]
    None,
}

impl std::fmt::Display for StandReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StandReason::Person(id) => write!(f, "person:{id}"),
            StandReason::RedLight => f.write_str("red_light"),
            StandReason::Leader => f.write_str("leader"),
            StandReason::JunctionFoe => f.write_str("junction_foe"),
            StandReason::LaneChange => f.write_str("lane_change"),
            StandReason::None => f.write_str("none"),
        }
    }
}

/// A run's stands: the running one and the longest (seconds at speed below
/// [`Stands::STILL`], and what held the vehicle at its first step).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stands {
    current: Option<(f64, StandReason)>,
    longest: Option<(f64, StandReason)>,
}

impl Stands {
    /// Below this speed (m/s) a vehicle stands.
    pub const STILL: f64 = 0.1;

    /// Adds a step of `seconds` at `speed` (m/s); `why` is asked only when a stand begins.
    pub fn add(&mut self, speed: f64, seconds: f64, why: impl FnOnce() -> StandReason) {
        if speed >= Self::STILL {
            self.current = None;
            return;
        }
        let (t, reason) = self.current.get_or_insert_with(|| (0.0, why()));
        *t += seconds;
        if self.longest.as_ref().is_none_or(|(l, _)| *t > *l) {
            self.longest = Some((*t, reason.clone()));
        }
    }

    /// The longest stand: its seconds and reason (0 s and `none` without one).
    pub fn longest(&self) -> (f64, StandReason) {
        self.longest.clone().unwrap_or_default()
    }
}

/// The smaller of two optional values (a missing one does not count).
pub fn min_option<T: PartialOrd + Copy>(a: Option<T>, b: Option<T>) -> Option<T> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y < x { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// One row of the objects log.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObjectRow {
    /// Step index, as in the trace.
    pub step: u32,
    /// Trace time of the step (s), as in the trace.
    pub time: f64,
    /// The object's id: SUMO's person id, the grid's pedestrian number, `free_space` for a
    /// free-space report, `ev` for the EV.
    pub id: String,
    /// `ev`, `pedestrian`, `vehicle` or `free_space`.
    pub class: &'static str,
    /// Distance along the EV's path (m), as the frames hold it (SUMO: the body image the
    /// policies see).
    pub s: f64,
    /// Lateral offset (m, left positive).
    pub d: f64,
    /// Velocity along the path (m per grid step).
    pub v_s: f64,
    /// Lateral velocity (m per grid step).
    pub v_d: f64,
    /// World position (m; SUMO: the person's or the EV's true position; empty on the grid).
    pub x: Option<f64>,
    /// World position (m).
    pub y: Option<f64>,
    /// Which sensors saw it: `onboard`, `camera<k>`, both joined by `+`, or `none` (ground
    /// truth only, or only delivered); empty on the `ev` row.
    pub sensor: String,
    /// The city's message of this step carried it.
    pub sent: bool,
    /// The channel delivered it to the EV this step (after loss and latency; possibly sent
    /// at an earlier step).
    pub received: bool,
    /// SUMO: the sensors that did not detect it this step and why (`camera:<POI id>
    /// occluded by <vehicle>`, `onboard not_detected`, joined by `; `); empty otherwise.
    pub missed: String,
}

#[cfg(test)]
mod tests {
    use super::{Judgement, StandReason, Stands, StepRecord, Totals, Unavoidable};
    use crate::domain::{CityAction, VehicleAction, VehicleState};

    /// A frame world's step, in range or not, with a true violation or not, classed `class`.
    fn step(in_range: bool, violation: bool, class: Option<Unavoidable>) -> StepRecord {
        StepRecord {
            step: 0,
            time: 0.0,
            position: 0.0,
            speed: 1.0,
            state: VehicleState::S1,
            action: VehicleAction::Idle,
            city_state: 0,
            city_action: CityAction::None,
            in_city_range: in_range,
            tx_objects: 0,
            full_objects: 0,
            tx_bytes: 0,
            full_bytes: 0,
            free_space: None,
            rx_objects: None,
            lost_objects: None,
            pedestrians_in_range: None,
            judgement: Judgement {
                true_violation: violation,
                unavoidable: Some(false),
                true_unavoidable: class,
                ..Judgement::default()
            },
            reward_vehicle: 0.0,
            reward_city: 0.0,
            lane: None,
        }
    }

    #[test]
    fn the_totals_count_the_true_violations_classed_unavoidable() {
        use Unavoidable::*;
        let t = Totals::of(&[
            step(true, true, Some(Unforeseen)),
            step(true, true, Some(No)),
            step(false, true, Some(Unseen)),
            step(true, false, Some(No)),
            // A class on a step without a violation counts nothing.
            step(true, false, Some(StandingHit)),
            step(true, true, Some(StandingHit)),
        ]);
        let e = t.extended.unwrap();
        assert!(e.classified);
        assert_eq!((e.true_unavoidable, e.true_unavoidable_in_range), (3, 2));
        assert_eq!(e.true_violations_in_range, 3);
        // Without a classifying judge: not classified, nothing counted.
        let e = Totals::of(&[step(true, true, None)]).extended.unwrap();
        assert!(!e.classified);
        assert_eq!(e.true_unavoidable, 0);
    }

    #[test]
    fn the_longest_stand_keeps_the_reason_it_began_with() {
        let mut s = Stands::default();
        assert_eq!(s.longest(), (0.0, StandReason::None));
        let person = || StandReason::Person("p7".into());
        // 2 s for a red light, a move, then 3 s that began behind a leader.
        s.add(0.0, 1.0, || StandReason::RedLight);
        s.add(0.05, 1.0, || panic!("asked again within a stand"));
        s.add(5.0, 1.0, person);
        s.add(0.0, 1.0, || StandReason::Leader);
        s.add(0.0, 1.0, person);
        s.add(0.0, 1.0, person);
        s.add(1.0, 1.0, person);
        assert_eq!(s.longest(), (3.0, StandReason::Leader));
        // An equal stand later does not replace it; a longer one does.
        for _ in 0..3 {
            s.add(0.0, 1.0, person);
        }
        assert_eq!(s.longest(), (3.0, StandReason::Leader));
        s.add(0.0, 0.5, person);
        assert_eq!(s.longest(), (3.5, StandReason::Person("p7".into())));
        assert_eq!(s.longest().1.to_string(), "person:p7");
    }
}
