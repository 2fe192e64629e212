//! The lazy pedestrian sampler must give the same law of what is looked at as the dense
//! simulation (every cell stepped through Φ every step). Fixed seeds keep the tests
//! deterministic; tolerances are 5 standard errors, and `iid_sampler_is_rejected` shows the
//! statistics have the power to catch a sampler that forgets the chain's memory.

use goalcom::road::cells::{CellField, DenseCells, LazyCells};
use goalcom::road::chain::{Chain, Initial};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// Looks at cell 0 every `gap` steps for `looks` looks; returns what it saw.
fn looks<F: CellField>(field: &mut F, chain: Chain, gap: u32, looks: u32, seed: u64) -> Vec<bool> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    field.reset(chain, 1, &mut rng);
    let mut seen = Vec::with_capacity(looks as usize);
    let mut t = 0;
    for _ in 0..looks {
        seen.push(field.occupied(0, t, &mut rng));
        for s in 0..gap {
            field.advance(t + s, &mut rng);
        }
        t += gap;
    }
    seen
}

fn frequency(xs: &[bool]) -> f64 {
    xs.iter().filter(|&&x| x).count() as f64 / xs.len() as f64
}

/// P(occupied at the next look | occupied now), estimated.
fn persistence(xs: &[bool]) -> f64 {
    let (mut both, mut first) = (0usize, 0usize);
    for w in xs.windows(2) {
        if w[0] {
            first += 1;
            both += w[1] as usize;
        }
    }
    both as f64 / first as f64
}

/// Standard error of a frequency of n looks at probability p, inflated by `corr` for the
/// correlation between successive looks.
fn se(p: f64, n: usize, corr: f64) -> f64 {
    (p * (1.0 - p) / n as f64 * corr).sqrt()
}

const CASES: [(f64, f64); 4] = [(0.05, 0.5), (0.2, 0.2), (0.01, 0.02), (0.45, 0.4)];

#[test]
fn occupancy_at_a_cell_matches_the_stationary_law() {
    for (i, &(pe, px)) in CASES.iter().enumerate() {
        let chain = Chain::new(pe, px, Initial::Stationary).unwrap();
        for gap in [1, 3, 50] {
            let seen = looks(&mut LazyCells::new(), chain, gap, 200_000, 10 + i as u64);
            let lambda = chain.n_step(true, gap) - chain.n_step(false, gap);
            let corr = (1.0 + lambda) / (1.0 - lambda);
            let f = frequency(&seen);
            let tol = 5.0 * se(chain.stationary, seen.len(), corr);
            assert!(
                (f - chain.stationary).abs() < tol,
                "pe={pe} px={px} gap={gap}: {f} vs π={}",
                chain.stationary
            );
        }
    }
}

#[test]
fn persistence_between_looks_matches_the_n_step_transition() {
    for (i, &(pe, px)) in CASES.iter().enumerate() {
        let chain = Chain::new(pe, px, Initial::Stationary).unwrap();
        for gap in [1, 2, 7] {
            let seen = looks(&mut LazyCells::new(), chain, gap, 200_000, 20 + i as u64);
            let want = chain.n_step(true, gap);
            let n_occupied = seen.iter().filter(|&&x| x).count();
            let tol = 5.0 * se(want, n_occupied, 3.0) + 1e-9;
            let got = persistence(&seen);
            assert!(
                (got - want).abs() < tol,
                "pe={pe} px={px} gap={gap}: {got} vs {want}"
            );
        }
    }
}

/// Lengths of the maximal runs of occupied looks.
fn run_lengths(xs: &[bool]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut n = 0;
    for &x in xs {
        if x {
            n += 1;
        } else if n > 0 {
            out.push(n);
            n = 0;
        }
    }
    out
}

