//! `--shard K/N`: one of N deterministic slices of a plan.

use crate::error::{Error, Result};
use std::fmt;
use std::str::FromStr;

/// The runs whose index is K−1 modulo N (`--shard K/N`, 1 ≤ K ≤ N). Parses with [`FromStr`],
/// so clap takes it as a flag's type; the error is one line naming `--shard`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, from 1.
    pub k: usize,
    /// N, at least 1.
    pub n: usize,
}

impl Shard {
    /// Whether the run at `index` belongs to this shard.
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

impl FromStr for Shard {
    type Err = Error;

    fn from_str(text: &str) -> Result<Shard> {
        let bad = |why: &str| Error::input("--shard", format!("{text:?} {why}"));
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| bad("is not K/N (e.g. 1/4)"))?;
        let num = |s: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| bad("is not K/N with whole numbers (e.g. 1/4)"))
        };
        let (k, n) = (num(k)?, num(n)?);
        if n == 0 {
            return Err(bad("has N = 0: N must be at least 1"));
        }
        if k == 0 || k > n {
            return Err(bad(&format!("has K = {k}: K must be in 1..={n}")));
        }
        Ok(Shard { k, n })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_slices() {
        let s: Shard = "2/3".parse().unwrap();
        assert_eq!(s, Shard { k: 2, n: 3 });
        assert_eq!(s.to_string(), "2/3");
        let hits: Vec<usize> = (0..7).filter(|i| s.contains(*i)).collect();
        assert_eq!(hits, vec![1, 4]);
        // Every shard of N together holds each index exactly once.
        let n = 4;
        for i in 0..3 * n {
            let owners = (1..=n).filter(|&k| Shard { k, n }.contains(i)).count();
            assert_eq!(owners, 1, "index {i}");
        }
    }

    #[test]
    fn refuses_what_is_not_k_of_n() {
        for (text, why) in [
            ("3/2", "K = 3"),
            ("0/4", "K = 0"),
            ("1/0", "N = 0"),
            ("a/b", "whole numbers"),
            ("-1/2", "whole numbers"),
            ("2", "is not K/N"),
        ] {
            let e = text.parse::<Shard>().unwrap_err().to_string();
            assert!(e.starts_with("--shard: "), "{e}");
            assert!(e.contains(&format!("{text:?}")) && e.contains(why), "{e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
    }

    #[test]
    fn clap_takes_it_as_a_flag_type() {
        let cmd = clap::Command::new("t").arg(
            clap::Arg::new("shard")
                .long("shard")
                .value_parser(clap::value_parser!(Shard)),
        );
        let m = cmd
            .clone()
            .try_get_matches_from(["t", "--shard", "2/3"])
            .unwrap();
        assert_eq!(m.get_one::<Shard>("shard"), Some(&Shard { k: 2, n: 3 }));
        let e = cmd
            .try_get_matches_from(["t", "--shard", "3/2"])
            .unwrap_err();
        assert!(e.to_string().contains("K must be in 1..=2"), "{e}");
    }
}
