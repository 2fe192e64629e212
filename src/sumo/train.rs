//! Training in the co-simulation itself (`goalcom train sumo`): the grid's tabular learners
//! and protocol ([`crate::protocol::train`]'s seeds and rows), with SUMO as the world. Each
//! run starts SUMO afresh (libsumo in this process: runs follow one another cleanly, see
//! [`super::runtime`]) with its own SUMO seed and a pedestrian demand scaled by a factor drawn
//! uniformly from `scale` (SUMO's `--scale`); the learners drive the EV from its departure
//! until it arrives or SUMO's end.
//!
//! Streams: 0 the protocol (the scale draws), 1–2 the learners, 3 each run's SUMO seed, 4 each
//! run's channel, as in the grid's training, and [`PERCEPTION_STREAM`] each run's sensors.

use super::cosim::{self, Setup};
use super::perception::{Perception, PERCEPTION_STREAM};
use super::runtime::{Backend, Runtime};
use crate::agent::learning::learner_pair;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::pipeline::Rules;
use crate::protocol::{uniform, Trained, TrainingRow};
use crate::seed::derive;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use std::path::PathBuf;

/// What `goalcom train sumo` trains with.
#[derive(Clone, Debug)]
pub struct SumoTraining {
    /// The `.sumocfg` (its own route files, with the EV).
    pub sumocfg: PathBuf,
    /// The grid config: rules, learners, message, channel; `training.runs` runs.
    pub cfg: GridConfig,
    /// The seed of every stream.
    pub seed: u64,
    /// The range of SUMO's `--scale` (pedestrian demand factor), each run's drawn uniformly.
    pub scale: [f64; 2],
    /// How the sensors see.
    pub perception: Perception,
    /// The EV's vehicle id.
    pub ev: String,
}

/// Checks the scale range: 0 < lo ≤ hi ≤ 1 (SUMO duplicates vehicles above 1, the EV too).
pub fn check_scale([lo, hi]: [f64; 2]) -> Result<()> {
    if !(lo > 0.0 && lo <= hi && hi <= 1.0) {
        return Err(Error::input(
            "--scale",
            format!("{lo},{hi} is not a range 0 < LO <= HI <= 1 (SUMO's --scale above 1 duplicates the EV)"),
        ));
    }
    Ok(())
}

/// The SUMO options of one training run.
fn sumo_args(t: &SumoTraining, seed: u64, scale: f64) -> Vec<String> {
    [
        "-c",
        &t.sumocfg.to_string_lossy(),
        "--seed",
        // SUMO's seed is a 32-bit int.
        &(seed % (1 << 31)).to_string(),
        "--scale",
        &scale.to_string(),
        "--collision.check-junctions",
        "true",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// Trains the pair for `t.cfg.training.runs` runs in SUMO; `progress` sees each run's row.
pub fn train(
    runtime: &Runtime,
    t: &SumoTraining,
    mut progress: impl FnMut(&TrainingRow),
) -> Result<Trained> {
    t.cfg.validate()?;
    check_scale(t.scale)?;
    let rules = Rules::from(&t.cfg);
    let mut protocol = Pcg64Mcg::seed_from_u64(derive(t.seed, &[0]));
    let (mut vehicle, mut city) = learner_pair(t.seed, &t.cfg.learning, rules.city_states.len());
    let mut rows = Vec::new();
    let mut steps = 0u64;
    for run in 0..t.cfg.training.runs {
        let scale = uniform(&mut protocol, t.scale);
        let setup = Setup {
            sumo_args: sumo_args(t, derive(t.seed, &[3, run as u64]), scale),
            backend: Backend::Libsumo,
            ev: t.ev.clone(),
            sense_radius: 50.0,
            hazard_half_width: None,
            channel_seed: derive(t.seed, &[4, run as u64]),
            signal_blind: false,
            objects: false,
            screenshot: None,
            perception: t.perception,
            perception_seed: derive(t.seed, &[PERCEPTION_STREAM, run as u64]),
        };
        let r = cosim::run_with(runtime, &setup, &t.cfg, &mut vehicle, &mut city)?;
        let totals = &r.totals;
        steps += totals.steps as u64;
        let row = TrainingRow {
            run,
            p_enter: scale,
            p_exit: None,
            steps: totals.steps,
            truncated: !totals.arrived,
            return_vehicle: totals.return_vehicle,
            return_city: totals.return_city,
            tx_objects: totals.tx_objects,
            epsilon_end: vehicle.epsilon,
            epsilon_city_end: city.epsilon,
            true_violations: totals.true_violations,
        };
        progress(&row);
        rows.push(row);
    }
    Ok(Trained {
        vehicle,
        city,
        rows,
        steps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_are_a_range_up_to_one() {
        assert!(check_scale([0.4, 1.0]).is_ok() && check_scale([0.5, 0.5]).is_ok());
        for bad in [[0.0, 1.0], [0.8, 0.4], [0.5, 1.5], [f64::NAN, 1.0]] {
            let e = check_scale(bad).unwrap_err().to_string();
            assert!(e.contains("--scale"), "{e}");
        }
    }
}
