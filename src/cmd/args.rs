//! Typed values of the command line, parsed by `FromStr` (clap uses them as value parsers, and
//! list flags split on `,` with `value_delimiter`), and loading of config files.
//!
//! A parse error is an [`Error::Input`] whose `input` is the kind of value (`seeds`,
//! `probability`, `delay`); whoever knows the flag puts its name there instead
//! ([`relabel`]; the binary does it for every flag clap parses).

pub use crate::error::relabel;
use crate::error::{Error, Result};
use crate::road::config::LineConfig;
pub use crate::seed::{seed, Seeds, MAX_SEEDS};
use crate::world::WorldKind;
use std::fmt;
use std::path::Path;
use std::str::FromStr;

/// A probability: a number in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probability(pub f64);

impl FromStr for Probability {
    type Err = Error;

    fn from_str(s: &str) -> Result<Probability> {
        crate::request::probability(s).map(Probability)
    }
}

/// A delay in seconds: finite and at least 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Delay(pub f64);

impl FromStr for Delay {
    type Err = Error;

    fn from_str(s: &str) -> Result<Delay> {
        crate::request::seconds(s).map(Delay)
    }
}

macro_rules! number_display {
    ($($t:ty),*) => {$(
        impl fmt::Display for $t {
            /// The number, as Rust prints an `f64` (it parses back to the same value).
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                self.0.fmt(f)
            }
        }
        impl From<$t> for f64 {
            fn from(v: $t) -> f64 {
                v.0
            }
        }
    )*};
}
number_display!(Probability, Delay);

/// `values` as a comma list (for the commands that still take list flags as text).
pub fn joined<T: fmt::Display>(values: &[T]) -> String {
    values
        .iter()
        .map(T::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// The numbers of a parsed list.
pub fn numbers<T: Copy + Into<f64>>(values: &[T]) -> Vec<f64> {
    values.iter().map(|&v| v.into()).collect()
}

/// Refuses `sumo` for a command that runs only on the line or the grid: SUMO runs policies
/// trained on the grid; `instead` says what to do.
pub fn not_sumo(command: &str, world: WorldKind, instead: &str) -> Result<()> {
    match world {
        WorldKind::Sumo => Err(Error::input(
            format!("{command} sumo"),
            format!("SUMO runs policies trained on the grid: {instead}"),
        )),
        _ => Ok(()),
    }
}

/// Parses `--seeds`: `A..B` (inclusive), a comma list, or one number.
pub fn seeds(flag: &str, text: &str) -> Result<Vec<u64>> {
    text.parse::<Seeds>()
        .map(|s| s.list().to_vec())
        .map_err(|e| relabel(flag, e))
}

/// Parses a comma list of probabilities.
pub fn probabilities(flag: &str, text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|s| s.parse::<Probability>().map(f64::from))
        .collect::<Result<_>>()
        .map_err(|e| relabel(flag, e))
}

/// The cell-road config: from `path` if given, else the paper's defaults.
pub fn line_config(path: Option<&Path>) -> Result<LineConfig> {
    match path {
        Some(p) => LineConfig::from_toml(
            &crate::io::read_text(p)?,
            &format!("config {}", p.display()),
        ),
        None => Ok(LineConfig::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_lists() {
        assert_eq!(seeds("--seeds", "1..3").unwrap(), vec![1, 2, 3]);
        assert_eq!(seeds("--seeds", "1..=3").unwrap(), vec![1, 2, 3]);
        assert_eq!(seeds("--seeds", "4,2").unwrap(), vec![4, 2]);
        assert_eq!(seeds("--seeds", "7").unwrap(), vec![7]);
        assert!(seeds("--seeds", "3..1").is_err());
        assert!(seeds("--seeds", "a").is_err());
    }

    #[test]
    fn seeds_print_as_a_list_that_parses_back() {
        for text in ["1..4", "9,2,2", "0"] {
            let s: Seeds = text.parse().unwrap();
            assert_eq!(s.to_string().parse::<Seeds>().unwrap(), s, "{text}");
        }
    }

    #[test]
    fn negative_seeds_are_refused_in_words() {
        for text in ["-1..3", "2,-4", "1..-2"] {
            let e = seeds("--seeds", text).unwrap_err().to_string();
            assert!(e.starts_with("--seeds: "), "{e}");
            assert!(e.contains("negative seed -"), "{e}");
        }
        let e = seeds("--seeds", "-x").unwrap_err().to_string();
        assert!(e.contains("is not a list of seeds"), "{e}");
    }

    #[test]
    fn probability_lists() {
        assert_eq!(
            probabilities("--p-enter", "0.01, 0.05").unwrap(),
            vec![0.01, 0.05]
        );
        for (text, problem) in [
            ("1.5", "1.5 is not a probability"),
            ("NaN", "NaN is not a probability"),
            ("x", "\"x\" is not a number"),
        ] {
            let e = probabilities("--p-enter", text).unwrap_err().to_string();
            assert!(e.starts_with("--p-enter: "), "{e}");
            assert!(e.contains(problem), "{text}: {e}");
        }
    }

    #[test]
    fn delays() {
        assert_eq!("1.5".parse::<Delay>().unwrap(), Delay(1.5));
        assert!("-1".parse::<Delay>().is_err());
        assert!("inf".parse::<Delay>().is_err());
        assert!("soon".parse::<Delay>().is_err());
    }

    #[test]
    fn numbers_print_back_to_the_same_value() {
        let ps: Vec<Probability> = [0.1, 0.35, 1.0 / 3.0].map(Probability).to_vec();
        assert_eq!(probabilities("x", &joined(&ps)).unwrap(), numbers(&ps));
    }
}
