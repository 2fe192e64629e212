//! A Python callable as the city or the vehicle: `goalcom sumo --policy python:MODULE:FUNCTION`
//! and `--vehicle python:MODULE:FUNCTION`. The callable gets, each time its agent decides, the
//! observation the Python environments give (docs/python.md) and returns its action as they
//! take it. With the Table 1 observation: the Table 1 state index for the vehicle, the city
//! state index for the city, and the action index (`vehicle.actions`, `city.actions` of a
//! policy file). With the rich one ([`Observation`], `--python-observation rich`): a numpy
//! `float32` array of [`crate::rich`]'s slots; the vehicle returns its action index, the city
//! a send mask over its slots (a sequence of one 0/1 per slot, the environments'
//! `MultiBinary`). Like the table cities, the city is asked only where a table city decides.
//! `MODULE` is imported from the current folder first, then the venv.

use super::conv;
use crate::agent::learning::Policy;
use crate::domain::{CityAction, VehicleAction};
use crate::error::{Error, Result};
use crate::frame::{Detection, VehicleView};
use crate::pipeline::{CityChoice, CityInput, CityPolicy};
use crate::rich;
use pyo3::prelude::*;
use std::sync::{Arc, Mutex};

/// A callable's rich observation (`--python-observation rich`); without one it observes its
/// agent's state index.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// The rich observation's object slots K.
    pub slots: usize,
    /// Seconds per step (velocities to m/s).
    pub step_seconds: f64,
}

/// The prefix of a Python callable where a policy is given.
pub const PREFIX: &str = "python:";

/// Is `text` a Python callable (`python:MODULE:FUNCTION`)?
pub fn is_callable(text: &str) -> bool {
    text.starts_with(PREFIX)
}

/// A loaded `python:MODULE:FUNCTION`, with the flag that named it (for its errors).
pub struct Callable {
    f: Py<PyAny>,
    what: String,
    /// numpy's `asarray` and `float32` (a rich observation is a numpy array).
    numpy: Option<(Py<PyAny>, Py<PyAny>)>,
}

impl Callable {
    /// Imports MODULE (the current folder first on `sys.path`) and takes its FUNCTION (and,
    /// for a `rich` observation, numpy). The interpreter must be the runtime's (call after
    /// `Runtime` is open).
    pub fn load(flag: &str, spec: &str, rich: bool) -> Result<Callable> {
        let what = format!("{flag} {spec}");
        let parts: Vec<&str> = spec
            .strip_prefix(PREFIX)
            .unwrap_or(spec)
            .split(':')
            .collect();
        let [module, function] = parts[..] else {
            return Err(Error::input(what, "give python:MODULE:FUNCTION"));
        };
        if module.is_empty() || function.is_empty() {
            return Err(Error::input(what, "give python:MODULE:FUNCTION"));
        }
        let f = conv::attach(&what, |py| {
            let sys = py.import("sys")?;
            // The runtime keeps numpy out of a lean start; a policy may need it.
            let modules = sys.getattr("modules")?;
            if modules.get_item("numpy").is_ok_and(|m| m.is_none()) {
                modules.del_item("numpy")?;
            }
            let cwd = py.import("os")?.call_method0("getcwd")?;
            let path = sys.getattr("path")?;
            if !path.contains(&cwd)? {
                path.call_method1("insert", (0, cwd))?;
            }
            let f = py.import(module)?.getattr(function)?;
            if !f.is_callable() {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "{module}.{function} is not callable"
                )));
            }
            let numpy = match rich {
                true => {
                    let np = py.import("numpy")?;
                    Some((
                        np.getattr("asarray")?.unbind(),
                        np.getattr("float32")?.unbind(),
                    ))
                }
                false => None,
            };
            Ok((f.unbind(), numpy))
        })?;
        let (f, numpy) = f;
        Ok(Callable { f, what, numpy })
    }

    /// The callable's answer to `obs`: the state index, or a rich observation (as a numpy
    /// `float32` array), then `extract` of what it returned (an error names the callable).
    fn answer<T>(
        &self,
        (state, obs): (usize, Option<&[f32]>),
        extract: impl FnOnce(&Bound<'_, PyAny>) -> PyResult<T>,
    ) -> Result<T> {
        conv::attach(&self.what, |py| {
            let f = self.f.bind(py);
            let out = match (obs, &self.numpy) {
                (Some(obs), Some((asarray, float32))) => {
                    let array = asarray.bind(py).call1((obs.to_vec(), float32.bind(py)))?;
                    f.call1((array,))?
                }
                _ => f.call1((state,))?,
            };
            extract(&out)
        })
    }

    /// The action for `state` (or the rich observation `obs`), one of `count`.
    fn call(&self, (state, obs): (usize, Option<&[f32]>), count: usize) -> Result<usize> {
        let a: usize = self.answer((state, obs), |out| out.extract())?;
        if a >= count {
            let at = match obs {
                Some(_) => "for its rich observation".to_string(),
                None => format!("in state {state}"),
            };
            return Err(Error::input(
                &self.what,
                format!("returned {a} {at}: not an action index (0..{count})"),
            ));
        }
        Ok(a)
    }

    /// A rich city's send mask for `obs` (bit k: slot k): the callable returns one value per
    /// slot, as the environments' `MultiBinary(slots)` action (nonzero: send).
    fn mask(&self, obs: &[f32], slots: usize) -> Result<u64> {
        let bits: Vec<i64> = self.answer((0, Some(obs)), |out| {
            let py = out.py();
            let np = py.import("numpy")?;
            let flat = np
                .call_method1("asarray", (out,))?
                .call_method1("astype", ("int64",))?;
            flat.call_method0("ravel")?
                .call_method0("tolist")?
                .extract()
        })?;
        if bits.len() != slots {
            return Err(Error::input(
                &self.what,
                format!(
                    "returned a send mask of {} values: give {slots}, one per slot",
                    bits.len()
                ),
            ));
        }
        Ok((bits.iter().enumerate())
            .filter(|(_, b)| **b != 0)
            .fold(0, |mask, (k, _)| mask | 1 << k))
    }
}

