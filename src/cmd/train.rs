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
