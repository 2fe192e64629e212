//! What every environment reports: the policy kinds, trace rows and summary rows. The column
//! order of [`SummaryRow`] and [`TraceRow`] is a public contract (docs/outputs.md).

pub mod pool;
pub mod severity;

use crate::domain::Density;
use crate::record::{min_option, EndReason, StandReason, StepRecord, Totals};
use serde::Serialize;

/// The policies an evaluation can run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolicyKind {
    /// The greedy policies of a policy file.
    Learned,
    /// Table 1 vehicle; the city sends the nearest pedestrian ahead while the EV is in range.
    Optimal,
    /// Table 1 vehicle; the city sends every pedestrian it sees ahead while the EV is in range.
    Full,
    /// Table 1 vehicle; the city sends nothing.
    Silent,
    /// SUMO only: the city follows ETSI CPM generation rules (`crate::agent::standard`); the
    /// vehicle is a grid policy file's (`--vehicle`) or the Table 1 rule.
    Cpm,
    /// SUMO only: the city broadcasts every object it sees at a fixed rate; vehicle as `Cpm`.
    Periodic,
    /// The goal-oriented city with a model of the vehicle's receiver
    /// (`crate::agent::standard::EffectiveCity`); vehicle as `Cpm`.
    Effective,
    /// SUMO only: the city is a Python callable (`--policy python:MODULE:FUNCTION`,
    /// `crate::sumo::callable`); vehicle as `Cpm`.
    Python,
}

impl PolicyKind {
    /// The three baselines.
    pub const BASELINES: [PolicyKind; 3] =
        [PolicyKind::Optimal, PolicyKind::Full, PolicyKind::Silent];

    /// Name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PolicyKind::Learned => "learned",
            PolicyKind::Optimal => "optimal",
            PolicyKind::Full => "full",
            PolicyKind::Silent => "silent",
            PolicyKind::Cpm => "cpm",
            PolicyKind::Periodic => "periodic",
            PolicyKind::Effective => "effective",
            PolicyKind::Python => "python",
        }
    }

    /// The standard city baselines (SUMO only), and the effective city, which is run as one
    /// (its own city object over the detections, a `--vehicle` of its own).
    pub const STANDARD: [PolicyKind; 3] =
        [PolicyKind::Cpm, PolicyKind::Periodic, PolicyKind::Effective];

    /// The names a policy flag takes besides a file: the baselines, then the standard cities.
    pub const NAMED: [&'static str; 6] =
        ["optimal", "full", "silent", "cpm", "periodic", "effective"];

    /// A baseline by name (never a standard city baseline: see [`PolicyKind::standard`]).
    pub fn baseline(name: &str) -> Option<PolicyKind> {
        Self::BASELINES.into_iter().find(|k| k.name() == name)
    }

    /// A standard city baseline (`cpm`, `periodic`, `effective`) by name.
    pub fn standard(name: &str) -> Option<PolicyKind> {
        Self::STANDARD.into_iter().find(|k| k.name() == name)
    }

    /// The error for a standard city baseline outside SUMO.
    pub const STANDARD_OUTSIDE_SUMO: &'static str =
        "cpm and periodic are SUMO city baselines: use goalcom sumo";
    /// The error for a standard city baseline in a world without detections.
    pub const STANDARD_OUTSIDE_FRAMES: &'static str =
        "cpm and periodic need detections with ids: use the grid or SUMO";
}

