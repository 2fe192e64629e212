//! `goalcom merge DIR… --out DIR`: combines the `results.csv` of shards of one plan into one.
//! Results of different plans are refused; a key present twice with the same values is kept
//! once (a duplicate), a key ok in one input and failed in another keeps the ok row, and a key
//! ok twice with different values (apart from `wall_seconds`) is a conflict: an error listing
//! the keys, and nothing is written.

use crate::batch::results::{self, MergeReport};
use crate::error::Result;
use std::path::{Path, PathBuf};

/// Merges `inputs` (batch output directories or `results.csv` files) into
/// `out/results.csv`; returns what was found.
/// The notes go to stderr: duplicates, recovered failures, cut-short inputs.
pub fn run(inputs: &[PathBuf], out: &Path) -> Result<MergeReport> {
    let report = results::merge(inputs)?;
    for p in &report.partial {
        eprintln!(
            "merge: {}: its last line was cut short (a killed write) and is left out",
            p.display()
        );
    }
    for k in &report.duplicates {
        eprintln!("merge: duplicate (same values, kept once): {k}");
    }
    for k in &report.recovered {
        eprintln!("merge: failed in one input, ok in another (ok kept): {k}");
    }
    crate::io::ensure_dir(out)?;
    results::write_all(&out.join("results.csv"), report.rows.iter())?;
    Ok(report)
}

/// One line on what `run` did.
pub fn summary(report: &MergeReport, inputs: usize, out: &Path) -> String {
    let failed = report
        .rows
        .iter()
        .filter(|r| r.get("status") != "ok")
        .count();
    format!(
        "merged {} inputs of plan {}: {} runs ({} ok, {} failed), {} duplicate(s) kept once; wrote {}\n",
        inputs,
        report.plan,
        report.rows.len(),
        report.rows.len() - failed,
        failed,
        report.duplicates.len(),
        out.join("results.csv").display()
    )
}
