//! The batch plan: what to run, checked in full before any run starts.
//!
//! A plan file is TOML (every key below; an unknown key is an error). Paths are relative to the
//! plan file's directory.
//!
//! ```toml
//! world = "sumo"                                   # or "line" / "grid"
//! configs = ["sumo/default/normal.sumocfg"]        # sumo only, at least one
//! demands = ["", "sumo/default/demand_dense.rou.xml"]  # sumo only; "" or none = the config's own
//! seeds = "1..5"                                   # or a list, or one number
//! policies = ["optimal", "silent", "out/train/policy.json"]  # sumo also: "cpm", "periodic"
//! sumo_options = [[], ["--step-length", "0.5"]]    # sumo only; default [[]]
//! p_enter = [0.01, 0.05]                           # line/grid (defaults as `goalcom eval`)
//! p_exit = [0.5]                                   # line only
//! losses = [0.0, 0.3]                              # sumo only: City → EV loss; default [0]
//! latencies = [0.0, 1.0]                           # sumo only: City → EV latency, s; default [0]
//! free_space = [false, true]                       # sumo only: free-space reports; default [false]
//! vehicle = "out/train/policy.json"                # sumo only: the vehicle of cpm/periodic runs
//! ```
//!
//! `losses`, `latencies` and `free_space` are axes like the others (`goalcom sumo --loss`,
//! `--latency`, `--free-space`); a loss is in [0, 1], a latency 0 s or more. Their defaults
//! (0, 0, false) pass no flag, so a run keeps its own channel (a policy file's config; a perfect
//! channel and no free-space reports for the baselines). `vehicle` is one grid policy file
//! whose vehicle drives the cpm and periodic runs (`goalcom sumo --vehicle`; default the Table 1
//! rule); the plan must then have cpm or periodic among its policies, and the other runs ignore
//! it.
//!
//! The runs are the product of the axes, in a fixed order (config, demand, options, policy,
//! loss, latency, free_space, p_enter, p_exit, seed; the last varies fastest). Each run has a
//! key naming its values (`loss=`, `latency=`, `free_space=` and `vehicle=` only when not the
//! default, so plans without them keep their keys), and the plan an id: FNV-1a 64 of the
//! canonical plan (its axes as written, seeds expanded; the new sumo keys only when not the
//! default) and of the content of every file it names (configs, demands, policy files, the
//! vehicle; not the files those include). Paths enter keys and the id as written, so shards run on hosts that mount the
//! project in different places still agree.

use crate::cmd::args;
use crate::cmd::eval::{load_grid_policy, load_line_policy};
use crate::error::{check_probability, Error, Result};
use crate::metrics::PolicyKind;
use crate::road::config::one_line;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashSet};
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// FNV-1a, 64 bits: a stable hash (same bytes, same value on every machine and version).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The world a plan runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum World {
    /// Eclipse SUMO (`goalcom sumo`).
    Sumo,
    /// The cell road (`goalcom eval line`).
    Line,
    /// The semantic grid (`goalcom eval grid`).
    Grid,
}

impl World {
    /// The name in plans and in `results.csv`.
    pub fn name(self) -> &'static str {
        match self {
            World::Sumo => "sumo",
            World::Line => "line",
            World::Grid => "grid",
        }
    }
}

/// Seeds: `"A..B"` (inclusive), `"1,2,5"`, a list, or one number.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Seeds {
    /// `A..B` or a comma list, as for `--seeds`.
    Text(String),
    /// One seed.
    One(u64),
    /// A list of seeds.
    List(Vec<u64>),
}

