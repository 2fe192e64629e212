//! Pedestrian occupancy of every cell of the road.
//!
//! [`LazyCells`] is exact lazy sampling: a cell's state is drawn only when someone looks at it.
//! Each cell remembers its state and the time of its next change (a geometric sojourn, by the
//! memorylessness of the chain). A look before that time costs one comparison; a look after it
//! knows the state flipped at that time and draws the present state from the n-step transition
//! of Φ. [`DenseCells`] is the reference: every cell steps through Φ every step. Both give the
//! same joint law of what is looked at (tested statistically in `tests/sampler_law.rs`).

use super::binomial::{binomial, LnFactorials};
use super::chain::Chain;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// A field of cells with Markov pedestrians, queried at the current time.
pub trait CellField {
    /// Starts a new run at time 0 with `chain` on `cells` cells.
    fn reset(&mut self, chain: Chain, cells: u32, rng: &mut Pcg64Mcg);
    /// Is cell `c` occupied at the current time `t`?
    fn occupied(&mut self, c: u32, t: u32, rng: &mut Pcg64Mcg) -> bool;
    /// Moves the pedestrians from time `t` to `t + 1`.
    fn advance(&mut self, t: u32, rng: &mut Pcg64Mcg);
    /// Starts counting the occupied cells of `first ..= last` exactly for this run (call right
    /// after `reset`); `seed` seeds the count's own random stream. Nothing to do for a field
    /// that steps every cell anyway.
    fn track(&mut self, _first: u32, _last: u32, _seed: u64) {}
    /// The number of occupied cells of `first ..= last` at the current time `t`, the EV on
    /// cell `pos` (no cell at or behind it is looked at again: the cell road's rule). This
    /// default looks at every cell; [`LazyCells`] answers from its tracked counts.
    fn span_count(&mut self, first: u32, last: u32, _pos: u32, t: u32, rng: &mut Pcg64Mcg) -> u32 {
        let mut n = 0;
        for c in first..=last {
            n += self.occupied(c, t, rng) as u32;
        }
        n
    }
}

#[derive(Clone, Copy, Default)]
struct Cell {
    /// Run in which this cell was last drawn; another value means "not looked at yet".
    generation: u32,
    occupied: bool,
    /// First time at which the state differs from `occupied` (`u32::MAX`: never).
    next_change: u32,
}

/// Exact lazy sampler (see the module docs).
#[derive(Default)]
pub struct LazyCells {
    cells: Vec<Cell>,
    generation: u32,
    chain: Option<Chain>,
    /// The exact count of a span (evaluation only: see [`Tracker`]).
    tracker: Option<Tracker>,
}

/// The exact number of occupied cells of one span (the city's cells) at every step, without
/// stepping every cell. The span's cells are in three groups:
/// - *fresh*: never drawn. Nothing distinguishes them, so only their number and how many are
///   occupied are kept, stepped as a group: `k` of `n` occupied become
///   `Bin(k, 1 − P_exit) + Bin(n − k, P_enter)` ([`super::binomial`]). By symmetry a fresh cell
///   drawn at time t is occupied with probability `k / n` (then it leaves the group), which is
///   the law of that cell given everything drawn so far: the joint law of what the agents look
///   at stays exactly that of the dense simulation;
/// - *drawn*: the lazy sampler's own cells ahead of the EV, counted one by one (a stale one is
///   drawn from the count's stream);
/// - *passed*: at or behind the EV's cell, never looked at again, stepped as a group like the
///   fresh ones from their state when the EV passed them.
///
/// Per step that is four binomial variates and one look at each drawn cell ahead (a handful
/// for a city that sends the nearest pedestrian), instead of a look at every cell. The count
/// has its own random stream, so the agents' stream is consumed by their own looks only.
#[derive(Clone, Debug)]
struct Tracker {
    first: u32,
    last: u32,
    /// Fresh cells: (number, occupied).
    fresh: (u32, u32),
    /// Passed cells: (number, occupied).
    passed: (u32, u32),
    /// The first cell of the span not yet passed.
    next_pass: u32,
    /// The highest drawn cell of the span.
    hi: Option<u32>,
    rng: Pcg64Mcg,
    ln_fact: LnFactorials,
}

