//! Fleets: several controlled vehicles in one SUMO run (`goalcom sumo --ev a,b,c`,
//! `--ev-type TYPE`). Each vehicle is taken when it departs and released when it arrives; it
//! has its own [`SumoWorld`] (path, frames, channel, sensor draws, reports), its own policies
//! and its own [`Episode`], so every vehicle's step is the one step of
//! [`crate::pipeline`]. One SUMO step serves them all: every vehicle observes the same SUMO
//! state, decides, and leaves its speed; then SUMO advances once with every speed set.
//!
//! Vehicle safety: each controlled vehicle keeps the single EV's leader rule
//! (`SumoWorld::command`): its speed never exceeds its gap to the vehicle ahead (SUMO's
//! `getLeader`, minGap kept) per step. Vehicles only move forward, so a leader that moves in
//! the same step only widens the gap. That rule sees the lanes of the vehicle's own path only
//! (as for the single EV, whose speed mode 32 every fleet vehicle keeps): a car crossing a
//! junction on a foe lane is not seen, and on `sumo/city/fleet_dense` seed 2 (cpm, periodic,
//! full, learned) vehicle `fleet.6` ran into an uncontrolled left-turning car at t = 201 s
//! (docs/fleets.md). SUMO's own safe speed (speed mode 9) avoids it but also makes SUMO yield
//! to persons for the controller, so it is not used. Uncontrolled traffic keeps SUMO's
//! car-following.
//!
//! Delivery (`city.delivery`): with "unicast" (the default) each vehicle has its own city
//! policy instance and the city decides for it and sends to it. With "broadcast" one city
//! decides: a table city (learned, optimal, full) for each vehicle on that vehicle's state,
//! a standard city (cpm, periodic: ETSI broadcasts) once per step over every person its
//! cameras see; the step's one message carries the union of the persons chosen, is priced
//! once ([`FleetRun::broadcast_bytes`]) and is received, through its own channel, by every
//! vehicle in the city's range (its front inside a camera's disc), each in its own frame.
//! Free-space reports are unicast only.
//!
//! The city's channel capacity (`channel.bandwidth_bytes_per_step`, `--bandwidth`) is, in a
//! fleet run, the city's: every message the city sends in a step shares it. With unicast the
//! vehicles are served in order of urgency: nearest hazard the city sees ahead of the vehicle
//! first (vehicles without one after, all ties in order of departure); each vehicle's message
//! takes what fits in the bytes the vehicles before it left (its header and the reports in
//! the message's order), the rest is dropped or queued at the city as the vehicle's channel
//! says (`on_overflow`). A fleet of one is the single EV's capped channel. With broadcast the
//! step's one message carries the first persons of the union that fit (the union in the same
//! vehicle order, each vehicle's choice in its order); the rest are dropped (a broadcast is
//! not queued), and the vehicles' own channels carry no cap. Loss and latency stay each
//! vehicle's. A true violation inside the cameras' range at a step where the cap kept a
//! report the city chose for that vehicle off the air is counted per vehicle
//! ([`CapCounts::lost_violations`]): the judge names no hazard, so any of the vehicle's
//! reports counts.

use super::bridge::{Bridge, Collision, FleetStepped};
use super::cosim::{start, world_of, Common, CosimRun, Link, Setup, Started, SumoWorld};
use super::runtime::Runtime;
use crate::agent::learning::TablePolicy;
use crate::error::{Error, Result};
use crate::frame::{self, Detection};
use crate::grid::config::Delivery;
use crate::grid::config::GridConfig;
use crate::pipeline::{
    CityChoice, CityInput, CityPolicy, Ending, Episode, Rules, Sight, StepRecord, World,
};
use std::collections::{HashMap, HashSet};

/// What the city's shared cap did to one vehicle over its run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CapCounts {
    /// Bytes the city put on the air for this vehicle alone (unicast; 0 with broadcast,
    /// whose messages are the fleet's: [`FleetRun::air_bytes`]).
    pub air_bytes: u64,
    /// Reports the city chose for it that the cap kept off the air (dropped or queued).
    pub capped: u64,
    /// Steps with a true violation inside the cameras' range where at least one report the
    /// city chose for it that step was kept off the air by the cap.
    pub lost_violations: u32,
}

/// A city policy of its own for each vehicle.
pub type MakePair<'a> = dyn FnMut() -> Result<(TablePolicy, Box<dyn CityPolicy + Send>)> + 'a;

