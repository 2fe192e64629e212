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

/// `e` with its input named `flag` (an input error keeps its problem; any other error is
/// returned as it is).
pub fn relabel(flag: &str, e: Error) -> Error {
    match e {
        Error::Input { problem, .. } => Error::input(flag, problem),
        other => other,
    }
}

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

/// The one of `candidates` that `value` most likely misspells (None: none is close), for a
/// "did you mean" in an error.
pub fn did_you_mean<'a>(value: &str, candidates: &[&'a str]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (strsim::jaro(value, c), *c))
        .filter(|(score, _)| *score > 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// ` (did you mean X?)` for [`did_you_mean`], or nothing.
pub fn did_you_mean_suffix(value: &str, candidates: &[&str]) -> String {
    did_you_mean(value, candidates)
        .map(|c| format!(" (did you mean {c}?)"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_misses_are_suggested_and_far_ones_are_not() {
        let names = ["optimal", "full", "silent", "cpm", "periodic"];
        assert_eq!(did_you_mean("optimall", &names), Some("optimal"));
        assert_eq!(did_you_mean("perodic", &names), Some("periodic"));
        assert_eq!(did_you_mean("out/grid/policy.json", &names), None);
        let keys = ["configs", "policies", "seeds"];
        assert_eq!(did_you_mean("config", &keys), Some("configs"));
        assert_eq!(did_you_mean("polices", &keys), Some("policies"));
    }
}
