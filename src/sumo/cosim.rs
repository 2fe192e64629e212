//! The co-simulation controller: SUMO becomes the third producer of [`SemanticFrame`]s and the
//! grid-trained policies drive its ego vehicle unchanged ("train in 2D, test in 3D").
//!
//! Every step while the EV drives:
//! 1. observe: the persons within each camera POI's range (context subscriptions on the POIs)
//!    and within `sense_radius` of the EV (a context subscription on the EV); positions and
//!    velocities are projected into road coordinates along the EV's path: the lanes it will
//!    drive, from its departure lane along SUMO's own connections, junction-internal lanes
//!    included ([`Polyline`] of their shapes); `s` is measured from the EV's front at
//!    departure;
//! 2. only *hazards* enter frames, by the rule of [`super::safety`]: a person whose eq. (4)
//!    region reaches the corridor the EV's body sweeps, or who stands at the kerb of a crossing
//!    SUMO puts in conflict with the EV's lanes and may step out (not red for it). Each enters
//!    the frames at its *body image*, so every distance is between the EV's body (SUMO's
//!    position, angle, length and width) and the person's disc;
//!    the onboard sensor sees hazards with `0 < gap ≤ onboard_range`, the metrics all hazards
//!    within `sense_radius` (ground truth). The city's frame holds *every* person its cameras
//!    detect, once per step however many cameras see it: the hazards as pedestrians, the
//!    others as [`ObjectClass::Bystander`]s. Full transmission and the standard cities send
//!    them all (all sensor data); the city's state, the learned and optimal cities' messages,
//!    the vehicle's state and the judge ignore bystanders ([`frame::ahead`]);
//! 3. the city and the vehicle decide exactly as on the grid (the one step of
//!    [`crate::pipeline::Episode`], driven by SUMO's one loop in [`super::fleet`]), on frames whose
//!    velocities are metres per grid step, so eq. (4) projects one grid step ahead; the city's
//!    message passes through the same [`Channel`] as on the grid, on SUMO's clock (bandwidth
//!    is per SUMO step), and the vehicle acts on what it delivers; a standard city
//!    (`cpm`, `periodic`: any [`CityPolicy`]) decides instead on SUMO's clock over
//!    every person its cameras see (ahead of the EV or not), its message taking the same path;
//! 4. the EV's speed is the policy's, limited by traffic signals (it stops at the stop line of
//!    a red or yellow light, unless signal-blind) and by the junction rule (it does not stand
//!    with its body on a junction's internal lanes or on a crossing of its path: it clears
//!    them slowly unless a person is in the way); speed mode 32 (SUMO's own checks off: the
//!    controller owns the speed) and SUMO advances one step;
//! 5. the step is judged as on the grid, with the swept-body gap to the hazards' predicted
//!    discs as the true distance; SUMO's own collision reports (persons and vehicles) are
//!    counted beside it.
//!
//! With `--vehicle-model extended` ([`VehicleModel`]) the vehicle's state is Table 1's
//! extended by a look-ahead before a keep-clear block ([`Clearing`]) and by persons at the
//! body's rear; with either value of the flag the judge classes each true violation
//! ([`Unavoidable`], [`safety::classify_violation`]).
//!
//! The EV is "in the city's range" while its front is inside a camera's disc (the union of
//! the discs: disjoint cameras leave gaps). Trace times are SUMO's own time labels (the state
//! after the step from t to t + Δt is labelled t), so they line up with `--fcd-output`.

use super::bridge::{Backend, Bridge, CameraPoi, Collision, EvState, Observation, Person, Route};
use super::perception::{self, Footprint, Miss, Perception, Sector};
use super::runtime::Runtime;
use super::safety::{self, Body, Clearing, Corridor, Kerb, VehicleModel};
use crate::channel::Channel;
use crate::domain::{VehicleAction, VehicleState, Zone};
use crate::error::{Error, Result};
use crate::frame::{self, Detection, EgoState, ObjectClass, Sensor};
use crate::frames::Frames;
use crate::geometry::{Polyline, RoadPoint, Xy};
use crate::grid::config::GridConfig;
use crate::pipeline::{
    Advance, CityChoice, Ending, Judgement, Rules, Sight, StepRecord, Totals, Transmission, World,
};
use crate::record::{EndReason, StandReason, Stands, Unavoidable};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::collections::{HashMap, HashSet};

/// How the controller drives the vehicles it controls: the flags of `goalcom sumo` (and of
/// every face that takes a [`crate::request::RunRequest`]) that change how a run is driven.
/// **A new such flag is a field here and nothing else**: clap makes it a flag, serde puts it
/// in the request's serialisation (so in batch's workers, the Python environments and the run
/// key, which leaves a flag at its default out), and [`Setup`] hands it to every
/// [`SumoWorld`]. Defaults are the paper's controller with goalcom's real-road rules.
#[derive(clap::Args, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Driving {
    /// The EV ignores traffic signals (the paper's world); by default it stops at the stop
    /// line of a red or yellow light.
    #[arg(long)]
    pub signal_blind: bool,
    /// SUMO's own lane-change model drives the EV's lanes (speed gain, keep right,
    /// cooperative and strategic changes, as SUMO decides; lane-change mode left at its
    /// default): the judged path is planned afresh from each lane SUMO moves the EV to. By
    /// default goalcom changes lanes itself only where its route needs it (docs/sumo.md).
    #[arg(long)]
    pub sumo_lane_changes: bool,
    /// The vehicle's rules: table1 (the paper's Table 1, the default) or extended (Table 1
    /// with a look-ahead over the persons' velocities before a crossing or junction it may
    /// not stand on, and persons at the body's rear counted; docs/model.md). Either value
    /// also has the judge class every true violation (the summary's `true_unavoidable*`
    /// columns, the trace's `unavoidable`).
    #[arg(long, value_enum)]
    pub vehicle_model: Option<VehicleModel>,
}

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
    /// Half-width (m) of the corridor whose persons are hazards (None: half the EV's width).
    pub hazard_half_width: Option<f64>,
    /// Seed of the City → EV channel's random stream (see `crate::channel`; the channel's
    /// parameters are the grid config's `[channel]`).
    pub channel_seed: u64,
    /// How it drives ([`Driving`]: the request's driving flags).
    pub driving: Driving,
    /// Keep the objects log of the run (`--objects`, [`crate::objects`]).
    pub objects: bool,
    /// sumo-gui only: SUMO's own screenshot of the view into this file at this SUMO time (s).
    pub screenshot: Option<(String, f64)>,
    /// How the sensors see: occlusion by other vehicles, the detection model (see
    /// [`super::perception`]).
    pub perception: Perception,
    /// Seed of the sensors' random stream (used only by an imperfect detector).
    pub perception_seed: u64,
}

/// A city camera: a POI of type "camera" with a numeric `range` parameter and optionally
/// `fov` and `heading` (degrees, SUMO's angle: 0 = north, clockwise); without them it sees
/// the full disc.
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
    /// Its field of view (the full disc by default).
    pub sector: Sector,
}

impl Camera {
    /// Does the camera's sector (of its disc) contain the world point?
    pub fn covers(&self, (x, y): (f64, f64)) -> bool {
        let (dx, dy) = (x - self.x, y - self.y);
        dx.hypot(dy) + safety::TIE <= self.range && self.sector.contains((dx, dy))
    }
}

/// A camera POI's numeric parameter `key` (`raw` as the file gives it; None when missing).
fn camera_param(id: &str, key: &str, raw: &str, unit: &str) -> Result<Option<f64>> {
    if raw.trim().is_empty() && key != "range" {
        return Ok(None);
    }
    let bad = |why: &str| {
        Error::input(
            format!("camera POI {id:?}"),
            format!("{key} {raw:?} {why} (<param key=\"{key}\" value=\"…\"/>)"),
        )
    };
    let v: f64 = raw
        .trim()
        .parse()
        .map_err(|_| bad(&format!("is not a number of {unit}")))?;
    let ok = match key {
        "range" => v.is_finite() && v > 0.0,
        "fov" => v > 0.0 && v <= 360.0,
        _ => v.is_finite(),
    };
    if !ok {
        return Err(bad(match key {
            "range" => "must be a positive number of metres",
            "fov" => "must be an angle in (0, 360] degrees",
            _ => "must be a finite angle in degrees",
        }));
    }
    Ok(Some(v))
}

/// Parses the cameras among the POIs.
pub fn parse_cameras(pois: Vec<CameraPoi>) -> Result<Vec<Camera>> {
    pois.into_iter()
        .map(|p| {
            let range = camera_param(&p.id, "range", &p.range, "metres")?.unwrap_or_default();
            let fov = camera_param(&p.id, "fov", &p.fov, "degrees")?;
            let heading = camera_param(&p.id, "heading", &p.heading, "degrees")?;
            let sector = Sector {
                heading: heading.unwrap_or(0.0),
                fov: fov.unwrap_or(360.0),
            };
            Ok(Camera {
                id: p.id,
                x: p.x,
                y: p.y,
                range,
                sector,
            })
        })
        .collect()
}