/// A plan as written (the TOML file, or the flags of `goalcom batch`).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanSpec {
    /// sumo, line or grid.
    pub world: World,
    /// `.sumocfg` files (sumo only).
    #[serde(default)]
    pub configs: Vec<String>,
    /// Route files replacing the config's (sumo only); `""` = the config's own.
    #[serde(default)]
    pub demands: Vec<String>,
    /// Seeds.
    pub seeds: Seeds,
    /// Baselines (`optimal`, `full`, `silent`) and policy files.
    pub policies: Vec<String>,
    /// Sets of extra SUMO options (sumo only); default one empty set.
    #[serde(default)]
    pub sumo_options: Option<Vec<Vec<String>>>,
    /// P_enter values (line, grid).
    #[serde(default)]
    pub p_enter: Option<Vec<f64>>,
    /// P_exit values (line only).
    #[serde(default)]
    pub p_exit: Option<Vec<f64>>,
    /// City → EV loss probabilities (sumo only); default `[0]`.
    #[serde(default)]
    pub losses: Option<Vec<f64>>,
    /// City → EV latencies in seconds (sumo only); default `[0]`.
    #[serde(default)]
    pub latencies: Option<Vec<f64>>,
    /// Free-space reports off/on (sumo only); default `[false]`.
    #[serde(default)]
    pub free_space: Option<Vec<bool>>,
    /// The grid policy file whose vehicle drives the cpm/periodic runs (sumo only).
    #[serde(default)]
    pub vehicle: Option<String>,
}

/// One run of a plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Position in the plan's order, from 0.
    pub index: usize,
    /// The world.
    pub world: World,
    /// The config as written in the plan (empty for line and grid).
    pub config: String,
    /// The demand as written (empty: the config's own, or line and grid).
    pub demand: String,
    /// The seed.
    pub seed: u64,
    /// A baseline name or a policy file as written.
    pub policy: String,
    /// Extra SUMO options.
    pub options: Vec<String>,
    /// P_enter (line, grid).
    pub p_enter: Option<f64>,
    /// P_exit (line).
    pub p_exit: Option<f64>,
    /// City → EV loss (sumo; 0 = the run's own channel).
    pub loss: f64,
    /// City → EV latency in seconds (sumo; 0 = the run's own channel).
    pub latency: f64,
    /// Free-space reports on (sumo).
    pub free_space: bool,
    /// The vehicle's policy file as written (sumo cpm/periodic runs only).
    pub vehicle: Option<String>,
    /// The plan's directory, against which the paths resolve.
    pub base: PathBuf,
}

