//! `goalcom demo`: the main job on the embedded defaults. Trains the cell-road pair (paper
//! protocol) and evaluates it against the baselines; the same on the semantic grid, once at
//! the paper's values and once with the reproducing variant (`configs/grid-reproduce.toml`);
//! runs both grid-trained pairs and the baselines in SUMO on the default scenario at normal
//! and dense demand; draws the figures; writes `REPORT.md` (both side by side, a glossary and
//! what does not reproduce; see `demo_text`) and returns it.

use super::args::{Probability, Seeds};
use super::cli_args::{Eval, Train};
use super::sumo::SumoArgs;
use crate::error::{Error, Result};
use crate::metrics::{sumo_markdown_table, SummaryRow};
use crate::sumo::bridge::Backend;
use crate::world::WorldKind;
use std::fmt;
use std::path::{Path, PathBuf};

/// `goalcom demo`.
#[derive(clap::Args)]
pub struct DemoArgs {
    /// Output directory.
    #[arg(long, default_value = "out/demo")]
    pub out: PathBuf,
}

impl DemoArgs {
    /// Runs the demo and returns its report.
    pub fn run(self) -> Result<DemoReport> {
        let text = run(&self.out)?;
        Ok(DemoReport {
            text,
            report: self.out.join("REPORT.md"),
        })
    }
}

/// The demo's report (the text of `REPORT.md`) and where it went.
pub struct DemoReport {
    /// `REPORT.md`'s text.
    pub text: String,
    /// `REPORT.md`.
    pub report: PathBuf,
}

impl fmt::Display for DemoReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}\nwrote {}\n", self.text, self.report.display())
    }
}

impl super::report::Report for DemoReport {}

fn sends(map: &serde_json::Map<String, serde_json::Value>) -> String {
    let v: Vec<String> = map
        .iter()
        .filter(|(_, a)| a.as_str() != Some("none"))
        .map(|(s, a)| format!("`{s}` → {}", a.as_str().unwrap_or("?")))
        .collect();
    if v.is_empty() {
        "no state".into()
    } else {
        v.join(", ")
    }
}

/// Markdown image lines for the PNGs, relative to `out`.
fn figures(out: &Path, pngs: &[PathBuf]) -> String {
    pngs.iter()
        .map(|p| {
            let rel = p.strip_prefix(out).unwrap_or(p);
            format!("![{}]({})\n", rel.display(), rel.display())
        })
        .collect()
}

/// The goalcom checkout (where `sumo/default/` and `configs/` are), found like the Python
/// runtime's project.
fn project_root() -> Result<PathBuf> {
    crate::sumo::venv::Search::from_env()
        .project_root
        .ok_or_else(|| {
            Error::input(
                "demo",
                "cannot find the goalcom checkout (sumo/default/) from here",
            )
        })
}

/// A trained-and-evaluated pair of one world and config: its report section and rows.
struct Section {
    text: String,
    rows: Vec<SummaryRow>,
}

/// Trains the pair of `world` (seed 1) with `config` (None: the paper's values) into
/// `out/<dir>`, evaluates it against the baselines (seeds 1–5 at the world's default
/// densities), draws the figures, and returns the report's section.
fn world_section(
    out: &Path,
    world: WorldKind,
    (dir, heading): (&str, &str),
    config: Option<PathBuf>,
) -> Result<Section> {
    let dir = out.join(dir);
    let trained = Train {
        world,
        runs: None,
        seed: 1,
        config,
        out: dir.join("train"),
        sumo: Default::default(),
    }
    .run()?;
    let evaluated = Eval {
        world,
        policy: trained.policy.to_string_lossy().into_owned(),
        p_enter: None,
        p_exit: vec![Probability(0.5)],
        seeds: "1..5".parse::<Seeds>()?,
        config: None,
        out: dir.join("eval"),
    }
    .run()?;
    let figs = super::plot::run(&dir.join("eval"))?;
    let (seconds, densities) = match world {
        WorldKind::Line => (format!("{:.2}", trained.seconds), "P_exit = 0.5"),
        _ => (format!("{:.3}", trained.seconds), "P_enter 0.35 and 0.45"),
    };
    let rel = dir.strip_prefix(out).unwrap_or(&dir).display().to_string();
    let text = format!(
        "## {heading}\n\n\
         Trained {} runs (seed 1) in {seconds} s ({} steps). Learned vehicle policy: {}. \
         The learned city sends in: {}.\n\n\
         Evaluation at {densities}, seeds 1–5 (files in `{rel}/eval/`):\n\n{}\n{}\n",
        trained.file.runs,
        trained.steps,
        trained.file.vehicle.greedy_pairs().join(", "),
        sends(&trained.file.city.greedy),
        evaluated.table(),
        figures(out, &figs),
    );
    Ok(Section {
        text,
        rows: evaluated.rows,
    })
}

