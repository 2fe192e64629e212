//! Seeds: the user's seeds as the command line and plan files write them ([`Seeds`], [`seed`]),
//! and seed derivation: every random stream is a pure function of the user's seed.

use crate::error::{Error, Result};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;
use std::fmt;
use std::str::FromStr;

/// Seeds: `A..B` (inclusive, also `A..=B`), a comma list, or one number; a plan file may also
/// write a TOML number or a list of numbers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Seeds(Vec<u64>);

impl Seeds {
    /// The seeds, in the order given.
    pub fn list(&self) -> &[u64] {
        &self.0
    }
}

/// One seed as `--seed` takes it: a whole number from 0 up, a negative one refused in words
/// (clap's own message would suggest `-- -1`, which fails too).
pub fn seed(text: &str) -> Result<u64> {
    let s = text.trim();
    match (s.parse::<u64>(), s.strip_prefix('-')) {
        (Ok(n), _) => Ok(n),
        (Err(_), Some(n)) if n.parse::<u64>().is_ok() => Err(Error::input(
            "seed",
            format!("{s} is negative: seeds are whole numbers from 0 up"),
        )),
        _ => Err(Error::input(
            "seed",
            format!("{s:?} is not a whole number from 0 up"),
        )),
    }
}

/// The most seeds one `A..B` range may have (a bigger range is a typo; listing it would
/// exhaust memory).
pub const MAX_SEEDS: u64 = 1_000_000;

impl FromStr for Seeds {
    type Err = Error;

    fn from_str(text: &str) -> Result<Seeds> {
        let bad = |why: String| {
            Error::input("seeds", format!("{text:?} {why} (use e.g. 1..10 or 1,2,5)"))
        };
        let num = |s: &str| {
            let s = s.trim();
            seed(s).map_err(|_| match s.strip_prefix('-') {
                Some(n) if n.parse::<u64>().is_ok() => bad(format!(
                    "has the negative seed {s}: seeds are whole numbers from 0 up"
                )),
                _ => bad("is not a list of seeds".into()),
            })
        };
        let list = match text.split_once("..") {
            Some((a, b)) => {
                let (a, b) = (num(a)?, num(b.trim_start_matches('='))?);
                if a > b {
                    return Err(bad("is an empty range".into()));
                }
                if b - a >= MAX_SEEDS {
                    return Err(bad(format!(
                        "is {} seeds, more than the {MAX_SEEDS} one range may have",
                        (b - a).saturating_add(1)
                    )));
                }
                (a..=b).collect()
            }
            None => text.split(',').map(num).collect::<Result<Vec<_>>>()?,
        };
        Ok(Seeds(list))
    }
}

impl fmt::Display for Seeds {
    /// The comma list, which parses back to the same seeds.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let texts: Vec<String> = self.0.iter().map(u64::to_string).collect();
        f.write_str(&texts.join(","))
    }
}

/// Reads a plan file's `seeds`: text as for `--seeds`, one number, or a list of numbers.
struct SeedsVisitor;

impl SeedsVisitor {
    fn one<E: de::Error>(n: i64) -> std::result::Result<u64, E> {
        u64::try_from(n).map_err(|_| {
            E::custom(format!(
                "{n} is negative: seeds are whole numbers from 0 up"
            ))
        })
    }
}

impl<'de> Visitor<'de> for SeedsVisitor {
    type Value = Seeds;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("seeds: \"A..B\", \"1,2,5\", a number or a list of numbers")
    }

    fn visit_str<E: de::Error>(self, text: &str) -> std::result::Result<Seeds, E> {
        text.parse().map_err(|e: Error| E::custom(e))
    }

    fn visit_u64<E: de::Error>(self, n: u64) -> std::result::Result<Seeds, E> {
        Ok(Seeds(vec![n]))
    }

    fn visit_i64<E: de::Error>(self, n: i64) -> std::result::Result<Seeds, E> {
        Ok(Seeds(vec![Self::one(n)?]))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Seeds, A::Error> {
        let mut list = Vec::new();
        while let Some(n) = seq.next_element::<i64>()? {
            list.push(Self::one(n)?);
        }
        Ok(Seeds(list))
    }
}

impl<'de> Deserialize<'de> for Seeds {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Seeds, D::Error> {
        d.deserialize_any(SeedsVisitor)
    }
}

impl From<Vec<u64>> for Seeds {
    fn from(list: Vec<u64>) -> Seeds {
        Seeds(list)
    }
}

/// SplitMix64 finaliser: a well-mixed 64-bit value from `x`.
pub fn mix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A seed for the stream `parts` below `seed` (order matters).
pub fn derive(seed: u64, parts: &[u64]) -> u64 {
    parts.iter().fold(mix(seed), |acc, &p| mix(acc ^ mix(p)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Plan {
        seeds: Seeds,
    }

    fn plan(text: &str) -> std::result::Result<Vec<u64>, String> {
        toml::from_str::<Plan>(text)
            .map(|p| p.seeds.0)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn a_plan_writes_seeds_as_text_a_number_or_a_list() {
        assert_eq!(plan("seeds = \"1..3\"").unwrap(), [1, 2, 3]);
        assert_eq!(plan("seeds = \"4,2\"").unwrap(), [4, 2]);
        assert_eq!(plan("seeds = 7").unwrap(), [7]);
        assert_eq!(plan("seeds = [2, 2]").unwrap(), [2, 2]);
        let e = plan("seeds = \"3..1\"").unwrap_err();
        assert!(e.contains("seeds: \"3..1\" is an empty range"), "{e}");
        for text in ["seeds = -3", "seeds = [1, -3]"] {
            let e = plan(text).unwrap_err();
            assert!(e.contains("-3 is negative"), "{text}: {e}");
        }
        let e = plan("seeds = true").unwrap_err();
        assert!(e.contains("a number or a list of numbers"), "{e}");
    }

    #[test]
    fn streams_differ() {
        assert_ne!(derive(1, &[0]), derive(1, &[1]));
        assert_ne!(derive(1, &[0, 1]), derive(1, &[1, 0]));
        assert_eq!(derive(7, &[3, 4]), derive(7, &[3, 4]));
    }
}
