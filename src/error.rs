//! Library errors: each names the input that was wrong and what is wrong with it.

use std::path::PathBuf;

/// Every error the library returns. The binary prints it on one line.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An input (a flag, a config key, a file's content) has a bad value.
    #[error("{input}: {problem}")]
    Input { input: String, problem: String },
    /// SUMO, libsumo/traci or the embedded Python runtime behind them failed: a fault of the
    /// simulator or its environment, not of a goalcom input. `message` keeps SUMO's (or
    /// Python's) own text, on one line.
    #[error("{context}: {message}")]
    Sumo { context: String, message: String },
    /// Reading or writing a file failed.
    // The io error is part of the message, not a source (a field named `source` would be
    // one): `{:#}` would print it twice.
    #[error("{}: {cause}", path.display())]
    Io {
        path: PathBuf,
        cause: std::io::Error,
    },
    /// A stop signal (SIGINT, SIGTERM) ended the command cleanly before it was done; the
    /// binary exits with 128 + `signal`.
    #[error("{message}")]
    Stopped { signal: i32, message: String },
}

impl Error {
    /// A bad value of a named input.
    pub fn input(input: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Input {
            input: input.into(),
            problem: problem.into(),
        }
    }

    /// A failure of SUMO or of the Python runtime it runs in, in `context` (e.g. `sumo`).
    pub fn sumo(context: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Sumo {
            context: context.into(),
            message: message.into(),
        }
    }

    /// A failed file operation on `path`.
    pub fn io(path: impl Into<PathBuf>, cause: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            cause,
        }
    }
}

/// `text` on one line: control characters (a quoted `'\n'` in a parser's message) escaped.
pub fn printable(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().collect()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `p` is a probability: finite and in [0, 1].
pub fn check_probability(input: &str, p: f64) -> Result<()> {
    if p.is_nan() || !(0.0..=1.0).contains(&p) {
        return Err(Error::input(
            input,
            format!("{p} is not a probability in [0, 1]"),
        ));
    }
    Ok(())
}
