//! Parsing of list-valued flags and loading of config files, shared by the subcommands.

use crate::error::{check_probability, Error, Result};
use crate::road::config::LineConfig;
use std::path::Path;

/// Parses `--seeds`: `A..B` (inclusive), a comma list, or one number.
pub fn seeds(flag: &str, text: &str) -> Result<Vec<u64>> {
    let bad = |why: &str| Error::input(flag, format!("{text:?} {why} (use e.g. 1..10 or 1,2,5)"));
    let num = |s: &str| {
        s.trim()
            .parse::<u64>()
            .map_err(|_| bad("is not a list of seeds"))
    };
    let list = if let Some((a, b)) = text.split_once("..") {
        let (a, b) = (num(a)?, num(b.trim_start_matches('='))?);
        if a > b {
            return Err(bad("is an empty range"));
        }
        (a..=b).collect()
    } else {
        text.split(',').map(num).collect::<Result<Vec<_>>>()?
    };
    Ok(list)
}

/// Parses a comma list of probabilities.
pub fn probabilities(flag: &str, text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|s| {
            let p: f64 = s
                .trim()
                .parse()
                .map_err(|_| Error::input(flag, format!("{s:?} is not a number")))?;
            check_probability(flag, p)?;
            Ok(p)
        })
        .collect()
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
        assert_eq!(seeds("--seeds", "4,2").unwrap(), vec![4, 2]);
        assert_eq!(seeds("--seeds", "7").unwrap(), vec![7]);
        assert!(seeds("--seeds", "3..1").is_err());
        assert!(seeds("--seeds", "a").is_err());
    }

    #[test]
    fn probability_lists() {
        assert_eq!(
            probabilities("--p-enter", "0.01, 0.05").unwrap(),
            vec![0.01, 0.05]
        );
        assert!(probabilities("--p-enter", "1.5").is_err());
        assert!(probabilities("--p-enter", "NaN").is_err());
        assert!(probabilities("--p-enter", "x").is_err());
    }
}
