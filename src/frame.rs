//! The semantic frame: the one observation type of every 2D/3D world (the semantic grid and the
//! SUMO co-simulation), and the frame-level functions the agents and the metrics use.
//!
//! Everything is in *road coordinates* of the EV's path, in metres: `s` is the distance along
//! the path from its start A, `d` the lateral offset from the path's centre line (positive to
//! the left). Velocities are in metres per step. No grid cell or simulator id appears here, so
//! the city policy, the vehicle state and the judge of a step work unchanged on any world that
//! fills a frame.
//!
//! Distances are the projected distances of the paper's eq. (4):
//! `‖(r_EV + v_EV) − (r_i + v_i)‖`, one-step first-order predictions of both positions (the
//! "influence regions"). Only pedestrians *ahead* of the EV count (`s_i > s_EV`): one level with
//! or behind the EV's front cannot be reached by a vehicle that only moves forward (the cell
//! road's rule, "beside it, not ahead").

use crate::domain::{CityAction, VehicleState};

/// What kind of object a detection is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObjectClass {
    /// A pedestrian.
    Pedestrian,
    /// Another vehicle.
    Vehicle,
    /// A free-space report: the road is clear of pedestrians from the EV up to this `s`. It
    /// bounds the EV's state like a pedestrian there would, but is no hazard itself.
    FreeSpace,
    /// A person a city camera sees who is no hazard to the EV (SUMO's hazard rule,
    /// [`crate::sumo::safety`]). Full transmission and the standard cities (`cpm`, `periodic`)
    /// send it, as all sensor data; no state, message choice or judge counts it: [`ahead`] is
    /// false for it.
    Bystander,
}

/// Which sensor saw an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sensor {
    /// The EV's onboard sensor.
    Onboard,
    /// City camera number `n`.
    Camera(u32),
    /// The simulator's ground truth (used by the metrics only, never by an agent).
    Truth,
}

/// The ego vehicle's pose and velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EgoState {
    /// Distance along the path (m).
    pub s: f64,
    /// Lateral offset (m).
    pub d: f64,
    /// Velocity along the path (m/step).
    pub v_s: f64,
    /// Lateral velocity (m/step).
    pub v_d: f64,
    /// Length of the EV's body (m; 0 with `width` 0: a point). The body spans `s − length ..=
    /// s` along the path (`s` is the front bumper, SUMO's vehicle position) and `d ± width/2`.
    pub length: f64,
    /// Width of the EV's body (m).
    pub width: f64,
}

impl EgoState {
    /// Has the world given the EV a body (a point otherwise)?
    #[inline]
    pub fn has_body(&self) -> bool {
        self.length > 0.0 || self.width > 0.0
    }
}

/// One detected object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Detection {
    /// Stable id of the object within a run.
    pub id: u64,
    /// Its class.
    pub class: ObjectClass,
    /// Distance along the EV's path (m).
    pub s: f64,
    /// Lateral offset (m).
    pub d: f64,
    /// Velocity along the path (m/step).
    pub v_s: f64,
    /// Lateral velocity (m/step).
    pub v_d: f64,
    /// The sensor that saw it.
    pub sensor: Sensor,
    /// How sure the sensor is (0–1): its detection probability at the object's distance (1
    /// for perfect sensors and the ground truth; see `crate::sumo::perception`).
    pub confidence: f64,
}

/// What one sensor (or the ground truth) reports at one step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SemanticFrame {
    /// Seconds since the start of the run.
    pub time: f64,
    /// The EV.
    pub ev: EgoState,
    /// The objects seen.
    pub objects: Vec<Detection>,
}

/// What the vehicle knows when it acts: its onboard view and what it knows beyond it, with the
/// age of each report, and the channel's backlog. A policy that asks for it
/// ([`crate::agent::learning::Policy::sees`]) gets it before each act (Python's rich
/// observation); the table policies never do.
#[derive(Clone, Copy, Debug, Default)]
pub struct VehicleView<'a> {
    /// The EV.
    pub ev: EgoState,
    /// What the onboard sensor sees (age 0).
    pub onboard: &'a [Detection],
    /// What the vehicle knows beyond it (received or tracked reports, predicted to now).
    pub known: &'a [Detection],
    /// The age (s) of each entry of `known`.
    pub known_ages: &'a [f64],
    /// Reports in the channel not yet delivered (queued for bandwidth or in flight).
    pub load: u32,
}

