//! The embedded Python runtime and [`Simulation`], the one owner of a SUMO run's lifecycle.
//!
//! `Runtime` = a usable venv (see `super::venv`) + the interpreter (started on first use by
//! `super::conv::initialize`, as the interpreter goalcom links against) with the venv's
//! site-packages first on `sys.path` + the imported `libsumo` module + `bridge.py` compiled
//! once.
//!
//! `Simulation` starts, steps and closes SUMO, on either backend (libsumo in this process, or
//! traci driving a `sumo`/`sumo-gui` process): the co-simulation (through
//! `super::bridge::Bridge`, which adds the EV and the cameras) and the tests step through the
//! same [`Simulation::step`]. Each start makes a fresh `bridge.py` `Session`, so runs follow one
//! another in one process cleanly: close (or drop) one, start the next. libsumo holds a single
//! simulation per process (a second `start` would silently replace the first), so `start`
//! refuses while a `Simulation` is alive, on either backend.
//!
//! A failed start is always followed by closing SUMO: the `Simulation` exists before SUMO is
//! asked to start, and dropping it closes (a panic included).
//!
//! Python exceptions become `Error::Sumo` only in `super::conv`; messages read
//! `sumo: <ExceptionType>: <message>`, or `sumo: SUMO error: <message>` for SUMO's own (libsumo's
//! and traci's exceptions). For a failed start libsumo only says
//! `TraCIException: Process Error` and prints the reason on the C-level stderr, so a libsumo
//! start captures file descriptor 2 into an anonymous temporary file ([`StderrCapture`], which
//! restores fd 2 when dropped, even on panic), replays it to the real stderr after a good start
//! and appends SUMO's `Error:` lines to the message of a failed one. (traci's `sumo` is a child
//! process that would inherit the redirection, so its stderr is left alone; its `Error:` lines
//! reach a failed start's message through SUMO's own `--error-log` file instead.)

use super::conv;
use super::profile;
use super::venv::{self, Search, Venv, PYTHON_VERSION};
use crate::error::{Error, Result};
use pyo3::call::PyCallArgs;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyModule};
use std::ffi::CStr;
use std::fs::File;
use std::io::{self, Read, Seek, SeekFrom, Write};
use std::os::fd::{AsFd, OwnedFd};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

/// Error context of interpreter and import failures.
const RUNTIME: &str = "python runtime";
/// Error context of SUMO calls.
const SUMO: &str = "sumo";
/// The Python side of every SUMO call (`Session`).
const BRIDGE: &CStr = pyo3::ffi::c_str!(include_str!("bridge.py"));

/// Whether a `Simulation` is alive in this process.
static RUNNING: AtomicBool = AtomicBool::new(false);

/// How SUMO is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// libsumo, in this process (fastest).
    Libsumo,
    /// traci, driving a separate `sumo` (or `sumo-gui`) process over a loopback socket.
    Traci {
        /// Use `sumo-gui`.
        gui: bool,
    },
}

impl Backend {
    /// The Python module that drives SUMO.
    fn module(self) -> &'static str {
        match self {
            Backend::Libsumo => "libsumo",
            Backend::Traci { .. } => "traci",
        }
    }
}

/// A venv with libsumo, libsumo imported into the embedded interpreter, and `bridge.py`.
pub struct Runtime {
    venv: Venv,
    libsumo: Py<PyModule>,
    bridge: Py<PyModule>,
}

impl Runtime {
    /// Finds the venv (installing `.venv` if needed; see `super::venv`) and imports libsumo.
    pub fn locate_or_install() -> Result<Runtime> {
        let _p = profile::section("start.runtime");
        Runtime::open(venv::locate_or_install(&Search::from_env())?)
    }

