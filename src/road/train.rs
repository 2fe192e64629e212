//! The training protocol on the cell road.

use super::cells::{CellField, LazyCells};
use super::config::LineConfig;
use super::env::LineEnv;
use super::run::{run_episode, Rules};
use crate::agent::learning::{learner_pair, QLearner};

use crate::seed::derive;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

/// One row of `training.csv` (columns in this order are a public contract).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct TrainingRow {
    /// Run index, from 0.
    pub run: u32,
    /// P_enter of the run.
    pub p_enter: f64,
    /// P_exit of the run.
    pub p_exit: f64,
    /// Steps taken.
    pub steps: u32,
    /// The run hit the step cap.
    pub truncated: bool,
    /// Sum of vehicle rewards.
    pub return_vehicle: f64,
    /// Sum of city rewards.
    pub return_city: f64,
    /// Pedestrians sent by the city.
    pub tx_objects: u64,
    /// Vehicle ε at the end of the run.
    pub epsilon_end: f64,
    /// City ε at the end of the run (extension).
    pub epsilon_city_end: f64,
    /// Steps with a true D_min violation (extension).
    pub true_violations: u32,
}

/// The two learners after training, and what each run did.
pub struct Trained {
    /// The vehicle's Q-learner.
    pub vehicle: QLearner,
    /// The city's Q-learner.
    pub city: QLearner,
    /// One row per run.
    pub rows: Vec<TrainingRow>,
    /// Total steps over all runs.
    pub steps: u64,
}

/// Draws uniformly from [lo, hi] (lo when the interval is a point).
pub fn uniform(rng: &mut Pcg64Mcg, [lo, hi]: [f64; 2]) -> f64 {
    if hi > lo {
        lo + (hi - lo) * rng.random::<f64>()
    } else {
        lo
    }
}

/// Trains both agents for `cfg.training.runs` runs from `seed`.
pub fn train(cfg: &LineConfig, seed: u64) -> crate::error::Result<Trained> {
    train_with(cfg, seed, LazyCells::new())
}

/// [`train`] over any pedestrian sampler (the benchmark compares the lazy and dense ones).
pub fn train_with<F: CellField>(
    cfg: &LineConfig,
    seed: u64,
    cells: F,
) -> crate::error::Result<Trained> {
    cfg.validate()?;
    let rules = Rules::new(cfg);
    let mut protocol = Pcg64Mcg::seed_from_u64(derive(seed, &[0]));
    let (mut vehicle, mut city) = learner_pair(seed, &cfg.learning, rules.city_states.len());
    let mut env = LineEnv::new(&cfg.road, cells);
    let mut rows = Vec::with_capacity(cfg.training.runs as usize);
    let mut steps = 0u64;
    for run in 0..cfg.training.runs {
        let p_enter = uniform(&mut protocol, cfg.training.p_enter);
        let p_exit = uniform(&mut protocol, cfg.training.p_exit);
        env.reset(p_enter, p_exit, derive(seed, &[3, run as u64]))?;
        let stats = run_episode(&mut env, &rules, &mut city, &mut vehicle, false, |_| {});
        steps += stats.steps as u64;
        rows.push(TrainingRow {
            run,
            p_enter,
            p_exit,
            steps: stats.steps,
            truncated: stats.truncated,
            return_vehicle: stats.return_vehicle,
            return_city: stats.return_city,
            tx_objects: stats.tx_objects,
            epsilon_end: vehicle.epsilon,
            epsilon_city_end: city.epsilon,
            true_violations: stats.true_violations,
        });
    }
    Ok(Trained {
        vehicle,
        city,
        rows,
        steps,
    })
}
