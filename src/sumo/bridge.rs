//! The co-simulation's SUMO calls: a [`Simulation`] plus the EV and the cameras, through the
//! run's `bridge.py` `Session` (one Rust → Python crossing per call; its handles are looked up
//! once, at start). Results are extracted into the typed structs here
//! (`#[derive(FromPyObject)]`, one dict key per field). Works with libsumo in this process or
//! with traci driving a `sumo`/`sumo-gui` process on a free loopback port.

use super::perception::Footprint;
use super::runtime::{Runtime, Simulation};
use crate::error::{Error, Result};
use pyo3::prelude::*;
use std::sync::Arc;

pub use super::runtime::{Backend, Collision, Stepped};

/// A person as SUMO reports it: id, world position and velocity (m, m/s), its lane and width,
/// and SUMO's link state into the crossing in conflict with the EV's path it walks onto next.
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct Person {
    /// SUMO person id.
    pub id: String,
    /// World x (m).
    pub x: f64,
    /// World y (m).
    pub y: f64,
    /// World velocity x (m/s).
    pub vx: f64,
    /// World velocity y (m/s).
    pub vy: f64,
    /// Lane id.
    pub lane: String,
    /// Width (m): the diameter of its disc.
    pub width: f64,
    /// The state of SUMO's link from its walking area into its next edge, when that edge is a
    /// crossing in conflict with the EV's path (`G`, `g`, `M`, `m`, `r`, …); `on` while it is on
    /// such a crossing; empty otherwise.
    pub entering: String,
}

/// The EV as its variable subscription reports it.
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct EvState {
    /// World x of its front (m).
    pub x: f64,
    /// World y of its front (m).
    pub y: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Heading (degrees, SUMO's: clockwise from north).
    pub angle: f64,
    /// Lane id.
    pub lane: String,
    /// Gap (m) from its front + minGap to the vehicle ahead within 50 m, if any.
    pub leader_gap: Option<f64>,
    /// How far (m) it may still move before a junction conflict area it must not enter yet,
    /// because another vehicle is in it or about to reach it (`Session._junction_gap`).
    pub junction_gap: Option<f64>,
    /// Whether its next planned lane change may start now (the vehicles ahead and behind on
    /// the target lane leave room, `Session._change_clear`); None while none is due on its
    /// lane.
    pub change_clear: Option<bool>,
    /// The signals ahead on its route (`vehicle.getNextTLS`): `<tls>#<link index>`, distance
    /// from the front to the stop line (m), state (`G`, `g`, `y`, `r`, …).
    pub signals: Vec<(String, f64, String)>,
}

/// What SUMO shows the controller before a decision.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation {
    /// Simulation time (s).
    pub time: f64,
    /// The EV, if it is driving.
    pub ev: Option<EvState>,
    /// Persons within range of each camera, in camera order (one list for the whole fleet
    /// unless a person's `entering` is this vehicle's own).
    pub cameras: Arc<Vec<Vec<Person>>>,
    /// Persons within the EV's sensing radius.
    pub near_ev: Vec<Person>,
    /// The other vehicles near the cameras and the EV (empty unless
    /// [`Bridge::watch_vehicles`] was called): what may hide a person.
    pub vehicles: Vec<Footprint>,
}

/// What one step shows the whole fleet (`Session.fleet_observe_all` in `bridge.py`): the
/// cameras' persons once, with `entering` empty, and each vehicle's own part.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct FleetObservation {
    time: f64,
    cameras: Vec<Vec<Person>>,
    /// The bodies of the vehicles some vehicle's `vehicles` lists.
    footprints: Vec<Footprint>,
    each: Vec<OwnObservation>,
}

/// One vehicle's part of a [`FleetObservation`].
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct OwnObservation {
    ev: Option<EvState>,
    near_ev: Vec<Person>,
    /// The vehicles that may hide its persons, as indices into the step's `footprints`.
    vehicles: Vec<usize>,
    /// Its own `entering` of camera persons: (camera, index in its list, state).
    entering: Vec<(usize, usize, String)>,
}

