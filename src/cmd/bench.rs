//! `goalcom bench line|grid|sumo|batch`: times the training protocol. Line: with the lazy
//! sampler and, over a few runs, with the dense reference sampler; prints steps per second and
//! the ratio. Grid: the grid's protocol. SUMO: a whole co-simulation process against bare SUMO
//! over the same simulated time (SUMO's `--end` = the time the co-simulation stopped at), with
//! the start-up and the per-step cost of each. Batch: `goalcom batch` of a plan against bare
//! `sumo` running the same simulations (same configs, seeds and end times) at the same
//! parallelism, and against one worker process per run.

use crate::error::{Error, Result};
use crate::protocol::{train, train_in};
use crate::request::RunRequest;
use crate::road::cells::{DenseCells, LazyCells};
use crate::road::config::LineConfig;
use crate::road::env::LineEnv;
use crate::road::world::LineWorld;
use crate::sumo::venv::{self, Search, Venv};
use std::fmt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// `goalcom bench`.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// line: cell-road training, lazy vs dense pedestrian sampling; grid: semantic-grid
    /// training; sumo: a whole co-simulation run vs bare `sumo -c` on the same config and
    /// simulated time; batch: `goalcom batch --plan` vs bare `sumo` on the same simulations.
    #[arg(value_enum)]
    pub world: BenchWhat,
    /// Runs with the lazy sampler (the whole protocol by default).
    #[arg(long, default_value_t = 1000)]
    pub runs: u32,
    /// Runs with the dense reference sampler.
    #[arg(long, default_value_t = 3)]
    pub dense_runs: u32,
    /// Seed.
    #[arg(long, default_value_t = 1, value_parser = super::args::seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// sumo: the .sumocfg to time (default: sumo/default/dense.sumocfg).
    #[arg(short = 'c', long = "config")]
    pub config: Option<PathBuf>,
    /// sumo, batch: repetitions of each command (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub reps: u32,
    /// batch: the plan to time (default: plans/bench.toml, 2 configs × 10 seeds × optimal).
    #[arg(long)]
    pub plan: Option<PathBuf>,
    /// batch: parallel jobs, for the batch and for bare sumo alike (default: the cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// sumo: control every vehicle of this vType too (a fleet run, as `goalcom sumo --ev-type`).
    #[arg(long)]
    pub ev_type: Option<String>,
    /// sumo: the 20-vehicle city fleet, `-c sumo/city/fleet_dense.sumocfg --ev-type fleetType`
    /// (unless -c or --ev-type say otherwise).
    #[arg(long)]
    pub fleet: bool,
    /// sumo: also print where the wall time of one run (in this process, profiled) goes:
    /// SUMO's step, the bridge's libsumo calls and Python, the crossings, goalcom's Rust.
    #[arg(long)]
    pub profile: bool,
}

/// What `goalcom bench` times.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BenchWhat {
    /// Cell-road training.
    Line,
    /// Semantic-grid training.
    Grid,
    /// One co-simulation process against bare SUMO.
    Sumo,
    /// A batch against bare SUMO on the same simulations.
    Batch,
}

impl BenchArgs {
    /// Times what `world` asks for.
    pub fn run(self) -> Result<BenchReport> {
        Ok(match self.world {
            BenchWhat::Line => BenchReport::Line(line(self.runs, self.dense_runs, self.seed)?),
            BenchWhat::Grid => BenchReport::Grid(grid(self.runs, self.seed)?),
            BenchWhat::Batch => {
                let plan = self
                    .plan
                    .unwrap_or_else(|| PathBuf::from("plans/bench.toml"));
                let jobs = self.jobs.unwrap_or_else(super::batch::default_jobs).max(1);
                BenchReport::Batch(super::bench_batch::batch(&plan, jobs, self.reps)?)
            }
            BenchWhat::Sumo => {
                let (default, ev_type) = match self.fleet {
                    true => (
                        "sumo/city/fleet_dense.sumocfg",
                        Some("fleetType".to_string()),
                    ),
                    false => ("sumo/default/dense.sumocfg", None),
                };
                let config = self.config.unwrap_or_else(|| PathBuf::from(default));
                let request = bench_request(&config, self.ev_type.or(ev_type));
                let timing = sumo(&request, self.reps)?;
                BenchReport::Sumo {
                    config,
                    timing,
                    reps: self.reps,
                    profile: self.profile,
                }
            }
        })
    }
}

