//! `goalcom sweep lambda`: the λ trade-off of eq. (1). For each weight λ of the city's
//! transmission cost it trains the pair, evaluates the learned pair, and writes the frontier
//! (travel time against transmission rate, with safety) to `DIR/frontier.csv` and
//! `DIR/frontier.png`.
//!
//! # What λ scales
//! The city pays `per_object` for each pedestrian it sends (`city.rewards.per_object`, Tables 3
//! and 5). The sweep sets `per_object = −λ·c0`, with `c0 = |per_object|` of the config (the
//! paper's 2 by default). **λ = 1 is the paper's reward values**, and the plot marks it
//! "paper"; λ = 0 makes transmissions free. Every other config value stays as given.
//!
//! # Output
//! * `DIR/lambda_<λ>/policy.json`, `training.csv`: what `goalcom train` writes, trained with
//!   `--train-seed` on the config with that λ (for λ = 1 the same bytes as `goalcom train`);
//! * `DIR/lambda_<λ>/eval/summary.csv` and traces: the learned pair only, as `goalcom eval`
//!   writes them;
//! * `DIR/baselines/summary.csv` and traces: `optimal`, `full` and `silent`, evaluated once on
//!   the same densities and seeds (they do not learn, so λ does not change how they drive);
//! * `DIR/frontier.csv`: one row per λ, then one per baseline (columns: [`FrontierRow`]);
//! * `DIR/frontier.png`: `python/plot.py --frontier` (travel time against objects per step).
//!
//! All inputs are checked before anything is written. The sweep is built in a hidden folder
//! inside `DIR` and moved into place at the end, so a failed sweep leaves no partial output
//! (and no `DIR` it created); a rerun replaces the files it writes.

use super::args;
use crate::agent::learning::TablePolicy;
use crate::error::{Error, Result};
use crate::grid::config::GridConfig;
use crate::metrics::{PolicyKind, SummaryRow};
use crate::road::config::LineConfig;
use rayon::prelude::*;
use serde::Serialize;
use std::fs;
use std::path::{Path, PathBuf};

/// The worlds a sweep trains in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum World {
    /// The paper's 2D semantic grid (§4).
    Grid,
    /// The paper's 1D cell road (§3).
    Line,
}

impl World {
    /// Parses `--world`: `grid` or `line`.
    pub fn parse(text: &str) -> Result<World> {
        match text.trim() {
            "grid" => Ok(World::Grid),
            "line" => Ok(World::Line),
            "sumo" => Err(Error::input(
                "--world",
                "\"sumo\" cannot be swept: SUMO runs policies trained on the grid (sweep \
                 --world grid, then run a lambda_<λ>/policy.json with `goalcom sumo`)",
            )),
            other => Err(Error::input(
                "--world",
                format!("{other:?} is not a world (use grid or line)"),
            )),
        }
    }

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            World::Grid => "grid",
            World::Line => "line",
        }
    }

    /// The default `--p-enter`: the evaluation densities of `goalcom eval`.
    pub fn default_p_enter(self) -> &'static str {
        match self {
            World::Grid => "0.35,0.45",
            World::Line => "0.01,0.05",
        }
    }
}

/// Flags of `sweep lambda`.
pub struct SweepArgs<'a> {
    /// `grid` or `line`.
    pub world: &'a str,
    /// Comma list of λ ≥ 0.
    pub values: &'a str,
    /// Evaluation seeds: `A..B` or a comma list.
    pub seeds: &'a str,
    /// The seed every λ is trained with.
    pub train_seed: u64,
    /// Comma list of evaluation P_enter (default: the world's, as `goalcom eval`).
    pub p_enter: Option<&'a str>,
    /// Comma list of evaluation P_exit (cell road only; default 0.5).
    pub p_exit: Option<&'a str>,
    /// Training runs per λ (default: the config's, 1000).
    pub runs: Option<u32>,
    /// A TOML config of the world (default: the paper's values).
    pub config: Option<&'a Path>,
    /// Output directory.
    pub out: &'a Path,
}

