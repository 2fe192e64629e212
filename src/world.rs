//! The one world type: which environment a command, a plan, a sweep or a policy file is about.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A world the pipeline runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum WorldKind {
    /// The paper's 1D cell road (§3).
    Line,
    /// The paper's 2D semantic grid (§4).
    Grid,
    /// Eclipse SUMO co-simulation (runs grid-trained policies; `train sumo` trains in it).
    Sumo,
}

impl WorldKind {
    /// Every world, in the order the docs list them.
    pub const ALL: [WorldKind; 3] = [WorldKind::Line, WorldKind::Grid, WorldKind::Sumo];

    /// The name in files, plans and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            WorldKind::Line => "line",
            WorldKind::Grid => "grid",
            WorldKind::Sumo => "sumo",
        }
    }

    /// Worlds that train a policy pair (SUMO runs grid-trained pairs).
    pub fn trains(self) -> bool {
        !matches!(self, WorldKind::Sumo)
    }

    /// The world whose policy files this world runs (SUMO runs the grid's).
    pub fn policy_world(self) -> WorldKind {
        match self {
            WorldKind::Sumo => WorldKind::Grid,
            w => w,
        }
    }
}

impl fmt::Display for WorldKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for WorldKind {
    type Err = Error;

    fn from_str(text: &str) -> Result<Self> {
        WorldKind::ALL
            .into_iter()
            .find(|w| w.name() == text.trim())
            .ok_or_else(|| {
                Error::input(
                    "world",
                    format!("{text:?} is not a world (use line, grid or sumo)"),
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for w in WorldKind::ALL {
            assert_eq!(w.name().parse::<WorldKind>().unwrap(), w);
            assert_eq!(w.to_string(), w.name());
        }
        let e = "road".parse::<WorldKind>().unwrap_err().to_string();
        assert!(e.contains("\"road\""), "{e}");
    }
}
