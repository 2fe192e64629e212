//! The `"rich"` observation of the Python environments (docs/python.md, `src/py/`):
//! fixed-size slots of the nearest objects an agent knows of, plus the EV's own speed and the
//! channel's load, flat as one `f32` vector:
//!
//! `[own_speed, load, slot_0 …, slot_{K-1} …]`, each slot `[present, s, d, speed, heading,
//! age]`: `s`, `d` relative to the EV's front (m, road coordinates: along its path, left
//! positive), the object's speed (m/s) and heading (rad, 0 along the path, positive to the
//! left), and the age of what is known of it (s). Objects are taken nearest first (Euclidean
//! distance to the EV in road coordinates, ties by id); free-space reports are no objects.
//! Empty slots are all zeros. Every value is clamped to its bounds ([`bounds`]), the `Box`
//! the Python environments declare.
//!
//! Both faces that play an agent from Python build it here: the environments (`src/py/`) and
//! `goalcom sumo`'s `python:MODULE:FUNCTION` callables (`src/sumo/callable.rs`); a rich city's
//! slots and its send mask are [`CitySlots`].

use crate::error::{Error, Result};
use crate::frame::{Detection, EgoState, ObjectClass, VehicleView};
use crate::pipeline::{CityChoice, CityInput};
use std::collections::HashMap;

/// Values per slot.
pub const PER_SLOT: usize = 6;
/// Values before the slots (own speed, load).
pub const HEAD: usize = 2;
/// Ages are capped here (s); a city's never-sent object is this old.
pub const AGE_CAP: f64 = 60.0;
/// At most this many slots (the city's send mask travels as one integer's bits).
pub const MAX_SLOTS: usize = 32;

/// The observation's length for `slots` slots.
pub fn len(slots: usize) -> usize {
    HEAD + PER_SLOT * slots
}

/// Bounds of the head (own speed m/s, load in reports) and of a slot (present, s, d, speed,
/// heading, age), low and high: docs/python.md's table.
const HEAD_BOUNDS: [(f64, f64); HEAD] = [(0.0, 100.0), (0.0, 1e6)];
const SLOT_BOUNDS: [(f64, f64); PER_SLOT] = [
    (0.0, 1.0),
    (-1e4, 1e4),
    (-1e4, 1e4),
    (0.0, 100.0),
    (-std::f64::consts::PI, std::f64::consts::PI),
    (0.0, AGE_CAP),
];

/// The bounds of value `i` of an observation.
pub fn bounds(i: usize) -> (f64, f64) {
    match i.checked_sub(HEAD) {
        None => HEAD_BOUNDS[i],
        Some(k) => SLOT_BOUNDS[k % PER_SLOT],
    }
}

/// Is `slots` a number of object slots the observation takes (1 … [`MAX_SLOTS`])?
pub fn check_slots(what: &str, slots: usize) -> Result<()> {
    match (1..=MAX_SLOTS).contains(&slots) {
        true => Ok(()),
        false => Err(Error::input(
            format!("{what} {slots}"),
            format!("give 1 to {MAX_SLOTS} object slots"),
        )),
    }
}

/// The observation of an agent for which `ev` is the EV and `objects` what it knows, each
/// with its age (s); `load` the channel's backlog; `step_seconds` converts velocities (metres
/// per step) to m/s. Returns it and the ids of the objects in the slots, in slot order.
pub fn observe(
    ev: &EgoState,
    objects: &mut Vec<(Detection, f64)>,
    (slots, load, step_seconds): (usize, u32, f64),
) -> (Vec<f32>, Vec<u64>) {
    objects.retain(|(o, _)| o.class != ObjectClass::FreeSpace);
    let dist = |o: &Detection| (o.s - ev.s).hypot(o.d - ev.d);
    objects.sort_by(|(a, _), (b, _)| dist(a).total_cmp(&dist(b)).then(a.id.cmp(&b.id)));
    let per_second = |v: f64| v / step_seconds;
    let mut obs = vec![0.0f32; len(slots)];
    obs[0] = clamped(0, per_second(ev.v_s.hypot(ev.v_d)));
    obs[1] = clamped(1, load as f64);
    let mut ids = Vec::with_capacity(slots);
    for (k, (o, age)) in objects.iter().take(slots).enumerate() {
        let at = HEAD + PER_SLOT * k;
        let heading = match o.v_s == 0.0 && o.v_d == 0.0 {
            true => 0.0,
            false => o.v_d.atan2(o.v_s),
        };
        let values = [
            1.0,
            o.s - ev.s,
            o.d - ev.d,
            per_second(o.v_s.hypot(o.v_d)),
            heading,
            *age,
        ];
        for (j, v) in values.into_iter().enumerate() {
            obs[at + j] = clamped(at + j, v);
        }
        ids.push(o.id);
    }
    (obs, ids)
}

