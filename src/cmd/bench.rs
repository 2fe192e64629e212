//! `goalcom bench line|grid`: times the training protocol. Line: with the lazy sampler and, over a few
//! runs, with the dense reference sampler; prints steps per second and the ratio.

use crate::error::Result;
use crate::road::cells::{DenseCells, LazyCells};
use crate::road::config::LineConfig;
use crate::road::train::train_with;
use std::time::Instant;

/// One timed training.
pub struct Timing {
    /// Sampler name.
    pub sampler: &'static str,
    /// Runs trained.
    pub runs: u32,
    /// Steps taken.
    pub steps: u64,
    /// Wall seconds.
    pub seconds: f64,
}

impl Timing {
    /// Steps per second.
    pub fn rate(&self) -> f64 {
        self.steps as f64 / self.seconds
    }
}

/// Times `runs` training runs with the lazy sampler and `dense_runs` with the dense one.
pub fn line(runs: u32, dense_runs: u32, seed: u64) -> Result<Vec<Timing>> {
    let mut cfg = LineConfig::default();
    let mut out = Vec::new();
    cfg.training.runs = runs;
    let t = Instant::now();
    let lazy = train_with(&cfg, seed, LazyCells::new())?;
    out.push(Timing {
        sampler: "lazy",
        runs,
        steps: lazy.steps,
        seconds: t.elapsed().as_secs_f64(),
    });
    if dense_runs > 0 {
        cfg.training.runs = dense_runs;
        let t = Instant::now();
        let dense = train_with(&cfg, seed, DenseCells::new())?;
        out.push(Timing {
            sampler: "dense",
            runs: dense_runs,
            steps: dense.steps,
            seconds: t.elapsed().as_secs_f64(),
        });
    }
    Ok(out)
}

/// Times `runs` runs of the semantic-grid training protocol.
pub fn grid(runs: u32, seed: u64) -> Result<Timing> {
    let mut cfg = crate::grid::config::GridConfig::default();
    cfg.training.runs = runs;
    let t = Instant::now();
    let trained = crate::grid::train::train(&cfg, seed)?;
    Ok(Timing {
        sampler: "grid",
        runs,
        steps: trained.steps,
        seconds: t.elapsed().as_secs_f64(),
    })
}