/// Eq. (4) for one object: `‖(r_EV + v_EV) − (r_i + v_i)‖` in metres.
#[inline]
pub fn projected_distance(ev: &EgoState, o: &Detection) -> f64 {
    let ds = (ev.s + ev.v_s) - (o.s + o.v_s);
    let dd = (ev.d + ev.v_d) - (o.d + o.v_d);
    (ds * ds + dd * dd).sqrt()
}

/// Is `o` ahead of the EV (and so a possible hazard)? Never for a [`ObjectClass::Bystander`]:
/// the city state, the learned and optimal cities' messages, the vehicle's state and the judge
/// all go through this test, so bystanders in a frame change only what full transmission and
/// the standard cities send.
#[inline]
pub fn ahead(ev: &EgoState, o: &Detection) -> bool {
    o.s > ev.s && o.class != ObjectClass::Bystander
}

/// The vehicle's state distance to `o`: eq. (4) with the EV standing still
/// (`v_EV = 0`), i.e. from where the EV is now to where the object will be. It does not depend
/// on the EV's speed, so one threshold pair serves every action (see [`crate::grid::config`]
/// for the derivation of `near` and `far` from it).
#[inline]
pub fn standstill_distance(ev: &EgoState, o: &Detection) -> f64 {
    let still = EgoState {
        v_s: 0.0,
        v_d: 0.0,
        ..*ev
    };
    projected_distance(&still, o)
}

/// The judged distance of a step in which the EV moves `speed` metres along its path: eq. (4)
/// with `v_EV = (speed, 0)` while the object's predicted position stays ahead of the EV's, and
/// otherwise the closest approach of the EV's path to it (the lateral gap): driving *past* a
/// pedestrian is judged where the EV passed it, as the cell road judges driving through a cell.
#[inline]
pub fn judged_distance(ev: &EgoState, o: &Detection, speed: f64) -> f64 {
    let s_next = ev.s + speed;
    let ps = o.s + o.v_s;
    let pd = o.d + o.v_d;
    if ps >= s_next {
        let ds = ps - s_next;
        let dd = pd - ev.d;
        (ds * ds + dd * dd).sqrt()
    } else {
        (pd - ev.d).abs()
    }
}

/// The nearest object ahead by [`standstill_distance`]: its index in `objects` and distance.
#[inline]
pub fn nearest_ahead(ev: &EgoState, objects: &[Detection]) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (i, o) in objects.iter().enumerate() {
        if !ahead(ev, o) {
            continue;
        }
        let d = standstill_distance(ev, o);
        if best.is_none_or(|(_, b)| d < b) {
            best = Some((i, d));
        }
    }
    best
}

/// The smallest [`standstill_distance`] to an object ahead in any of `sets`.
#[inline]
pub fn nearest_distance(ev: &EgoState, sets: &[&[Detection]]) -> Option<f64> {
    sets.iter()
        .filter_map(|objs| nearest_ahead(ev, objs).map(|(_, d)| d))
        .reduce(f64::min)
}

/// The smallest [`judged_distance`] over the objects ahead in all `sets` for a move of `speed`.
#[inline]
pub fn min_judged(ev: &EgoState, sets: &[&[Detection]], speed: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for objs in sets {
        for o in objs
            .iter()
            .filter(|o| ahead(ev, o) && o.class != ObjectClass::FreeSpace)
        {
            let d = judged_distance(ev, o, speed);
            best = Some(best.map_or(d, |b| b.min(d)));
        }
    }
    best
}

/// The city's message for `action` over what its cameras see in
/// `seen`: nothing, the nearest object ahead of the EV, or every object ahead. Written into
/// `out` (cleared first) so a caller can reuse one buffer.
pub fn city_message(seen: &SemanticFrame, action: CityAction, out: &mut Vec<Detection>) {
    out.clear();
    match action {
        CityAction::None => {}
        CityAction::Nearest => {
            if let Some((i, _)) = nearest_ahead(&seen.ev, &seen.objects) {
                out.push(seen.objects[i]);
            }
        }
        CityAction::All => out.extend(seen.objects.iter().filter(|o| ahead(&seen.ev, o))),
    }
}

