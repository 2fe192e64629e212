//! The foreign boundary: every Python exception becomes an `Error::Sumo` here, as
//! `"<context>: <ExceptionType>: <message>"`; SUMO's own errors (libsumo's and traci's
//! exceptions, whatever the backend) as `"<context>: SUMO error: <message>"`, e.g.
//! `sumo: SUMO error: Could not access configuration 'nope.sumocfg'.`

use super::venv::PYTHON;
use crate::error::{Error, Result};
use pyo3::ffi;
use pyo3::prelude::*;
use std::ffi::{CStr, CString};
use std::mem::MaybeUninit;
use std::sync::OnceLock;

/// The exceptions libsumo and traci raise with SUMO's own message.
const SUMO_EXCEPTIONS: [&str; 2] = ["TraCIException", "FatalTraCIError"];

/// `"<ExceptionType>: <message>"` of a Python exception (type's qualified name, `str(value)`);
/// `"SUMO error: <message>"` for SUMO's own ([`SUMO_EXCEPTIONS`]), on either backend.
pub(crate) fn describe(py: Python<'_>, err: &PyErr) -> String {
    let name = err
        .get_type(py)
        .qualname()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "Exception".to_string());
    let message = err
        .value(py)
        .str()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    // One line: SUMO's messages may span several.
    let message = message.split_whitespace().collect::<Vec<_>>().join(" ");
    let name = if SUMO_EXCEPTIONS.contains(&name.as_str()) {
        "SUMO error".to_string()
    } else {
        name
    };
    if message.is_empty() {
        name
    } else {
        format!("{name}: {message}")
    }
}

/// Runs `f` with the interpreter attached (initialising it on first use, see [`initialize`])
/// and converts a Python exception into `Error::Sumo { context, .. }`.
pub(crate) fn attach<T>(context: &str, f: impl FnOnce(Python<'_>) -> PyResult<T>) -> Result<T> {
    initialize()?;
    Python::attach(|py| f(py).map_err(|e| Error::sumo(context, describe(py, &e))))
}

/// Starts the embedded interpreter once per process, as if it were [`PYTHON`] itself.
///
/// pyo3's `auto-initialize` would call `Py_InitializeEx`, which derives `sys.prefix` (and so
/// the standard library) from the first `python3` on PATH. With a different CPython first on
/// PATH (Debian's `/usr/bin/python3` of the same minor version, say) the linked libpython then
/// loads a foreign standard library and fails (`No module named '_socket'` was seen). Setting
/// `program_name` to the absolute path of the interpreter we link against makes the path
/// calculation independent of PATH. Signal handlers are left to Rust, as pyo3 does.
pub(crate) fn initialize() -> Result<()> {
    static INIT: OnceLock<std::result::Result<(), String>> = OnceLock::new();
    INIT.get_or_init(|| {
        // SAFETY: runs once (OnceLock), before any other use of the interpreter; all pyo3
        // calls of the crate go through `attach`, hence through here first. The config is
        // initialised by CPython before use and cleared after.
        unsafe {
            if ffi::Py_IsInitialized() != 0 {
                return Ok(());
            }
            let program = CString::new(PYTHON).map_err(|e| e.to_string())?;
            let mut config = MaybeUninit::<ffi::PyConfig>::uninit();
            ffi::PyConfig_InitPythonConfig(config.as_mut_ptr());
            let mut config = config.assume_init();
            config.install_signal_handlers = 0;
            let mut status = ffi::PyConfig_SetBytesString(
                &mut config,
                &mut config.program_name,
                program.as_ptr(),
            );
            if ffi::PyStatus_Exception(status) == 0 {
                status = ffi::Py_InitializeFromConfig(&config);
            }
            ffi::PyConfig_Clear(&mut config);
            if ffi::PyStatus_Exception(status) != 0 {
                let reason = if status.err_msg.is_null() {
                    "unknown error".to_string()
                } else {
                    CStr::from_ptr(status.err_msg)
                        .to_string_lossy()
                        .into_owned()
                };
                return Err(reason);
            }
            // Release the GIL taken by initialisation; `Python::attach` takes it when needed.
            ffi::PyEval_SaveThread();
            Ok(())
        }
    })
    .clone()
    .map_err(|reason| {
        Error::sumo(
            "python runtime",
            format!("cannot start the embedded Python as {PYTHON}: {reason}"),
        )
    })
}
