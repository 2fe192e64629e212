//! The embedded Python runtime and a minimal libsumo simulation handle.
//!
//! `Runtime` = a usable venv (see `super::venv`) + the interpreter (started on first use by
//! `super::conv::initialize`, as the interpreter goalcom links against) with the venv's
//! site-packages first on `sys.path` + the imported `libsumo` module. `Simulation` is the one running libsumo simulation of the
//! process (libsumo holds a single simulation per process; a second `start` would silently
//! replace the first, so `Runtime::start` refuses while a `Simulation` is alive).
//!
//! Python exceptions become `Error` only in `super::conv`; messages read
//! `sumo: <ExceptionType>: <message>`. For a failed start libsumo only says
//! `TraCIException: Process Error` and prints the reason on the C-level stderr, so `start`
//! captures file descriptor 2 while libsumo loads, replays it to the real stderr after a good start and
//! appends SUMO's `Error:` lines to the message.

use super::conv;
use super::venv::{self, Search, Venv, PYTHON_VERSION};
use crate::error::{Error, Result};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyModule};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Error context of interpreter and import failures.
const RUNTIME: &str = "python runtime";
/// Error context of libsumo calls.
const SUMO: &str = "sumo";

/// Whether a `Simulation` is alive in this process.
static RUNNING: AtomicBool = AtomicBool::new(false);

/// A venv with libsumo, and libsumo imported into the embedded interpreter.
pub struct Runtime {
    venv: Venv,
    libsumo: Py<PyModule>,
}

impl Runtime {
    /// Finds the venv (installing `.venv` if needed; see `super::venv`) and imports libsumo.
    pub fn locate_or_install() -> Result<Runtime> {
        Runtime::open(venv::locate_or_install(&Search::from_env())?)
    }

    /// Imports libsumo from `venv` into the embedded interpreter.
    pub fn open(venv: Venv) -> Result<Runtime> {
        let site = venv.site_packages();
        let site_str = site.to_str().ok_or_else(|| {
            Error::input(RUNTIME, format!("{} is not valid UTF-8", site.display()))
        })?;
        let libsumo = conv::attach(RUNTIME, |py| {
            let sys = py.import("sys")?;
            let version = sys.getattr("version_info")?;
            let major: u32 = version.getattr("major")?.extract()?;
            let minor: u32 = version.getattr("minor")?.extract()?;
            if format!("{major}.{minor}") != PYTHON_VERSION {
                return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                    "embedded Python is {major}.{minor} but goalcom was built for {PYTHON_VERSION}"
                )));
            }
            // addsitedir processes the venv's .pth files but *appends*; move the venv to the
            // front so a libsumo of the base interpreter can never shadow the venv's.
            py.import("site")?.call_method1("addsitedir", (site_str,))?;
            let path = sys.getattr("path")?.cast_into::<PyList>()?;
            while path.contains(site_str)? {
                path.call_method1("remove", (site_str,))?;
            }
            path.insert(0, site_str)?;
            Ok(py.import("libsumo")?.unbind())
        })?;
        Ok(Runtime { venv, libsumo })
    }

    /// The venv in use.
    pub fn venv(&self) -> &Venv {
        &self.venv
    }

    /// The venv's `sumo` launcher, for running the binary outside this process.
    pub fn sumo_binary(&self) -> PathBuf {
        self.venv.sumo_binary()
    }

    /// The libsumo package version (`libsumo.__version__`), e.g. `1.28.0`. Needs no simulation.
    pub fn sumo_version(&self) -> Result<String> {
        conv::attach(SUMO, |py| {
            self.libsumo.bind(py).getattr("__version__")?.extract()
        })
    }

    /// Starts a simulation with SUMO's command-line `args` (without `argv[0]`; `"sumo"` is put
    /// in front), e.g. `["-c", "sumo/default/normal.sumocfg"]`. A failed start is always
    /// followed by `libsumo.close()`, and its error carries SUMO's own `Error:` lines.
    pub fn start(&self, args: &[String]) -> Result<Simulation> {
        conv::initialize()?; // done already by `open`; kept so no path attaches uninitialised
        if RUNNING
            .compare_exchange(false, true, Ordering::SeqCst, Ordering::SeqCst)
            .is_err()
        {
            return Err(Error::input(
                SUMO,
                "a simulation is already running in this process (libsumo holds one); close it \
                 first",
            ));
        }
        let started = Python::attach(|py| -> std::result::Result<Simulation, String> {
            let libsumo = self.libsumo.bind(py);
            let (result, captured) = with_captured_stderr(py, || {
                let mut argv = vec!["sumo".to_string()];
                argv.extend(args.iter().cloned());
                libsumo.call_method1("start", (PyList::new(py, argv)?,))?;
                let simulation = libsumo.getattr("simulation")?.unbind();
                Ok(Simulation {
                    libsumo: self.libsumo.clone_ref(py),
                    simulation,
                })
            })
            .map_err(|e| conv::describe(py, &e))?;
            match result {
                Ok(sim) => {
                    // Warnings of a good start go to the user as SUMO printed them; a failed
                    // start's reasons go into the one-line error instead.
                    if !captured.is_empty() {
                        let mut err = std::io::stderr().lock();
                        let _ = err.write_all(captured.as_bytes());
                        let _ = err.flush();
                    }
                    Ok(sim)
                }
                Err(e) => {
                    let _ = libsumo.call_method0("close");
                    let mut message = conv::describe(py, &e);
                    let reasons = sumo_errors(&captured);
                    if !reasons.is_empty() {
                        message = format!("{message} ({reasons})");
                    }
                    Err(message)
                }
            }
        });
        started.map_err(|message| {
            RUNNING.store(false, Ordering::SeqCst);
            Error::input(SUMO, message)
        })
    }
}

