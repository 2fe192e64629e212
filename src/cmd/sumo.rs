//! `goalcom sumo`: runs a grid-trained policy (or a baseline) on an ego vehicle in Eclipse
//! SUMO and writes `summary.csv` and `trace_<policy>_<seed>_<label>_h<hash>.csv` ([`trace_name`]). With `--policy cpm` or
//! `periodic` the city is a standard baseline (`crate::agent::standard`, default parameters)
//! and the vehicle is the grid policy file of `--vehicle` (default: the Table 1 rule).

use crate::error::{check_probability, Error, Result};
use crate::grid::config::GridConfig;
use crate::metrics::{trace_row, PolicyKind, SummaryRow, SumoColumns, TraceRow};
use crate::pipeline::Rules;
use crate::policy::load_grid_policy;
use crate::protocol::pair_of;
use crate::request::option_value;
use crate::request::PythonObservation;
pub use crate::request::RunRequest;
use crate::sumo::bridge::{display_available, no_display, Backend};
use crate::sumo::callable::{is_callable, Callable, Observation, PyCity, PyVehicle};
use crate::sumo::cosim::{CosimRun, Setup};
use crate::sumo::perception::PERCEPTION_STREAM;
use crate::sumo::scenario::must_exist;
use crate::sumo::Runtime;
use std::path::{Path, PathBuf};

/// The SUMO command line: the config, the seed, collision checks on junctions (so SUMO reports
/// person–vehicle collisions), `--demand`, then the user's options unchanged.
pub fn sumo_command(a: &RunRequest) -> Vec<String> {
    sumo_command_with(a, &a.demand)
}

/// [`sumo_command`] with `routes` as the route files (none: the scenario's).
fn sumo_command_with(a: &RunRequest, routes: &[PathBuf]) -> Vec<String> {
    let mut args = a.scenario().sumo_args();
    let user = &a.sumo_options;
    if option_value(user, &["--seed"]).is_none() {
        args.extend(["--seed".to_string(), a.seed.to_string()]);
    }
    if option_value(user, &["--collision.check-junctions"]).is_none() {
        args.extend(["--collision.check-junctions".into(), "true".into()]);
    }
    // (`-- --route-files` is the user's own: a network's own routes are not given then)
    let user_routes = option_value(user, &["--route-files", "-r"]).is_some();
    if let Some(list) = a
        .scenario()
        .routes_for_sumo(routes)
        .filter(|_| !user_routes)
    {
        args.extend(["--route-files".into(), list]);
    }
    args.extend(user.iter().cloned());
    args
}

/// The route files to give SUMO (none: the config's). The EV's definition is checked (and, for
/// a demand without it, taken from the config's route files into `scratch`) before SUMO
/// starts; `-- --route-files` is the user's own business.
fn route_files(a: &RunRequest, demand: Vec<PathBuf>, scratch: &Path) -> Result<Vec<PathBuf>> {
    if option_value(&a.sumo_options, &["--route-files", "-r"]).is_some() {
        return Ok(demand);
    }
    let own = a.scenario().route_files();
    let routes = crate::sumo::demand::route_files(&own, &demand, a.ev(), scratch)?;
    Ok(if demand.is_empty() {
        Vec::new()
    } else {
        routes
    })
}

/// The environment variable that makes every `goalcom sumo` run (also inside `demo` and `batch`)
/// keep SUMO's own ground truth beside its trace ([`TRUTH_OUTPUTS`]): its collision output as
/// `<trace stem>.collisions.xml`, its trip info as `<trace stem>.tripinfo.xml` and its log
/// (every message, warning and error: the teleports) as `<trace stem>.sumo.log` (the test suite
/// checks every run against them; docs/sumo.md). Each is left out where the user's SUMO
/// options name that output themselves.
pub const COLLISION_OUTPUT_ENV: &str = "GOALCOM_SUMO_COLLISION_OUTPUT";

/// SUMO's outputs kept under [`COLLISION_OUTPUT_ENV`]: the option, the options of the same
/// output that the user may give instead, and the file's extension beside the trace (and its
/// name in the scratch folder).
const TRUTH_OUTPUTS: [(&str, &[&str], &str); 3] = [
    (
        "--collision-output",
        &["--collision-output"],
        "collisions.xml",
    ),
    (
        "--tripinfo-output",
        &["--tripinfo-output", "--tripinfo"],
        "tripinfo.xml",
    ),
    ("--log", &["--log", "-l", "--log-file"], "sumo.log"),
];

