//! The flags of `train`, `eval`, `sumo`, `batch`, `merge` and `sweep` (clap), and each
//! command's `run`: it calls the command's entry point and returns its [`Report`]. The flags
//! of `demo`, `plot`, `bench` and `config` live beside their commands.
//!
//! Typed values throughout: worlds are [`WorldKind`] (`ValueEnum`), seeds are [`Seeds`], list
//! flags split on `,` (`value_delimiter`) into probabilities, delays or weights, each checked
//! as it is parsed. Entry points that still take list flags as text get the parsed values
//! printed back ([`joined`], `Seeds`'s `Display`), which parse to the same numbers.

use super::args::{self, joined, not_sumo, numbers, Delay, Probability, Seeds};
use super::report::{
    BatchReport, ChannelReport, EvalReport, LambdaReport, MergeSummary, Report, SumoReport,
    TrainReport,
};
use crate::error::{Error, Result};
use crate::world::WorldKind;
use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

/// One line for a clap error about a value (`--seeds: "3..1" is an empty range …`), as
/// goalcom prints its other errors; None for any other clap error (usage, help, version).
pub fn value_error(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let arg = match e.get(ContextKind::InvalidArg)? {
        ContextValue::String(s) => s.split(' ').next().unwrap_or(s).to_string(),
        _ => return None,
    };
    match e.kind() {
        ErrorKind::ValueValidation => {
            let source = std::error::Error::source(e)?.downcast_ref::<Error>()?;
            match source {
                Error::Input { problem, .. } => Some(format!("{arg}: {problem}")),
                other => Some(format!("{arg}: {other}")),
            }
        }
        ErrorKind::InvalidValue => {
            let value = match e.get(ContextKind::InvalidValue)? {
                ContextValue::String(v) => v.clone(),
                _ => return None,
            };
            match e.get(ContextKind::ValidValue)? {
                ContextValue::Strings(valid) if !valid.is_empty() => Some(format!(
                    "{arg}: {value:?} is not one of {}",
                    valid.join(", ")
                )),
                _ => None,
            }
        }
        _ => None,
    }
}

/// `goalcom train`.
#[derive(clap::Args)]
pub struct Train {
    /// line, grid or sumo.
    #[arg(value_enum)]
    pub world: WorldKind,
    /// Training runs (default: the config's, 1000).
    #[arg(long)]
    pub runs: Option<u32>,
    /// Seed of every random stream.
    #[arg(long, default_value_t = 1, value_parser = args::seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// TOML config (see `goalcom config show line`); with sumo: the .sumocfg to train in.
    #[arg(short = 'c', long)]
    pub config: Option<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// The flags of `train sumo`.
    #[command(flatten)]
    pub sumo: TrainSumo,
}

/// The flags of `goalcom train sumo` only.
#[derive(clap::Args, Clone, Debug)]
pub struct TrainSumo {
    /// sumo only: a grid config (TOML) for the rules and learners (default: the paper's).
    #[arg(long)]
    pub grid_config: Option<PathBuf>,
    /// sumo only: each run's pedestrian demand is SUMO's --scale drawn uniformly from LO,HI
    /// (0 < LO <= HI <= 1).
    #[arg(long, value_delimiter = ',', default_values_t = [0.4, 1.0])]
    pub scale: Vec<f64>,
    /// sumo only: how the sensors see.
    #[command(flatten)]
    pub perception: PerceptionFlags,
}

/// How the co-simulation's sensors see (`goalcom sumo` and `train sumo`).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct PerceptionFlags {
    /// Vehicles do not hide persons from the cameras and the onboard sensor (occlusion is on
    /// by default; it changes nothing where the EV is the only vehicle).
    #[arg(long)]
    pub no_occlusion: bool,
    /// Imperfect detection: the probability at 0 m and at the sensor's range, P0,PR
    /// (linear between; default 1,1: perfect).
    #[arg(long, value_delimiter = ',')]
    pub detect: Option<Vec<f64>>,
    /// Gaussian noise of every detection: position and velocity standard deviations,
    /// POS_M,VEL_MPS (default 0,0).
    #[arg(long, value_delimiter = ',')]
    pub noise: Option<Vec<f64>>,
}

impl PerceptionFlags {
    /// Were any of these flags given?
    fn given(&self) -> bool {
        self.no_occlusion || self.detect.is_some() || self.noise.is_some()
    }

