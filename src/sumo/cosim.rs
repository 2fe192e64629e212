//! The co-simulation controller: SUMO becomes the third producer of [`SemanticFrame`]s and the
//! grid-trained policies drive its ego vehicle unchanged ("train in 2D, test in 3D").
//!
//! Every step while the EV drives:
//! 1. observe: the persons within each camera POI's range (context subscriptions on the POIs)
//!    and within `sense_radius` of the EV (a context subscription on the EV); positions and
//!    velocities are projected into road coordinates along the EV's route ([`Polyline`] of its
//!    lanes' shapes), so any network geometry works;
//! 2. only *hazards* enter frames: persons on a pedestrian crossing (`:<node>_c<k>`), or with
//!    `|d|` ≤ `hazard_half_width` (default: half the EV's lane width) now or one grid step
//!    ahead, i.e. on the carriageway or stepping onto it;
//!    the onboard sensor sees hazards with `0 < s − s_EV ≤ onboard_range`, the city those its
//!    cameras see, the metrics all hazards within `sense_radius` (ground truth);
//! 3. the city and the vehicle decide exactly as on the grid (the one [`run_episode`]), on frames whose
//!    velocities are metres per grid step, so eq. (4) projects one grid step ahead; the city's
//!    message passes through the same [`Channel`] as on the grid, on SUMO's clock (bandwidth
//!    is per SUMO step), and the vehicle acts on what it delivers; a standard city
//!    (`cpm`, `periodic`: any [`CityPolicy`]) decides instead on SUMO's clock over
//!    every hazard its cameras see (ahead of the EV or not), its message taking the same path;
//! 4. the step is judged as on the grid; SUMO's own collision reports are counted beside it;
//! 5. the EV's speed is set with speed mode 32 (all of SUMO's checks off: the controller, not
//!    car-following safety, owns the speed) and SUMO advances one step.
//!
//! The EV is "in the city's range" while its front is inside any camera's disc. Trace times
//! are SUMO's own time labels (the state after the step from t to t + Δt is labelled t), so
//! they line up with `--fcd-output`.

use super::bridge::{Backend, Bridge, Collision, EvState, Observation, Person, Stepped};
use super::runtime::Runtime;
use crate::agent::learning::TablePolicy;
use crate::channel::Channel;
use crate::domain::{VehicleAction, VehicleState, Zone};
use crate::error::{Error, Result};
use crate::frame::{self, Detection, EgoState, ObjectClass, Sensor};
use crate::frames::Frames;
use crate::geometry::{Polyline, RoadPoint};
use crate::grid::config::GridConfig;
use crate::pipeline::{
    run_episode, Advance, CityChoice, CityPolicy, Ending, Rules, Sight, StepRecord, Totals,
    Transmission, World,
};
use std::collections::{HashMap, HashSet};

/// What the controller needs besides the policies.
#[derive(Clone, Debug)]
pub struct Setup {
    /// SUMO options (no program name), as passed to SUMO.
    pub sumo_args: Vec<String>,
    /// How SUMO is driven.
    pub backend: Backend,
    /// The EV's vehicle id.
    pub ev: String,
    /// Radius (m) of the EV's context subscription: the ground truth the metrics see.
    pub sense_radius: f64,
    /// Half-width (m) of the carriageway band whose persons are hazards (None: half the EV's
    /// lane width).
    pub hazard_half_width: Option<f64>,
    /// Seed of the City → EV channel's random stream (see `crate::channel`; the channel's
    /// parameters are the grid config's `[channel]`).
    pub channel_seed: u64,
}

/// A city camera: a POI of type "camera" with a numeric `range` parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// POI id.
    pub id: String,
    /// World position (m).
    pub x: f64,
    /// World position (m).
    pub y: f64,
    /// Coverage radius (m).
    pub range: f64,
}

/// Parses the cameras among the POIs (`(id, x, y, raw range)`).
pub fn parse_cameras(pois: Vec<(String, f64, f64, String)>) -> Result<Vec<Camera>> {
    pois.into_iter()
        .map(|(id, x, y, raw)| {
            let range: f64 = raw.trim().parse().map_err(|_| {
                Error::input(
                    format!("camera POI {id:?}"),
                    format!("range {raw:?} is not a number of metres (<param key=\"range\" value=\"…\"/>)"),
                )
            })?;
            if !(range.is_finite() && range > 0.0) {
                return Err(Error::input(
                    format!("camera POI {id:?}"),
                    format!("range {raw:?} must be a positive number of metres"),
                ));
            }
            Ok(Camera { id, x, y, range })
        })
        .collect()
}

