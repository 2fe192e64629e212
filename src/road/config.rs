//! Configuration of the cell road (paper §3). Defaults are the paper's values; every field's
//! doc gives its unit and default. `goalcom config show line` prints this as TOML.

use super::chain::Initial;
use crate::agent::learning::LearningConfig;
use crate::checks::{self, bad};
use crate::error::{Error, Result};
use crate::rewards::{CityObjective, CityRewards, Line, VehicleRewards};
use serde::{Deserialize, Serialize};

/// Everything that defines a cell-road experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct LineConfig {
    /// The road, its sensors and its pedestrians.
    pub road: RoadConfig,
    /// The ego vehicle: speeds, state thresholds and rewards (Tables 1 and 2).
    pub vehicle: VehicleConfig,
    /// The smart city: what it sees, its states and rewards (Table 3 and the team objective).
    pub city: CityConfig,
    /// The tabular Q-learner shared by both agents.
    pub learning: LearningConfig,
    /// The training protocol.
    pub training: TrainingConfig,
    /// Message sizes (ETSI-CPM-like encoding; see `crate::message`).
    pub message: crate::message::MessageConfig,
}

/// The 1D road.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoadConfig {
    /// Number of cells (default 10000). The EV starts at cell 0 and arrives at the last cell.
    pub cells: u32,
    /// First cell the city sensors see (default 2000).
    pub city_first: u32,
    /// Last cell the city sensors see, inclusive (default 7500).
    pub city_last: u32,
    /// Cells ahead of the EV its onboard sensor sees (default 2).
    pub onboard_range: u32,
    /// Minimum safe distance D_min in cells (default 1): a pedestrian ahead closer than this
    /// after the move is a violation.
    pub d_min: u32,
    /// Law of the cells at time 0 (default "stationary"; or "empty").
    pub initial: Initial,
    /// Steps after which a run that has not arrived is truncated (default 20000: twice the
    /// slowest clear-road trip).
    pub step_cap: u32,
    /// Seconds per step, for the `time` column (default 1.0).
    pub step_seconds: f64,
}

impl Default for RoadConfig {
    fn default() -> Self {
        RoadConfig {
            cells: 10_000,
            city_first: 2_000,
            city_last: 7_500,
            onboard_range: 2,
            d_min: 1,
            initial: Initial::Stationary,
            step_cap: 20_000,
            step_seconds: 1.0,
        }
    }
}

/// The ego vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleConfig {
    /// Cells per step of the action "slow" (default 1).
    pub slow_speed: u32,
    /// Cells per step of the action "fast" (default 5).
    pub fast_speed: u32,
    /// S1 is min(D_EV) ≤ this, in cells (default 1).
    pub near: u32,
    /// S2 is near < min(D_EV) ≤ this; S3 is beyond it (default 5).
    pub far: u32,
    /// Table 2 rewards.
    pub rewards: VehicleRewards<Line>,
}

impl Default for VehicleConfig {
    fn default() -> Self {
        VehicleConfig {
            slow_speed: 1,
            fast_speed: 5,
            near: 1,
            far: 5,
            rewards: VehicleRewards::default(),
        }
    }
}

/// The smart city.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CityConfig {
    /// Objective (default "team").
    pub objective: CityObjective,
    /// May the city send while the EV is outside its sensor range (default true)? The paper
    /// sends only in range; with `true` that restraint has to be learned.
    pub may_send_outside_range: bool,
    /// Distance buckets of the city state, in cells, increasing (default [1, 2, 5]):
    /// the nearest pedestrian ahead is "none", ≤ 1, ≤ 2, ≤ 5 or > 5.
    pub buckets: Vec<u32>,
    /// Table 3 rewards and the team weight.
    pub rewards: CityRewards<Line>,
}

impl Default for CityConfig {
    fn default() -> Self {
        CityConfig {
            objective: CityObjective::Team,
            may_send_outside_range: true,
            buckets: vec![1, 2, 5],
            rewards: CityRewards::default(),
        }
    }
}