    /// The perception they describe (checked: one line naming the flag).
    pub fn perception(&self) -> Result<crate::sumo::perception::Perception> {
        use crate::sumo::perception::{Detector, Perception};
        let pair = |flag: &str, v: &Option<Vec<f64>>, default: [f64; 2]| match v.as_deref() {
            None => Ok(default),
            Some(&[a, b]) => Ok([a, b]),
            Some(v) => Err(Error::input(flag, format!("{} values: give two", v.len()))),
        };
        let [p_near, p_far] = pair("--detect", &self.detect, [1.0, 1.0])?;
        let [pos_sigma, vel_sigma] = pair("--noise", &self.noise, [0.0, 0.0])?;
        let detector = Detector {
            p_near,
            p_far,
            pos_sigma,
            vel_sigma,
        };
        detector.check("--detect", "--noise")?;
        Ok(Perception {
            occlusion: !self.no_occlusion,
            detector,
        })
    }
}

impl Default for TrainSumo {
    fn default() -> Self {
        TrainSumo {
            grid_config: None,
            scale: vec![0.4, 1.0],
            perception: PerceptionFlags::default(),
        }
    }
}

impl Train {
    /// Trains in SUMO (`train sumo -c X.sumocfg`).
    fn sumo(&self) -> Result<super::train::Outcome> {
        let Some(cfg) = &self.config else {
            return Err(Error::input(
                "train sumo",
                "needs -c X.sumocfg, the scenario to train in (or train grid and run its policy.json with goalcom sumo)",
            ));
        };
        let &[lo, hi] = self.sumo.scale.as_slice() else {
            return Err(Error::input(
                "--scale",
                format!("{} values: give two, LO,HI", self.sumo.scale.len()),
            ));
        };
        super::train::run_sumo(&super::train::SumoTrainArgs {
            sumocfg: cfg,
            grid_config: self.sumo.grid_config.as_deref(),
            runs: self.runs,
            seed: self.seed,
            out: &self.out,
            scale: [lo, hi],
            perception: self.sumo.perception.perception()?,
        })
    }

    /// Trains and reports what was trained.
    pub fn run(self) -> Result<TrainReport> {
        let sumo_only = self.sumo.grid_config.is_some() || self.sumo.perception.given();
        if self.world != WorldKind::Sumo && sumo_only {
            return Err(Error::input(
                format!("train {}", self.world.name()),
                "--grid-config, --no-occlusion, --detect and --noise apply to train sumo only",
            ));
        }
        let (config, out) = (self.config.as_deref(), &self.out);
        let (file, steps, seconds) = match self.world {
            WorldKind::Sumo => {
                let o = self.sumo()?;
                (o.policy, o.trained.steps, o.seconds)
            }
            WorldKind::Line => {
                let o = super::train::run_line(config, self.runs, self.seed, out)?;
                (o.policy, o.trained.steps, o.seconds)
            }
            _ => {
                let o = super::train::run_grid(config, self.runs, self.seed, out)?;
                (o.policy, o.trained.steps, o.seconds)
            }
        };
        Ok(TrainReport {
            world: self.world,
            file,
            steps,
            seconds,
            policy: self.out.join("policy.json"),
        })
    }
}

/// `goalcom eval`.
#[derive(clap::Args)]
pub struct Eval {
    /// line or grid.
    #[arg(value_enum)]
    pub world: WorldKind,
    /// A policy.json, or one of optimal, full, silent.
    #[arg(long)]
    pub policy: String,
    /// Comma list of P_enter (default: line 0.01,0.05; grid 0.35,0.45).
    #[arg(long, value_delimiter = ',')]
    pub p_enter: Option<Vec<Probability>>,
    /// Comma list of P_exit (line only; the grid has none).
    #[arg(long, value_delimiter = ',', default_value = "0.5")]
    pub p_exit: Vec<Probability>,
    /// Seeds: A..B (inclusive) or a comma list.
    #[arg(long, default_value = "1..10", allow_hyphen_values = true)]
    pub seeds: Seeds,
    /// TOML config, for baselines (a policy file carries its own).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Also write each run's objects log, objects_<trace stem>.csv and .json, beside its
    /// trace (grid only; see docs/outputs.md).
    #[arg(long)]
    pub objects: bool,
}