/// The arc-length intervals of `path` (sampled every 0.25 m) inside the union of the cameras'
/// discs, in order.
pub fn coverage(path: &Polyline, cameras: &[Camera]) -> Vec<(f64, f64)> {
    let n = (path.length() / 0.25).ceil() as usize;
    let mut spans: Vec<(f64, f64)> = Vec::new();
    let mut inside = false;
    for i in 0..=n {
        let s = (i as f64 * 0.25).min(path.length());
        let q = path.point_at(RoadPoint { s, d: 0.0 });
        let now = cameras.iter().any(|c| c.covers(q));
        match (now, inside, spans.last_mut()) {
            (true, true, Some(last)) => last.1 = s,
            (true, _, _) => spans.push((s, s)),
            _ => {}
        }
        inside = now;
    }
    spans
}

/// Stable u64 ids for SUMO's person ids, in order of first sight (and back).
#[derive(Default)]
struct Ids(HashMap<String, u64>, Vec<String>);

impl Ids {
    fn get(&mut self, id: &str) -> u64 {
        let next = self.0.len() as u64;
        let n = *self.0.entry(id.to_string()).or_insert(next);
        if n == next {
            self.1.push(id.to_string());
        }
        n
    }
}

/// A hazard in road coordinates: where it is, its velocity (m per grid step) and its disc.
#[derive(Clone, Copy, Debug)]
struct Hazard {
    id: u64,
    at: RoadPoint,
    v: (f64, f64),
    radius: f64,
}

impl Hazard {
    /// Where it will be one grid step ahead.
    fn next(&self) -> RoadPoint {
        RoadPoint {
            s: self.at.s + self.v.0,
            d: self.at.d + self.v.1,
        }
    }
}

/// The EV's path and body, and the conversion of SUMO persons to hazards on it.
struct Scene {
    path: Polyline,
    /// `s` of the EV's front at departure (positions are measured from it).
    origin: f64,
    body: Body,
    /// The EV's real width (SUMO's vType), for the severity measures of the shared judge.
    width: f64,
    /// Ranges of `s` (path coordinates) where the body must not stand: internal lanes and the
    /// crossings in conflict with the path.
    keep_clear: Vec<(f64, f64)>,
    /// Ranges of `s` of the crossings in conflict with the path (also in `keep_clear`).
    crossings: Vec<(f64, f64)>,
    /// The path's lane changes, in order.
    changes: Vec<Change>,
    /// The next lane change to start, and the steps of a running one still to go.
    change_at: (usize, u32),
    /// The path's normal lanes and their ranges of `s` (path coordinates, from the path's
    /// start): where SUMO has the EV on another lane, it moved it there.
    lanes: Vec<(String, (f64, f64))>,
    /// Seconds per grid step: velocities are metres per grid step.
    horizon: f64,
    ids: Ids,
    /// The EV's front now (path coordinates).
    front: RoadPoint,
    /// The extended vehicle's body images ([`safety::body_image_at`]).
    extended: bool,
}

/// A lane change of the path: where the front starts and ends it (path coordinates), its
/// steps, and both lanes over it (hazards on either count).
#[derive(Clone, Debug)]
struct Change {
    start: f64,
    end: f64,
    steps: u32,
    bands: Vec<Polyline>,
}

impl Change {
    /// The route's lane changes on its path (`ranges`: each piece's range of `s`).
    fn of(route: &Route, ranges: &[(f64, f64)], what: &str) -> Result<Vec<Change>> {
        route
            .changes
            .iter()
            .map(|c| {
                let (start, end) = ranges.get(c.piece).copied().unwrap_or_default();
                let bands = c
                    .bands
                    .iter()
                    .map(|b| Polyline::new(b.iter().copied(), what));
                Ok(Change {
                    start,
                    end,
                    steps: c.steps,
                    bands: bands.collect::<Result<_>>()?,
                })
            })
            .collect()
    }
}

impl Scene {
    fn new(route: Route, ev: &str, hazard_half_width: Option<f64>, horizon: f64) -> Result<Scene> {
        let what = format!("route of vehicle {ev:?}");
        let shapes: Vec<Vec<(f64, f64)>> = route.lanes.iter().map(|(_, s)| s.clone()).collect();
        let (path, ranges) = Polyline::from_pieces(&shapes, &what)?;
        let changes = Change::of(&route, &ranges, &what)?;
        let lanes = route
            .lanes
            .iter()
            .zip(&ranges)
            .filter(|((id, _), _)| !id.starts_with(':') && !id.contains('>'))
            .map(|((id, _), &r)| (id.clone(), r))
            .collect();
        let mut keep_clear: Vec<(f64, f64)> = ranges
            .iter()
            .zip(&route.internal)
            .filter(|(_, &internal)| internal)
            .map(|(&r, _)| r)
            .collect();
        let mut crossings = Vec::new();
        for c in &route.crossings {
            let pts: Vec<RoadPoint> = c.shape.iter().map(|&q| path.project(q)).collect();
            // Where the crossing's centre line meets the path, widened by half its width.
            for w in pts.windows(2) {
                if w[0].d.signum() != w[1].d.signum() {
                    let t = w[0].d / (w[0].d - w[1].d);
                    let s = w[0].s + (w[1].s - w[0].s) * t;
                    crossings.push((s - c.width / 2.0, s + c.width / 2.0));
                }
            }
        }
        keep_clear.extend(&crossings);
        Ok(Scene {
            crossings,
            changes,
            change_at: (0, 0),
            lanes,
            path,
            origin: 0.0,
            body: Body {
                length: route.length,
                half_width: hazard_half_width.unwrap_or(route.width / 2.0),
            },
            width: route.width,
            keep_clear,
            horizon,
            ids: Ids::default(),
            front: RoadPoint { s: 0.0, d: 0.0 },
            extended: false,
        })
    }

    /// Does the body (front at `s`) overlap a keep-clear range?
    fn on_keep_clear(&self, s: f64) -> bool {
        let rear = s - self.body.length;
        self.keep_clear
            .iter()
            .any(|&(a, b)| rear < b - TOUCH && s > a + TOUCH)
    }

    fn corridor(&self) -> Corridor {
        Corridor {
            rear: self.front.s - self.body.length,
            d: self.front.d,
            half_width: self.body.half_width,
            end: self.path.length(),
        }
    }

    /// The person as a hazard, or None if it is not one.
    fn hazard(&mut self, p: &Person) -> Option<Hazard> {
        let (h, hazard) = self.classify(p);
        hazard.then(|| Hazard {
            id: self.ids.get(&p.id),
            ..h
        })
    }

    /// What a camera reports of the person: a pedestrian if it is a hazard, else a bystander,
    /// both at the body image (every person a camera detects is sensor data full sends).
    fn camera_detection(&mut self, p: &Person, camera: u32) -> Detection {
        Detection {
            id: self.ids.get(&p.id),
            ..self.sighting(p, Sensor::Camera(camera))
        }
    }

    /// The person as `sensor` would report it, without an id (0): at its body image, a
    /// pedestrian if it is a hazard, else a bystander.
    fn sighting(&self, p: &Person, sensor: Sensor) -> Detection {
        let (h, hazard) = self.classify(p);
        Detection {
            class: if hazard {
                ObjectClass::Pedestrian
            } else {
                ObjectClass::Bystander
            },
            ..self.detection(&h, sensor)
        }
    }

    /// The person in road coordinates (id 0) and whether it is a hazard ([`safety::is_hazard`]).
    fn classify(&self, p: &Person) -> (Hazard, bool) {
        let on_path = self.path.project((p.x, p.y));
        let (v_s, v_d) = self.path.velocity_at(on_path.s, (p.vx, p.vy));
        // Measured from the EV's departure point, as the EV's front is.
        let at = RoadPoint {
            s: on_path.s - self.origin,
            d: on_path.d,
        };
        let v = (v_s * self.horizon, v_d * self.horizon);
        let h = Hazard {
            id: 0,
            at,
            v,
            radius: p.width / 2.0,
        };
        let kerb = Kerb::from_link_state(&p.entering);
        let hazard = safety::is_hazard(&self.corridor(), at, h.next(), h.radius, kerb)
            || self.on_changing_lanes(p);
        (h, hazard)
    }

    /// Does the person over the next grid step reach either lane of a lane change the body
    /// has not yet passed (the band of the body's width along each lane over the change)?
    fn on_changing_lanes(&self, p: &Person) -> bool {
        let rear = self.front.s - self.body.length;
        let next = (p.x + p.vx * self.horizon, p.y + p.vy * self.horizon);
        let radius = p.width / 2.0;
        self.changes
            .iter()
            .filter(|c| rear < c.end)
            .flat_map(|c| &c.bands)
            .any(|band| {
                let lane = Corridor {
                    rear: 0.0,
                    d: 0.0,
                    half_width: self.body.half_width,
                    end: band.length(),
                };
                lane.reaches(band.project((p.x, p.y)), band.project(next), radius)
            })
    }

    /// The hazard's detection at its body image (see [`safety::body_image`]).
    fn detection(&self, h: &Hazard, sensor: Sensor) -> Detection {
        let img = if self.extended {
            safety::body_image_at(self.body, self.front, (h.at, h.next()), h.radius)
        } else {
            safety::body_image(self.body, self.front, h.at, h.radius)
        };
        Detection {
            id: h.id,
            class: ObjectClass::Pedestrian,
            s: img.s,
            d: img.d,
            v_s: h.v.0,
            v_d: h.v.1,
            sensor,
            confidence: 1.0,
        }
    }