/// The SUMO runs of one pair: the pair, then `baselines` (with the pair's grid config), at
/// normal and dense demand, seeds 1–5, one after another; (density, row) each.
fn sumo_rows(
    out: &Path,
    scenario: &Path,
    (policy, config): (&Path, Option<&Path>),
    baselines: &[&str],
) -> Result<Vec<(String, SummaryRow)>> {
    let mut rows = Vec::new();
    for density in ["normal", "dense"] {
        let policies = std::iter::once((policy.to_string_lossy().into_owned(), None))
            .chain(baselines.iter().map(|b| (b.to_string(), config)));
        for (policy, config) in policies {
            for seed in 1..=5 {
                let row = super::sumo::run(&SumoArgs {
                    config: scenario.join(format!("{density}.sumocfg")),
                    policy: policy.clone(),
                    vehicle: None,
                    ev: "ev".into(),
                    demand: None,
                    seed,
                    backend: Backend::Libsumo,
                    out: out.join(density),
                    sumo_options: Vec::new(),
                    loss: None,
                    latency: None,
                    free_space: false,
                    grid_config: config.map(Path::to_path_buf),
                    signal_blind: false,
                    perception: Default::default(),
                    misses: false,
                })?;
                rows.push((density.to_string(), row));
            }
        }
    }
    Ok(rows)
}

/// How the report names the straight road.
const DEFAULT_SCENARIO: &str = "Default scenario (`sumo/default`)";

/// The SUMO section of one pair (its table and figures) and its rows.
fn sumo_section(
    out: &Path,
    (dir, heading, scenario): (&str, &str, &str),
    rows: Vec<(String, SummaryRow)>,
) -> Result<(String, Vec<(String, SummaryRow)>)> {
    let figs = super::plot::run(&out.join(dir))?;
    let text = format!(
        "## {heading}\n\n\
         {scenario}, SUMO seeds 1–5 (files in `{dir}/`):\n\n{}\n{}\n",
        sumo_markdown_table(&rows),
        figures(out, &figs),
    );
    Ok((text, rows))
}

/// The variant's pair and the baselines on the real network `sumo/city`: its section.
fn city_section(out: &Path, root: &Path, policy: &Path, variant: &Path) -> Result<String> {
    let rows = sumo_rows(
        &out.join("sumo-city"),
        &root.join("sumo").join("city"),
        (policy, Some(variant)),
        &["optimal", "full", "silent"],
    )?;
    let (text, _) = sumo_section(
        out,
        (
            "sumo-city",
            "SUMO co-simulation on a real network: the reproducing variant",
            "A real OSM network (`sumo/city`: 330 m of Rudower Chaussee, Berlin-Adlershof, from \
             SUMO's own DRT example; a signalised junction, mid-block crossings, car traffic)",
        ),
        rows,
    )?;
    Ok(text)
}

/// Runs the demo into `out`, writes `out/REPORT.md` and returns its text.
pub fn run(out: &Path) -> Result<String> {
    let started = std::time::Instant::now();
    let root = project_root()?;
    let scenario = root.join("sumo").join("default");
    let variant = root.join("configs").join("grid-reproduce.toml");
    let line = world_section(out, WorldKind::Line, ("line", "Cell road (paper §3)"), None)?;
    let grid = world_section(
        out,
        WorldKind::Grid,
        ("grid", "Semantic grid (paper §4), the paper's values"),
        None,
    )?;
    let reproduce = world_section(
        out,
        WorldKind::Grid,
        (
            "grid-reproduce",
            "Semantic grid, the reproducing variant (`configs/grid-reproduce.toml`)",
        ),
        Some(variant.clone()),
    )?;
    let policy = |dir: &str| out.join(dir).join("train").join("policy.json");
    let paper_rows = sumo_rows(
        &out.join("sumo"),
        &scenario,
        (&policy("grid"), None),
        &["optimal", "full", "silent"],
    )?;
    let variant_rows = sumo_rows(
        &out.join("sumo-reproduce"),
        &scenario,
        (&policy("grid-reproduce"), Some(&variant)),
        &["optimal"],
    )?;
    let (sumo, paper_rows) = sumo_section(
        out,
        (
            "sumo",
            "SUMO co-simulation: the paper's values (the grid-trained pair, unchanged)",
            DEFAULT_SCENARIO,
        ),
        paper_rows,
    )?;
    let (sumo_variant, variant_rows) = sumo_section(
        out,
        (
            "sumo-reproduce",
            "SUMO co-simulation: the reproducing variant",
            DEFAULT_SCENARIO,
        ),
        variant_rows,
    )?;
    let city = city_section(out, &root, &policy("grid-reproduce"), &variant)?;
    let side = text::side_by_side((&grid.rows, &reproduce.rows), (&paper_rows, &variant_rows));
    let report = format!(
        "# goalcom demo report\n\n{}{side}{}{}{}{}{}{}{}{}Whole demo: {:.1} s.\n",
        text::INTRO,
        text::GLOSSARY,
        line.text,
        grid.text,
        reproduce.text,
        sumo,
        sumo_variant,
        city,
        text::not_reproduced(&grid.rows, &paper_rows),
        started.elapsed().as_secs_f64()
    );
    crate::io::write_atomic(&out.join("REPORT.md"), |w| w.write_all(report.as_bytes()))?;
    Ok(report)
}