/// One row of `frontier.csv`: the learned pair at one λ, or one baseline. Counts are totals
/// over every evaluation seed × density; rates are pooled (total objects / total steps).
///
/// | column | meaning |
/// |---|---|
/// | `policy` | `learned`, or the baseline `optimal`, `full`, `silent` |
/// | `lambda` | λ, the weight of the transmission cost (1 = the paper's rewards); empty for a baseline |
/// | `per_object` | the city's reward per pedestrian sent that λ trained with, −λ·\|per_object of the config\|; empty for a baseline |
/// | `travel_time` | mean travel time in seconds over the runs that arrived; empty if none did |
/// | `tx_per_step` | objects the city sent per step: `tx_objects / steps` |
/// | `tx_bytes_per_step`, `full_bytes_per_step` | (last columns) bytes sent per step, and what full transmission would send |
/// | `full_per_step` | objects full transmission would have sent per step, over the same steps |
/// | `tx_objects` | objects sent, summed over the runs |
/// | `steps` | steps, summed over the runs |
/// | `arrived` | runs in which the EV arrived |
/// | `runs` | evaluation runs (seeds × densities) |
/// | `observed_violations` | steps with an observed D_min violation, summed |
/// | `true_violations` | steps with a true D_min violation, summed (the safety axis) |
/// | `observed_violations_in_range` | observed violations while the EV was in the city's range, summed; empty on the cell road |
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrontierRow {
    /// `learned` or a baseline's name.
    pub policy: String,
    /// λ (empty for a baseline).
    pub lambda: Option<f64>,
    /// The city's per-object reward trained with (empty for a baseline).
    pub per_object: Option<f64>,
    /// Mean travel time over the runs that arrived, seconds.
    pub travel_time: Option<f64>,
    /// Objects sent per step.
    pub tx_per_step: f64,
    /// Objects full transmission would send per step.
    pub full_per_step: f64,
    /// Objects sent.
    pub tx_objects: u64,
    /// Steps.
    pub steps: u64,
    /// Runs that arrived.
    pub arrived: u64,
    /// Runs.
    pub runs: u64,
    /// Observed violations.
    pub observed_violations: u64,
    /// True violations.
    pub true_violations: u64,
    /// Observed violations in the city's range (empty on the cell road).
    pub observed_violations_in_range: Option<u64>,
    /// Bytes the city sent per step (`tx_bytes / steps`).
    pub tx_bytes_per_step: f64,
    /// Bytes full transmission would send per step.
    pub full_bytes_per_step: f64,
}

impl FrontierRow {
    /// Pools the summary rows of one policy (every seed and density).
    pub fn pool(
        policy: &str,
        lambda: Option<f64>,
        per_object: Option<f64>,
        rows: &[&SummaryRow],
    ) -> FrontierRow {
        let times: Vec<f64> = rows.iter().filter_map(|r| r.travel_time).collect();
        let steps: u64 = rows.iter().map(|r| r.steps as u64).sum();
        let tx: u64 = rows.iter().map(|r| r.tx_objects).sum();
        let full: u64 = rows.iter().map(|r| r.full_objects).sum();
        let per_step = |n: u64| {
            if steps == 0 {
                0.0
            } else {
                n as f64 / steps as f64
            }
        };
        FrontierRow {
            policy: policy.to_string(),
            lambda,
            per_object,
            travel_time: (!times.is_empty())
                .then(|| times.iter().sum::<f64>() / times.len() as f64),
            tx_per_step: per_step(tx),
            full_per_step: per_step(full),
            tx_objects: tx,
            steps,
            arrived: times.len() as u64,
            runs: rows.len() as u64,
            observed_violations: rows.iter().map(|r| r.observed_violations as u64).sum(),
            true_violations: rows.iter().map(|r| r.true_violations as u64).sum(),
            observed_violations_in_range: rows
                .iter()
                .map(|r| r.observed_violations_in_range.map(u64::from))
                .sum(),
            tx_bytes_per_step: per_step(rows.iter().map(|r| r.tx_bytes).sum()),
            full_bytes_per_step: per_step(rows.iter().map(|r| r.full_bytes).sum()),
        }
    }
}

