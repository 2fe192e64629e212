//! One run = one worker process (libsumo holds one simulation per process): this executable
//! with the run's subcommand (`sumo …` or `eval line|grid …`), writing into
//! `runs/.tmp-<hash>/`, renamed to `runs/<hash>/` when it succeeds (to `runs/<hash>.failed/`
//! when it fails), so a run killed half-way leaves only a `.tmp-` directory, which the next
//! attempt at that run removes. Up to `jobs` workers run at once, each watched by a thread.

use super::spec::Run;
use crate::error::{Error, Result};
use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

/// How a run ended.
#[derive(Clone, Debug)]
pub struct Finished {
    /// The worker's summary row (header → value); `None` if the run failed.
    pub summary: Option<HashMap<String, String>>,
    /// A failed run's one-line message.
    pub error: String,
    /// Wall-clock seconds of the worker.
    pub wall_seconds: f64,
    /// Where its files are (`runs/<hash>` or `runs/<hash>.failed`).
    pub dir: PathBuf,
}

/// Removes `dir` and everything in it, if it exists.
fn remove(dir: &Path) -> Result<()> {
    match fs::remove_dir_all(dir) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(dir, e)),
        _ => Ok(()),
    }
}

/// The last non-empty line of a worker's stderr, without the binary's `goalcom: error: `.
fn last_line(text: &str) -> Option<String> {
    let line = text.lines().map(str::trim).rfind(|l| !l.is_empty())?;
    Some(
        line.strip_prefix("goalcom: error: ")
            .unwrap_or(line)
            .to_string(),
    )
}

/// The row of `summary.csv` in `dir` whose `policy` is the run's kind.
fn summary_row(dir: &Path, run: &Run) -> std::result::Result<HashMap<String, String>, String> {
    let path = dir.join("summary.csv");
    let mut r = csv::Reader::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let header: Vec<String> = r
        .headers()
        .map_err(|e| format!("{}: {e}", path.display()))?
        .iter()
        .map(String::from)
        .collect();
    let want = run.kind().name();
    for rec in r.records() {
        let rec = rec.map_err(|e| format!("{}: {e}", path.display()))?;
        let row: HashMap<String, String> = header
            .iter()
            .cloned()
            .zip(rec.iter().map(String::from))
            .collect();
        if row.get("policy").map(String::as_str) == Some(want) {
            return Ok(row);
        }
    }
    Err(format!("{}: no row of policy {want}", path.display()))
}

/// Runs `run` as a worker (`exe`), its files under `runs_dir`. Only a failure to manage the
/// run's directories is an error; a failing worker is a [`Finished`] without summary.
pub fn execute(run: &Run, exe: &Path, runs_dir: &Path) -> Result<Finished> {
    let hash = run.hash();
    let tmp = runs_dir.join(format!(".tmp-{hash}"));
    let done = runs_dir.join(&hash);
    let failed = runs_dir.join(format!("{hash}.failed"));
    remove(&tmp)?;
    fs::create_dir_all(&tmp).map_err(|e| Error::io(&tmp, e))?;
    let out_path = tmp.join("stdout.txt");
    let err_path = tmp.join("stderr.txt");
    let open = |p: &Path| fs::File::create(p).map_err(|e| Error::io(p, e));
    let (out, err) = (open(&out_path)?, open(&err_path)?);
    let start = Instant::now();
    let status = Command::new(exe)
        .args(run.worker_args(&tmp))
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .status();
    let wall_seconds = start.elapsed().as_secs_f64();
    let stderr = fs::read_to_string(&err_path).unwrap_or_default();
    let result = match status {
        Err(e) => Err(format!("cannot start worker {}: {e}", exe.display())),
        Ok(s) if !s.success() => {
            Err(last_line(&stderr).unwrap_or_else(|| format!("worker ended with {s}")))
        }
        Ok(_) => summary_row(&tmp, run).map_err(|e| format!("worker wrote no usable summary: {e}")),
    };
    for p in [&out_path, &err_path] {
        if fs::metadata(p).is_ok_and(|m| m.len() == 0) {
            let _ = fs::remove_file(p);
        }
    }
    let (summary, error, dir) = match result {
        Ok(row) => (Some(row), String::new(), done),
        Err(e) => (None, e, failed),
    };
    remove(&runs_dir.join(&hash))?;
    remove(&runs_dir.join(format!("{hash}.failed")))?;
    fs::rename(&tmp, &dir).map_err(|e| Error::io(&dir, e))?;
    Ok(Finished {
        summary,
        error,
        wall_seconds,
        dir,
    })
}

/// Runs `runs` with up to `jobs` workers at once and calls `on_done` (on this thread, in order
/// of completion) for each. After an error (from `on_done` or from managing a run's directory)
/// no further run starts; the running ones finish and the first error is returned.
pub fn run_pool<F>(
    runs: &[&Run],
    jobs: usize,
    exe: &Path,
    runs_dir: &Path,
    mut on_done: F,
) -> Result<()>
where
    F: FnMut(&Run, Finished) -> Result<()>,
{
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, Result<Finished>)>();
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(runs.len().max(1)) {
            let tx = tx.clone();
            let (next, stop) = (&next, &stop);
            scope.spawn(move || loop {
                if stop.load(Ordering::SeqCst) {
                    break;
                }
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(run) = runs.get(i) else { break };
                if tx.send((i, execute(run, exe, runs_dir))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        let mut first: Option<Error> = None;
        for (i, finished) in rx {
            let r = finished.and_then(|f| on_done(runs[i], f));
            if let Err(e) = r {
                stop.store(true, Ordering::SeqCst);
                first.get_or_insert(e);
            }
        }
        first.map_or(Ok(()), Err)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_line() {
        assert_eq!(
            last_line("Warning: x\ngoalcom: error: sumo: bad\n\n").as_deref(),
            Some("sumo: bad")
        );
        assert_eq!(last_line(" \n"), None);
    }
}