    /// Moves the EV's front to SUMO's position (a projection near the last one).
    fn ego(&mut self, ev: &EvState) -> EgoState {
        let last = self.front.s + self.origin;
        let r = self
            .path
            .project_within((ev.x, ev.y), last - 20.0, last + 20.0);
        let a = ev.angle.to_radians();
        let (v_s, v_d) = self
            .path
            .velocity_at(r.s, (ev.speed * a.sin(), ev.speed * a.cos()));
        self.front = RoadPoint {
            s: r.s - self.origin,
            d: r.d,
        };
        EgoState {
            s: self.front.s,
            d: r.d,
            v_s: v_s * self.horizon,
            v_d: v_d * self.horizon,
            // A point: the detections the policies see are body images (see `detection`);
            // the severity measures use the real body (`SumoWorld::severity`).
            ..EgoState::default()
        }
    }

    /// The true judgement of a move of `moved` metres per grid step: the smallest gap between
    /// the swept body and a hazard's predicted disc (hazards behind the rear left out).
    fn true_gap(&self, truth: &[Hazard], moved: f64) -> Option<f64> {
        self.closest(truth, moved).map(|(_, g)| g)
    }

    /// The hazard nearest to the band the front sweeps over a move of `moved` metres
    /// ([`safety::advance_gap`]): its id and the gap.
    fn closest_ahead(&self, truth: &[Hazard], moved: f64) -> Option<(u64, f64)> {
        truth
            .iter()
            .map(|h| {
                let g = safety::advance_gap(self.body, self.front, moved, h.next(), h.radius);
                (h.id, g)
            })
            .reduce(|a, b| if b.1 < a.1 { b } else { a })
    }

    /// The hazard of [`Scene::true_gap`]'s smallest gap: its id and the gap (the first of
    /// equal gaps).
    fn closest(&self, truth: &[Hazard], moved: f64) -> Option<(u64, f64)> {
        truth
            .iter()
            .filter(|h| !safety::behind(self.body, self.front, h.next(), h.radius))
            .map(|h| {
                let g = safety::swept_gap(self.body, self.front, moved, h.next(), h.radius);
                (h.id, g)
            })
            .reduce(|a, b| if b.1 < a.1 { b } else { a })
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
    /// Distinct EV–vehicle collisions SUMO reported.
    pub sumo_vehicle_collisions: u32,
    /// Signals the EV passed at red or yellow.
    pub signal_violations: u32,
    /// Seconds the EV stood (commanded speed 0).
    pub waiting_seconds: f64,
    /// Times SUMO teleported it (`simulation.getStartingTeleportIDList`).
    pub teleports: u32,
    /// Why its run ended.
    pub end_reason: EndReason,
    /// Its longest stand (s at a commanded speed below [`Stands::STILL`]) and what held it at
    /// the stand's start.
    pub longest_stand: (f64, StandReason),
    /// SUMO's version string.
    pub sumo_version: String,
    /// Number of cameras found.
    pub cameras: usize,
    /// The objects log (with `Setup::objects`).
    pub objects: Option<crate::objects::ObjectsLog>,
    /// The hazards a sensor missed, and why, in order.
    pub misses: Vec<Miss>,
}

/// The world shapes of the EV's path and its crossings (for the objects log's scene).
pub(crate) struct Shapes {
    lane_width: f64,
    path: Vec<[f64; 2]>,
    crossings: Vec<Vec<[f64; 2]>>,
}

impl Shapes {
    fn of(route: &Route) -> Shapes {
        let pts = |s: &[(f64, f64)]| s.iter().map(|&(x, y)| [x, y]).collect::<Vec<_>>();
        Shapes {
            lane_width: route.lane_width,
            path: route.lanes.iter().flat_map(|(_, s)| pts(s)).collect(),
            crossings: route.crossings.iter().map(|c| pts(&c.shape)).collect(),
        }
    }
}

/// The objects log's scene of a run: SUMO's path, cameras, coverage and crossings.
fn scene_of(world: &SumoWorld) -> crate::objects::Scene {
    let shapes = &world.shapes;
    crate::objects::Scene {
        world: "sumo".into(),
        path: shapes.path.clone(),
        cameras: world
            .cameras
            .iter()
            .map(|c| crate::objects::SceneCamera {
                id: c.id.clone(),
                x: Some(c.x),
                y: Some(c.y),
                range: Some(c.range),
                span: None,
            })
            .collect(),
        coverage: world.spans.iter().map(|&(a, b)| [a, b]).collect(),
        crossings: shapes.crossings.clone(),
        road_width: shapes.lane_width,
        ev_length: world.scene.body.length,
        ev_width: world.scene.width,
    }
}

/// What SUMO reported about the EV over a run.
#[derive(Default)]
struct Reports {
    persons_hit: HashSet<(String, String)>,
    persons_hit_in_range: u32,
    vehicles_hit: HashSet<(String, String)>,
    signal_violations: u32,
    waiting_seconds: f64,
    /// The signals ahead at the last observation: (id, state).
    signals: Vec<(String, String)>,
    /// Times SUMO teleported the EV.
    teleports: u32,
    /// The EV left the simulation without an arrival (its observation found it gone).
    left: bool,
    /// Its stands.
    stands: Stands,
}

/// A clearing move goes ahead unless the band its front sweeps would touch a hazard's
/// predicted disc (gap ≤ this, m; [`safety::advance_gap`]: a person touching the body's side
/// waits for the EV to leave, so holding for them deadlocks both). A wider margin lets persons and the EV wait for each other (measured: with 0.5 m, 5 of
/// 10 runs on `sumo/default/dense` never arrive).
const CLEAR_GAP: f64 = 0.0;

/// Overlaps of the body with a range shorter than this (m) do not count: the EV's front lands
/// exactly on range ends (whole metres on the straight road), and a rotated copy of the
/// network must decide as the original does, not by the last bit of a float.
const TOUCH: f64 = 0.01;

/// sumo-gui's zoom (percent) while it follows the EV.
pub(crate) const GUI_ZOOM: f64 = 600.0;
/// How far (m) outside a camera's disc or the EV's sensing radius a vehicle's front may be
/// and still count as a possible occluder (longer than a bus is not needed: a line of sight
/// inside the disc meets only bodies that reach into it).
const OCCLUDER_MARGIN: f64 = 15.0;

/// The distance (m) the EV may still move up to a stop point `d` m ahead: none below
/// [`safety::TIE`], so that a rounding remainder (a rotated copy's front 0.6 µm short of where
/// the original's is) never becomes a move, which would be judged where standing is not.
fn creep(d: f64) -> f64 {
    if d < safety::TIE {
        0.0
    } else {
        d
    }
}

/// How far before a crossing of its path (m) the EV stops to yield.
const YIELD_GAP: f64 = 0.2;

/// Is a signal state one the EV must stop for (red, red-yellow, yellow)?
fn must_stop(state: &str) -> bool {
    state.chars().next().is_some_and(|c| "rRyYu".contains(c))
}

/// One step's sensing: occlusion and the detection model, with the run's perception stream.
struct Sensing<'a> {
    perception: Perception,
    vehicles: &'a [Footprint],
    misses: &'a mut Vec<Miss>,
    rng: &'a mut Pcg64Mcg,
    label: f64,
    /// Seconds per grid step (velocities are m per grid step).
    horizon: f64,
}

/// How a sensor saw a hazard: its confidence and the noise on its position and velocity.
#[derive(Clone, Copy, Default)]
struct Seen {
    confidence: f64,
    noise: [f64; 4],
}

impl Seen {
    /// The detection as the sensor reports it.
    fn apply(&self, d: Detection) -> Detection {
        let [s, dd, v_s, v_d] = self.noise;
        Detection {
            s: d.s + s,
            d: d.d + dd,
            v_s: d.v_s + v_s,
            v_d: d.v_d + v_d,
            confidence: self.confidence,
            ..d
        }
    }
}

impl Sensing<'_> {
    /// Does the sensor at `from` (range `range` m) detect person `p`? None when a vehicle
    /// hides it or the detection draw fails (a [`Miss`] named by `sensor`).
    fn sense(
        &mut self,
        from: (f64, f64),
        range: f64,
        p: &Person,
        sensor: &dyn Fn() -> String,
    ) -> Option<Seen> {
        let mut miss = |reason, by: String| {
            self.misses.push(Miss {
                time: self.label,
                person: p.id.clone(),
                sensor: sensor(),
                reason,
                by,
            })
        };
        if self.perception.occlusion {
            if let Some(v) = perception::occluder(from, (p.x, p.y), self.vehicles) {
                miss("occluded", v.id.clone());
                return None;
            }
        }
        let det = self.perception.detector;
        if det.is_perfect() {
            return Some(Seen {
                confidence: 1.0,
                ..Seen::default()
            });
        }
        let dist = (p.x - from.0).hypot(p.y - from.1);
        let confidence = det.probability(dist, range);
        if self.rng.random::<f64>() >= confidence {
            miss("not_detected", String::new());
            return None;
        }
        let (sp, sv) = (det.pos_sigma, det.vel_sigma * self.horizon);
        let rng = &mut *self.rng;
        let noise = [sp, sp, sv, sv].map(|sigma| sigma * perception::gaussian(rng));
        Some(Seen { confidence, noise })
    }
}

