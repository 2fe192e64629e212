//! Configuration of the semantic grid (paper §4). Defaults are the paper's values where it gives
//! one; every field's doc gives its unit and default. `goalcom config show grid` prints this.
//!
//! # Geometry
//! The grid is 250 × 30 cells of 1 m. In road coordinates the EV drives along the centre line
//! `d = 0` from A (`s = 0`) to B (`s = 250`); the carriageway spans `d ∈ [−w/2, w/2]` (kerbs)
//! with `w = road_width` (default 7 m, two 3.5 m lanes); the rest of the 30 m is sidewalk, where
//! pedestrians are not hazards and are not tracked.
//!
//! # The Table 1 thresholds for D_min = 3 m and 1 m / 5 m moves
//! The vehicle's state distance is eq. (4) with the EV standing still: `D = ‖r_EV − (r_i+v_i)‖`,
//! from where the EV is to where the pedestrian will be (see [`crate::frame::standstill_distance`]).
//! A move of `v` metres keeps every point of the EV's path within `v` of `r_EV`, so by the
//! triangle inequality the judged distance of the step is at least `D − v`. Hence
//! * slow (1 m) is safe whenever `D > D_min + 1 = 4`: `near = 4` (S1 is `D ≤ 4`: idle);
//! * fast (5 m) is safe whenever `D > D_min + 5 = 8`: `far = 8` (S3 is `D > 8`: fast);
//! * S2 is `4 < D ≤ 8`: slow is safe, fast may not be.
//!
//! These are the cell road's thresholds re-derived (there `D_min = 1`, so `near = 1`,
//! `far = 5`). With them the Table 1 rule never makes a move that violates D_min against a
//! pedestrian it knows of; what it cannot prevent is a pedestrian walking into a standing EV
//! (idle is not always safe in 2D), which the metrics count as *unavoidable* (no speed would
//! have kept D_min that step).

use crate::agent::learning::LearningConfig;
use crate::checks::{self, bad, positive};
use crate::error::{check_probability, Error, Result};
use crate::rewards::{CityObjective, CityRewards, Grid, VehicleRewards};
use serde::{Deserialize, Serialize};

/// Everything that defines a semantic-grid experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct GridConfig {
    /// The road, its sensors and its pedestrians.
    pub road: GridRoadConfig,
    /// The ego vehicle: speeds, state thresholds and rewards (Tables 1 and 4).
    pub vehicle: GridVehicleConfig,
    /// The smart city: states and rewards (Table 5 and the team objective).
    pub city: GridCityConfig,
    /// The tabular Q-learner shared by both agents (the cell road's parameters).
    pub learning: LearningConfig,
    /// The training protocol.
    pub training: GridTrainingConfig,
    /// Message sizes (ETSI-CPM-like encoding; see `crate::message`).
    pub message: crate::message::MessageConfig,
    /// The City → EV channel: loss, latency, bandwidth, ageing (default: a perfect channel;
    /// see `crate::channel`).
    pub channel: crate::channel::ChannelConfig,
    /// The vehicle's receiver: memoryless (default, the paper's) or tracking (see
    /// `crate::receiver`). Written to policy files only when it is not the default.
    #[serde(skip_serializing_if = "crate::receiver::ReceiverConfig::is_default")]
    pub receiver: crate::receiver::ReceiverConfig,
    /// Parameters of the standard city baselines `cpm` and `periodic` (used by `goalcom sumo`).
    pub standard: crate::agent::standard::StandardCityConfig,
}