/// With free-space reports on: a city that chose to send (`action` is not "none") but sees no
/// pedestrian ahead tells the EV the road is clear up to `clear_until` (the end of its cameras'
/// coverage ahead). Appends that report to `out`; returns whether it did.
pub fn add_free_space(
    seen: &SemanticFrame,
    action: CityAction,
    clear_until: f64,
    out: &mut Vec<Detection>,
) -> bool {
    if action == CityAction::None || !out.is_empty() || clear_until <= seen.ev.s {
        return false;
    }
    if seen.objects.iter().any(|o| ahead(&seen.ev, o)) {
        return false;
    }
    out.push(Detection {
        id: u64::MAX,
        class: ObjectClass::FreeSpace,
        s: clear_until,
        d: seen.ev.d,
        v_s: 0.0,
        v_d: 0.0,
        sensor: Sensor::Camera(0),
        confidence: 1.0,
    });
    true
}

/// Number of free-space reports among `objects`.
#[inline]
pub fn free_space_count(objects: &[Detection]) -> u32 {
    objects
        .iter()
        .filter(|o| o.class == ObjectClass::FreeSpace)
        .count() as u32
}

/// The vehicle's Table 1 state over what it knows (its onboard frame and the city's message):
/// [`VehicleState::of`] the nearest [`standstill_distance`] ahead.
#[inline]
///
/// A free-space report only says where the road is known to be clear: with no pedestrian
/// known, a clear stretch longer than `far` is S3; a shorter one (or none) leaves S0.
pub fn vehicle_state(ev: &EgoState, known: &[&[Detection]], near: f64, far: f64) -> VehicleState {
    let mut pedestrian: Option<f64> = None;
    let mut clear: Option<f64> = None;
    for o in known
        .iter()
        .flat_map(|objs| objs.iter())
        .filter(|o| ahead(ev, o))
    {
        let d = standstill_distance(ev, o);
        let slot = if o.class == ObjectClass::FreeSpace {
            &mut clear
        } else {
            &mut pedestrian
        };
        *slot = Some(slot.map_or(d, |b| b.min(d)));
    }
    let nearest = pedestrian.or(clear.filter(|&c| c > far));
    VehicleState::of(nearest, near, far)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ped(s: f64, d: f64, v_d: f64) -> Detection {
        Detection {
            id: 1,
            class: ObjectClass::Pedestrian,
            s,
            d,
            v_s: 0.0,
            v_d,
            sensor: Sensor::Onboard,
            confidence: 1.0,
        }
    }

    fn ev(s: f64, v_s: f64) -> EgoState {
        EgoState {
            s,
            v_s,
            ..EgoState::default()
        }
    }

    #[test]
    fn eq4_is_the_distance_of_the_predicted_positions() {
        // EV at 10 moving 5: predicted at 15. Pedestrian at (18, 3) walking −1: predicted (18, 2).
        let d = projected_distance(&ev(10.0, 5.0), &ped(18.0, 3.0, -1.0));
        assert!((d - (9.0f64 + 4.0).sqrt()).abs() < 1e-12, "{d}");
        // Both standing: plain Euclidean distance.
        assert_eq!(projected_distance(&ev(0.0, 0.0), &ped(3.0, 4.0, 0.0)), 5.0);
        // Symmetric in who moves: a pedestrian walking into the EV's predicted position.
        assert_eq!(projected_distance(&ev(0.0, 1.0), &ped(1.0, 1.0, -1.0)), 0.0);
    }

    #[test]
    fn judged_distance_is_eq4_ahead_and_the_gap_when_passed() {
        let e = ev(10.0, 0.0);
        let p = ped(14.0, 2.0, -0.5);
        for speed in [0.0, 1.0] {
            let with_v = EgoState { v_s: speed, ..e };
            assert_eq!(
                judged_distance(&e, &p, speed),
                projected_distance(&with_v, &p)
            );
        }
        // Fast (5 m) ends at 15, past the pedestrian at 14: judged by the lateral gap 1.5.
        assert_eq!(judged_distance(&e, &p, 5.0), 1.5);
    }

    #[test]
    fn only_objects_ahead_count() {
        let e = ev(10.0, 0.0);
        let objs = [ped(10.0, 0.0, 0.0), ped(9.0, 0.0, 0.0), ped(16.0, 0.0, 0.0)];
        assert_eq!(nearest_ahead(&e, &objs), Some((2, 6.0)));
        assert_eq!(min_judged(&e, &[&objs], 1.0), Some(5.0));
        assert_eq!(nearest_ahead(&e, &objs[..2]), None);
    }

    #[test]
    fn free_space_reports_upgrade_only_an_unknown_road() {
        let e = ev(100.0, 0.0);
        let seen = SemanticFrame {
            time: 0.0,
            ev: e,
            objects: vec![ped(90.0, 0.0, 0.0)], // behind the EV: not ahead
        };
        let mut msg = Vec::new();
        assert!(add_free_space(&seen, CityAction::Nearest, 180.0, &mut msg));
        assert_eq!(msg[0].class, ObjectClass::FreeSpace);
        assert_eq!(
            vehicle_state(&e, &[&msg], 4.0, 8.0),
            VehicleState::S3,
            "80 m clear: fast"
        );
        let near_end = ev(175.0, 0.0);
        assert_eq!(
            vehicle_state(&near_end, &[&msg], 4.0, 8.0),
            VehicleState::S0,
            "5 m clear: no better than nothing"
        );
        let p = [ped(103.0, 0.0, 0.0)];
        assert_eq!(
            vehicle_state(&e, &[&msg, &p], 4.0, 8.0),
            VehicleState::S1,
            "a pedestrian beats free space"
        );
        assert_eq!(
            min_judged(&near_end, &[&msg], 5.0),
            None,
            "free space is no hazard"
        );
        let mut none = Vec::new();
        assert!(!add_free_space(&seen, CityAction::None, 180.0, &mut none));
        let busy = SemanticFrame {
            objects: vec![ped(150.0, 0.0, 0.0)],
            ..seen.clone()
        };
        assert!(!add_free_space(
            &busy,
            CityAction::Nearest,
            180.0,
            &mut none
        ));
    }

    #[test]
    fn city_message_sends_nearest_or_all_ahead() {
        let frame = SemanticFrame {
            time: 0.0,
            ev: ev(50.0, 0.0),
            objects: vec![
                ped(90.0, 1.0, 0.0),
                ped(70.0, 3.0, 0.0),
                ped(40.0, 0.0, 0.0),
            ],
        };
        let mut out = Vec::new();
        city_message(&frame, CityAction::Nearest, &mut out);
        assert_eq!(out, vec![frame.objects[1]]);
        city_message(&frame, CityAction::All, &mut out);
        assert_eq!(out.len(), 2);
        city_message(&frame, CityAction::None, &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn bystanders_are_sent_by_full_only_and_counted_by_nobody() {
        let e = ev(50.0, 0.0);
        let by = Detection {
            class: ObjectClass::Bystander,
            ..ped(52.0, 0.0, 0.0)
        };
        let frame = SemanticFrame {
            time: 0.0,
            ev: e,
            objects: vec![by, ped(70.0, 3.0, 0.0)],
        };
        assert!(!ahead(&e, &by));
        assert_eq!(
            nearest_ahead(&e, &frame.objects),
            Some((1, 20.0f64.hypot(3.0)))
        );
        let mut out = Vec::new();
        city_message(&frame, CityAction::All, &mut out);
        assert_eq!(
            out,
            vec![frame.objects[1]],
            "a table city sends hazards only"
        );
        assert_eq!(vehicle_state(&e, &[&[by]], 4.0, 8.0), VehicleState::S0);
        assert_eq!(min_judged(&e, &[&[by]], 5.0), None);
        let mut msg = Vec::new();
        let only_bystander = SemanticFrame {
            objects: vec![by],
            ..frame
        };
        assert!(
            add_free_space(&only_bystander, CityAction::Nearest, 180.0, &mut msg),
            "a bystander does not stop a free-space report"
        );
    }

    #[test]
    fn vehicle_state_uses_the_nearest_known() {
        let e = ev(0.0, 0.0);
        let a = [ped(10.0, 0.0, 0.0)];
        let b = [ped(3.0, 0.0, 0.0)];
        assert_eq!(vehicle_state(&e, &[&a], 4.0, 8.0), VehicleState::S3);
        assert_eq!(vehicle_state(&e, &[&a, &b], 4.0, 8.0), VehicleState::S1);
        assert_eq!(vehicle_state(&e, &[], 4.0, 8.0), VehicleState::S0);
    }
}
