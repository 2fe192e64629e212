//! `goalcom sumo`: runs a grid-trained policy (or a baseline) on an ego vehicle in Eclipse
//! SUMO and writes `summary.csv` and `trace_<policy>_<seed>.csv`. With `--policy cpm` or
//! `periodic` the city is a standard baseline (`crate::agent::standard`, default parameters)
//! and the vehicle is the grid policy file of `--vehicle` (default: the Table 1 rule).

use super::eval::load_grid_policy;
use crate::error::{check_probability, Error, Result};
use crate::metrics::{trace_row, PolicyKind, SummaryRow, SumoColumns, TraceRow};
use crate::pipeline::Rules;
use crate::protocol::pair_of;
use crate::sumo::bridge::{display_available, no_display, Backend};
use crate::sumo::cosim::{self, CosimRun, Setup};
use crate::sumo::perception::{Perception, PERCEPTION_STREAM};
use crate::sumo::Runtime;
use std::path::{Path, PathBuf};

/// Flags of `goalcom sumo`.
pub struct SumoArgs {
    /// The `.sumocfg`.
    pub config: PathBuf,
    /// A grid policy file, or a baseline name.
    pub policy: String,
    /// With `cpm`/`periodic`: the grid policy file whose vehicle drives (None: Table 1).
    pub vehicle: Option<PathBuf>,
    /// The EV's id.
    pub ev: String,
    /// Route files replacing the config's (a comma list, as SUMO's `--route-files`).
    pub demand: Option<PathBuf>,
    /// SUMO's `--seed`.
    pub seed: u64,
    /// How SUMO is driven.
    pub backend: Backend,
    /// Output directory.
    pub out: PathBuf,
    /// Options passed to SUMO unchanged.
    pub sumo_options: Vec<String>,
    /// Overrides the policy config's `channel.loss` (`--loss`).
    pub loss: Option<f64>,
    /// Overrides the policy config's `channel.latency_s` (`--latency`, seconds).
    pub latency: Option<f64>,
    /// Turns free-space reports on (`--free-space`).
    pub free_space: bool,
    /// A grid config (TOML) for runs without a policy file: baselines, and cpm/periodic
    /// without `--vehicle` (`--grid-config`).
    pub grid_config: Option<PathBuf>,
    /// The EV ignores traffic signals, as in the paper's world (`--signal-blind`).
    pub signal_blind: bool,
    /// How the sensors see (`--no-occlusion` turns occlusion off).
    pub perception: Perception,
    /// Write `misses_<policy>_<seed>.csv`: the hazards a sensor did not detect, and why
    /// (`--misses`).
    pub misses: bool,
}

/// A file the user named must exist.
fn must_exist(flag: &str, path: &Path) -> Result<()> {
    if !path.is_file() {
        return Err(Error::input(
            format!("{flag} {}", path.display()),
            "no such file",
        ));
    }
    Ok(())
}

/// The value of SUMO option `name` among `options` (`--name value` or `--name=value`).
fn option_value<'a>(options: &'a [String], names: &[&str]) -> Option<&'a str> {
    let mut it = options.iter();
    while let Some(o) = it.next() {
        for n in names {
            if o == n {
                return it.next().map(String::as_str);
            }
            if let Some(v) = o.strip_prefix(&format!("{n}=")) {
                return Some(v);
            }
        }
    }
    None
}

