//! `goalcom train line|grid`: trains the vehicle and the city, writes `policy.json` and
//! `training.csv`.

use super::args;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::grid::run::GridRules;
use crate::grid::train::{train as grid_train, GridTrained};
use crate::policy::PolicyFile;
use crate::road::config::LineConfig;
use crate::road::run::Rules;
use crate::road::train::{train, Trained};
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

/// Builds the policy file of a trained pair.
pub fn policy_file(cfg: &LineConfig, seed: u64, t: &Trained) -> PolicyFile {
    let names = Rules::new(cfg).city_states.names();
    PolicyFile::trained(
        "line",
        seed,
        cfg.training.runs,
        cfg,
        &t.vehicle,
        &t.city,
        &names,
    )
}

/// Applies `--runs`, which must be at least 1.
fn runs_flag(runs: Option<u32>, training_runs: &mut u32) -> Result<()> {
    match runs {
        Some(0) => Err(Error::input("--runs", "0 runs: need at least 1")),
        Some(r) => {
            *training_runs = r;
            Ok(())
        }
        None => Ok(()),
    }
}

/// Trains on the cell road and writes `out/policy.json` and `out/training.csv`.
pub fn run_line(
    config: Option<&Path>,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<Outcome> {
    let mut cfg = args::line_config(config)?;
    runs_flag(runs, &mut cfg.training.runs)?;
    cfg.validate()?;
    let start = std::time::Instant::now();
    let trained = train(&cfg, seed)?;
    let seconds = start.elapsed().as_secs_f64();
    crate::io::ensure_dir(out)?;
    let policy = policy_file(&cfg, seed, &trained);
    crate::io::write_csv(&out.join("training.csv"), &trained.rows)?;
    policy.save(&out.join("policy.json"))?;
    Ok(Outcome {
        trained,
        policy,
        seconds,
    })
}

/// The semantic-grid config: from `path` if given, else the paper's defaults.
pub fn grid_config(path: Option<&Path>) -> Result<GridConfig> {
    match path {
        Some(p) => GridConfig::from_toml(
            &crate::io::read_text(p)?,
            &format!("config {}", p.display()),
        ),
        None => Ok(GridConfig::default()),
    }
}

/// What was trained on the grid, for the caller to report.
pub struct GridOutcome {
    /// The trained learners and per-run rows.
    pub trained: GridTrained,
    /// The policy file written.
    pub policy: PolicyFile,
    /// Wall seconds of training.
    pub seconds: f64,
}

/// Builds the policy file (env "grid") of a trained pair.
pub fn grid_policy_file(cfg: &GridConfig, seed: u64, t: &GridTrained) -> PolicyFile {
    let names = GridRules::new(cfg).city_states.names();
    PolicyFile::trained(
        "grid",
        seed,
        cfg.training.runs,
        cfg,
        &t.vehicle,
        &t.city,
        &names,
    )
}

/// Trains on the semantic grid and writes `out/policy.json` and `out/training.csv`.
pub fn run_grid(
    config: Option<&Path>,
    runs: Option<u32>,
    seed: u64,
    out: &Path,
) -> Result<GridOutcome> {
    let mut cfg = grid_config(config)?;
    runs_flag(runs, &mut cfg.training.runs)?;
    cfg.validate()?;
    let start = std::time::Instant::now();
    let trained = grid_train(&cfg, seed)?;
    let seconds = start.elapsed().as_secs_f64();
    crate::io::ensure_dir(out)?;
    let policy = grid_policy_file(&cfg, seed, &trained);
    crate::io::write_csv(&out.join("training.csv"), &trained.rows)?;
    policy.save(&out.join("policy.json"))?;
    Ok(GridOutcome {
        trained,
        policy,
        seconds,
    })
}
