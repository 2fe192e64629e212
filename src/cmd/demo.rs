//! `goalcom demo`: the main job on the embedded defaults. Trains the cell-road pair (paper
//! protocol) and evaluates it against the baselines; the same on the semantic grid; runs the
//! grid-trained pair and the baselines in SUMO on the default scenario at normal and dense
//! demand; draws the figures; writes `REPORT.md` and returns it.

use super::args::{Probability, Seeds};
use super::cli_args::{Eval, Train};
use super::sumo::SumoArgs;
use crate::error::{Error, Result};
use crate::metrics::sumo_markdown_table;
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

/// The project's scenario folder (`sumo/default`), found like the Python runtime's project.
fn default_scenario() -> Result<PathBuf> {
    let root = crate::sumo::venv::Search::from_env()
        .project_root
        .ok_or_else(|| {
            Error::input(
                "demo",
                "cannot find the goalcom checkout (sumo/default/) from here",
            )
        })?;
    Ok(root.join("sumo").join("default"))
}

/// Trains the pair of `world` (seed 1), evaluates it against the baselines (seeds 1–5 at the
/// world's default densities), draws the figures, and returns the report's section.
fn world_section(out: &Path, world: WorldKind) -> Result<String> {
    let dir = out.join(world.name());
    let trained = Train {
        world,
        runs: None,
        seed: 1,
        config: None,
        out: dir.join("train"),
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
    let (heading, seconds, densities) = match world {
        WorldKind::Line => (
            "Cell road (paper §3)",
            format!("{:.2}", trained.seconds),
            "P_exit = 0.5",
        ),
        _ => (
            "Semantic grid (paper §4)",
            format!("{:.3}", trained.seconds),
            "P_enter 0.35 and 0.45",
        ),
    };
    let table = evaluated.table();
    Ok(format!(
        "## {heading}\n\n\
         Trained {} runs (seed 1) in {seconds} s ({} steps). Learned vehicle policy: {}. \
         The learned city sends in: {}.\n\n\
         Evaluation at {densities}, seeds 1–5 (files in `{}/eval/`):\n\n{table}\n{}\n",
        trained.file.runs,
        trained.steps,
        trained.file.vehicle.greedy_pairs().join(", "),
        sends(&trained.file.city.greedy),
        world.name(),
        figures(out, &figs),
    ))
}

/// Runs the grid-trained pair and the baselines in SUMO on the default scenario at normal and
/// dense demand, seeds 1–5, one simulation after another; returns the report's section.
fn sumo_section(out: &Path, scenario: &Path, grid_policy: &Path) -> Result<String> {
    let sumo = out.join("sumo");
    let mut rows = Vec::new();
    for density in ["normal", "dense"] {
        for policy in [
            grid_policy.to_string_lossy().into_owned(),
            "optimal".into(),
            "full".into(),
            "silent".into(),
        ] {
            for seed in 1..=5 {
                let row = super::sumo::run(&SumoArgs {
                    config: scenario.join(format!("{density}.sumocfg")),
                    policy: policy.clone(),
                    vehicle: None,
                    ev: "ev".into(),
                    demand: None,
                    seed,
                    backend: Backend::Libsumo,
                    out: sumo.join(density),
                    sumo_options: Vec::new(),
                    loss: None,
                    latency: None,
                    free_space: false,
                    grid_config: None,
                    signal_blind: false,
                })?;
                rows.push((density.to_string(), row));
            }
        }
    }
    let figs = super::plot::run(&sumo)?;
    Ok(format!(
        "## SUMO co-simulation (the grid-trained pair, unchanged)\n\n\
         Default scenario (`sumo/default`), SUMO seeds 1–5 (files in `sumo/`):\n\n{}\n{}\n",
        sumo_markdown_table(&rows),
        figures(out, &figs),
    ))
}

/// Runs the demo into `out`, writes `out/REPORT.md` and returns its text.
pub fn run(out: &Path) -> Result<String> {
    let started = std::time::Instant::now();
    let scenario = default_scenario()?;
    let line = world_section(out, WorldKind::Line)?;
    let grid = world_section(out, WorldKind::Grid)?;
    let grid_policy = out.join("grid").join("train").join("policy.json");
    let sumo = sumo_section(out, &scenario, &grid_policy)?;
    let report = format!(
        "# goalcom demo report\n\n{line}{grid}{sumo}Whole demo: {:.1} s.\n",
        started.elapsed().as_secs_f64()
    );
    crate::io::write_atomic(&out.join("REPORT.md"), |w| w.write_all(report.as_bytes()))?;
    Ok(report)
}