/// The files of `--demand` (a comma list).
pub fn demand_files(a: &SumoArgs) -> Vec<PathBuf> {
    a.demand
        .iter()
        .flat_map(|d| {
            d.to_string_lossy()
                .split(',')
                .filter(|f| !f.is_empty())
                .map(PathBuf::from)
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The SUMO command line: the config, the seed, collision checks on junctions (so SUMO reports
/// person–vehicle collisions), `--demand`, then the user's options unchanged.
pub fn sumo_command(a: &SumoArgs) -> Vec<String> {
    sumo_command_with(a, &demand_files(a))
}

/// [`sumo_command`] with `routes` as the route files (none: the config's).
fn sumo_command_with(a: &SumoArgs, routes: &[PathBuf]) -> Vec<String> {
    let mut args = vec!["-c".to_string(), a.config.to_string_lossy().into_owned()];
    let user = &a.sumo_options;
    if option_value(user, &["--seed"]).is_none() {
        args.extend(["--seed".to_string(), a.seed.to_string()]);
    }
    if option_value(user, &["--collision.check-junctions"]).is_none() {
        args.extend(["--collision.check-junctions".into(), "true".into()]);
    }
    if !routes.is_empty() {
        let list: Vec<String> = routes
            .iter()
            .map(|r| r.to_string_lossy().into_owned())
            .collect();
        args.extend(["--route-files".into(), list.join(",")]);
    }
    args.extend(user.iter().cloned());
    args
}

/// What the run used as demand, for the summary.
fn demand_name(a: &SumoArgs) -> String {
    if let Some(v) = option_value(&a.sumo_options, &["--route-files", "-r"]) {
        return v.to_string();
    }
    if let Some(d) = &a.demand {
        return d.to_string_lossy().into_owned();
    }
    // The config's own route files.
    crate::sumo::demand::config_route_value(&a.config).unwrap_or_default()
}

/// The route files to give SUMO (none: the config's). The EV's definition is checked (and, for
/// a demand without it, taken from the config's route files into `scratch`) before SUMO
/// starts; `-- --route-files` is the user's own business.
fn route_files(a: &SumoArgs, demand: Vec<PathBuf>, scratch: &Path) -> Result<Vec<PathBuf>> {
    if option_value(&a.sumo_options, &["--route-files", "-r"]).is_some() {
        return Ok(demand);
    }
    let routes = crate::sumo::demand::route_files(&a.config, &demand, &a.ev, scratch)?;
    Ok(if demand.is_empty() {
        Vec::new()
    } else {
        routes
    })
}

/// Runs `goalcom sumo`; returns the summary row (also written to `out/summary.csv`).
pub fn run(a: &SumoArgs) -> Result<SummaryRow> {
    must_exist("-c", &a.config)?;
    let demand = demand_files(a);
    for d in &demand {
        must_exist("--demand", d)?;
    }
    if matches!(a.backend, Backend::Traci { gui: true }) && !display_available() {
        return Err(no_display());
    }
    let standard = PolicyKind::standard(&a.policy);
    if let (Some(v), None) = (&a.vehicle, standard) {
        return Err(Error::input(
            format!("--vehicle {}", v.display()),
            "applies to --policy cpm or periodic only (a policy file carries its own vehicle)",
        ));
    }
    let own_config = || super::train::grid_config(a.grid_config.as_deref());
    let (kind, mut cfg, learned) = match (PolicyKind::baseline(&a.policy), standard) {
        (Some(kind), _) => (kind, own_config()?, None),
        (None, Some(kind)) => match &a.vehicle {
            Some(v) => {
                if let Some(c) = &a.grid_config {
                    return Err(Error::input(
                        format!("--grid-config {}", c.display()),
                        "--vehicle's policy file carries its own config",
                    ));
                }
                must_exist("--vehicle", v)?;
                let (cfg, pair) = load_grid_policy(v)?;
                (kind, cfg, Some(pair))
            }
            None => (kind, own_config()?, None),
        },
        (None, None) => {
            if let Some(c) = &a.grid_config {
                return Err(Error::input(
                    format!("--grid-config {}", c.display()),
                    "a policy file carries its own config; give --grid-config only with a baseline",
                ));
            }
            let (cfg, pair) = load_grid_policy(Path::new(&a.policy))?;
            (PolicyKind::Learned, cfg, Some(pair))
        }
    };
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
    cfg.channel.validate(&cfg.message)?;
    let rules = Rules::from(&cfg);
    let standard = Some((&cfg.standard, cfg.road.step_seconds));
    let (vehicle, mut city) = pair_of(kind, &rules, learned.as_ref(), standard)?;
    let scratch =
        tempfile::tempdir().map_err(|e| Error::input("temporary folder", e.to_string()))?;
    let routes = route_files(a, demand, scratch.path())?;
    let runtime = Runtime::locate_or_install()?;
    let setup = Setup {
        sumo_args: sumo_command_with(a, &routes),
        backend: a.backend,
        ev: a.ev.clone(),
        sense_radius: 50.0,
        hazard_half_width: None,
        signal_blind: a.signal_blind,
        perception: a.perception,
        perception_seed: crate::seed::derive(a.seed, &[PERCEPTION_STREAM]),
        channel_seed: crate::seed::derive(a.seed, &[crate::grid::world::CHANNEL_STREAM]),
    };
    let run = cosim::run(&runtime, &setup, &cfg, &vehicle, city.as_mut())?;
    drop(scratch);
    let row = summary(a, kind, &run);
    crate::io::ensure_dir(&a.out)?;
    let names = rules.city_states.names();
    let rows: Vec<TraceRow> = run.trace.iter().map(|s| trace_row(&names, s)).collect();
    crate::io::write_csv(
        &a.out.join(format!("trace_{}_{}.csv", kind.name(), a.seed)),
        &rows,
    )?;
    if a.misses {
        let name = format!("misses_{}_{}.csv", kind.name(), a.seed);
        crate::io::write_csv(&a.out.join(name), &run.misses)?;
    }
    write_summary(&a.out.join("summary.csv"), &row)?;
    Ok(row)
}

/// Adds `row` to `path`'s summary: runs into one folder accumulate, one row per (policy, seed,
/// scenario, demand); a rerun replaces its row. A file with other columns is replaced.
fn write_summary(path: &Path, row: &SummaryRow) -> Result<()> {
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
    let mut kept: Vec<csv::StringRecord> = Vec::new();
    if let Ok(mut r) = csv::Reader::from_path(path) {
        let same_columns = r
            .headers()
            .map(|h| h.iter().collect::<Vec<_>>().join(",") == header_line)
            .unwrap_or(false);
        if same_columns {
            let h = r.headers().expect("read above").clone();
            let col = |n: &str| h.iter().position(|x| x == n);
            let key = [col("policy"), col("seed"), col("scenario"), col("demand")];
            let mine = [
                row.policy.clone(),
                row.seed.to_string(),
                row.scenario.clone().unwrap_or_default(),
                row.demand.clone().unwrap_or_default(),
            ];
            for rec in r.records().flatten() {
                let same = key
                    .iter()
                    .zip(&mine)
                    .all(|(c, v)| c.and_then(|c| rec.get(c)) == Some(v.as_str()));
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
        csv.serialize(row).map_err(std::io::Error::other)?;
        csv.flush()
    })
}

/// The summary row of a co-simulation run.
pub fn summary(a: &SumoArgs, kind: PolicyKind, run: &CosimRun) -> SummaryRow {
    let mut row = SummaryRow::of_run(kind, a.seed, None, &run.totals, run.step_length);
    row.truncated = false; // SUMO's end time ends a run: `arrived` says whether the EV made it
    row.with_sumo(SumoColumns {
        scenario: a.config.to_string_lossy().into_owned(),
        demand: demand_name(a),
        sumo_collisions: run.sumo_collisions,
        sumo_collisions_in_range: run.sumo_collisions_in_range,
        sumo_version: run.sumo_version.clone(),
        sumo_vehicle_collisions: run.sumo_vehicle_collisions,
        signal_violations: run.signal_violations,
        waiting_seconds: run.waiting_seconds,
    })
}
