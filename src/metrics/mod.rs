//! What every environment reports: the policy kinds, trace rows and summary rows. The column
//! order of [`SummaryRow`] and [`TraceRow`] is a public contract (docs/outputs.md).

pub mod pool;

use crate::pipeline::{StepRecord, Totals};
use crate::protocol::Density;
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
        }
    }

    /// The standard city baselines (SUMO only).
    pub const STANDARD: [PolicyKind; 2] = [PolicyKind::Cpm, PolicyKind::Periodic];

    /// A baseline by name (never a standard city baseline: see [`PolicyKind::standard`]).
    pub fn baseline(name: &str) -> Option<PolicyKind> {
        Self::BASELINES.into_iter().find(|k| k.name() == name)
    }

    /// A standard city baseline (`cpm`, `periodic`) by name.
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
    /// learned, optimal, full, silent, cpm or periodic.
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
}

/// Mean over seeds of one policy at one density.
#[derive(Clone, Debug, PartialEq)]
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
    /// Objects sent per step.
    pub tx_per_step: f64,
    /// Objects full transmission would send per step.
    pub full_per_step: f64,
    /// Smallest observed distance over the runs.
    pub min_observed_distance: Option<f64>,
    /// Smallest true distance over the runs.
    pub min_true_distance: Option<f64>,
    /// Observed violations, summed.
    pub observed_violations: u64,
    /// True violations, summed.
    pub true_violations: u64,
}

/// The smaller of two optional values (a missing one does not count).
pub fn min_option<T: PartialOrd + Copy>(a: Option<T>, b: Option<T>) -> Option<T> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y < x { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// Groups summary rows by (policy, p_enter, p_exit), in order of first appearance.
pub fn aggregate(rows: &[SummaryRow]) -> Vec<Aggregate> {
    let mut out: Vec<(Aggregate, f64, u64)> = Vec::new();
    for r in rows {
        let i = match out.iter().position(|(a, _, _)| {
            a.policy == r.policy && a.p_enter == r.p_enter && a.p_exit == r.p_exit
        }) {
            Some(i) => i,
            None => {
                out.push((
                    Aggregate {
                        policy: r.policy.clone(),
                        p_enter: r.p_enter,
                        p_exit: r.p_exit,
                        runs: 0,
                        arrived: 0,
                        travel_time: None,
                        tx_per_step: 0.0,
                        full_per_step: 0.0,
                        min_observed_distance: None,
                        min_true_distance: None,
                        observed_violations: 0,
                        true_violations: 0,
                    },
                    0.0,
                    0,
                ));
                out.len() - 1
            }
        };
        let (a, time_sum, steps) = &mut out[i];
        a.runs += 1;
        if let Some(t) = r.travel_time {
            a.arrived += 1;
            *time_sum += t;
        }
        *steps += r.steps as u64;
        a.tx_per_step += r.tx_objects as f64;
        a.full_per_step += r.full_objects as f64;
        a.min_observed_distance = min_option(a.min_observed_distance, r.min_observed_distance);
        a.min_true_distance = min_option(a.min_true_distance, r.min_true_distance);
        a.observed_violations += r.observed_violations as u64;
        a.true_violations += r.true_violations as u64;
    }
    out.into_iter()
        .map(|(mut a, time_sum, steps)| {
            a.travel_time = (a.arrived > 0).then(|| time_sum / a.arrived as f64);
            a.tx_per_step /= steps.max(1) as f64;
            a.full_per_step /= steps.max(1) as f64;
            a
        })
        .collect()
}

fn cell(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.1}")).unwrap_or_else(|| "–".into())
}

/// A markdown table of aggregates.
pub fn markdown_table(aggs: &[Aggregate]) -> String {
    let mut s = String::from(
        "| policy | p_enter | p_exit | runs | arrived | mean travel time (s) | tx objects/step | full objects/step | min observed distance | min true distance | observed violations | true violations |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for a in aggs {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {:.3} | {:.3} | {} | {} | {} | {} |\n",
            a.policy,
            a.p_enter
                .map(|p| p.to_string())
                .unwrap_or_else(|| "–".into()),
            a.p_exit
                .map(|p| p.to_string())
                .unwrap_or_else(|| "–".into()),
            a.runs,
            a.arrived,
            cell(a.travel_time),
            a.tx_per_step,
            a.full_per_step,
            cell(a.min_observed_distance),
            cell(a.min_true_distance),
            a.observed_violations,
            a.true_violations
        ));
    }
    s
}

/// A markdown table of co-simulation runs, grouped by (policy, demand label) in order of
/// first appearance: means over seeds, sums of violations and SUMO collisions.
pub fn sumo_markdown_table(rows: &[(String, SummaryRow)]) -> String {
    let mut groups: Vec<(String, String, Vec<&SummaryRow>)> = Vec::new();
    for (label, r) in rows {
        match groups.iter_mut().find(|g| g.0 == r.policy && &g.1 == label) {
            Some(g) => g.2.push(r),
            None => groups.push((r.policy.clone(), label.clone(), vec![r])),
        }
    }
    let mut s = String::from(
        "| policy | demand | runs | arrived | mean travel time (s) | tx objects/step | full objects/step | min observed distance (m) | min true distance (m) | observed violations | true violations | SUMO collisions (in camera range) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (policy, label, rs) in groups {
        let arrived: Vec<f64> = rs.iter().filter_map(|r| r.travel_time).collect();
        let steps: u64 = rs.iter().map(|r| r.steps as u64).sum::<u64>().max(1);
        let tx: u64 = rs.iter().map(|r| r.tx_objects).sum();
        let full: u64 = rs.iter().map(|r| r.full_objects).sum();
        let min = |f: &dyn Fn(&SummaryRow) -> Option<f64>| {
            rs.iter().filter_map(|r| f(r)).reduce(f64::min)
        };
        s.push_str(&format!(
            "| {policy} | {label} | {} | {} | {} | {:.3} | {:.3} | {} | {} | {} | {} | {} ({}) |\n",
            rs.len(),
            arrived.len(),
            cell((!arrived.is_empty()).then(|| arrived.iter().sum::<f64>() / arrived.len() as f64)),
            tx as f64 / steps as f64,
            full as f64 / steps as f64,
            cell(min(&|r| r.min_observed_distance)),
            cell(min(&|r| r.min_true_distance)),
            rs.iter().map(|r| r.observed_violations).sum::<u32>(),
            rs.iter().map(|r| r.true_violations).sum::<u32>(),
            rs.iter().filter_map(|r| r.sumo_collisions).sum::<u32>(),
            rs.iter()
                .filter_map(|r| r.sumo_collisions_in_range)
                .sum::<u32>(),
        ));
    }
    s
}