    /// Imports libsumo from `venv` into the embedded interpreter and compiles `bridge.py`.
    pub fn open(venv: Venv) -> Result<Runtime> {
        let site = venv.site_packages();
        let site_str = site.to_str().ok_or_else(|| {
            Error::sumo(RUNTIME, format!("{} is not valid UTF-8", site.display()))
        })?;
        let (libsumo, bridge) = conv::attach(RUNTIME, |py| {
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
            // A lean start: libsumo imports traci, traci sumolib, and sumolib numpy if it can
            // (only for sumolib.statistics, which falls back to math). Simulating needs no
            // numpy, and importing it is a third of the start-up (docs/performance.md).
            let modules = sys.getattr("modules")?;
            if !modules.contains("numpy")? {
                modules.set_item("numpy", py.None())?;
            }
            let libsumo = py.import("libsumo")?.unbind();
            let bridge = PyModule::from_code(py, BRIDGE, c"goalcom_bridge.py", c"goalcom_bridge")?;
            Ok((libsumo, bridge.unbind()))
        })?;
        Ok(Runtime {
            venv,
            libsumo,
            bridge,
        })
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

    /// SUMO's full command line on `backend`: `args` after the program (`"sumo"` for libsumo,
    /// the venv's `sumo` or `sumo-gui` binary for traci).
    fn argv(&self, backend: Backend, args: &[String]) -> Vec<String> {
        let program = match backend {
            Backend::Libsumo => "sumo".to_string(),
            Backend::Traci { gui } => {
                let mut binary = self.sumo_binary();
                if gui {
                    binary.set_file_name("sumo-gui");
                }
                binary.to_string_lossy().into_owned()
            }
        };
        std::iter::once(program)
            .chain(args.iter().cloned())
            .collect()
    }
}

/// What one step did (`Session.step` in `bridge.py`).
#[derive(Clone, Debug, PartialEq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct Stepped {
    /// Simulation time after the step (s).
    pub time: f64,
    /// Vehicles still running or waiting to be inserted (SUMO's "min expected number").
    pub expected: i64,
}

/// A collision SUMO reported.
#[derive(Clone, Debug, PartialEq, Eq, FromPyObject)]
#[pyo3(from_item_all)]
pub struct Collision {
    /// The colliding party's id.
    pub collider: String,
    /// The other party's id.
    pub victim: String,
    /// The party that is not the EV is a person.
    pub with_person: bool,
}

/// The claim on this process's one simulation; dropping it frees the slot.
struct Slot(());

impl Slot {
    fn claim() -> Result<Slot> {
        RUNNING
            .compare_exchange(false, true, Ordering::SeqCst, Ordering::SeqCst)
            .map(|_| Slot(()))
            .map_err(|_| {
                Error::sumo(
                    SUMO,
                    "a simulation is already running in this process (libsumo holds one); \
                     close it first",
                )
            })
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        RUNNING.store(false, Ordering::SeqCst);
    }
}

/// A running SUMO simulation. Dropping it closes it.
pub struct Simulation {
    backend: Backend,
    session: Py<PyAny>,
    step: Py<PyAny>,
    time: Py<PyAny>,
    close: Py<PyAny>,
    /// `Some` until closed.
    slot: Option<Slot>,
}

impl Simulation {
    /// Starts SUMO on `backend` with its command-line `args` (without `argv[0]`), e.g.
    /// `["-c", "sumo/default/normal.sumocfg"]`. A failed start is always followed by closing
    /// SUMO, and (on libsumo) its error carries SUMO's own `Error:` lines.
    pub fn start(runtime: &Runtime, backend: Backend, args: &[String]) -> Result<Simulation> {
        let slot = Slot::claim()?;
        let sim = conv::attach(SUMO, |py| {
            let bridge = runtime.bridge.bind(py);
            // (read by each new Session: timers only while profiling, src/sumo/profile.rs)
            bridge.setattr("PROFILE", profile::on())?;
            let session = bridge.getattr("Session")?.call1((backend.module(),))?;
            let handle = |name: &str| session.getattr(name).map(Bound::unbind);
            Ok(Simulation {
                backend,
                step: handle("step")?,
                time: handle("time")?,
                close: handle("close")?,
                session: session.unbind(),
                slot: Some(slot),
            })
        })?;
        // From here on an error drops `sim`, which closes SUMO.
        sim.launch(runtime.argv(backend, args))?;
        Ok(sim)
    }

    /// Asks SUMO to start with `argv`.
    fn launch(&self, argv: Vec<String>) -> Result<()> {
        if self.backend != Backend::Libsumo {
            return self.launch_traci(argv);
        }
        let _crossing = profile::section("crossing.rust");
        Python::attach(|py| {
            let session = self.session.bind(py);
            let (result, captured) =
                with_captured_stderr(py, || session.call_method1("start", (argv,)))
                    .map_err(|e| Error::sumo(SUMO, format!("cannot capture stderr: {e}")))?;
            match result {
                Ok(_) => {
                    // Warnings of a good start go to the user as SUMO printed them; a failed
                    // start's reasons go into the one-line error instead.
                    if !captured.is_empty() {
                        let mut err = io::stderr().lock();
                        let _ = err.write_all(captured.as_bytes());
                        let _ = err.flush();
                    }
                    Ok(())
                }
                Err(e) => {
                    let mut message = conv::describe(py, &e);
                    let reasons = sumo_errors(&captured);
                    if !reasons.is_empty() {
                        message = format!("{message} ({reasons})");
                    }
                    Err(Error::sumo(SUMO, message))
                }
            }
        })
    }