/// `args` with SUMO's ground-truth outputs ([`TRUTH_OUTPUTS`]) into `scratch` when
/// [`COLLISION_OUTPUT_ENV`] is set (they are moved beside the trace once the run has succeeded:
/// [`keep_collision_output`]).
fn with_collision_output(a: &RunRequest, mut args: Vec<String>, scratch: &Path) -> Vec<String> {
    let asked = std::env::var_os(COLLISION_OUTPUT_ENV).is_some_and(|v| !v.is_empty());
    if !asked {
        return args;
    }
    for (option, names, file) in TRUTH_OUTPUTS {
        if option_value(&a.sumo_options, names).is_none() {
            let file = scratch.join(file);
            args.extend([option.into(), file.to_string_lossy().into_owned()]);
        }
    }
    args
}

/// Copies SUMO's outputs of [`with_collision_output`] (those written) beside the trace.
fn keep_collision_output(a: &RunRequest, kind: PolicyKind, scratch: &Path) -> Result<()> {
    keep_collision_output_as(a, &trace_name(a, kind), scratch)
}

/// [`keep_collision_output`] beside the trace `trace`.
pub(super) fn keep_collision_output_as(a: &RunRequest, trace: &str, scratch: &Path) -> Result<()> {
    for (_, _, name) in TRUTH_OUTPUTS {
        let file = scratch.join(name);
        if !file.is_file() {
            continue;
        }
        let to = a.out.join(trace).with_extension(name);
        let mut from = std::fs::File::open(&file).map_err(|e| Error::io(&file, e))?;
        crate::io::write_atomic(&to, |w| std::io::copy(&mut from, w).map(drop))?;
    }
    Ok(())
}

/// Runs `goalcom sumo` as the command line asked: `--ev` resolved (with `--ev-type` alone, the
/// vehicle `ev` only where the route files define one), then the run; its report.
pub fn run_cli(mut a: RunRequest) -> Result<super::report::SumoReport> {
    if a.ev.is_none() && a.ev_type.is_some() {
        a.ev = Some(super::fleet::default_ev(&a.scenario(), &a.demand, true)?);
    }
    let summary = a.out.join("summary.csv");
    let (row, fleet) = run_report(&a)?;
    Ok(super::report::SumoReport {
        row,
        summary,
        fleet,
    })
}

/// Runs `goalcom sumo`; returns the summary row (also written to `out/summary.csv`; a fleet's
/// row for a fleet run).
pub fn run(a: &RunRequest) -> Result<SummaryRow> {
    run_report(a).map(|(row, _)| row)
}

/// [`run`], with the fleet report of a fleet run ([`super::fleet`]).
pub fn run_report(a: &RunRequest) -> Result<(SummaryRow, Option<String>)> {
    run_report_with(a, None)
}

/// The policies a run drives with (vehicle, city).
pub type DrivenPair = (
    Box<dyn crate::agent::learning::Policy + Send>,
    Box<dyn crate::pipeline::CityPolicy + Send>,
);

/// How another face (the Python package, `src/py/`) runs the CLI's run: in its own runtime,
/// with some of the policies its own, writing the CLI's files or not.
pub struct Face<'h> {
    /// The runtime to use (the host interpreter's libsumo).
    pub runtime: &'h Runtime,
    /// Replaces the policies `goalcom sumo` made for the vehicle of this id.
    pub swap: &'h mut dyn FnMut(&str, DrivenPair) -> Result<DrivenPair>,
    /// Write `summary.csv` and the traces into the request's `out`.
    pub write: bool,
    /// Set by the run: each vehicle's id, last step and whether it arrived.
    pub last: Vec<(String, Option<crate::pipeline::StepRecord>, bool)>,
}