/// The vehicle played by a callable. `Policy::act` cannot fail: a failing call ends the run
/// with no action, and [`PyVehicle::failure`] keeps the callable's own error for the report.
pub struct PyVehicle {
    callable: Callable,
    failure: Arc<Mutex<Option<Error>>>,
    /// The rich observation, if it observes that, and this step's (from [`Policy::see`]).
    rich: Option<(Observation, Vec<f32>)>,
    known: Vec<(Detection, f64)>,
}

impl PyVehicle {
    /// The vehicle of `callable` observing `rich` (None: its Table 1 state), and where its
    /// failure will be.
    pub fn new(
        callable: Callable,
        rich: Option<Observation>,
    ) -> (PyVehicle, Arc<Mutex<Option<Error>>>) {
        let failure = Arc::new(Mutex::new(None));
        let v = PyVehicle {
            callable,
            failure: failure.clone(),
            rich: rich.map(|o| (o, Vec::new())),
            known: Vec::new(),
        };
        (v, failure)
    }
}

impl Policy for PyVehicle {
    fn sees(&self) -> bool {
        self.rich.is_some()
    }

    fn see(&mut self, view: &VehicleView) {
        let Some((o, obs)) = self.rich.as_mut() else {
            return;
        };
        rich::known(view, &mut self.known);
        let at = (o.slots, view.load, o.step_seconds);
        *obs = rich::observe(&view.ev, &mut self.known, at).0;
    }

    fn act(&mut self, state: usize) -> usize {
        let obs = self.rich.as_ref().map(|(_, obs)| obs.as_slice());
        match self.callable.call((state, obs), VehicleAction::COUNT) {
            Ok(a) => a,
            Err(e) => {
                if let Ok(mut slot) = self.failure.lock() {
                    slot.get_or_insert(e);
                }
                VehicleAction::COUNT // no action: the pipeline ends the run
            }
        }
    }
}

/// The city played by a callable, observing its state index or, with `rich`, its slots.
pub struct PyCity {
    callable: Callable,
    rich: Option<(Observation, rich::CitySlots)>,
}

impl PyCity {
    /// The city of `callable` observing `rich` (None: its city state).
    pub fn new(callable: Callable, rich: Option<Observation>) -> PyCity {
        PyCity {
            callable,
            rich: rich.map(|o| (o, rich::CitySlots::default())),
        }
    }
}

impl CityPolicy for PyCity {
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        if !input.acts {
            return Ok(CityChoice::Table(CityAction::None));
        }
        if let Some((o, slots)) = self.rich.as_mut() {
            let obs = slots.observe(input, o.slots, o.step_seconds);
            let mask = self.callable.mask(&obs, o.slots)?;
            return slots.send(mask, o.slots, input.now);
        }
        let a = self.callable.call((input.state, None), CityAction::COUNT)?;
        Ok(CityChoice::Table(
            CityAction::from_index(a).unwrap_or(CityAction::None),
        ))
    }

    fn end_run(&mut self) {
        if let Some((_, slots)) = self.rich.as_mut() {
            slots.clear();
        }
    }
}