/// What a sweep wrote.
pub struct SweepOutcome {
    /// The frontier, as in `frontier.csv`.
    pub rows: Vec<FrontierRow>,
    /// `DIR/frontier.csv`.
    pub csv: PathBuf,
    /// `DIR/frontier.png`.
    pub png: PathBuf,
    /// Wall seconds.
    pub seconds: f64,
}

/// Parses `--values`: a comma list of distinct finite λ ≥ 0.
pub fn lambdas(text: &str) -> Result<Vec<f64>> {
    const FLAG: &str = "--values";
    if text.trim().is_empty() {
        return Err(Error::input(
            FLAG,
            "empty list: give at least one λ (e.g. 0,1,8)",
        ));
    }
    let mut out: Vec<f64> = Vec::new();
    for s in text.split(',') {
        let x: f64 = s.trim().parse().map_err(|_| {
            Error::input(
                FLAG,
                format!("{:?} is not a number (use e.g. 0,0.5,1,2)", s),
            )
        })?;
        if !(x.is_finite() && x >= 0.0) {
            return Err(Error::input(
                FLAG,
                format!("λ = {x} is not a finite weight ≥ 0"),
            ));
        }
        if out.contains(&x) {
            return Err(Error::input(FLAG, format!("λ = {x} is given twice")));
        }
        out.push(x);
    }
    Ok(out)
}

/// The folder of one λ: `lambda_<λ>` (`lambda_0.5`, `lambda_1`).
pub fn lambda_dir(lambda: f64) -> String {
    format!("lambda_{lambda}")
}

/// The config a sweep starts from, of either world.
#[derive(Clone)]
enum Base {
    Grid(GridConfig),
    Line(LineConfig),
}

impl Base {
    fn per_object(&self) -> f64 {
        match self {
            Base::Grid(c) => c.city.rewards.per_object,
            Base::Line(c) => c.city.rewards.per_object,
        }
    }

    fn set_per_object(&mut self, x: f64) {
        match self {
            Base::Grid(c) => c.city.rewards.per_object = x,
            Base::Line(c) => c.city.rewards.per_object = x,
        }
    }
}

/// Everything checked before a file is written.
struct Plan {
    base: Base,
    c0: f64,
    lambdas: Vec<f64>,
    seeds: Vec<u64>,
    p_enters: Vec<f64>,
    p_exits: Vec<f64>,
}

fn plan(a: &SweepArgs) -> Result<Plan> {
    let world = World::parse(a.world)?;
    let lambdas = lambdas(a.values)?;
    let seeds = args::seeds("--seeds", a.seeds)?;
    let p_enters = args::probabilities("--p-enter", a.p_enter.unwrap_or(world.default_p_enter()))?;
    let p_exits = match (world, a.p_exit) {
        (World::Line, p) => args::probabilities("--p-exit", p.unwrap_or("0.5"))?,
        (World::Grid, None) => Vec::new(),
        (World::Grid, Some(_)) => {
            return Err(Error::input(
                "--p-exit",
                "the grid has no P_exit (pedestrians leave at the far kerb)",
            ))
        }
    };
    let mut base = match world {
        World::Grid => Base::Grid(super::train::grid_config(a.config)?),
        World::Line => Base::Line(args::line_config(a.config)?),
    };
    if let Some(runs) = a.runs {
        if runs == 0 {
            return Err(Error::input("--runs", "0 runs: need at least 1"));
        }
        match &mut base {
            Base::Grid(c) => c.training.runs = runs,
            Base::Line(c) => c.training.runs = runs,
        }
    }
    let c0 = base.per_object().abs();
    if c0 == 0.0 {
        return Err(Error::input(
            "config key city.rewards.per_object",
            "is 0: the sweep scales it by λ, so every λ would train the same pair",
        ));
    }
    for &l in &lambdas {
        if !(l * c0).is_finite() {
            return Err(Error::input(
                "--values",
                format!("λ = {l} makes the per-object cost −{l}·{c0}, which is not finite"),
            ));
        }
    }
    Ok(Plan {
        base,
        c0,
        lambdas,
        seeds,
        p_enters,
        p_exits,
    })
}

