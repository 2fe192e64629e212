//! The two-state pedestrian Markov chain Φ of the paper's eq. (3), per cell.

use crate::error::{check_probability, Result};
use serde::{Deserialize, Serialize};

/// Law of a cell at time 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Initial {
    /// Each cell starts occupied with the stationary probability π = P_enter / (P_enter + P_exit).
    Stationary,
    /// The road starts empty.
    Empty,
}

/// Φ = [[1 − P_enter, P_enter], [P_exit, 1 − P_exit]] with derived quantities.
#[derive(Clone, Copy, Debug)]
pub struct Chain {
    /// Probability that an empty cell is occupied one step later.
    pub p_enter: f64,
    /// Probability that an occupied cell is empty one step later.
    pub p_exit: f64,
    /// Stationary occupancy π (0 when both probabilities are 0: nobody ever enters).
    pub stationary: f64,
    /// Second eigenvalue λ = 1 − P_enter − P_exit: P(occupied at t+n | s at t) = π + (s − π) λⁿ.
    pub lambda: f64,
    /// Occupancy probability at time 0.
    pub initial: f64,
    ln_stay_empty: f64,
    ln_stay_occupied: f64,
    /// λ, λ², …, λ^POWERS for short gaps.
    powers: [f64; POWERS],
    ln_abs_lambda: f64,
}

/// Number of precomputed powers of λ.
const POWERS: usize = 32;

impl Chain {
    /// Builds the chain, checking both probabilities.
    pub fn new(p_enter: f64, p_exit: f64, initial: Initial) -> Result<Chain> {
        check_probability("p_enter", p_enter)?;
        check_probability("p_exit", p_exit)?;
        let sum = p_enter + p_exit;
        let stationary = if sum > 0.0 { p_enter / sum } else { 0.0 };
        let lambda = 1.0 - sum;
        let mut powers = [0.0; POWERS];
        let mut x = 1.0;
        for p in powers.iter_mut() {
            x *= lambda;
            *p = x;
        }
        Ok(Chain {
            powers,
            ln_abs_lambda: lambda.abs().ln(),
            p_enter,
            p_exit,
            stationary,
            lambda,
            initial: match initial {
                Initial::Stationary => stationary,
                Initial::Empty => 0.0,
            },
            ln_stay_empty: (1.0 - p_enter).ln(),
            ln_stay_occupied: (1.0 - p_exit).ln(),
        })
    }

    /// P(occupied at t + n | occupied = `from` at t), the n-step transition of Φ.
    pub fn n_step(&self, from: bool, n: u32) -> f64 {
        let s = if from { 1.0 } else { 0.0 };
        if n == 0 {
            return s;
        }
        self.stationary + (s - self.stationary) * self.pow_n(n)
    }

    /// P(occupied at time t) for a cell nobody has looked at since time 0.
    pub fn marginal(&self, t: u32) -> f64 {
        self.stationary + (self.initial - self.stationary) * self.pow_n(t)
    }

    /// λⁿ (λ⁰ = 1): a table for short gaps, exp(n ln|λ|) with the sign of λⁿ beyond, and 0
    /// once that underflows. Exact for λ = 0 and λ = ±1.
    #[inline]
    pub fn pow_n(&self, n: u32) -> f64 {
        if n == 0 {
            return 1.0;
        }
        if (n as usize) <= POWERS {
            return self.powers[n as usize - 1];
        }
        let e = n as f64 * self.ln_abs_lambda;
        if e < -745.0 {
            return 0.0;
        }
        let m = e.exp();
        if self.lambda < 0.0 && n % 2 == 1 {
            -m
        } else {
            m
        }
    }

    /// Draws the number of steps K ≥ 1 until a cell in state `occupied` changes state:
    /// P(K > k) = (1 − p)^k with p = P_exit if occupied, else P_enter. `u` is uniform on (0, 1].
    /// Returns `u32::MAX` when the state can never change.
    pub fn sojourn(&self, occupied: bool, u: f64) -> u32 {
        let ln_stay = if occupied {
            self.ln_stay_occupied
        } else {
            self.ln_stay_empty
        };
        if ln_stay == 0.0 {
            return u32::MAX; // p = 0: the state never changes
        }
        if ln_stay == f64::NEG_INFINITY {
            return 1; // p = 1: the state changes every step
        }
        // `as` truncates toward zero (= floor for this non-negative value) and saturates.
        let k = (u.ln() / ln_stay) as u32;
        k.saturating_add(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn n_step_matches_matrix_power() {
        let c = Chain::new(0.2, 0.3, Initial::Stationary).unwrap();
        // Φ² by hand: P(occ at t+2 | empty) = (1-pe) pe + pe (1-px)
        let p2 = 0.8 * 0.2 + 0.2 * 0.7;
        assert!((c.n_step(false, 2) - p2).abs() < 1e-12);
        assert!((c.n_step(true, 1) - 0.7).abs() < 1e-12);
        assert!((c.n_step(false, 1) - 0.2).abs() < 1e-12);
        assert!((c.n_step(true, 10_000) - 0.4).abs() < 1e-12);
    }

    #[test]
    fn pow_n_agrees_with_powi() {
        for lambda_sum in [0.01, 0.3, 0.999, 1.0, 1.5, 1.99, 2.0] {
            let c = Chain::new(lambda_sum / 2.0, lambda_sum / 2.0, Initial::Empty).unwrap();
            for n in [0u32, 1, 2, 31, 32, 33, 100, 1000, 100_000] {
                let want = c.lambda.powi(n as i32);
                let got = c.pow_n(n);
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1e-300),
                    "λ={} n={n}: {got} vs {want}",
                    c.lambda
                );
            }
        }
    }

    #[test]
    fn degenerate_chains() {
        let frozen = Chain::new(0.0, 0.0, Initial::Stationary).unwrap();
        assert_eq!(frozen.stationary, 0.0);
        assert_eq!(frozen.sojourn(false, 0.5), u32::MAX);
        let flip = Chain::new(1.0, 1.0, Initial::Empty).unwrap();
        assert_eq!(flip.sojourn(true, 0.3), 1);
        assert_eq!(flip.n_step(false, 3), 1.0);
        assert_eq!(flip.n_step(false, 4), 0.0);
    }

    #[test]
    fn rejects_bad_probabilities() {
        assert!(Chain::new(f64::NAN, 0.5, Initial::Empty).is_err());
        assert!(Chain::new(0.5, 1.5, Initial::Empty).is_err());
        assert!(Chain::new(-0.1, 0.5, Initial::Empty).is_err());
    }

    #[test]
    fn sojourn_has_geometric_tail() {
        let c = Chain::new(0.25, 0.5, Initial::Empty).unwrap();
        // K > 3 exactly when u <= (1-p)^3.
        assert_eq!(c.sojourn(false, 0.75f64.powi(3) * 0.999), 4);
        assert_eq!(c.sojourn(false, 0.75f64.powi(3) * 1.001), 3);
        assert_eq!(c.sojourn(false, 1.0), 1);
    }
}
