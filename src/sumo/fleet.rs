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
}

/// One vehicle's run in a fleet.
pub struct VehicleRun {
    /// Its SUMO id.
    pub id: String,
    /// Its run, as a single EV's.
    pub run: CosimRun,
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
            ..
        } = self;
        let totals = episode.finish(city.as_mut(), &mut vehicle);
        VehicleRun {
            id,
            run: world.into_run(totals, trace, version.to_string()),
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
        let link = Link::Fleet {
            seen: None,
            speed: None,
        };
        let (world, _) = world_of(link, common, id, route, seeds)?;
        let (vehicle, city) = make()?;
        Ok(Member {
            id: id.to_string(),
            world,
            episode: Episode::default(),
            vehicle,
            city,
            trace: Vec::new(),
            ending: Ending::Continue,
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
    /// the step's broadcast (`broadcast`); returns its id and commanded speed.
    fn step(
        &mut self,
        rules: &Rules,
        sight: &Sight,
        broadcast: Option<&HashSet<String>>,
    ) -> Result<(String, f64)> {
        let mut given;
        let city: &mut dyn CityPolicy = match broadcast {
            Some(names) => {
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
            None => self.city.as_mut(),
        };
        let (record, ending) =
            self.episode
                .step(&mut self.world, rules, city, &mut self.vehicle, sight)?;
        self.trace.push(record);
        self.ending = ending;
        let speed = match self.world.link {
            Link::Fleet { speed, .. } => speed.unwrap_or(0.0),
            Link::Own(_) => 0.0,
        };
        Ok((self.id.clone(), speed))
    }
}

/// The persons of a broadcast step: the union of what `city` chose for each vehicle (a table
/// city, on each vehicle's state) or of what it chose once over every person its cameras see
/// (a standard city; `ids` numbers persons fleet-wide, as its generation rules need).
fn broadcast_choice(
    city: &mut dyn CityPolicy,
    standard: bool,
    members: &[(Member, Sight)],
    rules: &Rules,
    ids: &mut HashMap<String, u64>,
) -> HashSet<String> {
    let mut union = HashSet::new();
    let Some(now) = members.first().map(|(_, s)| s.now) else {
        return union;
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
        if let CityChoice::Objects(chosen) = city.decide(&input) {
            for o in chosen {
                if let Some(k) = everyone.iter().position(|e| e.id == o.id) {
                    union.insert(names[k].clone());
                }
            }
        }
        return union;
    }
    let mut message = Vec::new();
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
        union.extend(message.iter().filter_map(|o| name(m, o)));
    }
    union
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
    let (mut taken, mut first, mut last) = (0u64, None, 0.0);
    let mut shared = match cfg.city.delivery {
        Delivery::Broadcast => Some(make()?.1),
        Delivery::Unicast => None,
    };
    let (mut ids, mut sent) = (HashMap::new(), (0u64, 0u64));
    loop {
        let stepped = bridge.fleet_step(std::mem::take(&mut speeds))?;
        active = settle(active, &stepped, &version, &mut done);
        for id in &stepped.departed {
            let seeds = seeds_of(setup, taken);
            taken += 1;
            active.push(Member::take(&bridge, &common, id, seeds, make)?);
        }
        let t = stepped.time;
        let all_listed = fleet.vtype.is_empty() && taken as usize >= fleet.ids.len();
        if (end >= 0.0 && t >= end) || stepped.expected == 0 || (all_listed && active.is_empty()) {
            break;
        }
        let mut seeing = Vec::new();
        for mut m in active.drain(..) {
            match m.observe(&bridge)? {
                Some(sight) => seeing.push((m, sight)),
                None => done.push(m.finish(&version)),
            }
        }
        let union = shared
            .as_mut()
            .map(|city| broadcast_choice(city.as_mut(), fleet.standard, &seeing, &rules, &mut ids));
        if let Some(u) = &union {
            sent.0 += u.len() as u64;
            sent.1 += rules.message.bytes(u.len() as u32) as u64;
        }
        for (mut m, sight) in seeing {
            speeds.push(m.step(&rules, &sight, union.as_ref())?);
            active.push(m);
        }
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
        broadcast_objects: shared.is_some().then_some(sent.0),
        broadcast_bytes: shared.is_some().then_some(sent.1),
    })
}