/// What `bench` measured.
pub enum BenchReport {
    /// Lazy (and dense) cell-road training.
    Line(Vec<Timing>),
    /// Semantic-grid training.
    Grid(Timing),
    /// A batch against bare SUMO.
    Batch(super::bench_batch::BatchTiming),
    /// A co-simulation process against bare SUMO.
    Sumo {
        /// The `.sumocfg` timed.
        config: PathBuf,
        /// The medians.
        timing: SumoTiming,
        /// Repetitions of each.
        reps: u32,
        /// Print where the time of one run went (`--profile`).
        profile: bool,
    },
}

impl fmt::Display for BenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BenchReport::Line(timings) => {
                for t in timings {
                    writeln!(
                        f,
                        "{:>5} sampler: {} runs, {} steps in {:.3} s = {:.0} steps/s",
                        t.sampler,
                        t.runs,
                        t.steps,
                        t.seconds,
                        t.rate()
                    )?;
                }
                match &timings[..] {
                    [lazy, dense] => writeln!(
                        f,
                        "lazy / dense speed ratio: {:.0}x",
                        lazy.rate() / dense.rate()
                    ),
                    _ => Ok(()),
                }
            }
            BenchReport::Grid(t) => writeln!(
                f,
                "grid: {} runs, {} steps in {:.3} s = {:.0} steps/s",
                t.runs,
                t.steps,
                t.seconds,
                t.rate()
            ),
            BenchReport::Batch(b) => write!(f, "{b}"),
            BenchReport::Sumo {
                config,
                timing: b,
                reps,
                profile,
            } => {
                writeln!(
                    f,
                    "{}: {} simulated s ({} SUMO steps), medians of {reps} whole processes each",
                    config.display(),
                    b.simulated,
                    b.steps
                )?;
                for (who, t) in [("bare sumo", &b.bare), ("goalcom sumo", &b.cosim)] {
                    writeln!(
                        f,
                        "  {who:<13} {:.3} s: start-up {:.3} s + {:.3} ms/step",
                        t.full,
                        t.start,
                        t.per_step(b.steps) * 1e3
                    )?;
                }
                writeln!(
                    f,
                    "  ratio {:.2} (start-up {:.2}, per step {:.2})",
                    b.cosim.full / b.bare.full,
                    b.cosim.start / b.bare.start,
                    b.cosim.per_step(b.steps) / b.bare.per_step(b.steps)
                )?;
                writeln!(
                    f,
                    "  best of {reps}: bare sumo {:.3} s, goalcom sumo {:.3} s: ratio {:.2}",
                    b.best.0,
                    b.best.1,
                    b.best.1 / b.best.0
                )?;
                match profile {
                    true => write!(f, "\n{}", b.profile),
                    false => Ok(()),
                }
            }
        }
    }
}

impl super::report::Report for BenchReport {}

/// One timed training.
pub struct Timing {
    /// Sampler name.
    pub sampler: &'static str,
    /// Runs trained.
    pub runs: u32,
    /// Steps taken.
    pub steps: u64,
    /// Wall seconds.
    pub seconds: f64,
}

impl Timing {
    /// Steps per second.
    pub fn rate(&self) -> f64 {
        self.steps as f64 / self.seconds
    }
}

/// Times `runs` training runs with the lazy sampler and `dense_runs` with the dense one.
pub fn line(runs: u32, dense_runs: u32, seed: u64) -> Result<Vec<Timing>> {
    let mut cfg = LineConfig::default();
    let mut out = Vec::new();
    cfg.training.runs = runs;
    let t = Instant::now();
    let lazy = train_in(
        &cfg,
        seed,
        &mut LineWorld::new(LineEnv::new(&cfg.road, LazyCells::new()), false),
    )?;
    out.push(Timing {
        sampler: "lazy",
        runs,
        steps: lazy.steps,
        seconds: t.elapsed().as_secs_f64(),
    });
    if dense_runs > 0 {
        cfg.training.runs = dense_runs;
        let t = Instant::now();
        let dense = train_in(
            &cfg,
            seed,
            &mut LineWorld::new(LineEnv::new(&cfg.road, DenseCells::new()), false),
        )?;
        out.push(Timing {
            sampler: "dense",
            runs: dense_runs,
            steps: dense.steps,
            seconds: t.elapsed().as_secs_f64(),
        });
    }
    Ok(out)
}