/// One row of `summary.csv`: one run, in any world. The SUMO columns (`scenario` to
/// `sumo_version`) are written only by co-simulation runs: a row without them has the cell
/// road's and the grid's columns.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct SummaryRow {
    /// learned, optimal, full, silent, cpm, periodic effective or python.
    pub policy: String,
    /// Evaluation seed (SUMO: its `--seed`).
    pub seed: u64,
    /// P_enter (empty in SUMO: the demand files set the density).
    pub p_enter: Option<f64>,
    /// P_exit (empty where it has no meaning).
    pub p_exit: Option<f64>,
    /// Steps taken (SUMO: steps the EV was controlled).
    pub steps: u32,
    /// Seconds to arrive (empty if the EV did not arrive).
    pub travel_time: Option<f64>,
    /// The EV arrived.
    pub arrived: bool,
    /// Objects the city sent.
    pub tx_objects: u64,
    /// Objects full transmission would have sent.
    pub full_objects: u64,
    /// Smallest distance to a known pedestrian after a move (empty: none known).
    pub min_observed_distance: Option<f64>,
    /// Smallest distance to any pedestrian after a move (empty: none).
    pub min_true_distance: Option<f64>,
    /// Steps with an observed D_min violation.
    pub observed_violations: u32,
    /// Steps with a true D_min violation.
    pub true_violations: u32,
    /// Extension: the run hit the step cap (never in SUMO: its end time ends a run).
    pub truncated: bool,
    /// Extension: sum of vehicle rewards.
    pub return_vehicle: f64,
    /// Extension: sum of city rewards.
    pub return_city: f64,
    /// Extension (grid, SUMO): steps with an observed violation while the EV was in the city's
    /// range (empty on the cell road).
    pub observed_violations_in_range: Option<u32>,
    /// Extension (grid, SUMO): steps with a true violation while the EV was in the city's range.
    pub true_violations_in_range: Option<u32>,
    /// Extension (grid, SUMO): observed violations that no speed would have avoided that step.
    pub unavoidable_violations: Option<u32>,
    /// SUMO: the `.sumocfg` file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scenario: Option<String>,
    /// SUMO: the route files used (`--demand`, `--route-files` after `--`, or the config's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub demand: Option<String>,
    /// SUMO: distinct EV–person collisions SUMO reported.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sumo_collisions: Option<u32>,
    /// SUMO, extension: those while the EV was in the cameras' range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sumo_collisions_in_range: Option<u32>,
    /// SUMO: its version.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sumo_version: Option<String>,
    /// SUMO: distinct EV–vehicle collisions SUMO reported.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sumo_vehicle_collisions: Option<u32>,
    /// SUMO: traffic signals the EV passed at red or yellow.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub signal_violations: Option<u32>,
    /// SUMO: seconds the EV stood (commanded speed 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub waiting_seconds: Option<f64>,
    /// Bytes the city sent (messages encoded as in `crate::message`).
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent.
    pub full_bytes: u64,
    /// Extension (grid, SUMO): objects the channel delivered to the EV (`crate::channel`;
    /// empty on the cell road).
    pub rx_objects: Option<u64>,
    /// Extension (grid, SUMO): objects sent that never reached the EV (lost, dropped or
    /// stale).
    pub lost_objects: Option<u64>,
    /// Free-space reports the city sent (grid and SUMO; empty on the cell road).
    pub free_space_reports: Option<u64>,
    /// Extension (grid, SUMO): metres driven (empty on the cell road, which counts cells).
    pub distance_m: Option<f64>,
    /// Extension (grid, SUMO): steps whose smallest distance between the EV's body and a
    /// person fell below `road.close_pass_distance` (1 m).
    pub close_passes: Option<u32>,
    /// Extension (grid, SUMO): the smallest time-to-collision between the EV's body and any
    /// person, both at constant velocity (s; empty if no course ever converged).
    pub min_ttc: Option<f64>,
    /// Extension (grid, SUMO): encounters with a person whose TTC fell below
    /// `road.conflict_ttc` (1.5 s), each counted once.
    pub conflicts: Option<u32>,
    /// Extension (grid, SUMO): the smallest distance between the EV's body and any person (m).
    pub min_body_distance: Option<f64>,
    /// SUMO: the file name of this run's trace, beside the summary (`crate::cmd::sumo::trace_name`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trace: Option<String>,
    /// Extension (grid, SUMO): mean age of information (s) of what the vehicle knew of each
    /// hazard when it acted, over the samples it knew ([`crate::receiver`]; empty: none).
    pub aoi_mean: Option<f64>,
    /// Extension (grid, SUMO): mean over encounters (a hazard in a run) of the peak age of
    /// information (s).
    pub aoi_peak: Option<f64>,
    /// Extension (grid, SUMO): share of the hazard samples the vehicle knew nothing of.
    pub aoi_unknown: Option<f64>,
    /// SUMO fleets (`--ev a,b,c`, `--ev-type`): the controlled vehicle of the row, or `fleet`
    /// for the fleet's row (single-EV runs have no such column).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<String>,
    /// SUMO fleets: bytes the city put on the air after its shared cap (fleet row: every
    /// message; a vehicle's row: the messages sent to it alone, 0 with broadcast).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub air_bytes: Option<u64>,
    /// SUMO fleets: reports the city chose for the vehicle that its cap kept off the air.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub capped_objects: Option<u64>,
    /// SUMO fleets: steps with a true violation inside the cameras' range at which the cap kept
    /// a report the city chose for the vehicle off the air (`crate::sumo::fleet`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cap_lost_violations: Option<u32>,
    /// SUMO fleets: seconds over which `air_bytes` went out (fleet row: from the first
    /// departure to the last controlled step; a vehicle's row: its steps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub air_seconds: Option<f64>,
    /// SUMO: how many times SUMO teleported the vehicle (fleet row: every vehicle's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub teleports: Option<u32>,
    /// SUMO: why its run ended ([`crate::record::EndReason`]: `arrived`, `teleported`,
    /// `truncated`, `end_time`; fleet row: `arrived` when every vehicle arrived, else the
    /// first of `teleported`, `truncated`, `end_time` that some vehicle's row has).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_reason: Option<String>,
    /// SUMO: the longest continuous time (s) the vehicle's commanded speed was below 0.1 m/s
    /// (fleet row: the longest of any vehicle).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub longest_stand_s: Option<f64>,
    /// SUMO: what held it at the start of that stand ([`crate::record::StandReason`]:
    /// `person:<id>`, `red_light`, `leader`, `junction_foe`, `lane_change` or `none`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub longest_stand_reason: Option<String>,
    /// SUMO with `--vehicle-model`: true violations the judge classed unavoidable (the
    /// trace's `unavoidable` column names why; docs/sumo.md).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub true_unavoidable: Option<u32>,
    /// SUMO with `--vehicle-model`: those while the EV was in the cameras' range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub true_unavoidable_in_range: Option<u32>,
}