/// Options as one string: space-separated, a token with a space or quote JSON-quoted.
pub fn options_text(options: &[String]) -> String {
    options
        .iter()
        .map(|o| {
            if o.is_empty()
                || o.chars()
                    .any(|c| c.is_whitespace() || c == '"' || c == '\'')
            {
                serde_json::to_string(o).unwrap_or_default()
            } else {
                o.clone()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A rate as written in keys, columns and worker flags (shortest exact decimal).
pub fn rate_text(p: Option<f64>) -> String {
    p.map(|p| p.to_string()).unwrap_or_default()
}

impl Run {
    /// The run's key: `world=…;` then the values that apply to its world.
    pub fn key(&self) -> String {
        match self.world {
            World::Sumo => {
                let mut extra = String::new();
                if let Some(v) = &self.vehicle {
                    extra.push_str(&format!(";vehicle={v}"));
                }
                if self.loss != 0.0 {
                    extra.push_str(&format!(";loss={}", self.loss));
                }
                if self.latency != 0.0 {
                    extra.push_str(&format!(";latency={}", self.latency));
                }
                if self.free_space {
                    extra.push_str(";free_space=true");
                }
                format!(
                    "world=sumo;config={};demand={};options={};policy={}{extra};seed={}",
                    self.config,
                    self.demand,
                    options_text(&self.options),
                    self.policy,
                    self.seed
                )
            }
            World::Line => format!(
                "world=line;policy={};p_enter={};p_exit={};seed={}",
                self.policy,
                rate_text(self.p_enter),
                rate_text(self.p_exit),
                self.seed
            ),
            World::Grid => format!(
                "world=grid;policy={};p_enter={};seed={}",
                self.policy,
                rate_text(self.p_enter),
                self.seed
            ),
        }
    }

    /// 16 hex digits of the key's FNV-1a: the name of the run's directory.
    pub fn hash(&self) -> String {
        format!("{:016x}", fnv1a64(self.key().as_bytes()))
    }

    /// The policy kind whose summary row is this run's (`learned` for a policy file).
    pub fn kind(&self) -> PolicyKind {
        PolicyKind::baseline(&self.policy)
            .or_else(|| PolicyKind::standard(&self.policy))
            .unwrap_or(PolicyKind::Learned)
    }

    fn resolve(&self, path: &str) -> OsString {
        self.base.join(path).into_os_string()
    }

    /// The worker's arguments (after the executable), writing into `out`.
    pub fn worker_args(&self, out: &Path) -> Vec<OsString> {
        let named = PolicyKind::baseline(&self.policy)
            .or_else(|| PolicyKind::standard(&self.policy))
            .is_some();
        let policy: OsString = if named {
            self.policy.clone().into()
        } else {
            self.resolve(&self.policy)
        };
        let mut a: Vec<OsString> = Vec::new();
        match self.world {
            World::Sumo => {
                a.extend(["sumo".into(), "-c".into(), self.resolve(&self.config)]);
                a.extend(["--policy".into(), policy]);
                a.extend(["--seed".into(), self.seed.to_string().into()]);
                if !self.demand.is_empty() {
                    a.extend(["--demand".into(), self.resolve(&self.demand)]);
                }
                if let Some(v) = &self.vehicle {
                    a.extend(["--vehicle".into(), self.resolve(v)]);
                }
                if self.loss != 0.0 {
                    a.extend(["--loss".into(), self.loss.to_string().into()]);
                }
                if self.latency != 0.0 {
                    a.extend(["--latency".into(), self.latency.to_string().into()]);
                }
                if self.free_space {
                    a.push("--free-space".into());
                }
                a.extend(["--out".into(), out.as_os_str().to_owned()]);
                if !self.options.is_empty() {
                    a.push("--".into());
                    a.extend(self.options.iter().map(OsString::from));
                }
            }
            World::Line | World::Grid => {
                a.extend(["eval".into(), self.world.name().into()]);
                a.extend(["--policy".into(), policy]);
                a.extend(["--p-enter".into(), rate_text(self.p_enter).into()]);
                if self.p_exit.is_some() {
                    a.extend(["--p-exit".into(), rate_text(self.p_exit).into()]);
                }
                a.extend(["--seeds".into(), self.seed.to_string().into()]);
                a.extend(["--out".into(), out.as_os_str().to_owned()]);
            }
        }
        a
    }
}

/// `--shard K/N`: the runs whose index is K−1 modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, from 1.
    pub k: usize,
    /// N, at least 1.
    pub n: usize,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N.
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = |why: &str| Error::input("--shard", format!("{text:?} {why}"));
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| bad("is not K/N (e.g. 1/4)"))?;
        let num = |s: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| bad("is not K/N with whole numbers (e.g. 1/4)"))
        };
        let (k, n) = (num(k)?, num(n)?);
        if n == 0 {
            return Err(bad("has N = 0: N must be at least 1"));
        }
        if k == 0 || k > n {
            return Err(bad(&format!("has K = {k}: K must be in 1..={n}")));
        }
        Ok(Shard { k, n })
    }

    /// Whether the run at `index` belongs to this shard.
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

/// A checked plan: its id and its runs in order.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The world.
    pub world: World,
    /// 16 hex digits identifying the plan (see the module doc).
    pub id: String,
    /// Every run, in order.
    pub runs: Vec<Run>,
}

/// The axes of a plan: configs, demands, option sets, P_enter and P_exit values (one empty
/// value where an axis does not apply).
type Axes = (
    Vec<String>,
    Vec<String>,
    Vec<Vec<String>>,
    Vec<Option<f64>>,
    Vec<Option<f64>>,
);

/// What the id hashes, besides the files' content.
#[derive(Serialize)]
struct Canonical<'a> {
    world: World,
    configs: &'a [String],
    demands: &'a [String],
    seeds: &'a [u64],
    policies: &'a [String],
    sumo_options: &'a [Vec<String>],
    p_enter: &'a [Option<f64>],
    p_exit: &'a [Option<f64>],
    #[serde(skip_serializing_if = "is_default_zero")]
    losses: &'a [f64],
    #[serde(skip_serializing_if = "is_default_zero")]
    latencies: &'a [f64],
    #[serde(skip_serializing_if = "is_default_false")]
    free_space: &'a [bool],
    #[serde(skip_serializing_if = "Option::is_none")]
    vehicle: Option<&'a str>,
    files: BTreeMap<String, String>,
}

/// Whether an axis is the default `[0]` (left out of the id, so older plans keep theirs).
fn is_default_zero(v: &&[f64]) -> bool {
    *v == [0.0]
}

