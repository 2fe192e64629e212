//! The one loop that drives SUMO, for 1..N controlled vehicles: the single EV (`goalcom sumo`,
//! [`run_one`]; `train sumo`'s learners, `alone`) is a fleet of one; fleets are
//! `goalcom sumo --ev a,b,c`, `--ev-type TYPE` ([`run_fleet`]). Each vehicle is taken when it
//! departs and released when it arrives; it has its own [`SumoWorld`] (path, frames, channel,
//! sensor draws, reports), its own policies and its own [`Episode`], so every vehicle's step
//! is the one step of [`crate::pipeline`]. One SUMO step serves them all: every vehicle
//! observes the same SUMO state, decides, and leaves its speed; then SUMO advances once with
//! every speed set. A vehicle's run ends when it arrives, leaves the network, or at SUMO's
//! end (its world says when: the step observed at the end time is its last); a vehicle SUMO
//! has teleported never arrives (each teleport is counted; its arrival ends its run as a
//! stop, docs/sumo.md "Teleports are failures"); the loop ends
//! when no vehicle drives and every listed one was taken, or at SUMO's end (without one: when
//! nothing is left to run), and a listed vehicle that never departed is an error naming it.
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
//! That one city also learns every vehicle's steps (a vehicle's last step just before it
//! decides for it) and is given their records, as a unicast city is its own vehicle's (the
//! core's cities do neither; a Python city's rewards and reward hook need them). Free-space
//! reports are unicast only.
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

use super::bridge::{Bridge, Collision, FleetStepped, Observation};
use super::cosim::{start, world_of, Common, CosimRun, Setup, Started, SumoWorld, GUI_ZOOM};
use super::runtime::{Backend, Runtime};
use crate::agent::learning::{Policy, TablePolicy};
use crate::error::{Error, Result};
use crate::frame::{self, Detection};
use crate::grid::config::Delivery;
use crate::grid::config::GridConfig;
use crate::objects::ObjectRow;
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

/// A city that sends what it is given (the vehicle's share of a broadcast), and passes what
/// the vehicle's step teaches (its rewards, its record) to the broadcast's one city, which
/// chose it.
struct Given<'c>(CityChoice, &'c mut dyn CityPolicy);

impl CityPolicy for Given<'_> {
    fn decide(&mut self, _input: &CityInput) -> Result<CityChoice> {
        Ok(self.0.clone())
    }

    fn learn(
        &mut self,
        state: usize,
        action: crate::domain::CityAction,
        r: f64,
        next: Option<usize>,
    ) {
        self.1.learn(state, action, r, next);
    }

    fn record(&mut self, record: &StepRecord) {
        self.1.record(record);
    }
}

/// A vehicle's policies for its run: its own, or lent by the caller ([`Lent`]).
pub(crate) type Pair<'p> = (Box<dyn Policy + 'p>, Box<dyn CityPolicy + 'p>);

/// Gives each vehicle its policies as it is taken (its id; empty: the broadcast's one city).
type MakeAny<'m, 'p> = dyn FnMut(&str) -> Result<Pair<'p>> + 'm;

/// A policy lent to one vehicle's run: the caller keeps what it learns (`train sumo`'s
/// learners, as vehicle and as city).
pub(crate) struct Lent<'a, P: ?Sized>(pub(crate) &'a mut P);

impl<P: Policy + ?Sized> Policy for Lent<'_, P> {
    fn act(&mut self, state: usize) -> usize {
        self.0.act(state)
    }

    fn learn(&mut self, state: usize, action: usize, r: f64, next: Option<usize>) {
        self.0.learn(state, action, r, next);
    }

    fn end_run(&mut self) {
        self.0.end_run();
    }

    fn sees(&self) -> bool {
        self.0.sees()
    }

    fn see(&mut self, view: &crate::frame::VehicleView) {
        self.0.see(view);
    }

    fn record(&mut self, record: &StepRecord) {
        self.0.record(record);
    }

    fn draws(&self) -> bool {
        self.0.draws()
    }

    fn draw(&mut self, rows: &[ObjectRow], scene: Option<&str>) {
        self.0.draw(rows, scene);
    }
}