/// What SUMO itself reported about a co-simulation run, for its summary row.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SumoColumns {
    /// The `.sumocfg` file.
    pub scenario: String,
    /// The route files used.
    pub demand: String,
    /// Distinct EV–person collisions SUMO reported.
    pub sumo_collisions: u32,
    /// Those while the EV was in the cameras' range.
    pub sumo_collisions_in_range: u32,
    /// SUMO's version.
    pub sumo_version: String,
    /// Distinct EV–vehicle collisions SUMO reported.
    pub sumo_vehicle_collisions: u32,
    /// Signals the EV passed at red or yellow.
    pub signal_violations: u32,
    /// Seconds the EV stood.
    pub waiting_seconds: f64,
    /// The trace's file name.
    pub trace: String,
    /// Times SUMO teleported the vehicle.
    pub teleports: u32,
    /// Why its run ended.
    pub end_reason: EndReason,
    /// Its longest stand (s) and what held it at its start.
    pub longest_stand: (f64, StandReason),
}

impl SummaryRow {
    /// The summary row of a run folded into `totals`, `step_seconds` per step.
    pub fn of_run(
        policy: PolicyKind,
        seed: u64,
        density: Option<Density>,
        totals: &Totals,
        step_seconds: f64,
    ) -> SummaryRow {
        let t = totals;
        let e = t.extended;
        SummaryRow {
            policy: policy.name().to_string(),
            seed,
            p_enter: density.map(|d| d.p_enter),
            p_exit: density.and_then(|d| d.p_exit),
            steps: t.steps,
            travel_time: t.arrived.then_some(t.steps as f64 * step_seconds),
            arrived: t.arrived,
            tx_objects: t.tx_objects,
            full_objects: t.full_objects,
            min_observed_distance: t.min_observed_distance,
            min_true_distance: t.min_true_distance,
            observed_violations: t.observed_violations,
            true_violations: t.true_violations,
            truncated: t.truncated,
            return_vehicle: t.return_vehicle,
            return_city: t.return_city,
            observed_violations_in_range: e.map(|e| e.observed_violations_in_range),
            true_violations_in_range: e.map(|e| e.true_violations_in_range),
            unavoidable_violations: e.map(|e| e.unavoidable_violations),
            tx_bytes: t.tx_bytes,
            full_bytes: t.full_bytes,
            rx_objects: e.map(|e| e.rx_objects),
            lost_objects: e.map(|e| e.lost_objects),
            free_space_reports: e.map(|e| e.free_space_reports),
            distance_m: e.map(|e| e.distance_m),
            close_passes: e.map(|e| e.close_passes),
            min_ttc: e.and_then(|e| e.min_ttc),
            conflicts: e.map(|e| e.conflicts),
            min_body_distance: e.and_then(|e| e.min_body_distance),
            aoi_mean: e.and_then(|e| e.aoi.mean()),
            aoi_peak: e.and_then(|e| e.aoi.peak()),
            aoi_unknown: e.and_then(|e| e.aoi.unknown_share()),
            true_unavoidable: e.filter(|e| e.classified).map(|e| e.true_unavoidable),
            true_unavoidable_in_range: e
                .filter(|e| e.classified)
                .map(|e| e.true_unavoidable_in_range),
            ..SummaryRow::default()
        }
    }

