//! The checks of a plan, one validator per world. Each refuses the keys that do not apply to
//! its world, checks its axes, fills in their defaults, and multiplies them into run specs in
//! the plan's order (see `batch::plan`).

use super::plan::PlanSpec;
use super::spec::{RunSpec, SumoRun};
use crate::error::{check_probability, Error, Result};
use crate::metrics::PolicyKind;
use crate::policy::{load_grid_policy, load_line_policy};
use crate::world::WorldKind;
use itertools::iproduct;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};

/// The evaluation densities a world uses without `p_enter` (those of `goalcom eval`).
pub fn default_p_enter(world: WorldKind) -> &'static [f64] {
    match world {
        WorldKind::Line => &[0.01, 0.05],
        WorldKind::Grid | WorldKind::Sumo => &[0.35, 0.45],
    }
}

/// The cell road's P_exit without `p_exit`.
pub const DEFAULT_P_EXIT: [f64; 1] = [0.5];

/// Options SUMO runs must not set: the plan's axes set them.
const RESERVED: [(&str, &str); 3] = [
    ("--seed", "use seeds"),
    ("-c", "use configs"),
    ("--configuration-file", "use configs"),
];

/// The problems of plan `what` as one error on one line: the problem itself if there is one,
/// else `what: N problems: key: …; key: …`.
pub fn combined(what: &str, mut errors: Vec<Error>) -> Error {
    if errors.len() == 1 {
        if let Some(e) = errors.pop() {
            return e;
        }
    }
    let prefix = format!("{what}: ");
    let parts: Vec<String> = errors
        .iter()
        .map(|e| {
            let text = e.to_string();
            text.strip_prefix(&prefix).unwrap_or(&text).to_string()
        })
        .collect();
    Error::input(
        what,
        format!("{} problems: {}", parts.len(), parts.join("; ")),
    )
}

/// Checks that `s` is a delay: finite and 0 s or more.
pub fn check_delay(input: &str, s: f64) -> Result<()> {
    if !(s.is_finite() && s >= 0.0) {
        return Err(Error::input(
            input,
            format!("{s} is not a delay of 0 s or more"),
        ));
    }
    Ok(())
}

/// What the checks share: where paths resolve, how errors name the plan, the content hashes
/// of the files checked so far (they enter the plan id), and the problems found so far (a plan
/// reports all of them at once, each naming its key).
pub struct Checker<'a> {
    base: &'a Path,
    what: &'a str,
    /// File as written → FNV-1a 64 of its content.
    pub files: BTreeMap<String, String>,
    /// The problems found so far, in the order of the checks.
    pub errors: Vec<Error>,
}

