//! The `goalcom` binary: parses the command line and dispatches to `goalcom::cmd`.

use clap::{Parser, Subcommand, ValueEnum};
use goalcom::cmd;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "goalcom",
    version,
    about = "Goal-oriented communication for cooperative driving: a smart city and an ego vehicle learn to drive fast and safely while sending almost nothing"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Environments.
#[derive(Clone, Copy, ValueEnum)]
enum Env {
    /// The paper's 1D cell road (§3).
    Line,
    /// The paper's 2D semantic grid (§4).
    Grid,
}

#[derive(Subcommand)]
enum Command {
    /// Train the vehicle and city policies; writes DIR/policy.json and DIR/training.csv.
    Train {
        env: Env,
        /// Training runs (default: the config's, 1000).
        #[arg(long)]
        runs: Option<u32>,
        /// Seed of every random stream.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// TOML config (see `goalcom config show line`).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Evaluate a policy file against the baselines, or one baseline alone.
    Eval {
        env: Env,
        /// A policy.json, or one of optimal, full, silent.
        #[arg(long)]
        policy: String,
        /// Comma list of P_enter (default: line 0.01,0.05; grid 0.35,0.45).
        #[arg(long)]
        p_enter: Option<String>,
        /// Comma list of P_exit (line only; the grid has none).
        #[arg(long, default_value = "0.5")]
        p_exit: String,
        /// Seeds: A..B (inclusive) or a comma list.
        #[arg(long, default_value = "1..10")]
        seeds: String,
        /// TOML config, for baselines (a policy file carries its own).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Drive an ego vehicle in Eclipse SUMO with a grid-trained policy (or a baseline).
    /// Everything after `--` goes to SUMO unchanged.
    Sumo {
        /// The .sumocfg to run.
        #[arg(short = 'c', long = "config")]
        config: PathBuf,
        /// A grid policy.json, or one of optimal, full, silent (Table 1 vehicle), or one of the
        /// standard city baselines cpm, periodic (vehicle from --vehicle).
        #[arg(long, default_value = "optimal")]
        policy: String,
        /// With --policy cpm|periodic: the grid policy.json whose vehicle drives (default: the
        /// Table 1 rule).
        #[arg(long)]
        vehicle: Option<PathBuf>,
        /// The ego vehicle's id.
        #[arg(long, default_value = "ev")]
        ev: String,
        /// Route file(s) replacing the config's (shorthand for -- --route-files FILE).
        #[arg(long)]
        demand: Option<PathBuf>,
        /// SUMO's --seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// libsumo (in process) or traci (a sumo process on a free loopback port).
        #[arg(long, value_enum, default_value_t = BackendArg::Libsumo)]
        backend: BackendArg,
        /// Watch in sumo-gui (needs a display; implies --backend traci).
        #[arg(long)]
        gui: bool,
        /// Output directory.
        #[arg(long, default_value = "out/sumo")]
        out: PathBuf,
        /// City → EV message loss probability (overrides the policy config's channel.loss).
        #[arg(long)]
        loss: Option<f64>,
        /// City → EV latency in seconds (overrides the policy config's channel.latency_s).
        #[arg(long)]
        latency: Option<f64>,
        /// Let the city send free-space reports ("road clear until s") when it sees nobody
        /// ahead (overrides the policy config's city.free_space_reports).
        #[arg(long)]
        free_space: bool,
        /// A grid config (TOML, see `goalcom config show grid`) for baseline runs: message
        /// sizes, channel, free-space reports, cpm/periodic parameters.
        #[arg(long)]
        grid_config: Option<PathBuf>,
        /// Options for SUMO, after `--`.
        #[arg(last = true)]
        sumo_options: Vec<String>,
    },
    /// Draw the paper's figures (PNG) from the CSVs of `eval` or a SUMO run in DIR.
    Plot {
        /// Output directory of `goalcom eval` (or a parent of several, e.g. one per density).
        dir: PathBuf,
        /// Where the PNGs go (default: DIR/figures).
        #[arg(long)]
        out: Option<PathBuf>,
        /// City range A,B in position units (default: line 2000,7500; grid and SUMO 60,180).
        #[arg(long, num_args = 2, value_delimiter = ',')]
        range: Option<Vec<f64>>,
        /// D_min in position units (default: line 1; grid and SUMO 3).
        #[arg(long)]
        dmin: Option<f64>,
    },
    /// Run a plan: configs × demands × seeds × policies × SUMO options (or rates × seeds ×
    /// policies on the cell road and the grid), one worker process per run. DIR/results.csv
    /// gets one row per run as it finishes; running again skips the runs already ok.
    Batch {
        /// The plan (TOML). Without it, give --world and the axes as flags.
        #[arg(long, required_unless_present = "world")]
        plan: Option<PathBuf>,
        /// Output directory (results.csv, runs/).
        #[arg(long)]
        out: PathBuf,
        /// Concurrent worker processes (default: the number of cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Run only the K-th of N slices of the plan (runs with index % N == K-1).
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// List the runs (of the shard) and run nothing.
        #[arg(long)]
        dry_run: bool,
        /// Without --plan: sumo, line or grid.
        #[arg(long, conflicts_with = "plan")]
        world: Option<String>,
        /// Without --plan: comma list of .sumocfg files.
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        configs: Vec<String>,
        /// Without --plan: comma list of route files.
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        demands: Vec<String>,
        /// Without --plan: seeds, A..B (inclusive) or a comma list.
        #[arg(long, conflicts_with = "plan")]
        seeds: Option<String>,
        /// Without --plan: comma list of policies (optimal, full, silent, policy files).
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        policies: Vec<String>,
        /// Without --plan: comma list of P_enter (line, grid).
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        p_enter: Vec<f64>,
        /// Without --plan: comma list of P_exit (line).
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        p_exit: Vec<f64>,
        /// Without --plan: comma list of City → EV loss probabilities (sumo).
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        losses: Vec<f64>,
        /// Without --plan: comma list of City → EV latencies in seconds (sumo).
        #[arg(long, value_delimiter = ',', conflicts_with = "plan")]
        latencies: Vec<f64>,
        /// Without --plan: free-space reports, comma list of false/true (sumo).
        #[arg(long = "free-space", value_delimiter = ',', conflicts_with = "plan")]
        free_space_axis: Vec<bool>,
        /// Without --plan: grid policy file whose vehicle drives the cpm/periodic runs (sumo).
        #[arg(long, conflicts_with = "plan")]
        vehicle: Option<String>,
        /// Without --plan: one set of SUMO options, after `--`.
        #[arg(last = true, conflicts_with = "plan")]
        sumo_options: Vec<String>,
    },
    /// Combine the results.csv of shards of one plan into OUT/results.csv.
    Merge {
        /// Batch output directories (or results.csv files).
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Sweeps: the transmission-cost weight λ, or the channel's loss and latency.
    Sweep {
        #[command(subcommand)]
        what: SweepWhat,
    },
    /// Configuration.
    Config {
        #[command(subcommand)]
        action: ConfigAction,
    },
    /// Train, evaluate and report on the embedded defaults.
    Demo {
        /// Output directory.
        #[arg(long, default_value = "out/demo")]
        out: PathBuf,
    },
    /// Measure training speed (steps per second), lazy vs dense pedestrian sampling.
    Bench {
        env: BenchWorld,
        /// Runs with the lazy sampler (the whole protocol by default).
        #[arg(long, default_value_t = 1000)]
        runs: u32,
        /// Runs with the dense reference sampler.
        #[arg(long, default_value_t = 3)]
        dense_runs: u32,
        /// Seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// sumo: the .sumocfg to time (default: sumo/default/dense.sumocfg).
        #[arg(short = 'c', long = "config")]
        config: Option<PathBuf>,
        /// sumo: repetitions of each command (the median is reported).
        #[arg(long, default_value_t = 5)]
        reps: u32,
    },
}

/// What `bench` measures.
#[derive(Clone, Copy, ValueEnum)]
enum BenchWorld {
    /// Cell-road training: lazy vs dense pedestrian sampling.
    Line,
    /// Semantic-grid training.
    Grid,
    /// A whole co-simulation run vs bare `sumo -c` on the same config.
    Sumo,
}

/// How SUMO is driven.
#[derive(Clone, Copy, ValueEnum)]
enum BackendArg {
    /// libsumo in this process.
    Libsumo,
    /// traci and a separate sumo process.
    Traci,
}

#[derive(Subcommand)]
enum SweepWhat {
    /// The λ trade-off of eq. (1): per λ, train the pair with the city's per-object cost
    /// −λ·|per_object| (λ = 1: the paper's rewards), evaluate it, and write DIR/frontier.csv
    /// and DIR/frontier.png (travel time against objects sent per step, with the baselines).
    Lambda {
        /// grid or line.
        #[arg(long, default_value = "grid")]
        world: String,
        /// Comma list of λ ≥ 0.
        #[arg(long, default_value = "0,0.5,1,2,4,8")]
        values: String,
        /// Evaluation seeds: A..B (inclusive) or a comma list.
        #[arg(long, default_value = "1..5")]
        seeds: String,
        /// Seed of every training run.
        #[arg(long, default_value_t = 1)]
        train_seed: u64,
        /// Comma list of evaluation P_enter (default: line 0.01,0.05; grid 0.35,0.45).
        #[arg(long)]
        p_enter: Option<String>,
        /// Comma list of evaluation P_exit (line only; default 0.5).
        #[arg(long)]
        p_exit: Option<String>,
        /// Training runs per λ (default: the config's, 1000).
        #[arg(long)]
        runs: Option<u32>,
        /// TOML config of the world (see `goalcom config show grid`).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// The City → EV channel: evaluate a grid policy (and the optimal baseline) for each loss
    /// probability and latency; writes DIR/channel.csv.
    Channel {
        /// A grid policy.json.
        #[arg(long)]
        policy: PathBuf,
        /// Comma list of loss probabilities.
        #[arg(long, default_value = "0,0.1,0.3,0.5")]
        loss: String,
        /// Comma list of latencies (seconds).
        #[arg(long, default_value = "0,1,2")]
        latency: String,
        /// Comma list of P_enter.
        #[arg(long, default_value = "0.35,0.45")]
        p_enter: String,
        /// Seeds: A..B (inclusive) or a comma list.
        #[arg(long, default_value = "1..5")]
        seeds: String,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Subcommand)]
enum ConfigAction {
    /// Print the full default config (TOML) that --config accepts.
    Show { env: Env },
}

/// Writes to stdout; a closed pipe is not a failure.
fn print(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Train {
            env: Env::Grid,
            runs,
            seed,
            config,
            out,
        } => {
            let o = cmd::train::run_grid(config.as_deref(), runs, seed, &out)?;
            let greedy = o.policy.vehicle.greedy_pairs();
            print(&format!(
                "trained {} grid runs ({} steps) in {:.3} s; vehicle: {}; wrote {}\n",
                o.policy.runs,
                o.trained.steps,
                o.seconds,
                greedy.join(" "),
                out.join("policy.json").display()
            ))
        }
        Command::Train {
            env: Env::Line,
            runs,
            seed,
            config,
            out,
        } => {
            let o = cmd::train::run_line(config.as_deref(), runs, seed, &out)?;
            let greedy = o.policy.vehicle.greedy_pairs();
            print(&format!(
                "trained {} runs ({} steps) in {:.2} s; vehicle: {}; wrote {}\n",
                o.policy.runs,
                o.trained.steps,
                o.seconds,
                greedy.join(" "),
                out.join("policy.json").display()
            ))
        }
        Command::Eval {
            env,
            policy,
            p_enter,
            p_exit,
            seeds,
            config,
            out,
        } => {
            let a = cmd::eval::EvalArgs {
                policy: &policy,
                config: config.as_deref(),
                p_enter: p_enter.as_deref().unwrap_or(match env {
                    Env::Line => "0.01,0.05",
                    Env::Grid => "0.35,0.45",
                }),
                p_exit: &p_exit,
                seeds: &seeds,
                out: &out,
            };
            let rows = match env {
                Env::Line => cmd::eval::run_line(&a)?,
                Env::Grid => cmd::eval::run_grid(&a)?,
            };
            let table = goalcom::metrics::markdown_table(&goalcom::metrics::aggregate(&rows));
            print(&format!(
                "{table}wrote {}\n",
                out.join("summary.csv").display()
            ))
        }
        Command::Batch {
            plan,
            out,
            jobs,
            shard,
            dry_run,
            world,
            configs,
            demands,
            seeds,
            policies,
            p_enter,
            p_exit,
            losses,
            latencies,
            free_space_axis,
            vehicle,
            sumo_options,
        } => {
            let plan = match plan {
                Some(p) => cmd::batch::PlanSource::File(p),
                None => cmd::batch::PlanSource::Flags(Box::new(cmd::batch::FlagPlan {
                    world: world.as_deref().map(cmd::batch::world_flag).transpose()?,
                    configs,
                    demands,
                    seeds,
                    policies,
                    p_enter,
                    p_exit,
                    sumo_options,
                    losses,
                    latencies,
                    free_space: free_space_axis,
                    vehicle,
                })),
            };
            let o = cmd::batch::run(&cmd::batch::BatchArgs {
                plan,
                out: out.clone(),
                jobs,
                shard: shard.as_deref().map(str::parse).transpose()?,
                dry_run,
            })?;
            if dry_run {
                let mut s = String::new();
                for k in &o.listed {
                    s.push_str(k);
                    s.push('\n');
                }
                return print(&s);
            }
            print(&format!(
                "batch: plan {}: {} of {} runs in this shard ran in {:.1} s: {} ok, {} failed; {} were already ok; wrote {}\n",
                o.plan,
                o.ok + o.failed,
                o.in_shard,
                o.seconds,
                o.ok,
                o.failed,
                o.skipped,
                out.join("results.csv").display()
            ))?;
            if o.failed > 0 {
                anyhow::bail!(
                    "{} run(s) failed (status failed in {}; running the plan again retries them)",
                    o.failed,
                    out.join("results.csv").display()
                );
            }
            Ok(())
        }
        Command::Merge { dirs, out } => {
            let report = cmd::merge::run(&dirs, &out)?;
            print(&cmd::merge::summary(&report, dirs.len(), &out))
        }
        Command::Sweep {
            what:
                SweepWhat::Lambda {
                    world,
                    values,
                    seeds,
                    train_seed,
                    p_enter,
                    p_exit,
                    runs,
                    config,
                    out,
                },
        } => {
            let o = cmd::sweep::run_lambda(&cmd::sweep::SweepArgs {
                world: cmd::batch::world_flag(&world)?,
                values: &values,
                seeds: &seeds,
                train_seed,
                p_enter: p_enter.as_deref(),
                p_exit: p_exit.as_deref(),
                runs,
                config: config.as_deref(),
                out: &out,
            })?;
            print(&format!(
                "{}swept {} λ values in {:.1} s; wrote {} and {}\n",
                cmd::sweep::markdown(&o.rows),
                o.rows.iter().filter(|r| r.lambda.is_some()).count(),
                o.seconds,
                o.csv.display(),
                o.png.display()
            ))
        }
        Command::Config {
            action: ConfigAction::Show { env: Env::Line },
        } => print(&cmd::config::show_line()),
        Command::Config {
            action: ConfigAction::Show { env: Env::Grid },
        } => print(&cmd::config::show_grid()),
        Command::Sweep {
            what:
                SweepWhat::Channel {
                    policy,
                    loss,
                    latency,
                    p_enter,
                    seeds,
                    out,
                },
        } => {
            let rows = cmd::sweep_channel::run(&cmd::sweep_channel::SweepChannelArgs {
                policy: &policy,
                loss: &loss,
                latency: &latency,
                p_enter: &p_enter,
                seeds: &seeds,
                out: &out,
            })?;
            print(&format!(
                "{}wrote {}\n",
                cmd::sweep_channel::markdown_table(&rows),
                out.join("channel.csv").display()
            ))
        }
        Command::Demo { out } => {
            let report = cmd::demo::run(&out)?;
            print(&format!(
                "{report}\nwrote {}\n",
                out.join("REPORT.md").display()
            ))
        }
        Command::Plot {
            dir,
            out,
            range,
            dmin,
        } => {
            let written = cmd::plot::run_with(
                &dir,
                &cmd::plot::PlotOptions {
                    out,
                    range: range.map(|r| (r[0], r[1])),
                    d_min: dmin,
                },
            )?;
            let mut s = String::new();
            for p in &written {
                s.push_str(&format!("wrote {}\n", p.display()));
            }
            print(&s)
        }
        Command::Sumo {
            config,
            policy,
            vehicle,
            ev,
            demand,
            seed,
            backend,
            gui,
            out,
            loss,
            latency,
            free_space,
            grid_config,
            sumo_options,
        } => {
            let backend = match (backend, gui) {
                (BackendArg::Libsumo, false) => goalcom::sumo::bridge::Backend::Libsumo,
                (_, gui) => goalcom::sumo::bridge::Backend::Traci { gui },
            };
            let row = cmd::sumo::run(&cmd::sumo::SumoArgs {
                config,
                policy,
                vehicle,
                ev,
                demand,
                seed,
                backend,
                out: out.clone(),
                sumo_options,
                loss,
                latency,
                free_space,
                grid_config,
            })?;
            print(&format!(
                "{}: {} in {} steps, travel time {}, sent {} of {} objects ({} received), min true distance {}, SUMO collisions {} ({} in camera range); wrote {}\n",
                row.policy,
                if row.arrived { "arrived" } else { "did not arrive" },
                row.steps,
                row.travel_time.map(|t| format!("{t} s")).unwrap_or_else(|| "–".into()),
                row.tx_objects,
                row.full_objects,
                row.rx_objects.unwrap_or(0),
                row.min_true_distance.map(|d| format!("{d:.2} m")).unwrap_or_else(|| "–".into()),
                row.sumo_collisions.unwrap_or(0),
                row.sumo_collisions_in_range.unwrap_or(0),
                out.join("summary.csv").display()
            ))
        }
        Command::Bench {
            env: BenchWorld::Sumo,
            config,
            reps,
            ..
        } => {
            let config = config.unwrap_or_else(|| PathBuf::from("sumo/default/dense.sumocfg"));
            let b = cmd::bench::sumo(&config, reps)?;
            print(&format!(
                "{}: bare sumo {:.3} s, goalcom sumo (libsumo, policy optimal) {:.3} s, ratio {:.2} (medians of {} runs each, whole processes)\n",
                config.display(),
                b.bare,
                b.cosim,
                b.cosim / b.bare,
                reps
            ))
        }
        Command::Bench {
            env: BenchWorld::Grid,
            runs,
            seed,
            ..
        } => {
            let t = cmd::bench::grid(runs, seed)?;
            print(&format!(
                "grid: {} runs, {} steps in {:.3} s = {:.0} steps/s\n",
                t.runs,
                t.steps,
                t.seconds,
                t.rate()
            ))
        }
        Command::Bench {
            env: BenchWorld::Line,
            runs,
            dense_runs,
            seed,
            ..
        } => {
            let timings = cmd::bench::line(runs, dense_runs, seed)?;
            let mut s = String::new();
            for t in &timings {
                s.push_str(&format!(
                    "{:>5} sampler: {} runs, {} steps in {:.3} s = {:.0} steps/s\n",
                    t.sampler,
                    t.runs,
                    t.steps,
                    t.seconds,
                    t.rate()
                ));
            }
            if let [lazy, dense] = &timings[..] {
                s.push_str(&format!(
                    "lazy / dense speed ratio: {:.0}x\n",
                    lazy.rate() / dense.rate()
                ));
            }
            print(&s)
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("goalcom: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
