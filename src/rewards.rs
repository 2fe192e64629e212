//! The reward terms of both agents, one type each for every world: [`VehicleRewards`] (paper
//! Tables 2 and 4) and [`CityRewards`] (Tables 3 and 5), the config's `[vehicle.rewards]` and
//! `[city.rewards]`, with each world's defaults given by a marker ([`Line`], [`Grid`]; SUMO
//! runs the grid's config); what the city optimises ([`CityObjective`]); and the [`Rewards`]
//! of a step, resolved once from a config for the pipeline.

use crate::domain::VehicleAction;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;
use std::marker::PhantomData;

/// A world's default reward values (the paper's tables): what a missing key of
/// `[vehicle.rewards]` or `[city.rewards]` is.
pub trait Defaults: Clone + Copy + Debug + PartialEq {
    /// `[collision, idle, slow, fast]`.
    const VEHICLE: [f64; 4];
    /// `[collision, no_transmission, per_object, vehicle_progress_weight]`.
    const CITY: [f64; 4];
}

/// The cell road's defaults: Tables 2 and 3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line;

impl Defaults for Line {
    const VEHICLE: [f64; 4] = [-50.0, -2.0, 5.0, 15.0];
    const CITY: [f64; 4] = [-20.0, 1.0, -2.0, 1.0];
}

/// The semantic grid's (and SUMO's) defaults: Tables 4 and 5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid;

impl Defaults for Grid {
    const VEHICLE: [f64; 4] = [-200.0, -2.0, 5.0, 15.0];
    const CITY: [f64; 4] = [-50.0, 1.0, -2.0, 1.0];
}

/// Vehicle reward terms; each is a column of the traces. Defaults: `W`'s (cell road: collision
/// −50, Table 2; grid: −200, Table 4; both: idle −2, slow +5, fast +15).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default, bound = "")]
pub struct VehicleRewards<W: Defaults> {
    /// A step that ends with a pedestrian ahead closer than D_min.
    pub collision: f64,
    /// Choosing idle.
    pub idle: f64,
    /// Choosing slow.
    pub slow: f64,
    /// Choosing fast.
    pub fast: f64,
    #[serde(skip)]
    world: PhantomData<W>,
}

impl<W: Defaults> Default for VehicleRewards<W> {
    fn default() -> Self {
        let [collision, idle, slow, fast] = W::VEHICLE;
        VehicleRewards {
            collision,
            idle,
            slow,
            fast,
            world: PhantomData,
        }
    }
}

impl<W: Defaults> VehicleRewards<W> {
    /// `[collision, idle, slow, fast]`, for the checks.
    pub fn values(&self) -> [f64; 4] {
        [self.collision, self.idle, self.slow, self.fast]
    }
}

/// City reward terms and the weight of the vehicle's progress in the team return; each is a
/// column of the traces. Defaults: `W`'s (cell road: collision −20, Table 3; grid: −50, Table
/// 5; both: no_transmission +1, per_object −2, vehicle_progress_weight 1.0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default, bound = "")]
pub struct CityRewards<W: Defaults> {
    /// A step that ends with a pedestrian ahead closer than D_min.
    pub collision: f64,
    /// A step in which nothing is sent.
    pub no_transmission: f64,
    /// Per pedestrian sent.
    pub per_object: f64,
    /// Weight of the vehicle's idle/slow/fast reward in the team return (used only with
    /// objective "team").
    pub vehicle_progress_weight: f64,
    #[serde(skip)]
    world: PhantomData<W>,
}

impl<W: Defaults> Default for CityRewards<W> {
    fn default() -> Self {
        let [collision, no_transmission, per_object, vehicle_progress_weight] = W::CITY;
        CityRewards {
            collision,
            no_transmission,
            per_object,
            vehicle_progress_weight,
            world: PhantomData,
        }
    }
}

impl<W: Defaults> CityRewards<W> {
    /// `[collision, no_transmission, per_object, vehicle_progress_weight]`, for the checks.
    pub fn values(&self) -> [f64; 4] {
        [
            self.collision,
            self.no_transmission,
            self.per_object,
            self.vehicle_progress_weight,
        ]
    }
}