/// SUMO as a [`World`] for one controlled vehicle: every step the persons near it and the
/// cameras become frames. It never calls SUMO: the driver ([`super::fleet`]) hands it each
/// observation (`seen`) and sets the speed its move leaves (`speed`) in SUMO's next step,
/// whose arrivals and collisions it then reports back (`count_collisions`).
pub(crate) struct SumoWorld {
    /// The observation of the coming step, handed over by the driver ([`super::fleet`]; None:
    /// the vehicle has left).
    pub(crate) seen: Option<Observation>,
    /// The speed (m/s) the last move commanded, which the driver sets in SUMO's next step.
    pub(crate) speed: f64,
    scene: Scene,
    cameras: Vec<Camera>,
    /// The path's covered intervals (s from the departure point).
    spans: Vec<(f64, f64)>,
    frames: Frames,
    /// The ground truth's hazards (true positions).
    truth: Vec<Hazard>,
    /// Persons in a conflict (TTC below `road.conflict_ttc`) the last step and this one.
    conflicting: [Vec<u64>; 2],
    pub(crate) channel: Channel,
    onboard_range: f64,
    step_seconds: f64,
    step_length: f64,
    end: f64,
    /// How it drives ([`Driving`]).
    driving: Driving,
    /// The stop line of the first red/yellow signal ahead (m from the front).
    stop_line: Option<f64>,
    /// The gap to the vehicle ahead (m, SUMO's minGap kept).
    leader_gap: Option<f64>,
    /// How far it may move before a junction conflict area it must keep out of (m).
    junction_gap: Option<f64>,
    /// Whether its next lane change may start now (None: none is due on its lane).
    change_clear: Option<bool>,
    /// The index of its lane when it decided (SUMO's lane index on its edge: the trace's
    /// `lane`).
    pub(crate) lane: Option<u32>,
    /// Its move of this step starts its next lane change (the driver commands it).
    pub(crate) change_now: bool,
    /// SUMO's time after the last observed step, and its label.
    time: f64,
    label: f64,
    zone: Zone,
    step: u32,
    depart_time: Option<f64>,
    reports: Reports,
    /// The world positions of this step's hazards and of the EV (for the objects log).
    places: (Vec<(u64, Xy)>, Xy),
    /// sumo-gui: colour persons and the EV every step (and the screenshot still to take).
    gui: Option<Option<(String, f64)>>,
    /// The vehicle's state this step (sumo-gui colours the EV by it).
    state: VehicleState,
    perception: Perception,
    /// The other vehicles of this step (what may hide a person).
    vehicles: Vec<Footprint>,
    /// The hazards a sensor missed, over the run.
    misses: Vec<Miss>,
    /// This step's misses as the objects log shows them (only with the objects log).
    missed: Option<Vec<crate::objects::Missed>>,
    /// The sensors' draws (the run's perception stream).
    rng: Pcg64Mcg,
    /// The world shapes of its path (the objects log's scene).
    shapes: Shapes,
    /// `--vehicle-model` (None: Table 1, nothing classified).
    model: Option<VehicleModel>,
    /// With a model: every person near the EV this step (SUMO's id, its true state, what
    /// SUMO says of its next crossing).
    persons: Vec<(String, Hazard, Kerb)>,
    /// With a model: the keep-clear block the body last entered and the persons whose course
    /// then threatened its passage ([`Clearing`]).
    entry: Option<(usize, Vec<String>)>,
    /// The slow and fast speeds (m per grid step) and D_min (m): the look-ahead's.
    look: (f64, f64, f64),
}

impl SumoWorld {
    /// sumo-gui (the world of the vehicle it follows): colours this step's persons by what the
    /// city knows and sent and the EV by its state, before SUMO advances; requests the
    /// screenshot once its time has come.
    pub(crate) fn paint(&mut self, bridge: &Bridge) -> Result<()> {
        use crate::objects::{self, Places};
        if self.gui.is_none() {
            return Ok(());
        }
        let persons = objects::statuses(&self.frames)
            .into_iter()
            .map(|(id, s)| (self.name(id), s.rgba()))
            .collect();
        bridge.gui_paint(persons, objects::state_rgba(self.state))?;
        if let Some(shot) = self.gui.as_mut() {
            if let Some((path, _)) = shot.take_if(|(_, at)| self.label + 1e-9 >= *at) {
                bridge.gui_screenshot(&path)?;
            }
        }
        Ok(())
    }
}

impl crate::objects::Places for SumoWorld {
    fn name(&self, id: u64) -> String {
        self.person_name(id).unwrap_or("free_space").to_string()
    }

    fn xy(&self, id: u64) -> Option<(f64, f64)> {
        self.places.0.iter().find(|p| p.0 == id).map(|p| p.1)
    }

    fn ev_xy(&self) -> Option<(f64, f64)> {
        Some(self.places.1)
    }

    fn missed(&self) -> &[crate::objects::Missed] {
        self.missed.as_deref().unwrap_or_default()
    }
}

impl SumoWorld {
    /// Measures every `s` of the path from `origin` (path coordinates): the coverage, the
    /// keep-clear ranges, the crossings and the lane changes.
    fn set_origin(&mut self, origin: f64) {
        let scene = &mut self.scene;
        scene.origin = origin;
        for range in self
            .spans
            .iter_mut()
            .chain(scene.keep_clear.iter_mut())
            .chain(scene.crossings.iter_mut())
        {
            *range = (range.0 - origin, range.1 - origin);
        }
        for c in &mut scene.changes {
            (c.start, c.end) = (c.start - origin, c.end - origin);
        }
    }

    /// Does SUMO's own lane-change model drive it (so that its path may be planned afresh
    /// after an observation, [`Self::replan`])?
    pub(crate) fn replans(&self) -> bool {
        self.driving.sumo_lane_changes
    }

    /// With SUMO's own lane changes: has SUMO moved the vehicle (in the observation it was
    /// handed) off its path, to another lane than the path's lane where its front was?
    pub(crate) fn off_path(&self) -> bool {
        let ev = self.seen.as_ref().and_then(|o| o.ev.as_ref());
        let Some(lane) = ev
            .map(|e| &e.lane)
            .filter(|_| self.driving.sumo_lane_changes)
        else {
            return false;
        };
        let s = self.scene.front.s + self.scene.origin;
        let planned = self
            .scene
            .lanes
            .iter()
            .find(|(_, (a, b))| *a <= s && s <= *b);
        !lane.starts_with(':') && planned.is_some_and(|(id, _)| id != lane)
    }

    /// The path of vehicle `id` planned afresh (`route`, from the lane SUMO moved it to), `position`
    /// continuing from where its front is on the old path: the new path's `s` of the front
    /// (SUMO's position in the observation handed over) is the old one's.
    pub(crate) fn replan(&mut self, route: Route, id: &str) -> Result<()> {
        let Some(ev) = self.seen.as_ref().and_then(|o| o.ev.clone()) else {
            return Ok(());
        };
        let before = self.scene.ego(&ev).s;
        let horizon = self.scene.horizon;
        let mut scene = Scene::new(route, id, Some(self.scene.body.half_width), horizon)?;
        (scene.width, scene.body) = (self.scene.width, self.scene.body);
        scene.ids = std::mem::take(&mut self.scene.ids);
        scene.extended = self.scene.extended;
        let origin = scene.path.project((ev.x, ev.y)).s - before;
        scene.front = RoadPoint { s: before, d: 0.0 };
        self.spans = coverage(&scene.path, &self.cameras);
        self.scene = scene;
        self.set_origin(origin);
        Ok(())
    }

    /// Fills the frames from one observation: the hazards into the onboard and truth frames,
    /// every person the cameras see into the city's (non-hazards as bystanders). The onboard
    /// sensor (at the EV's front `at`) and each camera see the persons in their range and
    /// sector whose line of sight no other vehicle hides (with occlusion on), each detected
    /// with the sensors' detection model; each one missed is a [`Miss`].
    fn fill(&mut self, ego: EgoState, at: (f64, f64), near_ev: &[Person], cams: &[Vec<Person>]) {
        let f = &mut self.frames;
        for frame in [&mut f.onboard, &mut f.city, &mut f.truth] {
            frame.time = self.label;
            frame.ev = ego;
            frame.objects.clear();
        }
        self.truth.clear();
        self.places.0.clear();
        let mut sensing = Sensing {
            perception: self.perception,
            vehicles: &self.vehicles,
            misses: &mut self.misses,
            rng: &mut self.rng,
            label: self.label,
            horizon: self.step_seconds,
        };
        self.persons.clear();
        if self.model.is_some() {
            for p in near_ev {
                let (h, _) = self.scene.classify(p);
                let kerb = Kerb::from_link_state(&p.entering);
                self.persons.push((p.id.clone(), h, kerb));
            }
        }
        for p in near_ev {
            if let Some(h) = self.scene.hazard(p) {
                self.places.0.push((h.id, (p.x, p.y)));
                let d = self.scene.detection(&h, Sensor::Truth);
                self.truth.push(h);
                f.truth.objects.push(d);
                let ahead = d.s - ego.s;
                if ahead > 0.0 && ahead <= self.onboard_range {
                    let name = || "onboard".to_string();
                    if let Some(seen) = sensing.sense(at, self.onboard_range, p, &name) {
                        f.onboard.objects.push(seen.apply(Detection {
                            sensor: Sensor::Onboard,
                            ..d
                        }));
                    }
                }
            }
        }
        // Every person the cameras detect, once per step (the first camera that lists it),
        // hazards as pedestrians and the others as bystanders.
        let mut in_view = HashSet::new();
        for (k, (persons, cam)) in cams.iter().zip(&self.cameras).enumerate() {
            for p in persons {
                // (the subscription gives the disc; the sector narrows it, and a person within
                // `safety::TIE` of the disc's edge is outside, as a rotated copy would decide)
                if !cam.covers((p.x, p.y)) || in_view.contains(&p.id) {
                    continue;
                }
                let name = || format!("camera:{}", cam.id);
                if let Some(seen) = sensing.sense((cam.x, cam.y), cam.range, p, &name) {
                    in_view.insert(p.id.clone());
                    let d = self.scene.camera_detection(p, k as u32);
                    self.places.0.push((d.id, (p.x, p.y)));
                    f.city.objects.push(seen.apply(d));
                }
            }
        }
    }