#[test]
fn occupied_run_lengths_are_geometric() {
    // Looked at every step, an occupied spell lasts k steps with P = (1-px)^(k-1) px.
    for (i, &(pe, px)) in CASES.iter().enumerate() {
        let chain = Chain::new(pe, px, Initial::Stationary).unwrap();
        let seen = looks(&mut LazyCells::new(), chain, 1, 400_000, 30 + i as u64);
        let runs = run_lengths(&seen);
        let n = runs.len() as f64;
        // chi-square over k = 1..=5 and the tail k > 5
        let mut counts = [0f64; 6];
        for &k in &runs {
            counts[(k - 1).min(5)] += 1.0;
        }
        let mut chi2 = 0.0;
        for (j, &c) in counts.iter().enumerate() {
            let p = if j < 5 {
                (1.0 - px).powi(j as i32) * px
            } else {
                (1.0 - px).powi(5)
            };
            let e = n * p;
            chi2 += (c - e).powi(2) / e;
        }
        // 5 degrees of freedom: P(chi2 > 25) < 2e-4
        assert!(
            chi2 < 25.0,
            "pe={pe} px={px}: chi2 {chi2} over {n} runs, counts {counts:?}"
        );
    }
}

/// Lazy vs dense on many cells looked at in an irregular pattern: the frequencies of the
/// four (previous look, this look) pairs must agree.
fn pair_frequencies<F: CellField>(mut field: F, chain: Chain, seed: u64) -> [f64; 4] {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let cells = 64;
    field.reset(chain, cells, &mut rng);
    let mut last: Vec<Option<bool>> = vec![None; cells as usize];
    let mut counts = [0u64; 4];
    let mut pick = Pcg64Mcg::seed_from_u64(999); // same look pattern for both samplers
    for t in 0..40_000u32 {
        for _ in 0..4 {
            let c = rand::Rng::random_range(&mut pick, 0..cells);
            let now = field.occupied(c, t, &mut rng);
            if let Some(prev) = last[c as usize] {
                counts[(prev as usize) * 2 + now as usize] += 1;
            }
            last[c as usize] = Some(now);
        }
        field.advance(t, &mut rng);
    }
    let total: u64 = counts.iter().sum();
    counts.map(|c| c as f64 / total as f64)
}

#[test]
fn lazy_and_dense_agree_on_an_irregular_look_pattern() {
    for (i, &(pe, px)) in CASES.iter().enumerate() {
        for initial in [Initial::Stationary, Initial::Empty] {
            let chain = Chain::new(pe, px, initial).unwrap();
            let lazy = pair_frequencies(LazyCells::new(), chain, 40 + i as u64);
            let dense = pair_frequencies(DenseCells::new(), chain, 50 + i as u64);
            for k in 0..4 {
                let p = (lazy[k] + dense[k]) / 2.0;
                let tol = 5.0 * (2.0 * p * (1.0 - p) / 160_000.0 * 4.0).sqrt() + 1e-9;
                assert!(
                    (lazy[k] - dense[k]).abs() < tol,
                    "pe={pe} px={px} {initial:?} pair {k}: lazy {lazy:?} dense {dense:?}"
                );
            }
        }
    }
}

/// A wrong sampler that redraws every look from the stationary law, ignoring memory.
struct Iid(Chain);

impl CellField for Iid {
    fn reset(&mut self, chain: Chain, _: u32, _: &mut Pcg64Mcg) {
        self.0 = chain;
    }
    fn occupied(&mut self, _: u32, _: u32, rng: &mut Pcg64Mcg) -> bool {
        rand::Rng::random::<f64>(rng) < self.0.stationary
    }
    fn advance(&mut self, _: u32, _: &mut Pcg64Mcg) {}
}

#[test]
fn iid_sampler_is_rejected() {
    let chain = Chain::new(0.05, 0.1, Initial::Stationary).unwrap();
    let lazy = pair_frequencies(LazyCells::new(), chain, 7);
    let iid = pair_frequencies(Iid(chain), chain, 7);
    let p = lazy[3];
    let tol = 5.0 * (2.0 * p * (1.0 - p) / 160_000.0 * 4.0).sqrt();
    assert!(
        (lazy[3] - iid[3]).abs() > tol,
        "the pair statistic cannot tell memory from none: {lazy:?} vs {iid:?}"
    );
    let seen = looks(&mut Iid(chain), chain, 1, 100_000, 3);
    assert!((persistence(&seen) - chain.n_step(true, 1)).abs() > 0.1);
}
