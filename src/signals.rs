//! The signals goalcom handles itself (through `signal-hook`):
//!
//! - SIGINT and SIGTERM stop a batch cleanly ([`catch_stop`]): no run starts after them, the
//!   runs they cut short are not recorded (their workers are killed, their `.tmp-` folders
//!   removed), the rows of finished runs are kept, and the batch exits with 128 + the signal's
//!   number. A batch worker ignores both ([`ignore_stop`]): its batch decides, so a terminal's
//!   Ctrl-C, which reaches the whole process group, stops the batch and not its runs one by one.
//! - SIGXFSZ (a write past `ulimit -f`) is ignored by every goalcom process
//!   ([`ignore_file_size`]), so the write fails with "File too large", which is reported like
//!   any other failed write (one line naming the file), instead of killing the process.

use crate::error::{Error, Result};
use signal_hook::consts::{SIGINT, SIGTERM, SIGXFSZ};
use std::sync::atomic::{AtomicBool, AtomicUsize};
use std::sync::Arc;

/// The name of a stop signal, for messages.
pub fn name(signal: usize) -> &'static str {
    match signal as i32 {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}

fn registered(e: std::io::Error) -> Error {
    Error::input("signal handler", e.to_string())
}

/// From now on SIGINT and SIGTERM store their number in the returned flag (0 until then)
/// instead of ending the process.
pub fn catch_stop() -> Result<Arc<AtomicUsize>> {
    let stop = Arc::new(AtomicUsize::new(0));
    for signal in [SIGINT, SIGTERM] {
        signal_hook::flag::register_usize(signal, Arc::clone(&stop), signal as usize)
            .map_err(registered)?;
    }
    Ok(stop)
}

/// From now on SIGINT and SIGTERM do nothing to this process (a batch worker).
pub fn ignore_stop() -> Result<()> {
    static IGNORED: AtomicBool = AtomicBool::new(false);
    for signal in [SIGINT, SIGTERM] {
        signal_hook::flag::register(signal, &IGNORED).map_err(registered)?;
    }
    Ok(())
}

/// From now on a write past the file size limit fails instead of killing the process.
pub fn ignore_file_size() -> Result<()> {
    static IGNORED: AtomicBool = AtomicBool::new(false);
    signal_hook::flag::register(SIGXFSZ, &IGNORED).map_err(registered)?;
    Ok(())
}