/// [`run_report`] for another [`Face`] (None: the CLI's own).
pub fn run_report_with(
    a: &RunRequest,
    face: Option<&mut Face>,
) -> Result<(SummaryRow, Option<String>)> {
    let demand = check_inputs(a)?;
    let (kind, mut cfg, learned) = policy_and_config(a)?;
    overrides(a, &mut cfg)?;
    cfg.channel.validate(&cfg.message)?;
    let broadcast = cfg.city.delivery == crate::grid::config::Delivery::Broadcast;
    if kind == PolicyKind::Effective && is_fleet(a) && broadcast {
        return Err(Error::input(
            "--policy effective",
            "models one vehicle's receiver per city: use --delivery unicast",
        ));
    }
    if cfg.city.state == crate::grid::config::CityStateKind::Stale && is_fleet(a) {
        return Err(Error::input(
            "city.state = \"stale\"",
            "models one vehicle's receiver: a single vehicle only (no fleet)",
        ));
    }
    let rules = Rules::from(&cfg);
    let standard = Some((&cfg.standard, cfg.road.step_seconds));
    // A Python callable's city drives beside the vehicle a standard city would have.
    let made = match kind {
        PolicyKind::Python => PolicyKind::Cpm,
        kind => kind,
    };
    let (vehicle, city) = pair_of(made, &rules, learned.as_ref(), standard)?;
    let scratch =
        tempfile::tempdir().map_err(|e| Error::input("temporary folder", e.to_string()))?;
    let routes = if is_fleet(a) {
        super::fleet::route_files(a, demand, scratch.path())?
    } else {
        route_files(a, demand, scratch.path())?
    };
    let own;
    let runtime = match &face {
        Some(f) => f.runtime,
        None => {
            own = Runtime::locate_or_install()?;
            &own
        }
    };
    let setup = setup_of(a, &routes, scratch.path())?;
    if is_fleet(a) {
        let made = (kind, &rules, learned.as_ref());
        return fleet_report(a, made, (runtime, &setup, &cfg), face, scratch.path());
    }
    let write = face.as_ref().is_none_or(|f| f.write);
    let run = drive_single(a, (runtime, &setup, &cfg), (Box::new(vehicle), city), face)?;
    let row = summary(a, kind, &run);
    if !write {
        return Ok((row, None));
    }
    crate::io::ensure_dir(&a.out)?;
    write_run(a, kind, &run, &rules.city_states.names())?;
    keep_collision_output(a, kind, scratch.path())?;
    drop(scratch);
    write_summary(&a.out.join("summary.csv"), std::slice::from_ref(&row))?;
    Ok((row, None))
}

/// A fleet run, the CLI's or `face`'s (its policies in place of the ones made), and its report.
fn fleet_report(
    a: &RunRequest,
    (kind, rules, learned): (PolicyKind, &Rules, Option<&Pair>),
    (runtime, setup, cfg): (&Runtime, &Setup, &GridConfig),
    face: Option<&mut Face>,
    scratch: &Path,
) -> Result<(SummaryRow, Option<String>)> {
    let standard = Some((&cfg.standard, cfg.road.step_seconds));
    refuse_python_fleet(a)?;
    let fleet = super::fleet::fleet_of(a);
    let write = face.as_ref().is_none_or(|f| f.write);
    let run = match face {
        None => {
            let mut make = || pair_of(kind, rules, learned, standard);
            crate::sumo::fleet::run_fleet(runtime, setup, cfg, &fleet, &mut make)?
        }
        Some(face) => {
            let run = {
                let mut make = |id: &str| -> Result<DrivenPair> {
                    let (v, c) = pair_of(kind, rules, learned, standard)?;
                    (face.swap)(id, (Box::new(v), c))
                };
                crate::sumo::fleet::run_fleet_with(runtime, setup, cfg, &fleet, &mut make)?
            };
            face.last = run
                .vehicles
                .iter()
                .map(|v| {
                    (
                        v.id.clone(),
                        v.run.trace.last().copied(),
                        v.run.totals.arrived,
                    )
                })
                .collect();
            run
        }
    };
    if !write {
        return Ok((super::fleet::summaries(a, kind, &run).1, None));
    }
    let names = rules.city_states.names();
    super::fleet::write(a, kind, &run, &names, scratch)
}

/// The `--vehicle` of a request when it is a Python callable.
fn vehicle_callable(a: &RunRequest) -> Option<String> {
    let v = a.vehicle.as_ref()?.to_string_lossy().into_owned();
    is_callable(&v).then_some(v)
}

/// The rich observation of the request's Python callables (None: their state index).
fn python_observation(a: &RunRequest, cfg: &GridConfig) -> Option<Observation> {
    (a.python_observation == PythonObservation::Rich).then(|| Observation {
        slots: a.python_slots.unwrap_or(PYTHON_SLOTS),
        step_seconds: cfg.road.step_seconds,
    })
}