    /// Adds what SUMO reported (a co-simulation row).
    pub fn with_sumo(mut self, s: SumoColumns) -> SummaryRow {
        self.scenario = Some(s.scenario);
        self.demand = Some(s.demand);
        self.sumo_collisions = Some(s.sumo_collisions);
        self.sumo_collisions_in_range = Some(s.sumo_collisions_in_range);
        self.sumo_version = Some(s.sumo_version);
        self.sumo_vehicle_collisions = Some(s.sumo_vehicle_collisions);
        self.signal_violations = Some(s.signal_violations);
        self.waiting_seconds = Some(s.waiting_seconds);
        self.trace = Some(s.trace);
        self.teleports = Some(s.teleports);
        self.end_reason = Some(s.end_reason.name().to_string());
        self.longest_stand_s = Some(s.longest_stand.0);
        self.longest_stand_reason = Some(s.longest_stand.1.to_string());
        self
    }

    /// A co-simulation row with every column (for headers).
    pub fn sumo_default() -> SummaryRow {
        SummaryRow::default().with_sumo(SumoColumns::default())
    }
}

/// One trace row of a step record; `names` are the city's state names.
pub fn trace_row<'a>(names: &'a [String], r: &StepRecord) -> TraceRow<'a> {
    let j = &r.judgement;
    TraceRow {
        step: r.step,
        time: r.time,
        position: r.position,
        speed: r.speed,
        state: r.state.name(),
        action: r.action.name(),
        in_city_range: r.in_city_range,
        tx_objects: r.tx_objects,
        full_objects: r.full_objects,
        min_observed_distance: j.min_observed,
        min_true_distance: j.min_true,
        pedestrians_in_range: r.pedestrians_in_range,
        city_state: names.get(r.city_state).map_or("?", String::as_str),
        city_action: r.city_action.name(),
        observed_violation: j.observed_violation,
        true_violation: j.true_violation,
        reward_vehicle: r.reward_vehicle,
        reward_city: r.reward_city,
        tx_bytes: r.tx_bytes,
        full_bytes: r.full_bytes,
        rx_objects: r.rx_objects,
        free_space_reports: r.free_space,
        lost_objects: r.lost_objects,
        body_distance: j.min_body_distance,
        close_pass: j.unavoidable.map(|_| j.close_pass),
        ttc: j.min_ttc,
        conflicts: j.unavoidable.map(|_| j.conflicts),
        lane: r.lane,
        unavoidable: j.true_unavoidable.map(|u| u.name()),
    }
}