/// Which vehicles a fleet run controls.
#[derive(Clone, Debug, Default)]
pub struct Fleet {
    /// By id (each must depart).
    pub ids: Vec<String>,
    /// Every vehicle of this vType (empty: none).
    pub vtype: String,
    /// The city is a standard one (cpm, periodic): with broadcast delivery it decides once
    /// per step over everything its cameras see.
    pub standard: bool,
    /// At most this many controlled vehicles: every one of `ids`, plus the first vehicles of
    /// `vtype` to depart while there is room; later ones stay SUMO's (None: no limit).
    pub max: Option<usize>,
}

impl Fleet {
    /// Is there room for one more vehicle of the vType, `typed` of them taken so far?
    fn room(&self, typed: usize) -> bool {
        self.max
            .is_none_or(|n| typed < n.saturating_sub(self.ids.len()))
    }
}

/// One vehicle's run in a fleet.
pub struct VehicleRun {
    /// Its SUMO id.
    pub id: String,
    /// Its run, as a single EV's.
    pub run: CosimRun,
    /// What the city's cap did to it.
    pub cap: CapCounts,
}

/// A fleet run: one run per controlled vehicle, in order of departure.
pub struct FleetRun {
    /// The vehicles' runs.
    pub vehicles: Vec<VehicleRun>,
    /// SUMO seconds from the first departure to the last controlled step.
    pub seconds: f64,
    /// Step length (s).
    pub step_length: f64,
    /// Broadcast delivery: the objects of the step's messages, each counted once (None:
    /// unicast, where the vehicles' rows count what was sent to each).
    pub broadcast_objects: Option<u64>,
    /// Broadcast delivery: their bytes, each message priced once.
    pub broadcast_bytes: Option<u64>,
    /// Bytes the city put on the air, after its cap (unicast: every vehicle's messages;
    /// broadcast: each step's message once).
    pub air_bytes: u64,
    /// The most bytes the city put on the air in one step.
    pub peak_step_bytes: u32,
}

/// A city that sends what it is given (the vehicle's share of a broadcast).
struct Given(CityChoice);

impl CityPolicy for Given {
    fn decide(&mut self, _input: &CityInput) -> CityChoice {
        self.0.clone()
    }
}

/// A controlled vehicle while it drives.
struct Member {
    id: String,
    world: SumoWorld<'static>,
    episode: Episode,
    vehicle: TablePolicy,
    city: Box<dyn CityPolicy + Send>,
    trace: Vec<StepRecord>,
    /// How the world said its last move ended.
    ending: Ending,
    /// What the city's cap did to it so far.
    cap: CapCounts,
}

/// How a vehicle's step shares the city's channel.
enum Share<'a> {
    /// Unicast: its own city decides; the bytes the city has left this step (None: no cap).
    Own(Option<u32>),
    /// Broadcast: the persons of the step's message, and how many of the persons chosen for
    /// this vehicle the cap cut from it.
    Broadcast(&'a HashSet<String>, u32),
}

impl Member {
    /// Ends its run.
    fn finish(self, version: &str) -> VehicleRun {
        let Member {
            id,
            world,
            episode,
            mut vehicle,
            mut city,
            trace,
            cap,
            ..
        } = self;
        let totals = episode.finish(city.as_mut(), &mut vehicle);
        VehicleRun {
            id,
            run: world.into_run(totals, trace, version.to_string()),
            cap,
        }
    }

    /// Takes control of vehicle `id`, which just departed.
    fn take(
        bridge: &Bridge,
        common: &Common,
        id: &str,
        seeds: (u64, u64),
        make: &mut MakePair,
    ) -> Result<Member> {
        let route = bridge.fleet_take(id, common.setup.sense_radius)?;
        super::cosim::warn_vtype(&route, id, common.cfg);
        let link = Link::Fleet {
            seen: None,
            speed: None,
        };
        let (mut world, _) = world_of(link, common, id, route, seeds)?;
        if common.cfg.city.delivery == Delivery::Broadcast {
            world.channel.set_bandwidth(None); // the cap is the broadcast's
        }
        let (vehicle, city) = make()?;
        Ok(Member {
            id: id.to_string(),
            world,
            episode: Episode::default(),
            vehicle,
            city,
            trace: Vec::new(),
            ending: Ending::Continue,
            cap: CapCounts::default(),
        })
    }

    /// Observes the step (None: it has left the network).
    fn observe(&mut self, bridge: &Bridge) -> Result<Option<Sight>> {
        let seen = bridge.fleet_observe(&self.id)?;
        self.world.link = Link::Fleet {
            seen: Some(seen),
            speed: None,
        };
        self.world.observe()
    }