/// The running libsumo simulation. Dropping it closes it.
pub struct Simulation {
    libsumo: Py<PyModule>,
    simulation: Py<PyAny>,
}

impl Simulation {
    /// Advances one step (`libsumo.simulationStep()`).
    pub fn step(&mut self) -> Result<()> {
        conv::attach(SUMO, |py| {
            self.libsumo.bind(py).call_method0("simulationStep")?;
            Ok(())
        })
    }

    /// The simulation time in seconds: 0 after start, +step-length per step.
    pub fn time(&self) -> Result<f64> {
        self.call_f64("getTime")
    }

    /// The configured end time in seconds (`end`; libsumo keeps stepping past it if asked).
    pub fn end_time(&self) -> Result<f64> {
        self.call_f64("getEndTime")
    }

    fn call_f64(&self, method: &str) -> Result<f64> {
        conv::attach(SUMO, |py| {
            self.simulation.bind(py).call_method0(method)?.extract()
        })
    }

    /// Closes the simulation (`libsumo.close()`), reporting a failure.
    pub fn close(mut self) -> Result<()> {
        self.close_inner()
    }

    fn close_inner(&mut self) -> Result<()> {
        if !RUNNING.load(Ordering::SeqCst) {
            return Ok(());
        }
        let result = conv::attach(SUMO, |py| {
            self.libsumo.bind(py).call_method0("close")?;
            Ok(())
        });
        RUNNING.store(false, Ordering::SeqCst);
        result
    }
}

impl Drop for Simulation {
    fn drop(&mut self) {
        let _ = self.close_inner();
    }
}

/// Counter for unique capture file names within the process.
static CAPTURES: AtomicU64 = AtomicU64::new(0);

/// Runs `f` with the process's file descriptor 2 redirected into a temporary file, then
/// restores it and returns what was captured beside `f`'s
/// result. The outer error is a failure of the redirection itself.
fn with_captured_stderr<T>(
    py: Python<'_>,
    f: impl FnOnce() -> PyResult<T>,
) -> PyResult<(PyResult<T>, String)> {
    let os = py.import("os")?;
    let path = std::env::temp_dir().join(format!(
        "goalcom-sumo-stderr-{}-{}.txt",
        std::process::id(),
        CAPTURES.fetch_add(1, Ordering::SeqCst)
    ));
    let flags: i32 = os.getattr("O_WRONLY")?.extract::<i32>()?
        | os.getattr("O_CREAT")?.extract::<i32>()?
        | os.getattr("O_TRUNC")?.extract::<i32>()?;
    let _ = std::io::stderr().flush();
    let _ = py.import("sys")?.getattr("stderr")?.call_method0("flush");
    let file: i32 = os
        .call_method1("open", (path_str(&path)?, flags, 0o600))?
        .extract()?;
    let saved: i32 = os.call_method1("dup", (2,))?.extract()?;
    os.call_method1("dup2", (file, 2))?;
    let result = f();
    let _ = py.import("sys")?.getattr("stderr")?.call_method0("flush");
    let restored = os.call_method1("dup2", (saved, 2));
    let _ = os.call_method1("close", (saved,));
    let _ = os.call_method1("close", (file,));
    restored?;
    let captured = std::fs::read(&path)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let _ = std::fs::remove_file(&path);
    Ok((result, captured))
}

fn path_str(path: &Path) -> PyResult<&str> {
    path.to_str().ok_or_else(|| {
        pyo3::exceptions::PyValueError::new_err(format!("{} is not UTF-8", path.display()))
    })
}

/// SUMO's error messages in captured stderr, each on one line: an `Error: ` line and its
/// indented continuation lines, joined by spaces; several errors joined by `; `.
fn sumo_errors(captured: &str) -> String {
    let mut errors: Vec<String> = Vec::new();
    let mut current: Option<String> = None;
    for line in captured.lines() {
        if let Some(rest) = line.strip_prefix("Error: ") {
            errors.extend(current.take());
            current = Some(rest.trim().to_string());
        } else if line.starts_with(' ') && !line.trim().is_empty() {
            if let Some(c) = current.as_mut() {
                c.push(' ');
                c.push_str(line.trim());
            }
        } else {
            errors.extend(current.take());
        }
    }
    errors.extend(current);
    errors.join("; ")
}

#[cfg(test)]
mod tests {
    use super::sumo_errors;

    #[test]
    fn sumo_errors_are_joined_per_message() {
        let captured = "Warning: something\nError: equal sign expected\n In file 'trunc.net.xml'\n At line/column 57/12.\n\nError: Quitting (on error).\n";
        assert_eq!(
            sumo_errors(captured),
            "equal sign expected In file 'trunc.net.xml' At line/column 57/12.; Quitting (on error)."
        );
        assert_eq!(sumo_errors("Warning: only\n"), "");
    }
}