/// Value `i` of an observation, `v`, within its [`bounds`] (as `f32`).
fn clamped(i: usize, v: f64) -> f32 {
    let (low, high) = bounds(i);
    v.clamp(low, high) as f32
}

/// A rich city's slots: what its cameras see this step, each aged by the time since the city
/// last sent it ([`AGE_CAP`] if it never did), and its send mask over them.
#[derive(Debug, Default)]
pub struct CitySlots {
    /// When it last sent each object (s).
    sent: HashMap<u64, f64>,
    /// The last observation's objects, in slot order (and beyond the slots).
    objects: Vec<(Detection, f64)>,
    /// How many of them are in slots.
    filled: usize,
}

impl CitySlots {
    /// The city's observation of `input` with `slots` slots (`step_seconds`: velocities to
    /// m/s); [`CitySlots::send`] sends from it.
    pub fn observe(&mut self, input: &CityInput, slots: usize, step_seconds: f64) -> Vec<f32> {
        self.objects.clear();
        self.objects.extend(input.seen.iter().map(|o| {
            let age = self.sent.get(&o.id).map_or(AGE_CAP, |t| input.now - t);
            (*o, age)
        }));
        let at = (slots, input.load, step_seconds);
        let (obs, ids) = observe(&input.ev, &mut self.objects, at);
        self.filled = ids.len();
        obs
    }

    /// The message of send mask `mask` (bit k: slot k's object; an empty slot's bit sends
    /// nothing) over the last observation's `slots` slots, its objects remembered as sent at
    /// `now`. A bit beyond the slots is an error.
    pub fn send(&mut self, mask: u64, slots: usize, now: f64) -> Result<CityChoice> {
        if mask.checked_shr(slots as u32).unwrap_or(0) != 0 {
            return Err(Error::input(
                "city send mask",
                format!("{mask:#b}: more bits than its {slots} slots"),
            ));
        }
        let chosen: Vec<Detection> = (self.objects.iter().take(self.filled))
            .enumerate()
            .filter(|(k, _)| mask >> k & 1 == 1)
            .map(|(_, (o, _))| *o)
            .collect();
        for o in &chosen {
            self.sent.insert(o.id, now);
        }
        Ok(CityChoice::Objects(chosen))
    }

    /// Forgets what it sent (a new run).
    pub fn clear(&mut self) {
        self.sent.clear();
    }
}

/// What the vehicle knows as `(object, age)`: onboard (age 0) ∪ known, one entry per id (the
/// freshest).
pub fn known(view: &VehicleView, out: &mut Vec<(Detection, f64)>) {
    out.clear();
    out.extend(view.onboard.iter().map(|o| (*o, 0.0)));
    for (o, &age) in view.known.iter().zip(view.known_ages) {
        match out.iter_mut().find(|(e, _)| e.id == o.id) {
            Some(e) if e.1 > age => *e = (*o, age),
            Some(_) => {}
            None => out.push((*o, age)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::Sensor;

    fn person(id: u64, s: f64, d: f64) -> Detection {
        Detection {
            id,
            class: ObjectClass::Pedestrian,
            s,
            d,
            v_s: 0.0,
            v_d: 1.0,
            sensor: Sensor::Onboard,
            confidence: 1.0,
        }
    }

    #[test]
    fn slots_hold_the_nearest_first_and_empty_ones_are_zero() {
        let ev = EgoState {
            s: 10.0,
            v_s: 2.0,
            ..EgoState::default()
        };
        let mut objects = vec![
            (person(1, 40.0, 0.0), 0.0),
            (person(2, 15.0, 1.0), 2.5),
            (
                Detection {
                    class: ObjectClass::FreeSpace,
                    ..person(3, 11.0, 0.0)
                },
                0.0,
            ),
        ];
        let (obs, ids) = observe(&ev, &mut objects, (3, 4, 0.5));
        assert_eq!(ids, [2, 1]);
        assert_eq!(obs.len(), len(3));
        assert_eq!(&obs[..2], &[4.0, 4.0]);
        let heading = std::f32::consts::FRAC_PI_2;
        assert_eq!(&obs[2..8], &[1.0, 5.0, 1.0, 2.0, heading, 2.5]);
        assert_eq!(&obs[8..14], &[1.0, 30.0, 0.0, 2.0, heading, 0.0]);
        assert!(obs[14..].iter().all(|&x| x == 0.0));
    }

    #[test]
    fn the_freshest_report_of_an_object_is_kept() {
        let onboard = [person(1, 20.0, 0.0)];
        let known_objects = [person(1, 21.0, 0.0), person(2, 30.0, 0.0)];
        let view = VehicleView {
            onboard: &onboard,
            known: &known_objects,
            known_ages: &[1.0, 3.0],
            ..VehicleView::default()
        };
        let mut out = Vec::new();
        known(&view, &mut out);
        assert_eq!(out, vec![(onboard[0], 0.0), (known_objects[1], 3.0)]);
    }
}