/// Times `runs` runs of the semantic-grid training protocol.
pub fn grid(runs: u32, seed: u64) -> Result<Timing> {
    let mut cfg = crate::grid::config::GridConfig::default();
    cfg.training.runs = runs;
    let t = Instant::now();
    let trained = train(&cfg, seed)?;
    Ok(Timing {
        sampler: "grid",
        runs,
        steps: trained.steps,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// Medians of one program's whole-process wall times (seconds).
pub struct Phases {
    /// A run that stops after its first step: start-up, one step, close.
    pub start: f64,
    /// The whole run.
    pub full: f64,
}

impl Phases {
    /// Seconds per step beyond the start-up.
    pub fn per_step(&self, steps: u64) -> f64 {
        (self.full - self.start).max(0.0) / steps.max(1) as f64
    }
}

/// A co-simulation against bare SUMO over the same simulated time.
pub struct SumoTiming {
    /// Simulated seconds (the config's begin to the time the co-simulation stopped).
    pub simulated: f64,
    /// SUMO steps in that time.
    pub steps: u64,
    /// The venv's sumo executable: `sumo -c CFG --seed 1 --collision.check-junctions true
    /// --end T`.
    pub bare: Phases,
    /// `goalcom sumo -c CFG --policy optimal --seed 1` (with `--ev-type` for a fleet), its
    /// arguments a [`RunRequest`]'s ([`RunRequest::to_args`]).
    pub cosim: Phases,
    /// The fastest whole run of each (bare, goalcom; s).
    pub best: (f64, f64),
    /// Where the time of one co-simulation run went (run in this process, profiled).
    pub profile: super::bench_profile::Profiled,
}

/// The median (the upper one of an even count).
pub fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Wall seconds of `run`.
pub fn timed(run: impl FnOnce() -> Result<()>) -> Result<f64> {
    let t = Instant::now();
    run()?;
    Ok(t.elapsed().as_secs_f64())
}

/// Runs `cmd` (output discarded but for stderr); fails unless it succeeds, or unless it
/// fails with `allowed` on its stderr.
pub fn run_quiet(what: &str, cmd: &mut Command, allowed: Option<&str>) -> Result<()> {
    run_quiet_unless(what, cmd, allowed.as_slice())
}

/// [`run_quiet`], a failure with any of `allowed` on its stderr counting as a success.
pub fn run_quiet_unless(what: &str, cmd: &mut Command, allowed: &[&str]) -> Result<()> {
    let out = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .map_err(|e| Error::input(what, e.to_string()))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.success() || allowed.iter().any(|a| stderr.contains(a)) {
        return Ok(());
    }
    let last = stderr.lines().rfind(|l| !l.trim().is_empty()).unwrap_or("");
    Err(Error::input(
        what,
        format!("exited with {}: {last}", out.status),
    ))
}

/// A CSV file opened for reading, and the index of its column `name`.
fn csv_column(path: &Path, name: &str) -> Result<(csv::Reader<std::fs::File>, usize)> {
    let bad = |why: String| Error::input(path.display().to_string(), why);
    let mut r = csv::Reader::from_path(path).map_err(|e| bad(e.to_string()))?;
    let col = r
        .headers()
        .map_err(|e| bad(e.to_string()))?
        .iter()
        .position(|c| c == name)
        .ok_or_else(|| bad(format!("no {name} column")))?;
    Ok((r, col))
}

/// The trace of the (last) run in co-simulation output folder `dir`: the `trace` column of its
/// `summary.csv`.
pub fn summary_trace(dir: &Path) -> Result<PathBuf> {
    let path = dir.join("summary.csv");
    let (mut r, col) = csv_column(&path, "trace")?;
    let last = r.records().flatten().last();
    let name = last.as_ref().and_then(|rec| rec.get(col));
    name.map(|n| dir.join(n))
        .ok_or_else(|| Error::input(path.display().to_string(), "no rows"))
}

/// The simulated time a co-simulation trace ends at (the last step's time + one step) and the
/// step length.
pub fn trace_end(trace: &Path) -> Result<(f64, f64)> {
    let bad = |why: String| Error::input(trace.display().to_string(), why);
    let (mut r, col) = csv_column(trace, "time")?;
    let mut times = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let t: f64 = rec
            .get(col)
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| bad("a time that is not a number".into()))?;
        times.push(t);
    }
    match times[..] {
        [.., a, b] => Ok((b + (b - a), b - a)),
        [b] => Ok((b + 1.0, 1.0)),
        [] => Err(bad("no steps".into())),
    }
}

/// The run `bench sumo` times: `goalcom sumo -c CFG --policy optimal --seed 1` (with
/// `--ev-type TYPE`: a fleet) into a folder of its own.
pub fn bench_request(config: &Path, ev_type: Option<String>) -> RunRequest {
    let out = std::env::temp_dir().join(format!("goalcom-bench-{}", std::process::id()));
    let mut request = RunRequest::plain(config.to_path_buf(), "optimal".into(), 1, out);
    request.ev_type = ev_type;
    request
}

/// Times a whole co-simulation process (`request`) against bare `sumo -c` on the same config and
/// over the same simulated time, `reps` times each, alternating, so machine noise hits both
/// alike. The start-up of each is a run stopped after one step (`--end` = begin + one step; the
/// co-simulation then fails with "never appeared", as its EV departs later, and a fleet's flow
/// that begins later fails both).
pub fn sumo(request: &RunRequest, reps: u32) -> Result<SumoTiming> {
    let venv = venv::locate_or_install(&Search::from_env())?;
    let me = std::env::current_exe().map_err(|e| Error::io("goalcom executable", e))?;
    let out = request.out.clone();
    let config = request.config.as_deref().unwrap_or(Path::new(""));
    let cosim = |end: Option<f64>| {
        let mut r = request.clone();
        if let Some(end) = end {
            r.sumo_options = vec!["--end".into(), end.to_string()];
        }
        let mut c = Command::new(&me);
        c.arg("sumo").args(r.to_args());
        c
    };
    let bare = |end: f64| {
        let mut c = bare_sumo(&venv);
        c.arg("-c").arg(config);
        c.args(["--seed", "1", "--collision.check-junctions", "true"]);
        c.args(["--end", &end.to_string()]);
        c
    };
    // The profiled run in this process (also the warm-up) says where SUMO stopped: a fleet
    // with --ev-type steps on to SUMO's end after its last vehicle.
    let profile = super::bench_profile::profile_run(request)?;
    let begin = config_begin(config);
    let dt = crate::sumo::demand::config_option(config, "step-length")
        .and_then(|v| v.trim().parse::<f64>().ok())
        .unwrap_or(1.0);
    let steps = profile.steps.max(1);
    let end = begin + steps as f64 * dt;
    // A stop after one step: the EV departs later ("never appeared"), or a flow of the route
    // files begins later (SUMO refuses a flow that ends before its begin).
    let early = ["never appeared", "ends before its begin"];
    let mut t: [Vec<f64>; 4] = Default::default();
    for _ in 0..reps.max(1) {
        t[0].push(timed(|| {
            run_quiet_unless("bare sumo", &mut bare(begin + dt), &early)
        })?);
        t[1].push(timed(|| run_quiet("bare sumo", &mut bare(end), None))?);
        t[2].push(timed(|| {
            run_quiet_unless("goalcom sumo", &mut cosim(Some(begin + dt)), &early)
        })?);
        t[3].push(timed(|| run_quiet("goalcom sumo", &mut cosim(None), None))?);
    }
    let _ = std::fs::remove_dir_all(&out);
    let best = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let best = (best(&t[1]), best(&t[3]));
    let [a, b, c, d] = t.map(median);
    Ok(SumoTiming {
        simulated: end - begin,
        steps,
        bare: Phases { start: a, full: b },
        cosim: Phases { start: c, full: d },
        best,
        profile,
    })
}

/// Bare SUMO: the venv's `sumo` executable with its `SUMO_HOME` (what the launcher runs, without
/// the launcher's own Python start).
pub fn bare_sumo(venv: &Venv) -> Command {
    let mut c = Command::new(venv.sumo_executable());
    c.env("SUMO_HOME", venv.sumo_home());
    c
}

/// The `<begin value=…>` of a `.sumocfg` (0 if none).
pub fn config_begin(config: &Path) -> f64 {
    crate::sumo::demand::config_option(config, "begin")
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trace_ends_one_step_after_its_last_row() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("trace.csv");
        std::fs::write(&p, "step,time\n0,30.0\n1,30.5\n2,31.0\n").unwrap();
        assert_eq!(trace_end(&p).unwrap(), (31.5, 0.5));
        std::fs::write(&p, "step,time\n").unwrap();
        assert!(trace_end(&p).unwrap_err().to_string().contains("no steps"));
        let cfg = dir.path().join("a.sumocfg");
        std::fs::write(&cfg, "<time><begin value=\"12\"/></time>").unwrap();
        assert_eq!(config_begin(&cfg), 12.0);
        assert_eq!(config_begin(&dir.path().join("none")), 0.0);
    }
}
