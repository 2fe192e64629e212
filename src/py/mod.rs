//! The Python face: the extension module `goalcom._core` (built by maturin from this crate with
//! the `python` feature; `pyproject.toml`), under the Python package `python/goalcom/`, whose
//! Gymnasium and PettingZoo environments step the core through it. Like `src/main.rs` it is a
//! face on top of the commands: it runs `goalcom sumo`'s own code (`cmd::sumo`), and the grid's
//! `pipeline::run_episode`, with the agents Python plays in place of the tables.
//!
//! - `remote`: the agents Python plays, and the events between the core's thread and Python;
//! - `session`: `Session`, an environment's episodes, one core thread each;
//! - `grid`, `sumo`: what one episode runs in each world.

mod grid;
pub(crate) mod remote;
mod session;
mod sumo;

use crate::domain::{CityAction, VehicleAction, VehicleState};
use crate::pipeline::Rules;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use session::{Session, Spec};
use std::path::PathBuf;
use std::sync::Arc;

/// Which agents Python plays (the others are the core's tables), and what they are given.
#[derive(Clone, Copy, Debug, Default)]
pub struct Agents {
    /// The city.
    pub city: bool,
    /// The vehicle.
    pub vehicle: bool,
    /// The rich observation, the step records (its `step_seconds` is set by the spec).
    pub extras: remote::Extras,
}

impl Agents {
    /// From the names `"city"` and `"vehicle"`, `slots` of a rich observation (None: Table 1
    /// only) and whether the step records go to Python (a reward hook).
    fn of(
        names: &[String],
        slots: Option<usize>,
        (records, render): (bool, bool),
    ) -> PyResult<Agents> {
        if let Some(k) = slots.filter(|k| !(1..=crate::rich::MAX_SLOTS).contains(k)) {
            return Err(PyValueError::new_err(format!(
                "slots={k}: give 1 to {} object slots",
                crate::rich::MAX_SLOTS
            )));
        }
        let mut agents = Agents {
            extras: remote::Extras {
                slots,
                records: records || render,
                render,
                step_seconds: 1.0,
            },
            ..Agents::default()
        };
        for n in names {
            match n.as_str() {
                "city" => agents.city = true,
                "vehicle" => agents.vehicle = true,
                other => {
                    return Err(PyValueError::new_err(format!(
                        "agent {other:?}: not an agent (city, vehicle)"
                    )))
                }
            }
        }
        Ok(agents)
    }
}

fn value_error(e: crate::error::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A grid session: `policy` as `goalcom eval grid --policy` takes it, `vehicle` a policy file
/// beside a standard city, `config` a grid config TOML; `agents` the ones Python plays.
/// `slots`: the rich observation's object slots (None: Table 1 only); `records`: the step
/// records go to Python with each decision (a reward hook); `render`: so do the objects log's
/// rows and scene (`render_mode="rgb_array"`).
#[pyfunction(name = "grid")]
#[pyo3(signature = (policy, agents, vehicle=None, config=None, slots=None, records=false, render=false))]
fn grid_session(
    policy: &str,
    agents: Vec<String>,
    vehicle: Option<PathBuf>,
    config: Option<PathBuf>,
    slots: Option<usize>,
    records: bool,
    render: bool,
) -> PyResult<Session> {
    let agents = Agents::of(&agents, slots, (records, render))?;
    let spec = grid::GridSpec::new(policy, vehicle.as_deref(), config.as_deref(), agents)
        .map_err(value_error)?;
    Ok(Session::new(Spec::Grid(Arc::new(spec))))
}

/// A SUMO session: `request` the run request's fields as a JSON object (`goalcom sumo`'s flags
/// by their field names), `agents` the ones Python plays, `site` the site-packages holding
/// the host's libsumo; `slots`, `records`, `render` as for the grid.
#[pyfunction(name = "sumo")]
#[pyo3(signature = (request, agents, site, slots=None, records=false, render=false))]
fn sumo_session(
    request: &str,
    agents: Vec<String>,
    site: PathBuf,
    slots: Option<usize>,
    records: bool,
    render: bool,
) -> PyResult<Session> {
    let agents = Agents::of(&agents, slots, (records, render))?;
    let (request, write) = sumo::request_of(request).map_err(value_error)?;
    let spec = sumo::SumoSpec::new(request, write, agents, &site).map_err(value_error)?;
    Ok(Session::new(Spec::Sumo(Arc::new(spec))))
}

/// The names of the spaces, in index order: `vehicle_states`, `vehicle_actions` (a policy
/// file's `vehicle.states` and `.actions`), `city_states`, `city_actions`; `vehicle` the
/// vehicle agent's name, `vehicles` every vehicle agent's (a fleet's ids); `step_seconds`.
pub(crate) fn names<'py>(spec: &Spec, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let (rules, vehicle): (&Rules, String) = match spec {
        Spec::Grid(g) => (&g.rules, grid::VEHICLE.to_string()),
        Spec::Sumo(s) => (&s.rules, s.vehicle()),
    };
    let d = PyDict::new(py);
    d.set_item("vehicle_states", VehicleState::names())?;
    d.set_item("vehicle_actions", VehicleAction::names())?;
    d.set_item("city_states", rules.city_states.names())?;
    d.set_item("city_actions", CityAction::names())?;
    d.set_item("vehicle", vehicle)?;
    d.set_item("step_seconds", rules.step_seconds)?;
    d.set_item("rich_head", crate::rich::HEAD)?;
    d.set_item("rich_per_slot", crate::rich::PER_SLOT)?;
    d.set_item("rich_age_cap", crate::rich::AGE_CAP)?;
    match spec {
        Spec::Grid(g) => {
            d.set_item("p_enter_range", g.cfg.training.p_enter.to_vec())?;
            d.set_item("vehicles", vec![grid::VEHICLE])?;
        }
        Spec::Sumo(s) => d.set_item("vehicles", s.vehicles())?,
    }
    Ok(d)
}

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Session>()?;
    m.add_function(wrap_pyfunction!(grid_session, m)?)?;
    m.add_function(wrap_pyfunction!(sumo_session, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