impl FleetObservation {
    /// Each vehicle's [`Observation`], in the order asked.
    fn split(self) -> Vec<Observation> {
        let cameras = Arc::new(self.cameras);
        let (time, footprints) = (self.time, self.footprints);
        self.each
            .into_iter()
            .map(|own| {
                let cameras = if own.ev.is_none() {
                    Arc::default()
                } else if own.entering.is_empty() {
                    Arc::clone(&cameras)
                } else {
                    let mut mine = (*cameras).clone();
                    for (k, j, state) in own.entering {
                        if let Some(p) = mine.get_mut(k).and_then(|c| c.get_mut(j)) {
                            p.entering = state;
                        }
                    }
                    Arc::new(mine)
                };
                Observation {
                    time,
                    ev: own.ev,
                    cameras,
                    near_ev: own.near_ev,
                    vehicles: own
                        .vehicles
                        .iter()
                        .filter_map(|&k| footprints.get(k).cloned())
                        .collect(),
                }
            })
            .collect()
    }
}

/// What one step of a fleet did (`Session.fleet_step` in `bridge.py`).
#[derive(Clone, Debug, Default, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct FleetStepped {
    /// Simulation time after the step (s).
    pub time: f64,
    /// Vehicles still running or waiting to be inserted (SUMO's "min expected number").
    pub expected: i64,
    /// The vehicles to control that departed in this step, in SUMO's order.
    pub departed: Vec<String>,
    /// The vehicles listed by id that SUMO loaded in this step.
    pub loaded: Vec<String>,
    /// The controlled vehicles that arrived in this step.
    pub arrived: Vec<String>,
    /// The collisions of this step that involve a controlled vehicle.
    pub collisions: Vec<Collision>,
    /// The controlled vehicles SUMO began to teleport in this step (one entry per teleport).
    pub teleported: Vec<String>,
}

/// A POI of type "camera" as the loaded files give it (its range not yet parsed).
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct CameraPoi {
    /// POI id.
    pub id: String,
    /// World x (m).
    pub x: f64,
    /// World y (m).
    pub y: f64,
    /// The raw `range` parameter (empty when missing).
    pub range: String,
    /// The raw `fov` parameter (degrees; empty when missing: a full disc).
    pub fov: String,
    /// The raw `heading` parameter (degrees, SUMO's angle; empty when missing).
    pub heading: String,
}

/// A crossing lane in conflict with one of the EV's lanes (SUMO's internal foes).
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct CrossingLane {
    /// Lane id.
    pub id: String,
    /// Its shape (centre line).
    pub shape: Vec<(f64, f64)>,
    /// Its width (m).
    pub width: f64,
}

/// A lane change of the EV's path (`Session._edge_lanes` in `bridge.py`).
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct LaneChange {
    /// The index in [`Route::lanes`] of the change's own piece: the EV's front from where it
    /// leaves one lane to where it has reached the next.
    pub piece: usize,
    /// SUMO steps it takes (each at the lane-change speed).
    pub steps: u32,
    /// The lane it changes to.
    pub lane: String,
    /// The shapes of both lanes over the change (from the body's rear where it starts to the
    /// front where it ends): hazards on either lane count.
    pub bands: Vec<Vec<(f64, f64)>>,
}

/// The EV's path as the bridge reports it.
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct Route {
    /// The lanes it will drive, from its departure lane on, with their shapes.
    pub lanes: Vec<(String, Vec<(f64, f64)>)>,
    /// Which of them are junction-internal.
    pub internal: Vec<bool>,
    /// The crossings in conflict with them.
    pub crossings: Vec<CrossingLane>,
    /// Its lane changes, in order.
    pub changes: Vec<LaneChange>,
    /// Width of the EV's first lane (m).
    pub lane_width: f64,
    /// The EV's vehicle class, e.g. `passenger`.
    pub vehicle_class: String,
    /// The EV's length (m, its vType's).
    pub length: f64,
    /// The EV's width (m).
    pub width: f64,
    /// The EV's vType.
    pub vtype: String,
    /// Its vType's acceleration (m/s²).
    pub accel: f64,
    /// Its vType's deceleration (m/s²).
    pub decel: f64,
    /// Its vType's maximum speed (m/s).
    pub max_speed: f64,
}