impl<'a> Checker<'a> {
    /// Checks against `base`, errors naming `what`.
    pub fn new(base: &'a Path, what: &'a str) -> Checker<'a> {
        Checker {
            base,
            what,
            files: BTreeMap::new(),
            errors: Vec::new(),
        }
    }

    /// Runs the check `f`, keeping its error with the others; its value if it passed.
    pub fn keep<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T>) -> Option<T> {
        match f(self) {
            Ok(v) => Some(v),
            Err(e) => {
                self.errors.push(e);
                None
            }
        }
    }

    /// Every problem found, as one error (see [`combined`]); Ok if none.
    pub fn finish(&mut self) -> Result<()> {
        match std::mem::take(&mut self.errors) {
            errors if errors.is_empty() => Ok(()),
            errors => Err(combined(self.what, errors)),
        }
    }

    /// The name of plan key `key` in errors.
    pub fn field(&self, key: &str) -> String {
        format!("{}: {key}", self.what)
    }

    fn error(&self, key: &str, why: impl Into<String>) -> Error {
        Error::input(self.field(key), why)
    }

    /// An axis must have at least one value and no value twice.
    pub fn unique<T: std::fmt::Debug + std::hash::Hash + Eq>(
        &self,
        key: &str,
        values: &[T],
    ) -> Result<()> {
        if values.is_empty() {
            return Err(self.error(key, "is empty"));
        }
        let mut seen = HashSet::new();
        match values.iter().find(|v| !seen.insert(*v)) {
            Some(v) => Err(self.error(key, format!("lists {v:?} twice"))),
            None => Ok(()),
        }
    }

    /// Numbers are told apart as written (so 0 and -0 are one value).
    fn unique_numbers(&self, key: &str, values: &[f64]) -> Result<()> {
        let bits: Vec<String> = values.iter().map(f64::to_string).collect();
        self.unique(key, &bits)
    }

    /// A list of probabilities, each in [0, 1], none twice.
    fn rates(&self, key: &str, values: &[f64]) -> Result<Vec<f64>> {
        for p in values {
            check_probability(&self.field(key), *p)?;
        }
        self.unique_numbers(key, values)?;
        Ok(values.to_vec())
    }

    /// The file `p` of key `key`, which must exist.
    fn existing(&self, key: &str, p: &str) -> Result<PathBuf> {
        let full = self.base.join(p);
        if !full.is_file() {
            return Err(self.error(
                key,
                format!("{p}: no such file (paths are relative to the plan's directory)"),
            ));
        }
        Ok(full)
    }

    /// Checks that `p` exists and records the hash of its content.
    fn hash_file(&mut self, key: &str, p: &str) -> Result<()> {
        let full = self.existing(key, p)?;
        let bytes = std::fs::read(&full).map_err(|e| Error::io(&full, e))?;
        let hash = format!("{:016x}", super::fnv1a64(&bytes));
        self.files.insert(p.to_string(), hash);
        Ok(())
    }

    /// Refuses each of `keys` that is given.
    fn refuse(&mut self, keys: &[(&str, bool)], why: &str) {
        for (key, _) in keys.iter().filter(|(_, given)| *given) {
            let e = self.error(key, why);
            self.errors.push(e);
        }
    }

    /// Each policy is a baseline, a standard city (sumo only) or a policy file of `world`;
    /// every one that is not is a problem.
    pub fn policies(&mut self, world: WorldKind, policies: &[String]) {
        for p in policies {
            self.keep(|c| c.policy(world, p));
        }
    }

    /// One policy of [`Checker::policies`].
    fn policy(&mut self, world: WorldKind, p: &str) -> Result<()> {
        if PolicyKind::baseline(p).is_some() {
            return Ok(());
        }
        if PolicyKind::standard(p).is_some() {
            if world != WorldKind::Sumo {
                let why = format!("{p:?}: {}", PolicyKind::STANDARD_OUTSIDE_SUMO);
                return Err(self.error("policies", why));
            }
            return Ok(());
        }
        let full = self.base.join(p);
        if !full.is_file() {
            return Err(self.error(
                "policies",
                format!(
                    "unknown policy {p:?}: neither a baseline (optimal, full, silent; in sumo \
                     also cpm, periodic) nor a policy file (no such file; paths are relative \
                     to the plan's directory){}",
                    crate::error::did_you_mean_suffix(p, &PolicyKind::NAMED)
                ),
            ));
        }
        match world {
            WorldKind::Line => load_line_policy(&full).map(|_| ()),
            WorldKind::Sumo | WorldKind::Grid => load_grid_policy(&full).map(|_| ()),
        }
        .map_err(|e| self.error("policies", e.to_string()))?;
        self.hash_file("policies", p)
    }
}

/// A SUMO plan's axes.
#[derive(Clone, Debug)]
pub struct SumoAxes {
    /// `.sumocfg` files as written.
    pub configs: Vec<String>,
    /// Route files as written (`""`: the config's own).
    pub demands: Vec<String>,
    /// Sets of extra SUMO options.
    pub options: Vec<Vec<String>>,
    /// City → EV losses.
    pub losses: Vec<f64>,
    /// City → EV latencies (s).
    pub latencies: Vec<f64>,
    /// Free-space reports off/on.
    pub free_space: Vec<bool>,
    /// The vehicle of the cpm/periodic runs.
    pub vehicle: Option<String>,
}

/// The checked axes of a plan, by world.
#[derive(Clone, Debug)]
pub enum Axes {
    /// configs × demands × options × (policies) × losses × latencies × free_space.
    Sumo(SumoAxes),
    /// (policies) × p_enter × p_exit.
    Line {
        /// P_enter values.
        p_enter: Vec<f64>,
        /// P_exit values.
        p_exit: Vec<f64>,
    },
    /// (policies) × p_enter.
    Grid {
        /// P_enter values.
        p_enter: Vec<f64>,
    },
}