impl Tracker {
    #[inline]
    fn covers(&self, c: u32) -> bool {
        self.first <= c && c <= self.last
    }

    /// Steps a group of cells (`n` of them, `k` occupied) from t to t + 1.
    fn step_group(&mut self, (n, k): (u32, u32), chain: &Chain) -> (u32, u32) {
        let stay = binomial(k, 1.0 - chain.p_exit, &self.ln_fact, &mut self.rng);
        let enter = binomial(n - k, chain.p_enter, &self.ln_fact, &mut self.rng);
        (n, stay + enter)
    }

    /// Takes one cell out of the fresh group with a draw of `u` (uniform on [0, 1)).
    #[inline]
    fn take_fresh(&mut self, u: f64) -> bool {
        let (n, k) = self.fresh;
        let occupied = u * (n as f64) < k as f64;
        self.fresh = (n - 1, k - occupied as u32);
        occupied
    }
}

impl LazyCells {
    /// An empty field; call [`CellField::reset`] before use.
    pub fn new() -> Self {
        Self::default()
    }
}

/// Uniform on (0, 1].
#[inline]
fn unit_open_closed(rng: &mut Pcg64Mcg) -> f64 {
    1.0 - rng.random::<f64>()
}

impl CellField for LazyCells {
    fn reset(&mut self, chain: Chain, cells: u32, _rng: &mut Pcg64Mcg) {
        self.chain = Some(chain);
        self.tracker = None;
        self.cells.resize(cells as usize, Cell::default());
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            // Generation 0 marks fresh cells: wipe them after a wrap-around.
            self.cells.iter_mut().for_each(|c| *c = Cell::default());
            self.generation = 1;
        }
    }

    #[inline(always)]
    fn occupied(&mut self, c: u32, t: u32, rng: &mut Pcg64Mcg) -> bool {
        // The hot path: a cell whose drawn state still holds at t.
        let cell = &self.cells[c as usize];
        if cell.generation == self.generation && t < cell.next_change {
            return cell.occupied;
        }
        self.draw(c, t, rng)
    }

    #[inline]
    fn advance(&mut self, _t: u32, _rng: &mut Pcg64Mcg) {
        if self.tracker.is_some() {
            self.advance_groups();
        }
    }

    fn track(&mut self, first: u32, last: u32, seed: u64) {
        let Some(chain) = self.chain else {
            return;
        };
        let n = last - first + 1;
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        // Reuse the table of the last run where it is long enough.
        let ln_fact = match self.tracker.take() {
            Some(t) if t.ln_fact.max() >= n => t.ln_fact,
            _ => LnFactorials::up_to(n),
        };
        let occupied = binomial(n, chain.initial, &ln_fact, &mut rng);
        self.tracker = Some(Tracker {
            first,
            last,
            fresh: (n, occupied),
            passed: (0, 0),
            next_pass: first,
            hi: None,
            rng,
            ln_fact,
        });
    }

    fn span_count(&mut self, first: u32, last: u32, pos: u32, t: u32, rng: &mut Pcg64Mcg) -> u32 {
        let tracked = self
            .tracker
            .as_ref()
            .is_some_and(|tr| tr.first == first && tr.last == last);
        if !tracked {
            let mut n = 0;
            for c in first..=last {
                n += self.occupied(c, t, rng) as u32;
            }
            return n;
        }
        self.pass_up_to(pos, t);
        self.tracked_count(t)
    }
}