/// The 2D road.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridRoadConfig {
    /// Length of the EV's path from A to B in metres (default 250: the grid's 250 cells).
    pub length: f64,
    /// Height of the grid in metres, road and sidewalks (default 30).
    pub height: f64,
    /// Width of the carriageway in metres, kerb to kerb, centred on the EV's path (default 7).
    pub road_width: f64,
    /// City cameras, each the `[first, last]` range of `s` it sees, in metres; together they
    /// must cover one interval (default [[60, 120], [120, 180]]: the paper's two cameras,
    /// covering `s ∈ [60, 180]`).
    pub cameras: Vec<[f64; 2]>,
    /// Crosswalk positions `s` in metres (default [90, 150]).
    pub crosswalks: Vec<f64>,
    /// Probability P_xw that a new pedestrian starts on a crosswalk rather than at a uniform
    /// random `s` on the road (default 0.8).
    pub p_crosswalk: f64,
    /// Walking speed range in m/s; each pedestrian's speed is uniform on it (default [0.5, 1]).
    pub walk_speed: [f64; 2],
    /// Metres ahead of the EV its onboard sensor sees, across the carriageway (default 2).
    pub onboard_range: f64,
    /// Minimum safe distance D_min in metres (default 3).
    pub d_min: f64,
    /// Is a step in which the EV stands still never a violation (default true)? D_min
    /// constrains the EV's moves (eq. 2 is a constraint on θ): a pedestrian who walks up to a
    /// standing EV is yielded to, not endangered. With `false` such steps count, and idle is
    /// no longer safe in 2D (see the module docs and the numbers in docs/model.md).
    pub standing_is_safe: bool,
    /// Steps after which a run that has not arrived is truncated (default 2000: eight times the
    /// slowest clear-road trip of 250 steps).
    pub step_cap: u32,
    /// Seconds per step (default 1.0; speeds are in m per step).
    pub step_seconds: f64,
    /// Length of the EV's body in metres, behind its position `s` (its front bumper): what
    /// the severity measures (close passes, time-to-collision) are taken against (default 5:
    /// SUMO's default passenger car). 0 with `ev_width` 0 is a point. SUMO runs take the body
    /// from the EV's vType where the co-simulation gives it.
    pub ev_length: f64,
    /// Width of the EV's body in metres, centred on its path (default 1.8: SUMO's default
    /// passenger car).
    pub ev_width: f64,
    /// A step whose smallest body-to-person distance is below this many metres is a close
    /// pass (default 1).
    pub close_pass_distance: f64,
    /// An encounter with a person whose time-to-collision falls below this many seconds is a
    /// conflict (default 1.5: the SSAM default; see `crate::metrics::severity`).
    pub conflict_ttc: f64,
}

impl Default for GridRoadConfig {
    fn default() -> Self {
        GridRoadConfig {
            length: 250.0,
            height: 30.0,
            road_width: 7.0,
            cameras: vec![[60.0, 120.0], [120.0, 180.0]],
            crosswalks: vec![90.0, 150.0],
            p_crosswalk: 0.8,
            walk_speed: [0.5, 1.0],
            onboard_range: 2.0,
            d_min: 3.0,
            standing_is_safe: true,
            step_cap: 2000,
            step_seconds: 1.0,
            ev_length: 5.0,
            ev_width: 1.8,
            close_pass_distance: 1.0,
            conflict_ttc: 1.5,
        }
    }
}

impl GridRoadConfig {
    /// First and last `s` the cameras see.
    pub fn city_range(&self) -> (f64, f64) {
        (self.cameras[0][0], self.cameras[self.cameras.len() - 1][1])
    }
}

/// The ego vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridVehicleConfig {
    /// Metres per step of the action "slow" (default 1).
    pub slow_speed: f64,
    /// Metres per step of the action "fast" (default 5).
    pub fast_speed: f64,
    /// S1 is min D ≤ this, in metres (default 4 = D_min + slow: see the module docs).
    pub near: f64,
    /// S2 is near < min D ≤ this; S3 beyond (default 8 = D_min + fast).
    pub far: f64,
    /// Table 4 rewards.
    pub rewards: VehicleRewards<Grid>,
}

impl Default for GridVehicleConfig {
    fn default() -> Self {
        GridVehicleConfig {
            slow_speed: 1.0,
            fast_speed: 5.0,
            near: 4.0,
            far: 8.0,
            rewards: VehicleRewards::default(),
        }
    }
}