/// The parts of `REPORT.md` that explain it: introduction, glossary, the side-by-side table of
/// the paper's values and the variant, and what does not reproduce (numbers of this run).
mod text {
    use crate::metrics::{aggregate, aggregate_labelled, cell, cell2, percent, Aggregate};
    use crate::metrics::{PolicyKind, SummaryRow};

    pub const INTRO: &str = "\
goalcom reproduces the paper's cooperative-driving case study: a smart city (cameras) and an \
ego vehicle (EV) learn, by tabular Q-learning, what the city should send and how fast the EV \
should drive. This report trains and evaluates both on the paper's 1D cell road and 2D \
semantic grid, then drives SUMO's EV with the grid-trained pair. The grid is run twice: with \
the paper's values, where one claim does not reproduce, and with the reproducing variant \
`configs/grid-reproduce.toml` (three values changed; docs/results.md says why).\n\n";

    pub const GLOSSARY: &str = "\
## Glossary\n\n\
- **learned**: the trained pair (greedy city and vehicle policies of `policy.json`).\n\
- **optimal**: the paper's optimal expected policy: Table 1 vehicle; the city sends the \
nearest pedestrian ahead of the EV while the EV is in the cameras' range.\n\
- **full**: full transmission, the paper's baseline: Table 1 vehicle; the city sends every \
object every camera sees, every step (grid and SUMO; on the cell road, every pedestrian the \
city sees ahead of the EV while it is in range: counting all 5,500 city cells every step \
would make an evaluation about ten times slower). Every run's `full objects/step` is what \
full transmission would have sent over that run's own steps, so `objects vs full` compares \
equal work.\n\
- **silent**: Table 1 vehicle; the city sends nothing.\n\
- **cpm**, **periodic** (grid and SUMO, not run here): the city follows ETSI CPM generation rules, \
or broadcasts everything at 10 Hz.\n\
- **Vehicle states (Table 1)**: the nearest known pedestrian ahead is unknown (**S0**: slow), \
within `near` (**S1**: idle), between `near` and `far` (**S2**: slow), beyond `far` (**S3**: \
fast). Grid: near 4 m, far 8 m; cell road: 1 and 5 cells.\n\
- **City states** such as `in:d>8`: where the EV is (`before`, `in`, `after` the cameras' \
range) and how far the nearest pedestrian the cameras see ahead of it is (`none`, `d<=2`, \
`d<=4`, `d<=8`, `d>8`, in metres; cells on the cell road).\n\
- **Violations**: steps whose judged distance to a pedestrian ahead is below D_min (3 m; 1 \
cell), *observed* against the pedestrians the EV knew of, *true* against all of them.\n\
- **Severity** (grid and SUMO, against the EV's 5 m × 1.8 m body): a **close pass** is a step \
whose body-to-person distance falls below 1 m; a **conflict** is an encounter whose \
time-to-collision (**TTC**, both at constant velocity) falls below 1.5 s; rates per km driven. \
**SUMO collisions** are SUMO's own EV–person collision reports.\n\
- **Units**: cell-road travel times are in steps (one cell per step is slow); grid and SUMO \
travel times in seconds.\n\n";