    /// With the objects log: this step's misses (the tail of `misses`) as the log shows them,
    /// each person where it truly is, in road coordinates and classed as `fill` classes it.
    fn note_misses(&mut self, near_ev: &[Person], cams: &[Vec<Person>]) {
        let Some(missed) = self.missed.as_mut() else {
            return;
        };
        missed.clear();
        let now = self.label;
        let from = self
            .misses
            .iter()
            .rposition(|m| m.time != now)
            .map_or(0, |k| k + 1);
        for m in &self.misses[from..] {
            let mut persons = near_ev.iter().chain(cams.iter().flatten());
            let Some(p) = persons.find(|p| p.id == m.person) else {
                continue;
            };
            let why = match m.by.as_str() {
                "" => format!("{} {}", m.sensor, m.reason),
                by => format!("{} {} by {by}", m.sensor, m.reason),
            };
            missed.push(crate::objects::Missed {
                name: m.person.clone(),
                xy: (p.x, p.y),
                at: self.scene.sighting(p, Sensor::Truth),
                why,
            });
        }
    }

    /// The zone of the EV's front: in range where a camera covers it.
    fn zone_of(&self, q: (f64, f64), s: f64) -> Zone {
        if self.cameras.iter().any(|c| c.covers(q)) {
            Zone::In
        } else if self.spans.last().is_some_and(|&(_, b)| s > b) {
            Zone::After
        } else {
            Zone::Before
        }
    }

    /// Counts the signals passed since the last observation at red or yellow, and notes the
    /// first stop line ahead the EV must respect.
    fn signals(&mut self, ev: &EvState) {
        let now: Vec<(String, String)> = ev
            .signals
            .iter()
            .map(|(id, _, state)| (id.clone(), state.clone()))
            .collect();
        for (id, state) in &self.reports.signals {
            if must_stop(state) && !now.iter().any(|(i, _)| i == id) {
                self.reports.signal_violations += 1;
            }
        }
        self.reports.signals = now;
        self.stop_line = ev
            .signals
            .iter()
            .find(|(_, d, state)| *d >= 0.0 && must_stop(state))
            .map(|(_, d, _)| *d);
    }

    /// The speed (m/s) the EV is given for `action`: the policy's, stopped at a red or yellow
    /// stop line and behind the vehicle ahead (its gap less SUMO's minGap is never closed),
    /// before a crossing of its path while a hazard is within D_min of the move, and not
    /// standing on a keep-clear range unless the slow move's front would touch a person
    /// ([`CLEAR_GAP`]) or a vehicle is in the way, and held before its next lane change
    /// until the change can start ([`Self::lane_change`]). Also what bound it: of the limits
    /// that leave the lowest speed, the last in the order policy, person, red light, leader,
    /// junction foe, lane change ([`StandReason`]; the policy's own idle names the nearest
    /// person it knew ahead). And whether the lane change starts now.
    fn command(&self, action: VehicleAction, rules: &Rules) -> (f64, StandReason, bool) {
        let change_speed = rules.speeds[VehicleAction::Slow.index()] / self.step_seconds;
        let mut v = if self.scene.change_at.1 > 0 {
            change_speed // a running lane change ends at its speed
        } else {
            rules.speeds[action.index()] / self.step_seconds
        };
        let mut held = if v == 0.0 {
            self.known_nearest()
        } else {
            StandReason::None
        };
        if v == 0.0 && self.scene.on_keep_clear(self.scene.front.s) {
            let slow = rules.speeds[VehicleAction::Slow.index()];
            match self.scene.closest_ahead(&self.truth, slow) {
                Some((id, g)) if g <= CLEAR_GAP => held = self.person(id),
                _ => (v, held) = (slow / self.step_seconds, StandReason::None),
            }
        }
        // Yield before a crossing of the path while a hazard is within D_min of the move.
        let front = self.scene.front.s;
        let reach = front + v * self.step_length;
        let near = self
            .scene
            .closest(&self.truth, v * self.step_seconds)
            .filter(|&(_, g)| g < rules.d_min);
        let mut limit = |cap: f64, why: &dyn Fn() -> StandReason| {
            if cap <= v {
                (v, held) = (cap, why());
            }
        };
        if let Some(&(a, _)) = self
            .scene
            .crossings
            .iter()
            .find(|&&(a, _)| front <= a - YIELD_GAP + TOUCH && reach > a - YIELD_GAP + TOUCH)
        {
            if let Some((id, _)) = near {
                limit(creep(a - YIELD_GAP - front) / self.step_length, &|| {
                    self.person(id)
                });
            }
        }
        if let (Some(line), false) = (self.stop_line, self.driving.signal_blind) {
            limit(creep(line - 0.05) / self.step_length, &|| {
                StandReason::RedLight
            });
        }
        if let Some(gap) = self.leader_gap {
            limit(creep(gap) / self.step_length, &|| StandReason::Leader);
        }
        if let Some(gap) = self.junction_gap {
            limit(creep(gap) / self.step_length, &|| StandReason::JunctionFoe);
        }
        let (capped, change_now) = self.lane_change(v, change_speed);
        if capped < v {
            held = StandReason::LaneChange;
        }
        (capped, held, change_now)
    }

    /// A hazard of this world's frames as a stand's reason.
    fn person(&self, id: u64) -> StandReason {
        self.person_name(id)
            .map_or(StandReason::None, |n| StandReason::Person(n.to_string()))
    }

    /// The nearest person ahead the vehicle knew of when it acted (its onboard sensor's and
    /// what the city delivered), as a stand's reason; `none` without one.
    fn known_nearest(&self) -> StandReason {
        let f = &self.frames;
        let persons: Vec<Detection> = f
            .onboard
            .objects
            .iter()
            .chain(&f.known)
            .filter(|o| o.class == ObjectClass::Pedestrian)
            .copied()
            .collect();
        let nearest = frame::nearest_ahead(&f.onboard.ev, &persons).map(|(i, _)| persons[i].id);
        nearest.map_or(StandReason::None, |id| self.person(id))
    }

    /// The lane-change rule on the speed `v` the other rules leave: the EV never passes the
    /// start of its next lane change; there it starts it (true) at the lane-change speed when
    /// `v` allows that speed and the target lane has room (`change_clear`), else it waits.
    /// (With SUMO's own lane changes, `v` unchanged.)
    fn lane_change(&self, v: f64, change_speed: f64) -> (f64, bool) {
        let (next, running) = self.scene.change_at;
        let change = self.scene.changes.get(next);
        let Some(c) = change.filter(|_| running == 0 && !self.driving.sumo_lane_changes) else {
            return (v, false);
        };
        let ahead = c.start - self.scene.front.s;
        if ahead > TOUCH {
            return (v.min(creep(ahead) / self.step_length), false);
        }
        if v + 1e-9 >= change_speed && self.change_clear == Some(true) {
            (change_speed, true)
        } else {
            (0.0, false)
        }
    }

    /// Judges a move of `moved` m per grid step: observed as on the grid (body images),
    /// true by the swept-body gap to every hazard. A standing EV (with `standing_is_safe`) is
    /// not judged here: SUMO judges it after its step, a true violation exactly when SUMO
    /// reports that a person hit it ([`SumoWorld::standing_violation`]).
    fn judge(&mut self, moved: f64, rules: &Rules) -> Judgement {
        let f = &self.frames;
        let mut j = rules.judge(&f.onboard.ev, &[&f.onboard.objects, &f.known], &[], moved);
        j.aoi = Some(f.aoi());
        let min_true = self.scene.true_gap(&self.truth, moved);
        let judged = !(rules.standing_is_safe && moved == 0.0);
        j.min_true = min_true;
        j.true_violation = judged && min_true.is_some_and(|g| g < rules.d_min);
        if self.model.is_some() {
            j.true_unavoidable = Some(self.unavoidable(j.true_violation && judged, moved));
        }
        self.severity(j, moved, rules)
    }