/// The arc-length interval of `path` (sampled every 0.25 m) inside any camera's disc.
pub fn coverage(path: &Polyline, cameras: &[Camera]) -> Option<(f64, f64)> {
    let n = (path.length() / 0.25).ceil() as usize;
    let mut span: Option<(f64, f64)> = None;
    for i in 0..=n {
        let s = (i as f64 * 0.25).min(path.length());
        let (x, y) = path.point_at(RoadPoint { s, d: 0.0 });
        if cameras.iter().any(|c| (x - c.x).hypot(y - c.y) <= c.range) {
            span = Some(span.map_or((s, s), |(a, _)| (a, s)));
        }
    }
    span
}

/// Is the SUMO edge id a pedestrian crossing (`:<node>_c<k>`)?
pub fn is_crossing(road: &str) -> bool {
    road.starts_with(':')
        && road
            .rsplit_once("_c")
            .is_some_and(|(_, k)| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
}

/// Stable u64 ids for SUMO's person ids, in order of first sight.
#[derive(Default)]
struct Ids(HashMap<String, u64>);

impl Ids {
    fn get(&mut self, id: &str) -> u64 {
        let next = self.0.len() as u64;
        *self.0.entry(id.to_string()).or_insert(next)
    }
}

/// Converts SUMO persons to hazard detections in road coordinates.
struct Projector {
    path: Polyline,
    hazard_half_width: f64,
    /// Seconds per grid step: velocities are metres per grid step.
    horizon: f64,
    ids: Ids,
}

impl Projector {
    fn detection(&mut self, p: &Person, sensor: Sensor) -> Option<Detection> {
        let r = self.path.project((p.x, p.y));
        let (v_s, v_d) = self.path.velocity_at(r.s, (p.vx, p.vy));
        let on_road = |d: f64| d.abs() <= self.hazard_half_width;
        // On a crossing, on the carriageway, or stepping onto it within one grid step (the
        // influence region of eq. 4): a person waiting at the kerb is not a hazard.
        if !(is_crossing(&p.road) || on_road(r.d) || on_road(r.d + v_d * self.horizon)) {
            return None;
        }
        Some(Detection {
            id: self.ids.get(&p.id),
            class: ObjectClass::Pedestrian,
            s: r.s,
            d: r.d,
            v_s: v_s * self.horizon,
            v_d: v_d * self.horizon,
            sensor,
        })
    }

    fn ego(&self, x: f64, y: f64, speed: f64, angle: f64) -> EgoState {
        let r = self.path.project((x, y));
        let a = angle.to_radians();
        let (v_s, v_d) = self
            .path
            .velocity_at(r.s, (speed * a.sin(), speed * a.cos()));
        EgoState {
            s: r.s,
            d: r.d,
            v_s: v_s * self.horizon,
            v_d: v_d * self.horizon,
            ..EgoState::default()
        }
    }
}

/// One co-simulation run: totals, trace and what SUMO reported.
pub struct CosimRun {
    /// One entry per controlled step (positions in metres along the route).
    pub trace: Vec<StepRecord>,
    /// The run's totals.
    pub totals: Totals,
    /// SUMO time label of the step the EV appeared in.
    pub depart_time: f64,
    /// The EV arrived before SUMO's end.
    pub arrived: bool,
    /// Step length (s).
    pub step_length: f64,
    /// Distinct EV–person collisions SUMO reported.
    pub sumo_collisions: u32,
    /// Those while the EV was in the cameras' range.
    pub sumo_collisions_in_range: u32,
    /// SUMO's version string.
    pub sumo_version: String,
    /// Number of cameras found.
    pub cameras: usize,
}

/// SUMO as a [`World`]: every step the persons near the EV and the cameras become frames.
struct SumoWorld<'a> {
    bridge: &'a mut Bridge,
    proj: Projector,
    span: Option<(f64, f64)>,
    frames: Frames,
    channel: Channel,
    onboard_range: f64,
    step_seconds: f64,
    step_length: f64,
    end: f64,
    /// SUMO's time after the last observed step, and its label.
    time: f64,
    label: f64,
    zone: Zone,
    step: u32,
    depart_time: Option<f64>,
    collided: HashSet<(String, String)>,
    collided_in_range: u32,
}