/// The training protocol.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrainingConfig {
    /// Number of runs (default 1000).
    pub runs: u32,
    /// P_enter of each run is drawn uniformly from this interval (default [0, 0.5]).
    pub p_enter: [f64; 2],
    /// P_exit of each run is drawn uniformly from this interval (default [0, 0.5]).
    pub p_exit: [f64; 2],
}

impl Default for TrainingConfig {
    fn default() -> Self {
        TrainingConfig {
            runs: 1000,
            p_enter: [0.0, 0.5],
            p_exit: [0.0, 0.5],
        }
    }
}

impl LineConfig {
    /// Parses a TOML config; unknown keys and bad values are errors naming `source`.
    pub fn from_toml(text: &str, source: &str) -> Result<LineConfig> {
        let cfg: LineConfig =
            toml::from_str(text).map_err(|e| Error::input(source, one_line(&e.to_string())))?;
        cfg.validate()
            .map_err(|e| Error::input(source, e.to_string()))?;
        Ok(cfg)
    }

    /// The config as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("config serialises")
    }

    /// Checks every value; the error names the key.
    pub fn validate(&self) -> Result<()> {
        let r = &self.road;
        if r.cells < 2 {
            return Err(bad(
                "road.cells",
                format!("{} is fewer than 2 cells", r.cells),
            ));
        }
        if r.city_first > r.city_last || r.city_last >= r.cells {
            return Err(bad(
                "road.city_first/city_last",
                format!(
                    "[{}, {}] is not a range of cells inside [0, {}]",
                    r.city_first,
                    r.city_last,
                    r.cells - 1
                ),
            ));
        }
        if r.d_min == 0 {
            return Err(bad("road.d_min", "must be at least 1 cell"));
        }
        checks::step_cap(r.step_cap)?;
        if !(r.step_seconds.is_finite() && r.step_seconds > 0.0) {
            return Err(bad(
                "road.step_seconds",
                format!("{} is not a positive duration", r.step_seconds),
            ));
        }
        let v = &self.vehicle;
        let (slow, fast) = (v.slow_speed as f64, v.fast_speed as f64);
        checks::ordered(
            "vehicle.slow_speed/fast_speed",
            ["slow", "fast"],
            slow,
            fast,
        )?;
        checks::ordered(
            "vehicle.near/far",
            ["near", "far"],
            v.near as f64,
            v.far as f64,
        )?;
        let (vr, c) = (&v.rewards, &self.city);
        let cr = &c.rewards;
        let buckets: Vec<f64> = c.buckets.iter().map(|&b| b as f64).collect();
        checks::rewards(vr.values(), cr.values())?;
        checks::buckets(&buckets, &format!("{:?}", c.buckets))?;
        self.learning.validate()?;
        self.message.validate()?;
        let t = &self.training;
        checks::training(
            t.runs,
            &[
                ("training.p_enter", "training.p_enter", t.p_enter),
                ("training.p_exit", "training.p_exit", t.p_exit),
            ],
        )
    }
}

/// Collapses a multi-line parser message to one line.
pub(crate) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_round_trips_through_toml() {
        let cfg = LineConfig::default();
        let back = LineConfig::from_toml(&cfg.to_toml(), "test").unwrap();
        assert_eq!(cfg, back);
    }

    #[test]
    fn unknown_key_is_an_error() {
        let e = LineConfig::from_toml("[road]\ncels = 5\n", "x.toml").unwrap_err();
        assert!(e.to_string().contains("cels"), "{e}");
        assert!(e.to_string().starts_with("x.toml"), "{e}");
    }

    #[test]
    fn bad_probability_is_an_error() {
        let e = LineConfig::from_toml("[training]\np_enter = [0.0, 1.5]\n", "x.toml").unwrap_err();
        assert!(e.to_string().contains("training.p_enter"), "{e}");
    }

    #[test]
    fn partial_file_keeps_defaults() {
        let cfg = LineConfig::from_toml(
            "[road]\ncells = 500\ncity_first = 10\ncity_last = 400\n",
            "x",
        )
        .unwrap();
        assert_eq!(cfg.road.cells, 500);
        assert_eq!(cfg.road.d_min, 1);
        assert_eq!(cfg.vehicle, VehicleConfig::default());
    }
}