/// The sweep's working folder inside `out`: removed unless the sweep finishes, with `out` and
/// the parents the sweep created for it (if they are empty).
struct Staging {
    dir: PathBuf,
    out: PathBuf,
    /// `out` and its ancestors that did not exist, innermost first.
    created: Vec<PathBuf>,
    done: bool,
}

impl Staging {
    fn new(out: &Path) -> Result<Staging> {
        let created: Vec<PathBuf> = out
            .ancestors()
            .take_while(|p| !p.as_os_str().is_empty() && !p.exists())
            .map(Path::to_path_buf)
            .collect();
        let dir = out.join(format!(".sweep-{}.tmp", std::process::id()));
        let s = Staging {
            dir,
            out: out.to_path_buf(),
            created,
            done: false,
        };
        crate::io::ensure_dir(out)?;
        if s.dir.exists() {
            fs::remove_dir_all(&s.dir).map_err(|e| Error::io(&s.dir, e))?;
        }
        fs::create_dir(&s.dir).map_err(|e| Error::io(&s.dir, e))?;
        Ok(s)
    }

    /// Moves every entry of the working folder into `out`, replacing entries of the same name.
    fn commit(mut self) -> Result<()> {
        let mut names: Vec<_> = fs::read_dir(&self.dir)
            .map_err(|e| Error::io(&self.dir, e))?
            .map(|e| e.map(|e| e.file_name()))
            .collect::<std::io::Result<_>>()
            .map_err(|e| Error::io(&self.dir, e))?;
        names.sort();
        for name in names {
            let (from, to) = (self.dir.join(&name), self.out.join(&name));
            if to.is_dir() {
                fs::remove_dir_all(&to).map_err(|e| Error::io(&to, e))?;
            } else if to.exists() {
                fs::remove_file(&to).map_err(|e| Error::io(&to, e))?;
            }
            fs::rename(&from, &to).map_err(|e| Error::io(&to, e))?;
        }
        fs::remove_dir(&self.dir).map_err(|e| Error::io(&self.dir, e))?;
        self.done = true;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.done {
            let _ = fs::remove_dir_all(&self.dir);
            for d in &self.created {
                let _ = fs::remove_dir(d); // only if empty
            }
        }
    }
}

/// Trains at one λ into `dir` (policy.json, training.csv) and returns the greedy pair, loaded
/// back from the file as `goalcom eval` would load it.
fn train_one(cfg: &Base, seed: u64, dir: &Path) -> Result<(TablePolicy, TablePolicy)> {
    crate::io::ensure_dir(dir)?;
    let policy = dir.join("policy.json");
    match cfg {
        Base::Grid(c) => {
            let t = crate::protocol::train(c, seed)?;
            crate::io::write_csv(&dir.join("training.csv"), &t.rows)?;
            crate::policy::PolicyFile::trained(c, seed, &t)?.save(&policy)?;
            Ok(super::eval::load_grid_policy(&policy)?.1)
        }
        Base::Line(c) => {
            let t = crate::protocol::train(c, seed)?;
            crate::io::write_csv(&dir.join("training.csv"), &t.rows)?;
            crate::policy::PolicyFile::trained(c, seed, &t)?.save(&policy)?;
            Ok(super::eval::load_line_policy(&policy)?.1)
        }
    }
}

/// Evaluates `policies` (with `learned` for [`PolicyKind::Learned`]) into `dir`: traces and
/// `summary.csv`, as `goalcom eval` writes them.
fn evaluate(
    p: &Plan,
    cfg: &Base,
    learned: Option<&(TablePolicy, TablePolicy)>,
    policies: &[PolicyKind],
    dir: &Path,
) -> Result<Vec<SummaryRow>> {
    crate::io::ensure_dir(dir)?;
    let densities: Vec<crate::protocol::Density> = match cfg {
        Base::Grid(_) => p
            .p_enters
            .iter()
            .map(|&p_enter| crate::protocol::Density {
                p_enter,
                p_exit: None,
            })
            .collect(),
        Base::Line(_) => itertools::iproduct!(&p.p_enters, &p.p_exits)
            .map(|(&p_enter, &p_exit)| crate::protocol::Density {
                p_enter,
                p_exit: Some(p_exit),
            })
            .collect(),
    };
    let rows = match cfg {
        Base::Grid(c) => {
            crate::protocol::evaluate(c, learned, policies, &densities, &p.seeds, dir)?
        }
        Base::Line(c) => {
            crate::protocol::evaluate(c, learned, policies, &densities, &p.seeds, dir)?
        }
    };
    crate::io::write_csv(&dir.join("summary.csv"), &rows)?;
    Ok(rows)
}