    /// The severity measures of the shared judge ([`Rules::severity`]) on SUMO's own geometry:
    /// the EV's body (its vType's length and width) and the hazards' true positions and
    /// velocities in path coordinates, not the body images the policies see.
    fn severity(&mut self, j: Judgement, moved: f64, rules: &Rules) -> Judgement {
        let front = self.scene.front;
        let ego = EgoState {
            s: front.s,
            d: front.d,
            length: self.scene.body.length,
            width: self.scene.width,
            ..EgoState::default()
        };
        let truth: Vec<Detection> = self
            .truth
            .iter()
            .map(|h| Detection {
                id: h.id,
                class: ObjectClass::Pedestrian,
                s: h.at.s,
                d: h.at.d,
                v_s: h.v.0,
                v_d: h.v.1,
                sensor: Sensor::Truth,
                confidence: 1.0,
            })
            .collect();
        let [before, now] = &mut self.conflicting;
        std::mem::swap(before, now);
        let sev = rules.severity(&ego, &truth, moved, now);
        Judgement {
            min_body_distance: sev.min_body_distance,
            close_pass: sev.close_pass,
            min_ttc: sev.min_ttc,
            conflicts: now.iter().filter(|id| !before.contains(id)).count() as u32,
            ..j
        }
    }
}

/// The extended vehicle's look-ahead and the judge's classes (`--vehicle-model`).
impl SumoWorld {
    /// The keep-clear blocks of the path ([`safety::blocks`]).
    fn blocks(&self) -> Vec<(f64, f64)> {
        safety::blocks(&self.scene.keep_clear, self.scene.body.length)
    }

    /// The block the body (front at `s`) overlaps.
    fn block_at(&self, blocks: &[(f64, f64)], s: f64) -> Option<usize> {
        let rear = s - self.scene.body.length;
        blocks
            .iter()
            .position(|&(a, b)| rear < b - TOUCH && s > a + TOUCH)
    }

    /// The passage over the block a move of `moved` m per grid step (`actual` m in this SUMO
    /// step) enters from off it, on at `pass` m per grid step: None when it enters none, or
    /// the body is on one already.
    fn clearing(&self, moved: f64, actual: f64, pass: f64) -> Option<(usize, Clearing)> {
        let blocks = self.blocks();
        let front = self.scene.front;
        if self.block_at(&blocks, front.s).is_some() {
            return None;
        }
        let k = self.block_at(&blocks, front.s + actual)?;
        let (a, b) = blocks[k];
        let crossings = self
            .scene
            .crossings
            .iter()
            .filter(|&&(c0, c1)| c1 > a && c0 < b)
            .copied()
            .collect();
        let clearing = Clearing {
            body: self.scene.body,
            front,
            moved,
            slow: pass,
            end: b,
            crossings,
            d_min: self.look.2,
        };
        Some((k, clearing))
    }

    /// The names of this step's persons (of those named by `keep`) that threaten `c`: not
    /// waiting at a red crossing, and on course to come within D_min of the passage.
    fn threats(&self, c: &Clearing, keep: &dyn Fn(&str) -> bool) -> Vec<String> {
        self.persons
            .iter()
            .filter(|(name, h, kerb)| {
                *kerb != Kerb::Red && keep(name) && c.threatens(h.at, h.v, h.radius)
            })
            .map(|(name, _, _)| name.clone())
            .collect()
    }

    /// The extended state from Table 1's `state`: the move Table 1 gives is tested on the
    /// bodies themselves (a state whose move would come within D_min of a known hazard's
    /// predicted disc, the judge's swept-body gap, gives way to the next slower state), then
    /// against the passage of a keep-clear block it would enter ([`Self::foreseen`]).
    fn extended_state(&self, state: VehicleState) -> VehicleState {
        let (slow, fast, d_min) = self.look;
        let breach = |m: f64| self.known_gap(m).is_some_and(|g| g < d_min);
        let state = match state {
            VehicleState::S3 if breach(fast) && breach(slow) => VehicleState::S1,
            VehicleState::S3 if breach(fast) => VehicleState::S2,
            VehicleState::S0 | VehicleState::S2 if breach(slow) => VehicleState::S1,
            s => s,
        };
        let moved = [0.0, slow, fast][state.table1().index()];
        if state != VehicleState::S1 && self.foreseen(moved) {
            VehicleState::S1
        } else {
            state
        }
    }

    /// The smallest swept-body gap of a move of `moved` m per grid step to a hazard the
    /// vehicle knows of (its onboard sensor's and what it holds from the city), at what a
    /// perfect sensor measures of it this step.
    fn known_gap(&self, moved: f64) -> Option<f64> {
        let f = &self.frames;
        let known: HashSet<u64> = f
            .onboard
            .objects
            .iter()
            .chain(&f.known)
            .filter(|o| o.class == ObjectClass::Pedestrian)
            .map(|o| o.id)
            .collect();
        let (body, front) = (self.scene.body, self.scene.front);
        self.truth
            .iter()
            .filter(|h| known.contains(&h.id) && !safety::behind(body, front, h.next(), h.radius))
            .map(|h| safety::swept_gap(body, front, moved, h.next(), h.radius))
            .reduce(f64::min)
    }

    /// The extended state's look-ahead: would a move of `moved` m per grid step enter a
    /// keep-clear block whose passage a person the vehicle knows of (its onboard sensor's
    /// and what it holds from the city, hazards and bystanders) threatens? The vehicle knows
    /// of such a person what a perfect sensor measures of it this step.
    fn foreseen(&self, moved: f64) -> bool {
        let actual = moved / self.step_seconds * self.step_length;
        let Some((_, c)) = self.clearing(moved, actual, moved.max(self.look.0)) else {
            return false;
        };
        let f = &self.frames;
        let known: HashSet<&str> = f
            .onboard
            .objects
            .iter()
            .chain(&f.known)
            .filter(|o| o.class != ObjectClass::FreeSpace)
            .filter_map(|o| self.person_name(o.id))
            .collect();
        !self.threats(&c, &|name| known.contains(name)).is_empty()
    }

    /// Notes the block the move of `command` m/s enters, with every person near the EV
    /// whose course then threatens its passage (what the judge's `unforeseen` asks).
    fn note_entry(&mut self, command: f64) {
        let (moved, actual) = (command * self.step_seconds, command * self.step_length);
        if let Some((k, c)) = self.clearing(moved, actual, self.look.0) {
            self.entry = Some((k, self.threats(&c, &|_| true)));
        }
    }

    /// The extended hazard rule, for the city's frame: a person its cameras see whose course
    /// threatens the passage of the block a slow or fast move would enter this step is a
    /// hazard (a pedestrian, not a bystander), so every city may send it; the judge's truth
    /// keeps the paper's rule.
    fn mark_threats(&mut self) {
        let mut threats = Vec::new();
        for moved in [self.look.0, self.look.1] {
            let actual = moved / self.step_seconds * self.step_length;
            if let Some((_, c)) = self.clearing(moved, actual, moved) {
                threats.extend(self.threats(&c, &|_| true));
            }
        }
        if threats.is_empty() {
            return;
        }
        let names = &self.scene.ids.1;
        for o in &mut self.frames.city.objects {
            let name = names.get(o.id as usize).map(String::as_str);
            if o.class == ObjectClass::Bystander
                && name.is_some_and(|n| threats.iter().any(|t| t == n))
            {
                o.class = ObjectClass::Pedestrian;
            }
        }
    }

    /// The judge's class of this step's true violation (`violation`) of a move of `moved`
    /// m per grid step ([`Unavoidable`]; a standing EV's is SUMO's, set after its step).
    fn unavoidable(&self, violation: bool, moved: f64) -> Unavoidable {
        if !violation {
            return Unavoidable::No;
        }
        let (f, scene) = (&self.frames, &self.scene);
        let seen = |id, objs: &[Detection]| objs.iter().any(|o| o.id == id);
        let on_block = self.block_at(&self.blocks(), scene.front.s);
        // Every person within D_min of the move: unavoidable only if each one is.
        let mut classes = self
            .truth
            .iter()
            .filter(|h| !safety::behind(scene.body, scene.front, h.next(), h.radius))
            .filter(|h| {
                safety::swept_gap(scene.body, scene.front, moved, h.next(), h.radius) < self.look.2
            })
            .map(|h| {
                let name = self.person_name(h.id).unwrap_or_default();
                safety::classify_violation(safety::Violator {
                    seen: seen(h.id, &f.city.objects) || seen(h.id, &f.onboard.objects),
                    on_block,
                    entered: self
                        .entry
                        .as_ref()
                        .map(|(k, threats)| (*k, threats.iter().any(|t| t == name))),
                })
            });
        let first = classes.next().unwrap_or_default();
        if classes.all(|c| c != Unavoidable::No) {
            first
        } else {
            Unavoidable::No
        }
    }
}

