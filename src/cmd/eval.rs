//! `goalcom eval line|grid`: runs the learned pair and the baselines, writes `summary.csv` and one
//! trace per run. One generic [`run`] for every learning world.

use crate::domain::Density;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::metrics::{PolicyKind, SummaryRow};
use crate::policy::load_policy;
use crate::protocol::{evaluate_logged, Learnable};
use crate::road::config::LineConfig;
use crate::world::WorldKind;
use std::path::Path;

/// Flags of `eval`.
pub struct EvalArgs<'a> {
    /// A policy file, or the name of one baseline.
    pub policy: &'a str,
    /// A config file (baselines only; a policy file carries its own).
    pub config: Option<&'a Path>,
    /// P_enter values.
    pub p_enter: &'a [f64],
    /// P_exit values (the cell road only; ignored on the grid).
    pub p_exit: &'a [f64],
    /// Seeds.
    pub seeds: &'a [u64],
    /// Output directory.
    pub out: &'a Path,
    /// Write each run's objects log beside its trace (`--objects`; frame worlds only).
    pub objects: bool,
}

/// The densities of the flags: P_enter × P_exit on the cell road, P_enter on the grid.
fn densities(world: WorldKind, a: &EvalArgs) -> Vec<Density> {
    let p_exits = (world == WorldKind::Line).then_some(a.p_exit);
    Density::list(a.p_enter, p_exits)
}

/// Runs `eval` in world `C` and returns the summary rows (also written to `out/summary.csv`).
/// A baseline name runs that baseline alone; `cpm` and `periodic` run wherever the world has
/// detections for them (the grid), with the Table 1 vehicle.
pub fn run<C: Learnable>(a: &EvalArgs) -> Result<Vec<SummaryRow>> {
    let densities = densities(C::KIND, a);
    let alone = PolicyKind::baseline(a.policy).or(PolicyKind::standard(a.policy));
    let (cfg, learned, policies) = match alone {
        Some(kind) => {
            let cfg = super::train::config::<C>(a.config)?;
            if PolicyKind::STANDARD.contains(&kind) && cfg.standard().is_none() {
                return Err(Error::input(
                    format!("--policy {}", a.policy),
                    PolicyKind::STANDARD_OUTSIDE_FRAMES,
                ));
            }
            (cfg, None, vec![kind])
        }
        None => {
            if a.config.is_some() {
                return Err(Error::input(
                    "--config",
                    "a policy file carries its own config; give --config only with a baseline",
                ));
            }
            crate::policy::PolicyFile::check_arg("--policy", a.policy, &PolicyKind::NAMED)?;
            let (cfg, pair) = load_policy::<C>(Path::new(a.policy))?;
            let mut all = vec![PolicyKind::Learned];
            all.extend(PolicyKind::BASELINES);
            (cfg, Some(pair), all)
        }
    };
    let scene = cfg.scene().filter(|_| a.objects);
    if a.objects && scene.is_none() {
        return Err(Error::input(
            "--objects",
            "the cell road has no objects to log (use it with eval grid or goalcom sumo)",
        ));
    }
    crate::io::ensure_dir(a.out)?;
    let rows = evaluate_logged(
        &cfg,
        learned.as_ref(),
        (&policies, &densities, a.seeds),
        a.out,
        scene.as_ref(),
    )?;
    crate::io::write_csv(&a.out.join("summary.csv"), &rows)?;
    Ok(rows)
}

/// Runs `eval line`.
pub fn run_line(a: &EvalArgs) -> Result<Vec<SummaryRow>> {
    run::<LineConfig>(a)
}

/// Runs `eval grid`.
pub fn run_grid(a: &EvalArgs) -> Result<Vec<SummaryRow>> {
    run::<GridConfig>(a)
}