/// Whether an axis is the default `[false]`.
fn is_default_false(v: &&[bool]) -> bool {
    *v == [false]
}

/// Options SUMO runs must not set: the plan's axes set them.
const RESERVED: [(&str, &str); 3] = [
    ("--seed", "use seeds"),
    ("-c", "use configs"),
    ("--configuration-file", "use configs"),
];

impl Plan {
    /// Reads and checks the plan file `path`.
    pub fn load(path: &Path) -> Result<Plan> {
        let what = format!("plan {}", path.display());
        let text = crate::io::read_text(path)?;
        let spec: PlanSpec =
            toml::from_str(&text).map_err(|e| Error::input(&what, one_line(&e.to_string())))?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        Plan::new(&spec, &base, &what)
    }

    /// Checks `spec` (paths relative to `base`; errors name `what`) and lists its runs.
    pub fn new(spec: &PlanSpec, base: &Path, what: &str) -> Result<Plan> {
        let field = |f: &str| format!("{what}: {f}");
        let sumo = spec.world == World::Sumo;
        let seeds = match &spec.seeds {
            Seeds::Text(t) => args::seeds(&field("seeds"), t)?,
            Seeds::One(s) => vec![*s],
            Seeds::List(l) => l.clone(),
        };
        nonempty_unique(&field("seeds"), &seeds)?;
        nonempty_unique(&field("policies"), &spec.policies)?;
        let mut files: BTreeMap<String, String> = BTreeMap::new();
        let mut hash_file = |name: &'static str, p: &str| -> Result<()> {
            let full = base.join(p);
            if !full.is_file() {
                return Err(Error::input(
                    field(name),
                    format!("{p}: no such file (paths are relative to the plan's directory)"),
                ));
            }
            let bytes = std::fs::read(&full).map_err(|e| Error::io(&full, e))?;
            files.insert(p.to_string(), format!("{:016x}", fnv1a64(&bytes)));
            Ok(())
        };
        // The channel axes and the vehicle (sumo only).
        let sumo_keys = [
            ("losses", spec.losses.is_some()),
            ("latencies", spec.latencies.is_some()),
            ("free_space", spec.free_space.is_some()),
            ("vehicle", spec.vehicle.is_some()),
        ];
        if !sumo {
            if let Some((name, _)) = sumo_keys.iter().find(|(_, given)| *given) {
                return Err(Error::input(
                    field(name),
                    format!("applies to sumo plans, not to {}", spec.world.name()),
                ));
            }
        }
        // +0.0 turns -0 into 0, so it is the default and keys and ids agree.
        let losses: Vec<f64> = spec
            .losses
            .clone()
            .unwrap_or_else(|| vec![0.0])
            .into_iter()
            .map(|p| p + 0.0)
            .collect();
        for p in &losses {
            check_probability(&field("losses"), *p)?;
        }
        let latencies: Vec<f64> = spec
            .latencies
            .clone()
            .unwrap_or_else(|| vec![0.0])
            .into_iter()
            .map(|s| s + 0.0)
            .collect();
        for s in &latencies {
            if !(s.is_finite() && *s >= 0.0) {
                return Err(Error::input(
                    field("latencies"),
                    format!("{s} is not a delay of 0 s or more"),
                ));
            }
        }
        for (name, list) in [("losses", &losses), ("latencies", &latencies)] {
            let bits: Vec<String> = list.iter().map(|p| p.to_string()).collect();
            nonempty_unique(&field(name), &bits)?;
        }
        let free_space = spec.free_space.clone().unwrap_or_else(|| vec![false]);
        nonempty_unique(&field("free_space"), &free_space)?;
        if let Some(v) = &spec.vehicle {
            if !spec
                .policies
                .iter()
                .any(|p| PolicyKind::standard(p).is_some())
            {
                return Err(Error::input(
                    field("vehicle"),
                    "drives the cpm and periodic runs only, and the plan's policies have neither",
                ));
            }
            let full = base.join(v);
            if !full.is_file() {
                return Err(Error::input(
                    field("vehicle"),
                    format!("{v}: no such file (paths are relative to the plan's directory)"),
                ));
            }
            load_grid_policy(&full).map_err(|e| Error::input(field("vehicle"), e.to_string()))?;
            hash_file("vehicle", v)?;
        }
        // Per-world axes.
        let (configs, demands, options, p_enters, p_exits): Axes = if sumo {
            for (name, given) in [
                ("p_enter", spec.p_enter.is_some()),
                ("p_exit", spec.p_exit.is_some()),
            ] {
                if given {
                    return Err(Error::input(
                        field(name),
                        "applies to line and grid plans, not to sumo (the demand files set the density)",
                    ));
                }
            }
            nonempty_unique(&field("configs"), &spec.configs)?;
            for c in &spec.configs {
                hash_file("configs", c)?;
            }
            let demands = if spec.demands.is_empty() {
                vec![String::new()]
            } else {
                spec.demands.clone()
            };
            nonempty_unique(&field("demands"), &demands)?;
            for d in demands.iter().filter(|d| !d.is_empty()) {
                hash_file("demands", d)?;
            }
            let options = spec.sumo_options.clone().unwrap_or_else(|| vec![vec![]]);
            nonempty_unique(&field("sumo_options"), &options)?;
            for set in &options {
                for o in set {
                    let name = o.split('=').next().unwrap_or(o);
                    if let Some((_, why)) = RESERVED.iter().find(|(r, _)| *r == name) {
                        return Err(Error::input(
                            field("sumo_options"),
                            format!("{o} is set by the plan ({why})"),
                        ));
                    }
                    if (name == "--route-files" || name == "-r") && !spec.demands.is_empty() {
                        return Err(Error::input(
                            field("sumo_options"),
                            format!("{o} conflicts with demands: give one or the other"),
                        ));
                    }
                }
            }
            (
                spec.configs.clone(),
                demands,
                options,
                vec![None],
                vec![None],
            )
        } else {
            for (name, given) in [
                ("configs", !spec.configs.is_empty()),
                ("demands", !spec.demands.is_empty()),
                ("sumo_options", spec.sumo_options.is_some()),
            ] {
                if given {
                    return Err(Error::input(
                        field(name),
                        format!("applies to sumo plans, not to {}", spec.world.name()),
                    ));
                }
            }
            let line = spec.world == World::Line;
            let p_enter = spec.p_enter.clone().unwrap_or(if line {
                vec![0.01, 0.05]
            } else {
                vec![0.35, 0.45]
            });
            let p_exit = match (&spec.p_exit, line) {
                (Some(_), false) => {
                    return Err(Error::input(
                        field("p_exit"),
                        "applies to line plans (the grid has no P_exit)",
                    ))
                }
                (Some(p), true) => p.clone(),
                (None, true) => vec![0.5],
                (None, false) => vec![],
            };
            for (name, list) in [("p_enter", &p_enter), ("p_exit", &p_exit)] {
                for p in list {
                    check_probability(&field(name), *p)?;
                }
                if name == "p_enter" || line {
                    let bits: Vec<String> = list.iter().map(|p| p.to_string()).collect();
                    nonempty_unique(&field(name), &bits)?;
                }
            }
            let p_exits = if line {
                p_exit.into_iter().map(Some).collect()
            } else {
                vec![None]
            };
            (
                vec![String::new()],
                vec![String::new()],
                vec![vec![]],
                p_enter.into_iter().map(Some).collect(),
                p_exits,
            )
        };
        // Policies: a baseline, or a policy file for this world.
        for p in &spec.policies {
            if PolicyKind::baseline(p).is_some() {
                continue;
            }
            if PolicyKind::standard(p).is_some() {
                if spec.world != World::Sumo {
                    return Err(Error::input(
                        field("policies"),
                        format!("{p:?}: {}", PolicyKind::STANDARD_OUTSIDE_SUMO),
                    ));
                }
                continue;
            }
            let full = base.join(p);
            if !full.is_file() {
                return Err(Error::input(
                    field("policies"),
                    format!(
                        "unknown policy {p:?}: neither a baseline (optimal, full, silent; in sumo \
                         also cpm, periodic) nor a policy file (no such file; paths are relative \
                         to the plan's directory)"
                    ),
                ));
            }
            match spec.world {
                World::Line => load_line_policy(&full).map(|_| ()),
                World::Sumo | World::Grid => load_grid_policy(&full).map(|_| ()),
            }
            .map_err(|e| Error::input(field("policies"), e.to_string()))?;
            hash_file("policies", p)?;
        }
        let canonical = Canonical {
            world: spec.world,
            configs: &configs,
            demands: &demands,
            seeds: &seeds,
            policies: &spec.policies,
            sumo_options: &options,
            p_enter: &p_enters,
            p_exit: &p_exits,
            losses: &losses,
            latencies: &latencies,
            free_space: &free_space,
            vehicle: spec.vehicle.as_deref(),
            files,
        };
        let json =
            serde_json::to_string(&canonical).map_err(|e| Error::input(what, e.to_string()))?;
        let id = format!("{:016x}", fnv1a64(json.as_bytes()));
        let mut runs = Vec::new();
        for config in &configs {
            for demand in &demands {
                for opts in &options {
                    for policy in &spec.policies {
                        let vehicle = spec
                            .vehicle
                            .clone()
                            .filter(|_| PolicyKind::standard(policy).is_some());
                        for loss in &losses {
                            for latency in &latencies {
                                for free in &free_space {
                                    for p_enter in &p_enters {
                                        for p_exit in &p_exits {
                                            for seed in &seeds {
                                                runs.push(Run {
                                                    index: runs.len(),
                                                    world: spec.world,
                                                    config: config.clone(),
                                                    demand: demand.clone(),
                                                    seed: *seed,
                                                    policy: policy.clone(),
                                                    options: opts.clone(),
                                                    p_enter: *p_enter,
                                                    p_exit: *p_exit,
                                                    loss: *loss,
                                                    latency: *latency,
                                                    free_space: *free,
                                                    vehicle: vehicle.clone(),
                                                    base: base.to_path_buf(),
                                                });
                                            }
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        Ok(Plan {
            world: spec.world,
            id,
            runs,
        })
    }

    /// The runs of `shard` (all runs without one).
    pub fn shard(&self, shard: Option<Shard>) -> Vec<&Run> {
        self.runs
            .iter()
            .filter(|r| shard.is_none_or(|s| s.contains(r.index)))
            .collect()
    }
}

/// An axis must have at least one value and no value twice.
fn nonempty_unique<T: PartialEq + std::fmt::Debug + std::hash::Hash + Eq>(
    input: &str,
    values: &[T],
) -> Result<()> {
    if values.is_empty() {
        return Err(Error::input(input, "is empty"));
    }
    let mut seen = HashSet::new();
    for v in values {
        if !seen.insert(v) {
            return Err(Error::input(input, format!("lists {v:?} twice")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_reference_values() {
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x85944171f73967e8);
    }

    #[test]
    fn shards() {
        assert_eq!(Shard::parse("2/4").unwrap(), Shard { k: 2, n: 4 });
        for bad in ["3/2", "0/4", "1/0", "a/b", "2", "-1/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        let s = Shard { k: 2, n: 3 };
        let hits: Vec<usize> = (0..7).filter(|i| s.contains(*i)).collect();
        assert_eq!(hits, vec![1, 4]);
    }

    fn line_spec(policies: &[&str]) -> PlanSpec {
        PlanSpec {
            world: World::Line,
            configs: vec![],
            demands: vec![],
            seeds: Seeds::Text("1..3".into()),
            policies: policies.iter().map(|s| s.to_string()).collect(),
            sumo_options: None,
            p_enter: Some(vec![0.01, 0.05]),
            p_exit: None,
            losses: None,
            latencies: None,
            free_space: None,
            vehicle: None,
        }
    }

    #[test]
    fn product_order_and_keys() {
        let plan = Plan::new(&line_spec(&["optimal", "silent"]), Path::new("."), "plan").unwrap();
        assert_eq!(plan.runs.len(), 2 * 2 * 3);
        assert_eq!(
            plan.runs[0].key(),
            "world=line;policy=optimal;p_enter=0.01;p_exit=0.5;seed=1"
        );
        assert_eq!(plan.runs[1].seed, 2);
        let keys: HashSet<String> = plan.runs.iter().map(Run::key).collect();
        assert_eq!(keys.len(), plan.runs.len());
        // The same spec gives the same id; another spec another.
        let again = Plan::new(&line_spec(&["optimal", "silent"]), Path::new("."), "plan").unwrap();
        assert_eq!(plan.id, again.id);
        let other = Plan::new(&line_spec(&["optimal"]), Path::new("."), "plan").unwrap();
        assert_ne!(plan.id, other.id);
    }

    #[test]
    fn bad_plans() {
        assert!(Plan::new(&line_spec(&["nope"]), Path::new("."), "plan").is_err());
        assert!(Plan::new(&line_spec(&["optimal", "optimal"]), Path::new("."), "plan").is_err());
        let mut s = line_spec(&["optimal"]);
        s.p_enter = Some(vec![1.5]);
        assert!(Plan::new(&s, Path::new("."), "plan").is_err());
        let mut s = line_spec(&["optimal"]);
        s.sumo_options = Some(vec![vec![]]);
        assert!(Plan::new(&s, Path::new("."), "plan").is_err());
        let mut s = line_spec(&["optimal"]);
        s.world = World::Grid;
        s.p_exit = Some(vec![0.5]);
        assert!(Plan::new(&s, Path::new("."), "plan").is_err());
    }

    #[test]
    fn standard_city_baselines_are_sumo_plans_only() {
        let mut s = line_spec(&["cpm"]);
        s.world = World::Grid;
        let e = Plan::new(&s, Path::new("."), "plan").unwrap_err();
        assert!(e.to_string().contains("use goalcom sumo"), "{e}");
        let s = PlanSpec {
            world: World::Sumo,
            configs: vec!["sumo/default/normal.sumocfg".into()],
            p_enter: None,
            ..line_spec(&["cpm", "periodic"])
        };
        let plan = Plan::new(&s, Path::new(env!("CARGO_MANIFEST_DIR")), "plan").unwrap();
        assert_eq!(plan.runs[0].kind(), PolicyKind::Cpm);
        assert_eq!(plan.runs.last().unwrap().kind(), PolicyKind::Periodic);
        let args = plan.runs[0].worker_args(Path::new("o"));
        let i = args.iter().position(|a| a == "--policy").unwrap();
        assert_eq!(args[i + 1], "cpm");
    }

    #[test]
    fn channel_axes_multiply_sumo_plans_and_reach_the_workers() {
        let sumo = |losses: Option<Vec<f64>>, free: Option<Vec<bool>>| PlanSpec {
            world: World::Sumo,
            configs: vec!["sumo/default/normal.sumocfg".into()],
            p_enter: None,
            losses,
            free_space: free,
            ..line_spec(&["optimal"])
        };
        let base = Path::new(env!("CARGO_MANIFEST_DIR"));
        let plain = Plan::new(&sumo(None, None), base, "plan").unwrap();
        let zero = Plan::new(&sumo(Some(vec![-0.0]), Some(vec![false])), base, "plan").unwrap();
        assert_eq!(plain.id, zero.id);
        assert_eq!(plain.runs, zero.runs);
        assert!(!plain.runs[0]
            .worker_args(Path::new("o"))
            .contains(&"--loss".into()));
        let plan = Plan::new(&sumo(Some(vec![0.0, 0.25]), Some(vec![true])), base, "plan").unwrap();
        assert_ne!(plan.id, plain.id);
        assert_eq!(plan.runs.len(), 2 * 3);
        let last = plan.runs.last().unwrap();
        assert!(last
            .key()
            .ends_with(";policy=optimal;loss=0.25;free_space=true;seed=3"));
        let args = last.worker_args(Path::new("o"));
        let i = args.iter().position(|a| a == "--loss").unwrap();
        assert_eq!(args[i + 1], "0.25");
        assert!(args.contains(&"--free-space".into()));
        // A vehicle needs a cpm or periodic run.
        let mut s = sumo(None, None);
        s.vehicle = Some("Cargo.toml".into());
        let e = Plan::new(&s, base, "plan").unwrap_err();
        assert!(e.to_string().contains("vehicle"), "{e}");
        let mut s = line_spec(&["optimal"]);
        s.latencies = Some(vec![1.0]);
        let e = Plan::new(&s, base, "plan").unwrap_err();
        assert!(e.to_string().contains("latencies: applies to sumo"), "{e}");
    }

    #[test]
    fn options_are_quoted_when_needed() {
        assert_eq!(
            options_text(&["--end".into(), "120".into(), "a b".into()]),
            "--end 120 \"a b\""
        );
    }
}
