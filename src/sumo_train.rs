//! Training in the co-simulation itself (`goalcom train sumo`): the grid's tabular learners
//! and the one protocol ([`crate::protocol::train_with`]: its seeds and rows), with SUMO as
//! the world. [`SumoRuns`] starts SUMO afresh for each run (libsumo in this process: runs
//! follow one another cleanly, see [`crate::sumo::runtime`]) with its own SUMO seed and a pedestrian
//! demand scaled by a factor drawn uniformly from `scale` (SUMO's `--scale`: the run's
//! `p_enter`); the learners drive the EV through the one SUMO loop ([`crate::sumo::fleet`], a fleet
//! of one) from its departure until it arrives or SUMO's end.
//!
//! Streams: 0 the protocol (the scale draws), 1–2 the learners, 3 each run's SUMO seed, 4 each
//! run's channel, as in the grid's training, and [`PERCEPTION_STREAM`] each run's sensors.

use crate::agent::learning::QLearner;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::pipeline::{Rules, Totals};
use crate::protocol::{
    uniform, Density, Episodes, RunSeeds, Schedule, Trainable, Trained, TrainingRow,
};
use crate::request::RunRequest;
use crate::seed::derive;
use crate::sumo::cosim::{self, Setup, Started};
use crate::sumo::fleet::{self, Lent};
use crate::sumo::perception::{Perception, PERCEPTION_STREAM};
use crate::sumo::runtime::{Backend, Runtime};
use rand_pcg::Pcg64Mcg;

/// What `goalcom train sumo` trains with.
#[derive(Clone, Debug)]
pub struct SumoTraining {
    /// The co-simulation as `goalcom sumo` takes it: its scenario (its own route files, with
    /// the EV, or `demand`), `ev`, `seed` (of every stream) and the SUMO options after `--`
    /// are read; its sensors are [`SumoTraining::perception`].
    pub request: RunRequest,
    /// The grid config: rules, learners, message, channel; `training.runs` runs.
    pub cfg: GridConfig,
    /// The range of SUMO's `--scale` (pedestrian demand factor), each run's drawn uniformly.
    pub scale: [f64; 2],
    /// How the sensors see (the request's perception flags, checked).
    pub perception: Perception,
}

impl SumoTraining {
    /// Training as `request` asks, its perception flags checked.
    pub fn new(request: RunRequest, cfg: GridConfig, scale: [f64; 2]) -> Result<SumoTraining> {
        let perception = request.perception.perception()?;
        Ok(SumoTraining {
            request,
            cfg,
            scale,
            perception,
        })
    }

    /// The seed of every stream.
    pub fn seed(&self) -> u64 {
        self.request.seed
    }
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

/// The SUMO options of one training run: the request's scenario, the run's seed and scale,
/// junction collisions on, the request's route files (`--demand`) and its SUMO options.
fn sumo_args(t: &SumoTraining, seed: u64, scale: f64) -> Vec<String> {
    let scenario = t.request.scenario();
    let mut args = scenario.sumo_args();
    args.extend([
        "--seed".to_string(),
        // SUMO's seed is a 32-bit int.
        (seed % (1 << 31)).to_string(),
        "--scale".to_string(),
        scale.to_string(),
        "--collision.check-junctions".to_string(),
        "true".to_string(),
    ]);
    if let Some(routes) = scenario.routes_for_sumo(&t.request.demand) {
        args.extend(["--route-files".to_string(), routes]);
    }
    args.extend(t.request.sumo_options.iter().cloned());
    args
}

impl Trainable for SumoTraining {
    fn schedule(&self) -> Result<Schedule<'_>> {
        self.cfg.validate()?;
        check_scale(self.scale)?;
        Ok(Schedule {
            rules: Rules::from(&self.cfg),
            learning: &self.cfg.learning,
            runs: self.cfg.training.runs,
        })
    }

    /// The run's demand scale (as `p_enter`).
    fn density(&self, protocol: &mut Pcg64Mcg) -> Density {
        Density {
            p_enter: uniform(protocol, self.scale),
            p_exit: None,
        }
    }
}