impl World for SumoWorld {
    fn observe(&mut self) -> Result<Option<Sight>> {
        let Observation {
            time,
            ev,
            cameras,
            near_ev,
            vehicles,
        } = self.seen.take().unwrap_or_default();
        let Some(ev) = ev else {
            self.reports.left = true; // left the network without an arrival SUMO reported
            return Ok(None);
        };
        self.time = time;
        self.label = time - self.step_length;
        if self.depart_time.is_none() {
            self.depart_time = Some(self.label);
            let origin = self.scene.path.project((ev.x, ev.y)).s;
            self.scene.front.s = 0.0;
            self.set_origin(origin);
        }
        let ego = self.scene.ego(&ev);
        self.places.1 = (ev.x, ev.y);
        self.zone = self.zone_of((ev.x, ev.y), ego.s);
        self.signals(&ev);
        self.leader_gap = ev.leader_gap;
        self.junction_gap = ev.junction_gap;
        self.change_clear = ev.change_clear;
        self.lane = ev.lane.rsplit('_').next().and_then(|i| i.parse().ok());
        self.vehicles = vehicles;
        self.fill(ego, (ev.x, ev.y), &near_ev, &cameras);
        if self.model == Some(VehicleModel::Extended) {
            self.mark_threats();
        }
        self.note_misses(&near_ev, &cameras);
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

    fn seen_ev(&self) -> EgoState {
        self.frames.city.ev
    }

    fn transmit(&mut self, choice: &CityChoice, rules: &Rules) -> Result<Transmission> {
        let s = self.scene.front.s;
        let clear_until = self
            .spans
            .iter()
            .find(|&&(a, b)| a <= s && s <= b)
            .map(|&(_, b)| b);
        Ok(self.frames.transmit(
            choice,
            rules,
            &mut self.channel,
            (self.zone, self.label),
            clear_until,
        ))
    }

    fn vehicle_state(&mut self, rules: &Rules) -> VehicleState {
        let state = self.frames.vehicle_state(rules);
        self.state = if self.model == Some(VehicleModel::Extended) {
            self.extended_state(state)
        } else {
            state
        };
        self.state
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
        serde_json::to_string(&scene_of(self)).ok()
    }

    fn advance(&mut self, action: VehicleAction, rules: &Rules) -> Result<Advance> {
        let (command, held, change_now) = self.command(action, rules); // m/s
        let scene = &mut self.scene;
        if change_now {
            let steps = scene.changes[scene.change_at.0].steps;
            scene.change_at = (scene.change_at.0 + 1, steps.saturating_sub(1));
        } else if scene.change_at.1 > 0 {
            scene.change_at.1 -= 1;
        }
        self.change_now = change_now;
        let judgement = self.judge(command * self.step_seconds, rules);
        if self.model.is_some() {
            self.note_entry(command);
        }
        // (the driver sets the speed in SUMO's step, which reports arrivals and collisions)
        self.speed = command;
        if command == 0.0 {
            self.reports.waiting_seconds += self.step_length;
        }
        self.reports.stands.add(command, self.step_length, || held);
        let depart = self.depart_time.unwrap_or(self.label);
        let advance = Advance {
            time: depart + self.step as f64 * self.step_length,
            position: self.frames.onboard.ev.s,
            moved: command * self.step_length,
            judgement,
            // The hazards among them (full_objects counts every person the cameras see).
            pedestrians_in_range: Some(
                self.frames
                    .city
                    .objects
                    .iter()
                    .filter(|o| o.class != ObjectClass::Bystander)
                    .count() as u32,
            ),
            ending: if self.end >= 0.0 && self.time >= self.end {
                Ending::Stopped
            } else {
                Ending::Continue
            },
        };
        self.step += 1;
        Ok(advance)
    }

    fn log_objects(&self, record: &StepRecord, out: &mut Vec<crate::objects::ObjectRow>) {
        crate::objects::step_rows(record, &self.frames, self, out);
    }
}

impl SumoWorld {
    /// What the city's cameras see this step in this vehicle's frame (every person, hazards
    /// of this vehicle as pedestrians).
    pub(crate) fn city_frame(&self) -> &crate::frame::SemanticFrame {
        &self.frames.city
    }

    /// SUMO's id of a person of this world's frames.
    pub(crate) fn person_name(&self, id: u64) -> Option<&str> {
        self.scene.ids.1.get(id as usize).map(String::as_str)
    }

    /// Counts `n` teleports SUMO began for the EV in the step of the last move.
    pub(crate) fn count_teleports(&mut self, n: usize) {
        self.reports.teleports += n as u32;
    }

    /// Has SUMO teleported the EV (so that no arrival is one)?
    pub(crate) fn teleported(&self) -> bool {
        self.reports.teleports > 0
    }

    /// The true violation of the last move `record` once SUMO has stepped, given whether SUMO
    /// reported an EV–person collision in that step (`hit`): for a standing EV (with
    /// `standing_is_safe`) exactly `hit` (a person who walks up to a standing EV and stops at
    /// it, as SUMO's pedestrians do, is yielded to; one SUMO says hit it is a violation), None
    /// for a move (judged before it, [`SumoWorld::judge`]).
    pub(crate) fn standing_violation(
        record: &StepRecord,
        rules: &Rules,
        hit: bool,
    ) -> Option<bool> {
        (rules.standing_is_safe && record.speed == 0.0).then_some(hit)
    }

    /// Counts the collisions SUMO reported for the step of the last move (distinct pairs).
    pub(crate) fn count_collisions(&mut self, collisions: Vec<Collision>) {
        let in_range = self.zone == Zone::In;
        let r = &mut self.reports;
        for Collision {
            collider,
            victim,
            with_person,
        } in collisions
        {
            if !with_person {
                r.vehicles_hit.insert((collider, victim));
            } else if r.persons_hit.insert((collider, victim)) && in_range {
                r.persons_hit_in_range += 1;
            }
        }
    }

    /// The run of this world once it ended: its totals, trace and objects log (its rows) and
    /// what SUMO reported.
    pub(crate) fn into_run(
        self,
        totals: Totals,
        (trace, objects): (Vec<StepRecord>, Option<Vec<crate::objects::ObjectRow>>),
        sumo_version: String,
    ) -> CosimRun {
        let objects = objects.map(|rows| crate::objects::ObjectsLog {
            rows,
            scene: scene_of(&self),
        });
        let r = self.reports;
        let end_reason = if r.teleports > 0 {
            EndReason::Teleported
        } else if totals.arrived {
            EndReason::Arrived
        } else if r.left {
            EndReason::Truncated
        } else {
            EndReason::EndTime
        };
        CosimRun {
            objects,
            trace,
            arrived: totals.arrived,
            totals,
            depart_time: self.depart_time.unwrap_or(f64::NAN),
            step_length: self.step_length,
            sumo_collisions: r.persons_hit.len() as u32,
            sumo_collisions_in_range: r.persons_hit_in_range,
            sumo_vehicle_collisions: r.vehicles_hit.len() as u32,
            signal_violations: r.signal_violations,
            waiting_seconds: r.waiting_seconds,
            teleports: r.teleports,
            end_reason,
            longest_stand: r.stands.longest(),
            sumo_version,
            cameras: self.cameras.len(),
            misses: self.misses,
        }
    }
}

/// What every vehicle's world of one simulation shares: the cameras, SUMO's clock and the
/// run's settings.
pub(crate) struct Common<'s> {
    pub(crate) setup: &'s Setup,
    pub(crate) cfg: &'s GridConfig,
    pub(crate) cameras: &'s [Camera],
    pub(crate) step_length: f64,
    pub(crate) end: f64,
}

impl<'s> Common<'s> {
    /// The shared parts; `clock`: SUMO's step length and end time (s).
    pub(crate) fn of(
        setup: &'s Setup,
        cfg: &'s GridConfig,
        cameras: &'s [Camera],
        (step_length, end): (f64, f64),
    ) -> Common<'s> {
        Common {
            setup,
            cfg,
            cameras,
            step_length,
            end,
        }
    }
}

/// The world of vehicle `ev` (just taken: `route` is its path) with its own channel and
/// sensor streams (`seeds`: channel, perception); with `gui`, the vehicle sumo-gui follows.
pub(crate) fn world_of(
    common: &Common,
    ev: &str,
    route: Route,
    seeds: (u64, u64),
    gui: bool,
) -> Result<SumoWorld> {
    let (setup, cfg) = (common.setup, common.cfg);
    let shapes = Shapes::of(&route);
    let scene = Scene::new(route, ev, setup.hazard_half_width, cfg.road.step_seconds)?;
    let cameras = common.cameras.to_vec();
    let spans = coverage(&scene.path, &cameras);
    let mut world = SumoWorld {
        seen: None,
        speed: 0.0,
        scene,
        cameras,
        spans,
        frames: Frames::new(&cfg.receiver, cfg.road.step_seconds),
        truth: Vec::new(),
        conflicting: [Vec::new(), Vec::new()],
        channel: Channel::new(&cfg.channel, cfg.road.step_seconds, seeds.0),
        onboard_range: cfg.road.onboard_range,
        step_seconds: cfg.road.step_seconds,
        step_length: common.step_length,
        end: common.end,
        driving: setup.driving.clone(),
        stop_line: None,
        leader_gap: None,
        junction_gap: None,
        change_clear: None,
        lane: None,
        change_now: false,
        time: 0.0,
        label: 0.0,
        zone: Zone::Before,
        step: 0,
        depart_time: None,
        reports: Reports::default(),
        places: (Vec::new(), (0.0, 0.0)),
        gui: gui.then(|| setup.screenshot.clone()),
        state: VehicleState::S0,
        perception: setup.perception,
        vehicles: Vec::new(),
        misses: Vec::new(),
        missed: setup.objects.then(Vec::new),
        rng: Pcg64Mcg::seed_from_u64(seeds.1),
        shapes,
        model: setup.driving.vehicle_model,
        persons: Vec::new(),
        entry: None,
        look: (
            cfg.vehicle.slow_speed,
            cfg.vehicle.fast_speed,
            cfg.road.d_min,
        ),
    };
    world.scene.extended = setup.driving.vehicle_model == Some(VehicleModel::Extended);
    Ok(world)
}

