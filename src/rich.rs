//! The `"rich"` observation of the Python environments (docs/python.md, `src/py/`):
//! fixed-size slots of the nearest objects an agent knows of, plus the EV's own speed and the
//! channel's load, flat as one `f32` vector:
//!
//! `[own_speed, load, slot_0 …, slot_{K-1} …]`, each slot `[present, s, d, speed, heading,
//! age]`: `s`, `d` relative to the EV's front (m, road coordinates: along its path, left
//! positive), the object's speed (m/s) and heading (rad, 0 along the path, positive to the
//! left), and the age of what is known of it (s). Objects are taken nearest first (Euclidean
//! distance to the EV in road coordinates, ties by id); free-space reports are no objects.
//! Empty slots are all zeros.

use crate::frame::{Detection, EgoState, ObjectClass, VehicleView};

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
    obs[0] = per_second(ev.v_s.hypot(ev.v_d)) as f32;
    obs[1] = load as f32;
    let mut ids = Vec::with_capacity(slots);
    for (k, (o, age)) in objects.iter().take(slots).enumerate() {
        let at = HEAD + PER_SLOT * k;
        let heading = match o.v_s == 0.0 && o.v_d == 0.0 {
            true => 0.0,
            false => o.v_d.atan2(o.v_s),
        };
        obs[at..at + PER_SLOT].copy_from_slice(&[
            1.0,
            (o.s - ev.s) as f32,
            (o.d - ev.d) as f32,
            per_second(o.v_s.hypot(o.v_d)) as f32,
            heading as f32,
            age.clamp(0.0, AGE_CAP) as f32,
        ]);
        ids.push(o.id);
    }
    (obs, ids)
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