/// One row of a trace: one step.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct TraceRow<'a> {
    /// Step index, from 0.
    pub step: u32,
    /// Seconds at the start of the step.
    pub time: f64,
    /// EV position when it decided (cells or metres along its path).
    pub position: f64,
    /// Distance moved this step (cells or metres per step).
    pub speed: f64,
    /// Vehicle state (S0–S3).
    pub state: &'a str,
    /// Vehicle action (idle, slow, fast).
    pub action: &'a str,
    /// The EV was inside the city's sensor range.
    pub in_city_range: bool,
    /// Objects the city sent.
    pub tx_objects: u32,
    /// Objects full transmission would have sent.
    pub full_objects: u32,
    /// Distance after the move to the nearest known pedestrian that was ahead (empty: none).
    pub min_observed_distance: Option<f64>,
    /// Same against every pedestrian (empty: none).
    pub min_true_distance: Option<f64>,
    /// Pedestrians inside the camera range (grid and SUMO; empty on the cell road).
    pub pedestrians_in_range: Option<u32>,
    /// City state.
    pub city_state: &'a str,
    /// City action (none, nearest, all).
    pub city_action: &'a str,
    /// A known pedestrian ended closer than D_min.
    pub observed_violation: bool,
    /// Any pedestrian ended closer than D_min.
    pub true_violation: bool,
    /// Vehicle reward of the step.
    pub reward_vehicle: f64,
    /// City reward of the step.
    pub reward_city: f64,
    /// Bytes of the city's message this step.
    pub tx_bytes: u32,
    /// Bytes of the message full transmission would send.
    pub full_bytes: u32,
    /// Objects the channel delivered to the EV this step (grid and SUMO; empty on the cell
    /// road).
    pub rx_objects: Option<u32>,
    /// Objects found lost this step: never to reach the EV (grid and SUMO).
    pub lost_objects: Option<u32>,
    /// Free-space reports the city sent (grid and SUMO with `city.free_space_reports`; empty on
    /// the cell road).
    pub free_space_reports: Option<u32>,
    /// Smallest distance between the EV's body and any person during the move (m; grid and
    /// SUMO; empty with nobody about).
    pub body_distance: Option<f64>,
    /// `body_distance` fell below `road.close_pass_distance` (grid and SUMO).
    pub close_pass: Option<bool>,
    /// Smallest time-to-collision with any person at the step's start (s; empty: no course
    /// converges).
    pub ttc: Option<f64>,
    /// Conflicts (encounters with TTC below `road.conflict_ttc`) that began this step.
    pub conflicts: Option<u32>,
    /// SUMO only (the column is absent from the other worlds' traces): the index of the EV's
    /// lane on its edge when it decided (SUMO's `_<index>` of the lane id); a lane change
    /// shows as a new index on the same road.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lane: Option<u32>,
    /// SUMO with `--vehicle-model` only: why a true violation was unavoidable
    /// (`standing_hit`, `unseen`, `unforeseen`; empty: none, or an avoidable one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unavoidable: Option<&'a str>,
}

/// What a group of runs (one policy at one density or demand) adds up to: one table row.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Aggregate {
    /// Policy name.
    pub policy: String,
    /// P_enter (None: SUMO rows).
    pub p_enter: Option<f64>,
    /// P_exit, where it has a meaning.
    pub p_exit: Option<f64>,
    /// Runs aggregated.
    pub runs: usize,
    /// Runs that arrived.
    pub arrived: usize,
    /// Mean travel time of the runs that arrived (seconds).
    pub travel_time: Option<f64>,
    /// Mean steps of the runs that arrived.
    pub travel_steps: Option<f64>,
    /// Steps over every run.
    pub steps: u64,
    /// Objects sent per step.
    pub tx_per_step: f64,
    /// Objects full transmission would send per step (over the same steps).
    pub full_per_step: f64,
    /// Objects sent.
    pub tx_objects: u64,
    /// Objects full transmission would have sent over the same steps.
    pub full_objects: u64,
    /// Bytes sent.
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent over the same steps.
    pub full_bytes: u64,
    /// Smallest observed distance over the runs.
    pub min_observed_distance: Option<f64>,
    /// Smallest true distance over the runs.
    pub min_true_distance: Option<f64>,
    /// Observed violations, summed.
    pub observed_violations: u64,
    /// True violations, summed.
    pub true_violations: u64,
    /// True violations while the EV was outside the cameras' range (frame worlds).
    pub true_violations_outside: Option<u64>,
    /// Kilometres driven (frame worlds).
    pub km: Option<f64>,
    /// Close passes (frame worlds).
    pub close_passes: Option<u64>,
    /// Conflicts (frame worlds).
    pub conflicts: Option<u64>,
    /// Smallest time-to-collision over the runs (s).
    pub min_ttc: Option<f64>,
    /// SUMO's EV–person collisions (SUMO rows).
    pub sumo_collisions: Option<u64>,
    /// Those in camera range.
    pub sumo_collisions_in_range: Option<u64>,
}

