//! `goalcom plot DIR`: redraws the paper's figures (Figs. 4–6 and 10–12, and a per-seed
//! summary) from the CSVs of an evaluation, by running `python/plot.py` (matplotlib) with the
//! project venv's Python. What each figure shows is in the docstring of `python/plot.py`.
//!
//! This runs Python as a child process, not through the embedded interpreter of `crate::sumo`:
//! plotting needs no libsumo state, and a child keeps matplotlib out of the process.

use crate::error::{Error, Result};
use crate::sumo::venv::{self, Search};
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// Error context of every failure here.
const CONTEXT: &str = "plot";
/// The script, relative to the project root.
pub const SCRIPT: &str = "python/plot.py";

/// Optional overrides of `python/plot.py`'s defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlotOptions {
    /// Where the PNGs go (default: `DIR/figures`).
    pub out: Option<PathBuf>,
    /// The city range `[A, B]` in position units (default: cell road 2000–7500 cells; grid
    /// 60–180 m; SUMO the stretch of the EV's path its scenario's cameras cover).
    pub range: Option<(f64, f64)>,
    /// D_min in position units (default: cell road 1 cell; grid and SUMO 3 m).
    pub d_min: Option<f64>,
}

/// `goalcom plot`.
#[derive(clap::Args)]
pub struct PlotArgs {
    /// Output directory of `goalcom eval` (or a parent of several, e.g. one per density).
    #[arg(required_unless_present = "animate")]
    pub dir: Option<PathBuf>,
    /// Where the PNGs go (default: DIR/figures); with --animate, the GIF (default:
    /// objects_<stem>.gif beside the log).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Animate one run instead: its objects log objects_<stem>.csv (of `goalcom sumo
    /// --objects` or `eval grid --objects`; the .json scene and trace_<stem>.csv beside it)
    /// becomes a GIF of the road from above (python/animate.py).
    #[arg(long, value_name = "OBJECTS_CSV", conflicts_with_all = ["dir", "range", "dmin"])]
    pub animate: Option<PathBuf>,
    /// City range A,B in position units (default: line 2000,7500; grid 60,180; SUMO the
    /// stretch of the EV's path its scenario's cameras cover).
    #[arg(long, num_args = 2, value_delimiter = ',')]
    pub range: Option<Vec<f64>>,
    /// D_min in position units (default: line 1; grid and SUMO 3).
    #[arg(long)]
    pub dmin: Option<f64>,
}

impl PlotArgs {
    /// Draws the figures and reports the files written.
    pub fn run(self) -> Result<Written> {
        if let Some(objects) = &self.animate {
            return animate(objects, self.out.as_deref()).map(|gif| Written(vec![gif]));
        }
        let dir = self.dir.unwrap_or_default(); // clap requires it without --animate
        let range = match self.range.as_deref() {
            Some(&[a, b]) => Some((a, b)),
            _ => None,
        };
        let options = PlotOptions {
            out: self.out,
            range,
            d_min: self.dmin,
        };
        run_with(&dir, &options).map(Written)
    }
}

/// The files a command wrote, one `wrote PATH` line each.
pub struct Written(pub Vec<PathBuf>);

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0
            .iter()
            .try_for_each(|p| writeln!(f, "wrote {}", p.display()))
    }
}

impl super::report::Report for Written {}

/// Plots `dir` with the defaults into `dir/figures`; returns the PNGs written.
pub fn run(dir: &Path) -> Result<Vec<PathBuf>> {
    run_with(dir, &PlotOptions::default())
}

/// Plots `dir` with `options`; returns the PNGs written, in the order they were written.
pub fn run_with(dir: &Path, options: &PlotOptions) -> Result<Vec<PathBuf>> {
    let mut args: Vec<OsString> = vec![dir.into()];
    if let Some(out) = &options.out {
        args.push("--out".into());
        args.push(out.into());
    }
    if let Some((a, b)) = options.range {
        args.push(format!("--range={a},{b}").into());
    }
    if let Some(d) = options.d_min {
        args.push(format!("--dmin={d}").into());
    }
    script(&args, dir)
}

/// Draws the λ trade-off of `goalcom sweep lambda` from its `frontier.csv` into
/// `out/frontier.png` (`plot.py --frontier CSV --out OUT`); returns the PNGs written.
pub fn frontier(csv: &Path, out: &Path) -> Result<Vec<PathBuf>> {
    script(
        &["--frontier".into(), csv.into(), "--out".into(), out.into()],
        csv,
    )
}

