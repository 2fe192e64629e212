//! `goalcom demo`: the main job on the embedded defaults. Trains the cell-road pair (paper
//! protocol) and evaluates it against the baselines; the same on the semantic grid; runs the
//! grid-trained pair and the baselines in SUMO on the default scenario at normal and dense
//! demand; draws the figures; writes `REPORT.md` and returns it.

use super::eval::EvalArgs;
use super::sumo::SumoArgs;
use crate::error::{Error, Result};
use crate::metrics::{aggregate, markdown_table, sumo_markdown_table};
use crate::sumo::bridge::Backend;
use std::path::{Path, PathBuf};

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

/// Runs the demo into `out` and returns the report text.
pub fn run(out: &Path) -> Result<String> {
    let started = std::time::Instant::now();
    let scenario = default_scenario()?;

    // Cell road.
    let line = out.join("line");
    let line_policy = line.join("train").join("policy.json");
    let trained = super::train::run_line(None, None, 1, &line.join("train"))?;
    let line_rows = super::eval::run_line(&EvalArgs {
        policy: &line_policy.to_string_lossy(),
        config: None,
        p_enter: "0.01,0.05",
        p_exit: "0.5",
        seeds: "1..5",
        out: &line.join("eval"),
    })?;
    let line_figs = super::plot::run(&line.join("eval"))?;

    // Semantic grid.
    let grid = out.join("grid");
    let grid_policy = grid.join("train").join("policy.json");
    let grid_trained = super::train::run_grid(None, None, 1, &grid.join("train"))?;
    let grid_rows = super::eval::run_grid(&EvalArgs {
        policy: &grid_policy.to_string_lossy(),
        config: None,
        p_enter: "0.35,0.45",
        p_exit: "",
        seeds: "1..5",
        out: &grid.join("eval"),
    })?;
    let grid_figs = super::plot::run(&grid.join("eval"))?;

    // SUMO: the grid-trained pair and the baselines, one simulation after another.
    let sumo = out.join("sumo");
    let mut sumo_rows = Vec::new();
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
                })?;
                sumo_rows.push((density.to_string(), row));
            }
        }
    }
    let sumo_figs = super::plot::run(&sumo)?;

    let report = format!(
        "# goalcom demo report\n\n\
         ## Cell road (paper §3)\n\n\
         Trained {} runs (seed 1) in {:.2} s ({} steps). Learned vehicle policy: {}. \
         The learned city sends in: {}.\n\n\
         Evaluation at P_exit = 0.5, seeds 1–5 (files in `line/eval/`):\n\n{}\n{}\n\
         ## Semantic grid (paper §4)\n\n\
         Trained {} runs (seed 1) in {:.3} s ({} steps). Learned vehicle policy: {}. \
         The learned city sends in: {}.\n\n\
         Evaluation at P_enter 0.35 and 0.45, seeds 1–5 (files in `grid/eval/`):\n\n{}\n{}\n\
         ## SUMO co-simulation (the grid-trained pair, unchanged)\n\n\
         Default scenario (`sumo/default`), SUMO seeds 1–5 (files in `sumo/`):\n\n{}\n{}\n\
         Whole demo: {:.1} s.\n",
        trained.policy.runs,
        trained.seconds,
        trained.trained.steps,
        trained.policy.vehicle.greedy_pairs().join(", "),
        sends(&trained.policy.city.greedy),
        markdown_table(&aggregate(&line_rows)),
        figures(out, &line_figs),
        grid_trained.policy.runs,
        grid_trained.seconds,
        grid_trained.trained.steps,
        grid_trained.policy.vehicle.greedy_pairs().join(", "),
        sends(&grid_trained.policy.city.greedy),
        markdown_table(&aggregate(&grid_rows)),
        figures(out, &grid_figs),
        sumo_markdown_table(&sumo_rows),
        figures(out, &sumo_figs),
        started.elapsed().as_secs_f64()
    );
    crate::io::write_atomic(&out.join("REPORT.md"), |w| w.write_all(report.as_bytes()))?;
    Ok(report)
}
