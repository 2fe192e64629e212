//! The semantic grid as a [`World`]: pedestrians, cameras and the channel, seen through
//! frames (see [`super::env`] for the step order).

use super::config::{CityStateKind, GridConfig, GridRoadConfig};
use super::env::GridEnv;
use crate::agent::city::CityStates;
use crate::agent::standard::StandardCityConfig;
use crate::channel::Channel;
use crate::domain::Density;
use crate::domain::{VehicleAction, VehicleState, Zone};
use crate::error::Result;
use crate::frame::{self, Detection};
use crate::frames::Frames;
use crate::metrics::severity::Body;
use crate::objects::{Scene, SceneCamera};
use crate::pipeline::{Advance, CityChoice, Ending, Rules, Sight, Transmission, World};
use crate::protocol::{uniform, Learnable, Resettable, RunSeeds};
use crate::rewards::Rewards;
use crate::seed::derive;
use crate::world::WorldKind;
use rand_pcg::Pcg64Mcg;

/// The stream tag of an evaluation run's channel (below the run's seed and P_enter, beside
/// its pedestrian stream).
pub const CHANNEL_STREAM: u64 = 0xC4A7;

impl From<&GridConfig> for Rules {
    fn from(cfg: &GridConfig) -> Self {
        let v = &cfg.vehicle;
        Rules {
            speeds: [0.0, v.slow_speed, v.fast_speed],
            near: v.near,
            far: v.far,
            d_min: cfg.road.d_min,
            standing_is_safe: cfg.road.standing_is_safe,
            rewards: Rewards::new(&v.rewards, &cfg.city.rewards, cfg.city.objective),
            may_send_outside_range: cfg.city.may_send_outside_range,
            free_space: cfg.city.free_space_reports,
            message: cfg.message.clone(),
            step_seconds: cfg.road.step_seconds,
            city_states: match cfg.city.state {
                CityStateKind::Paper => CityStates::new(cfg.city.buckets.clone()),
                CityStateKind::Stale => CityStates::with_staleness(
                    cfg.city.buckets.clone(),
                    cfg.standard.effective.check_period_s,
                ),
            },
            body: Body {
                length: cfg.road.ev_length,
                width: cfg.road.ev_width,
            },
            close_pass_distance: cfg.road.close_pass_distance,
            conflict_ttc: cfg.road.conflict_ttc,
            receiver: cfg.receiver.clone(),
        }
    }
}

/// The grid, its channel and the frames of the current step.
pub struct GridWorld {
    /// The road.
    pub env: GridEnv,
    /// The City → EV channel (reset with the road).
    pub channel: Channel,
    /// This step's frames.
    pub frames: Frames,
    zone: Zone,
}

impl GridWorld {
    /// A world over `env` and `channel` (reset both before each run).
    pub fn new(env: GridEnv, channel: Channel) -> Self {
        GridWorld {
            env,
            channel,
            frames: Frames::default(),
            zone: Zone::Before,
        }
    }

    fn now(&self) -> f64 {
        self.env.t as f64 * self.env.config().step_seconds
    }
}

impl World for GridWorld {
    fn observe(&mut self) -> Result<Option<Sight>> {
        self.zone = self.env.zone();
        let f = &mut self.frames;
        self.env.observe(&mut f.onboard, &mut f.city, &mut f.truth);
        let nearest = frame::nearest_ahead(&f.city.ev, &f.city.objects).map(|(_, d)| d);
        Ok(Some(Sight {
            zone: self.zone,
            nearest,
            now: self.now(),
        }))
    }

    fn seen(&self) -> &[Detection] {
        &self.frames.city.objects
    }

    fn seen_ev(&self) -> crate::frame::EgoState {
        self.frames.city.ev
    }

    fn transmit(&mut self, choice: &CityChoice, rules: &Rules) -> Result<Transmission> {
        let clock = (self.zone, self.now());
        let clear_until = Some(self.env.config().city_range().1);
        Ok(self
            .frames
            .transmit(choice, rules, &mut self.channel, clock, clear_until))
    }