impl Route {
    /// A warning when the EV's vType cannot make the speed changes of `speeds` (m/s) within
    /// one step of `step_length` s: goalcom sets the speed anyway (speed mode 32 ignores the
    /// vType's limits), so the EV would brake or speed up harder than its vType says it can;
    /// or its maximum speed is below the fastest one, which it then never reaches.
    pub fn vtype_warning(&self, ev: &str, speeds: &[f64], step_length: f64) -> Option<String> {
        let fastest = speeds.iter().copied().fold(0.0, f64::max);
        let need = fastest / step_length;
        let short = |have: f64| have + 1e-9 < need;
        let what = if self.max_speed + 1e-9 < fastest {
            format!(
                "max speed {} m/s is below the fastest action's {fastest} m/s, which it never reaches",
                self.max_speed
            )
        } else if short(self.accel) || short(self.decel) {
            format!(
                "accel {} and decel {} m/s² cannot change between 0 and {fastest} m/s within one \
                 {step_length} s step (that needs {need} m/s²); goalcom sets the speed anyway, \
                 so the EV brakes and speeds up harder than its vType allows",
                self.accel, self.decel
            )
        } else {
            return None;
        };
        Some(format!(
            "goalcom: warning: --ev {ev}: its vType {:?}: {what}; give it accel and decel ≥ {need} \
             (the shipped evType: accel 5, decel 9, maxSpeed 5; docs/sumo.md)",
            self.vtype
        ))
    }
}

/// The session methods the co-simulation calls, looked up once at start.
struct Handles {
    cameras: Py<PyAny>,
    subscribe_cameras: Py<PyAny>,
    watch_vehicles: Py<PyAny>,
    fleet_observe_all: Py<PyAny>,
    fleet_step: Py<PyAny>,
}

/// A running co-simulation: the simulation and its EV and camera calls. Dropping it closes
/// SUMO.
pub struct Bridge {
    sim: Simulation,
    handles: Handles,
}

impl Bridge {
    /// Starts SUMO with `args` (SUMO options, no program name) on `backend` (see
    /// [`Simulation::start`]; a failed start is always followed by closing SUMO).
    pub fn start(runtime: &Runtime, backend: Backend, args: &[String]) -> Result<Bridge> {
        let sim = Simulation::start(runtime, backend, args)?;
        let handles = Handles {
            cameras: sim.handle("cameras_found")?,
            subscribe_cameras: sim.handle("subscribe_cameras")?,
            watch_vehicles: sim.handle("watch_vehicles")?,
            fleet_observe_all: sim.handle("fleet_observe_all")?,
            fleet_step: sim.handle("fleet_step")?,
        };
        Ok(Bridge { sim, handles })
    }

    /// The simulation underneath.
    pub fn simulation(&mut self) -> &mut Simulation {
        &mut self.sim
    }

    /// SUMO's version string, e.g. `SUMO 1.28.0`.
    pub fn version(&self) -> Result<String> {
        self.sim.version()
    }

    /// Every POI of type "camera".
    pub fn cameras(&self) -> Result<Vec<CameraPoi>> {
        self.sim.call(&self.handles.cameras, ())
    }

    /// Subscribes to the persons within each camera's range (`(POI id, range in m)`).
    pub fn subscribe_cameras(&self, cams: &[(String, f64)]) -> Result<()> {
        self.sim
            .run_handle(&self.handles.subscribe_cameras, (cams.to_vec(),))
    }

    /// From now on [`Bridge::fleet_observe_all`] also reports the vehicles other than the EV whose
    /// front is inside one of `zones` (`(x, y, radius)`, m) or within `ev_reach` m of the EV.
    pub fn watch_vehicles(&self, zones: &[(f64, f64, f64)], ev_reach: f64) -> Result<()> {
        self.sim
            .run_handle(&self.handles.watch_vehicles, (zones.to_vec(), ev_reach))
    }

    /// The configured end time (s; negative when none is set).
    pub fn end_time(&self) -> Result<f64> {
        self.sim.end_time()
    }

    /// The step length (s).
    pub fn delta_t(&self) -> Result<f64> {
        self.sim.delta_t()
    }

    /// The vehicles to control, by id and (unless empty) by vType.
    pub fn fleet_setup(&self, ids: &[String], vtype: &str) -> Result<()> {
        let f = self.sim.handle("fleet_setup")?;
        self.sim.run_handle(&f, (ids.to_vec(), vtype))
    }