/// The smart city.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridCityConfig {
    /// Objective (default "team", as on the cell road).
    pub objective: CityObjective,
    /// May the city send while the EV is outside the cameras' range (default true: the
    /// restraint is learned)?
    pub may_send_outside_range: bool,
    /// Distance buckets of the city state in metres, increasing (default [2, 4, 8]: the onboard
    /// range, `near` and `far`): the nearest pedestrian ahead is "none", ≤ 2 (the EV sees it
    /// anyway), ≤ 4, ≤ 8 or > 8.
    pub buckets: Vec<f64>,
    /// Table 5 rewards and the team weight.
    pub rewards: CityRewards<Grid>,
    /// Free-space reports (default false): when the city decides to send but sees no
    /// pedestrian ahead of the EV, it reports "road clear until" the end of its coverage, and
    /// the city also decides in range when it sees nobody (state `in:none`).
    pub free_space_reports: bool,
    /// SUMO fleets (`goalcom sumo --ev a,b,c`, `--ev-type`): "unicast" (default: the city
    /// decides for each vehicle and sends to it) or "broadcast" (one message per step with the
    /// union of what it chose for the vehicles, priced once, received by every vehicle in
    /// range). Written out only when broadcast.
    #[serde(skip_serializing_if = "Delivery::is_unicast")]
    pub delivery: Delivery,
    /// The city's state (`[city] state`): "paper" (default: zone × distance bucket) or
    /// "stale" (× whether the vehicle's picture is stale, [`crate::agent::city`]; single
    /// vehicles only). Written out only when stale.
    #[serde(skip_serializing_if = "CityStateKind::is_paper")]
    pub state: CityStateKind,
}

/// The city's state space (`city.state`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CityStateKind {
    /// The paper's: zone × distance bucket.
    #[default]
    Paper,
    /// The paper's × whether the vehicle's picture of the hazards is stale.
    Stale,
}

impl CityStateKind {
    /// The default.
    pub fn is_paper(&self) -> bool {
        *self == CityStateKind::Paper
    }
}

/// How the city's messages reach a fleet (`city.delivery`, `--delivery`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Delivery {
    /// One message per vehicle.
    #[default]
    Unicast,
    /// One message per step for every vehicle in range.
    Broadcast,
}

impl Delivery {
    /// The default.
    pub fn is_unicast(&self) -> bool {
        *self == Delivery::Unicast
    }

    /// Its name in configs, on the command line and in CSV files.
    pub fn name(self) -> &'static str {
        match self {
            Delivery::Unicast => "unicast",
            Delivery::Broadcast => "broadcast",
        }
    }
}

impl Default for GridCityConfig {
    fn default() -> Self {
        GridCityConfig {
            objective: CityObjective::Team,
            may_send_outside_range: true,
            buckets: vec![2.0, 4.0, 8.0],
            rewards: CityRewards::default(),
            free_space_reports: false,
            delivery: Delivery::Unicast,
            state: CityStateKind::Paper,
        }
    }
}

/// The training protocol.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridTrainingConfig {
    /// Number of runs (default 1000).
    pub runs: u32,
    /// P_enter of each run is uniform on this interval (default [0, 0.5]: the cell road's
    /// range, which brackets the paper's test rates 0.35 and 0.45, so the agents meet both
    /// empty roads, where only the city's information lets the EV go fast, and crowded
    /// crosswalks, where it must wait).
    pub p_enter: [f64; 2],
}

impl Default for GridTrainingConfig {
    fn default() -> Self {
        GridTrainingConfig {
            runs: 1000,
            p_enter: [0.0, 0.5],
        }
    }
}

impl GridConfig {
    /// Parses a TOML config; unknown keys and bad values are errors naming `source`.
    pub fn from_toml(text: &str, source: &str) -> Result<GridConfig> {
        let cfg: GridConfig = toml::from_str(text)
            .map_err(|e| Error::input(source, crate::road::config::one_line(&e.to_string())))?;
        cfg.validate()
            .map_err(|e| Error::input(source, e.to_string()))?;
        Ok(cfg)
    }