/// A controlled vehicle while it drives.
struct Member<'p> {
    id: String,
    world: SumoWorld,
    episode: Episode,
    vehicle: Box<dyn Policy + 'p>,
    city: Box<dyn CityPolicy + 'p>,
    trace: Vec<StepRecord>,
    /// Its objects log's rows (with `Setup::objects`).
    objects: Option<Vec<ObjectRow>>,
    /// How the world said its last move ended.
    ending: Ending,
    /// What the city's cap did to it so far.
    cap: CapCounts,
    /// The speed of its lane changes (m/s).
    change_speed: f64,
}

/// How a vehicle's step shares the city's channel.
enum Share<'a> {
    /// Unicast: its own city decides; the bytes the city has left this step (None: no cap).
    Own(Option<u32>),
    /// Broadcast: the persons of the step's message, how many of the persons chosen for this
    /// vehicle the cap cut from it, and the one city that chose them.
    Broadcast(&'a HashSet<String>, u32, &'a mut dyn CityPolicy),
}

impl<'p> Member<'p> {
    /// Ends its run.
    fn finish(self, version: &str) -> VehicleRun {
        let Member {
            id,
            world,
            episode,
            mut vehicle,
            mut city,
            trace,
            objects,
            cap,
            ..
        } = self;
        let totals = episode.finish(city.as_mut(), vehicle.as_mut());
        VehicleRun {
            id,
            run: world.into_run(totals, (trace, objects), version.to_string()),
            cap,
        }
    }