    fn vehicle_state(&mut self, rules: &Rules) -> VehicleState {
        self.frames.vehicle_state(rules)
    }

    fn vehicle_view(&self) -> crate::frame::VehicleView<'_> {
        self.frames.view(self.channel.backlog())
    }

    fn load(&self) -> u32 {
        self.channel.backlog()
    }

    fn sent(&self) -> &[Detection] {
        &self.frames.message
    }

    fn scene_json(&self) -> Option<String> {
        serde_json::to_string(&scene(self.env.config())).ok()
    }

    fn advance(&mut self, action: VehicleAction, rules: &Rules) -> Result<Advance> {
        let judgement = self.frames.judge(action, rules);
        let pedestrians_in_range = Some(self.env.pedestrians_in_range());
        let (step, position) = (self.env.t, self.env.s);
        let out = self.env.step(rules.speeds[action.index()]);
        Ok(Advance {
            time: step as f64 * rules.step_seconds,
            position,
            moved: out.moved,
            judgement,
            pedestrians_in_range,
            ending: Ending::of(out.terminated, out.truncated),
        })
    }

    fn log_objects(
        &self,
        record: &crate::pipeline::StepRecord,
        out: &mut Vec<crate::objects::ObjectRow>,
    ) {
        crate::objects::step_rows(record, &self.frames, &crate::objects::RoadOnly, out);
    }
}

impl Resettable for GridWorld {
    fn reset(&mut self, density: Density, seeds: RunSeeds) -> Result<()> {
        self.env.reset(density.p_enter, seeds.world)?;
        self.channel.reset(seeds.channel);
        self.frames.begin_run();
        Ok(())
    }
}

impl Learnable for GridConfig {
    type World = GridWorld;
    const KIND: WorldKind = WorldKind::Grid;

    crate::learnable_accessors!();

    fn draw(&self, protocol: &mut Pcg64Mcg) -> Density {
        Density {
            p_enter: uniform(protocol, self.training.p_enter),
            p_exit: None,
        }
    }

    fn world(&self, _measure: bool) -> GridWorld {
        let mut world = GridWorld::new(
            GridEnv::new(&self.road),
            Channel::new(&self.channel, self.road.step_seconds, 0),
        );
        world.frames = Frames::new(&self.receiver, self.road.step_seconds);
        world
    }

    fn eval_seeds(&self, density: Density, seed: u64) -> RunSeeds {
        let p = density.p_enter.to_bits();
        RunSeeds {
            world: derive(seed, &[p]),
            channel: derive(seed, &[p, CHANNEL_STREAM]),
        }
    }

    fn scene(&self) -> Option<Scene> {
        Some(scene(&self.road))
    }

    fn standard(&self) -> Option<&StandardCityConfig> {
        Some(&self.standard)
    }
}
/// The grid's scene: its straight road in `[s, d]`, its cameras' spans, its crosswalks across
/// the carriageway.
fn scene(r: &GridRoadConfig) -> Scene {
    let half = r.road_width / 2.0;
    let (a, b) = (
        r.cameras.first().map_or(0.0, |c| c[0]),
        r.cameras.last().map_or(0.0, |c| c[1]),
    );
    Scene {
        world: "grid".into(),
        path: vec![[0.0, 0.0], [r.length, 0.0]],
        cameras: r
            .cameras
            .iter()
            .enumerate()
            .map(|(k, &span)| SceneCamera {
                id: format!("camera{k}"),
                x: None,
                y: None,
                range: None,
                span: Some(span),
            })
            .collect(),
        coverage: vec![[a, b]],
        crossings: r
            .crosswalks
            .iter()
            .map(|&s| vec![[s, -half], [s, half]])
            .collect(),
        road_width: r.road_width,
        ev_length: r.ev_length,
        ev_width: r.ev_width,
    }
}
