//! The training protocol on the semantic grid: 1,000 runs, P_enter of each run uniform on
//! `training.p_enter`, the cell road's learner and parameters.

use super::config::GridConfig;
use super::env::GridEnv;
use super::run::{run_episode, Frames, GridRules};
use crate::agent::learning::{learner_pair, QLearner};

use crate::channel::Channel;
use crate::road::train::uniform;
use crate::seed::derive;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

/// One row of `training.csv`: the cell road's columns, `p_exit` left empty.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct GridTrainingRow {
    /// Run index, from 0.
    pub run: u32,
    /// P_enter of the run.
    pub p_enter: f64,
    /// Empty: the grid has no P_exit (pedestrians leave at the far kerb).
    pub p_exit: Option<f64>,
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
pub struct GridTrained {
    /// The vehicle's Q-learner.
    pub vehicle: QLearner,
    /// The city's Q-learner.
    pub city: QLearner,
    /// One row per run.
    pub rows: Vec<GridTrainingRow>,
    /// Total steps over all runs.
    pub steps: u64,
}

/// Trains both agents for `cfg.training.runs` runs from `seed`.
pub fn train(cfg: &GridConfig, seed: u64) -> crate::error::Result<GridTrained> {
    cfg.validate()?;
    let rules = GridRules::new(cfg);
    let mut protocol = Pcg64Mcg::seed_from_u64(derive(seed, &[0]));
    let (mut vehicle, mut city) = learner_pair(seed, &cfg.learning, rules.city_states.len());
    let mut env = GridEnv::new(&cfg.road);
    let mut frames = Frames::default();
    let mut channel = Channel::new(&cfg.channel, cfg.road.step_seconds, 0);
    let mut rows = Vec::with_capacity(cfg.training.runs as usize);
    let mut steps = 0u64;
    let [lo, hi] = cfg.training.p_enter;
    for run in 0..cfg.training.runs {
        let p_enter = uniform(&mut protocol, [lo, hi]);
        env.reset(p_enter, derive(seed, &[3, run as u64]))?;
        channel.reset(derive(seed, &[4, run as u64]));
        let stats = run_episode(
            &mut env,
            &rules,
            &mut frames,
            &mut channel,
            &mut city,
            &mut vehicle,
            |_, _| {},
        );
        steps += stats.steps as u64;
        rows.push(GridTrainingRow {
            run,
            p_enter,
            p_exit: None,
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
    Ok(GridTrained {
        vehicle,
        city,
        rows,
        steps,
    })
}