    /// Takes control of vehicle `id`, which just departed (with `gui`: the one sumo-gui
    /// follows).
    fn take(
        bridge: &Bridge,
        common: &Common,
        id: &str,
        (seeds, gui): ((u64, u64), bool),
        make: &mut MakeAny<'_, 'p>,
    ) -> Result<Member<'p>> {
        let setup = common.setup;
        let change_speed = common.cfg.vehicle.slow_speed / common.cfg.road.step_seconds;
        let radius = setup.sense_radius;
        let route = bridge.fleet_take(id, radius, change_speed, setup.driving.sumo_lane_changes)?;
        super::cosim::warn_vtype(&route, id, common.cfg);
        if gui {
            let discs: Vec<_> = common
                .cameras
                .iter()
                .map(|c| (c.id.clone(), c.x, c.y, c.range))
                .collect();
            bridge.gui_setup(&discs, GUI_ZOOM)?;
        }
        let mut world = world_of(common, id, route, seeds, gui)?;
        if common.cfg.city.delivery == Delivery::Broadcast {
            world.channel.set_bandwidth(None); // the cap is the broadcast's
        }
        let (vehicle, city) = make(id)?;
        Ok(Member {
            id: id.to_string(),
            world,
            episode: Episode::default(),
            vehicle,
            city,
            trace: Vec::new(),
            objects: common.setup.objects.then(Vec::new),
            ending: Ending::Continue,
            cap: CapCounts::default(),
            change_speed,
        })
    }

    /// Observes the step, `seen` (None: it has left the network).
    fn observe(&mut self, bridge: &Bridge, seen: Observation) -> Result<Option<Sight>> {
        let _p = super::profile::section("rust.observe");
        self.world.seen = Some(seen);
        if self.world.off_path() {
            let route = bridge.fleet_replan(&self.id, self.change_speed)?;
            self.world.replan(route, &self.id)?;
        }
        self.world.observe()
    }

    /// Takes its step on `sight`, its own city deciding (unicast) or receiving the persons of
    /// the step's broadcast; returns its id, commanded speed and the bytes its own message
    /// put on the air.
    fn step(&mut self, rules: &Rules, sight: &Sight, share: Share) -> Result<(String, f64, u32)> {
        let _p = super::profile::section("rust.step");
        let mut given;
        let cut = match &share {
            Share::Broadcast(_, cut, _) => Some(*cut),
            Share::Own(_) => None,
        };
        let city: &mut dyn CityPolicy = match share {
            Share::Broadcast(names, _, shared) => {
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
                given = Given(CityChoice::Objects(mine), shared);
                &mut given
            }
            Share::Own(left) => {
                if left.is_some() {
                    self.world.channel.set_bandwidth(left);
                }
                self.city.as_mut()
            }
        };
        let vehicle = self.vehicle.as_mut();
        let (mut record, ending) =
            self.episode
                .step(&mut self.world, rules, city, vehicle, sight)?;
        record.lane = self.world.lane;
        let (capped, bytes) = match cut {
            Some(cut) => (cut, 0),
            None => {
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
        if let Some(out) = self.objects.as_mut() {
            self.world.log_objects(&record, out);
        }
        self.ending = ending;
        Ok((self.id.clone(), self.world.speed, bytes))
    }
}

/// The persons of a broadcast step chosen for each vehicle (in `members`' order): what `city`
/// chose for it on its state (a table city, which first learns the vehicle's last step as a
/// city of its own would), or what the city chose once over every person its cameras see that
/// this vehicle's frame holds (a standard city; `ids` numbers persons fleet-wide, as its
/// generation rules need).
fn broadcast_choice(
    city: &mut dyn CityPolicy,
    standard: bool,
    members: &mut [(Member, Sight)],
    rules: &Rules,
    ids: &mut HashMap<String, u64>,
) -> Result<Vec<Vec<String>>> {
    let Some(now) = members.first().map(|(_, s)| s.now) else {
        return Ok(Vec::new());
    };
    let name = |m: &Member, o: &Detection| m.world.person_name(o.id).map(String::from);
    if standard {
        let mut everyone: Vec<Detection> = Vec::new();
        let mut names = Vec::new();
        for (m, _) in members.iter() {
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
            ev: crate::frame::EgoState::default(),
            load: 0,
        };
        let mut chosen = HashSet::new();
        if let CityChoice::Objects(objects) = city.decide(&input)? {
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
        return Ok(members.iter().map(|(m, _)| of(m)).collect());
    }
    let mut message = Vec::new();
    let mut each = Vec::new();
    for (m, sight) in members {
        let state = rules.city_states.index(sight.zone, sight.nearest);
        m.episode.learn_city(city, state);
        let input = CityInput {
            state,
            acts: rules.city_acts(sight.zone, sight.nearest),
            now: sight.now,
            seen: m.world.seen(),
            ev: m.world.city_frame().ev,
            load: m.world.load(),
        };
        match city.decide(&input)? {
            CityChoice::Table(action) => {
                frame::city_message(m.world.city_frame(), action, &mut message)
            }
            CityChoice::Full => message.clone_from(&m.world.city_frame().objects),
            CityChoice::Objects(o) => message = o,
        }
        each.push(message.iter().filter_map(|o| name(m, o)).collect());
    }
    Ok(each)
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
    /// cap (`broadcast`: the step's one message and the city that chose it); returns the
    /// speeds, in `seeing`'s order.
    fn serve(
        &mut self,
        seeing: &mut [(Member, Sight)],
        rules: &Rules,
        cap: Option<u32>,
        mut broadcast: Option<(&Broadcast, &mut dyn CityPolicy)>,
    ) -> Result<Vec<(String, f64)>> {
        let mut speeds = vec![(String::new(), 0.0); seeing.len()];
        let mut used = 0u32;
        if let Some(((kept, union, _), _)) = broadcast.as_ref() {
            used = rules.message.bytes(kept.len() as u32);
            self.chosen.0 += *union as u64;
            self.chosen.1 += rules.message.bytes(*union as u32) as u64;
        }
        for i in urgency(seeing) {
            let share = match broadcast.as_mut() {
                // A vehicle out of range receives no broadcast: nothing was cut from it.
                Some(((kept, _, cut), city)) => {
                    let reached = seeing[i].1.zone == crate::domain::Zone::In;
                    Share::Broadcast(kept, if reached { cut[i] } else { 0 }, &mut **city)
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

/// The outcome of the last moves: SUMO's collisions, teleports, arrivals and endings; the
/// vehicles whose run ended there go to `done`. A vehicle SUMO has teleported never arrives
/// (its arrival ends its run as a stop). The last step's record and rewards go to its city
/// (`shared`: the broadcast's one city).
fn settle<'p>(
    active: Vec<Member<'p>>,
    (stepped, rules): (&FleetStepped, &Rules),
    (version, mut shared): (&str, Option<&mut (dyn CityPolicy + 'p)>),
    done: &mut Vec<VehicleRun>,
) -> Vec<Member<'p>> {
    let _p = super::profile::section("rust.settle");
    let mut still = Vec::new();
    for mut m in active {
        let mine: Vec<Collision> = stepped
            .collisions
            .iter()
            .filter(|c| c.collider == m.id || c.victim == m.id)
            .cloned()
            .collect();
        let hit = mine.iter().any(|c| c.with_person);
        if let Some(last) = m.trace.last_mut() {
            if let Some(v) = SumoWorld::standing_violation(last, rules, hit) {
                m.episode.rejudge_last(last, rules, v);
            }
        }
        m.world.count_collisions(mine);
        m.world
            .count_teleports(stepped.teleported.iter().filter(|v| **v == m.id).count());
        // A vehicle SUMO teleported did not drive there: its run ends, but not as an arrival.
        let ending = match stepped.arrived.contains(&m.id) {
            true if m.world.teleported() => Ending::Stopped,
            true => Ending::Arrived,
            false => m.ending,
        };
        let city: &mut dyn CityPolicy = match shared.as_deref_mut() {
            Some(shared) => shared,
            None => m.city.as_mut(),
        };
        if m.episode.conclude(city, m.vehicle.as_mut(), ending) {
            done.push(m.finish(version));
        } else {
            still.push(m);
        }
    }
    still
}

/// Every active vehicle's observation of this step; the vehicles SUMO no longer drives are
/// finished into `done`.
fn look<'p>(
    active: &mut Vec<Member<'p>>,
    bridge: &Bridge,
    version: &str,
    done: &mut Vec<VehicleRun>,
) -> Result<Vec<(Member<'p>, Sight)>> {
    let mut seeing = Vec::new();
    // One crossing for the whole fleet, unless SUMO's own lane changes may have a vehicle's
    // path planned afresh, which the next vehicle's observation sees: then one at a time.
    let one_by_one = active.is_empty() || active.iter().any(|m| m.world.replans());
    let batch = match one_by_one {
        true => Vec::new(),
        false => {
            let ids: Vec<&str> = active.iter().map(|m| m.id.as_str()).collect();
            bridge.fleet_observe_all(&ids)?
        }
    };
    let mut batch = batch.into_iter();
    for mut m in active.drain(..) {
        let seen = match batch.next() {
            Some(seen) => seen,
            None => bridge
                .fleet_observe_all(&[&m.id])?
                .pop()
                .unwrap_or_default(),
        };
        match m.observe(bridge, seen)? {
            Some(sight) => seeing.push((m, sight)),
            None => done.push(m.finish(version)),
        }
    }
    Ok(seeing)
}

/// The one SUMO loop's state over a run of 1..N controlled vehicles.
struct Driver<'s, 'p> {
    common: Common<'s>,
    fleet: &'s Fleet,
    rules: Rules,
    version: String,
    active: Vec<Member<'p>>,
    done: Vec<VehicleRun>,
    /// Vehicles taken so far, and how many of them by vType.
    taken: (u64, usize),
    /// The listed vehicles SUMO has loaded (for the error when one never departs).
    loaded: HashSet<String>,
    /// Broadcast delivery: the one city of every vehicle.
    shared: Option<Box<dyn CityPolicy + 'p>>,
    /// Broadcast with a standard city: persons numbered fleet-wide.
    ids: HashMap<String, u64>,
    air: Air,
    /// The label of the first controlled step and the SUMO time of the last.
    span: (Option<f64>, f64),
    /// The vehicles whose next lane change starts in the coming SUMO step.
    changes: Vec<String>,
}

impl<'p> Driver<'_, 'p> {
    /// After a SUMO step: the last moves settled, the vehicles that departed taken (none after
    /// SUMO's end); true when the run is over: no vehicle is driving, and every listed one
    /// has been taken, or SUMO's end is reached (without an end: nothing is left to run).
    fn after(
        &mut self,
        bridge: &Bridge,
        stepped: &FleetStepped,
        make: &mut MakeAny<'_, 'p>,
    ) -> Result<bool> {
        let active = std::mem::take(&mut self.active);
        self.active = settle(
            active,
            (stepped, &self.rules),
            (&self.version, self.shared.as_deref_mut()),
            &mut self.done,
        );
        self.loaded.extend(stepped.loaded.iter().cloned());
        let (t, end) = (stepped.time, self.common.end);
        if end < 0.0 || t <= end {
            for id in &stepped.departed {
                self.take(bridge, id, make)?;
            }
        }
        let (fleet, typed) = (self.fleet, self.taken.1);
        let all_listed = (fleet.vtype.is_empty() || !fleet.room(typed))
            && self.taken.0 as usize - typed >= fleet.ids.len();
        let ended = if end >= 0.0 {
            t >= end
        } else {
            stepped.expected == 0
        };
        Ok(self.active.is_empty() && (all_listed || ended))
    }

    /// Takes vehicle `id`, which just departed, if it is one to control and there is room.
    fn take(&mut self, bridge: &Bridge, id: &str, make: &mut MakeAny<'_, 'p>) -> Result<()> {
        let _p = super::profile::section("rust.take");
        if !self.fleet.ids.iter().any(|i| i == id) {
            if !self.fleet.room(self.taken.1) {
                return Ok(()); // SUMO keeps it
            }
            self.taken.1 += 1;
        }
        let k = self.taken.0;
        self.taken.0 += 1;
        let setup = self.common.setup;
        // sumo-gui follows the first vehicle (fleets run without it: `--gui` is refused)
        let gui = k == 0 && matches!(setup.backend, Backend::Traci { gui: true });
        let m = Member::take(bridge, &self.common, id, (seeds_of(setup, k), gui), make)?;
        self.active.push(m);
        Ok(())
    }

    /// One step of every vehicle still driving at SUMO time `t` (sumo-gui painted before SUMO
    /// advances); returns their speeds.
    fn serve(&mut self, bridge: &Bridge, t: f64) -> Result<Vec<(String, f64)>> {
        let _p = super::profile::section("rust.serve");
        let mut seeing = look(&mut self.active, bridge, &self.version, &mut self.done)?;
        let (rules, cap) = (
            &self.rules,
            self.common.cfg.channel.bandwidth_bytes_per_step,
        );
        let message = self.shared.as_mut().map(|city| {
            let standard = self.fleet.standard;
            let chosen =
                broadcast_choice(city.as_mut(), standard, &mut seeing, rules, &mut self.ids)?;
            Ok(broadcast_message(
                &chosen,
                &urgency(&seeing),
                reports_in(cap, rules),
            ))
        });
        let message = message.transpose()?;
        let shared = self.shared.as_deref_mut();
        let broadcast = message
            .as_ref()
            .zip(shared.map(|c| c as &mut dyn CityPolicy));
        let speeds = self.air.serve(&mut seeing, rules, cap, broadcast)?;
        for (m, _) in &seeing {
            if m.world.change_now {
                self.changes.push(m.id.clone());
            }
        }
        for (mut m, _) in seeing {
            m.world.paint(bridge)?;
            self.active.push(m);
        }
        if !speeds.is_empty() {
            self.span.0.get_or_insert(t - self.common.step_length);
            self.span.1 = t;
        }
        Ok(speeds)
    }

    /// Every vehicle `--ev` names must have departed (`t`: SUMO's time at the end).
    fn check_departed(&self, t: f64) -> Result<()> {
        let missing = self
            .fleet
            .ids
            .iter()
            .find(|id| !self.done.iter().any(|v| &v.id == *id));
        let Some(id) = missing else {
            return Ok(());
        };
        let why = if self.loaded.contains(id) {
            "was loaded but never departed before the end of the simulation"
        } else {
            "never appeared: no vehicle with this id departs before the end of the simulation (check the route files)"
        };
        Err(Error::input(
            format!("--ev {id}"),
            format!("{why} (t = {t} s)"),
        ))
    }

    /// Ends the run at SUMO time `t`: every vehicle's run, SUMO closed.
    fn finish(mut self, bridge: Bridge, t: f64) -> Result<FleetRun> {
        let _p = super::profile::section("rust.finish");
        let version = std::mem::take(&mut self.version);
        let active = std::mem::take(&mut self.active);
        self.done
            .extend(active.into_iter().map(|m| m.finish(&version)));
        if let Some(city) = self.shared.as_mut() {
            city.end_run();
        }
        bridge.close()?;
        self.check_departed(t)?;
        let mut vehicles = self.done;
        vehicles.sort_by(|a, b| a.run.depart_time.total_cmp(&b.run.depart_time));
        let broadcast = self.shared.is_some();
        Ok(FleetRun {
            vehicles,
            seconds: self.span.0.map_or(0.0, |f| self.span.1 - f),
            step_length: self.common.step_length,
            broadcast_objects: broadcast.then_some(self.air.chosen.0),
            broadcast_bytes: broadcast.then_some(self.air.chosen.1),
            air_bytes: self.air.bytes,
            peak_step_bytes: self.air.peak,
        })
    }
}

/// The one loop that drives SUMO, started, for the vehicles of `fleet` (one or many): every
/// step each vehicle driving observes, decides and leaves its speed, then SUMO advances once
/// with every speed set; `make` gives each vehicle its policies as it is taken.
fn drive<'p>(
    started: Started,
    setup: &Setup,
    cfg: &GridConfig,
    fleet: &Fleet,
    make: &mut MakeAny<'_, 'p>,
) -> Result<FleetRun> {
    let Started {
        mut bridge,
        version,
        cameras,
        step_length,
        end,
    } = started;
    let _p = super::profile::section("rust.drive");
    bridge.fleet_setup(&fleet.ids, &fleet.vtype)?;
    let shared = match cfg.city.delivery {
        Delivery::Broadcast => Some(make("")?.1),
        Delivery::Unicast => None,
    };
    let mut d = Driver {
        common: Common::of(setup, cfg, &cameras, (step_length, end)),
        fleet,
        rules: Rules::from(cfg),
        version,
        active: Vec::new(),
        done: Vec::new(),
        taken: (0, 0),
        loaded: HashSet::new(),
        shared,
        ids: HashMap::new(),
        air: Air::default(),
        span: (None, 0.0),
        changes: Vec::new(),
    };
    let mut speeds = Vec::new();
    loop {
        let changes = std::mem::take(&mut d.changes);
        let stepped = bridge.fleet_step(std::mem::take(&mut speeds), changes)?;
        if d.after(&bridge, &stepped, make)? {
            return d.finish(bridge, stepped.time);
        }
        speeds = d.serve(&bridge, stepped.time)?;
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
    let started = start(runtime, setup)?;
    let mut own = |_: &str| -> Result<Pair<'static>> {
        let (vehicle, city) = make()?;
        Ok((Box::new(vehicle), city))
    };
    drive(started, setup, cfg, fleet, &mut own)
}

/// The policies of a vehicle that is taken, by its id (empty: the broadcast's one city).
pub type MakeFor<'m, 'p> =
    dyn FnMut(&str) -> Result<(Box<dyn Policy + Send + 'p>, Box<dyn CityPolicy + Send + 'p>)> + 'm;

/// [`run_fleet`] with any policies, given by the vehicle's id (the Python face's: `src/py/`).
pub fn run_fleet_with<'p>(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    fleet: &Fleet,
    make: &mut MakeFor<'_, 'p>,
) -> Result<FleetRun> {
    let started = start(runtime, setup)?;
    let mut any = |id: &str| -> Result<Pair<'p>> {
        let (vehicle, city) = make(id)?;
        Ok((vehicle, city))
    };
    drive(started, setup, cfg, fleet, &mut any)
}

/// Runs one co-simulation of the single EV `setup.ev` (a fleet of one) with the greedy
/// `vehicle` table and `city`.
pub fn run_one(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    vehicle: TablePolicy,
    city: Box<dyn CityPolicy + Send>,
) -> Result<CosimRun> {
    let started = start(runtime, setup)?;
    alone(started, setup, cfg, (Box::new(vehicle), city))
}

/// [`run_one`] with any vehicle policy (the Python face's: `src/py/`).
pub fn run_pair<'p>(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    vehicle: Box<dyn Policy + Send + 'p>,
    city: Box<dyn CityPolicy + Send + 'p>,
) -> Result<CosimRun> {
    let started = start(runtime, setup)?;
    alone(started, setup, cfg, (vehicle, city))
}

/// The run of the one vehicle `setup.ev` in `started` with `pair` (a fleet of one). One
/// vehicle's messages are its own: `city.delivery` does not apply (as it never did to the
/// single EV).
pub(crate) fn alone(
    started: Started,
    setup: &Setup,
    cfg: &GridConfig,
    pair: Pair<'_>,
) -> Result<CosimRun> {
    let mut cfg = cfg.clone();
    cfg.city.delivery = Delivery::Unicast;
    let fleet = Fleet {
        ids: vec![setup.ev.clone()],
        ..Fleet::default()
    };
    let mut pair = Some(pair);
    let mut make = |_: &str| {
        pair.take()
            .ok_or_else(|| Error::input(format!("--ev {}", setup.ev), "a second vehicle"))
    };
    let run = drive(started, setup, &cfg, &fleet, &mut make)?;
    let only = run.vehicles.into_iter().next();
    only.map(|v| v.run)
        .ok_or_else(|| Error::input(format!("--ev {}", setup.ev), "did not drive"))
}
