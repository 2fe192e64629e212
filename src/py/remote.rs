//! Agents played from Python: a [`RemoteVehicle`] and a [`RemoteCity`] stand in the core's
//! own loop (`pipeline::run_episode` on the grid, `sumo::fleet`'s driver in SUMO) where a
//! table would, and each decision is asked of Python over a [`Link`] while the loop's thread
//! waits. The loop is the CLI's, unchanged: only who picks the action differs.
//!
//! Rewards reach Python the way the core's learners get them: through `learn`, the step's
//! reward of the agent's previous transition (the vehicle's every step; the city's for the
//! steps it acted in, as its tabular learner sees them). A run that ends without arrival
//! learns nothing of its last step; [`Outcome::last`] gives that reward.

use crate::agent::learning::Policy;
use crate::domain::{CityAction, VehicleAction};
use crate::error::{Error, Result};
use crate::frame::{Detection, VehicleView};
use crate::pipeline::{CityChoice, CityInput, CityPolicy, StepRecord};
use crate::record::ObjectRow;
use crate::rich;
use std::sync::mpsc::{Receiver, Sender};
use std::sync::{Arc, Mutex};

/// The city agent's name.
pub const CITY: &str = "city";

/// What the loop's thread tells Python.
#[derive(Debug)]
pub enum Event {
    /// `agent` decides in `state` (its Table 1 or city state index); `reward` is what it
    /// earned since it last decided.
    Ask {
        agent: String,
        state: usize,
        reward: f64,
        /// The rich observation (with `observation="rich"`).
        rich: Option<Vec<f32>>,
        /// The step records since it last decided, a JSON array (with a reward hook).
        steps: Option<String>,
        /// What it drew since it last decided (rendering): JSON `{"scene", "rows"}`.
        frame: Option<String>,
    },
    /// A vehicle's run ended (`terminated`: it arrived; its last reward came with it).
    End {
        agent: String,
        reward: f64,
        terminated: bool,
        /// The step records since it last decided (with a reward hook).
        steps: Option<String>,
        /// What it drew since it last decided (rendering).
        frame: Option<String>,
    },
    /// The episode is over: its outcome, or the one-line error that ended it.
    Done(std::result::Result<Outcome, String>),
}

/// What an episode gave besides its steps.
#[derive(Debug, Default)]
pub struct Outcome {
    /// Its summary row as the CLI writes it (JSON object).
    pub row: serde_json::Value,
    /// Rewards of last steps that no `learn` reported (runs that did not arrive): agent, reward.
    pub last: Vec<(String, f64)>,
}

/// What Python's agents are given besides the Table 1 state.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extras {
    /// The rich observation with this many object slots.
    pub slots: Option<usize>,
    /// The step records (for a reward hook, or rendering).
    pub records: bool,
    /// The objects log rows of each step and the scene (rendering).
    pub render: bool,
    /// Seconds per step (velocities to m/s).
    pub step_seconds: f64,
}

/// What an agent gathers between two asks: its steps (with a reward hook) and what it drew
/// (rendering).
#[derive(Debug, Default)]
struct Steps {
    steps: Vec<serde_json::Value>,
    scene: Option<String>,
    rows: Vec<ObjectRow>,
}

impl Steps {
    fn add(&mut self, extras: &Extras, r: &StepRecord) {
        if extras.records {
            self.steps.push(step_json(r));
        }
    }

    fn draw(&mut self, rows: &[ObjectRow], scene: Option<&str>) {
        if let Some(s) = scene {
            self.scene = Some(s.to_string());
        }
        self.rows.extend_from_slice(rows);
    }

    /// The steps gathered, as a JSON array (None without a reward hook), and what was drawn:
    /// `{"scene": JSON or null, "rows": the objects log's CSV}` (None without rendering).
    fn take(&mut self, extras: &Extras) -> (Option<String>, Option<String>) {
        let steps = std::mem::take(&mut self.steps);
        let steps = extras
            .records
            .then(|| serde_json::Value::Array(steps).to_string());
        let frame = extras.render.then(|| {
            let mut w = csv::Writer::from_writer(Vec::new());
            for r in self.rows.drain(..) {
                let _ = w.serialize(r);
            }
            let text = w
                .into_inner()
                .map(String::from_utf8)
                .ok()
                .and_then(|t| t.ok());
            serde_json::json!({"scene": self.scene.take(), "rows": text.unwrap_or_default()})
                .to_string()
        });
        (steps, frame)
    }
}