impl LazyCells {
    /// Draws cell `c`'s state at `t` and how long it holds (the sampler's slow path). Inline
    /// always: in the cell road's scans the out-of-line call cost more than the code it saves
    /// (callgrind, 100 training runs: 2.09 G instructions inline, 2.14 G out of line).
    #[inline(always)]
    fn draw(&mut self, c: u32, t: u32, rng: &mut Pcg64Mcg) -> bool {
        let chain = self.chain.as_ref().expect("reset before use");
        let cell = &mut self.cells[c as usize];
        let p = if cell.generation != self.generation {
            if self.tracker.is_some() {
                return self.draw_tracked_fresh(c, t, rng);
            }
            chain.marginal(t)
        } else {
            // The state flipped at `next_change`; evolve from there to t.
            chain.n_step(!cell.occupied, t - cell.next_change)
        };
        let occupied = rng.random::<f64>() < p;
        let k = chain.sojourn(occupied, unit_open_closed(rng));
        *cell = Cell {
            generation: self.generation,
            occupied,
            next_change: t.saturating_add(k),
        };
        occupied
    }
}

impl LazyCells {
    /// [`LazyCells::draw`] of a fresh cell while a span is tracked: a cell of the span is drawn
    /// from the fresh group's share (see [`Tracker`]), any other from the marginal law.
    #[cold]
    #[inline(never)]
    fn draw_tracked_fresh(&mut self, c: u32, t: u32, rng: &mut Pcg64Mcg) -> bool {
        let chain = self.chain.expect("reset before use");
        let u: f64 = rng.random();
        let occupied = match self.tracker.as_mut() {
            Some(tr) if tr.covers(c) => {
                tr.hi = Some(tr.hi.map_or(c, |h| h.max(c)));
                tr.take_fresh(u)
            }
            _ => u < chain.marginal(t),
        };
        let k = chain.sojourn(occupied, unit_open_closed(rng));
        self.cells[c as usize] = Cell {
            generation: self.generation,
            occupied,
            next_change: t.saturating_add(k),
        };
        occupied
    }

    /// Steps the tracked span's fresh and passed groups from t to t + 1.
    fn advance_groups(&mut self) {
        let (Some(chain), Some(tr)) = (self.chain, self.tracker.as_mut()) else {
            return;
        };
        tr.fresh = tr.step_group(tr.fresh, &chain);
        tr.passed = tr.step_group(tr.passed, &chain);
    }

    /// The state at `t` of a drawn cell, drawn from the count's own stream if stale.
    fn drawn_state(&mut self, c: u32, t: u32, count_rng: &mut Pcg64Mcg) -> bool {
        let cell = &self.cells[c as usize];
        if t < cell.next_change {
            cell.occupied
        } else {
            self.draw(c, t, count_rng)
        }
    }

    /// Moves the span's cells up to `pos` (the EV's cell) into the passed group, each with its
    /// state at `t`.
    fn pass_up_to(&mut self, pos: u32, t: u32) {
        let Some(mut tr) = self.tracker.take() else {
            return;
        };
        while tr.next_pass <= tr.last && tr.next_pass <= pos {
            let c = tr.next_pass;
            let occupied = if self.cells[c as usize].generation != self.generation {
                let u: f64 = tr.rng.random();
                tr.take_fresh(u)
            } else {
                self.drawn_state(c, t, &mut tr.rng)
            };
            tr.passed = (tr.passed.0 + 1, tr.passed.1 + occupied as u32);
            tr.next_pass += 1;
        }
        self.tracker = Some(tr);
    }

    /// The tracked span's occupied cells at `t`: both groups and every drawn cell ahead.
    fn tracked_count(&mut self, t: u32) -> u32 {
        let Some(mut tr) = self.tracker.take() else {
            return 0;
        };
        let mut n = tr.fresh.1 + tr.passed.1;
        if let Some(hi) = tr.hi {
            for c in tr.next_pass..=hi {
                if self.cells[c as usize].generation == self.generation {
                    n += self.drawn_state(c, t, &mut tr.rng) as u32;
                }
            }
        }
        self.tracker = Some(tr);
        n
    }
}

/// Reference sampler: every cell steps through Φ every step (what a dense simulation does).
#[derive(Default)]
pub struct DenseCells {
    occupied: Vec<bool>,
    chain: Option<Chain>,
}

impl DenseCells {
    /// An empty field; call [`CellField::reset`] before use.
    pub fn new() -> Self {
        Self::default()
    }
}