impl Eval {
    /// Evaluates and reports the aggregate table.
    pub fn run(self) -> Result<EvalReport> {
        not_sumo(
            "eval",
            self.world,
            "evaluate in SUMO with `goalcom sumo` or `goalcom batch --world sumo`",
        )?;
        let p_enter = match (&self.p_enter, self.world) {
            (Some(p), _) => numbers(p),
            (None, WorldKind::Line) => vec![0.01, 0.05],
            (None, _) => vec![0.35, 0.45],
        };
        let a = super::eval::EvalArgs {
            policy: &self.policy,
            config: self.config.as_deref(),
            p_enter: &p_enter,
            p_exit: &numbers(&self.p_exit),
            seeds: self.seeds.list(),
            out: &self.out,
            objects: self.objects,
        };
        let rows = match self.world {
            WorldKind::Line => super::eval::run_line(&a)?,
            _ => super::eval::run_grid(&a)?,
        };
        Ok(EvalReport {
            rows,
            summary: self.out.join("summary.csv"),
        })
    }
}

/// How SUMO is driven.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum BackendArg {
    /// libsumo in this process.
    Libsumo,
    /// traci and a separate sumo process.
    Traci,
}

/// `--delivery`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum DeliveryArg {
    /// One message per vehicle.
    Unicast,
    /// One message per step for every vehicle in range.
    Broadcast,
}

/// `goalcom sumo`.
#[derive(clap::Args)]
pub struct Sumo {
    /// The .sumocfg to run.
    #[arg(short = 'c', long = "config")]
    pub config: PathBuf,
    /// A grid policy.json, or one of optimal, full, silent (Table 1 vehicle), or one of the
    /// standard city baselines cpm, periodic (vehicle from --vehicle).
    #[arg(long, default_value = "optimal")]
    pub policy: String,
    /// With --policy cpm|periodic: the grid policy.json whose vehicle drives (default: the
    /// Table 1 rule).
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// The ego vehicle's id; a comma list controls a fleet of those vehicles (each taken when
    /// it departs; one summary row and one trace per vehicle, and a fleet row).
    #[arg(long, default_value = "ev")]
    pub ev: String,
    /// Also control every vehicle of this vType whenever it departs (a fleet run, with the
    /// vehicles of --ev).
    #[arg(long, value_name = "TYPE")]
    pub ev_type: Option<String>,
    /// With --ev-type: control at most N vehicles, every one of --ev plus the first of the
    /// vType to depart; later ones stay uncontrolled SUMO traffic.
    #[arg(long, value_name = "N")]
    pub fleet_size: Option<usize>,
    /// How the city's messages reach a fleet: unicast (one per vehicle) or broadcast (one
    /// per step, priced once, for every vehicle in range); overrides city.delivery.
    #[arg(long, value_enum)]
    pub delivery: Option<DeliveryArg>,
    /// Route file(s) replacing the config's: a comma list or the flag repeated (shorthand for
    /// -- --route-files A,B). Without the EV in them, the EV of the config's route files drives.
    #[arg(long, value_delimiter = ',')]
    pub demand: Vec<PathBuf>,
    /// SUMO's --seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// libsumo (in process) or traci (a sumo process on a free loopback port).
    #[arg(long, value_enum, default_value_t = BackendArg::Libsumo)]
    pub backend: BackendArg,
    /// Watch in sumo-gui (needs a display; implies --backend traci).
    #[arg(long)]
    pub gui: bool,
    /// Output directory.
    #[arg(long, default_value = "out/sumo")]
    pub out: PathBuf,
    /// City → EV message loss probability (overrides the policy config's channel.loss).
    #[arg(long)]
    pub loss: Option<Probability>,
    /// City → EV latency in seconds (overrides the policy config's channel.latency_s).
    #[arg(long)]
    pub latency: Option<Delay>,
    /// Bytes the city may send per step (overrides channel.bandwidth_bytes_per_step); in a
    /// fleet run every message of the step shares it (docs/fleets.md).
    #[arg(long, value_name = "BYTES")]
    pub bandwidth: Option<u32>,
    /// Let the city send free-space reports ("road clear until s") when it sees nobody
    /// ahead (overrides the policy config's city.free_space_reports).
    #[arg(long)]
    pub free_space: bool,
    /// A grid config (TOML, see `goalcom config show grid`) for baseline runs: message
    /// sizes, channel, free-space reports, cpm/periodic parameters.
    #[arg(long)]
    pub grid_config: Option<PathBuf>,
    /// The EV ignores traffic signals (the paper's world); by default it stops at the stop
    /// line of a red or yellow light.
    #[arg(long)]
    pub signal_blind: bool,
    /// Also write the objects log, objects_<trace stem>.csv and .json, beside the trace
    /// (what the city saw, sent and the EV received, per step; see docs/outputs.md).
    #[arg(long)]
    pub objects: bool,
    /// With --gui: SUMO's own screenshot of the view (gui.screenshot) into this PNG at
    /// --screenshot-at.
    #[arg(long, requires_all = ["gui", "screenshot_at"])]
    pub screenshot: Option<PathBuf>,
    /// SUMO time (s) of --screenshot: the first step at or after it.
    #[arg(long, requires = "screenshot", value_name = "SECONDS")]
    pub screenshot_at: Option<Delay>,
    /// How the sensors see.
    #[command(flatten)]
    pub perception: PerceptionFlags,
    /// Also write misses_<trace stem>.csv beside the trace: each step's persons a sensor did not detect,
    /// which sensor and why (the vehicle that hid it).
    #[arg(long)]
    pub misses: bool,
    /// The vehicle keeps a track per received object between steps, predicted along its
    /// velocity and dropped after receiver.max_age_s (overrides the config's
    /// receiver.tracking; default: the paper's memoryless receiver).
    #[arg(long)]
    pub tracking: bool,
    /// Options for SUMO, after `--`.
    #[arg(last = true)]
    pub sumo_options: Vec<String>,
}