/// `values` with −0 as 0, or `[0]` if not given (+0.0 turns −0 into 0, so it is the default
/// and keys and ids agree).
fn zero_default(values: &Option<Vec<f64>>) -> Vec<f64> {
    values
        .clone()
        .unwrap_or_else(|| vec![0.0])
        .into_iter()
        .map(|x| x + 0.0)
        .collect()
}

impl Axes {
    /// Checks the axes of `spec` with its world's validator; the problems go to `c`.
    pub fn check(spec: &PlanSpec, c: &mut Checker) -> Axes {
        match spec.world {
            WorldKind::Sumo => Axes::sumo(spec, c),
            WorldKind::Line => Axes::line(spec, c),
            WorldKind::Grid => Axes::grid(spec, c),
        }
    }

    /// A SUMO plan: the channel axes, the vehicle, configs, demands and option sets.
    fn sumo(spec: &PlanSpec, c: &mut Checker) -> Axes {
        let losses = zero_default(&spec.losses);
        c.keep(|c| {
            let key = c.field("losses");
            losses
                .iter()
                .try_for_each(|p| check_probability(&key, *p))?;
            c.unique_numbers("losses", &losses)
        });
        let latencies = zero_default(&spec.latencies);
        c.keep(|c| {
            let key = c.field("latencies");
            latencies.iter().try_for_each(|s| check_delay(&key, *s))?;
            c.unique_numbers("latencies", &latencies)
        });
        let free_space = spec.free_space.clone().unwrap_or_else(|| vec![false]);
        c.keep(|c| c.unique("free_space", &free_space));
        if let Some(v) = &spec.vehicle {
            c.keep(|c| sumo_vehicle(spec, c, v));
        }
        c.refuse(
            &[
                ("p_enter", spec.p_enter.is_some()),
                ("p_exit", spec.p_exit.is_some()),
            ],
            "applies to line and grid plans, not to sumo (the demand files set the density)",
        );
        c.keep(|c| {
            c.unique("configs", &spec.configs)?;
            (spec.configs.iter()).try_for_each(|config| c.hash_file("configs", config))
        });
        let demands = if spec.demands.is_empty() {
            vec![String::new()]
        } else {
            spec.demands.clone()
        };
        c.keep(|c| {
            c.unique("demands", &demands)?;
            (demands.iter().filter(|d| !d.is_empty())).try_for_each(|d| c.hash_file("demands", d))
        });
        let options = c.keep(|c| sumo_options(spec, c)).unwrap_or_default();
        Axes::Sumo(SumoAxes {
            configs: spec.configs.clone(),
            demands,
            options,
            losses,
            latencies,
            free_space,
            vehicle: spec.vehicle.clone(),
        })
    }

    /// A cell-road plan: P_enter × P_exit.
    fn line(spec: &PlanSpec, c: &mut Checker) -> Axes {
        refuse_sumo_keys(spec, c);
        let p_enter = spec
            .p_enter
            .as_deref()
            .unwrap_or(default_p_enter(WorldKind::Line));
        let p_exit = spec.p_exit.as_deref().unwrap_or(&DEFAULT_P_EXIT);
        Axes::Line {
            p_enter: c.keep(|c| c.rates("p_enter", p_enter)).unwrap_or_default(),
            p_exit: c.keep(|c| c.rates("p_exit", p_exit)).unwrap_or_default(),
        }
    }

    /// A grid plan: P_enter.
    fn grid(spec: &PlanSpec, c: &mut Checker) -> Axes {
        refuse_sumo_keys(spec, c);
        c.refuse(
            &[("p_exit", spec.p_exit.is_some())],
            "applies to line plans (the grid has no P_exit)",
        );
        let p_enter = spec
            .p_enter
            .as_deref()
            .unwrap_or(default_p_enter(WorldKind::Grid));
        Axes::Grid {
            p_enter: c.keep(|c| c.rates("p_enter", p_enter)).unwrap_or_default(),
        }
    }

