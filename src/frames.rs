//! The buffers and the step parts the frame worlds (the semantic grid and SUMO) share: the
//! city's message over what the cameras see, the channel, the receiver (tracking and age of
//! information, [`crate::receiver`]), the vehicle's state over onboard ∪ known, and the judge
//! of a move.

use crate::channel::Channel;
use crate::domain::{VehicleAction, VehicleState, Zone};
use crate::frame::{self, Detection, ObjectClass, SemanticFrame};
use crate::pipeline::{CityChoice, Judgement, Rules, Transmission};
use crate::receiver::{AoiStep, AoiTracker, Receiver, ReceiverConfig};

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
    /// What reached the EV through the channel this step (aged).
    pub received: Vec<Detection>,
    /// What the vehicle knows beyond its onboard sensor, predicted to now: `received` with a
    /// memoryless receiver, its live tracks with a tracking one. What the vehicle acts on.
    pub known: Vec<Detection>,
    /// The age (s) of each entry of `known`.
    known_ages: Vec<f64>,
    /// The vehicle's receiver.
    receiver: Receiver,
    /// Age-of-information encounters of the run.
    aoi: AoiTracker,
    /// This step's age-of-information samples.
    aoi_step: AoiStep,
    /// Scratch: this step's hazards with their ages.
    hazards: Vec<(u64, Option<f64>)>,
    /// Persons whose time-to-collision is below the conflict threshold: last step's and this
    /// step's (a conflict is counted when a person enters the first).
    conflicting: [Vec<u64>; 2],
}

impl Frames {
    /// Frames whose vehicle has the receiver `cfg`, on a world of `step_seconds` per step.
    pub fn new(cfg: &ReceiverConfig, step_seconds: f64) -> Self {
        Frames {
            receiver: Receiver::new(cfg, step_seconds),
            ..Frames::default()
        }
    }

    /// Forgets the last run's encounters and tracks (call at every reset).
    pub fn begin_run(&mut self) {
        self.conflicting.iter_mut().for_each(Vec::clear);
        self.receiver.reset();
        self.aoi.reset();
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
        self.receiver.update(
            (now, &self.onboard.ev),
            (&self.received, channel.ages()),
            &mut self.known,
            &mut self.known_ages,
        );
        self.sample_aoi();
        Transmission {
            tx,
            free: Some(free),
            full,
            rx: Some(link.rx_objects),
            lost: Some(link.lost_objects),
        }
    }

    /// Samples the age of information of every hazard (a pedestrian ahead that the cameras
    /// or the onboard sensor see): 0 if onboard sees it, else the age of the freshest known
    /// report of it ([`crate::receiver`]).
    fn sample_aoi(&mut self) {
        let hazard = |ev, o: &Detection| o.class == ObjectClass::Pedestrian && frame::ahead(ev, o);
        let (ev, city) = (&self.onboard.ev, &self.city);
        self.hazards.clear();
        let onboard = self.onboard.objects.iter().filter(|o| hazard(ev, o));
        self.hazards.extend(onboard.map(|o| (o.id, Some(0.0))));
        let seen = city.objects.iter().filter(|o| hazard(&city.ev, o));
        self.hazards.extend(seen.map(|o| (o.id, None)));
        let n = self.hazards.len();
        for (o, &age) in self.known.iter().zip(&self.known_ages) {
            if o.class == ObjectClass::Pedestrian && self.hazards[..n].iter().any(|h| h.0 == o.id) {
                self.hazards.push((o.id, Some(age)));
            }
        }
        self.aoi_step = self.aoi.step(&self.hazards);
    }

    /// The vehicle's Table 1 state over onboard ∪ known.
    #[inline]
    pub fn vehicle_state(&self, rules: &Rules) -> VehicleState {
        rules.vehicle_state(&self.onboard, &self.known)
    }

    /// What the vehicle knows (after [`Frames::transmit`]), `load` reports still in its channel.
    pub fn view(&self, load: u32) -> crate::frame::VehicleView<'_> {
        crate::frame::VehicleView {
            ev: self.onboard.ev,
            onboard: &self.onboard.objects,
            known: &self.known,
            known_ages: &self.known_ages,
            load,
        }
    }

    /// This step's age-of-information samples (after [`Frames::transmit`]).
    #[inline]
    pub fn aoi(&self) -> AoiStep {
        self.aoi_step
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
            &[&self.onboard.objects, &self.known],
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
            aoi: Some(self.aoi_step),
            ..judged
        }
    }
}
