//! `goalcom eval line|grid`: runs the learned pair and the baselines, writes `summary.csv` and one
//! trace per run.

use super::args;
use crate::agent::learning::TablePolicy;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::grid::eval::evaluate as grid_evaluate;
use crate::grid::run::GridRules;
use crate::metrics::{PolicyKind, SummaryRow};
use crate::policy::PolicyFile;
use crate::road::config::LineConfig;
use crate::road::eval::evaluate;
use crate::road::run::Rules;
use std::path::Path;

/// Flags of `eval line`.
pub struct EvalArgs<'a> {
    /// A policy file, or the name of one baseline.
    pub policy: &'a str,
    /// A config file (baselines only; a policy file carries its own).
    pub config: Option<&'a Path>,
    /// Comma list of P_enter.
    pub p_enter: &'a str,
    /// Comma list of P_exit.
    pub p_exit: &'a str,
    /// Seeds.
    pub seeds: &'a str,
    /// Output directory.
    pub out: &'a Path,
}

/// Loads a cell-road policy file: its config and greedy tables.
pub fn load_line_policy(path: &Path) -> Result<(LineConfig, (TablePolicy, TablePolicy))> {
    PolicyFile::load_pair(path, "line", LineConfig::validate, |c| {
        Rules::new(c).city_states.names()
    })
}

/// Runs `eval line` and returns the summary rows (also written to `out/summary.csv`).
pub fn run_line(a: &EvalArgs) -> Result<Vec<SummaryRow>> {
    let p_enters = args::probabilities("--p-enter", a.p_enter)?;
    let p_exits = args::probabilities("--p-exit", a.p_exit)?;
    let seeds = args::seeds("--seeds", a.seeds)?;
    if PolicyKind::standard(a.policy).is_some() {
        return Err(Error::input(
            format!("--policy {}", a.policy),
            PolicyKind::STANDARD_OUTSIDE_SUMO,
        ));
    }
    let (cfg, learned, policies) = match PolicyKind::baseline(a.policy) {
        Some(kind) => (args::line_config(a.config)?, None, vec![kind]),
        None => {
            if a.config.is_some() {
                return Err(Error::input(
                    "--config",
                    "a policy file carries its own config; give --config only with a baseline",
                ));
            }
            let (cfg, pair) = load_line_policy(Path::new(a.policy))?;
            let mut all = vec![PolicyKind::Learned];
            all.extend(PolicyKind::BASELINES);
            (cfg, Some(pair), all)
        }
    };
    crate::io::ensure_dir(a.out)?;
    let rows = evaluate(
        &cfg,
        learned.as_ref(),
        &policies,
        &p_enters,
        &p_exits,
        &seeds,
        a.out,
    )?;
    crate::io::write_csv(&a.out.join("summary.csv"), &rows)?;
    Ok(rows)
}

/// Loads a semantic-grid policy file: its config and greedy tables.
pub fn load_grid_policy(path: &Path) -> Result<(GridConfig, (TablePolicy, TablePolicy))> {
    PolicyFile::load_pair(path, "grid", GridConfig::validate, |c| {
        GridRules::new(c).city_states.names()
    })
}

/// Runs `eval grid` and returns the summary rows (also written to `out/summary.csv`). The
/// `p_exit` flag has no meaning on the grid and is ignored.
pub fn run_grid(a: &EvalArgs) -> Result<Vec<SummaryRow>> {
    let p_enters = args::probabilities("--p-enter", a.p_enter)?;
    let seeds = args::seeds("--seeds", a.seeds)?;
    if PolicyKind::standard(a.policy).is_some() {
        return Err(Error::input(
            format!("--policy {}", a.policy),
            PolicyKind::STANDARD_OUTSIDE_SUMO,
        ));
    }
    let (cfg, learned, policies) = match PolicyKind::baseline(a.policy) {
        Some(kind) => (super::train::grid_config(a.config)?, None, vec![kind]),
        None => {
            if a.config.is_some() {
                return Err(Error::input(
                    "--config",
                    "a policy file carries its own config; give --config only with a baseline",
                ));
            }
            let (cfg, pair) = load_grid_policy(Path::new(a.policy))?;
            let mut all = vec![PolicyKind::Learned];
            all.extend(PolicyKind::BASELINES);
            (cfg, Some(pair), all)
        }
    };
    crate::io::ensure_dir(a.out)?;
    let rows = grid_evaluate(&cfg, learned.as_ref(), &policies, &p_enters, &seeds, a.out)?;
    crate::io::write_csv(&a.out.join("summary.csv"), &rows)?;
    Ok(rows)
}