    /// Takes control of vehicle `ev`, which just departed (speed mode 32; lane-change mode 0
    /// unless `sumo_changes`: SUMO's own lane-change model drives its lanes), subscribes to its
    /// state and to the persons within `radius` of it, and returns its path, with its lane
    /// changes at `change_speed` m/s.
    pub fn fleet_take(
        &self,
        ev: &str,
        radius: f64,
        change_speed: f64,
        sumo_changes: bool,
    ) -> Result<Route> {
        let f = self.sim.handle("fleet_take")?;
        self.sim.call(&f, (ev, radius, change_speed, sumo_changes))
    }

    /// Vehicle `ev`'s path planned afresh from the lane it is on now (SUMO's own lane-change
    /// model moved it).
    pub fn fleet_replan(&self, ev: &str, change_speed: f64) -> Result<Route> {
        let f = self.sim.handle("fleet_replan")?;
        self.sim.call(&f, (ev, change_speed))
    }

    /// What the controllers of vehicles `evs` see now, in their order (one crossing for all;
    /// each observed as if alone, one after the other).
    pub fn fleet_observe_all(&self, evs: &[&str]) -> Result<Vec<Observation>> {
        let all: FleetObservation = self
            .sim
            .call(&self.handles.fleet_observe_all, (evs.to_vec(),))?;
        Ok(all.split())
    }

    /// Sets each controlled vehicle's speed (m/s), starts the next lane change of each of
    /// `changes` and advances one step.
    pub fn fleet_step(
        &mut self,
        speeds: Vec<(String, f64)>,
        changes: Vec<String>,
    ) -> Result<FleetStepped> {
        self.sim.call(&self.handles.fleet_step, (speeds, changes))
    }

    /// sumo-gui only: draws each camera's coverage (`(id, x, y, range)`) as a polygon and
    /// follows the EV at `zoom` (percent).
    pub fn gui_setup(&self, cameras: &[(String, f64, f64, f64)], zoom: f64) -> Result<()> {
        let f = self.sim.handle("gui_setup")?;
        self.sim.run_handle(&f, (cameras.to_vec(), zoom))
    }

    /// sumo-gui only: colours this step's persons (`(SUMO id, rgba)`) and the EV.
    pub fn gui_paint(&self, persons: Vec<(String, [u8; 4])>, ev: [u8; 4]) -> Result<()> {
        let f = self.sim.handle("gui_paint")?;
        self.sim.run_handle(&f, (persons, ev))
    }

    /// sumo-gui only: SUMO's own screenshot of the view into `path`, at the end of the next
    /// step.
    pub fn gui_screenshot(&self, path: &str) -> Result<()> {
        let f = self.sim.handle("gui_screenshot")?;
        self.sim.run_handle(&f, (path,))
    }

    /// Closes SUMO, reporting a failure.
    pub fn close(self) -> Result<()> {
        self.sim.close()
    }
}

/// Whether a display is available for `sumo-gui` (which otherwise kills the process).
pub fn display_available() -> bool {
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|x| !x.is_empty()))
}

/// The error for `--gui` without a display.
pub fn no_display() -> Error {
    Error::input(
        "--gui",
        "no display (DISPLAY and WAYLAND_DISPLAY are unset): sumo-gui cannot start",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn route(accel: f64, decel: f64, max_speed: f64) -> Route {
        Route {
            lanes: Vec::new(),
            internal: Vec::new(),
            crossings: Vec::new(),
            changes: Vec::new(),
            lane_width: 3.2,
            vehicle_class: "passenger".into(),
            length: 4.5,
            width: 1.8,
            vtype: "t".into(),
            accel,
            decel,
            max_speed,
        }
    }

    #[test]
    fn a_vtype_that_cannot_make_table_1s_speed_changes_is_warned_about() {
        let speeds = [0.0, 1.0, 5.0];
        assert_eq!(route(5.0, 9.0, 5.0).vtype_warning("ev", &speeds, 1.0), None);
        // SUMO's default passenger vType.
        let w = route(2.6, 4.5, 55.56)
            .vtype_warning("ev", &speeds, 1.0)
            .unwrap();
        assert!(
            w.contains("--ev ev") && w.contains("accel 2.6 and decel 4.5"),
            "{w}"
        );
        assert!(!w.contains("  "), "{w}");
        let w = route(5.0, 9.0, 3.0)
            .vtype_warning("ev", &speeds, 1.0)
            .unwrap();
        assert!(w.contains("max speed 3 m/s"), "{w}");
    }
}