impl Sumo {
    /// Runs the co-simulation and reports its summary row.
    pub fn run(self) -> Result<SumoReport> {
        use crate::sumo::bridge::Backend;
        let backend = match (self.backend, self.gui) {
            (BackendArg::Libsumo, false) => Backend::Libsumo,
            (_, gui) => Backend::Traci { gui },
        };
        let summary = self.out.join("summary.csv");
        let (row, fleet) = super::sumo::run_report(&super::sumo::SumoArgs {
            config: self.config,
            policy: self.policy,
            vehicle: self.vehicle,
            ev: self.ev,
            ev_type: self.ev_type,
            fleet_size: self.fleet_size,
            delivery: self.delivery.map(|d| match d {
                DeliveryArg::Unicast => crate::grid::config::Delivery::Unicast,
                DeliveryArg::Broadcast => crate::grid::config::Delivery::Broadcast,
            }),
            demand: (!self.demand.is_empty()).then(|| {
                let list: Vec<String> = self
                    .demand
                    .iter()
                    .map(|d| d.to_string_lossy().into_owned())
                    .collect();
                PathBuf::from(list.join(","))
            }),
            seed: self.seed,
            backend,
            out: self.out,
            sumo_options: self.sumo_options,
            loss: self.loss.map(f64::from),
            latency: self.latency.map(f64::from),
            bandwidth: self.bandwidth,
            free_space: self.free_space,
            grid_config: self.grid_config,
            signal_blind: self.signal_blind,
            objects: self.objects,
            screenshot: self.screenshot.zip(self.screenshot_at.map(f64::from)),
            perception: self.perception.perception()?,
            misses: self.misses,
            tracking: self.tracking,
        })?;
        Ok(SumoReport {
            row,
            summary,
            fleet,
        })
    }
}

