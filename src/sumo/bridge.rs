//! The per-step SUMO calls of the co-simulation, through `bridge.py` (one Rust → Python crossing
//! per call, results converted to Rust types here). Works with libsumo in this process or with
//! traci driving a `sumo`/`sumo-gui` process on a free loopback port.

use super::conv;
use super::runtime::{Runtime, Simulation};
use crate::error::{Error, Result};
use pyo3::prelude::*;
use pyo3::types::PyModule;
use std::ffi::CString;

const SUMO: &str = "sumo";
const CODE: &str = include_str!("bridge.py");

/// How SUMO is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// libsumo, in this process (fastest; one simulation per process).
    Libsumo,
    /// traci, driving a separate `sumo` (or `sumo-gui`) process over a loopback socket.
    Traci {
        /// Use `sumo-gui`.
        gui: bool,
    },
}

/// A person as SUMO reports it: id, world position and velocity (m, m/s), and its road id.
#[derive(Clone, Debug, PartialEq)]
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
    /// Edge id (`:<node>_c<k>` on a crossing, `:<node>_w<k>` on a walking area).
    pub road: String,
}

type PersonTuple = (String, f64, f64, f64, f64, String);

fn person(t: PersonTuple) -> Person {
    Person {
        id: t.0,
        x: t.1,
        y: t.2,
        vx: t.3,
        vy: t.4,
        road: t.5,
    }
}

/// A collision of the EV: (collider, victim, the other party is a person).
pub type Hit = (String, String, bool);

/// What SUMO shows the controller before a decision.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation {
    /// Simulation time (s).
    pub time: f64,
    /// The EV's front position (x, y), speed (m/s) and angle (degrees), if it is driving.
    pub ev: Option<(f64, f64, f64, f64)>,
    /// Persons within range of each camera, in camera order.
    pub cameras: Vec<Vec<Person>>,
    /// Persons within the EV's sensing radius.
    pub near_ev: Vec<Person>,
}

/// The EV's path as the bridge reports it.
pub struct Route {
    /// Lane-shape points along the route.
    pub points: Vec<(f64, f64)>,
    /// Width of the EV's first lane (m).
    pub lane_width: f64,
}

/// A running co-simulation: the bridge module and the handle that closes SUMO.
pub struct Bridge {
    module: Py<PyModule>,
    libsumo: Option<Simulation>,
    traci: bool,
}

fn load(backend: &str) -> Result<Py<PyModule>> {
    conv::attach(SUMO, |py| {
        let code = CString::new(CODE).expect("bridge.py has no NUL");
        let m = PyModule::from_code(py, &code, c"goalcom_bridge.py", c"goalcom_bridge")?;
        m.getattr("setup")?.call1((backend,))?;
        Ok(m.unbind())
    })
}

impl Bridge {
    /// Starts SUMO with `args` (SUMO options, no program name) on `backend`. A failed start
    /// is always followed by closing SUMO.
    pub fn start(runtime: &Runtime, backend: Backend, args: &[String]) -> Result<Bridge> {
        match backend {
            Backend::Libsumo => {
                let sim = runtime.start(args)?;
                let module = load("libsumo")?;
                Ok(Bridge {
                    module,
                    libsumo: Some(sim),
                    traci: false,
                })
            }
            Backend::Traci { gui } => {
                let module = load("traci")?;
                let mut binary = runtime.sumo_binary();
                if gui {
                    binary.set_file_name("sumo-gui");
                }
                let mut argv = vec![binary.to_string_lossy().into_owned()];
                argv.extend(args.iter().cloned());
                let bridge = Bridge {
                    module,
                    libsumo: None,
                    traci: true,
                };
                bridge.run1("start_traci", (argv,))?;
                Ok(bridge)
            }
        }
    }

    fn call1<A, T>(&self, name: &str, args: A) -> Result<T>
    where
        A: for<'py> pyo3::call::PyCallArgs<'py>,
        T: for<'a, 'py> FromPyObject<'a, 'py>,
    {
        conv::attach(SUMO, |py| {
            let r = self.module.bind(py).getattr(name)?.call1(args)?;
            r.extract().map_err(Into::into)
        })
    }

    /// Calls a bridge function for its effect only.
    fn run1<A>(&self, name: &str, args: A) -> Result<()>
    where
        A: for<'py> pyo3::call::PyCallArgs<'py>,
    {
        conv::attach(SUMO, |py| {
            self.module.bind(py).getattr(name)?.call1(args)?;
            Ok(())
        })
    }

    fn call0<T>(&self, name: &str) -> Result<T>
    where
        T: for<'a, 'py> FromPyObject<'a, 'py>,
    {
        self.call1(name, ())
    }

    /// SUMO's version string, e.g. `SUMO 1.28.0`.
    pub fn version(&self) -> Result<String> {
        self.call0("version")
    }

    /// Every POI of type "camera": id, position and its raw `range` parameter.
    pub fn cameras(&self) -> Result<Vec<(String, f64, f64, String)>> {
        self.call0("cameras")
    }

    /// Subscribes to the persons within each camera's range.
    pub fn subscribe_cameras(&self, cams: &[(String, f64)]) -> Result<()> {
        self.run1("subscribe_cameras", (cams.to_vec(),))
    }

    /// The configured end time (s; negative when none is set).
    pub fn end_time(&self) -> Result<f64> {
        self.call0("end_time")
    }

    /// The step length (s).
    pub fn delta_t(&self) -> Result<f64> {
        self.call0("delta_t")
    }

    /// Names the EV.
    pub fn set_ev(&self, ev: &str) -> Result<()> {
        self.run1("set_ev", (ev,))
    }

    /// One step before the EV drives: (time, EV loaded, EV departed, vehicles still expected).
    pub fn idle_step(&self) -> Result<(f64, bool, bool, i64)> {
        self.call0("idle_step")
    }

    /// Takes control of the EV (speed mode 32, no lane changes), subscribes to the persons
    /// within `radius` of it and returns its path.
    pub fn take_ev(&self, radius: f64) -> Result<Route> {
        let (points, lane_width, _class): (Vec<(f64, f64)>, f64, String) =
            self.call1("ev_route", (radius,))?;
        Ok(Route { points, lane_width })
    }

    /// What the controller sees now.
    pub fn observe(&self) -> Result<Observation> {
        type Raw = (
            f64,
            Option<(f64, f64, f64, f64)>,
            Vec<Vec<PersonTuple>>,
            Vec<PersonTuple>,
        );
        let (time, ev, cams, near): Raw = self.call0("observe")?;
        Ok(Observation {
            time,
            ev,
            cameras: cams
                .into_iter()
                .map(|c| c.into_iter().map(person).collect())
                .collect(),
            near_ev: near.into_iter().map(person).collect(),
        })
    }

    /// Sets the EV's speed (m/s) and advances one step: (EV arrived, the EV's collisions as
    /// (collider, victim, the other party is a person)).
    pub fn act(&self, speed: f64) -> Result<(bool, Vec<Hit>)> {
        self.call1("act", (speed,))
    }

    /// Closes SUMO, reporting a failure.
    pub fn close(mut self) -> Result<()> {
        self.shutdown()
    }

    fn shutdown(&mut self) -> Result<()> {
        if let Some(sim) = self.libsumo.take() {
            return sim.close();
        }
        if self.traci {
            self.traci = false;
            return self.run1("close", ());
        }
        Ok(())
    }
}

impl Drop for Bridge {
    fn drop(&mut self) {
        let _ = self.shutdown();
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
