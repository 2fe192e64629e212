//! The typed domain: where the EV is relative to the city's coverage, what the city may do,
//! the vehicle's Table 1 states and its speed actions, and a run's pedestrian density. Tabular learners index their Q-tables
//! by [`Zone::index`]-style indices; everything else speaks these enums.

use itertools::iproduct;
use std::fmt;

macro_rules! indexed_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident = $s:literal),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name { $($(#[$vm])* $v),+ }

        impl $name {
            /// Every value, in index order.
            pub const ALL: &'static [$name] = &[$($name::$v),+];
            /// Number of values.
            pub const COUNT: usize = Self::ALL.len();

            /// Index in tables and in `ALL`.
            #[inline]
            pub fn index(self) -> usize {
                self as usize
            }

            /// The value of a table index (None: out of range).
            #[inline]
            pub fn from_index(i: usize) -> Option<Self> {
                Self::ALL.get(i).copied()
            }

            /// The name in files and reports.
            pub fn name(self) -> &'static str {
                match self { $($name::$v => $s),+ }
            }

            /// Every name, in index order.
            pub fn names() -> Vec<&'static str> {
                Self::ALL.iter().map(|v| v.name()).collect()
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

indexed_enum! {
    /// Where the EV is relative to the city's coverage.
    Zone {
        /// Not yet in range.
        Before = "before",
        /// Inside a camera's (the city sensor's) range.
        In = "in",
        /// Past the covered stretch.
        After = "after",
    }
}

indexed_enum! {
    /// What the city sends this step.
    CityAction {
        /// Nothing.
        None = "none",
        /// The nearest pedestrian it sees ahead of the EV.
        Nearest = "nearest",
        /// Every pedestrian it sees ahead of the EV.
        All = "all",
    }
}

indexed_enum! {
    /// The vehicle's speed actions.
    VehicleAction {
        /// Stand still.
        Idle = "idle",
        /// The slow speed.
        Slow = "slow",
        /// The fast speed.
        Fast = "fast",
    }
}

indexed_enum! {
    /// The vehicle's states of paper Table 1, over the nearest known pedestrian ahead.
    VehicleState {
        /// No pedestrian known.
        S0 = "S0",
        /// One within `near`.
        S1 = "S1",
        /// One within `far`.
        S2 = "S2",
        /// The nearest beyond `far`.
        S3 = "S3",
    }
}

impl VehicleState {
    /// Table 1 over the nearest known pedestrian ahead (distances in the world's unit).
    #[inline]
    pub fn of(nearest_known: Option<f64>, near: f64, far: f64) -> Self {
        match nearest_known {
            None => VehicleState::S0,
            Some(d) if d <= near => VehicleState::S1,
            Some(d) if d <= far => VehicleState::S2,
            Some(_) => VehicleState::S3,
        }
    }

    /// The paper's expected action of Table 1: S0 slow, S1 idle, S2 slow, S3 fast.
    pub fn table1(self) -> VehicleAction {
        match self {
            VehicleState::S0 | VehicleState::S2 => VehicleAction::Slow,
            VehicleState::S1 => VehicleAction::Idle,
            VehicleState::S3 => VehicleAction::Fast,
        }
    }
}

/// A run's pedestrian density: P_enter, and P_exit where the world has one (the cell road).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Density {
    /// P_enter.
    pub p_enter: f64,
    /// P_exit (None: the world has none).
    pub p_exit: Option<f64>,
}

impl Density {
    /// Every P_enter × P_exit (None: the world has no P_exit), P_enter outermost.
    pub fn list(p_enters: &[f64], p_exits: Option<&[f64]>) -> Vec<Density> {
        match p_exits {
            None => p_enters
                .iter()
                .map(|&p_enter| Density {
                    p_enter,
                    p_exit: None,
                })
                .collect(),
            Some(p_exits) => iproduct!(p_enters, p_exits)
                .map(|(&p_enter, &p_exit)| Density {
                    p_enter,
                    p_exit: Some(p_exit),
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_round_trip() {
        for z in Zone::ALL {
            assert_eq!(Zone::from_index(z.index()), Some(*z));
        }
        assert_eq!(CityAction::from_index(3), None);
        assert_eq!(VehicleAction::names(), ["idle", "slow", "fast"]);
        assert_eq!(VehicleState::COUNT, 4);
    }

    #[test]
    fn table1_thresholds() {
        use VehicleState::*;
        assert_eq!(VehicleState::of(None, 1.0, 5.0), S0);
        assert_eq!(VehicleState::of(Some(1.0), 1.0, 5.0), S1);
        assert_eq!(VehicleState::of(Some(2.0), 1.0, 5.0), S2);
        assert_eq!(VehicleState::of(Some(5.0), 1.0, 5.0), S2);
        assert_eq!(VehicleState::of(Some(6.0), 1.0, 5.0), S3);
        let acts: Vec<_> = VehicleState::ALL.iter().map(|s| s.table1()).collect();
        assert_eq!(
            acts,
            [
                VehicleAction::Slow,
                VehicleAction::Idle,
                VehicleAction::Slow,
                VehicleAction::Fast
            ]
        );
    }
}
