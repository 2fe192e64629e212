//! The cell road environment (paper §3): one EV on a line of cells with Markov pedestrians.
//!
//! Step order, for every step t:
//! 1. observe: the onboard sensor sees cells pos+1 ..= pos+onboard_range; the city sees every
//!    cell of [city_first, city_last] ahead of the EV (c > pos);
//! 2. the city sends a subset of what it sees;
//! 3. the vehicle picks a speed from its state over the known pedestrians (onboard ∪ received);
//! 4. the EV moves: pos' = min(pos + speed, last cell);
//! 5. the step is judged against the pedestrians of time t (the picture the agents acted on):
//!    a pedestrian at cell c > pos is a *violation* if c − pos' < D_min. With D_min = 1 that is
//!    any pedestrian on a cell the EV entered or drove through, so moving fast past an occupied
//!    cell is a collision, not a jump over it. *Observed* violations count only pedestrians the
//!    EV knew of (the paper's eq. 2); *true* violations count every pedestrian;
//! 6. the pedestrians move from t to t + 1 (Φ of eq. 3);
//! 7. rewards are paid (true violations are what the rewards' collision terms punish).
//!
//! A pedestrian on the EV's own cell is beside it, not ahead, and is never a violation.

use super::cells::{CellField, LazyCells};
use super::chain::Chain;
use super::config::RoadConfig;
use crate::domain::Zone;
use crate::error::Result;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// What one move did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MoveOutcome {
    /// Cells moved.
    pub moved: u32,
    /// A pedestrian known to the EV ended closer than D_min (or was driven through).
    pub observed_violation: bool,
    /// Any pedestrian ended closer than D_min (or was driven through).
    pub true_violation: bool,
    /// Signed distance from the new position to the nearest known pedestrian that was ahead.
    pub min_observed_distance: Option<i64>,
    /// Same against every pedestrian (only when measured).
    pub min_true_distance: Option<i64>,
    /// The EV reached the last cell.
    pub terminated: bool,
    /// The step cap was reached first.
    pub truncated: bool,
}

/// The road, its pedestrians and the EV.
pub struct LineEnv<F: CellField = LazyCells> {
    cfg: RoadConfig,
    cells: F,
    rng: Pcg64Mcg,
    chain: Option<Chain>,
    /// Cell the EV is on.
    pub pos: u32,
    /// Current step.
    pub t: u32,
}

impl<F: CellField> LineEnv<F> {
    /// An environment over `cells`; call [`LineEnv::reset`] before use.
    pub fn new(cfg: &RoadConfig, cells: F) -> Self {
        LineEnv {
            cfg: cfg.clone(),
            cells,
            rng: Pcg64Mcg::seed_from_u64(0),
            chain: None,
            pos: 0,
            t: 0,
        }
    }

    /// Starts a run: EV at cell 0, time 0, pedestrians by Φ(p_enter, p_exit).
    pub fn reset(&mut self, p_enter: f64, p_exit: f64, seed: u64) -> Result<()> {
        let chain = Chain::new(p_enter, p_exit, self.cfg.initial)?;
        self.rng = Pcg64Mcg::seed_from_u64(seed);
        self.cells.reset(chain, self.cfg.cells, &mut self.rng);
        self.chain = Some(chain);
        self.pos = 0;
        self.t = 0;
        Ok(())
    }

    /// The road config.
    pub fn config(&self) -> &RoadConfig {
        &self.cfg
    }

    /// Where the EV is relative to the city's range.
    #[inline]
    pub fn zone(&self) -> Zone {
        if self.pos < self.cfg.city_first {
            Zone::Before
        } else if self.pos <= self.cfg.city_last {
            Zone::In
        } else {
            Zone::After
        }
    }

    #[inline]
    fn occupied(&mut self, c: u32) -> bool {
        self.cells.occupied(c, self.t, &mut self.rng)
    }

