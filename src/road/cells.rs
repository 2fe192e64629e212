//! Pedestrian occupancy of every cell of the road.
//!
//! [`LazyCells`] is exact lazy sampling: a cell's state is drawn only when someone looks at it.
//! Each cell remembers its state and the time of its next change (a geometric sojourn, by the
//! memorylessness of the chain). A look before that time costs one comparison; a look after it
//! knows the state flipped at that time and draws the present state from the n-step transition
//! of Φ. [`DenseCells`] is the reference: every cell steps through Φ every step. Both give the
//! same joint law of what is looked at (tested statistically in `tests/sampler_law.rs`).

use super::chain::Chain;
use rand::Rng;
use rand_pcg::Pcg64Mcg;

/// A field of cells with Markov pedestrians, queried at the current time.
pub trait CellField {
    /// Starts a new run at time 0 with `chain` on `cells` cells.
    fn reset(&mut self, chain: Chain, cells: u32, rng: &mut Pcg64Mcg);
    /// Is cell `c` occupied at the current time `t`?
    fn occupied(&mut self, c: u32, t: u32, rng: &mut Pcg64Mcg) -> bool;
    /// Moves the pedestrians from time `t` to `t + 1`.
    fn advance(&mut self, t: u32, rng: &mut Pcg64Mcg);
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
    fn advance(&mut self, _t: u32, _rng: &mut Pcg64Mcg) {}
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