/// SUMO as training's world: each run a fresh simulation.
pub struct SumoRuns<'a> {
    runtime: &'a Runtime,
    training: &'a SumoTraining,
    /// Runs started so far (run k's sensors draw from stream [`PERCEPTION_STREAM`], k).
    runs: u64,
    /// The run started and not yet driven.
    started: Option<(Setup, Started)>,
}

impl<'a> SumoRuns<'a> {
    /// No run started yet.
    pub fn new(runtime: &'a Runtime, training: &'a SumoTraining) -> SumoRuns<'a> {
        SumoRuns {
            runtime,
            training,
            runs: 0,
            started: None,
        }
    }
}

impl Episodes for SumoRuns<'_> {
    /// Starts SUMO for the run: its seed `seeds.world`, its scale `density.p_enter`.
    fn start_run(&mut self, density: Density, seeds: RunSeeds) -> Result<()> {
        let t = self.training;
        let setup = Setup {
            sumo_args: sumo_args(t, seeds.world, density.p_enter),
            backend: Backend::Libsumo,
            ev: t.request.ev().to_string(),
            sense_radius: 50.0,
            hazard_half_width: None,
            channel_seed: seeds.channel,
            signal_blind: false,
            sumo_lane_changes: false,
            vehicle_model: t.request.vehicle_model,
            objects: false,
            screenshot: None,
            perception: t.perception,
            perception_seed: derive(t.seed(), &[PERCEPTION_STREAM, self.runs]),
        };
        self.runs += 1;
        self.started = None; // (a run started and never driven closes here)
        let started = cosim::start(self.runtime, &setup)?;
        self.started = Some((setup, started));
        Ok(())
    }

    /// Drives the EV with the learners; `truncated`: it had not arrived by SUMO's end.
    fn episode(
        &mut self,
        _rules: &Rules,
        city: &mut QLearner,
        vehicle: &mut QLearner,
    ) -> Result<Totals> {
        let Some((setup, started)) = self.started.take() else {
            return Err(Error::input(
                "train sumo",
                "an episode without a started run",
            ));
        };
        let pair: fleet::Pair = (Box::new(Lent(vehicle)), Box::new(Lent(city)));
        let run = fleet::alone(started, &setup, &self.training.cfg, pair)?;
        let mut totals = run.totals;
        totals.truncated = !totals.arrived;
        Ok(totals)
    }
}

/// Trains the pair for `t.cfg.training.runs` runs in SUMO; `progress` sees each run's row.
pub fn train(
    runtime: &Runtime,
    t: &SumoTraining,
    progress: impl FnMut(&TrainingRow),
) -> Result<Trained> {
    crate::protocol::train_with(t, t.seed(), &mut SumoRuns::new(runtime, t), progress)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_runs_sumo_options_are_the_requests_with_its_seed_and_scale() {
        let mut request = RunRequest::plain("a.sumocfg".into(), "optimal".into(), 3, "o".into());
        let cfg = GridConfig::default();
        let t = SumoTraining::new(request.clone(), cfg.clone(), [0.4, 1.0]).unwrap();
        assert_eq!(
            sumo_args(&t, (1 << 31) + 7, 0.5),
            [
                "-c",
                "a.sumocfg",
                "--seed",
                "7",
                "--scale",
                "0.5",
                "--collision.check-junctions",
                "true"
            ]
        );
        request.demand = vec!["d.rou.xml".into()];
        request.sumo_options = vec!["--step-length".into(), "0.5".into()];
        let t = SumoTraining::new(request, cfg, [0.4, 1.0]).unwrap();
        let args = sumo_args(&t, 7, 0.5);
        assert_eq!(
            args[8..],
            ["--route-files", "d.rou.xml", "--step-length", "0.5"]
        );
    }

    #[test]
    fn scales_are_a_range_up_to_one() {
        assert!(check_scale([0.4, 1.0]).is_ok() && check_scale([0.5, 0.5]).is_ok());
        for bad in [[0.0, 1.0], [0.8, 0.4], [0.5, 1.5], [f64::NAN, 1.0]] {
            let e = check_scale(bad).unwrap_err().to_string();
            assert!(e.contains("--scale"), "{e}");
        }
    }
}
