//! `goalcom demo`: the main job on the embedded defaults. Trains the cell-road pair (paper
//! protocol), evaluates it against the baselines; then the same on the semantic grid (seed 1,
//! P_enter 0.35 and 0.45, seeds 1–5); writes `REPORT.md` and prints the tables.

use super::eval::EvalArgs;
use crate::error::Result;
use crate::metrics::{aggregate, markdown_table};
use std::path::Path;

/// Runs the demo into `out` and returns the report text.
pub fn run(out: &Path) -> Result<String> {
    let line = out.join("line");
    let started = std::time::Instant::now();
    let trained = super::train::run_line(None, None, 1, &line.join("train"))?;
    let greedy = &trained.policy.vehicle.greedy;
    let rows = super::eval::run_line(&EvalArgs {
        policy: &line.join("train").join("policy.json").to_string_lossy(),
        config: None,
        p_enter: "0.01,0.05",
        p_exit: "0.5",
        seeds: "1..5",
        out: &line.join("eval"),
    })?;
    let table = markdown_table(&aggregate(&rows));
    let city_sends: Vec<String> = trained
        .policy
        .city
        .greedy
        .iter()
        .filter(|(_, a)| a.as_str() != Some("none"))
        .map(|(s, a)| format!("{s} → {}", a.as_str().unwrap_or("?")))
        .collect();
    let grid = out.join("grid");
    let grid_trained = super::train::run_grid(None, None, 1, &grid.join("train"))?;
    let grid_rows = super::eval::run_grid(&EvalArgs {
        policy: &grid.join("train").join("policy.json").to_string_lossy(),
        config: None,
        p_enter: "0.35,0.45",
        p_exit: "",
        seeds: "1..5",
        out: &grid.join("eval"),
    })?;
    let grid_table = markdown_table(&aggregate(&grid_rows));
    let in_range: u32 = grid_rows
        .iter()
        .filter(|r| r.policy == "learned")
        .filter_map(|r| r.observed_violations_in_range)
        .sum();
    let grid_section = format!(
        "\n## Semantic grid (paper §4)\n\nTrained {} runs (seed 1) in {:.3} s ({} steps). \
         Learned vehicle policy: {}.\n\n\
         Evaluation at P_enter 0.35 and 0.45, seeds 1–5 (files in `grid/eval/`; learned \
         observed violations inside the cameras' range: {in_range}):\n\n{}",
        grid_trained.policy.runs,
        grid_trained.seconds,
        grid_trained.trained.steps,
        grid_trained
            .policy
            .vehicle
            .greedy
            .iter()
            .map(|(s, a)| format!("{s}→{}", a.as_str().unwrap_or("?")))
            .collect::<Vec<_>>()
            .join(", "),
        grid_table
    );
    let report = format!(
        "# goalcom demo report\n\n## Cell road (paper §3)\n\nTrained {} runs (seed 1) in {:.2} s ({} steps). \
         Learned vehicle policy: {}. Learned city sends in: {}.\n\n\
         Evaluation at P_exit = 0.5, seeds 1–5 (files in `line/eval/`):\n\n{}\n\
         {}\nWhole demo: {:.1} s.\n",
        trained.policy.runs,
        trained.seconds,
        trained.trained.steps,
        greedy
            .iter()
            .map(|(s, a)| format!("{s}→{}", a.as_str().unwrap_or("?")))
            .collect::<Vec<_>>()
            .join(", "),
        if city_sends.is_empty() { "no state".to_string() } else { city_sends.join(", ") },
        table,
        grid_section,
        started.elapsed().as_secs_f64()
    );
    crate::io::write_atomic(&out.join("REPORT.md"), |w| w.write_all(report.as_bytes()))?;
    Ok(report)
}