    /// Is cell `c` occupied now (tests of the city count)?
    #[cfg(test)]
    pub fn city_cell(&mut self, c: u32) -> bool {
        self.occupied(c)
    }

    /// Distance to the first occupied cell in `from ..= to`, from the EV.
    #[inline(always)]
    fn first_occupied(&mut self, from: u32, to: u32) -> Option<u32> {
        // A plain loop: the range adapters' fold is not inlined here.
        let mut c = from;
        while c <= to {
            if self.occupied(c) {
                return Some(c - self.pos);
            }
            c += 1;
        }
        None
    }

    /// Distance to the nearest pedestrian the onboard sensor sees.
    #[inline(always)]
    pub fn onboard_nearest(&mut self) -> Option<u32> {
        let last = (self.pos + self.cfg.onboard_range).min(self.cfg.cells - 1);
        self.first_occupied(self.pos + 1, last)
    }

    /// First and last cell the city sees ahead of the EV, if any.
    #[inline]
    fn city_span(&self) -> Option<(u32, u32)> {
        let from = self.cfg.city_first.max(self.pos + 1);
        (from <= self.cfg.city_last).then_some((from, self.cfg.city_last))
    }

    /// Distance to the nearest pedestrian the city sees ahead of the EV.
    #[inline(always)]
    pub fn city_nearest(&mut self) -> Option<u32> {
        let (from, to) = self.city_span()?;
        self.first_occupied(from, to)
    }

    /// Number of pedestrians the city sees ahead of the EV.
    #[inline(always)]
    pub fn city_count(&mut self) -> u32 {
        match self.city_span() {
            Some((from, to)) => {
                let mut n = 0;
                for c in from..=to {
                    n += self.occupied(c) as u32;
                }
                n
            }
            None => 0,
        }
    }

    /// Starts counting every pedestrian on the city's cells exactly, every step (evaluation:
    /// [`LineEnv::city_total`]); `seed` seeds the count's own stream. Call right after
    /// [`LineEnv::reset`].
    pub fn track_city(&mut self, seed: u64) {
        self.cells
            .track(self.cfg.city_first, self.cfg.city_last, seed);
    }

    /// Number of pedestrians on all the city's cells now, ahead of the EV or not, in range or
    /// not: what the city's sensors see, the paper's full transmission. Exact and cheap after
    /// [`LineEnv::track_city`] (see `cells::LazyCells`), a look at every cell otherwise.
    #[inline]
    pub fn city_total(&mut self) -> u32 {
        let (first, last) = (self.cfg.city_first, self.cfg.city_last);
        self.cells
            .span_count(first, last, self.pos, self.t, &mut self.rng)
    }

    /// Moves the EV `speed` cells (step order items 4–6); `known_nearest` is the distance to
    /// the nearest pedestrian the EV knew of. With `measure`, also finds the true nearest.
    #[inline(always)]
    pub fn step(&mut self, speed: u32, known_nearest: Option<u32>, measure: bool) -> MoveOutcome {
        let last = self.cfg.cells - 1;
        let new_pos = (self.pos + speed).min(last);
        let moved = new_pos - self.pos;
        let d_min = self.cfg.d_min;
        let min_observed_distance = known_nearest.map(|d| d as i64 - moved as i64);
        let observed_violation = matches!(min_observed_distance, Some(d) if d < d_min as i64);
        let reach = (new_pos + d_min - 1).min(last);
        let true_violation = self.first_occupied(self.pos + 1, reach).is_some();
        let min_true_distance = if measure {
            self.first_occupied(self.pos + 1, last)
                .map(|d| d as i64 - moved as i64)
        } else {
            None
        };
        self.cells.advance(self.t, &mut self.rng);
        self.pos = new_pos;
        self.t += 1;
        let terminated = new_pos == last;
        MoveOutcome {
            moved,
            observed_violation,
            true_violation,
            min_observed_distance,
            min_true_distance,
            terminated,
            truncated: !terminated && self.t >= self.cfg.step_cap,
        }
    }
}