/// `a + b` where either is present.
fn add_option<T: std::ops::Add<Output = T> + Copy>(a: Option<T>, b: Option<T>) -> Option<T> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x + y),
        (x, None) => x,
        (None, y) => y,
    }
}

impl Aggregate {
    /// Adds one run.
    fn add(&mut self, r: &SummaryRow) {
        self.runs += 1;
        if let Some(t) = r.travel_time {
            self.arrived += 1;
            self.travel_time = add_option(self.travel_time, Some(t));
            self.travel_steps = add_option(self.travel_steps, Some(r.steps as f64));
        }
        self.steps += r.steps as u64;
        self.tx_objects += r.tx_objects;
        self.full_objects += r.full_objects;
        self.tx_bytes += r.tx_bytes;
        self.full_bytes += r.full_bytes;
        self.min_observed_distance =
            min_option(self.min_observed_distance, r.min_observed_distance);
        self.min_true_distance = min_option(self.min_true_distance, r.min_true_distance);
        self.observed_violations += r.observed_violations as u64;
        self.true_violations += r.true_violations as u64;
        let outside = r
            .true_violations_in_range
            .map(|i| (r.true_violations - i) as u64);
        self.true_violations_outside = add_option(self.true_violations_outside, outside);
        self.km = add_option(self.km, r.distance_m.map(|m| m / 1000.0));
        self.close_passes = add_option(self.close_passes, r.close_passes.map(u64::from));
        self.conflicts = add_option(self.conflicts, r.conflicts.map(u64::from));
        self.min_ttc = min_option(self.min_ttc, r.min_ttc);
        let sumo = |c: Option<u32>| c.map(u64::from);
        self.sumo_collisions = add_option(self.sumo_collisions, sumo(r.sumo_collisions));
        self.sumo_collisions_in_range = add_option(
            self.sumo_collisions_in_range,
            sumo(r.sumo_collisions_in_range),
        );
    }

    /// Turns the sums into means.
    fn finish(mut self) -> Aggregate {
        let arrived = self.arrived.max(1) as f64;
        self.travel_time = self.travel_time.map(|t| t / arrived);
        self.travel_steps = self.travel_steps.map(|t| t / arrived);
        let steps = self.steps.max(1) as f64;
        self.tx_per_step = self.tx_objects as f64 / steps;
        self.full_per_step = self.full_objects as f64 / steps;
        self
    }

    /// `count` per kilometre driven ("–" where either is unknown or nothing was driven).
    pub fn per_km(&self, count: Option<u64>) -> Option<f64> {
        match (count, self.km) {
            (Some(n), Some(km)) if km > 0.0 => Some(n as f64 / km),
            _ => None,
        }
    }
}

/// Groups keyed rows by key, in order of first appearance.
fn group<'a, K: PartialEq>(
    rows: impl IntoIterator<Item = (K, &'a SummaryRow)>,
) -> Vec<(K, Aggregate)> {
    let mut out: Vec<(K, Aggregate)> = Vec::new();
    for (k, r) in rows {
        let i = match out.iter().position(|(g, _)| *g == k) {
            Some(i) => i,
            None => {
                let a = Aggregate {
                    policy: r.policy.clone(),
                    p_enter: r.p_enter,
                    p_exit: r.p_exit,
                    ..Aggregate::default()
                };
                out.push((k, a));
                out.len() - 1
            }
        };
        out[i].1.add(r);
    }
    out.into_iter().map(|(k, a)| (k, a.finish())).collect()
}

/// Groups summary rows by (policy, p_enter, p_exit), in order of first appearance.
pub fn aggregate(rows: &[SummaryRow]) -> Vec<Aggregate> {
    group(
        rows.iter()
            .map(|r| ((r.policy.clone(), r.p_enter, r.p_exit), r)),
    )
    .into_iter()
    .map(|(_, a)| a)
    .collect()
}

/// `x` with one decimal, or `–`.
pub fn cell(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.1}")).unwrap_or_else(|| "–".into())
}

/// `x` with two decimals, or `–`.
pub fn cell2(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "–".into())
}