/// Warns once per vType (per process: a fleet has many vehicles of one type) when a controlled
/// vehicle's vType cannot make the Table 1 speed changes within one step ([`Route::vtype_warning`]).
pub(crate) fn warn_vtype(route: &Route, ev: &str, cfg: &GridConfig) {
    static WARNED: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    let step = cfg.road.step_seconds;
    let speeds = [
        0.0,
        cfg.vehicle.slow_speed / step,
        cfg.vehicle.fast_speed / step,
    ];
    let Some(w) = route.vtype_warning(ev, &speeds, step) else {
        return;
    };
    let mut warned = WARNED.lock().unwrap_or_else(|e| e.into_inner());
    if !warned.contains(&route.vtype) {
        warned.push(route.vtype.clone());
        eprintln!("{w}");
    }
}

/// The cameras of the loaded files, subscribed to the persons in their discs, and (with
/// occlusion) the vehicles that may hide them watched.
fn watch(bridge: &Bridge, setup: &Setup) -> Result<Vec<Camera>> {
    let cameras = parse_cameras(bridge.cameras()?)?;
    if cameras.is_empty() {
        eprintln!(
            "goalcom: warning: no POI of type \"camera\" in the loaded files: the city is blind"
        );
    }
    let subs: Vec<(String, f64)> = cameras.iter().map(|c| (c.id.clone(), c.range)).collect();
    bridge.subscribe_cameras(&subs)?;
    if setup.perception.occlusion {
        // A vehicle whose front is up to a body length outside a disc may still hide a person.
        let zones: Vec<(f64, f64, f64)> = cameras
            .iter()
            .map(|c| (c.x, c.y, c.range + OCCLUDER_MARGIN))
            .collect();
        bridge.watch_vehicles(&zones, setup.sense_radius + OCCLUDER_MARGIN)?;
    }
    Ok(cameras)
}

/// A started co-simulation: SUMO's version, the cameras watched, the step length and the end
/// time (s; negative: none).
pub(crate) struct Started {
    pub(crate) bridge: Bridge,
    pub(crate) version: String,
    pub(crate) cameras: Vec<Camera>,
    pub(crate) step_length: f64,
    pub(crate) end: f64,
}

/// Starts SUMO for `setup` and watches its cameras.
pub(crate) fn start(runtime: &Runtime, setup: &Setup) -> Result<Started> {
    let _p = super::profile::section("rust.start");
    let bridge = Bridge::start(runtime, setup.backend, &setup.sumo_args)?;
    let version = bridge.version()?;
    let cameras = watch(&bridge, setup)?;
    let step_length = bridge.delta_t()?;
    let end = bridge.end_time()?;
    Ok(Started {
        bridge,
        version,
        cameras,
        step_length,
        end,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poi(id: &str, x: f64, y: f64, range: &str) -> CameraPoi {
        CameraPoi {
            id: id.into(),
            x,
            y,
            range: range.into(),
            fov: String::new(),
            heading: String::new(),
        }
    }

    /// Two straight lanes 3.2 m apart (lane 0 at y = 0, lane 1 at y = 3.2) and a path that
    /// changes from lane 0 to lane 1 between x = 10 and x = 11.
    fn changing_route() -> Route {
        let cut = |y: f64, a: f64, b: f64| vec![(a, y), (b, y)];
        Route {
            lanes: vec![
                ("e_0".into(), cut(0.0, 0.0, 10.0)),
                ("e_0>e_1".into(), vec![(10.0, 0.0), (11.0, 3.2)]),
                ("e_1".into(), cut(3.2, 11.0, 100.0)),
            ],
            internal: vec![false; 3],
            crossings: Vec::new(),
            changes: vec![super::super::bridge::LaneChange {
                piece: 1,
                steps: 1,
                lane: "e_1".into(),
                bands: vec![cut(0.0, 5.5, 11.0), cut(3.2, 5.5, 11.0)],
            }],
            lane_width: 3.2,
            vehicle_class: "passenger".into(),
            length: 4.5,
            width: 1.8,
            vtype: "t".into(),
            accel: 5.0,
            decel: 9.0,
            max_speed: 5.0,
        }
    }

    fn person(x: f64, y: f64) -> Person {
        Person {
            id: "p".into(),
            x,
            y,
            vx: 0.0,
            vy: 0.0,
            lane: "e_1".into(),
            width: 0.5,
            entering: String::new(),
        }
    }

    #[test]
    fn a_lane_change_makes_hazards_of_persons_on_either_lane() {
        let mut scene = Scene::new(changing_route(), "ev", None, 1.0).unwrap();
        let c = &scene.changes[0];
        assert!((c.start - 10.0).abs() < 1e-9 && (c.end - (10.0 + 1f64.hypot(3.2))).abs() < 1e-9);
        scene.front = RoadPoint { s: 9.0, d: 0.0 };
        // On the target lane beside the EV, before the change: off the path's corridor, on
        // the target lane's band.
        let beside = person(8.0, 3.2);
        assert!(!safety::is_hazard(
            &scene.corridor(),
            scene.path.project((8.0, 3.2)),
            scene.path.project((8.0, 3.2)),
            0.25,
            Kerb::None
        ));
        assert!(scene.classify(&beside).1);
        // Two lanes away: no hazard.
        assert!(!scene.classify(&person(8.0, 6.4)).1);
        // Once the body has passed the change, its bands no longer count.
        scene.front = RoadPoint { s: 30.0, d: 0.0 };
        assert!(!scene.on_changing_lanes(&person(8.0, 3.2)));
    }

    #[test]
    fn camera_sectors_are_checked() {
        let with = |fov: &str, heading: &str| {
            parse_cameras(vec![CameraPoi {
                fov: fov.into(),
                heading: heading.into(),
                ..poi("cam7", 0.0, 0.0, "30")
            }])
        };
        let c = with("90", "90").unwrap().remove(0);
        assert_eq!(
            c.sector,
            Sector {
                heading: 90.0,
                fov: 90.0
            }
        );
        assert!(c.covers((20.0, 0.0)) && !c.covers((-20.0, 0.0)) && !c.covers((0.0, 20.0)));
        assert!(!c.covers((40.0, 0.0)));
        assert_eq!(with("", "").unwrap()[0].sector, Sector::default());
        for (fov, heading, key) in [
            ("0", "", "fov"),
            ("400", "", "fov"),
            ("wide", "", "fov"),
            ("90", "east", "heading"),
            ("90", "inf", "heading"),
        ] {
            let e = with(fov, heading).unwrap_err().to_string();
            assert!(e.contains("cam7") && e.contains(key), "{e}");
        }
    }

    #[test]
    fn camera_ranges_must_be_numbers() {
        let ok = parse_cameras(vec![poi("a", 1.0, 2.0, "31")]).unwrap();
        assert_eq!(ok[0].range, 31.0);
        let e = parse_cameras(vec![poi("cam1", 0.0, 0.0, "far")]).unwrap_err();
        assert!(
            e.to_string().contains("cam1") && e.to_string().contains("far"),
            "{e}"
        );
        assert!(parse_cameras(vec![poi("c", 0.0, 0.0, "-3")]).is_err());
        assert!(parse_cameras(vec![poi("c", 0.0, 0.0, "")]).is_err());
    }

    #[test]
    fn coverage_of_the_default_cameras() {
        let path = Polyline::new([(0.0, 0.0), (250.0, 0.0)], "t").unwrap();
        let cams = parse_cameras(vec![
            poi("a", 90.0, -5.0, "31"),
            poi("b", 150.0, -5.0, "31"),
        ])
        .unwrap();
        let spans = coverage(&path, &cams);
        assert_eq!(spans.len(), 1, "{spans:?}");
        let (a, b) = spans[0];
        assert!(
            (a - 59.5).abs() < 0.26 && (b - 180.5).abs() < 0.26,
            "{a} {b}"
        );
        assert!(coverage(&path, &[]).is_empty());
        // Disjoint discs leave a gap: two intervals, and nothing between them.
        let apart =
            parse_cameras(vec![poi("a", 50.0, 0.0, "10"), poi("b", 150.0, 0.0, "20")]).unwrap();
        let spans = coverage(&path, &apart);
        // (each end is the last sample inside: a disc's edge itself counts as outside by TIE)
        assert_eq!(spans.len(), 2, "{spans:?}");
        for ((a, b), (x, y)) in spans.into_iter().zip([(40.0, 60.0), (130.0, 170.0)]) {
            assert!((a - x).abs() < 0.26 && (b - y).abs() < 0.26, "{a} {b}");
        }
    }
}