/// A step record as a reward hook sees it (the trace's names, docs/outputs.md).
fn step_json(r: &StepRecord) -> serde_json::Value {
    let j = &r.judgement;
    serde_json::json!({
        "step": r.step, "time": r.time, "position": r.position, "speed": r.speed,
        "state": r.state.to_string(), "action": r.action.to_string(),
        "city_state": r.city_state, "city_action": r.city_action.to_string(),
        "in_city_range": r.in_city_range, "tx_objects": r.tx_objects, "tx_bytes": r.tx_bytes,
        "full_objects": r.full_objects, "full_bytes": r.full_bytes,
        "free_space": r.free_space, "rx_objects": r.rx_objects, "lost_objects": r.lost_objects,
        "observed_violation": j.observed_violation, "true_violation": j.true_violation,
        "min_true": j.min_true, "min_ttc": j.min_ttc, "close_pass": j.close_pass,
        "conflicts": j.conflicts, "reward_vehicle": r.reward_vehicle,
        "reward_city": r.reward_city,
    })
}

/// Python's answer to an [`Event::Ask`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reply {
    /// The action index (a rich city: its send mask, bit k for slot k).
    Act(usize),
    /// End the episode now (reset or close before its end).
    Stop,
}

/// The loop's side of the conversation with Python.
#[derive(Clone)]
pub struct Link {
    events: Sender<Event>,
    replies: Arc<Mutex<Receiver<Reply>>>,
}

impl Link {
    /// A link sending on `events` and waiting on `replies`.
    pub fn new(events: Sender<Event>, replies: Receiver<Reply>) -> Link {
        Link {
            events,
            replies: Arc::new(Mutex::new(replies)),
        }
    }

    /// Tells Python `event` (a Python side that went away is a stop).
    pub fn tell(&self, event: Event) -> bool {
        self.events.send(event).is_ok()
    }

    /// Asks `agent` to decide in `state` (and `rich`), with the `reward` and `steps` since it
    /// last decided; None: Python stopped the episode.
    fn ask(
        &self,
        agent: &str,
        (state, rich): (usize, Option<Vec<f32>>),
        (reward, (steps, frame)): (f64, (Option<String>, Option<String>)),
    ) -> Option<usize> {
        let asked = self.tell(Event::Ask {
            agent: agent.to_string(),
            state,
            reward,
            rich,
            steps,
            frame,
        });
        let replies = self.replies.lock().ok()?;
        match (asked, replies.recv()) {
            (true, Ok(Reply::Act(a))) => Some(a),
            _ => None,
        }
    }
}

/// A vehicle whose actions come from Python.
pub struct RemoteVehicle {
    id: String,
    link: Link,
    reward: f64,
    arrived: bool,
    extras: Extras,
    steps: Steps,
    /// This step's rich observation (from [`Policy::see`]).
    rich: Option<Vec<f32>>,
    known: Vec<(Detection, f64)>,
}

impl RemoteVehicle {
    /// Vehicle `id` over `link`, given `extras`.
    pub fn new(id: &str, link: Link, extras: Extras) -> RemoteVehicle {
        RemoteVehicle {
            id: id.to_string(),
            link,
            reward: 0.0,
            arrived: false,
            extras,
            steps: Steps::default(),
            rich: None,
            known: Vec::new(),
        }
    }
}

impl Policy for RemoteVehicle {
    fn act(&mut self, state: usize) -> usize {
        let reward = std::mem::take(&mut self.reward);
        let steps = self.steps.take(&self.extras);
        // A stopped episode answers with no action: the pipeline ends the run with its error
        // ("chose action … not an action"), which the session knows is its own stop.
        self.link
            .ask(&self.id, (state, self.rich.take()), (reward, steps))
            .unwrap_or(VehicleAction::COUNT)
    }