    /// How many runs [`Axes::product`] makes (None: more than a `usize` holds).
    pub fn count(&self, policies: usize, seeds: usize) -> Option<usize> {
        let lens = match self {
            Axes::Sumo(a) => vec![
                a.configs.len(),
                a.demands.len(),
                a.options.len(),
                a.losses.len(),
                a.latencies.len(),
                a.free_space.len(),
            ],
            Axes::Line { p_enter, p_exit } => vec![p_enter.len(), p_exit.len()],
            Axes::Grid { p_enter } => vec![p_enter.len()],
        };
        lens.into_iter()
            .try_fold(policies.checked_mul(seeds)?, |n, l| n.checked_mul(l))
    }

    /// The runs' policies, specs and seeds, in the plan's order: config, demand, options,
    /// policy, loss, latency, free_space, p_enter, p_exit, seed (the last varies fastest).
    pub fn product<'p>(
        &self,
        policies: &'p [String],
        seeds: &[u64],
    ) -> Vec<(&'p str, RunSpec, u64)> {
        match self {
            Axes::Sumo(a) => iproduct!(
                &a.configs,
                &a.demands,
                &a.options,
                policies,
                &a.losses,
                &a.latencies,
                &a.free_space,
                seeds
            )
            .map(
                |(config, demand, options, policy, loss, latency, free, seed)| {
                    let spec = RunSpec::Sumo(SumoRun {
                        config: config.clone(),
                        demand: demand.clone(),
                        options: options.clone(),
                        loss: *loss,
                        latency: *latency,
                        free_space: *free,
                        vehicle: a.vehicle.clone().filter(|_| drives(policy)),
                    });
                    (policy.as_str(), spec, *seed)
                },
            )
            .collect(),
            Axes::Line { p_enter, p_exit } => iproduct!(policies, p_enter, p_exit, seeds)
                .map(|(policy, &p_enter, &p_exit, &seed)| {
                    (policy.as_str(), RunSpec::Line { p_enter, p_exit }, seed)
                })
                .collect(),
            Axes::Grid { p_enter } => iproduct!(policies, p_enter, seeds)
                .map(|(policy, &p_enter, &seed)| (policy.as_str(), RunSpec::Grid { p_enter }, seed))
                .collect(),
        }
    }
}

/// Whether the plan's vehicle drives runs of `policy` (the standard cities').
fn drives(policy: &str) -> bool {
    PolicyKind::standard(policy).is_some()
}

/// The vehicle of a SUMO plan: a grid policy file, and a plan with cpm or periodic runs.
fn sumo_vehicle(spec: &PlanSpec, c: &mut Checker, v: &str) -> Result<()> {
    if !spec.policies.iter().any(|p| drives(p)) {
        return Err(c.error(
            "vehicle",
            "drives the cpm and periodic runs only, and the plan's policies have neither",
        ));
    }
    let full = c.existing("vehicle", v)?;
    load_grid_policy(&full).map_err(|e| c.error("vehicle", e.to_string()))?;
    c.hash_file("vehicle", v)
}

/// The option sets of a SUMO plan (default one empty set): none sets what an axis sets.
fn sumo_options(spec: &PlanSpec, c: &Checker) -> Result<Vec<Vec<String>>> {
    let options = spec.sumo_options.clone().unwrap_or_else(|| vec![vec![]]);
    c.unique("sumo_options", &options)?;
    for o in options.iter().flatten() {
        let name = o.split('=').next().unwrap_or(o);
        if let Some((_, why)) = RESERVED.iter().find(|(r, _)| *r == name) {
            return Err(c.error("sumo_options", format!("{o} is set by the plan ({why})")));
        }
        if (name == "--route-files" || name == "-r") && !spec.demands.is_empty() {
            return Err(c.error(
                "sumo_options",
                format!("{o} conflicts with demands: give one or the other"),
            ));
        }
    }
    Ok(options)
}

/// Line and grid plans refuse the keys of SUMO plans.
fn refuse_sumo_keys(spec: &PlanSpec, c: &mut Checker) {
    c.refuse(
        &[
            ("losses", spec.losses.is_some()),
            ("latencies", spec.latencies.is_some()),
            ("free_space", spec.free_space.is_some()),
            ("vehicle", spec.vehicle.is_some()),
            ("configs", !spec.configs.is_empty()),
            ("demands", !spec.demands.is_empty()),
            ("sumo_options", spec.sumo_options.is_some()),
        ],
        &format!("applies to sumo plans, not to {}", spec.world),
    );
}
