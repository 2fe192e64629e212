//! `policy.json`: both learned Q-tables with their state and action names, the config and the
//! seed they were trained with, and each agent's greedy map.

use crate::agent::learning::{argmax, QLearner, TablePolicy};
use crate::domain::{CityAction, VehicleAction, VehicleState};
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::protocol::{Learnable, Trained};
use crate::road::config::LineConfig;
use crate::world::WorldKind;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::path::Path;

/// The `format` field of every policy file.
pub const FORMAT: &str = "goalcom-policy";
/// The vehicle's state names, as the file stores them.
fn vehicle_state_names() -> Vec<String> {
    VehicleState::names()
        .into_iter()
        .map(String::from)
        .collect()
}

/// The current `version` of the policy file format.
pub const VERSION: u32 = 1;

/// One agent's learned table.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AgentTable {
    /// State names, by index.
    pub states: Vec<String>,
    /// Action names, by index.
    pub actions: Vec<String>,
    /// Q-values, one row per state.
    pub q: Vec<Vec<f64>>,
    /// Times each action was taken in each state during training.
    pub visits: Vec<Vec<u64>>,
    /// State name → greedy action name.
    pub greedy: Map<String, Value>,
}

impl AgentTable {
    /// The table of a trained learner.
    pub fn from_learner(l: &QLearner, states: &[String], actions: &[&str]) -> Self {
        let n = actions.len();
        let q: Vec<Vec<f64>> = l.q.chunks(n).map(|r| r.to_vec()).collect();
        let visits = l.visits.chunks(n).map(|r| r.to_vec()).collect();
        let greedy = states
            .iter()
            .zip(&q)
            .map(|(s, row)| (s.clone(), Value::String(actions[argmax(row)].to_string())))
            .collect();
        AgentTable {
            states: states.to_vec(),
            actions: actions.iter().map(|a| a.to_string()).collect(),
            q,
            visits,
            greedy,
        }
    }

    /// `state→action` for every state of the greedy map, in order.
    pub fn greedy_pairs(&self) -> Vec<String> {
        self.greedy
            .iter()
            .map(|(s, a)| format!("{s}→{}", a.as_str().unwrap_or("?")))
            .collect()
    }

    /// Checks the table against the names the environment expects and returns its greedy
    /// policy. `who` is "vehicle" or "city".
    fn greedy_policy(
        &self,
        who: &str,
        states: &[String],
        actions: &[&str],
        path: &Path,
    ) -> Result<TablePolicy> {
        let bad = |problem: String| {
            Error::input(
                format!("policy file {}", path.display()),
                format!("{who}: {problem}"),
            )
        };
        if self.states != states {
            return Err(bad(format!(
                "states {:?} differ from this config's {:?}",
                self.states, states
            )));
        }
        if self
            .actions
            .iter()
            .map(String::as_str)
            .ne(actions.iter().copied())
        {
            return Err(bad(format!(
                "actions {:?} differ from {:?}",
                self.actions, actions
            )));
        }
        if self.q.len() != states.len() || self.q.iter().any(|r| r.len() != actions.len()) {
            return Err(bad(format!(
                "q-table is not {} × {}",
                states.len(),
                actions.len()
            )));
        }
        if self.q.iter().flatten().any(|x| !x.is_finite()) {
            return Err(bad(
                "q-table holds a value that is not a finite number".into()
            ));
        }
        let mut table = Vec::with_capacity(states.len());
        for (s, row) in states.iter().zip(&self.q) {
            let a = argmax(row);
            match self.greedy.get(s).and_then(Value::as_str) {
                Some(name) if name == actions[a] => table.push(a),
                other => {
                    return Err(bad(format!(
                        "greedy action of {s} is {other:?} but its q-row picks {:?}",
                        actions[a]
                    )))
                }
            }
        }
        Ok(TablePolicy(table))
    }
}

/// A whole policy file.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PolicyFile {
    /// Always "goalcom-policy".
    pub format: String,
    /// Format version (1).
    pub version: u32,
    /// The environment it was trained in: "line" or "grid".
    pub env: String,
    /// Training seed.
    pub seed: u64,
    /// Training runs.
    pub runs: u32,
    /// goalcom version that wrote it.
    pub goalcom_version: String,
    /// The full config it was trained with.
    pub config: Value,
    /// The vehicle's table.
    pub vehicle: AgentTable,
    /// The city's table.
    pub city: AgentTable,
    /// Where it was trained when not in `env` itself: `sumo <the .sumocfg>` for `goalcom train
    /// sumo` (absent otherwise; the tables are the grid's, so `env` is "grid").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trained_in: Option<String>,
}

