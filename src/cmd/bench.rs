//! `goalcom bench line|grid|sumo`: times the training protocol. Line: with the lazy sampler
//! and, over a few runs, with the dense reference sampler; prints steps per second and the
//! ratio. Grid: the grid's protocol. SUMO: a whole co-simulation process against bare SUMO.

use crate::error::Result;
use crate::protocol::{train, train_in};
use crate::road::cells::{DenseCells, LazyCells};
use crate::road::config::LineConfig;
use crate::road::env::LineEnv;
use crate::road::world::LineWorld;
use crate::world::WorldKind;
use std::fmt;
use std::path::PathBuf;
use std::time::Instant;

/// `goalcom bench`.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// line: cell-road training, lazy vs dense pedestrian sampling; grid: semantic-grid
    /// training; sumo: a whole co-simulation run vs bare `sumo -c` on the same config.
    #[arg(value_enum)]
    pub world: WorldKind,
    /// Runs with the lazy sampler (the whole protocol by default).
    #[arg(long, default_value_t = 1000)]
    pub runs: u32,
    /// Runs with the dense reference sampler.
    #[arg(long, default_value_t = 3)]
    pub dense_runs: u32,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// sumo: the .sumocfg to time (default: sumo/default/dense.sumocfg).
    #[arg(short = 'c', long = "config")]
    pub config: Option<PathBuf>,
    /// sumo: repetitions of each command (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub reps: u32,
}

impl BenchArgs {
    /// Times what `world` asks for.
    pub fn run(self) -> Result<BenchReport> {
        Ok(match self.world {
            WorldKind::Line => BenchReport::Line(line(self.runs, self.dense_runs, self.seed)?),
            WorldKind::Grid => BenchReport::Grid(grid(self.runs, self.seed)?),
            WorldKind::Sumo => {
                let config = self
                    .config
                    .unwrap_or_else(|| PathBuf::from("sumo/default/dense.sumocfg"));
                let timing = sumo(&config, self.reps)?;
                BenchReport::Sumo {
                    config,
                    timing,
                    reps: self.reps,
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
    /// A co-simulation process against bare SUMO.
    Sumo {
        /// The `.sumocfg` timed.
        config: PathBuf,
        /// The medians.
        timing: SumoTiming,
        /// Repetitions of each.
        reps: u32,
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
            BenchReport::Sumo {
                config,
                timing: b,
                reps,
            } => writeln!(
                f,
                "{}: bare sumo {:.3} s, goalcom sumo (libsumo, policy optimal) {:.3} s, ratio {:.2} (medians of {} runs each, whole processes)",
                config.display(),
                b.bare,
                b.cosim,
                b.cosim / b.bare,
                reps
            ),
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

/// Medians of whole-process wall times (seconds).
pub struct SumoTiming {
    /// `<venv>/bin/sumo -c CFG --seed 1`.
    pub bare: f64,
    /// `goalcom sumo -c CFG --policy optimal --seed 1`.
    pub cosim: f64,
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn timed(run: impl FnOnce() -> Result<()>) -> Result<f64> {
    let t = Instant::now();
    run()?;
    Ok(t.elapsed().as_secs_f64())
}

fn status(what: &str, s: std::io::Result<std::process::ExitStatus>) -> Result<()> {
    match s {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(crate::error::Error::input(what, format!("exited with {s}"))),
        Err(e) => Err(crate::error::Error::input(what, e.to_string())),
    }
}

/// Times a whole co-simulation process against bare `sumo -c` on the same config, `reps`
/// times each, alternating, so machine noise hits both alike.
pub fn sumo(config: &std::path::Path, reps: u32) -> Result<SumoTiming> {
    use std::process::{Command, Stdio};
    let runtime = crate::sumo::Runtime::locate_or_install()?;
    let sumo = runtime.sumo_binary();
    let me =
        std::env::current_exe().map_err(|e| crate::error::Error::io("goalcom executable", e))?;
    let out = std::env::temp_dir().join(format!("goalcom-bench-{}", std::process::id()));
    let (mut bare, mut cosim) = (Vec::new(), Vec::new());
    for _ in 0..reps.max(1) {
        bare.push(timed(|| {
            status(
                "bare sumo",
                Command::new(&sumo)
                    .args([
                        "-c".as_ref(),
                        config.as_os_str(),
                        "--seed".as_ref(),
                        "1".as_ref(),
                    ])
                    .stdout(Stdio::null())
                    .status(),
            )
        })?);
        cosim.push(timed(|| {
            status(
                "goalcom sumo",
                Command::new(&me)
                    .args([
                        "sumo".as_ref(),
                        "-c".as_ref(),
                        config.as_os_str(),
                        "--policy".as_ref(),
                        "optimal".as_ref(),
                        "--out".as_ref(),
                        out.as_os_str(),
                    ])
                    .stdout(Stdio::null())
                    .status(),
            )
        })?);
    }
    let _ = std::fs::remove_dir_all(&out);
    Ok(SumoTiming {
        bare: median(bare),
        cosim: median(cosim),
    })
}