    fn sees(&self) -> bool {
        self.extras.slots.is_some()
    }

    fn see(&mut self, view: &VehicleView) {
        let Some(slots) = self.extras.slots else {
            return;
        };
        rich::known(view, &mut self.known);
        let at = (slots, view.load, self.extras.step_seconds);
        self.rich = Some(rich::observe(&view.ev, &mut self.known, at).0);
    }

    fn record(&mut self, record: &StepRecord) {
        self.steps.add(&self.extras, record);
    }

    fn draws(&self) -> bool {
        self.extras.render
    }

    fn draw(&mut self, rows: &[ObjectRow], scene: Option<&str>) {
        self.steps.draw(rows, scene);
    }

    fn learn(&mut self, _state: usize, _action: usize, r: f64, next: Option<usize>) {
        self.reward += r;
        self.arrived |= next.is_none();
    }

    fn end_run(&mut self) {
        let (steps, frame) = self.steps.take(&self.extras);
        self.link.tell(Event::End {
            agent: self.id.clone(),
            reward: std::mem::take(&mut self.reward),
            terminated: self.arrived,
            steps,
            frame,
        });
    }
}

/// The city, played from Python: asked only in the steps where a table city decides
/// ([`crate::pipeline::Rules::city_acts`]); silent otherwise, as every table city is.
pub struct RemoteCity {
    link: Link,
    reward: f64,
    extras: Extras,
    steps: Steps,
    /// A rich city's slots and what it sent.
    slots: rich::CitySlots,
}

impl RemoteCity {
    /// The city over `link`, given `extras`.
    pub fn new(link: Link, extras: Extras) -> RemoteCity {
        RemoteCity {
            link,
            reward: 0.0,
            extras,
            steps: Steps::default(),
            slots: rich::CitySlots::default(),
        }
    }

    /// A rich city's decision: its slots ([`rich::CitySlots`]), and the objects of the mask
    /// Python answers.
    fn decide_rich(&mut self, input: &CityInput, slots: usize) -> Result<CityChoice> {
        let obs = self.slots.observe(input, slots, self.extras.step_seconds);
        let reward = std::mem::take(&mut self.reward);
        let steps = self.steps.take(&self.extras);
        let Some(mask) = self
            .link
            .ask(CITY, (input.state, Some(obs)), (reward, steps))
        else {
            return Err(Error::input("python", STOPPED));
        };
        self.slots.send(mask as u64, slots, input.now)
    }
}

/// The error of an episode Python stopped (never shown to a user: the session expects it).
pub const STOPPED: &str = "stopped from Python";

impl CityPolicy for RemoteCity {
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        if !input.acts {
            return Ok(CityChoice::Table(CityAction::None));
        }
        if let Some(slots) = self.extras.slots {
            return self.decide_rich(input, slots);
        }
        let reward = std::mem::take(&mut self.reward);
        let steps = self.steps.take(&self.extras);
        let Some(a) = self.link.ask(CITY, (input.state, None), (reward, steps)) else {
            return Err(Error::input("python", STOPPED));
        };
        CityAction::from_index(a)
            .map(CityChoice::Table)
            .ok_or_else(|| {
                Error::input(
                    "city action",
                    format!("{a}: not an action ({})", CityAction::names().join(", ")),
                )
            })
    }

    fn learn(&mut self, _state: usize, _action: CityAction, r: f64, _next: Option<usize>) {
        self.reward += r;
    }

    fn record(&mut self, record: &StepRecord) {
        self.steps.add(&self.extras, record);
    }

    fn draws(&self) -> bool {
        self.extras.render
    }

    fn draw(&mut self, rows: &[ObjectRow], scene: Option<&str>) {
        self.steps.draw(rows, scene);
    }

    /// The city's last rewards; whether its episode terminated is the run's (the session
    /// decides it from the outcome).
    fn end_run(&mut self) {
        self.slots.clear();
        let (steps, frame) = self.steps.take(&self.extras);
        self.link.tell(Event::End {
            agent: CITY.to_string(),
            reward: std::mem::take(&mut self.reward),
            terminated: false,
            steps,
            frame,
        });
    }
}