/// What the city optimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CityObjective {
    /// Eq. (1) as a joint objective: Table 3 terms plus the vehicle's progress terms
    /// (idle/slow/fast) times `vehicle_progress_weight`.
    Team,
    /// Table 3 alone (the city never has a reason to send: see docs/model.md, "Learning
    /// choices").
    Table3,
}

impl CityObjective {
    /// The weight of the vehicle's progress in the city's reward: `weight` for the team
    /// objective, 0 for Table 3 alone.
    pub fn progress_weight(self, weight: f64) -> f64 {
        match self {
            CityObjective::Team => weight,
            CityObjective::Table3 => 0.0,
        }
    }
}

/// The rewards of a step in every world, resolved once from a config.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rewards {
    /// Progress reward of idle, slow, fast.
    pub progress: [f64; 3],
    /// Vehicle reward of a true violation.
    pub vehicle_collision: f64,
    /// City reward of a true violation.
    pub city_collision: f64,
    /// City reward of a step without transmission.
    pub no_transmission: f64,
    /// City reward per object sent.
    pub per_object: f64,
    /// Weight of the vehicle's progress in the city's reward (0: Table 3 only).
    pub progress_weight: f64,
}

impl Rewards {
    /// The rewards of a world's `[vehicle.rewards]`, `[city.rewards]` and `city.objective`.
    pub fn new<W: Defaults>(
        vehicle: &VehicleRewards<W>,
        city: &CityRewards<W>,
        objective: CityObjective,
    ) -> Rewards {
        Rewards {
            progress: [vehicle.idle, vehicle.slow, vehicle.fast],
            vehicle_collision: vehicle.collision,
            city_collision: city.collision,
            no_transmission: city.no_transmission,
            per_object: city.per_object,
            progress_weight: objective.progress_weight(city.vehicle_progress_weight),
        }
    }

    /// The vehicle's and the city's reward for a step (Tables 2–5, team return); `reports`
    /// counts every report sent, free-space ones included.
    #[inline]
    pub fn of_step(&self, action: VehicleAction, true_violation: bool, reports: u32) -> (f64, f64) {
        let progress = self.progress[action.index()];
        let r_vehicle = progress
            + if true_violation {
                self.vehicle_collision
            } else {
                0.0
            };
        let r_city = if true_violation {
            self.city_collision
        } else {
            0.0
        } + if reports == 0 {
            self.no_transmission
        } else {
            self.per_object * reports as f64
        } + self.progress_weight * progress;
        (r_vehicle, r_city)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields, bound = "")]
    struct Section<W: Defaults> {
        #[serde(default)]
        vehicle: VehicleRewards<W>,
        #[serde(default)]
        city: CityRewards<W>,
    }

    #[test]
    fn a_missing_key_takes_its_worlds_default() {
        let text = "[vehicle]\nidle = -1.0\n[city]\nper_object = -3.0\n";
        let line: Section<Line> = toml::from_str(text).unwrap();
        let grid: Section<Grid> = toml::from_str(text).unwrap();
        assert_eq!(line.vehicle.values(), [-50.0, -1.0, 5.0, 15.0]);
        assert_eq!(grid.vehicle.values(), [-200.0, -1.0, 5.0, 15.0]);
        assert_eq!(line.city.values(), [-20.0, 1.0, -3.0, 1.0]);
        assert_eq!(grid.city.values(), [-50.0, 1.0, -3.0, 1.0]);
        let e = toml::from_str::<Section<Grid>>("[vehicle]\nslo = 1.0\n").unwrap_err();
        assert!(e.to_string().contains("unknown field `slo`"), "{e}");
    }

    #[test]
    fn a_step_pays_progress_collisions_and_reports() {
        let r = Rewards::new(
            &VehicleRewards::<Grid>::default(),
            &CityRewards::default(),
            CityObjective::Team,
        );
        assert_eq!(r.of_step(VehicleAction::Fast, false, 0), (15.0, 16.0));
        assert_eq!(r.of_step(VehicleAction::Idle, true, 2), (-202.0, -56.0));
        let table3 = Rewards::new(
            &VehicleRewards::<Line>::default(),
            &CityRewards::default(),
            CityObjective::Table3,
        );
        assert_eq!(table3.of_step(VehicleAction::Slow, true, 1), (-45.0, -22.0));
    }
}