/// The rich observation's object slots without `--python-slots` (the environments' `slots=`
/// default).
pub const PYTHON_SLOTS: usize = 8;

/// `--python-observation rich` and `--python-slots` apply to a Python callable only, and
/// `--python-slots` to the rich observation only (1 … [`crate::rich::MAX_SLOTS`]).
fn check_python_observation(a: &RunRequest) -> Result<()> {
    let rich = a.python_observation == PythonObservation::Rich;
    let callable = is_callable(&a.policy) || vehicle_callable(a).is_some();
    if rich && !callable {
        return Err(Error::input(
            "--python-observation rich",
            "applies to --policy python:MODULE:FUNCTION or --vehicle python:MODULE:FUNCTION only",
        ));
    }
    match a.python_slots {
        Some(k) if !rich => Err(Error::input(
            format!("--python-slots {k}"),
            "applies to --python-observation rich only",
        )),
        Some(k) => crate::rich::check_slots("--python-slots", k),
        None => Ok(()),
    }
}

/// Fleets take no `python:MODULE:FUNCTION` policy yet.
fn refuse_python_fleet(a: &RunRequest) -> Result<()> {
    if is_callable(&a.policy) || vehicle_callable(a).is_some() {
        return Err(Error::input(
            "--ev",
            "a fleet takes no python:MODULE:FUNCTION policy yet",
        ));
    }
    Ok(())
}

/// The single EV's run with `pair`, its city or vehicle a Python callable where `--policy`
/// or `--vehicle` name one, then `face`'s swap; a callable's own error is the run's.
fn drive_single(
    a: &RunRequest,
    (runtime, setup, cfg): (&Runtime, &Setup, &GridConfig),
    pair: DrivenPair,
    mut face: Option<&mut Face>,
) -> Result<CosimRun> {
    let (mut vehicle, mut city) = pair;
    let rich = python_observation(a, cfg);
    if is_callable(&a.policy) {
        let callable = Callable::load("--policy", &a.policy, rich.is_some())?;
        city = Box::new(PyCity::new(callable, rich));
    }
    let mut failure = None;
    if let Some(v) = vehicle_callable(a) {
        let callable = Callable::load("--vehicle", &v, rich.is_some())?;
        let (py, slot) = PyVehicle::new(callable, rich);
        (vehicle, failure) = (Box::new(py), Some(slot));
    }
    if let Some(face) = face.as_deref_mut() {
        (vehicle, city) = (face.swap)(&setup.ev, (vehicle, city))?;
    }
    let run = crate::sumo::fleet::run_pair(runtime, setup, cfg, vehicle, city);
    let failed = failure.and_then(|f| f.lock().ok().and_then(|mut e| e.take()));
    let run = match failed {
        Some(e) => return Err(e),
        None => run?,
    };
    if let Some(face) = face {
        face.last = vec![(
            setup.ev.clone(),
            run.trace.last().copied(),
            run.totals.arrived,
        )];
    }
    Ok(run)
}

/// The grid config a request's run uses (`--policy`'s file or `--grid-config`, with the
/// overriding flags), checked as the run checks it.
pub fn grid_config_of(a: &RunRequest) -> Result<GridConfig> {
    let (_, mut cfg, _) = policy_and_config(a)?;
    overrides(a, &mut cfg)?;
    cfg.channel.validate(&cfg.message)?;
    Ok(cfg)
}

/// The files and flags checked before anything runs; returns the `--demand` files.
fn check_inputs(a: &RunRequest) -> Result<Vec<PathBuf>> {
    a.scenario().check()?;
    if is_fleet(a) {
        super::fleet::check_flags(a)?;
    }
    let demand = a.demand.clone();
    for d in &demand {
        must_exist("--demand", d)?;
    }
    if matches!(a.backend(), Backend::Traci { gui: true }) && !display_available() {
        return Err(no_display());
    }
    let beside_own_city = PolicyKind::standard(&a.policy).is_some() || is_callable(&a.policy);
    if let (Some(v), false) = (&a.vehicle, beside_own_city || vehicle_callable(a).is_some()) {
        return Err(Error::input(
            format!("--vehicle {}", v.display()),
            "applies to --policy cpm or periodic (or effective) only (a policy file carries its own vehicle)",
        ));
    }
    check_python_observation(a)?;
    // A folder the run could not write to fails now, not after the run.
    crate::io::check_writable(&a.out)?;
    Ok(demand)
}