    /// Takes its step on `sight`, its own city deciding (unicast) or receiving the persons of
    /// the step's broadcast; returns its id, commanded speed and the bytes its own message
    /// put on the air.
    fn step(&mut self, rules: &Rules, sight: &Sight, share: Share) -> Result<(String, f64, u32)> {
        let mut given;
        let city: &mut dyn CityPolicy = match share {
            Share::Broadcast(names, _) => {
                let mine: Vec<Detection> = if sight.zone == crate::domain::Zone::In {
                    let w = &self.world;
                    w.seen()
                        .iter()
                        .filter(|o| w.person_name(o.id).is_some_and(|n| names.contains(n)))
                        .copied()
                        .collect()
                } else {
                    Vec::new()
                };
                given = Given(CityChoice::Objects(mine));
                &mut given
            }
            Share::Own(left) => {
                if left.is_some() {
                    self.world.channel.set_bandwidth(left);
                }
                self.city.as_mut()
            }
        };
        let (record, ending) =
            self.episode
                .step(&mut self.world, rules, city, &mut self.vehicle, sight)?;
        let (capped, bytes) = match share {
            Share::Broadcast(_, cut) => (cut, 0),
            Share::Own(_) => {
                let sent = self.world.channel.sent();
                (sent.capped, sent.bytes)
            }
        };
        self.cap.air_bytes += bytes as u64;
        self.cap.capped += capped as u64;
        let j = &record.judgement;
        if capped > 0 && j.true_violation && record.in_city_range {
            self.cap.lost_violations += 1;
        }
        self.trace.push(record);
        self.ending = ending;
        let speed = match self.world.link {
            Link::Fleet { speed, .. } => speed.unwrap_or(0.0),
            Link::Own(_) => 0.0,
        };
        Ok((self.id.clone(), speed, bytes))
    }
}

/// The persons of a broadcast step chosen for each vehicle (in `members`' order): what `city`
/// chose for it on its state (a table city), or what the city chose once over every person its
/// cameras see that this vehicle's frame holds (a standard city; `ids` numbers persons
/// fleet-wide, as its generation rules need).
fn broadcast_choice(
    city: &mut dyn CityPolicy,
    standard: bool,
    members: &[(Member, Sight)],
    rules: &Rules,
    ids: &mut HashMap<String, u64>,
) -> Vec<Vec<String>> {
    let Some(now) = members.first().map(|(_, s)| s.now) else {
        return Vec::new();
    };
    let name = |m: &Member, o: &Detection| m.world.person_name(o.id).map(String::from);
    if standard {
        let mut everyone: Vec<Detection> = Vec::new();
        let mut names = Vec::new();
        for (m, _) in members {
            for o in m.world.seen() {
                let Some(n) = name(m, o) else { continue };
                let next = ids.len() as u64;
                let id = *ids.entry(n.clone()).or_insert(next);
                if !everyone.iter().any(|e| e.id == id) {
                    everyone.push(Detection { id, ..*o });
                    names.push(n);
                }
            }
        }
        let input = CityInput {
            state: 0,
            acts: true,
            now,
            seen: &everyone,
        };
        let mut chosen = HashSet::new();
        if let CityChoice::Objects(objects) = city.decide(&input) {
            for o in objects {
                if let Some(k) = everyone.iter().position(|e| e.id == o.id) {
                    chosen.insert(names[k].clone());
                }
            }
        }
        let of = |m: &Member| -> Vec<String> {
            let seen = m.world.seen().iter().filter_map(|o| name(m, o));
            seen.filter(|n| chosen.contains(n)).collect()
        };
        return members.iter().map(|(m, _)| of(m)).collect();
    }
    let mut message = Vec::new();
    let mut each = Vec::new();
    for (m, sight) in members {
        let input = CityInput {
            state: rules.city_states.index(sight.zone, sight.nearest),
            acts: rules.city_acts(sight.zone, sight.nearest),
            now: sight.now,
            seen: m.world.seen(),
        };
        match city.decide(&input) {
            CityChoice::Table(action) => {
                frame::city_message(m.world.city_frame(), action, &mut message)
            }
            CityChoice::Full => message.clone_from(&m.world.city_frame().objects),
            CityChoice::Objects(o) => message = o,
        }
        each.push(message.iter().filter_map(|o| name(m, o)).collect());
    }
    each
}