/// `goalcom batch`.
#[derive(clap::Args)]
pub struct Batch {
    /// The plan (TOML). Without it, give --world and the axes as flags.
    #[arg(long, required_unless_present = "world")]
    pub plan: Option<PathBuf>,
    /// Output directory (results.csv, runs/).
    #[arg(long)]
    pub out: PathBuf,
    /// Concurrent worker processes (default: the number of cores). Each runs many runs.
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Runs a worker process serves before a fresh one replaces it (default: no limit;
    /// 1 = one process per run).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub runs_per_worker: Option<u64>,
    /// Seconds a run may take before its worker is killed and the run recorded failed
    /// (default 3600; 0 = no limit).
    #[arg(long, value_name = "SECONDS", default_value = "3600")]
    pub run_timeout: super::args::Delay,
    /// Run only the K-th of N slices of the plan (runs with index % N == K-1).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<crate::batch::Shard>,
    /// List the runs (of the shard) and run nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// Exit at once, naming its pid, if another batch is running into --out (default: wait
    /// for it, saying so on stderr).
    #[arg(long)]
    pub no_wait: bool,
    /// Without --plan: sumo, line or grid.
    #[arg(long, value_enum, conflicts_with = "plan")]
    pub world: Option<WorldKind>,
    /// Without --plan: comma list of .sumocfg files.
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub configs: Vec<String>,
    /// Without --plan: comma list of route files.
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub demands: Vec<String>,
    /// Without --plan: seeds, A..B (inclusive) or a comma list.
    #[arg(long, conflicts_with = "plan", allow_hyphen_values = true)]
    pub seeds: Option<Seeds>,
    /// Without --plan: comma list of policies (optimal, full, silent, policy files).
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub policies: Vec<String>,
    /// Without --plan: comma list of P_enter (line, grid).
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub p_enter: Vec<Probability>,
    /// Without --plan: comma list of P_exit (line).
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub p_exit: Vec<Probability>,
    /// Without --plan: comma list of City → EV loss probabilities (sumo).
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub losses: Vec<Probability>,
    /// Without --plan: comma list of City → EV latencies in seconds (sumo).
    #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
    pub latencies: Vec<Delay>,
    /// Without --plan: free-space reports, comma list of false/true (sumo).
    #[arg(long = "free-space", value_delimiter = ',', conflicts_with = "plan")]
    pub free_space_axis: Vec<bool>,
    /// Without --plan: grid policy file whose vehicle drives the cpm/periodic runs (sumo).
    #[arg(long, conflicts_with = "plan")]
    pub vehicle: Option<String>,
    /// Without --plan: one set of SUMO options, after `--`.
    #[arg(last = true, conflicts_with = "plan")]
    pub sumo_options: Vec<String>,
}

impl Batch {
    /// Runs the plan and reports what ran (a failed run is the report's failure).
    pub fn run(self) -> Result<BatchReport> {
        use super::batch::{BatchArgs, FlagPlan, PlanSource};
        let plan = match self.plan {
            Some(p) => PlanSource::File(p),
            None => PlanSource::Flags(Box::new(FlagPlan {
                world: self.world,
                configs: self.configs,
                demands: self.demands,
                seeds: self.seeds.map(|s| s.to_string()),
                policies: self.policies,
                p_enter: numbers(&self.p_enter),
                p_exit: numbers(&self.p_exit),
                sumo_options: self.sumo_options,
                losses: numbers(&self.losses),
                latencies: numbers(&self.latencies),
                free_space: self.free_space_axis,
                vehicle: self.vehicle,
            })),
        };
        let outcome = super::batch::run(&BatchArgs {
            plan,
            out: self.out.clone(),
            jobs: self.jobs,
            shard: self.shard,
            dry_run: self.dry_run,
            no_wait: self.no_wait,
            runs_per_worker: self.runs_per_worker.map(|n| n as usize),
            run_timeout: Some(f64::from(self.run_timeout))
                .filter(|s| *s > 0.0)
                .map(std::time::Duration::from_secs_f64),
        })?;
        Ok(BatchReport {
            outcome,
            dry_run: self.dry_run,
            results: self.out.join("results.csv"),
        })
    }
}

/// `goalcom merge`.
#[derive(clap::Args)]
pub struct Merge {
    /// Batch output directories (or results.csv files).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

impl Merge {
    /// Merges and reports what was found.
    pub fn run(self) -> Result<MergeSummary> {
        let report = super::merge::run(&self.dirs, &self.out)?;
        Ok(MergeSummary {
            report,
            inputs: self.dirs.len(),
            out: self.out,
        })
    }
}

/// λ, the weight of the city's transmission cost: a finite number ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weight(pub f64);

impl FromStr for Weight {
    type Err = Error;