impl SumoWorld<'_> {
    /// Fills the frames from one observation (only hazards enter frames).
    fn fill(&mut self, ego: EgoState, near_ev: &[Person], cams: &[Vec<Person>]) {
        let f = &mut self.frames;
        for frame in [&mut f.onboard, &mut f.city, &mut f.truth] {
            frame.time = self.label;
            frame.ev = ego;
            frame.objects.clear();
        }
        for p in near_ev {
            if let Some(d) = self.proj.detection(p, Sensor::Truth) {
                f.truth.objects.push(d);
                let ahead = d.s - ego.s;
                if ahead > 0.0 && ahead <= self.onboard_range {
                    f.onboard.objects.push(Detection {
                        sensor: Sensor::Onboard,
                        ..d
                    });
                }
            }
        }
        let mut in_view = HashSet::new();
        for (k, persons) in cams.iter().enumerate() {
            for p in persons {
                if in_view.insert(p.id.clone()) {
                    if let Some(d) = self.proj.detection(p, Sensor::Camera(k as u32)) {
                        f.city.objects.push(d);
                    }
                }
            }
        }
    }
}

impl World for SumoWorld<'_> {
    fn observe(&mut self) -> Result<Option<Sight>> {
        let Observation {
            time,
            ev,
            cameras,
            near_ev,
        } = self.bridge.observe()?;
        let Some(EvState { x, y, speed, angle }) = ev else {
            return Ok(None); // left the network without arriving (e.g. teleported away)
        };
        self.time = time;
        self.label = time - self.step_length;
        self.depart_time.get_or_insert(self.label);
        let ego = self.proj.ego(x, y, speed, angle);
        self.zone = match self.span {
            Some((a, _)) if ego.s < a => Zone::Before,
            Some((_, b)) if ego.s <= b => Zone::In,
            Some(_) => Zone::After,
            None => Zone::Before,
        };
        self.fill(ego, &near_ev, &cameras);
        let city = &self.frames.city;
        Ok(Some(Sight {
            zone: self.zone,
            nearest: frame::nearest_ahead(&ego, &city.objects).map(|(_, d)| d),
            now: self.label,
        }))
    }

    fn seen(&self) -> &[Detection] {
        &self.frames.city.objects
    }

    fn transmit(&mut self, choice: &CityChoice, rules: &Rules) -> Result<Transmission> {
        let clear_until = self.span.map(|(_, end)| end);
        Ok(self.frames.transmit(
            choice,
            rules,
            &mut self.channel,
            (self.zone, self.label),
            clear_until,
        ))
    }

    fn vehicle_state(&mut self, rules: &Rules) -> VehicleState {
        self.frames.vehicle_state(rules)
    }

    fn advance(&mut self, action: VehicleAction, rules: &Rules) -> Result<Advance> {
        let judgement = self.frames.judge(action, rules);
        let command = rules.speeds[action.index()] / self.step_seconds; // m/s
        let Stepped {
            ev_arrived: done,
            collisions,
            ..
        } = self.bridge.act(command)?;
        let in_range = self.zone == Zone::In;
        for Collision {
            collider,
            victim,
            with_person,
        } in collisions
        {
            if with_person && self.collided.insert((collider, victim)) && in_range {
                self.collided_in_range += 1;
            }
        }
        let depart = self.depart_time.unwrap_or(self.label);
        let advance = Advance {
            time: depart + self.step as f64 * self.step_length,
            position: self.frames.onboard.ev.s,
            moved: command * self.step_length,
            judgement,
            pedestrians_in_range: Some(self.frames.city.objects.len() as u32),
            ending: if done {
                Ending::Arrived
            } else if self.end >= 0.0 && self.time >= self.end {
                Ending::Stopped
            } else {
                Ending::Continue
            },
        };
        self.step += 1;
        Ok(advance)
    }
}

/// Steps SUMO until the EV departs; errors naming `--ev` if it never does.
fn wait_for_ev(bridge: &mut Bridge, ev: &str, end: f64) -> Result<()> {
    let mut loaded = false;
    loop {
        let Stepped {
            time: t,
            ev_loaded: now_loaded,
            ev_departed: departed,
            expected,
            ..
        } = bridge.idle_step()?;
        loaded |= now_loaded;
        if departed {
            return Ok(());
        }
        if (end >= 0.0 && t >= end) || (end < 0.0 && expected == 0) {
            let why = if loaded {
                "was loaded but never departed before the end of the simulation"
            } else {
                "never appeared: no vehicle with this id departs before the end of the simulation (check the route files)"
            };
            return Err(Error::input(
                format!("--ev {ev}"),
                format!("{why} (t = {t} s)"),
            ));
        }
    }
}

