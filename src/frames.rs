//! The buffers and the step parts the frame worlds (the semantic grid and SUMO) share: the
//! city's message over what the cameras see, the channel, the vehicle's state over onboard ∪
//! delivered, and the judge of a move.

use crate::channel::Channel;
use crate::domain::{VehicleAction, VehicleState, Zone};
use crate::frame::{self, Detection, SemanticFrame};
use crate::pipeline::{CityChoice, Judgement, Rules, Transmission};

/// Reusable frame buffers of a frame world (no allocation per step).
#[derive(Clone, Debug, Default)]
pub struct Frames {
    /// What the onboard sensor sees.
    pub onboard: SemanticFrame,
    /// What the city's cameras see.
    pub city: SemanticFrame,
    /// Every pedestrian (metrics only).
    pub truth: SemanticFrame,
    /// What the city sent.
    pub message: Vec<Detection>,
    /// What reached the EV through the channel this step (aged): what the vehicle acts on.
    pub received: Vec<Detection>,
    /// Persons whose time-to-collision is below the conflict threshold: last step's and this
    /// step's (a conflict is counted when a person enters the first).
    conflicting: [Vec<u64>; 2],
}

impl Frames {
    /// Forgets the last run's encounters (call at every reset).
    pub fn begin_run(&mut self) {
        self.conflicting.iter_mut().for_each(Vec::clear);
    }

    /// Builds the city's message for `choice` (with a free-space report up to `clear_until`
    /// where they apply), sends it on `channel` at `now` and takes what arrives.
    pub fn transmit(
        &mut self,
        choice: &CityChoice,
        rules: &Rules,
        channel: &mut Channel,
        (_zone, now): (Zone, f64),
        clear_until: Option<f64>,
    ) -> Transmission {
        let seen = &self.city;
        let free = match choice {
            CityChoice::Table(action) => {
                frame::city_message(seen, *action, &mut self.message);
                clear_until.map_or(0, |end| {
                    rules.free_space(seen, *action, end, &mut self.message)
                })
            }
            CityChoice::Objects(objects) => {
                self.message.clone_from(objects);
                0
            }
            CityChoice::Full => {
                self.message.clone_from(&seen.objects);
                0
            }
        };
        let tx = self.message.len() as u32 - free;
        // The paper's full transmission: all sensor data, every step (Figs. 5 and 11).
        let full = seen.objects.len() as u32;
        channel.send(now, &self.message, &rules.message);
        let mut link = channel.deliver(now, &mut self.received);
        link.rx_objects -= frame::free_space_count(&self.received); // objects only, like tx
        Transmission {
            tx,
            free: Some(free),
            full,
            rx: Some(link.rx_objects),
            lost: Some(link.lost_objects),
        }
    }

    /// The vehicle's Table 1 state over onboard ∪ delivered.
    #[inline]
    pub fn vehicle_state(&self, rules: &Rules) -> VehicleState {
        rules.vehicle_state(&self.onboard, &self.received)
    }

    /// Judges a move of `action`'s speed (metres per grid step) from the frames: D_min against
    /// the known and every pedestrian, and the move's severity against every person
    /// ([`Rules::severity`]; conflicts counted once per encounter).
    #[inline]
    pub fn judge(&mut self, action: VehicleAction, rules: &Rules) -> Judgement {
        let speed = rules.speeds[action.index()];
        let ev = &self.onboard.ev;
        let judged = rules.judge(
            ev,
            &[&self.onboard.objects, &self.received],
            &self.truth.objects,
            speed,
        );
        let [before, now] = &mut self.conflicting;
        std::mem::swap(before, now);
        let severity = rules.severity(ev, &self.truth.objects, speed, now);
        Judgement {
            min_body_distance: severity.min_body_distance,
            close_pass: severity.close_pass,
            min_ttc: severity.min_ttc,
            conflicts: now.iter().filter(|id| !before.contains(id)).count() as u32,
            ..judged
        }
    }
}