/// Runs `sweep lambda` into `a.out` (see the module docs) and returns the frontier.
pub fn run_lambda(a: &SweepArgs) -> Result<SweepOutcome> {
    let started = std::time::Instant::now();
    let p = plan(a)?;
    let stage = Staging::new(a.out)?;
    let work = stage.dir.clone();

    let learned: Vec<FrontierRow> = p
        .lambdas
        .par_iter()
        .map(|&lambda| {
            let mut cfg = p.base.clone();
            // 0.0 − x, not −x: λ = 0 gives per_object 0, not −0.
            let per_object = 0.0 - lambda * p.c0;
            cfg.set_per_object(per_object);
            let dir = work.join(lambda_dir(lambda));
            let pair = train_one(&cfg, a.train_seed, &dir)?;
            let rows = evaluate(
                &p,
                &cfg,
                Some(&pair),
                &[PolicyKind::Learned],
                &dir.join("eval"),
            )?;
            let rows: Vec<&SummaryRow> = rows.iter().collect();
            Ok(FrontierRow::pool(
                PolicyKind::Learned.name(),
                Some(lambda),
                Some(per_object),
                &rows,
            ))
        })
        .collect::<Result<_>>()?;

    let base_rows = evaluate(
        &p,
        &p.base,
        None,
        &PolicyKind::BASELINES,
        &work.join("baselines"),
    )?;
    let mut frontier = learned;
    for kind in PolicyKind::BASELINES {
        let rows: Vec<&SummaryRow> = base_rows
            .iter()
            .filter(|r| r.policy == kind.name())
            .collect();
        frontier.push(FrontierRow::pool(kind.name(), None, None, &rows));
    }

    let csv = work.join("frontier.csv");
    crate::io::write_csv(&csv, &frontier)?;
    super::plot::frontier(&csv, &work)?;
    stage.commit()?;
    Ok(SweepOutcome {
        rows: frontier,
        csv: a.out.join("frontier.csv"),
        png: a.out.join("frontier.png"),
        seconds: started.elapsed().as_secs_f64(),
    })
}

fn cell(x: Option<f64>, digits: usize) -> String {
    x.map(|v| format!("{v:.digits$}"))
        .unwrap_or_else(|| "–".into())
}

/// The frontier as a markdown table; the paper's λ = 1 is marked.
pub fn markdown(rows: &[FrontierRow]) -> String {
    let mut s = String::from(
        "| policy | λ | per_object | travel time (s) | tx objects/step | full objects/step | arrived | observed violations | true violations |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let lambda = match r.lambda {
            Some(1.0) => "1 (paper)".to_string(),
            Some(l) => l.to_string(),
            None => "–".into(),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {:.3} | {:.3} | {}/{} | {} | {} |\n",
            r.policy,
            lambda,
            r.per_object
                .map(|x| x.to_string())
                .unwrap_or_else(|| "–".into()),
            cell(r.travel_time, 1),
            r.tx_per_step,
            r.full_per_step,
            r.arrived,
            r.runs,
            r.observed_violations,
            r.true_violations
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambda_lists() {
        assert_eq!(lambdas("0, 0.5,1").unwrap(), vec![0.0, 0.5, 1.0]);
        for bad in ["", " ", "-1", "NaN", "inf", "1,,2", "x", "1,1"] {
            assert!(lambdas(bad).is_err(), "{bad:?}");
        }
        assert_eq!(lambda_dir(0.5), "lambda_0.5");
        assert_eq!(lambda_dir(1.0), "lambda_1");
    }

    #[test]
    fn worlds() {
        assert_eq!(World::parse("grid").unwrap(), World::Grid);
        assert_eq!(World::parse("line").unwrap(), World::Line);
        assert!(World::parse("sumo").is_err());
        assert!(World::parse("road").is_err());
    }
}
