//! The semantic grid from Python: one episode of `goalcom eval grid`'s loop
//! (`pipeline::run_episode` over `GridWorld`, the same seeds for a seed and P_enter), with the
//! agents Python plays in place of the tables.

use super::remote::{Link, Outcome, RemoteCity, RemoteVehicle, CITY};
use super::Agents;
use crate::agent::learning::{Policy, TablePolicy};
use crate::domain::Density;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::metrics::{PolicyKind, SummaryRow};
use crate::pipeline::{run_episode, CityPolicy, Rules, StepRecord};
use crate::policy::load_grid_policy;
use crate::protocol::{pair_of, Learnable, Resettable};
use std::path::{Path, PathBuf};

/// The vehicle agent's name on the grid.
pub const VEHICLE: &str = "vehicle";

/// A grid environment as asked: its config, the sides the core plays and the ones Python does.
pub struct GridSpec {
    /// The config (the policy file's, `config`'s or the paper's).
    pub cfg: GridConfig,
    /// Its rules.
    pub rules: Rules,
    kind: PolicyKind,
    learned: Option<(TablePolicy, TablePolicy)>,
    /// Which agents Python plays.
    pub agents: Agents,
}

impl GridSpec {
    /// `policy` as `goalcom eval grid --policy` takes it (a baseline, `cpm`, `periodic` or a
    /// policy file), `vehicle` a policy file whose vehicle drives beside a standard city,
    /// `config` a grid config TOML (with a baseline only).
    pub fn new(
        policy: &str,
        vehicle: Option<&Path>,
        config: Option<&Path>,
        agents: Agents,
    ) -> Result<GridSpec> {
        let own = || crate::cmd::train::grid_config(config);
        let refuse_config = || match config {
            Some(c) => Err(Error::input(
                format!("config {}", c.display()),
                "a policy file carries its own config; give config only with a baseline",
            )),
            None => Ok(()),
        };
        let (kind, cfg, learned) =
            match (PolicyKind::baseline(policy), PolicyKind::standard(policy)) {
                (Some(kind), _) => (kind, own()?, None),
                (None, Some(kind)) => match vehicle {
                    Some(v) => {
                        refuse_config()?;
                        let (cfg, pair) = load_grid_policy(v)?;
                        (kind, cfg, Some(pair))
                    }
                    None => (kind, own()?, None),
                },
                (None, None) => {
                    refuse_config()?;
                    crate::policy::PolicyFile::check_arg("policy", policy, &PolicyKind::NAMED)?;
                    let (cfg, pair) = load_grid_policy(&PathBuf::from(policy))?;
                    (PolicyKind::Learned, cfg, Some(pair))
                }
            };
        let rules = cfg.rules();
        let mut agents = agents;
        agents.extras.step_seconds = rules.step_seconds;
        Ok(GridSpec {
            rules,
            cfg,
            kind,
            learned,
            agents,
        })
    }

    /// The policies of one episode: the core's, with Python's agents in their place.
    fn pair(&self, link: &Link) -> Result<(Box<dyn Policy>, Box<dyn CityPolicy>)> {
        let standard = Some((&self.cfg.standard, self.cfg.road.step_seconds));
        let (vehicle, city) = pair_of(self.kind, &self.rules, self.learned.as_ref(), standard)?;
        let vehicle: Box<dyn Policy> = match self.agents.vehicle {
            true => Box::new(RemoteVehicle::new(
                VEHICLE,
                link.clone(),
                self.agents.extras,
            )),
            false => Box::new(vehicle),
        };
        let city: Box<dyn CityPolicy> = match self.agents.city {
            true => Box::new(RemoteCity::new(link.clone(), self.agents.extras)),
            false => city,
        };
        Ok((vehicle, city))
    }

    /// One episode at `seed` and `p_enter` (the road `goalcom eval grid --seeds S --p-enter P`
    /// drives), its decisions asked over `link`.
    pub fn episode(&self, seed: u64, p_enter: f64, link: &Link) -> Result<Outcome> {
        let (mut vehicle, mut city) = self.pair(link)?;
        let mut world = self.cfg.world(false);
        let density = Density {
            p_enter,
            p_exit: None,
        };
        world.reset(density, self.cfg.eval_seeds(density, seed))?;
        let mut last: Option<StepRecord> = None;
        let totals = run_episode(
            &mut world,
            &self.rules,
            city.as_mut(),
            vehicle.as_mut(),
            |r, _| last = Some(*r),
        )?;
        let row = SummaryRow::of_run(
            self.kind,
            seed,
            Some(density),
            &totals,
            self.rules.step_seconds,
        );
        let mut outcome = Outcome {
            row: serde_json::to_value(&row).map_err(|e| Error::input("summary", e.to_string()))?,
            last: Vec::new(),
        };
        if let Some(r) = last.filter(|_| !totals.arrived) {
            outcome.last.push((VEHICLE.to_string(), r.reward_vehicle));
            outcome.last.push((CITY.to_string(), 0.0));
        }
        Ok(outcome)
    }
}