    /// Starts traci's `sumo` (or `sumo-gui`) child, whose stderr is the user's: a failed start
    /// only says `Connection closed by SUMO`, so SUMO's own `Error:` lines reach the one-line
    /// error through an `--error-log` file (unless the options name one already).
    fn launch_traci(&self, mut argv: Vec<String>) -> Result<()> {
        let own = argv
            .iter()
            .any(|a| a == "--error-log" || a.starts_with("--error-log="));
        let log = if own {
            None
        } else {
            tempfile::Builder::new()
                .prefix("goalcom-sumo-errors-")
                .suffix(".log")
                .tempfile()
                .ok()
        };
        if let Some(f) = &log {
            argv.extend([
                "--error-log".into(),
                f.path().to_string_lossy().into_owned(),
            ]);
        }
        match self.run("start", (argv,)) {
            Err(Error::Sumo { context, message }) => {
                let reasons = log.map(|f| logged_errors(f.path())).unwrap_or_default();
                Err(Error::sumo(
                    context,
                    if reasons.is_empty() {
                        message
                    } else {
                        format!("{message} ({reasons})")
                    },
                ))
            }
            other => other,
        }
    }

    /// The backend this simulation runs on.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// Advances one step (the driver, `super::fleet`, steps with `Bridge::fleet_step`).
    pub fn step(&mut self) -> Result<Stepped> {
        self.call(&self.step, ())
    }

    /// The simulation time in seconds: the configured begin after start, +Δt per step.
    pub fn time(&self) -> Result<f64> {
        self.call(&self.time, ())
    }

    /// The configured end time in seconds (negative when none is set; SUMO keeps stepping
    /// past it if asked).
    pub fn end_time(&self) -> Result<f64> {
        self.call_method("end_time")
    }

    /// The step length (s).
    pub fn delta_t(&self) -> Result<f64> {
        self.call_method("delta_t")
    }

    /// SUMO's version string, e.g. `SUMO 1.28.0`.
    pub fn version(&self) -> Result<String> {
        self.call_method("version")
    }

    /// The `Session` method `name`, looked up once by a caller that keeps it.
    pub(crate) fn handle(&self, name: &str) -> Result<Py<PyAny>> {
        conv::attach(SUMO, |py| {
            self.session.bind(py).getattr(name).map(Bound::unbind)
        })
    }

    /// Calls `f` (a handle of this simulation's session) and extracts its result.
    pub(crate) fn call<A, T>(&self, f: &Py<PyAny>, args: A) -> Result<T>
    where
        A: for<'py> PyCallArgs<'py>,
        T: for<'a, 'py> FromPyObject<'a, 'py>,
    {
        let _crossing = profile::section("crossing.rust");
        conv::attach(SUMO, |py| {
            f.bind(py).call1(args)?.extract().map_err(Into::into)
        })
    }

    /// Calls `f` for its effect only.
    pub(crate) fn run_handle<A>(&self, f: &Py<PyAny>, args: A) -> Result<()>
    where
        A: for<'py> PyCallArgs<'py>,
    {
        let _crossing = profile::section("crossing.rust");
        conv::attach(SUMO, |py| f.bind(py).call1(args).map(drop))
    }

    /// Calls the session method `name` for its effect only (a one-off, not a per-step call).
    fn run<A>(&self, name: &str, args: A) -> Result<()>
    where
        A: for<'py> PyCallArgs<'py>,
    {
        let _crossing = profile::section("crossing.rust");
        conv::attach(SUMO, |py| {
            self.session.bind(py).call_method1(name, args).map(drop)
        })
    }

    /// Calls the session method `name` without arguments (a one-off, not a per-step call).
    fn call_method<T>(&self, name: &str) -> Result<T>
    where
        T: for<'a, 'py> FromPyObject<'a, 'py>,
    {
        let _crossing = profile::section("crossing.rust");
        conv::attach(SUMO, |py| {
            self.session
                .bind(py)
                .call_method0(name)?
                .extract()
                .map_err(Into::into)
        })
    }

    /// Closes the simulation, reporting a failure. Another may start afterwards.
    pub fn close(mut self) -> Result<()> {
        self.shutdown()
    }

    fn shutdown(&mut self) -> Result<()> {
        let Some(slot) = self.slot.take() else {
            return Ok(());
        };
        let result = self.run_handle(&self.close, ());
        if profile::on() {
            // (not a crossing of the run: called directly, timed apart)
            let _p = profile::section("profiler.collect");
            let totals = conv::attach(SUMO, |py| {
                let t = self.session.bind(py).call_method0("profile_totals")?;
                t.extract::<Vec<(String, u64, f64)>>()
            });
            profile::add_python(totals.unwrap_or_default());
        }
        drop(slot);
        result
    }
}

