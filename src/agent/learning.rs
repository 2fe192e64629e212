//! Tabular Q-learning with ε-greedy exploration, shared by the vehicle and the city.

use crate::error::{Error, Result};
use crate::frame::VehicleView;
use crate::record::{ObjectRow, StepRecord};
use rand::Rng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

/// When ε is multiplied by `epsilon_decay`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DecayEvery {
    /// After every action the agent takes (the default).
    Step,
    /// After every training run.
    Run,
}

/// Learner parameters (paper §3: ε = 1, decay 0.9995, ε_min = 0.001, learning rate 0.01).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LearningConfig {
    /// Initial exploration probability (default 1.0).
    pub epsilon_start: f64,
    /// Factor applied to ε at each decay (default 0.9995).
    pub epsilon_decay: f64,
    /// Floor of ε (default 0.001).
    pub epsilon_min: f64,
    /// When ε decays (default "step").
    pub decay_every: DecayEvery,
    /// Learning rate α (default 0.01).
    pub learning_rate: f64,
    /// Discount γ (default 0.5). The paper gives none. Rewards are paid per step and there is
    /// no arrival bonus, so a long horizon mostly measures how long the EV stays on the road;
    /// with γ = 0.9 the S2 choice (slow vs idle) becomes a near tie in dense runs. γ = 0.5
    /// (a horizon of about two steps) ranks actions by their near consequences, which is what
    /// Tables 1–3 describe. docs/model.md, "Learning choices", gives the numbers.
    pub discount: f64,
    /// Initial Q-value of every state-action pair (default 50.0: optimistic, above any
    /// discounted return, so every action is tried before it is judged). With ε decaying per
    /// step, ε reaches its floor within the first run; from zero the pair can lock into a
    /// city that never sends and a vehicle that never goes fast (docs/model.md, "Learning
    /// choices").
    pub initial_q: f64,
}

impl Default for LearningConfig {
    fn default() -> Self {
        LearningConfig {
            epsilon_start: 1.0,
            epsilon_decay: 0.9995,
            epsilon_min: 0.001,
            decay_every: DecayEvery::Step,
            learning_rate: 0.01,
            discount: 0.5,
            initial_q: 50.0,
        }
    }
}

impl LearningConfig {
    /// Checks every value; the error names the key.
    pub fn validate(&self) -> Result<()> {
        let unit = |key: &str, x: f64| -> Result<()> {
            if x.is_nan() || !(0.0..=1.0).contains(&x) {
                return Err(Error::input(
                    format!("config key learning.{key}"),
                    format!("{x} is not in [0, 1]"),
                ));
            }
            Ok(())
        };
        unit("epsilon_start", self.epsilon_start)?;
        unit("epsilon_decay", self.epsilon_decay)?;
        unit("epsilon_min", self.epsilon_min)?;
        unit("learning_rate", self.learning_rate)?;
        unit("discount", self.discount)?;
        if !self.initial_q.is_finite() {
            return Err(Error::input(
                "config key learning.initial_q",
                "must be a finite number",
            ));
        }
        if self.discount >= 1.0 {
            return Err(Error::input(
                "config key learning.discount",
                "must be below 1",
            ));
        }
        Ok(())
    }
}

/// Anything that picks an action for a state, and may learn from what followed.
pub trait Policy {
    /// The action for `state`.
    fn act(&mut self, state: usize) -> usize;
    /// Learns from reward `r` after `action` in `state`, with the next state (None: terminal).
    fn learn(&mut self, _state: usize, _action: usize, _r: f64, _next: Option<usize>) {}
    /// Called at the end of each run.
    fn end_run(&mut self) {}
    /// Whether it wants [`Policy::see`] before each act (default: no; Python's agents).
    fn sees(&self) -> bool {
        false
    }
    /// What the vehicle knows this step, just before [`Policy::act`] (only if it `sees`).
    fn see(&mut self, _view: &VehicleView) {}
    /// A step's record once it is judged for good (after a late rejudge too), before its
    /// reward is learned.
    fn record(&mut self, _record: &StepRecord) {}
    /// Whether it wants [`Policy::draw`] (default: no; Python's rendered vehicle).
    fn draws(&self) -> bool {
        false
    }
    /// A step's objects log rows, with the scene (JSON) at the run's first step.
    fn draw(&mut self, _rows: &[ObjectRow], _scene: Option<&str>) {}
}

/// A fixed state → action table (a greedy learned policy or a baseline rule).
#[derive(Clone, Debug, PartialEq)]
pub struct TablePolicy(pub Vec<usize>);

impl Policy for TablePolicy {
    #[inline]
    fn act(&mut self, state: usize) -> usize {
        self.0[state]
    }
}

/// A tabular Q-learner.
#[derive(Clone, Debug)]
pub struct QLearner {
    /// Q-values, row-major: `q[state * actions + action]`.
    pub q: Vec<f64>,
    /// Times each (state, action) was taken.
    pub visits: Vec<u64>,
    actions: usize,
    /// Current exploration probability.
    pub epsilon: f64,
    cfg: LearningConfig,
    rng: Pcg64Mcg,
}