/// Draws the loss/latency sweep of `goalcom sweep channel` from its `channel.csv` into
/// `out/channel.png` (`plot.py --channel CSV --out OUT`): travel time and true violations
/// against the loss, one line per latency and policy. Returns the PNG written.
pub fn channel(csv: &Path, out: &Path) -> Result<PathBuf> {
    let written = script(
        &["--channel".into(), csv.into(), "--out".into(), out.into()],
        csv,
    )?;
    written.into_iter().next().ok_or_else(|| {
        Error::input(
            CONTEXT,
            format!("{SCRIPT} --channel {} wrote no figure", csv.display()),
        )
    })
}

/// The fleet figure's script, relative to the project root.
pub const FLEET: &str = "python/fleet_plot.py";

/// Draws the figure of `goalcom sweep fleet` from its `fleet.csv` into `out/fleet.png`
/// (`python/fleet_plot.py CSV --out OUT`); returns the PNG written.
pub fn fleet(csv: &Path, out: &Path) -> Result<PathBuf> {
    let written = run_script(FLEET, &[csv.into(), "--out".into(), out.into()], csv)?;
    written.into_iter().next().ok_or_else(|| {
        Error::input(
            CONTEXT,
            format!("{FLEET} {} wrote no figure", csv.display()),
        )
    })
}

/// The animation script, relative to the project root.
pub const ANIMATE: &str = "python/animate.py";

/// Animates one run from its objects log (`python/animate.py OBJECTS [--out GIF]`) into `out`
/// (default: `objects_<stem>.gif` beside the log); returns the GIF written.
pub fn animate(objects: &Path, out: Option<&Path>) -> Result<PathBuf> {
    if !objects.is_file() {
        return Err(Error::input(
            format!("--animate {}", objects.display()),
            "no such file (an objects_<stem>.csv of `goalcom sumo --objects`)",
        ));
    }
    let mut args: Vec<OsString> = vec![objects.into()];
    if let Some(out) = out {
        args.push("--out".into());
        args.push(out.into());
    }
    let written = run_script(ANIMATE, &args, objects)?;
    written.into_iter().next().ok_or_else(|| {
        Error::input(
            CONTEXT,
            format!("{ANIMATE} {} wrote no animation", objects.display()),
        )
    })
}

/// Animates every objects log (`objects_*.csv`) in `dir`, in name order; returns the GIFs.
pub fn animate_dir(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut logs: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("objects_") && n.ends_with(".csv"))
        })
        .collect();
    logs.sort();
    logs.iter().map(|p| animate(p, None)).collect()
}

/// Runs `python/plot.py args…` with the venv's Python; `input` names what is plotted in a
/// crash's error line. Returns the paths of the script's `wrote <path>` lines.
fn script(args: &[OsString], input: &Path) -> Result<Vec<PathBuf>> {
    run_script(SCRIPT, args, input)
}

/// Runs the project script `name` (`python/…`) with `args`, as [`script`] does.
fn run_script(name: &str, args: &[OsString], input: &Path) -> Result<Vec<PathBuf>> {
    let search = Search::from_env();
    let Some(root) = search.project_root.clone() else {
        return Err(Error::input(
            CONTEXT,
            format!(
                "cannot find {name}: no goalcom checkout at or above the current directory, \
                 nor at {}",
                env!("CARGO_MANIFEST_DIR")
            ),
        ));
    };
    let script = root.join(name);
    if !script.is_file() {
        return Err(Error::input(
            CONTEXT,
            format!("{} is missing", script.display()),
        ));
    }
    let python = venv::locate_or_install(&search)?.python();
    let mut cmd = Command::new(&python);
    cmd.arg(&script).args(args);
    let out = cmd
        .env("MPLBACKEND", "Agg")
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .stdin(Stdio::null())
        .output()
        .map_err(|e| Error::input(CONTEXT, format!("cannot run {} ({e})", python.display())))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        // The script reports an input problem on one line `plot.py: <problem>` (exit code 2); a
        // crash ends with the traceback's last line. Either way the last line says what broke.
        let last = stderr
            .lines()
            .map(str::trim)
            .rfind(|l| !l.is_empty())
            .unwrap_or("no output");
        let prefix = format!("{}: ", name.rsplit('/').next().unwrap_or(name));
        let problem = match (out.status.code(), last.strip_prefix(prefix.as_str())) {
            (Some(2), Some(p)) => p.strip_prefix("error: ").unwrap_or(p).to_string(),
            _ => format!(
                "{} {} {} failed ({}): {last}",
                python.display(),
                script.display(),
                input.display(),
                out.status
            ),
        };
        return Err(Error::input(CONTEXT, problem));
    }
    if !stderr.trim().is_empty() {
        // Warnings (e.g. a duplicate run); the figures were still written.
        eprint!("{stderr}");
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.strip_prefix("wrote "))
        .map(PathBuf::from)
        .collect())
}