impl Drop for Simulation {
    fn drop(&mut self) {
        let _ = self.shutdown();
    }
}

/// File descriptor 2 redirected into an anonymous temporary file; restored by
/// [`StderrCapture::finish`] or, whatever happens (a panic included), on drop.
struct StderrCapture {
    file: File,
    saved: OwnedFd,
}

impl StderrCapture {
    fn begin() -> io::Result<StderrCapture> {
        let _ = io::stderr().flush();
        let file = tempfile::tempfile()?;
        let saved = io::stderr().as_fd().try_clone_to_owned()?;
        let capture = StderrCapture { file, saved };
        rustix::stdio::dup2_stderr(capture.file.as_fd())?;
        Ok(capture)
    }

    fn restore(&self) -> io::Result<()> {
        rustix::stdio::dup2_stderr(self.saved.as_fd()).map_err(Into::into)
    }

    /// Restores fd 2 and returns what was written to it meanwhile.
    fn finish(mut self) -> io::Result<String> {
        self.restore()?;
        let mut bytes = Vec::new();
        self.file.seek(SeekFrom::Start(0))?;
        self.file.read_to_end(&mut bytes)?;
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }
}

impl Drop for StderrCapture {
    fn drop(&mut self) {
        let _ = self.restore();
    }
}

/// Runs `f` with fd 2 captured and returns `f`'s result beside what was captured. The outer
/// error is a failure of the redirection itself.
fn with_captured_stderr<T>(
    py: Python<'_>,
    f: impl FnOnce() -> PyResult<T>,
) -> io::Result<(PyResult<T>, String)> {
    let flush_python = || {
        let _ = py
            .import("sys")
            .and_then(|sys| sys.getattr("stderr")?.call_method0("flush"));
    };
    flush_python();
    let capture = StderrCapture::begin()?;
    let result = f();
    flush_python();
    Ok((result, capture.finish()?))
}

/// SUMO's `Error:` messages in its `--error-log` file `path`, on one line. traci reports the
/// closed connection as soon as SUMO closes its socket, which can be before SUMO has written
/// and closed its log, so an empty log is read again for up to a second.
fn logged_errors(path: &std::path::Path) -> String {
    for _ in 0..20 {
        let reasons = sumo_errors(&std::fs::read_to_string(path).unwrap_or_default());
        if !reasons.is_empty() {
            return reasons.split_whitespace().collect::<Vec<_>>().join(" ");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    String::new()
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
    use super::{sumo_errors, StderrCapture};
    use std::fs::File;
    use std::io::{self, Write};
    use std::os::fd::AsFd;
    use std::os::unix::fs::MetadataExt;

    #[test]
    fn sumo_errors_are_joined_per_message() {
        let captured = "Warning: something\nError: equal sign expected\n In file 'trunc.net.xml'\n At line/column 57/12.\n\nError: Quitting (on error).\n";
        assert_eq!(
            sumo_errors(captured),
            "equal sign expected In file 'trunc.net.xml' At line/column 57/12.; Quitting (on error)."
        );
        assert_eq!(sumo_errors("Warning: only\n"), "");
    }

    /// The file fd 2 refers to now, and a handle writing to it.
    fn fd2() -> ((u64, u64), File) {
        let file = File::from(io::stderr().as_fd().try_clone_to_owned().unwrap());
        let m = file.metadata().unwrap();
        ((m.dev(), m.ino()), file)
    }

    #[test]
    fn stderr_capture_captures_then_restores_fd_2() {
        let (before, _) = fd2();
        let capture = StderrCapture::begin().unwrap();
        let (during, mut writer) = fd2();
        assert_ne!(during, before, "fd 2 was not redirected");
        writer.write_all(b"Error: from C\n").unwrap();
        drop(writer);
        assert_eq!(capture.finish().unwrap(), "Error: from C\n");
        assert_eq!(fd2().0, before);
    }

    #[test]
    fn stderr_is_restored_after_a_panic() {
        let (before, _) = fd2();
        let panicked = std::panic::catch_unwind(|| {
            let _capture = StderrCapture::begin().unwrap();
            assert_ne!(fd2().0, before, "fd 2 was not redirected");
            panic!("inside the capture");
        });
        assert!(panicked.is_err());
        assert_eq!(fd2().0, before, "fd 2 still points at the capture file");
    }
}
