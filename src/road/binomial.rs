//! Exact binomial variates in expected constant time, for the pedestrian counts of the cell
//! road's tracked city span ([`super::cells`]): a group of `n` cells of which `k` are occupied
//! steps to `Bin(k, 1 − P_exit) + Bin(n − k, P_enter)` occupied cells.
//!
//! Two classical exact methods (no approximation: each returns `k` with probability
//! `C(n, k) pᵏ (1 − p)ⁿ⁻ᵏ`), for `p ≤ ½` (larger `p` by symmetry, `n − Bin(n, 1 − p)`):
//! - `n p < 10`: sequential inversion of the CDF (Kachitvichyanukul & Schmeiser 1988, BINV),
//!   `n p + 1` uniforms on average;
//! - otherwise: transformed rejection with squeeze, BTRS (Hörmann 1993, "The generation of
//!   binomial random variates", J. Statist. Comput. Simul. 46), about 1.15 pairs of uniforms
//!   per variate whatever `n`; its acceptance test uses exact `ln k!` from a table.

use rand::Rng;
use rand_pcg::Pcg64Mcg;

/// `ln k!` for `k = 0 ..= n`, by summing logarithms (exact to rounding).
#[derive(Clone, Debug, Default)]
pub struct LnFactorials(Vec<f64>);

impl LnFactorials {
    /// The table up to `n`.
    pub fn up_to(n: u32) -> Self {
        let mut t = Vec::with_capacity(n as usize + 1);
        let mut acc = 0.0;
        t.push(0.0);
        for k in 1..=n {
            acc += (k as f64).ln();
            t.push(acc);
        }
        LnFactorials(t)
    }

    /// Largest `n` the table covers.
    pub fn max(&self) -> u32 {
        self.0.len().saturating_sub(1) as u32
    }

    #[inline]
    fn get(&self, k: f64) -> f64 {
        self.0[k as usize]
    }
}

/// A `Bin(n, p)` variate; `n` must not exceed `ln_fact.max()`.
pub fn binomial(n: u32, p: f64, ln_fact: &LnFactorials, rng: &mut Pcg64Mcg) -> u32 {
    if n == 0 || p <= 0.0 {
        return 0;
    }
    if p >= 1.0 {
        return n;
    }
    if p > 0.5 {
        return n - binomial(n, 1.0 - p, ln_fact, rng);
    }
    if n as f64 * p < 10.0 {
        inversion(n, p, rng)
    } else {
        btrs(n, p, ln_fact, rng)
    }
}

/// BINV: walks the CDF from 0 with the pmf recurrence `f(x) = f(x − 1) (a / x − s)`.
fn inversion(n: u32, p: f64, rng: &mut Pcg64Mcg) -> u32 {
    let q = 1.0 - p;
    let s = p / q;
    let a = (n as f64 + 1.0) * s;
    let r0 = q.powi(n as i32);
    loop {
        let mut u: f64 = rng.random();
        let (mut x, mut r) = (0u32, r0);
        while u > r && x < n {
            u -= r;
            x += 1;
            r *= a / x as f64 - s;
        }
        if u <= r {
            return x;
        }
        // Rounding left u beyond the last term (probability ~1e-16): draw again.
    }
}

/// BTRS (Hörmann 1993) for `p ≤ ½`, `n p ≥ 10`.
fn btrs(n: u32, p: f64, ln_fact: &LnFactorials, rng: &mut Pcg64Mcg) -> u32 {
    let nf = n as f64;
    let q = 1.0 - p;
    let spq = (nf * p * q).sqrt();
    let b = 1.15 + 2.53 * spq;
    let a = -0.0873 + 0.0248 * b + 0.01 * p;
    let c = nf * p + 0.5;
    let v_r = 0.92 - 4.2 / b;
    let alpha = (2.83 + 5.1 / b) * spq;
    let lpq = (p / q).ln();
    let m = ((nf + 1.0) * p).floor();
    let h = ln_fact.get(m) + ln_fact.get(nf - m);
    loop {
        let u = rng.random::<f64>() - 0.5;
        let v: f64 = rng.random();
        let us = 0.5 - u.abs();
        let k = ((2.0 * a / us + b) * u + c).floor();
        if !(0.0..=nf).contains(&k) {
            continue; // also rejects the infinities of us = 0
        }
        if us >= 0.07 && v <= v_r {
            return k as u32;
        }
        let v = (v * alpha / (a / (us * us) + b)).ln();
        if v <= h - ln_fact.get(k) - ln_fact.get(nf - k) + (k - m) * lpq {
            return k as u32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The exact pmf of Bin(n, p) by the recurrence from the mode, normalised.
    fn pmf(n: u32, p: f64) -> Vec<f64> {
        let lf = LnFactorials::up_to(n);
        let ln = |k: u32| {
            lf.get(n as f64) - lf.get(k as f64) - lf.get((n - k) as f64)
                + k as f64 * p.ln()
                + (n - k) as f64 * (1.0 - p).ln()
        };
        (0..=n).map(|k| ln(k).exp()).collect()
    }

    #[test]
    fn variates_follow_the_binomial_law() {
        let lf = LnFactorials::up_to(6000);
        let mut rng = Pcg64Mcg::seed_from_u64(11);
        // Inversion, BTRS (small and large n), and both by symmetry.
        for (n, p) in [
            (20, 0.3),
            (5500, 0.001),
            (60, 0.4),
            (5500, 0.05),
            (1000, 0.5),
            (300, 0.9),
            (40, 0.97),
        ] {
            let draws = 200_000;
            let mut hist = vec![0u32; n as usize + 1];
            for _ in 0..draws {
                hist[binomial(n, p, &lf, &mut rng) as usize] += 1;
            }
            let want = pmf(n, p);
            let tv: f64 = hist
                .iter()
                .zip(&want)
                .map(|(&h, &w)| (h as f64 / draws as f64 - w).abs())
                .sum::<f64>()
                / 2.0;
            // Sampling noise alone gives about sqrt(support / draws) / 2.
            let support = want.iter().filter(|&&w| w > 1e-6).count() as f64;
            let bound = 2.0 * (support / draws as f64).sqrt();
            assert!(tv < bound, "Bin({n}, {p}): total variation {tv} >= {bound}");
            let mean = hist
                .iter()
                .enumerate()
                .map(|(k, &h)| k as f64 * h as f64)
                .sum::<f64>()
                / draws as f64;
            let sd = (n as f64 * p * (1.0 - p)).sqrt();
            assert!(
                (mean - n as f64 * p).abs() < 5.0 * sd / (draws as f64).sqrt(),
                "Bin({n}, {p}): mean {mean}"
            );
        }
    }

    #[test]
    fn degenerate_probabilities() {
        let lf = LnFactorials::up_to(10);
        let mut rng = Pcg64Mcg::seed_from_u64(1);
        assert_eq!(binomial(10, 0.0, &lf, &mut rng), 0);
        assert_eq!(binomial(10, 1.0, &lf, &mut rng), 10);
        assert_eq!(binomial(0, 0.5, &lf, &mut rng), 0);
    }
}