/// `part` as a percentage of `whole` ("–" if whole is 0).
pub fn percent(part: u64, whole: u64) -> String {
    if whole == 0 {
        return "–".into();
    }
    let p = 100.0 * part as f64 / whole as f64;
    if p < 10.0 {
        format!("{p:.2} %")
    } else {
        format!("{p:.1} %")
    }
}

/// The columns both tables share after the group's own: transmissions against full over the
/// same steps, distances and violations, and the severity measures per km.
const SHARED_HEADER: &str = "objects/step | full objects/step | objects vs full | bytes vs full | min true distance | observed violations | true violations (outside camera range) | km | true violations/km | close passes/km | conflicts/km | min TTC (s)";

fn shared_cells(a: &Aggregate) -> String {
    format!(
        "{:.3} | {:.3} | {} | {} | {} | {} | {} ({}) | {} | {} | {} | {} | {}",
        a.tx_per_step,
        a.full_per_step,
        percent(a.tx_objects, a.full_objects),
        percent(a.tx_bytes, a.full_bytes),
        cell(a.min_true_distance),
        a.observed_violations,
        a.true_violations,
        a.true_violations_outside
            .map_or_else(|| "–".into(), |n| n.to_string()),
        cell2(a.km),
        cell2(a.per_km(Some(a.true_violations))),
        cell2(a.per_km(a.close_passes)),
        cell2(a.per_km(a.conflicts)),
        cell(a.min_ttc),
    )
}

fn separator(columns: usize) -> String {
    format!("|{}\n", "---|".repeat(columns))
}

/// A markdown table of aggregates. Travel times are in steps on the cell road (rows with a
/// P_exit), in seconds elsewhere.
pub fn markdown_table(aggs: &[Aggregate]) -> String {
    let line = aggs.iter().any(|a| a.p_exit.is_some());
    let unit = if line { "steps" } else { "s" };
    let mut s = format!(
        "| policy | p_enter | p_exit | runs | arrived | mean travel time ({unit}) | {SHARED_HEADER} |\n"
    );
    s.push_str(&separator(6 + SHARED_HEADER.split('|').count()));
    let dash = |p: Option<f64>| p.map(|p| p.to_string()).unwrap_or_else(|| "–".into());
    for a in aggs {
        let time = if line { a.travel_steps } else { a.travel_time };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            a.policy,
            dash(a.p_enter),
            dash(a.p_exit),
            a.runs,
            a.arrived,
            cell(time),
            shared_cells(a),
        ));
    }
    s
}

/// Co-simulation rows grouped by (policy, demand label), in order of first appearance.
pub fn aggregate_labelled(rows: &[(String, SummaryRow)]) -> Vec<(String, Aggregate)> {
    group(
        rows.iter()
            .map(|(label, r)| ((r.policy.clone(), label.clone()), r)),
    )
    .into_iter()
    .map(|((_, label), a)| (label, a))
    .collect()
}

/// A markdown table of co-simulation runs, grouped by (policy, demand label) in order of
/// first appearance: means over seeds, sums of violations and SUMO collisions, rates per km.
pub fn sumo_markdown_table(rows: &[(String, SummaryRow)]) -> String {
    let groups = aggregate_labelled(rows);
    let mut s = format!(
        "| policy | demand | runs | arrived | mean travel time (s) | {SHARED_HEADER} | SUMO collisions (in camera range) | SUMO collisions/km |\n"
    );
    s.push_str(&separator(7 + SHARED_HEADER.split('|').count()));
    for (label, a) in groups {
        s.push_str(&format!(
            "| {} | {label} | {} | {} | {} | {} | {} ({}) | {} |\n",
            a.policy,
            a.runs,
            a.arrived,
            cell(a.travel_time),
            shared_cells(&a),
            a.sumo_collisions.unwrap_or(0),
            a.sumo_collisions_in_range.unwrap_or(0),
            cell2(a.per_km(a.sumo_collisions)),
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::PolicyKind;

    #[test]
    fn the_named_policies_are_the_baselines_then_the_standard_cities() {
        let names: Vec<&str> = PolicyKind::BASELINES
            .into_iter()
            .chain(PolicyKind::STANDARD)
            .map(PolicyKind::name)
            .collect();
        assert_eq!(names, PolicyKind::NAMED);
    }
}
