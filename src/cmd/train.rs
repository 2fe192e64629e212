//! `goalcom train line|grid`: trains the vehicle and the city, writes `policy.json` and
//! `training.csv`. One generic [`run`] for every learning world.

use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::policy::PolicyFile;
use crate::protocol::{train, Learnable, Trained};
use crate::road::config::LineConfig;
use std::path::Path;

/// What was trained, for the caller to report.
pub struct Outcome {
    /// The trained learners and per-run rows.
    pub trained: Trained,
    /// The policy file written.
    pub policy: PolicyFile,
    /// Wall seconds of training.
    pub seconds: f64,
}

/// A world's config: from the TOML file `path` if given, else the paper's defaults.
pub fn config<C: Learnable>(path: Option<&Path>) -> Result<C> {
    match path {
        Some(p) => C::from_toml(
            &crate::io::read_text(p)?,
            &format!("config {}", p.display()),
        ),
        None => Ok(C::default()),
    }
}

/// The semantic-grid config: from `path` if given, else the paper's defaults.
pub fn grid_config(path: Option<&Path>) -> Result<GridConfig> {
    config(path)
}

/// Trains with `cfg` (`--runs` overriding its run count) and writes `out/policy.json` and
/// `out/training.csv`.
pub fn run_with<C: Learnable>(
    mut cfg: C,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<Outcome> {
    match runs {
        Some(0) => return Err(Error::input("--runs", "0 runs: need at least 1")),
        Some(r) => cfg.set_runs(r),
        None => {}
    }
    cfg.validate()?;
    let start = std::time::Instant::now();
    let trained = train(&cfg, seed)?;
    let seconds = start.elapsed().as_secs_f64();
    crate::io::ensure_dir(out)?;
    let policy = PolicyFile::trained(&cfg, seed, &trained)?;
    crate::io::write_csv(&out.join("training.csv"), &trained.rows)?;
    policy.save(&out.join("policy.json"))?;
    Ok(Outcome {
        trained,
        policy,
        seconds,
    })
}

/// Trains in world `C` with the config file `config` (or the defaults).
pub fn run<C: Learnable>(
    config_path: Option<&Path>,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<Outcome> {
    run_with(config::<C>(config_path)?, runs, seed, out)
}

/// Trains on the cell road.
pub fn run_line(
    config: Option<&Path>,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<Outcome> {
    run::<LineConfig>(config, runs, seed, out)
}

/// Trains on the semantic grid.
pub fn run_grid(
    config: Option<&Path>,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<Outcome> {
    run::<GridConfig>(config, runs, seed, out)
}

/// What `goalcom train sumo` is given.
pub struct SumoTrainArgs<'a> {
    /// The `.sumocfg` (`-c`).
    pub sumocfg: &'a Path,
    /// A grid config (TOML) for the rules and learners (`--grid-config`; default the paper's).
    pub grid_config: Option<&'a Path>,
    /// Training runs (default: the grid config's, 1000).
    pub runs: Option<u32>,
    /// Seed of every stream.
    pub seed: u64,
    /// Output directory.
    pub out: &'a Path,
    /// The range of SUMO's `--scale` each run's demand factor is drawn from.
    pub scale: [f64; 2],
    /// How the sensors see.
    pub perception: crate::sumo::perception::Perception,
}

/// Trains in the SUMO co-simulation of `a.sumocfg` and writes `out/policy.json` (a grid
/// policy file, `trained_in` naming the scenario) and `out/training.csv` (`p_enter`: the run's
/// demand scale; `truncated`: the EV had not arrived by SUMO's end).
pub fn run_sumo(a: &SumoTrainArgs) -> Result<Outcome> {
    use crate::sumo::train::{check_scale, train, SumoTraining};
    if !a.sumocfg.is_file() {
        return Err(Error::input(
            format!("-c {}", a.sumocfg.display()),
            "no such file (train sumo needs the .sumocfg to train in)",
        ));
    }
    check_scale(a.scale)?;
    let mut cfg: GridConfig = config(a.grid_config)?;
    match a.runs {
        Some(0) => return Err(Error::input("--runs", "0 runs: need at least 1")),
        Some(r) => cfg.training.runs = r,
        None => {}
    }
    cfg.validate()?;
    let runtime = crate::sumo::Runtime::locate_or_install()?;
    let t = SumoTraining {
        sumocfg: a.sumocfg.to_path_buf(),
        cfg,
        seed: a.seed,
        scale: a.scale,
        perception: a.perception,
        ev: "ev".into(),
    };
    let start = std::time::Instant::now();
    let trained = train(&runtime, &t, |_| {})?;
    let seconds = start.elapsed().as_secs_f64();
    crate::io::ensure_dir(a.out)?;
    let mut policy = PolicyFile::trained(&t.cfg, a.seed, &trained)?;
    policy.trained_in = Some(format!("sumo {}", a.sumocfg.display()));
    crate::io::write_csv(&a.out.join("training.csv"), &trained.rows)?;
    policy.save(&a.out.join("policy.json"))?;
    Ok(Outcome {
        trained,
        policy,
        seconds,
    })
}