/// A learned pair of policy tables (vehicle, city).
type Pair = (
    crate::agent::learning::TablePolicy,
    crate::agent::learning::TablePolicy,
);

/// The policy kind, the grid config the run uses and the learned pair (a policy file's, or
/// `--vehicle`'s for a standard city), from `--policy`, `--vehicle` and `--grid-config`.
fn policy_and_config(a: &RunRequest) -> Result<(PolicyKind, GridConfig, Option<Pair>)> {
    let own_config = || super::train::grid_config(a.grid_config.as_deref());
    let refuse_grid_config = |why: &str| match &a.grid_config {
        Some(c) => Err(Error::input(format!("--grid-config {}", c.display()), why)),
        None => Ok(()),
    };
    let python = is_callable(&a.policy).then_some(PolicyKind::Python);
    let vehicle_file = a.vehicle.as_ref().filter(|_| vehicle_callable(a).is_none());
    Ok(
        match (
            PolicyKind::baseline(&a.policy),
            PolicyKind::standard(&a.policy).or(python),
        ) {
            (Some(kind), _) => (kind, own_config()?, None),
            (None, Some(kind)) => match vehicle_file {
                Some(v) => {
                    refuse_grid_config("--vehicle's policy file carries its own config")?;
                    crate::policy::PolicyFile::check_arg("--vehicle", &v.to_string_lossy(), &[])?;
                    let (cfg, pair) = load_grid_policy(v)?;
                    (kind, cfg, Some(pair))
                }
                None => (kind, own_config()?, None),
            },
            (None, None) => {
                refuse_grid_config(
                    "a policy file carries its own config; give --grid-config only with a baseline",
                )?;
                crate::policy::PolicyFile::check_arg("--policy", &a.policy, &PolicyKind::NAMED)?;
                let (cfg, pair) = load_grid_policy(Path::new(&a.policy))?;
                (PolicyKind::Learned, cfg, Some(pair))
            }
        },
    )
}

/// The co-simulation's setup: SUMO's command line (with `routes` and, for the tests, the
/// collision output into `scratch`), the EV, the sensors and the seeds.
fn setup_of(a: &RunRequest, routes: &[PathBuf], scratch: &Path) -> Result<Setup> {
    Ok(Setup {
        sumo_args: with_collision_output(a, sumo_command_with(a, routes), scratch),
        backend: a.backend(),
        ev: a.ev().to_string(),
        sense_radius: 50.0,
        hazard_half_width: None,
        driving: a.driving.clone(),
        objects: a.objects,
        screenshot: a.screenshot().map(|(p, t)| {
            let p = std::path::absolute(&p).unwrap_or(p);
            (p.to_string_lossy().into_owned(), t)
        }),
        perception: a.perception.perception()?,
        perception_seed: crate::seed::derive(a.seed, &[PERCEPTION_STREAM]),
        channel_seed: crate::seed::derive(a.seed, &[crate::grid::world::CHANNEL_STREAM]),
    })
}

/// Writes a single-EV run's trace and, when asked, its objects log and misses beside it.
fn write_run(a: &RunRequest, kind: PolicyKind, run: &CosimRun, names: &[String]) -> Result<()> {
    let rows: Vec<TraceRow> = run.trace.iter().map(|s| trace_row(names, s)).collect();
    let trace = a.out.join(trace_name(a, kind));
    crate::io::write_csv(&trace, &rows)?;
    if let Some(log) = &run.objects {
        crate::objects::write_beside(&trace, log)?;
    }
    if a.misses {
        crate::io::write_csv(
            &crate::objects::beside(&trace, "misses", "csv"),
            &run.misses,
        )?;
    }
    Ok(())
}