    fn find<'a>(aggs: &'a [(String, Aggregate)], policy: &str, at: &str) -> Option<&'a Aggregate> {
        aggs.iter()
            .find(|(l, a)| a.policy == policy && l == at)
            .map(|(_, a)| a)
    }

    fn grid_labelled(rows: &[SummaryRow]) -> Vec<(String, Aggregate)> {
        aggregate(rows)
            .into_iter()
            .map(|a| (format!("P_enter {}", a.p_enter.unwrap_or(f64::NAN)), a))
            .collect()
    }

    fn side_row(world: &str, values: &str, at: &str, aggs: &[(String, Aggregate)]) -> String {
        let (Some(l), Some(o)) = (find(aggs, "learned", at), find(aggs, "optimal", at)) else {
            return String::new();
        };
        let outside = l.true_violations_outside;
        format!(
            "| {world} | {at} | {values} | {} | {} | {} | {} | {} ({}) | {} | {} | {} |\n",
            cell(l.travel_time),
            cell(o.travel_time),
            percent(l.tx_objects, l.full_objects),
            percent(l.tx_bytes, l.full_bytes),
            cell2(l.per_km(Some(l.true_violations))),
            cell2(l.per_km(outside)),
            cell2(l.per_km(l.close_passes)),
            cell2(l.per_km(l.conflicts)),
            cell2(l.per_km(l.sumo_collisions)),
        )
    }

    /// SUMO rows with their demand label.
    type Labelled = [(String, SummaryRow)];

    /// The learned pair of each config against optimal, on the grid and in SUMO.
    pub fn side_by_side(
        (grid, variant): (&[SummaryRow], &[SummaryRow]),
        (sumo, sumo_variant): (&Labelled, &Labelled),
    ) -> String {
        let mut s = String::from(
            "## The paper's values and the reproducing variant, side by side\n\n\
             The learned pair of each (seed 1), evaluated on seeds 1–5. Objects and bytes are \
             against what full transmission would have sent over the same steps.\n\n\
             | world | density | values | learned travel time (s) | optimal travel time (s) | \
             objects vs full | bytes vs full | true violations/km (outside camera range) | \
             close passes/km | conflicts/km | SUMO collisions/km |\n\
             |---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        let (g, v) = (grid_labelled(grid), grid_labelled(variant));
        let (sp, sv) = (aggregate_labelled(sumo), aggregate_labelled(sumo_variant));
        for at in ["P_enter 0.35", "P_enter 0.45"] {
            s.push_str(&side_row("grid", "paper", at, &g));
            s.push_str(&side_row("grid", "variant", at, &v));
        }
        for at in ["normal", "dense"] {
            s.push_str(&side_row("SUMO", "paper", at, &sp));
            s.push_str(&side_row("SUMO", "variant", at, &sv));
        }
        s.push('\n');
        s
    }

    /// "What does not reproduce", with this run's numbers.
    pub fn not_reproduced(grid: &[SummaryRow], sumo: &[(String, SummaryRow)]) -> String {
        let (g, sp) = (grid_labelled(grid), aggregate_labelled(sumo));
        let time = |aggs: &[(String, Aggregate)], at: &str| {
            let t = |p: PolicyKind| find(aggs, p.name(), at).and_then(|a| a.travel_time);
            format!(
                "{at}: learned {} s, optimal {} s",
                cell(t(PolicyKind::Learned)),
                cell(t(PolicyKind::Optimal))
            )
        };
        let sum = |p: PolicyKind, f: &dyn Fn(&Aggregate) -> Option<u64>| -> u64 {
            g.iter()
                .chain(&sp)
                .filter(|(_, a)| a.policy == p.name())
                .filter_map(|(_, a)| f(a))
                .sum()
        };
        let outside = |p| sum(p, &|a| a.true_violations_outside);
        let collisions = |p| sum(p, &|a| a.sumo_collisions);
        format!(
            "## What does not reproduce\n\n\
             At the paper's values (Table 4's rewards, a 2 m onboard sensor, D_min = 3 m) the grid \
             vehicle learns S0 → **fast**, not slow: a blind 5 m move meets an unseen pedestrian \
             so rarely that +15 beats +5 despite −200, which is the correct optimum of the MDP \
             the paper states. So the learned pair is much faster than the optimal expected \
             policy instead of within 2 % (grid) or 5 % (SUMO) of it ({}; {}; SUMO {}; {}). Its \
             speed is not free: in this report's grid and SUMO runs it had {} true violations \
             outside the cameras' range (optimal: {}) and {} EV–person collisions reported by \
             SUMO (optimal: {}); docs/results.md measures the same over 500 grid seeds and 100 \
             SUMO seeds per density. The reproducing variant above learns Table 1 and drives \
             exactly as optimal.\n\n",
            time(&g, "P_enter 0.35"),
            time(&g, "P_enter 0.45"),
            time(&sp, "normal"),
            time(&sp, "dense"),
            outside(PolicyKind::Learned),
            outside(PolicyKind::Optimal),
            collisions(PolicyKind::Learned),
            collisions(PolicyKind::Optimal),
        )
    }
}
