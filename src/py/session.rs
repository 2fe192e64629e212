//! [`Session`]: an environment's episodes, each run by the core's own loop on a thread of its
//! own while Python plays its agents ([`super::remote`]). Python steps it with
//! [`Session::start`] and [`Session::act`]; each returns the next event as a tuple:
//! `("ask", agent, state, reward, rich, (steps, frame))`, `("end", agent, reward, arrived,
//! (steps, frame))` or
//! `("done", summary_json, [(agent, last_reward), ...])`. A failed episode raises
//! `ValueError` with the core's one-line message.

use super::grid::GridSpec;
use super::remote::{Event, Link, Reply};
use super::sumo::SumoSpec;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// The world of a session.
#[derive(Clone)]
pub enum Spec {
    /// The semantic grid.
    Grid(Arc<GridSpec>),
    /// SUMO.
    Sumo(Arc<SumoSpec>),
}

/// An episode being played.
struct Running {
    events: Mutex<Receiver<Event>>,
    replies: Sender<Reply>,
    thread: Option<JoinHandle<()>>,
    /// The last event was an ask still unanswered.
    asked: bool,
}

/// An environment's episodes (one at a time).
#[pyclass(unsendable, weakref, module = "goalcom._core")]
pub struct Session {
    pub(crate) spec: Spec,
    running: Option<Running>,
}

impl Session {
    pub(crate) fn new(spec: Spec) -> Session {
        Session {
            spec,
            running: None,
        }
    }

    /// The next event, waited for without the GIL (the loop's thread may need it: libsumo).
    fn next(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let Some(run) = self.running.as_mut() else {
            return Err(PyRuntimeError::new_err("no episode: call start first"));
        };
        let event = py.detach(|| recv(&run.events));
        let event = event.unwrap_or(Event::Done(Err("the episode's thread ended".into())));
        run.asked = matches!(event, Event::Ask { .. });
        match event {
            Event::Ask {
                agent,
                state,
                reward,
                rich,
                steps,
                frame,
            } => Ok(("ask", agent, state, reward, rich, (steps, frame))
                .into_pyobject(py)?
                .into_any()
                .unbind()),
            Event::End {
                agent,
                reward,
                terminated,
                steps,
                frame,
            } => Ok(("end", agent, reward, terminated, (steps, frame))
                .into_pyobject(py)?
                .into_any()
                .unbind()),
            Event::Done(result) => {
                self.join(py);
                let outcome = result.map_err(PyValueError::new_err)?;
                let row = outcome.row.to_string();
                Ok(("done", row, outcome.last)
                    .into_pyobject(py)?
                    .into_any()
                    .unbind())
            }
        }
    }

    /// Waits for the episode's thread (without the GIL).
    fn join(&mut self, py: Python<'_>) {
        if let Some(mut run) = self.running.take() {
            if let Some(t) = run.thread.take() {
                py.detach(|| drop(t.join()));
            }
        }
    }
}

#[pymethods]
impl Session {
    /// Starts an episode at `seed` (the grid also takes `p_enter`), ending one still running;
    /// returns its first event.
    #[pyo3(signature = (seed, p_enter=None))]
    fn start(&mut self, py: Python<'_>, seed: u64, p_enter: Option<f64>) -> PyResult<Py<PyAny>> {
        self.stop(py);
        let (event_tx, events) = channel();
        let (replies, reply_rx) = channel();
        let link = Link::new(event_tx, reply_rx);
        let spec = self.spec.clone();
        let p_enter = p_enter.unwrap_or(0.0);
        let thread = std::thread::Builder::new()
            .name("goalcom-episode".into())
            .spawn(move || {
                let result = match &spec {
                    Spec::Grid(g) => g.episode(seed, p_enter, &link),
                    Spec::Sumo(s) => s.episode(seed, &link),
                };
                link.tell(Event::Done(result.map_err(|e| e.to_string())));
            })
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        self.running = Some(Running {
            events: Mutex::new(events),
            replies,
            thread: Some(thread),
            asked: false,
        });
        self.next(py)
    }

    /// Answers the last ask with `action`; returns the next event.
    fn act(&mut self, py: Python<'_>, action: usize) -> PyResult<Py<PyAny>> {
        let Some(run) = self.running.as_mut().filter(|r| r.asked) else {
            return Err(PyRuntimeError::new_err(
                "no decision is pending: call start",
            ));
        };
        run.asked = false;
        if run.replies.send(Reply::Act(action)).is_err() {
            return Err(PyRuntimeError::new_err("the episode's thread ended"));
        }
        self.next(py)
    }

    /// The next event where none is asked for (after an `end`).
    fn next_event(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        if self.running.as_ref().is_some_and(|r| r.asked) {
            return Err(PyRuntimeError::new_err("a decision is pending: call act"));
        }
        self.next(py)
    }

    /// Ends the episode running, if any (its run stops at its next decision).
    fn stop(&mut self, py: Python<'_>) {
        let Some(run) = self.running.as_mut() else {
            return;
        };
        let _ = run.replies.send(Reply::Stop);
        loop {
            let event = py.detach(|| recv(&run.events));
            match event {
                Ok(Event::Ask { .. }) => {
                    let _ = run.replies.send(Reply::Stop);
                }
                Ok(Event::End { .. }) => {}
                Ok(Event::Done(_)) | Err(_) => break,
            }
        }
        self.join(py);
    }

    /// The names of the spaces, in index order: `vehicle_states`, `vehicle_actions` (a policy
    /// file's `vehicle.states` and `.actions`), `city_states`, `city_actions`; `vehicle` the
    /// vehicle agent's name; `step_seconds`.
    fn names<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        super::names(&self.spec, py)
    }

    /// Whether an episode is running.
    #[getter]
    fn running(&self) -> bool {
        self.running.is_some()
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        // Tell the episode to stop and wait for its thread without the GIL (its SUMO closes
        // under the GIL), so that the next session's SUMO never meets this one's (libsumo
        // runs one simulation per process).
        if let Some(mut run) = self.running.take() {
            let _ = run.replies.send(Reply::Stop);
            drop(run.replies);
            if let Some(t) = run.thread.take() {
                Python::attach(|py| py.detach(|| drop(t.join())));
            }
        }
    }
}

/// The next event (a poisoned lock: the thread is gone).
fn recv(events: &Mutex<Receiver<Event>>) -> Result<Event, std::sync::mpsc::RecvError> {
    match events.lock() {
        Ok(rx) => rx.recv(),
        Err(_) => Err(std::sync::mpsc::RecvError),
    }
}