/// The flags that override the config: `--loss`, `--latency`, `--free-space`, `--delivery`.
fn overrides(a: &RunRequest, cfg: &mut crate::grid::config::GridConfig) -> Result<()> {
    if let Some(p) = a.loss {
        check_probability("--loss", p)?;
        cfg.channel.loss = p;
    }
    if let Some(s) = a.latency {
        if !(s.is_finite() && s >= 0.0) {
            return Err(Error::input(
                "--latency",
                format!("{s} is not a delay of 0 s or more"),
            ));
        }
        cfg.channel.latency_s = s;
    }
    if a.free_space {
        cfg.city.free_space_reports = true;
    }
    if let Some(b) = a.bandwidth {
        cfg.channel.bandwidth_bytes_per_step = Some(b);
    }
    if a.tracking {
        cfg.receiver.tracking = true;
    }
    if let Some(d) = a.delivery {
        cfg.city.delivery = d;
    }
    if is_fleet(a) {
        super::fleet::check_config(cfg)?;
    }
    Ok(())
}

/// Is this a fleet run (several `--ev` ids, `--ev-type`, or `--fleet-size`, refused
/// without `--ev-type`)?
pub fn is_fleet(a: &RunRequest) -> bool {
    a.ev().contains(',') || a.ev_type.is_some() || a.fleet_size.is_some()
}

/// A file name part of `text`: ASCII letters, digits and `.`, everything else `-`.
fn name_part(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            'a'..='z' | 'A'..='Z' | '0'..='9' | '.' => c,
            _ => '-',
        })
        .collect()
}

/// The trace file name of a run: `trace_<policy>_<seed>_<label>_h<hash>.csv`. `label` is for
/// people (the scenario's folder and file stem, then the `--demand` files' stems, at most 40
/// characters); `hash` is the first 8 hex digits of FNV-1a 64 over everything that tells runs
/// apart ([`RunRequest::key_text`]: scenario, demand, the policy as given and every
/// non-default option), so two runs into one `--out` never share a trace unless they are the same run.
pub fn trace_name(a: &RunRequest, kind: PolicyKind) -> String {
    let stem = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().trim_end_matches(".rou").to_string())
            .unwrap_or_default()
    };
    let scenario = a.scenario();
    let scenario = scenario.path();
    let folder = scenario.parent().and_then(Path::file_name);
    let mut label: Vec<String> = folder
        .map(|f| name_part(&f.to_string_lossy()))
        .into_iter()
        .collect();
    label.push(name_part(stem(scenario).trim_end_matches(".net")));
    let mut label = label.join("-");
    for d in &a.demand {
        label.push('+');
        label.push_str(&name_part(&stem(d)));
    }
    let label: String = label.chars().take(40).collect();
    let hash = a.key_hash();
    format!(
        "trace_{}_{}_{label}_h{:08x}.csv",
        kind.name(),
        a.seed,
        hash >> 32
    )
}

/// Adds `row` to `path`'s summary: runs into one folder accumulate, one row per trace (policy,
/// seed, scenario, demand and options: [`trace_name`]); a rerun replaces its row. A file with other columns is replaced.
/// Runs started side by side into one folder each add their row: the file is rewritten under
/// an exclusive lock on `.summary.csv.lock` beside it ([`crate::lock`]).
pub(super) fn write_summary(path: &Path, rows: &[SummaryRow]) -> Result<()> {
    let Some(row) = rows.first() else {
        return Ok(());
    };
    let mut header = Vec::new();
    {
        let mut w = csv::Writer::from_writer(&mut header);
        w.serialize(row)
            .map_err(|e| Error::input("summary.csv", e.to_string()))?;
    }
    let header_line = String::from_utf8_lossy(&header)
        .lines()
        .next()
        .unwrap_or_default()
        .to_string();
    // Runs side by side into one folder: the read, the merge and the rename are one step
    // under the folder's summary lock, so no run renames its copy over another's row.
    let _lock = crate::lock::FileLock::wait_for(&crate::lock::beside(path))?;
    let mut kept: Vec<csv::StringRecord> = Vec::new();
    let reader = match csv::Reader::from_path(path) {
        Ok(r) => Some(r),
        Err(_) if !path.exists() => None,
        Err(e) => return Err(Error::input(path.display().to_string(), e.to_string())),
    };
    if let Some(mut r) = reader {
        let same_columns = r
            .headers()
            .map(|h| h.iter().collect::<Vec<_>>().join(",") == header_line)
            .unwrap_or(false);
        if same_columns {
            let h = r.headers().expect("read above").clone();
            let col = |n: &str| h.iter().position(|x| x == n);
            let key = [col("policy"), col("seed"), col("trace")];
            let mine: Vec<[String; 3]> = rows
                .iter()
                .map(|row| {
                    [
                        row.policy.clone(),
                        row.seed.to_string(),
                        row.trace.clone().unwrap_or_default(),
                    ]
                })
                .collect();
            for rec in r.records().flatten() {
                let same = mine.iter().any(|mine| {
                    key.iter()
                        .zip(mine)
                        .all(|(c, v)| c.and_then(|c| rec.get(c)) == Some(v.as_str()))
                });
                if !same {
                    kept.push(rec);
                }
            }
        }
    }
    crate::io::write_atomic(path, |w| {
        let mut csv = csv::WriterBuilder::new().has_headers(false).from_writer(w);
        csv.write_record(header_line.split(','))?;
        for rec in &kept {
            csv.write_record(rec)?;
        }
        for row in rows {
            csv.serialize(row).map_err(std::io::Error::other)?;
        }
        csv.flush()
    })
}