impl CellField for DenseCells {
    fn reset(&mut self, chain: Chain, cells: u32, rng: &mut Pcg64Mcg) {
        self.chain = Some(chain);
        self.occupied.clear();
        let p0 = chain.initial;
        self.occupied
            .extend((0..cells).map(|_| rng.random::<f64>() < p0));
    }

    #[inline]
    fn occupied(&mut self, c: u32, _t: u32, _rng: &mut Pcg64Mcg) -> bool {
        self.occupied[c as usize]
    }

    fn advance(&mut self, _t: u32, rng: &mut Pcg64Mcg) {
        let chain = self.chain.as_ref().expect("reset before use");
        for o in self.occupied.iter_mut() {
            let u: f64 = rng.random();
            *o = if *o {
                u >= chain.p_exit
            } else {
                u < chain.p_enter
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::chain::Initial;
    use super::super::config::RoadConfig;
    use super::super::env::LineEnv;
    use super::*;

    /// Per run: the city count at a few times, its product with what the EV saw ahead, and
    /// with the count ten steps later (the law of the count, of the count given what the
    /// agents looked at, and of its motion in time).
    fn moments<F: CellField>(cells: F, runs: u64, track: bool) -> Vec<(f64, f64)> {
        let cfg = RoadConfig {
            cells: 160,
            city_first: 30,
            city_last: 110,
            initial: Initial::Empty,
            ..RoadConfig::default()
        };
        let mut env = LineEnv::new(&cfg, cells);
        let mut sums = [(0.0, 0.0); 9];
        for run in 0..runs {
            env.reset(0.08, 0.25, run).unwrap();
            if track {
                env.track_city(run ^ 0xABCD);
            }
            let mut stats = Vec::new();
            let mut counts = Vec::new();
            for _ in 0..120 {
                let onboard = env.onboard_nearest();
                let seen = env.city_nearest();
                let n = env.city_total() as f64;
                counts.push(n);
                if [5, 45, 80].contains(&env.t) {
                    stats.push(n);
                    stats.push(n * seen.is_some_and(|d| d <= 6) as u32 as f64);
                }
                // Slow unless a pedestrian is next to the EV: looks depend on the states.
                let speed = if onboard == Some(1) { 0 } else { 1 };
                env.step(speed, onboard, true);
            }
            for t in [10, 50, 90] {
                stats.push(counts[t] * counts[t + 10]);
            }
            for (s, x) in sums.iter_mut().zip(stats) {
                *s = (s.0 + x, s.1 + x * x);
            }
        }
        let r = runs as f64;
        sums.iter()
            .map(|&(a, b)| (a / r, ((b / r - (a / r).powi(2)) / r).sqrt()))
            .collect()
    }

    #[test]
    fn the_tracked_city_count_has_the_law_of_the_dense_simulation() {
        let lazy = moments(LazyCells::new(), 6000, true);
        let dense = moments(DenseCells::new(), 6000, false);
        for (i, ((a, sa), (b, sb))) in lazy.iter().zip(&dense).enumerate() {
            if sa + sb == 0.0 {
                assert_eq!(a, b, "moment {i}");
                continue;
            }
            let z = (a - b) / (sa * sa + sb * sb).sqrt();
            assert!(
                z.abs() < 4.5,
                "moment {i}: lazy {a} vs dense {b} (z = {z:.2})"
            );
        }
    }

    #[test]
    fn the_tracked_count_is_at_least_what_was_seen_and_at_most_the_span() {
        let cfg = RoadConfig {
            cells: 400,
            city_first: 100,
            city_last: 300,
            ..RoadConfig::default()
        };
        let mut env = LineEnv::new(&cfg, LazyCells::new());
        for run in 0..50 {
            env.reset(0.3, 0.2, run).unwrap();
            env.track_city(run);
            while env.pos < 399 {
                let seen = (env.pos + 1).max(100)..=(env.pos + 2).min(300);
                let mut ahead = 0;
                for c in seen.clone() {
                    ahead += env.city_cell(c) as u32;
                }
                let n = env.city_total();
                assert!(ahead <= n && n <= 201, "run {run} t {}: {ahead} {n}", env.t);
                env.step(3, None, true);
            }
        }
    }
}