    fn from_str(s: &str) -> Result<Weight> {
        let one = super::sweep::lambdas(s)?;
        one.first()
            .map(|&l| Weight(l))
            .ok_or_else(|| Error::input("--values", format!("{s:?} is not a weight")))
    }
}

impl fmt::Display for Weight {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// `goalcom sweep …`.
#[derive(clap::Subcommand)]
pub enum Sweep {
    /// The λ trade-off of eq. (1): per λ, train the pair with the city's per-object cost
    /// −λ·|per_object| (λ = 1: the paper's rewards), evaluate it, and write DIR/frontier.csv
    /// and DIR/frontier.png (travel time against objects sent per step, with the baselines).
    Lambda(LambdaSweep),
    /// The City → EV channel: evaluate a grid policy (and the optimal baseline) for each loss
    /// probability and latency; writes DIR/channel.csv.
    Channel(ChannelSweep),
    /// Fleets: for fleet sizes, demands, scenarios, city policies and capacities of the city's
    /// channel, run `goalcom sumo` fleets; writes DIR/fleet.csv, supported.csv, fleet.md and
    /// fleet.png (channel load against fleet size, beside travel time and collisions).
    Fleet(FleetSweep),
}

impl Sweep {
    /// Runs the sweep.
    pub fn run(self) -> Result<Box<dyn Report>> {
        Ok(match self {
            Sweep::Lambda(a) => Box::new(a.run()?),
            Sweep::Channel(a) => Box::new(a.run()?),
            Sweep::Fleet(a) => Box::new(a.run()?),
        })
    }
}

/// `goalcom sweep lambda`.
#[derive(clap::Args)]
pub struct LambdaSweep {
    /// grid or line.
    #[arg(long, value_enum, default_value_t = WorldKind::Grid)]
    pub world: WorldKind,
    /// Comma list of λ ≥ 0.
    #[arg(long, value_delimiter = ',', default_value = "0,0.5,1,2,4,8")]
    pub values: Vec<Weight>,
    /// Evaluation seeds: A..B (inclusive) or a comma list.
    #[arg(long, default_value = "1..5", allow_hyphen_values = true)]
    pub seeds: Seeds,
    /// Seed of every training run.
    #[arg(long, default_value_t = 1, value_parser = args::seed, allow_hyphen_values = true)]
    pub train_seed: u64,
    /// Comma list of evaluation P_enter (default: line 0.01,0.05; grid 0.35,0.45).
    #[arg(long, value_delimiter = ',')]
    pub p_enter: Option<Vec<Probability>>,
    /// Comma list of evaluation P_exit (line only; default 0.5).
    #[arg(long, value_delimiter = ',')]
    pub p_exit: Option<Vec<Probability>>,
    /// Training runs per λ (default: the config's, 1000).
    #[arg(long)]
    pub runs: Option<u32>,
    /// TOML config of the world (see `goalcom config show grid`).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

impl LambdaSweep {
    /// Sweeps λ and reports the frontier.
    pub fn run(self) -> Result<LambdaReport> {
        let p_enter = self.p_enter.as_deref().map(joined);
        let p_exit = self.p_exit.as_deref().map(joined);
        let outcome = super::sweep::run_lambda(&super::sweep::SweepArgs {
            world: self.world,
            values: &joined(&self.values),
            seeds: &self.seeds.to_string(),
            train_seed: self.train_seed,
            p_enter: p_enter.as_deref(),
            p_exit: p_exit.as_deref(),
            runs: self.runs,
            config: self.config.as_deref(),
            out: &self.out,
        })?;
        Ok(LambdaReport(outcome))
    }
}

/// `goalcom sweep channel`.
#[derive(clap::Args)]
pub struct ChannelSweep {
    /// A grid policy.json.
    #[arg(long)]
    pub policy: PathBuf,
    /// Comma list of loss probabilities.
    #[arg(long, value_delimiter = ',', default_value = "0,0.1,0.3,0.5")]
    pub loss: Vec<Probability>,
    /// Comma list of latencies (seconds).
    #[arg(long, value_delimiter = ',', default_value = "0,1,2")]
    pub latency: Vec<Delay>,
    /// Comma list of P_enter.
    #[arg(long, value_delimiter = ',', default_value = "0.35,0.45")]
    pub p_enter: Vec<Probability>,
    /// Seeds: A..B (inclusive) or a comma list.
    #[arg(long, default_value = "1..5", allow_hyphen_values = true)]
    pub seeds: Seeds,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

impl ChannelSweep {
    /// Sweeps loss × latency and reports the table.
    pub fn run(self) -> Result<ChannelReport> {
        let rows = super::sweep_channel::run(&super::sweep_channel::SweepChannelArgs {
            policy: &self.policy,
            loss: &joined(&self.loss),
            latency: &joined(&self.latency),
            p_enter: &joined(&self.p_enter),
            seeds: &self.seeds.to_string(),
            out: &self.out,
        })?;
        Ok(ChannelReport {
            rows,
            csv: self.out.join("channel.csv"),
        })
    }
}

/// `goalcom sweep fleet`.
#[derive(clap::Args)]
pub struct FleetSweep {
    /// The grid policy.json of the learned policies (default: the demo's).
    #[arg(long, default_value = "out/demo/grid/train/policy.json")]
    pub policy: PathBuf,
    /// Comma list of scenario folders, each with fleet_<demand>.sumocfg and fleet.rou.xml.
    #[arg(long, value_delimiter = ',', default_value = "sumo/default,sumo/city")]
    pub scenarios: Vec<PathBuf>,
    /// Comma list of demands (fleet_<demand>.sumocfg).
    #[arg(long, value_delimiter = ',', default_value = "normal,dense")]
    pub demands: Vec<String>,
    /// Comma list of fleet sizes: size N controls ev and the first N - 1 vehicles of
    /// --fleet-type to depart.
    #[arg(long, value_delimiter = ',', default_value = "1,5,10,20")]
    pub sizes: Vec<usize>,
    /// Comma list of city policies.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "learned-unicast,learned-broadcast,cpm,periodic,full"
    )]
    pub policies: Vec<super::sweep_fleet::FleetPolicy>,
    /// Comma list of capacities of the city's channel (bytes per step, shared by every
    /// message of a step); uncapped runs are always added.
    #[arg(long, value_delimiter = ',', default_value = "100,500")]
    pub capacity: Vec<u32>,
    /// Seeds: A..B (inclusive) or a comma list.
    #[arg(long, default_value = "1..3", allow_hyphen_values = true)]
    pub seeds: Seeds,
    /// The fleet's vType.
    #[arg(long, default_value = "fleetType")]
    pub fleet_type: String,
    /// Runs at once (each a goalcom sumo process).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Output directory (runs/ is kept: a sweep run again resumes).
    #[arg(long)]
    pub out: PathBuf,
    /// Options for SUMO, after `--`, given to every run (e.g. -- --step-length 0.1).
    #[arg(last = true)]
    pub sumo_options: Vec<String>,
}

impl FleetSweep {
    /// Runs the sweep and reports its tables.
    pub fn run(self) -> Result<super::report::Text> {
        let outcome = super::sweep_fleet::run(&super::sweep_fleet::FleetSweepArgs {
            policy: self.policy,
            scenarios: self.scenarios,
            demands: self.demands,
            sizes: self.sizes,
            policies: self.policies,
            capacities: self.capacity,
            seeds: self.seeds.list().to_vec(),
            fleet_type: self.fleet_type,
            jobs: self.jobs,
            out: self.out,
            sumo_options: self.sumo_options,
        })?;
        let mut text = super::sweep_fleet::markdown_supported(&outcome.supported);
        for f in &outcome.files {
            text.push_str(&format!("wrote {}\n", f.display()));
        }
        Ok(super::report::Text(text))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser, Debug)]
    struct Flags {
        #[arg(long, allow_hyphen_values = true)]
        seeds: Option<Seeds>,
        #[arg(long, value_delimiter = ',')]
        p: Vec<Probability>,
        #[arg(long, value_enum)]
        world: Option<WorldKind>,
    }

    fn line(args: &[&str]) -> Option<String> {
        let e = Flags::try_parse_from([&["t"][..], args].concat()).unwrap_err();
        value_error(&e)
    }

    #[test]
    fn a_bad_value_is_one_line_naming_the_flag_and_the_parsers_problem() {
        for (flag, value, parsed) in [
            ("--seeds", "3..1", "3..1".parse::<Seeds>().err()),
            ("--seeds", "-1", "-1".parse::<Seeds>().err()),
            ("--p", "1.5", "1.5".parse::<Probability>().err()),
        ] {
            let Some(Error::Input { problem, .. }) = parsed else {
                panic!("{value} parsed")
            };
            assert_eq!(line(&[flag, value]), Some(format!("{flag}: {problem}")));
        }
        let world = line(&["--world", "road"]).unwrap();
        assert!(world.starts_with("--world: \"road\""), "{world}");
        for w in WorldKind::ALL {
            assert!(world.contains(w.name()), "{world}");
        }
    }

    #[test]
    fn other_usage_errors_are_clap_s() {
        assert_eq!(line(&["--seeds"]), None);
        assert_eq!(line(&["--nope"]), None);
    }
}