/// Runs one co-simulation with the greedy `vehicle` table of a grid config and `city`.
pub fn run(
    runtime: &Runtime,
    setup: &Setup,
    cfg: &GridConfig,
    vehicle: &TablePolicy,
    city: &mut (dyn CityPolicy + Send),
) -> Result<CosimRun> {
    let rules = Rules::from(cfg);
    let mut bridge = Bridge::start(runtime, setup.backend, &setup.sumo_args)?;
    let sumo_version = bridge.version()?;
    let cameras = parse_cameras(
        bridge
            .cameras()?
            .into_iter()
            .map(|p| (p.id, p.x, p.y, p.range))
            .collect(),
    )?;
    if cameras.is_empty() {
        eprintln!(
            "goalcom: warning: no POI of type \"camera\" in the loaded files: the city is blind"
        );
    }
    let subs: Vec<(String, f64)> = cameras.iter().map(|c| (c.id.clone(), c.range)).collect();
    bridge.subscribe_cameras(&subs)?;
    let step_length = bridge.delta_t()?;
    let end = bridge.end_time()?;
    bridge.set_ev(&setup.ev)?;
    wait_for_ev(&mut bridge, &setup.ev, end)?;
    let route = bridge.take_ev(setup.sense_radius)?;
    let path = Polyline::new(route.points, &format!("route of vehicle {:?}", setup.ev))?;
    let span = coverage(&path, &cameras);
    let mut world = SumoWorld {
        bridge: &mut bridge,
        proj: Projector {
            path,
            hazard_half_width: setup.hazard_half_width.unwrap_or(route.lane_width / 2.0),
            horizon: cfg.road.step_seconds,
            ids: Ids::default(),
        },
        span,
        frames: Frames::default(),
        channel: Channel::new(&cfg.channel, cfg.road.step_seconds, setup.channel_seed),
        onboard_range: cfg.road.onboard_range,
        step_seconds: cfg.road.step_seconds,
        step_length,
        end,
        time: 0.0,
        label: 0.0,
        zone: Zone::Before,
        step: 0,
        depart_time: None,
        collided: HashSet::new(),
        collided_in_range: 0,
    };
    let mut trace = Vec::new();
    let mut vehicle = vehicle.clone();
    let totals = run_episode(&mut world, &rules, city, &mut vehicle, |r, _| {
        trace.push(*r)
    })?;
    let (depart_time, collided, collided_in_range) = (
        world.depart_time,
        world.collided.len(),
        world.collided_in_range,
    );
    bridge.close()?;
    Ok(CosimRun {
        trace,
        arrived: totals.arrived,
        totals,
        depart_time: depart_time.unwrap_or(f64::NAN),
        step_length,
        sumo_collisions: collided as u32,
        sumo_collisions_in_range: collided_in_range,
        sumo_version,
        cameras: cameras.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossings_are_recognised() {
        assert!(is_crossing(":n090_c0"));
        assert!(is_crossing(":J3_c12"));
        assert!(!is_crossing(":n090_w0"));
        assert!(!is_crossing("r070"));
        assert!(!is_crossing(":n090_c"));
    }

    #[test]
    fn camera_ranges_must_be_numbers() {
        let ok = parse_cameras(vec![("a".into(), 1.0, 2.0, "31".into())]).unwrap();
        assert_eq!(ok[0].range, 31.0);
        let e = parse_cameras(vec![("cam1".into(), 0.0, 0.0, "far".into())]).unwrap_err();
        assert!(
            e.to_string().contains("cam1") && e.to_string().contains("far"),
            "{e}"
        );
        assert!(parse_cameras(vec![("c".into(), 0.0, 0.0, "-3".into())]).is_err());
        assert!(parse_cameras(vec![("c".into(), 0.0, 0.0, "".into())]).is_err());
    }

    #[test]
    fn coverage_of_the_default_cameras() {
        let path = Polyline::new([(0.0, 0.0), (250.0, 0.0)], "t").unwrap();
        let cams = parse_cameras(vec![
            ("a".into(), 90.0, -5.0, "31".into()),
            ("b".into(), 150.0, -5.0, "31".into()),
        ])
        .unwrap();
        let (a, b) = coverage(&path, &cams).unwrap();
        assert!(
            (a - 59.5).abs() < 0.26 && (b - 180.5).abs() < 0.26,
            "{a} {b}"
        );
        assert_eq!(coverage(&path, &[]), None);
    }
}
