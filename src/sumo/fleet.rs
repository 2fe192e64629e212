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
//! the same step only widens the gap: no controlled vehicle drives into its leader, whether
//! the leader is controlled or not. Uncontrolled traffic keeps SUMO's car-following.
//!
//! The city decides for each vehicle separately and sends to it (`city.delivery =
//! "unicast"`): each vehicle has its own city policy instance and channel.

use super::bridge::{Bridge, Collision};
use super::cosim::{watch, world_of, Common, CosimRun, Link, Setup, SumoWorld};
use super::runtime::Runtime;
use crate::agent::learning::TablePolicy;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::pipeline::{CityPolicy, Ending, Episode, Rules, StepRecord, World};

/// A city policy of its own for each vehicle.
pub type MakePair<'a> = dyn FnMut() -> Result<(TablePolicy, Box<dyn CityPolicy + Send>)> + 'a;

/// Which vehicles a fleet run controls.
#[derive(Clone, Debug, Default)]
pub struct Fleet {
    /// By id (each must depart).
    pub ids: Vec<String>,
    /// Every vehicle of this vType (empty: none).
    pub vtype: String,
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

    /// Observes and takes its step; false when it has left the network.
    fn step(&mut self, bridge: &Bridge, rules: &Rules) -> Result<Option<(String, f64)>> {
        let seen = bridge.fleet_observe(&self.id)?;
        self.world.link = Link::Fleet {
            seen: Some(seen),
            speed: None,
        };
        let Some(sight) = self.world.observe()? else {
            return Ok(None);
        };
        let (record, ending) = self.episode.step(
            &mut self.world,
            rules,
            self.city.as_mut(),
            &mut self.vehicle,
            &sight,
        )?;
        self.trace.push(record);
        self.ending = ending;
        let speed = match self.world.link {
            Link::Fleet { speed, .. } => speed.unwrap_or(0.0),
            Link::Own(_) => 0.0,
        };
        Ok(Some((self.id.clone(), speed)))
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

/// Runs one co-simulation controlling `fleet`; `make` gives each vehicle its policies.
pub fn run_fleet(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    fleet: &Fleet,
    make: &mut MakePair,
) -> Result<FleetRun> {
    let rules = Rules::from(cfg);
    let mut bridge = Bridge::start(runtime, setup.backend, &setup.sumo_args)?;
    let version = bridge.version()?;
    let cameras = watch(&bridge, setup)?;
    let step_length = bridge.delta_t()?;
    let end = bridge.end_time()?;
    bridge.fleet_setup(&fleet.ids, &fleet.vtype)?;
    let common = Common {
        setup,
        cfg,
        cameras: &cameras,
        step_length,
        end,
    };
    let (mut active, mut done): (Vec<Member>, Vec<VehicleRun>) = (Vec::new(), Vec::new());
    let mut speeds: Vec<(String, f64)> = Vec::new();
    let (mut taken, mut first, mut last) = (0u64, None, 0.0);
    loop {
        let stepped = bridge.fleet_step(std::mem::take(&mut speeds))?;
        // The last moves: SUMO's collisions, arrivals, endings.
        let mut still = Vec::new();
        for mut m in active.drain(..) {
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
                done.push(m.finish(&version));
            } else {
                still.push(m);
            }
        }
        active = still;
        for id in &stepped.departed {
            let route = bridge.fleet_take(id, setup.sense_radius)?;
            let link = Link::Fleet {
                seen: None,
                speed: None,
            };
            let (world, _) = world_of(link, &common, id, route, seeds_of(setup, taken))?;
            taken += 1;
            let (vehicle, city) = make()?;
            active.push(Member {
                id: id.clone(),
                world,
                episode: Episode::default(),
                vehicle,
                city,
                trace: Vec::new(),
                ending: Ending::Continue,
            });
        }
        let t = stepped.time;
        let all_listed = fleet.vtype.is_empty() && taken as usize >= fleet.ids.len();
        if (end >= 0.0 && t >= end) || stepped.expected == 0 || (all_listed && active.is_empty()) {
            break;
        }
        let mut still = Vec::new();
        for mut m in active.drain(..) {
            match m.step(&bridge, &rules)? {
                Some(speed) => {
                    speeds.push(speed);
                    still.push(m);
                }
                None => done.push(m.finish(&version)),
            }
        }
        active = still;
        if !speeds.is_empty() {
            first.get_or_insert(t - step_length);
            last = t;
        }
    }
    done.extend(active.into_iter().map(|m| m.finish(&version)));
    bridge.close()?;
    if let Some(id) = fleet
        .ids
        .iter()
        .find(|id| !done.iter().any(|v| &v.id == *id))
    {
        return Err(Error::input(
            format!("--ev {id}"),
            "never departed before the end of the simulation (check the route files)",
        ));
    }
    let mut vehicles = done;
    vehicles.sort_by(|a, b| a.run.depart_time.total_cmp(&b.run.depart_time));
    Ok(FleetRun {
        vehicles,
        seconds: first.map_or(0.0, |f| last - f),
        step_length,
    })
}