impl PolicyFile {
    /// Reads and parses a policy file; checks the format and the world.
    pub fn load(path: &Path, world: WorldKind) -> Result<PolicyFile> {
        let text = crate::io::read_text(path)?;
        let what = || format!("policy file {}", path.display());
        let p: PolicyFile = serde_json::from_str(&text)
            .map_err(|e| Error::input(what(), format!("not a goalcom policy file ({e})")))?;
        if p.format != FORMAT || p.version != VERSION {
            return Err(Error::input(
                what(),
                format!(
                    "format {:?} version {} is not {FORMAT:?} version {VERSION}",
                    p.format, p.version
                ),
            ));
        }
        let env = world.name();
        if p.env != env {
            return Err(Error::input(
                what(),
                format!("trained for the {:?} environment, not {env:?}", p.env),
            ));
        }
        Ok(p)
    }

    /// The greedy vehicle and city policies, checked against the expected names.
    pub fn greedy(
        &self,
        path: &Path,
        city_states: &[String],
    ) -> Result<(TablePolicy, TablePolicy)> {
        Ok((
            self.vehicle.greedy_policy(
                "vehicle",
                &vehicle_state_names(),
                &VehicleAction::names(),
                path,
            )?,
            self.city
                .greedy_policy("city", city_states, &CityAction::names(), path)?,
        ))
    }

    /// The policy file of a pair trained with `cfg` from `seed`.
    pub fn trained<C: Learnable>(cfg: &C, seed: u64, t: &Trained) -> Result<PolicyFile> {
        let config = serde_json::to_value(cfg)
            .map_err(|e| Error::input("config", format!("cannot be written as JSON: {e}")))?;
        let city_states = cfg.rules().city_states.names();
        Ok(PolicyFile {
            format: FORMAT.into(),
            version: VERSION,
            env: C::KIND.name().into(),
            seed,
            runs: cfg.runs(),
            goalcom_version: env!("CARGO_PKG_VERSION").into(),
            config,
            vehicle: AgentTable::from_learner(
                &t.vehicle,
                &vehicle_state_names(),
                &VehicleAction::names(),
            ),
            city: AgentTable::from_learner(&t.city, &city_states, &CityAction::names()),
            trained_in: None,
        })
    }

    /// Checks `value`, given to `flag` (`--policy`, `--vehicle`), as a policy file's path
    /// when it is not one of `names` (the baselines the flag takes): it must be a file. The
    /// error names the flag, the value, the names it could have been (with "did you mean" for
    /// a near miss) and, for a folder holding a policy.json, that file.
    pub fn check_arg(flag: &str, value: &str, names: &[&str]) -> Result<()> {
        let path = Path::new(value);
        if path.is_file() {
            return Ok(());
        }
        let input = format!("{flag} {value}");
        if path.is_dir() {
            let inner = path.join("policy.json");
            let hint = if inner.is_file() {
                format!(" (did you mean {}?)", inner.display())
            } else {
                String::new()
            };
            return Err(Error::input(
                input,
                format!("is a folder, not a policy file{hint}"),
            ));
        }
        let what = if names.is_empty() {
            "no such policy file".to_string()
        } else {
            format!(
                "neither a baseline ({}) nor a policy file (no such file){}",
                names.join(", "),
                crate::error::did_you_mean_suffix(value, names)
            )
        };
        Err(Error::input(input, what))
    }

    /// Loads a policy file of world `C` and returns its config (parsed and validated) and its
    /// greedy (vehicle, city) tables, checked against the vehicle's Table 1 names and the city
    /// state names of that config.
    pub fn load_pair<C: Learnable>(path: &Path) -> Result<(C, (TablePolicy, TablePolicy))> {
        let file = PolicyFile::load(path, C::KIND)?;
        let what = format!("policy file {}", path.display());
        let cfg: C = serde_json::from_value(file.config.clone())
            .map_err(|e| Error::input(&what, format!("config: {e}")))?;
        cfg.validate()
            .map_err(|e| Error::input(&what, e.to_string()))?;
        let pair = file.greedy(path, &cfg.rules().city_states.names())?;
        Ok((cfg, pair))
    }

    /// Writes the file atomically.
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| Error::input(path.display().to_string(), e.to_string()))?;
        crate::io::write_atomic(path, |w| {
            w.write_all(text.as_bytes())?;
            w.write_all(b"\n")
        })
    }
}
/// Loads a policy file of world `C`: its config and greedy tables ([`PolicyFile::load_pair`]).
pub fn load_policy<C: Learnable>(path: &Path) -> Result<(C, (TablePolicy, TablePolicy))> {
    PolicyFile::load_pair(path)
}

/// Loads a cell-road policy file.
pub fn load_line_policy(path: &Path) -> Result<(LineConfig, (TablePolicy, TablePolicy))> {
    load_policy(path)
}

/// Loads a semantic-grid policy file.
pub fn load_grid_policy(path: &Path) -> Result<(GridConfig, (TablePolicy, TablePolicy))> {
    load_policy(path)
}