/// The summary row of a co-simulation run.
pub fn summary(a: &RunRequest, kind: PolicyKind, run: &CosimRun) -> SummaryRow {
    let mut row = SummaryRow::of_run(kind, a.seed, None, &run.totals, run.step_length);
    row.truncated = false; // SUMO's end time ends a run: `arrived` says whether the EV made it
    row.with_sumo(SumoColumns {
        scenario: a.scenario().path().to_string_lossy().into_owned(),
        demand: a.demand_name(),
        sumo_collisions: run.sumo_collisions,
        sumo_collisions_in_range: run.sumo_collisions_in_range,
        sumo_version: run.sumo_version.clone(),
        sumo_vehicle_collisions: run.sumo_vehicle_collisions,
        signal_violations: run.signal_violations,
        waiting_seconds: run.waiting_seconds,
        trace: trace_name(a, kind),
        teleports: run.teleports,
        end_reason: run.end_reason,
        longest_stand: run.longest_stand.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(config: &str) -> RunRequest {
        RunRequest::plain(config.into(), "optimal".into(), 3, "o".into())
    }

    #[test]
    fn trace_names_tell_every_run_apart_and_are_stable() {
        let base = args("sumo/city/normal.sumocfg");
        let name = trace_name(&base, PolicyKind::Optimal);
        // The hash is FNV-1a over the key text, the same on every machine and every build.
        let demand = base.scenario().route_value().unwrap();
        let key = format!("scenario=sumo/city/normal.sumocfg\ndemand={demand}\npolicy=optimal");
        assert_eq!(base.key_text(), key);
        let want = crate::batch::fnv1a64(key.as_bytes()) >> 32;
        assert_eq!(name, format!("trace_optimal_3_city-normal_h{want:08x}.csv"));
        let variants = [
            args("sumo/default/normal.sumocfg"),
            RunRequest {
                demand: vec!["a_b.rou.xml".into(), "c.rou.xml".into()],
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                loss: Some(0.2),
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                driving: crate::sumo::cosim::Driving {
                    signal_blind: true,
                    ..Default::default()
                },
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                tracking: true,
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                sumo_options: vec!["--step-length".into(), "0.5".into()],
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                seed: 4,
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                perception: crate::request::PerceptionFlags {
                    no_occlusion: true,
                    ..Default::default()
                },
                ..args("sumo/city/normal.sumocfg")
            },
            RunRequest {
                perception: crate::request::PerceptionFlags {
                    detect: Some(vec![1.0, 0.5]),
                    ..Default::default()
                },
                ..args("sumo/city/normal.sumocfg")
            },
        ];
        let mut names: Vec<String> = variants
            .iter()
            .map(|a| trace_name(a, PolicyKind::Optimal))
            .collect();
        assert!(names[0].starts_with("trace_optimal_3_default-normal_h"));
        assert!(names[1].contains("_city-normal+a-b+c_h"), "{}", names[1]);
        names.push(name.clone());
        names.push(trace_name(&base, PolicyKind::Full));
        let unique: std::collections::HashSet<&String> = names.iter().collect();
        assert_eq!(unique.len(), names.len(), "{names:?}");
        // Both backends give the same run, so the same name.
        let traci = RunRequest {
            backend: crate::request::BackendArg::Traci,
            ..args("sumo/city/normal.sumocfg")
        };
        assert_eq!(trace_name(&traci, PolicyKind::Optimal), name);
    }
}