impl QLearner {
    /// A learner with every Q-value at `cfg.initial_q` (optimistic: 50 by default; see
    /// docs/model.md, "Learning choices").
    pub fn new(states: usize, actions: usize, cfg: &LearningConfig, rng: Pcg64Mcg) -> Self {
        QLearner {
            q: vec![cfg.initial_q; states * actions],
            visits: vec![0; states * actions],
            actions,
            epsilon: cfg.epsilon_start,
            cfg: cfg.clone(),
            rng,
        }
    }

    /// The greedy action of `state` (lowest index on ties).
    #[inline]
    pub fn greedy(&self, state: usize) -> usize {
        argmax(&self.q[state * self.actions..(state + 1) * self.actions])
    }

    /// The greedy table over all states.
    pub fn greedy_table(&self) -> TablePolicy {
        TablePolicy(
            (0..self.q.len() / self.actions)
                .map(|s| self.greedy(s))
                .collect(),
        )
    }

    #[inline]
    fn decay(&mut self) {
        self.epsilon = (self.epsilon * self.cfg.epsilon_decay).max(self.cfg.epsilon_min);
    }
}

/// Index of the largest value (first on ties).
#[inline]
pub fn argmax(row: &[f64]) -> usize {
    let mut best = 0;
    for (i, &v) in row.iter().enumerate().skip(1) {
        if v > row[best] {
            best = i;
        }
    }
    best
}

impl Policy for QLearner {
    #[inline(always)]
    fn act(&mut self, state: usize) -> usize {
        let a = if self.rng.random::<f64>() < self.epsilon {
            self.rng.random_range(0..self.actions)
        } else {
            self.greedy(state)
        };
        self.visits[state * self.actions + a] += 1;
        if self.cfg.decay_every == DecayEvery::Step {
            self.decay();
        }
        a
    }

    #[inline(always)]
    fn learn(&mut self, state: usize, action: usize, r: f64, next: Option<usize>) {
        let future = match next {
            Some(n) => {
                let row = &self.q[n * self.actions..(n + 1) * self.actions];
                self.cfg.discount * row[argmax(row)]
            }
            None => 0.0,
        };
        let q = &mut self.q[state * self.actions + action];
        *q += self.cfg.learning_rate * (r + future - *q);
    }

    fn end_run(&mut self) {
        if self.cfg.decay_every == DecayEvery::Run {
            self.decay();
        }
    }
}

/// The vehicle's and the city's learners of one training, each with its own random stream
/// derived from `seed` (streams 1 and 2; stream 0 is the protocol's, 3+ the worlds').
pub fn learner_pair(seed: u64, cfg: &LearningConfig, city_states: usize) -> (QLearner, QLearner) {
    use crate::seed::derive;
    use rand::SeedableRng;
    let vehicle = QLearner::new(
        crate::domain::VehicleState::COUNT,
        crate::domain::VehicleAction::COUNT,
        cfg,
        Pcg64Mcg::seed_from_u64(derive(seed, &[1])),
    );
    let city = QLearner::new(
        city_states,
        crate::domain::CityAction::COUNT,
        cfg,
        Pcg64Mcg::seed_from_u64(derive(seed, &[2])),
    );
    (vehicle, city)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn learns_the_better_arm_of_a_bandit() {
        let cfg = LearningConfig {
            learning_rate: 0.1,
            ..LearningConfig::default()
        };
        let mut l = QLearner::new(1, 2, &cfg, Pcg64Mcg::seed_from_u64(1));
        for _ in 0..20_000 {
            let a = l.act(0);
            let r = if a == 1 { 1.0 } else { 0.5 };
            l.learn(0, a, r, None);
        }
        assert_eq!(l.greedy(0), 1);
        assert!((l.q[1] - 1.0).abs() < 0.05, "{:?}", l.q);
        assert!(l.epsilon <= cfg.epsilon_min + 1e-12);
    }

    #[test]
    fn bootstraps_from_the_next_state() {
        let cfg = LearningConfig {
            learning_rate: 1.0,
            discount: 0.5,
            ..LearningConfig::default()
        };
        let mut l = QLearner::new(2, 1, &cfg, Pcg64Mcg::seed_from_u64(1));
        l.learn(1, 0, 4.0, None);
        l.learn(0, 0, 1.0, Some(1));
        assert_eq!(l.q, vec![3.0, 4.0]);
    }

    #[test]
    fn epsilon_decays_per_step_to_the_floor() {
        let cfg = LearningConfig::default();
        let mut l = QLearner::new(1, 3, &cfg, Pcg64Mcg::seed_from_u64(2));
        l.act(0);
        assert!((l.epsilon - 0.9995).abs() < 1e-12);
        for _ in 0..100_000 {
            l.act(0);
        }
        assert_eq!(l.epsilon, 0.001);
    }

    #[test]
    fn argmax_takes_first_on_ties() {
        assert_eq!(argmax(&[0.0, 0.0, 0.0]), 0);
        assert_eq!(argmax(&[1.0, 3.0, 3.0]), 1);
    }
}