    /// The config as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("config serialises")
    }

    /// Checks `[road]` up to the step cap.
    fn validate_road(&self) -> Result<()> {
        let r = &self.road;
        positive("road.length", r.length)?;
        positive("road.height", r.height)?;
        positive("road.road_width", r.road_width)?;
        if r.road_width > r.height {
            return Err(bad(
                "road.road_width",
                format!("{} m is wider than the grid ({} m)", r.road_width, r.height),
            ));
        }
        let cams_ok = !r.cameras.is_empty()
            && r.cameras
                .iter()
                .all(|c| c[0].is_finite() && c[1].is_finite() && 0.0 <= c[0] && c[0] < c[1])
            && r.cameras.windows(2).all(|w| w[0][1] == w[1][0])
            && r.cameras[r.cameras.len() - 1][1] <= r.length;
        if !cams_ok {
            return Err(bad(
                "road.cameras",
                format!(
                    "{:?} is not a list of adjoining [first, last] ranges inside [0, {}]",
                    r.cameras, r.length
                ),
            ));
        }
        if r.crosswalks
            .iter()
            .any(|&s| !(s.is_finite() && (0.0..=r.length).contains(&s)))
        {
            return Err(bad(
                "road.crosswalks",
                format!(
                    "{:?} has a position outside [0, {}]",
                    r.crosswalks, r.length
                ),
            ));
        }
        check_probability("config key road.p_crosswalk", r.p_crosswalk)?;
        if r.crosswalks.is_empty() && r.p_crosswalk > 0.0 {
            return Err(bad(
                "road.p_crosswalk",
                "is above 0 but road.crosswalks is empty",
            ));
        }
        let [lo, hi] = r.walk_speed;
        if !(lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi) {
            return Err(bad(
                "road.walk_speed",
                format!("[{lo}, {hi}] is not an interval of positive speeds"),
            ));
        }
        positive("road.onboard_range", r.onboard_range)?;
        positive("road.d_min", r.d_min)?;
        checks::non_negative("road.ev_length", r.ev_length)?;
        checks::non_negative("road.ev_width", r.ev_width)?;
        positive("road.close_pass_distance", r.close_pass_distance)?;
        positive("road.conflict_ttc", r.conflict_ttc)
    }

    /// Checks every value; the error names the key.
    pub fn validate(&self) -> Result<()> {
        self.validate_road()?;
        let r = &self.road;
        checks::step_cap(r.step_cap)?;
        positive("road.step_seconds", r.step_seconds)?;
        let v = &self.vehicle;
        positive("vehicle.slow_speed", v.slow_speed)?;
        checks::ordered(
            "vehicle.slow_speed/fast_speed",
            ["slow", "fast"],
            v.slow_speed,
            v.fast_speed,
        )?;
        positive("vehicle.near", v.near)?;
        checks::ordered("vehicle.near/far", ["near", "far"], v.near, v.far)?;
        let (vr, c) = (&v.rewards, &self.city);
        let cr = &c.rewards;
        checks::rewards(vr.values(), cr.values())?;
        checks::buckets(&c.buckets, &format!("{:?}", c.buckets))?;
        self.learning.validate()?;
        self.message.validate()?;
        self.channel.validate(&self.message)?;
        self.receiver.validate()?;
        let t = &self.training;
        checks::training(
            t.runs,
            &[("config key training.p_enter", "training.p_enter", t.p_enter)],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_round_trips_through_toml() {
        let cfg = GridConfig::default();
        assert_eq!(GridConfig::from_toml(&cfg.to_toml(), "t").unwrap(), cfg);
    }

    #[test]
    fn thresholds_follow_from_d_min_and_speeds() {
        let c = GridConfig::default();
        assert_eq!(c.vehicle.near, c.road.d_min + c.vehicle.slow_speed);
        assert_eq!(c.vehicle.far, c.road.d_min + c.vehicle.fast_speed);
    }

    #[test]
    fn bad_values_name_their_key() {
        for (text, key) in [
            ("[road]\ncrosswalk = [1.0]\n", "crosswalk"),
            (
                "[road]\ncameras = [[60.0, 120.0], [130.0, 180.0]]\n",
                "road.cameras",
            ),
            ("[road]\nwalk_speed = [1.0, 0.5]\n", "road.walk_speed"),
            ("[road]\np_crosswalk = 1.5\n", "road.p_crosswalk"),
            ("[road]\nev_length = -1.0\n", "road.ev_length"),
            ("[road]\nconflict_ttc = 0.0\n", "road.conflict_ttc"),
            ("[training]\np_enter = [0.0, 2.0]\n", "training.p_enter"),
            ("[vehicle]\nnear = 9.0\n", "vehicle.near/far"),
            ("[channel]\nloss = 1.5\n", "channel.loss"),
            ("[channel]\nloss = nan\n", "channel.loss"),
            ("[channel]\nlatency_s = -1.0\n", "channel.latency_s"),
            ("[channel]\nlos = 0.1\n", "los"),
            ("[receiver]\nmax_age_s = -1.0\n", "receiver.max_age_s"),
            ("[channel]\non_overflow = \"wait\"\n", "on_overflow"),
            (
                "[channel]\nbandwidth_bytes_per_step = 10\n",
                "channel.bandwidth_bytes_per_step",
            ),
        ] {
            let e = GridConfig::from_toml(text, "x.toml")
                .unwrap_err()
                .to_string();
            assert!(e.contains(key) && e.starts_with("x.toml"), "{text}: {e}");
        }
    }

    #[test]
    fn a_channel_section_loads_and_defaults_to_perfect() {
        let c = GridConfig::from_toml(
            "[channel]\nloss = 0.3\nlatency_s = 1.0\nbandwidth_bytes_per_step = 100\non_overflow = \"queue\"\n",
            "x",
        )
        .unwrap();
        assert_eq!(c.channel.loss, 0.3);
        assert_eq!(c.channel.bandwidth_bytes_per_step, Some(100));
        assert_eq!(c.channel.on_overflow, crate::channel::Overflow::Queue);
        assert_eq!(GridConfig::from_toml(&c.to_toml(), "t").unwrap(), c);
        let d = GridConfig::from_toml("", "x").unwrap();
        assert_eq!(d.channel, crate::channel::ChannelConfig::default());
    }

    #[test]
    fn partial_reward_table_keeps_the_grid_defaults() {
        let c = GridConfig::from_toml("[vehicle.rewards]\nidle = -3.0\n", "x").unwrap();
        assert_eq!(c.vehicle.rewards.collision, -200.0);
        let c = GridConfig::from_toml("[city.rewards]\nper_object = -1.0\n", "x").unwrap();
        assert_eq!(c.city.rewards.collision, -50.0);
    }

    #[test]
    fn the_city_state_is_the_papers_unless_stale_is_asked_for() {
        let d = GridConfig::default();
        assert_eq!(d.city.state, CityStateKind::Paper);
        assert!(
            !d.to_toml().contains("state"),
            "the paper's is not written out"
        );
        assert_eq!(crate::pipeline::Rules::from(&d).city_states.len(), 15);
        let c = GridConfig::from_toml("[city]\nstate = \"stale\"\n", "x").unwrap();
        assert_eq!(c.city.state, CityStateKind::Stale);
        assert_eq!(crate::pipeline::Rules::from(&c).city_states.len(), 30);
        assert_eq!(
            crate::pipeline::Rules::from(&c).city_states.staleness(),
            Some(0.1)
        );
        assert_eq!(GridConfig::from_toml(&c.to_toml(), "t").unwrap(), c);
        assert!(GridConfig::from_toml("[city]\nstate = \"stal\"\n", "x").is_err());
    }
}