/// The order the city serves the vehicles of a step in: nearest hazard the city sees ahead of
/// the vehicle first, vehicles without one after, ties in order of departure.
fn urgency(members: &[(Member, Sight)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..members.len()).collect();
    let far = |i: &usize| members[*i].1.nearest.unwrap_or(f64::INFINITY);
    order.sort_by(|a, b| far(a).total_cmp(&far(b)));
    order
}

/// How many object reports one message of at most `cap` bytes carries (None: no cap).
fn reports_in(cap: Option<u32>, rules: &Rules) -> usize {
    let Some(cap) = cap else {
        return usize::MAX;
    };
    let (h, o) = (
        rules.message.header_bits as u64,
        rules.message.object_bits.max(1) as u64,
    );
    ((cap as u64 * 8).saturating_sub(h) / o) as usize
}

/// A broadcast step's message under the city's cap: the union of `chosen` in `order`, cut to
/// the first `fits` persons.
fn broadcast_message(chosen: &[Vec<String>], order: &[usize], fits: usize) -> Broadcast {
    let mut union: Vec<&String> = Vec::new();
    for &i in order {
        for n in &chosen[i] {
            if !union.contains(&n) {
                union.push(n);
            }
        }
    }
    let n = union.len();
    let kept: HashSet<String> = union.into_iter().take(fits).cloned().collect();
    let cut = chosen
        .iter()
        .map(|c| c.iter().filter(|n| !kept.contains(*n)).count() as u32)
        .collect();
    (kept, n, cut)
}

/// A broadcast step's message: the persons kept under the cap, how many persons the union
/// chose before the cap, and per vehicle how many of its chosen persons the cap cut.
type Broadcast = (HashSet<String>, usize, Vec<u32>);

/// What the city put on the air over a fleet run.
#[derive(Debug, Default)]
struct Air {
    /// Broadcast: objects and bytes chosen (before the cap), each message priced once.
    chosen: (u64, u64),
    /// Bytes on the air, after the cap.
    bytes: u64,
    /// The most bytes on the air in one step.
    peak: u32,
}

impl Air {
    /// One step of every vehicle that sees it, served in [`urgency`] order under the city's
    /// cap (`broadcast`: the step's one message); returns the speeds, in `seeing`'s order.
    fn serve(
        &mut self,
        seeing: &mut [(Member, Sight)],
        rules: &Rules,
        cap: Option<u32>,
        broadcast: Option<&Broadcast>,
    ) -> Result<Vec<(String, f64)>> {
        let mut speeds = vec![(String::new(), 0.0); seeing.len()];
        let mut used = 0u32;
        if let Some((kept, union, _)) = broadcast {
            used = rules.message.bytes(kept.len() as u32);
            self.chosen.0 += *union as u64;
            self.chosen.1 += rules.message.bytes(*union as u32) as u64;
        }
        for i in urgency(seeing) {
            let share = match broadcast {
                // A vehicle out of range receives no broadcast: nothing was cut from it.
                Some((kept, _, cut)) => {
                    let reached = seeing[i].1.zone == crate::domain::Zone::In;
                    Share::Broadcast(kept, if reached { cut[i] } else { 0 })
                }
                None => Share::Own(cap.map(|c| c.saturating_sub(used))),
            };
            let (m, sight) = &mut seeing[i];
            let (id, speed, bytes) = m.step(rules, sight, share)?;
            used += bytes;
            speeds[i] = (id, speed);
        }
        self.bytes += used as u64;
        self.peak = self.peak.max(used);
        Ok(speeds)
    }
}

/// The seeds of the `k`-th vehicle to depart: the setup's for the first (a fleet of one runs
/// as the single EV does), derived from them for the others.
fn seeds_of(setup: &Setup, k: u64) -> (u64, u64) {
    let (c, p) = (setup.channel_seed, setup.perception_seed);
    if k == 0 {
        (c, p)
    } else {
        (crate::seed::derive(c, &[k]), crate::seed::derive(p, &[k]))
    }
}

/// The outcome of the last moves: SUMO's collisions, arrivals and endings; the vehicles whose
/// run ended there go to `done`.
fn settle(
    active: Vec<Member>,
    stepped: &FleetStepped,
    version: &str,
    done: &mut Vec<VehicleRun>,
) -> Vec<Member> {
    let mut still = Vec::new();
    for mut m in active {
        let mine: Vec<Collision> = stepped
            .collisions
            .iter()
            .filter(|c| c.collider == m.id || c.victim == m.id)
            .cloned()
            .collect();
        m.world.count_collisions(mine);
        let ending = if stepped.arrived.contains(&m.id) {
            Ending::Arrived
        } else {
            m.ending
        };
        if m.episode.conclude(m.city.as_mut(), &mut m.vehicle, ending) {
            done.push(m.finish(version));
        } else {
            still.push(m);
        }
    }
    still
}

/// Every vehicle `--ev` names must have departed.
fn check_departed(fleet: &Fleet, done: &[VehicleRun]) -> Result<()> {
    match fleet
        .ids
        .iter()
        .find(|id| !done.iter().any(|v| &v.id == *id))
    {
        Some(id) => Err(Error::input(
            format!("--ev {id}"),
            "never departed before the end of the simulation (check the route files)",
        )),
        None => Ok(()),
    }
}

/// Every active vehicle's observation of this step; the vehicles SUMO no longer drives are
/// finished into `done`.
fn look(
    active: &mut Vec<Member>,
    bridge: &Bridge,
    version: &str,
    done: &mut Vec<VehicleRun>,
) -> Result<Vec<(Member, Sight)>> {
    let mut seeing = Vec::new();
    for mut m in active.drain(..) {
        match m.observe(bridge)? {
            Some(sight) => seeing.push((m, sight)),
            None => done.push(m.finish(version)),
        }
    }
    Ok(seeing)
}

/// Runs one co-simulation controlling `fleet`; `make` gives each vehicle its policies.
pub fn run_fleet(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    fleet: &Fleet,
    make: &mut MakePair,
) -> Result<FleetRun> {
    let rules = Rules::from(cfg);
    let Started {
        mut bridge,
        version,
        cameras,
        step_length,
        end,
    } = start(runtime, setup)?;
    bridge.fleet_setup(&fleet.ids, &fleet.vtype)?;
    let common = Common::of(setup, cfg, &cameras, (step_length, end));
    let (mut active, mut done): (Vec<Member>, Vec<VehicleRun>) = (Vec::new(), Vec::new());
    let mut speeds: Vec<(String, f64)> = Vec::new();
    let (mut taken, mut typed, mut first, mut last) = (0u64, 0, None, 0.0);
    let mut shared = match cfg.city.delivery {
        Delivery::Broadcast => Some(make()?.1),
        Delivery::Unicast => None,
    };
    let (mut ids, mut air) = (HashMap::new(), Air::default());
    let cap = cfg.channel.bandwidth_bytes_per_step;
    loop {
        let stepped = bridge.fleet_step(std::mem::take(&mut speeds))?;
        active = settle(active, &stepped, &version, &mut done);
        for id in &stepped.departed {
            if !fleet.ids.contains(id) {
                if !fleet.room(typed) {
                    continue; // SUMO keeps it
                }
                typed += 1;
            }
            let seeds = seeds_of(setup, taken);
            taken += 1;
            active.push(Member::take(&bridge, &common, id, seeds, make)?);
        }
        let t = stepped.time;
        let all_listed = (fleet.vtype.is_empty() || !fleet.room(typed))
            && taken as usize - typed >= fleet.ids.len();
        if (end >= 0.0 && t >= end) || stepped.expected == 0 || (all_listed && active.is_empty()) {
            break;
        }
        let mut seeing = look(&mut active, &bridge, &version, &mut done)?;
        let message = shared.as_mut().map(|city| {
            let chosen = broadcast_choice(city.as_mut(), fleet.standard, &seeing, &rules, &mut ids);
            broadcast_message(&chosen, &urgency(&seeing), reports_in(cap, &rules))
        });
        speeds = air.serve(&mut seeing, &rules, cap, message.as_ref())?;
        active.extend(seeing.into_iter().map(|(m, _)| m));
        if !speeds.is_empty() {
            first.get_or_insert(t - step_length);
            last = t;
        }
    }
    done.extend(active.into_iter().map(|m| m.finish(&version)));
    if let Some(city) = shared.as_mut() {
        city.end_run();
    }
    bridge.close()?;
    check_departed(fleet, &done)?;
    let mut vehicles = done;
    vehicles.sort_by(|a, b| a.run.depart_time.total_cmp(&b.run.depart_time));
    Ok(FleetRun {
        vehicles,
        seconds: first.map_or(0.0, |f| last - f),
        step_length,
        broadcast_objects: shared.is_some().then_some(air.chosen.0),
        broadcast_bytes: shared.is_some().then_some(air.chosen.1),
        air_bytes: air.bytes,
        peak_step_bytes: air.peak,
    })
}
